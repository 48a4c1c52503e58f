//! Playing a routine: a clock that runs at 0.1x to 10x, pauses and steps, and the
//! recording of the run that the plots and the time scrubber read.

use omnimod_sim::scenario::Event;
use omnimod_sim::{Command, Pose, Segment, Twist};

/// Slowest and fastest playback.
pub const PLAYBACK_SPEEDS: std::ops::RangeInclusive<f64> = 0.1..=10.0;
/// Routine times closer than this (s) are the same time.
const BOUNDARY_EPS: f64 = 1e-12;
/// One press of "Step" advances the routine this much (s).
pub const STEP_S: f64 = 0.1;
/// At most this many recorded samples; older ones are thinned (every other one kept).
pub const RECORD_CAPACITY: usize = 4096;

/// The state at one moment of a recorded run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSample {
    pub t: f64,
    pub pose: Pose,
    pub twist: Twist,
    pub wheel_speeds: Vec<f64>,
    /// Battery energy the robot has used since the run began (J); `None` in the
    /// kinematic model, which has no motors.
    pub energy: Option<f64>,
}

/// A bounded history of the run, oldest first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    records: Vec<RunSample>,
}

impl Recording {
    pub fn records(&self) -> &[RunSample] {
        &self.records
    }

    pub fn clear(&mut self) {
        self.records.clear();
    }

    pub fn end(&self) -> f64 {
        self.records.last().map_or(0.0, |r| r.t)
    }

    pub fn push(&mut self, record: RunSample) {
        if !(record.t.is_finite() && record.pose.is_finite()) {
            return;
        }
        // Time runs forward; a sample from the past (after a reset) starts a new run.
        if self.records.last().is_some_and(|last| record.t < last.t) {
            self.records.clear();
        }
        if self.records.len() >= RECORD_CAPACITY {
            let half = self.records.len() / 2;
            let mut k = 0;
            self.records.retain(|_| {
                let keep = k >= half || k % 2 == 0;
                k += 1;
                keep
            });
        }
        self.records.push(record);
    }

    /// The recorded sample nearest before or at `t`.
    pub fn at(&self, t: f64) -> Option<&RunSample> {
        let i = self.records.partition_point(|r| r.t <= t);
        self.records.get(i.saturating_sub(1))
    }
}

/// Where the routine clock is.
#[derive(Clone, Debug, PartialEq)]
pub struct Player {
    pub routine: Vec<Segment>,
    /// The scenario's docking events, played with the routine as a scenario run plays them.
    pub events: Vec<Event>,
    pub playing: bool,
    /// Routine time (s).
    pub time: f64,
    pub speed: f64,
    /// Where the routine starts, so "Reset" can go back there.
    pub start: Pose,
}

impl Default for Player {
    fn default() -> Self {
        Self {
            routine: Vec::new(),
            events: Vec::new(),
            playing: false,
            time: 0.0,
            speed: 1.0,
            start: Pose::ORIGIN,
        }
    }
}

impl Player {
    pub fn duration(&self) -> f64 {
        self.routine.iter().map(|s| s.duration).sum()
    }

    pub fn finished(&self) -> bool {
        self.time >= self.duration() - 1e-9
    }

    /// The command in force at routine time `t` (none past the end).
    pub fn command_at(&self, t: f64) -> Option<(usize, &Command)> {
        let mut start = 0.0;
        for (i, s) in self.routine.iter().enumerate() {
            // A clock summed from frames lands a hair short of a boundary; `run` then
            // starts the next segment's piece there, and so must the command.
            if t + BOUNDARY_EPS < start + s.duration {
                return Some((i, &s.command));
            }
            start += s.duration;
        }
        None
    }

    /// Routine times at which segments end, up to the end.
    fn boundaries(&self) -> impl Iterator<Item = f64> + '_ {
        self.routine.iter().scan(0.0, |acc, s| {
            *acc += s.duration;
            Some(*acc)
        })
    }

    /// Splits a frame of `wall_dt` seconds into pieces that each hold one command:
    /// (routine time at the piece's start, its length), scaled by the speed and
    /// cut at segment boundaries and at the routine's end. Advances the clock.
    pub fn advance(&mut self, wall_dt: f64) -> Vec<(f64, f64)> {
        self.advance_at(wall_dt, self.speed)
    }

    /// As `advance`, at `speed` rather than the student's (a checked attempt plays briskly).
    pub fn advance_at(&mut self, wall_dt: f64, speed: f64) -> Vec<(f64, f64)> {
        if !self.playing || !wall_dt.is_finite() || wall_dt <= 0.0 || !speed.is_finite() {
            return Vec::new();
        }
        let speed = speed.clamp(*PLAYBACK_SPEEDS.start(), *PLAYBACK_SPEEDS.end());
        self.run(wall_dt.min(super::track::MAX_DT) * speed)
    }

    /// The rest of the routine in one go, as pieces.
    pub fn finish_now(&mut self) -> Vec<(f64, f64)> {
        self.run(f64::INFINITY)
    }

    /// One "Step": a fixed slice of routine time, playing or not.
    pub fn step(&mut self) -> Vec<(f64, f64)> {
        self.run(STEP_S)
    }

    fn run(&mut self, mut left: f64) -> Vec<(f64, f64)> {
        let end = self.duration();
        let mut pieces = Vec::new();
        while left > 1e-12 && self.time < end - 1e-12 {
            let next = self
                .boundaries()
                .find(|b| *b > self.time + BOUNDARY_EPS)
                .unwrap_or(end);
            let piece = left.min(next - self.time);
            pieces.push((self.time, piece));
            self.time += piece;
            left -= piece;
        }
        if self.finished() {
            self.playing = false;
        }
        pieces
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn player() -> Player {
        Player {
            routine: vec![
                Segment {
                    command: Command::Twist(Twist::new(10.0, 0.0, 0.0)),
                    duration: 1.0,
                },
                Segment {
                    command: Command::Twist(Twist::new(0.0, 10.0, 0.0)),
                    duration: 2.0,
                },
            ],
            playing: true,
            ..Player::default()
        }
    }

    #[test]
    fn a_frame_is_cut_at_segment_boundaries_and_scaled_by_the_speed() {
        let mut p = player();
        p.time = 0.95;
        p.speed = 2.0;
        let pieces = p.advance(0.05);
        assert_eq!(pieces.len(), 2);
        assert!((pieces[0].1 - 0.05).abs() < 1e-12 && (pieces[1].0 - 1.0).abs() < 1e-12);
        assert!((p.time - 1.05).abs() < 1e-12);
        assert!(matches!(p.command_at(p.time), Some((1, _))));
    }

    #[test]
    fn a_piece_a_hair_short_of_a_boundary_ran_the_old_segment() {
        let mut p = player();
        p.time = 1.0 - 4e-15;
        let pieces = p.advance(0.05);
        assert_eq!(pieces.len(), 1);
        assert!(matches!(p.command_at(pieces[0].0), Some((1, _))));
    }

    #[test]
    fn playing_stops_at_the_end() {
        let mut p = player();
        p.speed = 10.0;
        for _ in 0..100 {
            p.advance(0.1);
        }
        assert!((p.time - 3.0).abs() < 1e-9);
        assert!(!p.playing);
        assert!(p.command_at(p.time).is_none());
        assert!(p.advance(0.1).is_empty());
    }

    #[test]
    fn paused_does_not_move_but_step_does() {
        let mut p = player();
        p.playing = false;
        assert!(p.advance(0.1).is_empty());
        let pieces = p.step();
        assert!((pieces.iter().map(|x| x.1).sum::<f64>() - STEP_S).abs() < 1e-12);
        for bad in [f64::NAN, -1.0, f64::INFINITY] {
            p.playing = true;
            let t = p.time;
            p.advance(bad);
            assert!((p.time - t).abs() < 1e-12);
        }
    }

    #[test]
    fn the_recording_stays_bounded_and_finds_the_nearest_sample() {
        let mut r = Recording::default();
        for i in 0..20_000 {
            r.push(RunSample {
                t: f64::from(i) * 0.01,
                pose: Pose::new(f64::from(i), 0.0, 0.0),
                twist: Twist::ZERO,
                wheel_speeds: vec![0.0; 4],
                energy: None,
            });
        }
        assert!(r.records().len() <= RECORD_CAPACITY);
        assert!((r.end() - 199.99).abs() < 1e-9);
        let near = r.at(150.0).map(|s| s.t).unwrap_or_default();
        assert!(near <= 150.0 && near > 149.0, "{near}");
        assert_eq!(r.at(-1.0).map(|s| s.t), Some(0.0));
    }
}
