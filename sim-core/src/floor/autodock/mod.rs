//! Auto-dock, the paper's future work: a closed-loop controller that drives a robot
//! from where it stands into the rear connector of another and docks it.
//!
//! It steers like a differential drive (no sideways speed), so it works for a lone
//! module and for a chain alike: when too close to the front robot to turn, back
//! straight away from it; drive to a staging point on the socket's axis, round the
//! front robot's corners when it is in the way; face along the axis, then follow it
//! slowly until the connectors are in capture. It turns only on the spot where its
//! whole body is clear of the front robot, drives backwards when that turns it less,
//! and always turns the short way round.

mod route;

use glam::DVec2;
use serde::Serialize;

use super::{Floor, check};
use crate::twist::Twist;
use route::{Box2, Leg, backwards_first, route, wrap};

/// Longest an auto-dock tries before it gives up (s).
pub const TIMEOUT: f64 = 60.0;
/// Distance of the staging point behind the socket, for the male tip (mm).
const STAGING: f64 = 200.0;
/// Speeds of the final approach (mm/s): well inside the capture's approach speed.
const APPROACH: f64 = 50.0;
const CREEP: f64 = 20.0;
/// Room kept between the bodies while turning on the spot (mm).
const ROOM: f64 = 15.0;
/// How much further out the route's corners are than the room to turn (mm).
const WIDE: f64 = 25.0;
/// Speed at which it backs away to make room (mm/s).
const CLEAR_SPEED: f64 = 60.0;

/// What an auto-dock is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AutoDockPhase {
    /// Too close to the front robot to turn: driving straight away from it.
    Clear,
    /// Driving to the staging point behind the socket, round the front robot if need be.
    Travel,
    /// Turning on the spot to the front robot's heading.
    Face,
    /// Following the socket's axis into capture.
    Approach,
}

#[derive(Clone, Debug)]
pub(super) struct AutoDock {
    /// The front robot's tail module and the rear robot's head module.
    pub front: usize,
    pub rear: usize,
    pub phase: AutoDockPhase,
    pub time: f64,
    /// The twist the controller asks of the rear robot this step.
    pub twist: Twist,
    /// The side it goes round the front robot (+1 left of the socket's axis), once chosen.
    side: f64,
    /// The leg it drives, whether backwards and to where, once chosen; the way it backs away.
    leg: Option<(Leg, bool, DVec2)>,
    away: f64,
}

pub(super) enum Outcome {
    Driving,
    Dock,
    Failed(String),
}

/// The rear robot's situation in the socket's frame.
struct Scene {
    /// R of the rear robot and its heading relative to the front robot's.
    at: DVec2,
    heading: f64,
    /// Where R stands once the male tip is on the staging point.
    staging: DVec2,
    /// The front robot's bodies, and that box grown by the room the rear robot needs to turn.
    body: Box2,
    turn_room: Box2,
}

impl AutoDock {
    pub fn new(front: usize, rear: usize) -> Self {
        Self {
            front,
            rear,
            phase: AutoDockPhase::Travel,
            time: 0.0,
            twist: Twist::ZERO,
            side: 0.0,
            leg: None,
            away: 0.0,
        }
    }

    fn scene(&self, floor: &Floor) -> Option<Scene> {
        let (fr, rr) = (floor.robot_of(self.front)?, floor.robot_of(self.rear)?);
        let (rear_socket, _) = floor.connectors(self.front);
        let (_, tip) = floor.connectors(self.rear);
        let tail = floor.modules[self.front].pose;
        let socket = tail.transform_point(DVec2::new(rear_socket, 0.0));
        let local = |p: DVec2| DVec2::from_angle(-tail.theta).rotate(p - socket);
        let body = Box2::around(
            fr.modules
                .iter()
                .filter_map(|&m| floor.footprint(m))
                .flatten()
                .map(local),
        );
        let chain = rr.chain();
        let reach = (0..chain.len())
            .map(|k| chain.axle_x(k).abs())
            .fold(0.0, f64::max)
            + floor.body_radius();
        let pose = rr.pose;
        Some(Scene {
            at: local(pose.position()),
            heading: wrap(pose.theta - tail.theta),
            staging: DVec2::new(-(STAGING + tip + chain.axle_x(0)), 0.0),
            body,
            turn_room: body.inflate(reach + ROOM),
        })
    }

    pub fn update(&mut self, floor: &Floor, dt: f64) -> Outcome {
        self.time += dt;
        let (Some(fr), Some(rr)) = (floor.robot_of(self.front), floor.robot_of(self.rear)) else {
            return Outcome::Failed("a module left the floor".to_owned());
        };
        if fr.tail() != self.front || rr.head() != self.rear {
            return Outcome::Failed("the robots were re-coupled while it drove".to_owned());
        }
        let capture = floor.capture_of(self.front, self.rear);
        let limits = floor.params.docking;
        if self.time > TIMEOUT {
            let why = check(&capture, &limits)
                .err()
                .map_or_else(|| "in capture but not seated".to_owned(), |e| e.to_string());
            return Outcome::Failed(format!("gave up after {TIMEOUT} s: {why}"));
        }
        let Some(s) = self.scene(floor) else {
            return Outcome::Failed("a module left the floor".to_owned());
        };
        self.twist = Twist::ZERO;
        if matches!(self.phase, AutoDockPhase::Travel | AutoDockPhase::Face)
            && s.turn_room.contains(s.at)
        {
            self.phase = AutoDockPhase::Clear;
            self.away = 0.0;
        }
        match self.phase {
            AutoDockPhase::Clear => {
                if !s.turn_room.inflate(ROOM / 2.0).contains(s.at) {
                    self.phase = AutoDockPhase::Travel;
                    self.leg = None;
                    return Outcome::Driving;
                }
                if self.away == 0.0 {
                    self.away = away_from(&s);
                }
                self.twist = Twist::new(self.away * CLEAR_SPEED, 0.0, 0.0);
            }
            AutoDockPhase::Travel => {
                if self.side == 0.0 {
                    self.side = if s.at.y >= 0.0 { 1.0 } else { -1.0 };
                }
                let at_least = self.leg.map_or(Leg::FrontCorner, |(l, _, _)| l);
                let (leg, points) = route(s.at, s.staging, s.turn_room, self.side, WIDE, at_least);
                let (reverse, goal) = match self.leg {
                    Some((l, r, goal)) if l == leg => (r, goal),
                    _ => {
                        let r = backwards_first(s.at, s.heading, &points);
                        let goal = points.first().copied().unwrap_or(s.staging);
                        self.leg = Some((leg, r, goal));
                        (r, goal)
                    }
                };
                let to_goal = goal - s.at;
                let dist = to_goal.length();
                let bearing = to_goal.y.atan2(to_goal.x);
                let facing = if reverse {
                    wrap(s.heading + std::f64::consts::PI)
                } else {
                    s.heading
                };
                let off = wrap(bearing - facing);
                let passed = dist < 20.0 && to_goal.dot(DVec2::from_angle(facing)) <= 0.0;
                if leg == Leg::Staging && (dist < 3.0 || passed) {
                    self.phase = AutoDockPhase::Face;
                    self.leg = None;
                    return Outcome::Driving;
                }
                let turn = (2.5 * off).clamp(-1.0, 1.0);
                let sign = if reverse { -1.0 } else { 1.0 };
                self.twist = if off.abs() > 0.2 && dist > 20.0 {
                    Twist::new(0.0, 0.0, turn)
                } else {
                    // Near the goal a sideways error would turn it round: steer less.
                    let steer = turn * (dist / 20.0).min(1.0);
                    Twist::new(sign * (1.5 * dist).min(120.0) * off.cos(), 0.0, steer)
                };
            }
            AutoDockPhase::Face => {
                if s.heading.abs() < 0.3f64.to_radians() {
                    self.phase = AutoDockPhase::Approach;
                    return Outcome::Driving;
                }
                self.twist = Twist::new(0.0, 0.0, (-3.0 * s.heading).clamp(-1.0, 1.0));
            }
            AutoDockPhase::Approach => {
                let stuck = capture.gap < limits.gap && check(&capture, &limits).is_err();
                if capture.lateral.abs() > 4.0 * limits.lateral
                    || s.heading.abs() > 3.0 * limits.heading.to_radians()
                    || capture.gap > STAGING * 1.5
                    || stuck && capture.closing_speed.abs() < 1.0
                {
                    self.phase = AutoDockPhase::Travel;
                    self.side = 0.0;
                    return Outcome::Driving;
                }
                if check(&capture, &limits).is_ok() && capture.gap <= limits.gap / 2.0 {
                    return Outcome::Dock;
                }
                let wanted = -(capture.lateral / 80.0).atan();
                let v = if capture.gap > 30.0 { APPROACH } else { CREEP };
                self.twist = Twist::new(v, 0.0, (4.0 * (wanted - s.heading)).clamp(-0.8, 0.8));
            }
        }
        Outcome::Driving
    }
}

/// Forwards (+1) or backwards (-1) along its heading, whichever leads away from the
/// front robot's body: off the face it is nearest, or, alongside it, out past its nearer end.
fn away_from(s: &Scene) -> f64 {
    let ahead = DVec2::from_angle(s.heading);
    let off = s.at - s.body.nearest(s.at);
    let along = off.dot(ahead);
    let toward_end = (s.at - (s.body.lo + s.body.hi) / 2.0).dot(ahead);
    let pick = if along.abs() > 0.3 * off.length() {
        along
    } else {
        toward_end
    };
    if pick >= 0.0 { 1.0 } else { -1.0 }
}
