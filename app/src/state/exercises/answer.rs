//! A typed answer to a question: "2", "1, -1, 1, -1" or "II, I".

use omnimod_sim::ModuleType;
use omnimod_sim::exercise::Answer;

/// The most values an answer may hold: a chain's wheels at most (64 modules, 2 each).
pub const MAX_VALUES: usize = 2 * omnimod_sim::MAX_MODULES;

/// The answer in `text`, or one line saying what is wrong with it.
///
/// Values are separated by commas, semicolons or spaces. One number is a
/// number; several are a list; module types (I, II) are a chain, front first.
pub fn parse(text: &str) -> Result<Answer, String> {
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
    if values
        .iter()
        .all(|v| v.chars().all(|c| c.eq_ignore_ascii_case(&'i')))
    {
        let chain = values
            .iter()
            .map(|v| module_type(v))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Answer::Chain(chain));
    }
    let mut numbers = Vec::with_capacity(values.len());
    for v in &values {
        numbers.push(number(v)?);
    }
    Ok(match numbers.as_slice() {
        [one] => Answer::Number(*one),
        _ => Answer::Numbers(numbers),
    })
}

fn module_type(v: &str) -> Result<ModuleType, String> {
    match v.to_ascii_uppercase().as_str() {
        "I" => Ok(ModuleType::I),
        "II" => Ok(ModuleType::II),
        _ => Err(format!(
            "'{}' is not a module type: write I or II",
            shorten(v)
        )),
    }
}

fn number(v: &str) -> Result<f64, String> {
    let looks_numeric = v
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'));
    match v.parse::<f64>() {
        // "inf" and "NaN" parse, but no question has them as its answer.
        Ok(x) if looks_numeric && x.is_finite() => Ok(x),
        _ if v.chars().all(|c| c.eq_ignore_ascii_case(&'i')) => Err(format!(
            "'{}': write either numbers or module types (I, II), not both",
            shorten(v)
        )),
        _ => Err(format!(
            "'{}' is neither a number nor a module type (I or II)",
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
        Answer::Chain(c) => c.iter().map(|m| m.name()).collect::<Vec<_>>().join(", "),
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
        assert_eq!(
            parse("II, I"),
            Ok(Answer::Chain(vec![ModuleType::II, ModuleType::I]))
        );
        assert_eq!(
            parse("ii i"),
            Ok(Answer::Chain(vec![ModuleType::II, ModuleType::I]))
        );
        assert_eq!(parse("1e2"), Ok(Answer::Number(100.0)));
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
            Answer::Chain(vec![ModuleType::II, ModuleType::I]),
        ] {
            let text = format(&answer);
            assert_eq!(parse(&text), Ok(answer), "{text}");
        }
        assert_eq!(format(&Answer::Number(2.0)), "2");
    }
}
