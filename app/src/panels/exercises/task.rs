//! The picked exercise as the student reads it: its title (with their variant), the
//! task and target, the rules it is judged by, and the idea and progress below.

use egui::{RichText, Ui};
use omnimod_sim::Exercise;
use omnimod_sim::exercise::{Goal, Reach};

use crate::state::exercises::{Exercises, Pick};
use crate::widgets::format::num;

pub(super) fn heading(ui: &mut Ui, pick: Pick, e: &Exercise) {
    let place = if pick.teacher {
        "Teacher's set".to_owned()
    } else {
        format!("Level {}", e.level)
    };
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(format!("{place}: {}", e.title)).heading());
        // Which numbers are the student's, so a teacher can tell variants apart.
        if e.has_variants() && e.variant > 0 {
            ui.label(format!("variant {}", e.variant));
        }
    });
    ui.label(RichText::new(format!("Task: {}", e.task)).strong());
    if let Goal::Reach(reach) = &e.goal {
        ui.label(target(reach));
    }
}

/// What the student may use and how the attempt is judged, as a compact list.
pub(super) fn rules(ui: &mut Ui, e: &Exercise) {
    ui.add_space(4.0);
    ui.strong("Rules");
    for rule in e.rules() {
        ui.small(format!("• {rule}"));
    }
}

pub(super) fn details(ui: &mut Ui, x: &Exercises, e: &Exercise) {
    ui.add_space(4.0);
    ui.label(format!("Idea: {}", e.concept));
    let r = x.progress.record(&e.id);
    let mut line = format!(
        "Attempts: {}. Best: {}.",
        r.attempts,
        match r.stars {
            1 => "1 star".to_owned(),
            n => format!("{n} stars"),
        }
    );
    if r.answer_shown {
        line.push_str(" The answer was shown: no more stars for this one.");
    }
    ui.label(line);
}

fn target(r: &Reach) -> String {
    let mut s = format!(
        "Target: x = {} mm, y = {} mm, heading {}°, within {} mm and {}°.",
        num(r.pose.x, 0),
        num(r.pose.y, 0),
        num(r.pose.theta.to_degrees(), 0),
        r.position,
        r.heading_deg
    );
    if let Some(k) = r.keep_heading_deg {
        s.push_str(&format!(
            " The heading must stay within {k}° of the start's."
        ));
    }
    if let Some(t) = r.time_limit {
        s.push_str(&format!(" At most {t} s."));
    }
    if let Some(m) = r.modules {
        s.push_str(&format!(" End docked into {m} modules."));
    }
    s
}
