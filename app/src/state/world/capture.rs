//! The capture zone behind a robot's rear connector, drawn while another robot
//! approaches it: amber, green once a dock would be accepted.

use omnimod_sim::floor::Capture;
use omnimod_sim::glam::DVec2;

use super::World;

/// A module this close behind another's socket (mm) shows the capture zone.
const ZONE_RANGE: f64 = 400.0;

/// The capture zone behind a robot's rear connector, while another robot approaches it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaptureZone {
    /// The female socket and the direction the male must come from (the front robot's heading).
    pub socket: DVec2,
    pub heading: f64,
    /// Where the approaching connector stands, and whether a dock would be accepted now.
    pub capture: Capture,
    pub inside: bool,
}

impl World {
    /// Capture zones behind each robot that another robot is approaching from behind.
    pub fn capture_zones(&self) -> Vec<CaptureZone> {
        let half = self.params.geometry.p / 2.0;
        let mut zones = Vec::new();
        for f in &self.numbers {
            for r in &self.numbers {
                if f == r {
                    continue;
                }
                let (Some(&tail), Some(&head)) = (f.last(), r.first()) else {
                    continue;
                };
                let Ok(capture) = self.floor.capture(tail, head) else {
                    continue;
                };
                let near = capture.gap > -20.0
                    && capture.gap < ZONE_RANGE
                    && capture.lateral.abs() < ZONE_RANGE / 2.0
                    && capture.heading.abs() < 60.0;
                if !near {
                    continue;
                }
                let front = self.floor.modules()[tail].pose;
                zones.push(CaptureZone {
                    socket: front.transform_point(DVec2::new(-half, 0.0)),
                    heading: front.theta,
                    capture,
                    inside: omnimod_sim::floor::check(&capture, &self.params.docking).is_ok(),
                });
            }
        }
        zones
    }
}

#[cfg(test)]
mod tests {
    use ModuleType::{I, II};
    use omnimod_sim::{ModuleType, Pose};

    use super::*;
    use crate::state::chain_model::ChainModel;
    use crate::state::world::WorldEdit;

    #[test]
    fn a_module_approaching_from_behind_shows_the_capture_zone() {
        let mut world = World::new(
            ChainModel::new(vec![I]).unwrap_or_else(|_| ChainModel::paper()),
            Pose::ORIGIN,
        );
        assert_eq!(world.apply(WorldEdit::AddRobot(II.into())), Ok(()));
        assert!(world.capture_zones().is_empty(), "beside is not behind");
        world.place_selected(Pose::new(-140.0, 2.0, 0.02));
        let zones = world.capture_zones();
        assert_eq!(zones.len(), 1);
        assert!(zones[0].inside, "{:?}", zones[0].capture);
        assert!((zones[0].socket - DVec2::new(-66.0, 0.0)).length() < 1e-9);
    }
}
