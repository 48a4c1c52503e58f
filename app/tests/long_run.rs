//! A lesson left running: an hour of a routine played at the model's default step
//! (0.01 s frames, 360 000 of them), the way the app plays one (player, floor,
//! recording, trails). The recording and the trails must stay within their bounds
//! the whole hour, the process's memory must stop growing once they are full, and
//! the hour must come out the same, bit for bit, when run again.
#![allow(clippy::expect_used)] // A test that cannot set up fails, with the reason.

use omnimod::state::player::{Player, RECORD_CAPACITY, Recording, RunSample};
use omnimod::state::world::World;
use omnimod_scene::trail::TRAIL_CAPACITY;
use omnimod_sim::{Pose, Preset, RunConfig};

/// One simulated hour: the paper's two-module routine, its four segments 15 minutes each.
const HOUR_S: f64 = 3600.0;

/// What an hour leaves behind, to compare two runs.
#[derive(Debug, PartialEq)]
struct End {
    pose: Pose,
    time: f64,
    records: Vec<RunSample>,
    trails: Vec<Vec<(f64, [f64; 2])>>,
}

/// Bytes the bounded buffers may hold at most, for a chain of `wheels` wheels: the
/// recording full, and every trail (one per module and R's) full.
fn bound_bytes(wheels: usize) -> usize {
    let record = size_of::<RunSample>() + wheels * size_of::<f64>();
    let trails = wheels / 2 + 1;
    RECORD_CAPACITY * record + trails * TRAIL_CAPACITY * size_of::<(f64, [f64; 2])>()
}

/// Plays the hour as `app/playback.rs` does, checking the bounds at every frame.
/// `sample` is called every simulated minute.
fn play_an_hour(mut sample: impl FnMut(f64)) -> End {
    let dt = RunConfig::default().dt;
    let mut world = World::default();
    let mut player = Player {
        routine: Preset::Paper2.routine(HOUR_S / 4.0),
        playing: true,
        ..Player::default()
    };
    let mut recording = Recording::default();
    let frames = (HOUR_S / dt).round() as usize;
    for frame in 0..frames {
        for (t0, piece) in player.advance(dt) {
            let Some((_, command)) = player.command_at(t0) else {
                continue;
            };
            let command = command.clone();
            let _ = world.step(Some(&command), piece);
            let (twist, wheel_speeds) = world.live(world.selected);
            recording.push(RunSample {
                t: t0 + piece,
                pose: world.selected().track.pose(),
                twist,
                wheel_speeds,
                energy: world.energy(world.selected),
            });
        }
        assert!(
            recording.records().len() <= RECORD_CAPACITY,
            "frame {frame}"
        );
        if frame % 6000 == 0 {
            let body = world.selected();
            for view in body.track.trail_views(body.robot.chain()) {
                assert!(view.points.len() <= TRAIL_CAPACITY, "frame {frame}");
            }
            sample(frame as f64 * dt);
        }
    }
    assert!(!player.playing, "the routine should have ended on the hour");
    assert!((player.time - HOUR_S).abs() < 1e-6, "{}", player.time);
    let body = world.selected();
    let end = End {
        pose: body.track.pose(),
        time: body.track.time(),
        records: recording.records().to_vec(),
        trails: body
            .track
            .trail_views(body.robot.chain())
            .iter()
            .map(|v| v.points.iter().map(|(t, p)| (*t, [p.x, p.y])).collect())
            .collect(),
    };
    // The buffers filled (thinned, not cleared) and still reach back to the start.
    assert!(
        end.records.len() > RECORD_CAPACITY / 2,
        "{}",
        end.records.len()
    );
    assert!(
        end.records[0].t < 60.0,
        "the recording lost the start: {}",
        end.records[0].t
    );
    assert!(end.trails.iter().all(|t| t.len() > TRAIL_CAPACITY / 2));
    end
}

/// The process's resident memory (bytes), where the system says.
fn resident_bytes() -> Option<usize> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: usize = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4096)
}

#[test]
fn an_hour_of_a_routine_stays_bounded_and_deterministic() {
    let started = std::time::Instant::now();
    let mut resident = Vec::new();
    let first = play_an_hour(|t| resident.push((t, resident_bytes())));
    let second = play_an_hour(|_| {});
    assert!(first == second, "two runs of the same hour differ");

    let wheels = first.records[0].wheel_speeds.len();
    let bound = bound_bytes(wheels);
    let held = first.records.len() * (size_of::<RunSample>() + wheels * size_of::<f64>())
        + first.trails.iter().map(Vec::len).sum::<usize>() * size_of::<(f64, [f64; 2])>();
    assert!(held <= bound, "{held} bytes held, bound {bound}");
    // Once the buffers are full (well before 10 minutes) the process stops growing:
    // what it gains in the last 50 minutes is noise, far less than even one more
    // full recording would take. (The other test here is ignored: a test running
    // beside this one, or a panic's backtrace, would count too.)
    let at = |minute: f64| {
        resident
            .iter()
            .find(|(t, _)| *t >= minute * 60.0)
            .and_then(|(_, b)| *b)
    };
    if let (Some(early), Some(late)) = (at(10.0), at(59.0)) {
        assert!(
            late <= early + bound,
            "resident memory grew from {early} to {late} bytes between minutes 10 and 59"
        );
    }
    eprintln!(
        "an hour twice in {:?}: {} records, trails {:?}, {held} bytes held (bound {bound}), \
         resident at 10 and 59 minutes: {:?} and {:?}",
        started.elapsed(),
        first.records.len(),
        first.trails.iter().map(Vec::len).collect::<Vec<_>>(),
        at(10.0),
        at(59.0),
    );
}

/// Regression for a finding of the long-run work: sim-core's floor keeps its first
/// 4096 events and drops later ones, and `World::step` reports the events past its
/// count, so after 4096 of them (refused docks, a long lesson) the notice line never
/// again says that an auto-dock docked or a latch locked.
#[test]
fn floor_news_stops_after_4096_events() {
    use omnimod::state::world::WorldEdit;
    let mut world = World::default();
    world
        .apply(WorldEdit::AddRobot(omnimod_sim::ModuleType::I.into()))
        .expect("room for a lone module");
    for _ in 0..5000 {
        // Refused (not in the capture zone), and logged.
        let _ = world.apply(WorldEdit::Dock { front: 0, rear: 1 });
    }
    world
        .apply(WorldEdit::AutoDock { front: 0, rear: 1 })
        .expect("an auto-dock starts");
    let mut said = Vec::new();
    for _ in 0..6000 {
        said.extend(world.step(None, 0.01));
    }
    assert_eq!(world.bodies.len(), 1, "the auto-dock docked");
    assert!(
        said.iter()
            .any(|e| e.kind == omnimod_sim::floor::FloorEventKind::Locked),
        "the notice line heard nothing: {said:?}"
    );
}
