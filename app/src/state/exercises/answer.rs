//! A typed answer to a question: "2", "1, -1, 1, -1", "II, I" or "omni-x, omni".

use omnimod_sim::ModuleType;
use omnimod_sim::design::GALLERY;
use omnimod_sim::exercise::Answer;

/// The most values an answer may hold: a chain's wheels at most (64 modules, 2 each).
pub const MAX_VALUES: usize = 2 * omnimod_sim::MAX_MODULES;

/// The answer in `text`, or one line saying what is wrong with it.
///
/// Values are separated by commas, semicolons or spaces. One number is a
/// number; several are a list; module names (I, II or a gallery design's, such as
/// omni-x, in any case) are a chain, front first.
pub fn parse(text: &str) -> Result<Answer, String> {
    parse_naming(text, &[])
}

/// As `parse`, where a chain may also name `designs` (an exercise's own).
pub fn parse_naming(text: &str, designs: &[String]) -> Result<Answer, String> {
    let values: Vec<&str> = text
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .collect();
    if values.is_empty() {
        return Err("type an answer first".to_owned());
    }
    if values.len() > MAX_VALUES {
        return Err(format!(
            "the answer has {} values; at most {MAX_VALUES}",
            values.len()
        ));
    }
    // "1" and "2" also name module types; as an answer they are numbers.
    if values.iter().all(|v| is_module(v, designs)) {
        let chain = values
            .iter()
            .map(|v| module_name(v, designs))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Answer::Chain(chain));
    }
    let mut numbers = Vec::with_capacity(values.len());
    for v in &values {
        numbers.push(number(v, designs)?);
    }
    Ok(match numbers.as_slice() {
        [one] => Answer::Number(*one),
        _ => Answer::Numbers(numbers),
    })
}

/// A design's name (not I or II) as the gallery or `designs` spells it.
fn design_name<'a>(v: &str, designs: &'a [String]) -> Option<&'a str> {
    GALLERY[2..]
        .iter()
        .copied()
        .chain(designs.iter().map(String::as_str))
        .find(|g| g.eq_ignore_ascii_case(v))
}

/// Whether `v` is meant as a module: a run of i's (I, II, or a mistyped III) or a
/// design's name.
fn is_module(v: &str, designs: &[String]) -> bool {
    v.chars().all(|c| c.eq_ignore_ascii_case(&'i')) || design_name(v, designs).is_some()
}

fn module_name(v: &str, designs: &[String]) -> Result<String, String> {
    if let Some(name) = design_name(v, designs) {
        return Ok(name.to_owned());
    }
    match v.to_ascii_uppercase().as_str() {
        "I" => Ok(ModuleType::I.name().to_owned()),
        "II" => Ok(ModuleType::II.name().to_owned()),
        _ => Err(format!(
            "'{}' is not a module type: write I or II",
            shorten(v)
        )),
    }
}

fn number(v: &str, designs: &[String]) -> Result<f64, String> {
    let looks_numeric = v
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'));
    match v.parse::<f64>() {
        // "inf" and "NaN" parse, but no question has them as its answer.
        Ok(x) if looks_numeric && x.is_finite() => Ok(x),
        _ if is_module(v, designs) => Err(format!(
            "'{}': write either numbers or modules (I, II, ...), not both",
            shorten(v)
        )),
        _ => Err(format!(
            "'{}' is neither a number nor a module (I, II or a design of the gallery)",
            shorten(v)
        )),
    }
}

/// The answer as a student would type it, for "Show answer".
pub fn format(answer: &Answer) -> String {
    match answer {
        Answer::Number(v) => number_text(*v),
        Answer::Numbers(v) => v
            .iter()
            .map(|x| number_text(*x))
            .collect::<Vec<_>>()
            .join(", "),
        Answer::Chain(c) => c.join(", "),
    }
}

fn number_text(v: f64) -> String {
    // Rust's shortest round-trip form: "2" for 2.0 would read back as 2 anyway.
    format!("{v}")
}

/// Keeps a message readable when a whole paragraph was typed as one value.
fn shorten(s: &str) -> String {
    omnimod_sim::text::one_line_within(s, 20)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_number_several_numbers_and_a_chain() {
        assert_eq!(parse("2"), Ok(Answer::Number(2.0)));
        assert_eq!(parse("  66.5 "), Ok(Answer::Number(66.5)));
        assert_eq!(
            parse("1, -1, 1, -1"),
            Ok(Answer::Numbers(vec![1.0, -1.0, 1.0, -1.0]))
        );
        assert_eq!(
            parse("-2.4176 -2.4176;-2.4176,  -2.4176"),
            Ok(Answer::Numbers(vec![-2.4176; 4]))
        );
        assert_eq!(parse("II, I"), Ok(Answer::Chain(chain(&["II", "I"]))));
        assert_eq!(parse("ii i"), Ok(Answer::Chain(chain(&["II", "I"]))));
        assert_eq!(parse("1e2"), Ok(Answer::Number(100.0)));
        // Designs by their gallery names, in any case, as the gallery spells them.
        assert_eq!(
            parse("omni-x, Omni-X;OMNI"),
            Ok(Answer::Chain(chain(&["omni-x", "omni-x", "omni"])))
        );
        assert_eq!(
            parse("differential ii"),
            Ok(Answer::Chain(chain(&["differential", "II"])))
        );
        // An exercise's own designs, where it names them.
        let own = chain(&["omni-side"]);
        assert_eq!(
            parse_naming("Omni-Side, omni", &own),
            Ok(Answer::Chain(chain(&["omni-side", "omni"])))
        );
        assert!(parse("omni-side, omni").is_err());
    }

    fn chain(names: &[&str]) -> Vec<String> {
        names.iter().map(|n| (*n).to_owned()).collect()
    }

    #[test]
    fn bad_answers_say_why() {
        let why = |t: &str| parse(t).err().unwrap_or_default();
        assert!(why("").contains("type an answer"));
        assert!(why(" , ;").contains("type an answer"));
        assert!(
            why("two").contains("'two' is neither a number"),
            "{}",
            why("two")
        );
        assert!(why("1, II").contains("not both"), "{}", why("1, II"));
        assert!(why("omni-x 2").contains("not both"), "{}", why("omni-x 2"));
        assert!(
            why("omni-y").contains("'omni-y' is neither a number nor a module"),
            "{}",
            why("omni-y")
        );
        assert!(
            why("III").contains("'III' is not a module type"),
            "{}",
            why("III")
        );
        assert!(why("inf").contains("neither"), "{}", why("inf"));
        assert!(why("NaN").contains("neither"));
        assert!(why("1e999").contains("neither"));
        assert!(why("1, nine").contains("neither"), "{}", why("1, nine"));
        assert!(why(&"1 ".repeat(MAX_VALUES + 1)).contains("at most"));
        assert!(why(&"x".repeat(10_000)).len() < 120);
    }

    #[test]
    fn a_formatted_answer_reads_back() {
        for answer in [
            Answer::Number(2.0),
            Answer::Number(29.1),
            Answer::Numbers(vec![-1.0, 1.0, 1.0, -1.0]),
            Answer::Numbers(vec![100.0, 0.0, 0.2]),
            Answer::Chain(chain(&["II", "I"])),
            Answer::Chain(chain(&["omni-x", "omni", "omni-x"])),
        ] {
            let text = format(&answer);
            assert_eq!(parse(&text), Ok(answer), "{text}");
        }
        assert_eq!(format(&Answer::Number(2.0)), "2");
    }

    #[test]
    fn every_builtin_answer_key_typed_as_show_answer_types_it_reads_back() {
        for e in omnimod_sim::exercise::builtins() {
            for k in [0, 1, 2, 3, 50, 99] {
                let v = e.variant(k).unwrap_or_else(|err| panic!("{}: {err}", e.id));
                let own: Vec<String> = v.designs().into_iter().map(|d| d.name).collect();
                if let Some(answer) = &v.solution.answer {
                    let text = format(answer);
                    assert_eq!(
                        parse_naming(&text, &own).as_ref(),
                        Ok(answer),
                        "{} variant {k}: {text}",
                        e.id
                    );
                }
            }
        }
    }
}
