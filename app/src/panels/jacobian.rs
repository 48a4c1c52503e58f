//! The "Jacobian" panel: J itself, its rank and singular values, what its two null
//! spaces mean for this chain, and for any chain its kind in words, its degree of
//! mobility, its sliding rows and the closure the kinematic model uses. An exercise
//! whose answer they give hides them (or the whole panel) while it is picked.

use egui::{RichText, Ui};
use omnimod_sim::exercise::Panel;
use omnimod_sim::{Mobility, RobotKind, Twist, WheelKind};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::chain_model::{ChainModel, wheel_label};
use crate::widgets::format::{self, hidden_line, num};
use crate::widgets::mobility;
use crate::widgets::palette::Palette;

/// A turn whose centre lies closer to R than this (mm) counts as a turn on the spot.
const ON_THE_SPOT: f64 = 0.5;

/// J of the selected robot, live as its chain changes; it only reads.
#[derive(Debug, Default)]
pub struct JacobianPanel;

impl View for JacobianPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, _commands: &mut Vec<Command>) {
        ui.heading("Jacobian");
        if state.hidden(Panel::Jacobian) {
            ui.label(hidden_line(Panel::Jacobian));
            return;
        }
        let mobility = !state.hidden(Panel::Mobility);
        egui::ScrollArea::vertical()
            .id_salt("jacobian_scroll")
            .show(ui, |ui| show(ui, state.robot(), mobility));
    }
}

/// J, and with `mobility` its rank, singular values, null spaces and what they mean.
fn show(ui: &mut Ui, robot: &ChainModel, mobility: bool) {
    ui.label("Wheel speeds (rad/s) = J · (vx, vy, ω):");
    matrix(ui, robot);
    ui.add_space(6.0);
    if !mobility {
        ui.label(hidden_line(Panel::Mobility));
        return;
    }

    let m = robot.mobility();
    let wheels = robot.wheels().len();
    mobility::rank_lines(ui, m);
    ui.add_space(6.0);

    ui.label(RichText::new(mobility_words(robot)).strong());
    ui.add_space(6.0);

    let fight = wheels - m.rank;
    let effect = match fight {
        0 => "no wheel-speed combination makes the wheels fight: any wheel speeds are some motion"
            .to_owned(),
        1 => "1 wheel-speed combination makes the wheels fight".to_owned(),
        k => format!("{k} wheel-speed combinations make the wheels fight"),
    };
    ui.label(format!(
        "dim null(J^T) = wheels − rank = {wheels} − {} = {fight}: {effect}{}.",
        m.rank,
        if fight > 0 {
            " (no rigid motion matches them, so the wheels would slip)"
        } else {
            ""
        }
    ));
    ui.add_space(6.0);
    let fixed: Vec<String> = robot
        .wheels()
        .iter()
        .filter(|w| w.kind == WheelKind::Fixed)
        .map(|w| wheel_label(w, true))
        .collect();
    mobility::kind_lines(
        ui,
        "jacobian_sliding",
        "Kind: ",
        m,
        robot.kinematics().closure(),
        &fixed,
    );
}

fn matrix(ui: &mut Ui, robot: &ChainModel) {
    let rows = robot.kinematics().jacobian().rows();
    // 64 modules give 128 rows; the panel must still show the words below them.
    egui::ScrollArea::vertical()
        .id_salt("jacobian_rows")
        .max_height(320.0)
        .auto_shrink([false, true])
        .show(ui, |ui| {
            let modules = robot.modules();
            let palette = Palette::current(ui.ctx());
            let text = ui.visuals().text_color();
            let labelled = robot.wheels().iter().zip(rows).map(|(wheel, row)| {
                let colour = modules
                    .get(wheel.module)
                    .map_or(text, |ty| palette.module_text(ty));
                (RichText::new(wheel_label(wheel, true)).color(colour), *row)
            });
            mobility::rows_table(ui, "jacobian", labelled);
        });
}

/// What the rank means for this chain, in the words a student needs.
fn mobility_words(robot: &ChainModel) -> String {
    let m = robot.mobility();
    if m.holonomic() {
        return "holonomic: this chain can move in any direction and turn at the same time"
            .to_owned();
    }
    if m.kind() == RobotKind::Nonholonomic {
        let lost = 3 - m.degree_of_mobility();
        return format!(
            "nonholonomic: its fixed wheels cannot slip along their axles, which takes away \
             {lost} direction{} of motion: it can move in {} at a time, and must manoeuvre \
             to go the others",
            if lost == 1 { "" } else { "s" },
            match m.degree_of_mobility() {
                0 => "no direction".to_owned(),
                1 => "only one direction".to_owned(),
                n => format!("{n} directions"),
            }
        );
    }
    if let Some((q, _)) = robot
        .kinematics()
        .free_motion()
        .filter(|_| robot.chain().is_lone())
    {
        let y = if q.y.abs() > 0.05 {
            format!(", y = {} mm", num(q.y, 1))
        } else {
            String::new()
        };
        return format!(
            "a lone module cannot strafe: its wheels fix the velocity of point Q \
             (x = {} mm{y}) and leave it free to turn about Q",
            num(q.x, 1)
        );
    }
    coupled_words(m)
}

/// A chain of several modules that lost a direction: name the lost twist.
fn coupled_words(m: &Mobility) -> String {
    let Some(null) = m.null_j.first() else {
        return format!("rank {}: this chain is not holonomic", m.rank);
    };
    let twist = Twist::new(null[0], null[1], null[2]);
    let vector = format::tuple(null, 3);
    let free =
        "every roller rolls freely along it, so the wheels can neither produce nor resist it";
    match twist.rotation_centre() {
        Some(c) if c.length() < ON_THE_SPOT => format!(
            "this chain cannot rotate on the spot: null(J) = {vector}, a pure turn about R; {free}"
        ),
        Some(c) => format!(
            "this chain is not holonomic: null(J) = {vector}, a turn about the point \
             ({} mm, {} mm); {free}",
            num(c.x, 1),
            num(c.y, 1)
        ),
        None => format!(
            "this chain is not holonomic: null(J) = {vector}, a sideways slide in direction \
             ({}, {}); {free}",
            num(twist.vx, 3),
            num(twist.vy, 3)
        ),
    }
}

#[allow(clippy::expect_used)]
#[cfg(test)]
mod tests {
    use omnimod_sim::ModuleType::{I, II};

    use super::*;

    #[test]
    fn the_words_match_the_three_kinds_of_chain() -> Result<(), omnimod_sim::ModelError> {
        assert!(mobility_words(&ChainModel::paper()).starts_with("holonomic"));
        let lone = mobility_words(&ChainModel::new(vec![I])?);
        assert!(lone.contains("x = 66.0 mm"), "{lone}");
        let coupled = mobility_words(&ChainModel::new(vec![II, I])?);
        assert!(
            coupled.starts_with("this chain cannot rotate on the spot"),
            "{coupled}"
        );
        assert!(coupled.contains("(0.000, 0.000, 1.000)"), "{coupled}");
        Ok(())
    }

    #[test]
    fn the_words_name_any_designs_kind() -> Result<(), omnimod_sim::ModelError> {
        let g = omnimod_sim::Geometry::default();
        let design =
            |n: &str| omnimod_sim::design::gallery_design(n, &g).expect("a gallery design");
        let diff = mobility_words(&ChainModel::new(vec![design("differential")])?);
        assert!(diff.starts_with("nonholonomic"), "{diff}");
        assert!(diff.contains("1 direction of motion"), "{diff}");
        let tri = mobility_words(&ChainModel::new(vec![design("omni-3")])?);
        assert!(tri.starts_with("holonomic"), "{tri}");
        Ok(())
    }
}
