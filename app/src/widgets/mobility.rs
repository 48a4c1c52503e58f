//! What the Jacobian panel and the module designer both show of a robot's wheels:
//! a table of rows (J's or the sliding constraints'), and the robot's kind in words
//! with its degree of mobility, its sliding rows and the closure the model uses.

use egui::{RichText, Ui};
use omnimod_sim::glam::DVec3;
use omnimod_sim::{Closure, Mobility};

use super::format::{self, num};

/// A table of rows `(label, [vx, vy, omega] coefficients)` under the columns vx, vy, ω.
pub fn rows_table(ui: &mut Ui, id: &str, rows: impl IntoIterator<Item = (RichText, DVec3)>) {
    egui::Grid::new(id)
        .num_columns(4)
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            for name in ["vx", "vy", "ω"] {
                ui.strong(name);
            }
            ui.end_row();
            for (label, row) in rows {
                ui.label(label);
                for v in row.to_array() {
                    ui.monospace(format::signed(v, 4));
                }
                ui.end_row();
            }
        });
}

/// "rank J = 2" and the singular values.
pub fn rank_lines(ui: &mut Ui, m: &Mobility) {
    ui.label(format!("rank J = {}", m.rank));
    let sv: Vec<String> = m.singular_values.iter().map(|s| num(*s, 4)).collect();
    ui.label(format!("singular values: {}", sv.join(", ")));
}

/// The kind in words after `headline` ("Kind: "), the degree of mobility, the sliding
/// rows and the closure. `sliding_labels` names each sliding row (its fixed wheel).
pub fn kind_lines(
    ui: &mut Ui,
    id: &str,
    headline: &str,
    m: &Mobility,
    closure: &[Closure],
    sliding_labels: &[String],
) {
    let kind = m.kind();
    ui.label(RichText::new(format!("{headline}{}", kind.name())).strong());
    ui.label(format!("{}.", capitalised(kind.explanation())));
    ui.label(format!(
        "degree of mobility = 3 − rank of the sliding rows = 3 − {} = {}",
        m.sliding_rank,
        m.degree_of_mobility()
    ));
    if m.sliding_rows.is_empty() {
        ui.label("sliding rows: none (no fixed wheel)");
    } else {
        ui.label("sliding rows (a fixed wheel cannot slip along its axle: row · (vx, vy, ω) = 0):");
        let rows = m.sliding_rows.iter().enumerate().map(|(i, r)| {
            let label = sliding_labels
                .get(i)
                .cloned()
                .unwrap_or_else(|| format!("fixed {}", i + 1));
            (RichText::new(label), DVec3::from_array(*r))
        });
        rows_table(ui, id, rows);
    }
    ui.label(closure_words(m, closure));
}

/// Which closure the kinematic model uses and why, or that it needs none.
pub fn closure_words(m: &Mobility, closure: &[Closure]) -> String {
    if closure.is_empty() {
        return "closure: none; the wheels and the sliding rows fix every twist".to_owned();
    }
    let fixed = 3 - closure.len();
    let equations: Vec<&str> = closure.iter().map(|c| c.equation()).collect();
    let why = if m.sliding_rank > 0 {
        "J and the sliding rows together"
    } else {
        "J"
    };
    format!(
        "closure: {}. {why} fix only {fixed} of the 3 directions of motion, so the \
         kinematic model adds {}: a direction no wheel drives stays still, as friction holds it",
        equations.join(" and "),
        if closure.len() == 1 {
            "this equation"
        } else {
            "these equations, in this order"
        }
    )
}

fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{Chain, Kinematics, ModuleType};

    use super::*;

    #[test]
    fn the_closure_is_named_with_its_reason() -> Result<(), omnimod_sim::ModelError> {
        let lone = Kinematics::new(Chain::with_types(&[ModuleType::I])?);
        let words = closure_words(&lone.mobility(), lone.closure());
        assert!(
            words.starts_with("closure: vy = 0 (no lateral slip at R)"),
            "{words}"
        );
        assert!(words.contains("fix only 2 of the 3"), "{words}");
        let pair = Kinematics::new(Chain::with_types(&[ModuleType::I, ModuleType::II])?);
        assert!(closure_words(&pair.mobility(), pair.closure()).starts_with("closure: none"));
        Ok(())
    }
}
