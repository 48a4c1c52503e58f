//! The docking guide: while a robot is close behind another's rear socket, facing
//! roughly its way, or just after a dock between them was refused, the scene shows the
//! socket's axis and the approaching male tip's sideways offset from it. Worked out
//! from `Floor::capture` and the front robot's rear module.

use omnimod_scene::snapshot::GuideView;
use omnimod_sim::floor::FloorEventKind;
use omnimod_sim::glam::DVec2;

use crate::state::world::World;

/// A male tip this close behind a socket (mm) gets the guide.
const RANGE: f64 = 500.0;
/// ... this far to either side of its axis (mm).
const SIDEWAYS: f64 = 250.0;
/// ... facing within this of the front robot's heading (deg).
const HEADING: f64 = 45.0;
/// A dock refused this recently (s of floor time) shows its guide wherever the two are.
const REFUSAL_SHOWN: f64 = 8.0;

/// The guides for every pair of robots on `world`'s floor that need one.
pub fn guides(world: &World) -> Vec<GuideView> {
    let floor = world.floor();
    let half = world.params().geometry.p / 2.0;
    let now = floor.time();
    let refused: Vec<(usize, usize)> = floor
        .events()
        .iter()
        .rev()
        .take_while(|e| now - e.t <= REFUSAL_SHOWN)
        .filter(|e| e.kind == FloorEventKind::Dock && !e.ok)
        .map(|e| (e.front, e.rear))
        .collect();
    let mut guides = Vec::new();
    for front in floor.robots() {
        for rear in floor.robots() {
            if front.head() == rear.head() {
                continue;
            }
            // A pair being docked or undocked has no capture to show.
            let Ok(c) = floor.capture(front.head(), rear.head()) else {
                continue;
            };
            let near = c.gap > -20.0
                && c.gap < RANGE
                && c.lateral.abs() < SIDEWAYS
                && c.heading.abs() < HEADING;
            let was_refused = refused
                .iter()
                .any(|(f, r)| front.modules().contains(f) && rear.modules().contains(r));
            let Some(tail) = floor.modules().get(front.tail()) else {
                continue;
            };
            if near || was_refused {
                guides.push(GuideView {
                    socket: tail.pose.transform_point(DVec2::new(-half, 0.0)),
                    heading: tail.pose.theta,
                    lateral: c.lateral,
                    gap: c.gap,
                    tolerance: world.params().docking.lateral,
                });
            }
        }
    }
    guides
}

#[cfg(test)]
mod tests {
    use omnimod_sim::{ModuleType, Pose};

    use super::*;
    use crate::state::AppState;
    use crate::state::chain_model::ChainModel;
    use crate::state::world::{Body, WorldEdit};

    /// A chain I + II at the origin and a lone II whose male tip is `gap` mm behind the
    /// chain's socket and `lateral` mm to its left.
    fn floor(gap: f64, lateral: f64) -> AppState {
        let body = |types: Vec<ModuleType>, pose| match ChainModel::new(types) {
            Ok(robot) => Body::new(robot, pose),
            Err(e) => panic!("{e}"),
        };
        let socket_x = -66.0 - 66.0;
        let world = World::from_bodies(
            vec![
                body(vec![ModuleType::I, ModuleType::II], Pose::ORIGIN),
                body(
                    vec![ModuleType::II],
                    Pose::new(socket_x - gap - 66.0, lateral, 0.0),
                ),
            ],
            1,
        );
        AppState {
            world,
            ..AppState::default()
        }
    }

    #[test]
    fn a_lone_module_off_the_sockets_axis_was_shown_no_guide() {
        let close = floor(200.0, 30.0).snapshot();
        assert_eq!(close.guides.len(), 1, "{:?}", close.guides);
        let g = close.guides[0];
        assert!(
            (g.lateral - 30.0).abs() < 1e-6 && (g.gap - 200.0).abs() < 1e-6,
            "{g:?}"
        );
        assert!((g.socket - DVec2::new(-132.0, 0.0)).length() < 1e-6);
        assert!((g.tip() - DVec2::new(-332.0, 30.0)).length() < 1e-6);
        assert!((g.tolerance - 6.0).abs() < 1e-9);
        // Two metres back it is no help, and the chain's own modules never get one.
        let mut far = floor(2000.0, 30.0);
        assert!(far.snapshot().guides.is_empty());
        // Until a dock from there is refused: then the student sees what is wrong.
        assert!(
            far.world
                .apply(WorldEdit::Dock { front: 0, rear: 1 })
                .is_err()
        );
        let refused = far.snapshot().guides;
        assert_eq!(refused.len(), 1);
        assert!((refused[0].gap - 2000.0).abs() < 1e-6);
    }
}
