//! Test support: a scenario's main chain replayed kinematically to a moment, so the
//! image tests can draw the paper's routines without the app's world. The model
//! steps as sim-core's `run` does; wheel and roller phases and the trails are
//! accumulated from its samples.

use omnimod_sim::glam::DVec2;
use omnimod_sim::{Latch, ModelError, Rollers, Scenario, Segment, WheelPhases};

use omnimod_scene::SceneSnapshot;
use omnimod_scene::snapshot::{RobotState, RobotView, TrailKind, TrailView};
use omnimod_scene::trail::{TRAIL_CAPACITY, Trail};
use omnimod_sim::roller_rates;

/// All module trails together hold at most this many points, so a long chain draws
/// as many trail segments as a short one.
const MODULE_TRAIL_BUDGET: usize = 16_384;

/// The routine cut at time `t` (s): whole segments before it, the one it falls in shortened.
pub fn routine_until(routine: &[Segment], t: f64) -> Vec<Segment> {
    let mut left = if t.is_finite() { t.max(0.0) } else { 0.0 };
    let mut out = Vec::new();
    for segment in routine {
        if left <= 0.0 {
            break;
        }
        let duration = segment.duration.min(left);
        out.push(Segment {
            command: segment.command.clone(),
            duration,
        });
        left -= duration;
    }
    out
}

/// The scene of `scenario` at simulated time `t` (clamped to the routine).
pub fn snapshot_at(scenario: &Scenario, t: f64) -> Result<SceneSnapshot, ModelError> {
    let rollers = Rollers::default();
    let latch = Latch::default();
    let chain = &scenario.chain;
    let kin = omnimod_sim::Kinematics::new(chain.clone());
    let routine = routine_until(&scenario.routine, t);
    let n = chain.len();
    let axles: Vec<f64> = (0..n).map(|k| chain.axle_x(k)).collect();
    let mut phases = WheelPhases::new(chain.wheel_count());
    let mut reference = Trail::default();
    let mut modules = vec![
        Trail::new(
            (MODULE_TRAIL_BUDGET / n.max(1)).clamp(64, TRAIL_CAPACITY),
            1.0
        );
        n
    ];
    let mut last = None;
    let mut previous_t = 0.0;
    let reports = kin.run(scenario.start_pose, &routine, &scenario.config, |sample| {
        let rates = roller_rates(chain, sample.twist, &sample.wheel_speeds, &rollers);
        phases.advance(&sample.wheel_speeds, &rates, sample.t - previous_t);
        previous_t = sample.t;
        reference.push(sample.t, sample.pose.position());
        for (trail, &x) in modules.iter_mut().zip(&axles) {
            trail.push(sample.t, sample.pose.transform_point(DVec2::new(x, 0.0)));
        }
        last = Some(sample.clone());
    })?;
    let Some(sample) = last else {
        return Err(ModelError::Step(scenario.config.dt));
    };
    let over_limit = reports
        .last()
        .map(|r| r.motion.saturation.over_limit.clone())
        .unwrap_or_default();
    let robot = RobotView::new(
        &RobotState {
            chain,
            pose: sample.pose,
            twist: sample.twist,
            wheel_speeds: &sample.wheel_speeds,
            over_limit: &over_limit,
            phases: &phases,
            // A chain's modules are docked and latched; a lone module's caster is down.
            latch_angles: &vec![if n > 1 { latch.travel } else { 0.0 }; n],
        },
        &rollers,
    );
    let mut trails: Vec<TrailView> = chain
        .modules()
        .iter()
        .zip(&modules)
        .map(|(ty, trail)| TrailView::new(TrailKind::Module(ty.paper()), trail))
        .collect();
    trails.push(TrailView::new(TrailKind::Reference, &reference));
    Ok(SceneSnapshot {
        robots: vec![robot],
        trails,
        rollers,
        latch,
        time: sample.t,
        ..SceneSnapshot::default()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use omnimod_sim::{PAPER_SEGMENT_S, Preset};

    #[test]
    fn the_routine_is_cut_inside_the_segment_t_falls_in() {
        let scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        let cut = routine_until(&scenario.routine, 7.5);
        assert_eq!(cut.len(), 2);
        assert!((cut[1].duration - 2.5).abs() < 1e-12);
        assert!(routine_until(&scenario.routine, -1.0).is_empty());
        assert!(routine_until(&scenario.routine, f64::NAN).is_empty());
        assert_eq!(routine_until(&scenario.routine, 1e9).len(), 4);
    }

    #[test]
    fn the_snapshot_ends_where_the_run_does() -> Result<(), ModelError> {
        let scenario = Scenario::preset(Preset::Paper2, PAPER_SEGMENT_S);
        let snap = snapshot_at(&scenario, 3.0)?;
        let mut end = None;
        omnimod_sim::Kinematics::new(scenario.chain.clone()).run(
            scenario.start_pose,
            &routine_until(&scenario.routine, 3.0),
            &scenario.config,
            |s| end = Some(s.pose),
        )?;
        assert_eq!(Some(snap.robots[0].pose), end);
        assert!((snap.time - 3.0).abs() < 1e-12);
        // Strafing while turning: the rollers have turned.
        assert!(
            snap.robots[0]
                .wheels
                .iter()
                .any(|w| w.roller_phase.abs() > 0.1)
        );
        Ok(())
    }

    #[test]
    fn at_time_zero_the_robot_stands_at_its_start() -> Result<(), ModelError> {
        let scenario = Scenario::preset(Preset::Paper1, PAPER_SEGMENT_S);
        let snap = snapshot_at(&scenario, 0.0)?;
        assert_eq!(snap.robots[0].pose, scenario.start_pose);
        assert!(snap.robots[0].modules[0].latch_angle.abs() < 1e-12);
        Ok(())
    }
}
