//! Numbers as a student should read them, and the line standing for a hidden one.

use omnimod_sim::Twist;

/// `v` with `decimals` places, never "-0.000": rounding noise such as -1e-17
/// would otherwise look like a meaningful negative value.
pub fn num(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
        _ => s,
    }
}

/// A signed number for tables, so columns of mixed signs line up.
pub fn signed(v: f64, decimals: usize) -> String {
    let s = num(v, decimals);
    if s.starts_with('-') {
        s
    } else {
        format!("+{s}")
    }
}

/// "(a, b, c)".
pub fn tuple(values: &[f64], decimals: usize) -> String {
    let parts: Vec<String> = values.iter().map(|v| num(*v, decimals)).collect();
    format!("({})", parts.join(", "))
}

pub fn twist(t: Twist) -> String {
    format!(
        "vx = {} mm/s, vy = {} mm/s, ω = {} rad/s",
        num(t.vx, 1),
        num(t.vy, 1),
        num(t.omega, 3)
    )
}

pub fn rpm(rad_per_s: f64) -> f64 {
    rad_per_s * 60.0 / std::f64::consts::TAU
}

/// What stands in place of a part an exercise hides, because it gives the answer away.
pub fn hidden_line(panel: omnimod_sim::exercise::Panel) -> String {
    format!("Hidden during this exercise: {}.", panel.describe())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_zero_is_plain_zero() {
        assert_eq!(num(-1e-17, 3), "0.000");
        assert_eq!(num(-0.5, 1), "-0.5");
        assert_eq!(signed(-1e-17, 2), "+0.00");
        assert_eq!(tuple(&[0.0, -0.0, 1.0], 1), "(0.0, 0.0, 1.0)");
    }

    #[test]
    fn an_empty_routine_lasted_minus_zero_seconds() {
        // The length of no segments: a sum of nothing is -0.0.
        let none: f64 = std::iter::empty::<f64>().sum();
        assert_eq!(format!("{none:.2}"), "-0.00");
        assert_eq!(num(none, 2), "0.00");
        assert_eq!(num(-0.004, 2), "0.00");
        assert_eq!(num(-0.005, 2), "-0.01");
    }
}
