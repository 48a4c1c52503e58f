//! A teacher's set: built-in exercises named in the page's query
//! (`?exercises=lone-drive,order-matters`, or `omnimod --exercises ...`), and
//! exercise files carried whole in a link's fragment (`#exercise=z.<base64url of
//! the deflated file>`, or the first format's plain base64url, which still opens).

use omnimod_sim::Exercise;
use omnimod_sim::exercise::builtin;

use crate::io::share::{self, LinkError, LinkProblem};

const QUERY_KEY: &str = "exercises";
const FRAGMENT_KEY: &str = "exercise";
/// The most exercises a set holds, and the most unknown ids a message names.
pub use crate::state::exercises::MAX_SET;
const MAX_NAMED: usize = 5;
/// The most ids of a list read; a longer list is damage (a link holds far fewer).
pub const MAX_IDS: usize = 200;

/// The built-ins a list of ids names, and the ids that name none.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Named {
    pub exercises: Vec<Exercise>,
    pub unknown: Vec<String>,
    /// Ids past [`MAX_IDS`], not read.
    pub ignored: usize,
}

impl Named {
    /// "no built-in exercise is called 'foo'; the others were opened", when some were unknown.
    pub fn message(&self) -> Option<String> {
        let rest = if self.exercises.is_empty() {
            "no exercise was opened"
        } else {
            "the others were opened"
        };
        let ignored = if self.ignored > 0 {
            format!("; only the first {MAX_IDS} ids were read")
        } else {
            String::new()
        };
        match self.unknown_names() {
            Some(names) => Some(format!(
                "no built-in exercise is called {names}; {rest}{ignored}"
            )),
            None if self.ignored > 0 => Some(format!(
                "the list has more than {MAX_IDS} ids; only the first {MAX_IDS} were read"
            )),
            None => None,
        }
    }

    /// "'foo', 'bar' and 3 more": the unknown ids, a readable few of them.
    pub fn unknown_names(&self) -> Option<String> {
        if self.unknown.is_empty() {
            return None;
        }
        let mut names: Vec<String> = self
            .unknown
            .iter()
            .take(MAX_NAMED)
            .map(|id| format!("'{}'", shorten(id)))
            .collect();
        if self.unknown.len() > MAX_NAMED {
            names.push(format!("and {} more", self.unknown.len() - MAX_NAMED));
        }
        Some(names.join(", "))
    }
}

/// The built-ins `list` names ("id1,id2", spaces allowed), in its order, each once.
pub fn named(list: &str) -> Named {
    let mut out = Named::default();
    let ids = list.split(',').map(str::trim).filter(|s| !s.is_empty());
    for (i, id) in ids.enumerate() {
        if i >= MAX_IDS {
            out.ignored += 1;
            continue;
        }
        if out.exercises.iter().any(|e| e.id == id) || out.unknown.iter().any(|u| u == id) {
            continue;
        }
        match builtin(id) {
            Some(e) if out.exercises.len() < MAX_SET => out.exercises.push(e),
            Some(_) => {}
            None => out.unknown.push(id.to_owned()),
        }
    }
    out
}

/// The set a page's query names (`?exercises=...&other=...`); `None` when it names none.
pub fn from_query(query: &str) -> Option<Named> {
    let query = query.trim().trim_start_matches('?');
    let value = query
        .split('&')
        .find_map(|pair| pair.strip_prefix(QUERY_KEY)?.strip_prefix('='))?;
    // Browsers and chat programs may escape the commas.
    Some(named(&value.replace("%2C", ",").replace("%2c", ",")))
}

/// `#exercise=...` for `exercise`; append it to the page's address.
pub fn fragment(exercise: &Exercise) -> String {
    let compact = share::compact(&exercise.to_json());
    format!("#{FRAGMENT_KEY}={}", share::pack(compact.as_bytes()))
}

/// The exercise in a link: a whole address, `#exercise=...`, or the text after `#`.
/// `Ok(None)`: the link carries no exercise. An error is one line saying what is wrong.
pub fn from_link(text: &str) -> Result<Option<Exercise>, LinkProblem> {
    let Some(value) = share::fragment_value(text.trim(), FRAGMENT_KEY) else {
        return Ok(None);
    };
    // The scenario's messages, in an exercise's words.
    let json = share::unpack(value).map_err(|e| {
        let detail = match &e {
            LinkError::Empty => {
                "the link is damaged: it has no exercise after \"exercise=\"".to_owned()
            }
            LinkError::BadCharacter { found, position } => format!(
                "the link is damaged: {found:?} (character {position}) cannot be part of an exercise; was the link copied in full?"
            ),
            LinkError::CannotUnpack => "the link is damaged: the exercise in it cannot be unpacked; was the link copied in full?".to_owned(),
            LinkError::NotText => "the link is damaged: the exercise in it is not text".to_owned(),
            other => other.to_string(),
        };
        LinkProblem {
            detail,
            ..LinkProblem::from(e)
        }
    })?;
    Exercise::from_json(&json)
        .map(Some)
        .map_err(|e| LinkProblem::in_json(format!("the link's exercise cannot be used: {e}")))
}

/// An exercise file from the desktop's disk, or one line saying why not.
#[cfg(not(target_arch = "wasm32"))]
#[cfg(not(target_arch = "wasm32"))]
pub fn read_file(path: &std::path::Path) -> Result<Exercise, String> {
    let shown = path.display();
    let text =
        omnimod_sim::files::read_capped(path).map_err(|e| format!("cannot open {shown}: {e}"))?;
    Exercise::from_json(&text).map_err(|e| format!("{shown}: {e}"))
}

fn shorten(s: &str) -> String {
    omnimod_sim::text::one_line_within(s, 40)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn ids(n: &Named) -> Vec<&str> {
        n.exercises.iter().map(|e| e.id.as_str()).collect()
    }

    #[test]
    fn a_query_names_built_ins_in_its_order() {
        let n = from_query("?exercises=order-matters,lone-drive").unwrap();
        assert_eq!(ids(&n), ["order-matters", "lone-drive"]);
        assert_eq!(n.message(), None);
        let n = from_query("?lang=en&exercises=lone-rank%2Cfree-point,,lone-rank&x=1").unwrap();
        assert_eq!(ids(&n), ["lone-rank", "free-point"]);
        assert_eq!(from_query(""), None);
        assert_eq!(from_query("?exercise=lone-rank"), None);
        assert_eq!(from_query("?exercises="), Some(Named::default()));
    }

    #[test]
    fn unknown_ids_are_named_and_the_rest_still_open() {
        let n = from_query("?exercises=lone-drive,no-such,lone-rank,nope").unwrap();
        assert_eq!(ids(&n), ["lone-drive", "lone-rank"]);
        assert_eq!(n.unknown, ["no-such", "nope"]);
        let message = n.message().unwrap();
        assert!(message.contains("'no-such', 'nope'"), "{message}");
        assert!(message.contains("the others were opened"), "{message}");
        let list: Vec<String> = (0..100).map(|i| format!("x{i}")).collect();
        let n = named(&list.join(","));
        assert!(n.exercises.is_empty());
        let message = n.message().unwrap();
        assert!(message.contains("and 95 more") && message.contains("no exercise was opened"));
        // A huge list is read only so far, and says so.
        let huge = format!("lone-drive,{}", "x,".repeat(100_000));
        let n = named(&huge);
        assert_eq!((n.exercises.len(), n.unknown.len()), (1, 1));
        assert_eq!(n.ignored, 100_000 + 1 - MAX_IDS);
        assert!(n.message().unwrap().contains("only the first 200"));
        assert!(named(&"z".repeat(5000)).message().unwrap().len() < 200);
    }

    /// The first format: the compact file in base64url, as links were made before deflate.
    fn first_format(bytes: &[u8]) -> String {
        use base64::Engine as _;
        base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(bytes)
    }

    /// lone-drive's link as the first format wrote it (`fragment` before deflate).
    const LONE_DRIVE_FIRST_FORMAT: &str = "1474 #exercise=eyJhbGxvd2VkIjp7ImRvY2tpbmciOmZhbHNlLCJtYXhfc2VnbWVudHMiOjQsInR3aXN0Ijp0cnVlLCJ3aGVlbHMiOnRydWV9LCJjb25jZXB0IjoiQSBsb25lIG1vZHVsZSBpcyBhIGRpZmZlcmVudGlhbC1kcml2ZSByb2JvdDogaXQgY2FuIGRyaXZlIGZvcndhcmQgYW5kIHR1cm4sIG9uZSBhZnRlciB0aGUgb3RoZXIgb3IgdG9nZXRoZXIuIiwiZXhwbGFuYXRpb24iOiJEcml2aW5nIHN0cmFpZ2h0IGFuZCB0dXJuaW5nIG9uIHRoZSBzcG90IGFyZSB0aGUgdHdvIG1vdGlvbnMgYSBkaWZmZXJlbnRpYWwgZHJpdmUgaGFzLiBEb25lIG9uZSBhZnRlciB0aGUgb3RoZXIgdGhleSByZWFjaCBhbnkgcG9zZS4iLCJnb2FsIjp7InJlYWNoIjp7ImhlYWRpbmdfZGVnIjo1LjAsInBvc2UiOnsidGhldGEiOjEuNTcwNzk2MzI2Nzk0ODk2NiwieCI6NDAwLjAsInkiOjAuMH0sInBvc2l0aW9uIjoyMC4wfX0sImhpbnRzIjpbIlR3byBzZWdtZW50cyBhcmUgZW5vdWdoOiBvbmUgdGhhdCBkcml2ZXMsIG9uZSB0aGF0IHR1cm5zLiIsIlR1cm5pbmcgYXQgMC41IHJhZC9zIGZvciAzLjE0IHMgaXMgYSBxdWFydGVyIHR1cm4gKHBpLzIgcmFkKS4iXSwiaWQiOiJsb25lLWRyaXZlIiwibGV2ZWwiOjEsInNvbHV0aW9uIjp7InJvdXRpbmUiOlt7ImR1cmF0aW9uIjo0LCJ0d2lzdCI6eyJvbWVnYSI6MCwidngiOjEwMCwidnkiOjB9fSx7ImR1cmF0aW9uIjozLjE0MTU5MjY1MzU4OTc5MywidHdpc3QiOnsib21lZ2EiOjAuNSwidngiOjAsInZ5IjowfX1dfSwic3RhcnQiOnsiY2hhaW4iOlsiSSJdLCJwb3NlIjp7InRoZXRhIjowLjAsIngiOjAuMCwieSI6MC4wfX0sInRhc2siOiJEcml2ZSB0aGUgbG9uZSBtb2R1bGUgSSB0byB4ID0gNDAwIG1tLCB5ID0gMCwgYW5kIGxlYXZlIGl0IGZhY2luZyBsZWZ0IChoZWFkaW5nIDkwIGRlZykuIiwidGl0bGUiOiJEcml2ZSBhIGxvbmUgbW9kdWxlIiwidmVyc2lvbiI6MSwid3JvbmciOlt7InJvdXRpbmUiOlt7ImR1cmF0aW9uIjo0LCJ0d2lzdCI6eyJvbWVnYSI6MCwidngiOjEwMCwidnkiOjB9fV19LHsicm91dGluZSI6W3siZHVyYXRpb24iOjQsInR3aXN0Ijp7Im9tZWdhIjowLjUsInZ4IjoxMDAsInZ5IjowfX1dfV19";

    #[test]
    fn an_exercise_link_of_the_first_format_still_opens() {
        // The link holds lone-drive as it was before its variants: it opens as written.
        let old = from_link(LONE_DRIVE_FIRST_FORMAT).unwrap().unwrap();
        assert_eq!(old.id, "lone-drive");
        assert!(old.task.contains("x = 400 mm") && !old.has_variants());
        // Measured: the first format gave 1474 characters for lone-drive and 1826
        // for couple-and-strafe; deflated they are 743 and 868.
        let mut lengths = Vec::new();
        for id in ["lone-drive", "couple-and-strafe"] {
            let e = builtin(id).unwrap();
            let old = format!(
                "#exercise={}",
                first_format(share::compact(&e.to_json()).as_bytes())
            );
            assert_eq!(from_link(&old), Ok(Some(e.clone())));
            let new = fragment(&e);
            assert!(
                new.len() * 5 < old.len() * 3,
                "{id}: {} vs {}",
                new.len(),
                old.len()
            );
            lengths.push(new.len());
        }
        assert_eq!(lengths.len(), 2);
    }

    #[test]
    fn an_exercise_travels_in_a_link() {
        let e = builtin("couple-and-strafe").unwrap();
        let f = fragment(&e);
        assert!(f.starts_with("#exercise="));
        assert_eq!(from_link(&f), Ok(Some(e.clone())));
        let url = format!("https://example.org/omnimod/?exercises=x{f}");
        assert_eq!(from_link(&url), Ok(Some(e)));
        assert_eq!(from_link("https://example.org/#scenario=abc"), Ok(None));
        assert_eq!(from_link(""), Ok(None));
    }

    #[test]
    fn a_damaged_exercise_link_says_why() {
        let why = |t: &str| from_link(t).err().map(|e| e.detail).unwrap_or_default();
        assert!(why("#exercise=").contains("no exercise"));
        assert!(
            why("#exercise=ab*d").contains("'*' (character 3)"),
            "{}",
            why("#exercise=ab*d")
        );
        assert!(why("#exercise=Zm9vY").contains("cut short"));
        let not_text = first_format(&[0xff, 0xfe]);
        assert!(why(&format!("#exercise={not_text}")).contains("not text"));
        let bad = builtin("lone-drive")
            .unwrap()
            .to_json()
            .replace("\"level\": 1", "\"level\": 0");
        let message = why(&format!("#exercise={}", first_format(bad.as_bytes())));
        assert!(message.contains("level"), "{message}");
        assert!(
            why(&format!("#exercise={}", "A".repeat(share::MAX_ENCODED + 1))).contains("too long")
        );
        assert!(why("#exercise=z.").contains("no exercise"));
        assert!(
            why(&format!("#exercise=z.{}", first_format(&[0xff; 30])))
                .contains("cannot be unpacked")
        );
        let bomb = share::pack(&vec![b' '; 8 << 20]);
        assert!(why(&format!("#exercise={bomb}")).contains("more than"));
    }

    #[test]
    fn a_file_on_disk_is_read_or_refused_by_name() {
        let dir = std::env::temp_dir().join(format!("omnimod-teacher-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.json");
        std::fs::write(&good, builtin("lone-rank").unwrap().to_json()).unwrap();
        assert_eq!(read_file(&good).unwrap().id, "lone-rank");
        let bad = dir.join("bad.json");
        std::fs::write(&bad, "{\"version\": 1}").unwrap();
        let why = read_file(&bad).unwrap_err();
        assert!(why.contains("bad.json"), "{why}");
        assert!(
            read_file(&dir.join("missing.json"))
                .unwrap_err()
                .contains("cannot open")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
