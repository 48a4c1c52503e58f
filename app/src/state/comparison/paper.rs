//! What the paper reports: the RMSE between its multibody simulation and its
//! analytical model for each of its four routines.

use omnimod_sim::Preset;

/// The RMSE the paper reports between its multibody simulation and its analytical
/// model (mm, rad, mm/s, rad/s; its velocities are the world frame's `X_I`, `Y_I`
/// rates), by the names of `Rmse::NAMES`.
#[must_use]
pub fn paper_rmse(preset: Preset) -> Vec<(&'static str, f64)> {
    match preset {
        Preset::Paper1 => vec![
            ("x", 8.7312),
            ("y", 20.1492),
            ("theta", 0.0398),
            ("vx", 2.7257),
            ("vy", 3.7885),
            ("omega", 0.0305),
        ],
        // No velocity errors are reported for the second routine.
        Preset::Paper2 => vec![
            ("x", 72.55),
            ("y", 24.79),
            ("theta", 0.0541),
            ("omega", 0.0306),
        ],
        Preset::Paper3 => vec![
            ("x", 32.47),
            ("y", 57.74),
            ("theta", 0.13),
            ("vx", 8.67),
            ("vy", 11.91),
            ("omega", 0.027),
        ],
        // The paper's x and y values for the fourth routine repeat the third's
        // (32.47, 57.74) word for word, evidently a copying slip, so they are left out.
        Preset::Paper4 => vec![
            ("theta", 0.0364),
            ("vx", 3.6488),
            ("vy", 7.0566),
            ("omega", 0.0173),
        ],
    }
}

#[cfg(test)]
mod tests {
    use omnimod_sim::Rmse;

    use super::*;

    #[test]
    fn the_papers_values_are_those_it_reports() {
        let value = |p: Preset, name: &str| {
            paper_rmse(p)
                .into_iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| v)
        };
        let expected = [
            (Preset::Paper1, "x", 8.7312),
            (Preset::Paper1, "y", 20.1492),
            (Preset::Paper1, "vx", 2.7257),
            (Preset::Paper1, "vy", 3.7885),
            (Preset::Paper1, "omega", 0.0305),
            (Preset::Paper1, "theta", 0.0398),
            (Preset::Paper2, "x", 72.55),
            (Preset::Paper2, "y", 24.79),
            (Preset::Paper2, "omega", 0.0306),
            (Preset::Paper2, "theta", 0.0541),
            (Preset::Paper3, "x", 32.47),
            (Preset::Paper3, "y", 57.74),
            (Preset::Paper3, "vx", 8.67),
            (Preset::Paper3, "vy", 11.91),
            (Preset::Paper3, "omega", 0.027),
            (Preset::Paper3, "theta", 0.13),
            (Preset::Paper4, "vx", 3.6488),
            (Preset::Paper4, "vy", 7.0566),
            (Preset::Paper4, "omega", 0.0173),
            (Preset::Paper4, "theta", 0.0364),
        ];
        for (p, name, v) in expected {
            assert_eq!(value(p, name), Some(v), "{} {name}", p.name());
        }
        let count: usize = Preset::ALL.into_iter().map(|p| paper_rmse(p).len()).sum();
        assert_eq!(count, expected.len(), "nothing the paper does not report");
        assert_eq!(value(Preset::Paper4, "x"), None);
        assert_eq!(value(Preset::Paper2, "vx"), None);
        // Every name is one the table shows.
        let names = Rmse::NAMES;
        for p in Preset::ALL {
            assert!(paper_rmse(p).iter().all(|(n, _)| names.contains(n)));
        }
    }
}
