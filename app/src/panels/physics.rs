//! The "Physics" panel: which model moves the robots (kinematic, contact or
//! multibody), and the parameters a student varies to see why the real robot leaves
//! the paper's path.

mod multibody;

use egui::{Slider, SliderClamping, Ui};
use omnimod_sim::{ContactParams, DockingParams, FloorParams, Model, MultibodyParams};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;

/// The model switch and the parameters, in a section the student opens.
#[derive(Debug, Default)]
pub struct PhysicsPanel {
    /// Why the last change was refused (it changed nothing), until one is accepted.
    refused: Option<String>,
}

impl View for PhysicsPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let mut model = state.world().model();
        let mut params = *state.world().params();
        let refused = &mut self.refused;
        let changed = egui::CollapsingHeader::new("Physics: model and parameters")
            .id_salt("physics")
            .show(ui, |ui| show(ui, &mut model, &mut params, refused))
            .body_returned
            .unwrap_or(false);
        if changed {
            commands.push(Command::SetPhysics(Box::new((model, params))));
        }
    }
}

/// A named set of physical parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PhysicsPreset {
    /// The prototype: 30 rpm motors, the default couplings and docking tolerances.
    Prototype,
    /// The motors the paper's multibody simulation evidently had (120 rpm).
    PaperComparison,
    /// No slip, no free play, strong motors: the contact model tracks the kinematic one.
    Ideal,
    /// What the multibody model was fitted to on the paper's routines 1 and 2.
    Identified,
}

impl PhysicsPreset {
    pub const ALL: [Self; 4] = [
        Self::Prototype,
        Self::PaperComparison,
        Self::Ideal,
        Self::Identified,
    ];

    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Prototype => "Prototype",
            Self::PaperComparison => "Paper comparison",
            Self::Ideal => "Ideal",
            Self::Identified => "Identified (multibody)",
        }
    }

    fn hover(self) -> &'static str {
        match self {
            Self::Prototype => {
                "The prototype as built: 30 rpm motors of 2 kg cm, 1.5 deg of backlash, \
                 and the default docking tolerances."
            }
            Self::PaperComparison => {
                "The paper's multibody comparison: the prototype with 120 rpm motors, \
                 since its routines need wheels of up to 84 rpm."
            }
            Self::Ideal => {
                "The ideal limit: rollers that never slip, stiff couplings without free \
                 play, strong motors. The contact model then follows the kinematic one."
            }
            Self::Identified => {
                "The values the multibody model was fitted to on the paper's routines 1 \
                 and 2: floor friction 0.3, motors of 2.375 kg cm and 96 rpm, roller \
                 bearings of 0.67 N mm. The command line's comparison uses them too."
            }
        }
    }
}

/// Applies a preset. Only the contact parameters change, with the docking tolerances
/// and the rollers' bearings and pin play for the prototype, and the bearings for the
/// identified values; the geometry, latch, rollers and solver settings are kept.
pub fn preset(params: &mut FloorParams, which: PhysicsPreset) {
    match which {
        PhysicsPreset::Prototype => {
            params.contact = ContactParams::default();
            params.docking = DockingParams::default();
            // The robot's own values; the step and solver settings stay as set.
            let built = MultibodyParams::default();
            params.multibody.roller_bearing_friction = built.roller_bearing_friction;
            params.multibody.pin_play = built.pin_play;
        }
        PhysicsPreset::PaperComparison => params.contact = ContactParams::paper_comparison(),
        PhysicsPreset::Ideal => params.contact = ContactParams::ideal(),
        PhysicsPreset::Identified => {
            params.contact = ContactParams::multibody_comparison();
            params.multibody = MultibodyParams::paper_comparison();
        }
    }
}

/// Shows the panel; true when the model or any parameter changed. A change the floor
/// would refuse is undone here and `refused` says why, in the panel, until a change
/// is accepted.
fn show(
    ui: &mut Ui,
    model: &mut Model,
    params: &mut FloorParams,
    refused: &mut Option<String>,
) -> bool {
    let model_before = *model;
    let before = *params;

    model_switch(ui, model);
    ui.add_space(6.0);
    ui.horizontal_wrapped(|ui| {
        ui.label("Presets:");
        for which in PhysicsPreset::ALL {
            if ui
                .button(which.label())
                .on_hover_text(which.hover())
                .clicked()
            {
                preset(params, which);
            }
        }
    });
    if *model == Model::Kinematic {
        ui.label(
            "The kinematic model ignores these parameters; they act in the contact \
             and multibody models and in the comparison with the paper.",
        );
    }
    ui.add_space(6.0);
    contact(ui, params);
    if *model == Model::Multibody {
        ui.add_space(6.0);
        multibody::show(ui, &mut params.multibody);
    }
    ui.add_space(6.0);
    docking(ui, params);
    if let Some(why) = refused.as_deref() {
        ui.colored_label(ui.visuals().error_fg_color, format!("Not changed: {why}."));
    }

    let model_changed = *model != model_before;
    if *params == before {
        return model_changed;
    }
    // The sliders keep to admissible ranges, but a typed value or a value from a
    // file must not leave the floor with parameters `Floor::new` would refuse.
    match admissible(params) {
        Ok(()) => {
            *refused = None;
            true
        }
        Err(why) => {
            *params = before;
            *refused = Some(why);
            model_changed
        }
    }
}

fn model_switch(ui: &mut Ui, model: &mut Model) {
    ui.horizontal(|ui| {
        ui.label("Model:");
        ui.selectable_value(model, Model::Kinematic, "Kinematic")
            .on_hover_text(
                "The paper's ideal model: the wheels never slip and a chain is rigid, \
                 so the robot does exactly what the Jacobian says.",
            );
        ui.selectable_value(model, Model::Contact, "Contact")
            .on_hover_text(
                "Bodies with mass and inertia on rollers with friction, motors with a \
                 torque-speed line, and backlash between the modules: the robot as built.",
            );
        ui.selectable_value(model, Model::Multibody, "Multibody")
            .on_hover_text(multibody::WHAT_IT_IS);
    });
    if *model == Model::Multibody {
        ui.label(multibody::WHAT_IT_IS);
    }
}

fn contact(ui: &mut Ui, params: &mut FloorParams) {
    ui.strong("Wheels, motors and couplings");
    let c = &mut params.contact;
    egui::Grid::new("physics_contact")
        .num_columns(2)
        .show(ui, |ui| {
            knob(
                ui,
                "Roller friction (mu)",
                Slider::new(&mut c.friction, 0.05..=20.0).logarithmic(true),
                "Coulomb friction of a roller against the floor along its axle. Low \
                 friction lets the wheels slip when they fight or when the motors pull hard.",
            );
            knob(
                ui,
                "Roller resistance",
                Slider::new(&mut c.roller_resistance, 0.0..=0.5),
                "How much a roller resists spinning, as a fraction of its load: it drags \
                 the robot whenever the rollers turn, as in a strafe.",
            );
            knob(
                ui,
                "Caster resistance",
                Slider::new(&mut c.caster_resistance, 0.0..=0.5),
                "Rolling resistance of the spherical caster, a fraction of its load: it \
                 brakes a lone module, whose caster touches the floor.",
            );
            knob(
                ui,
                "Backlash",
                Slider::new(&mut c.backlash, 0.0..=10.0).suffix(" deg"),
                "Free play of a coupling in rotation: docked modules can turn against \
                 each other by this much before the coupling pushes back.",
            );
            knob(
                ui,
                "Coupling stiffness",
                Slider::new(&mut c.joint_stiffness, 1.0..=2000.0)
                    .logarithmic(true)
                    .suffix(" N/mm"),
                "Stiffness of a coupling at its pin: a soft coupling lets the modules \
                 of a chain move apart a little under load.",
            );
            knob(
                ui,
                "Motor no-load speed",
                Slider::new(&mut c.motor_no_load_rpm, 5.0..=1000.0)
                    .logarithmic(true)
                    .suffix(" rpm"),
                "Fastest a free motor turns. A wheel asked for more falls behind, and \
                 the robot turns or drifts where the paper's model goes straight.",
            );
            knob(
                ui,
                "Motor stall torque",
                Slider::new(&mut c.motor_stall_torque, 0.1..=50.0)
                    .logarithmic(true)
                    .suffix(" kg cm"),
                "Torque of a motor held still. Between stall and no-load speed the torque \
                 falls on a straight line: a weak motor slows under load.",
            );
            knob(
                ui,
                "Roller ripple",
                Slider::new(&mut c.roller_ripple, 0.0..=2.0).suffix(" mm"),
                "How much the rolling radius dips between two rollers: the knock of each \
                 roller meeting the floor.",
            );
            knob(
                ui,
                "Rollers per wheel",
                Slider::new(&mut params.rollers.count, 4..=16),
                "Number of rollers around each wheel: fewer rollers make a bumpier ride \
                 and spin faster.",
            );
            knob(
                ui,
                "Caster lift s",
                Slider::new(&mut params.latch.lift, 2.0..=30.0).suffix(" mm"),
                "How far the latch arm lifts the caster off the floor when a coupling \
                 locks (the paper's s).",
            );
        });
}

fn docking(ui: &mut Ui, params: &mut FloorParams) {
    ui.strong("Docking");
    let d = &mut params.docking;
    egui::Grid::new("physics_docking")
        .num_columns(2)
        .show(ui, |ui| {
            knob(
                ui,
                "Heading tolerance",
                Slider::new(&mut d.heading, 0.5..=30.0).suffix(" deg"),
                "Largest heading difference between two modules that still dock.",
            );
            knob(
                ui,
                "Lateral tolerance",
                Slider::new(&mut d.lateral, 0.5..=30.0).suffix(" mm"),
                "Largest sideways offset of the male connector from the female one that \
                 the lead-in cone still catches.",
            );
            knob(
                ui,
                "Gap tolerance",
                Slider::new(&mut d.gap, 1.0..=100.0).suffix(" mm"),
                "Largest distance between the connectors at which docking may start.",
            );
            knob(
                ui,
                "Approach speed",
                Slider::new(&mut d.approach_speed, 10.0..=1000.0)
                    .logarithmic(true)
                    .suffix(" mm/s"),
                "Fastest closing speed the connectors take without bouncing off.",
            );
            knob(
                ui,
                "Servo speed",
                Slider::new(&mut d.servo_speed, 5.0..=720.0)
                    .logarithmic(true)
                    .suffix(" deg/s"),
                "How fast the latch servo turns its arm: a slow servo takes longer to \
                 lock and to lift the caster.",
            );
        });
}

/// One labelled slider. Values outside the slider's range (from a preset or a file)
/// are kept until the student moves it: clamping them would change the run unasked.
pub(super) fn knob(ui: &mut Ui, label: &str, slider: Slider<'_>, hover: &str) {
    let name = ui.label(label).on_hover_text(hover);
    // The label names the slider too, for a screen reader (and the UI tests).
    ui.add(slider.clamping(SliderClamping::Edits))
        .labelled_by(name.id)
        .on_hover_text(hover);
    ui.end_row();
}

/// What `Floor::new` accepts, and a latch and rollers that still make a wheel; or
/// why not, naming the value.
fn admissible(params: &FloorParams) -> Result<(), String> {
    params.validate().map_err(|e| e.to_string())?;
    if params.rollers.count == 0 {
        return Err("a wheel needs at least one roller".to_owned());
    }
    if !(params.latch.lift.is_finite() && params.latch.lift > 0.0) {
        return Err(format!(
            "the caster lift must be above 0 mm, got {}",
            params.latch.lift
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable;

    use super::*;

    #[test]
    fn every_preset_is_admissible_and_sets_its_parameters() {
        let docking = DockingParams {
            gap: 40.0,
            ..DockingParams::default()
        };
        let mut params = FloorParams {
            contact: ContactParams {
                backlash: 7.0,
                ..ContactParams::default()
            },
            docking,
            ..FloorParams::default()
        };
        params.rollers.count = 6;

        preset(&mut params, PhysicsPreset::Ideal);
        assert!(admissible(&params).is_ok());
        assert_eq!(params.contact, ContactParams::ideal());
        assert_eq!(params.docking, docking, "docking kept");

        preset(&mut params, PhysicsPreset::PaperComparison);
        assert!(admissible(&params).is_ok());
        assert_eq!(params.contact, ContactParams::paper_comparison());
        assert_eq!(params.docking, docking, "docking kept");

        preset(&mut params, PhysicsPreset::Identified);
        assert!(admissible(&params).is_ok());
        assert_eq!(params.contact, ContactParams::multibody_comparison());
        assert_eq!(params.multibody, MultibodyParams::paper_comparison());
        assert_eq!(params.docking, docking, "docking kept");

        preset(&mut params, PhysicsPreset::Prototype);
        assert!(admissible(&params).is_ok());
        assert_eq!(params.contact, ContactParams::default());
        assert_eq!(params.multibody, MultibodyParams::default());
        assert_eq!(params.docking, DockingParams::default());
        assert_eq!(params.rollers.count, 6, "rollers kept");
    }

    #[test]
    fn an_inadmissible_value_is_noticed() {
        let mut params = FloorParams::default();
        assert!(admissible(&params).is_ok());
        params.contact.friction = 0.0;
        assert!(admissible(&params).is_err());
        params.contact.friction = 0.8;
        params.docking.heading = f64::NAN;
        assert!(admissible(&params).is_err());
    }

    type State = (Model, FloorParams, bool, Option<String>);

    fn harness(model: Model, params: FloorParams) -> egui_kittest::Harness<'static, State> {
        let mut harness = egui_kittest::Harness::new_ui_state(
            |ui, state: &mut State| {
                state.2 |= show(ui, &mut state.0, &mut state.1, &mut state.3);
            },
            (model, params, false, None),
        );
        harness.run();
        harness
    }

    #[test]
    fn the_buttons_apply_presets_and_report_the_change() {
        let mut harness = harness(Model::Kinematic, FloorParams::default());
        assert!(!harness.state().2, "showing the panel changes nothing");
        assert_eq!(harness.state().1, FloorParams::default());

        harness.get_by_label("Ideal").click();
        harness.run();
        assert!(harness.state().2);
        // The ideal motors lie outside no slider's range, and nothing clamps them either.
        assert_eq!(harness.state().1.contact, ContactParams::ideal());

        harness.state_mut().2 = false;
        harness.get_by_label("Contact").click();
        harness.run();
        assert_eq!(harness.state().0, Model::Contact);
        assert!(harness.state().2);
    }

    #[test]
    fn the_multibody_model_is_offered_with_its_own_parameters() {
        let mut harness = harness(Model::Kinematic, FloorParams::default());
        assert!(harness.query_by_label("Solver iterations").is_none());
        harness.get_by_label("Multibody").click();
        harness.run();
        assert_eq!(harness.state().0, Model::Multibody);
        assert!(harness.state().2);
        assert!(
            harness
                .query_by_label_contains("every chassis, wheel and roller is a body")
                .is_some()
        );
        // Its sliders, named by their labels, set its parameters within their ranges.
        harness.state_mut().2 = false;
        for (name, value) in [
            ("Solver iterations", 8.0),
            ("Solver passes", 4.0),
            ("Rollers as bodies", 100.0),
            ("Time step", 0.5),
            ("Roller bearing friction", 2.0),
            ("Pin play", 0.5),
            // Past the floor's range: the slider keeps to it.
            ("Pin play", 9.0),
        ] {
            harness
                .get_by_role_and_label(Role::Slider, name)
                .set_value_accesskit(value);
            harness.run();
        }
        let p = harness.state().1.multibody;
        assert!(harness.state().2);
        assert!((p.solver_iterations - 8.0).abs() < 1e-12);
        assert!((p.pgs_iterations - 4.0).abs() < 1e-12);
        assert!(
            (p.active_rollers - 100.0).abs() < 1e-12,
            "every roller a body"
        );
        assert!((p.dt - 0.0005).abs() < 1e-12, "{}", p.dt);
        assert!((p.roller_bearing_friction - 2.0).abs() < 1e-12);
        assert!((p.pin_play - 3.0).abs() < 1e-12, "clamped to 3 mm");
        assert!(admissible(&harness.state().1).is_ok());
    }

    #[test]
    fn a_change_the_floor_would_refuse_changes_nothing_and_says_why() {
        // A step no slider gives (a hand-made value): any change is then refused.
        let mut bad = FloorParams::default();
        bad.multibody.dt = 0.5;
        let mut harness = harness(Model::Multibody, bad);
        harness.get_by_label("Ideal").click();
        harness.run();
        assert!(!harness.state().2, "nothing changed");
        assert_eq!(harness.state().1, bad);
        let why = harness.state().3.clone().unwrap_or_default();
        assert!(why.contains("dt") && why.contains("0.005"), "{why}");
        harness.run();
        assert!(
            harness
                .query_by_label_contains("Not changed: dt must be between")
                .is_some()
        );
        // Once the value is admissible again, a change goes through and the message goes.
        harness.state_mut().1.multibody.dt = 0.002;
        harness.get_by_label("Ideal").click();
        harness.run();
        assert!(harness.state().2);
        assert_eq!(harness.state().3, None);
    }
}
