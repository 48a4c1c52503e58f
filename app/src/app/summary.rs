//! A short JSON summary of the app for the browser test, written into the page's
//! `data-state`: read-only, it changes nothing in the app.

use omnimod_sim::ModuleKind;
use serde_json::{Value, json};

use super::OmnimodApp;
use crate::state::AppState;
use crate::state::exercises::Feedback;

impl OmnimodApp {
    pub fn summary(&self) -> String {
        let state = &self.state;
        let body = state.world().selected();
        let pose = body.track.pose();
        let modules: Vec<&str> = body.robot.modules().iter().map(ModuleKind::name).collect();
        let error = state.notice().filter(|n| n.error).map(|n| n.text.clone());
        let (exercise, exercise_progress) = exercise_summary(state);
        let player = state.player();
        json!({
            "frame": self.frames,
            "modules": modules,
            "robots": state.bodies().len(),
            "rank": body.robot.mobility().rank,
            "kind": body.robot.mobility().kind().name(),
            "wheels": body.robot.wheels().len(),
            "model": state.world().model().name(),
            // Simulated over real time lately (1 when keeping up), and the selected
            // robot's battery energy used in the run (J; null in the kinematic model).
            "realtime": state.pace().ratio(),
            "energy": state.energy_used(),
            "comparison": state.comparison().map(|c| c.rmse),
            "contact_bench": self.contact_bench,
            "pose": [pose.x, pose.y, pose.theta],
            "tab": format!("{:?}", state.tab()),
            "backend": self.backend,
            "link": self.link(),
            "error": error,
            "notice": state.notice().map(|n| n.text.clone()),
            "playing": player.playing,
            "time": player.time,
            "captures": captures(state),
            "exercise": exercise,
            "exercise_progress": exercise_progress,
        })
        .to_string()
    }
}

/// Where the selected robot's male tip stands behind each other robot's socket, as the
/// docking guide shows it: `{behind, lateral, gap, heading}` (robot number from 1, mm, deg).
fn captures(state: &AppState) -> Value {
    let floor = state.world().floor();
    let robots = floor.robots();
    let Some(me) = robots.get(state.world().selected) else {
        return json!([]);
    };
    let list: Vec<Value> = robots
        .iter()
        .enumerate()
        .filter(|(_, r)| r.head() != me.head())
        .filter_map(|(i, r)| {
            let c = floor.capture(r.head(), me.head()).ok()?;
            Some(json!({
                "behind": i + 1,
                "lateral": c.lateral,
                "gap": c.gap,
                "heading": c.heading,
            }))
        })
        .collect();
    json!(list)
}

/// The summary's part about exercises.
fn exercise_summary(state: &AppState) -> (Value, Value) {
    let x = state.exercises();
    let exercise = x.selected().map(|e| {
        let record = x.progress.record(&e.id);
        // The stars this check earned: none once the answer was shown.
        let (passed, stars, reasons) = match x.feedback() {
            Some(Feedback::Checked { verdict, stars, .. }) => {
                (Some(verdict.passed), Some(*stars), verdict.reasons.clone())
            }
            _ => (None, None, Vec::new()),
        };
        json!({
            "id": e.id,
            "variant": e.variant,
            "task": e.task,
            "started": x.is_active(),
            "passed": passed,
            "stars": stars,
            "reasons": reasons,
            "attempts": record.attempts,
            "best_stars": record.stars,
            "answer_shown": record.answer_shown,
        })
    });
    let (stars, most, solved, count) = x.builtin_totals();
    let progress = json!({
        "stars": stars,
        "max_stars": most,
        "solved": solved,
        "exercises": count,
        "teacher_set": x.teacher().iter().map(|e| e.id.as_str()).collect::<Vec<_>>(),
    });
    (json!(exercise), progress)
}
