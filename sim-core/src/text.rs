//! Text that goes into a one-line message.

/// Most characters of user text a message echoes: a pasted megabyte is not a message.
pub const ECHO_CHARS: usize = 200;

/// `s` fit for a one-line message: control characters escaped (`\n`, `\u{1b}`) and
/// at most [`ECHO_CHARS`] characters, with `...` where it was cut. Every error that
/// echoes user text (a file's contents, an argument, a path) goes through it.
#[must_use]
pub fn one_line(s: &str) -> String {
    one_line_within(s, ECHO_CHARS)
}

/// [`one_line`] with at most `max_chars` characters of `s`: for a message that
/// quotes several texts or must stay short (a command line's error).
#[must_use]
pub fn one_line_within(s: &str, max_chars: usize) -> String {
    let mut out = String::new();
    for c in s.chars().take(max_chars) {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    if s.chars().nth(max_chars).is_some() {
        out.push_str("...");
    }
    out
}

/// A number as a refusal quotes it: `1e300` rather than its 301 digits, `1e-7` rather
/// than `0.0000001`; any other exactly as given.
#[must_use]
pub fn quoted_number(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-4..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A number as a person writes it: at most three decimals, no trailing zeros
/// (`2`, `0.5`, `3.142`), and `inf` or `NaN` as they are.
#[must_use]
pub fn short_number(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_long_text_is_cut() {
        assert_eq!(one_line("I\nX\t\u{1b}[2J"), "I\\nX\\t\\u{1b}[2J");
        assert_eq!(one_line("héllo 'x'"), "héllo 'x'");
        let long = "a".repeat(ECHO_CHARS + 1);
        let cut = one_line(&long);
        assert_eq!(cut.len(), ECHO_CHARS + 3);
        assert!(cut.ends_with("..."));
        assert_eq!(one_line(&long[1..]), long[1..]);
        assert_eq!(one_line_within("abcdef", 3), "abc...");
        assert_eq!(one_line_within("abc", 3), "abc");
    }
}
