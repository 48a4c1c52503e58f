//! What an exercise lets the student use and how it judges, in words: the exercise
//! panel shows these, and `exercise show` prints them.

use super::{Exercise, Goal, REST_HOLD_S, STARS_RULE};

pub(super) fn rules(e: &Exercise) -> Vec<String> {
    let mut out = Vec::new();
    let a = &e.allowed;
    if let Goal::Reach(reach) = &e.goal {
        if let Ok(s) = e.scenario(&super::Attempt::default()) {
            let limit = s.config.motor_limit;
            if limit.enforce {
                let wheel = limit.max_wheel_speed();
                out.push(format!(
                    "Motors turn at most {} rpm ({:.2} rad/s at the wheel: {:.0} mm/s straight ahead); a faster command is slowed down as on the real robot.",
                    crate::text::short_number(limit.max_rpm),
                    wheel,
                    wheel * s.chain.geometry().r
                ));
            } else {
                out.push("The motors have no speed limit in this exercise.".to_owned());
            }
        }
        let modes = match (a.twist, a.wheels) {
            (true, true) => "twist or wheel-speed segments",
            (true, false) => "twist segments only",
            (false, true) => "wheel-speed segments only",
            (false, false) => "no segments",
        };
        out.push(format!(
            "Use {modes}, at most {} of them, lasting at most {} s in all.",
            a.max_segments,
            crate::text::short_number(e.time_limit())
        ));
        out.push(
            match (a.docking, a.auto_dock) {
                (false, false) => "No docking events.",
                (true, false) => "Couple and uncouple events are allowed; auto-dock is not.",
                (false, true) => "Auto-dock events are allowed.",
                (true, true) => "Couple, uncouple and auto-dock events are allowed.",
            }
            .to_owned(),
        );
        out.push(format!(
            "The pose is judged once the robot has come to rest: its wheels are stopped after the routine and it must stay under {} mm/s for {REST_HOLD_S} s.",
            crate::text::short_number(reach.rest_speed)
        ));
    }
    if !a.hide.is_empty() {
        let hidden: Vec<&str> = a.hide.iter().map(|p| p.describe()).collect();
        out.push(format!(
            "Hidden while this exercise is open: {}.",
            hidden.join(", ")
        ));
    }
    out.push(format!("Stars: {STARS_RULE}"));
    out
}
