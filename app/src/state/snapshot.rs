//! What the scene shows this frame, built from the state alone: the renderer reads it
//! and never the state.

mod goal;
mod guide;

use omnimod_scene::SceneSnapshot;
use omnimod_scene::snapshot::{RobotState, RobotView, TrailKind, TrailView, ZoneView};
use omnimod_sim::exercise::Panel;

use super::AppState;

impl AppState {
    /// The scene at this moment: every robot (the selected one where the scrubber has
    /// it), their trails, the comparison's paths, the capture zones and docking guides,
    /// the picked exercise's target, and the walls. An exercise that asks where a
    /// robot turns hides the markers of the centre of rotation and of Q.
    pub fn snapshot(&self) -> SceneSnapshot {
        let params = self.world.params();
        let show_icr = !self.hidden(Panel::Icr);
        let mut robots = Vec::new();
        let mut trails = Vec::new();
        for (i, body) in self.world.bodies.iter().enumerate() {
            let chain = body.robot.chain();
            let mine = i == self.world.selected;
            let (twist, speeds) = self.world.live(i);
            let over = match (mine, &self.motion) {
                (true, Some(m)) => &m.saturation.over_limit[..],
                _ => &[][..],
            };
            let scrubbed = mine
                .then(|| self.scrub.and_then(|t| self.recording.at(t)))
                .flatten();
            let (pose, twist, speeds) = match scrubbed {
                Some(r) => (r.pose, r.twist, &r.wheel_speeds[..]),
                None => (body.track.pose(), twist, &speeds[..]),
            };
            let latch_angles = self.world.latch_angles(i);
            // A scrubbed moment's tilt is not recorded: its chassis is drawn level.
            let tilts = if scrubbed.is_some() {
                Vec::new()
            } else {
                self.world.tilts(i)
            };
            let mut view = RobotView::new(
                &RobotState {
                    chain,
                    pose,
                    twist,
                    wheel_speeds: speeds,
                    over_limit: over,
                    phases: body.track.phases(),
                    latch_angles: &latch_angles,
                },
                &params.rollers,
            )
            .tilted(&tilts);
            if !show_icr {
                view.show_icr = false;
                view.free_rotation = None;
            }
            robots.push(view);
            trails.extend(body.track.trail_views(chain));
        }
        if let Some(c) = &self.comparison {
            let [kinematic, contact] = c.paths();
            trails.push(TrailView {
                kind: TrailKind::Kinematic,
                points: kinematic,
            });
            trails.push(TrailView {
                kind: TrailKind::Contact,
                points: contact,
            });
        }
        let zones = self
            .world
            .capture_zones()
            .iter()
            .map(|z| ZoneView {
                socket: z.socket,
                heading: z.heading,
                lateral: params.docking.lateral,
                gap: params.docking.gap,
                inside: z.inside,
            })
            .collect();
        SceneSnapshot {
            robots,
            trails,
            rollers: params.rollers,
            latch: params.latch,
            time: self.world.selected().track.time(),
            zones,
            goal: self.goal_view(&params.rollers),
            guides: guide::guides(&self.world),
            walls: self.world.walls().to_vec(),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::Exercise;
    use omnimod_sim::ModuleType::I;

    use super::*;
    use crate::state::chain_model::ChainModel;
    use crate::state::world::World;

    /// A question on where a lone module turns: the scene must not mark it.
    const WHERE_IT_TURNS: &str = r#"{
        "version": 1, "id": "where-it-turns", "level": 1, "title": "Where it turns",
        "concept": "Q.", "task": "Where does a lone module I turn freely (x of Q, mm)?",
        "start": {"chain": ["I"]}, "allowed": {"hide": ["icr"]},
        "goal": {"question": {"free_point": {"module": "I"}}},
        "explanation": "Q.", "solution": {"answer": 66}
    }"#;

    #[test]
    fn the_icr_and_q_markers_are_off_while_an_exercise_asks_where_it_turns() {
        let lone = ChainModel::new(vec![I]).unwrap();
        let mut s = AppState::new(
            World::new(lone, omnimod_sim::Pose::ORIGIN),
            Vec::new(),
            crate::state::drive::DriveInput::default(),
            crate::state::settings::Settings::default(),
            crate::state::Tab::Drive,
        );
        let robot = |s: &AppState| s.snapshot().robots[0].clone();
        assert!(robot(&s).show_icr && robot(&s).free_rotation.is_some());
        s.open_teacher_set(vec![Exercise::from_json(WHERE_IT_TURNS).unwrap()]);
        assert!(!robot(&s).show_icr && robot(&s).free_rotation.is_none());
        // Picked no longer (another level's page): the markers are back.
        s.exercises_mut()
            .set_level(crate::state::exercises::Level::Builtin(1));
        assert!(robot(&s).show_icr && robot(&s).free_rotation.is_some());
    }
}
