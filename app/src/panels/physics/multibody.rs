//! The multibody model's own parameters in the physics panel: its step, the solver's
//! substeps and passes, the rollers' bearing friction, the coupling pin's free play and
//! how many rollers of a wheel are bodies. The
//! sliders' ranges are the ones the floor accepts (`MultibodyParams::fields`).

use egui::{Slider, Ui};
use omnimod_sim::MultibodyParams;

use super::knob;

/// What the multibody model is, in one line.
pub const WHAT_IT_IS: &str = "Multibody: every chassis, wheel and roller is a body; the wheel \
     loads and the chassis's tilt come from the dynamics. The slowest model.";

/// The range a field of `MultibodyParams` admits, by its name in files.
fn range(name: &str) -> (f64, f64) {
    MultibodyParams::default()
        .fields()
        .iter()
        .find(|f| f.0 == name)
        .map_or((0.0, 1.0), |f| (f.2, f.3))
}

pub(super) fn show(ui: &mut Ui, p: &mut MultibodyParams) {
    ui.strong("Multibody model");
    egui::Grid::new("physics_multibody")
        .num_columns(2)
        .show(ui, |ui| {
            // Typed and shown in ms: a step of 0.001 s reads better as 1 ms.
            let (lo, hi) = range("dt");
            let mut ms = p.dt * 1000.0;
            knob(
                ui,
                "Time step",
                Slider::new(&mut ms, lo * 1000.0..=hi * 1000.0)
                    .logarithmic(true)
                    .suffix(" ms"),
                "The multibody model's fixed step. A shorter step is more accurate (roller \
                 impacts, stiff couplings) and slower: the app shows when it cannot keep \
                 up with real time.",
            );
            // Only a moved slider writes the step back: ms -> s is not exact.
            if (ms - p.dt * 1000.0).abs() > 1e-9 {
                p.dt = ms / 1000.0;
            }
            let (lo, hi) = range("solver_iterations");
            knob(
                ui,
                "Solver iterations",
                Slider::new(&mut p.solver_iterations, lo..=hi)
                    .step_by(1.0)
                    .fixed_decimals(0),
                "How many substeps a step is solved in: shorter substeps hold the couplings \
                 and rollers tighter, and cost time.",
            );
            let (lo, hi) = range("pgs_iterations");
            knob(
                ui,
                "Solver passes",
                Slider::new(&mut p.pgs_iterations, lo..=hi)
                    .step_by(1.0)
                    .fixed_decimals(0),
                "How many times each substep the solver goes over the contacts and joints: \
                 more passes solve them more exactly, and cost time.",
            );
            let (lo, hi) = range("roller_bearing_friction");
            knob(
                ui,
                "Roller bearing friction",
                Slider::new(&mut p.roller_bearing_friction, lo..=hi).suffix(" N mm"),
                "Friction torque in each roller's bearing: it resists the rollers turning, \
                 so a strafe (rollers spinning) costs more than a forward drive.",
            );
            let (lo, hi) = range("pin_play");
            knob(
                ui,
                "Pin play",
                Slider::new(&mut p.pin_play, lo..=hi).suffix(" mm"),
                "Radial free play of the coupling pin in its hole: the modules of a chain \
                 shift against each other by this much before the pin takes the load.",
            );
            let (lo, hi) = range("active_rollers");
            knob(
                ui,
                "Rollers as bodies",
                Slider::new(&mut p.active_rollers, lo..=hi)
                    .step_by(1.0)
                    .fixed_decimals(0),
                "How many rollers of each wheel, those nearest the floor, are solved as \
                 bodies; the others turn with their hub until they come down. A wheel's \
                 roller count or more makes every roller a body, at about twice the cost.",
            );
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_slider_range_is_the_floors() {
        let fields = MultibodyParams::default().fields();
        for (name, _, lo, hi, _) in fields {
            assert_eq!(range(name), (lo, hi), "{name}");
        }
        // The step's slider, in ms, spans 0.1 to 5 ms.
        assert_eq!(range("dt"), (1e-4, 0.005));
    }
}
