//! Stars: the checker's stars for a pass, less what the help cost.

/// The rule, as the exercise panel and the README state it.
pub const STARS_RULE: &str = "3 stars on the first try without hints; each hint shown costs a star, and so do the second and the third try; a pass always earns at least 1 star, and none once the answer was shown.";

/// Stars for a pass the checker gave `checked` stars (0 for a fail), on try `tries`
/// (1 for the first) with `hints` hints shown.
#[must_use]
pub fn stars(checked: u8, tries: u32, hints: usize) -> u8 {
    if checked == 0 {
        return 0;
    }
    let retries = tries.saturating_sub(1).min(2);
    let cost = u32::try_from(hints)
        .unwrap_or(u32::MAX)
        .saturating_add(retries);
    let left = u32::from(checked).saturating_sub(cost).max(1);
    u8::try_from(left).unwrap_or(1)
}

#[cfg(test)]
mod tests {
    use super::stars;

    #[test]
    fn stars_drop_with_hints_and_tries_but_a_pass_keeps_one() {
        assert_eq!(stars(3, 1, 0), 3);
        assert_eq!(stars(3, 1, 1), 2);
        assert_eq!(stars(3, 2, 0), 2);
        assert_eq!(stars(3, 3, 0), 1);
        assert_eq!(stars(3, 9, 0), 1);
        assert_eq!(stars(3, 1, 7), 1);
        assert_eq!(stars(2, 1, 0), 2);
        assert_eq!(stars(0, 1, 0), 0);
    }
}
