//! The docking mechanism on the floor: capture between two robots, requests to dock,
//! undock and auto-dock, and each coupling's stages with the latch arms that follow them.

use glam::DVec2;

use super::advice::{Body, turn_drive_turn};
use super::autodock::{AutoDock, AutoDockPhase, Outcome};
use super::docking::{Capture, DockRefusal, Link, Stage, check, measure};
use super::events::FloorEventKind;
use super::manoeuvre::Manoeuvre;
use super::state::LinkEntry;
use super::{Floor, Model};
use crate::chain::MAX_MODULES;
use crate::twist::{Pose, Twist};

/// The axis of a robot's rear (female) socket, along which a male connector docks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SocketAxis {
    /// The socket's seat (world, mm): where the male tip stands once docked.
    pub origin: DVec2,
    /// Unit direction out of the socket, backwards from the robot: the side a docking
    /// module comes from. A male tip at `tip` has the capture's `gap`
    /// `direction.dot(tip - origin)` and `lateral` `(-direction).perp_dot(tip - origin)`
    /// (to the front robot's left positive).
    pub direction: DVec2,
}

impl Floor {
    /// The phase of the auto-dock driving the robot of module `m`, if one is.
    #[must_use]
    pub fn auto_dock_phase(&self, m: usize) -> Option<AutoDockPhase> {
        let head = self.robot_of(m)?.head();
        self.autodocks
            .iter()
            .find(|a| a.rear == head)
            .map(|a| a.phase)
    }

    /// Whether an auto-dock is driving any robot.
    #[must_use]
    pub fn auto_docking(&self) -> bool {
        !self.autodocks.is_empty()
    }

    /// How the rear robot's front connector stands behind the front robot's rear one.
    pub fn capture(&self, front: usize, rear: usize) -> Result<Capture, DockRefusal> {
        let (f, r) = self.ends(front, rear)?;
        Ok(self.capture_of(f, r))
    }

    /// The axis of the rear socket of the robot of module `m` (its tail module's), for
    /// drawing a docking guide; [`Floor::capture`] gives an approaching module's offset
    /// from it.
    #[must_use]
    pub fn socket_axis(&self, m: usize) -> Option<SocketAxis> {
        let t = self.robot_of(m)?.tail();
        let tail = self.modules[t].pose;
        Some(SocketAxis {
            origin: tail.transform_point(DVec2::new(self.connectors(t).0, 0.0)),
            direction: -DVec2::from_angle(tail.theta),
        })
    }

    /// What brings the male tip of the robot of `rear` onto the socket's axis of the
    /// robot of `front`: a strafe for a robot that can, else a turn-drive-turn.
    pub fn lateral_manoeuvre(&self, front: usize, rear: usize) -> Result<Manoeuvre, DockRefusal> {
        let (f, r) = self.ends(front, rear)?;
        let c = self.capture_of(f, r);
        let rr = self.robot_of(r).ok_or(DockRefusal::NoModule(r))?;
        let probe = Twist::new(0.0, 10.0, 0.0);
        let strafes = rr
            .kinematics
            .achieved(probe, &self.params.motor_limit)
            .is_ok_and(|(t, _)| (t.vy - probe.vy).abs() < 0.1 && t.omega.abs() < 1e-3);
        if strafes {
            return Ok(Manoeuvre::Strafe { left: -c.lateral });
        }
        Ok(turn_drive_turn(
            &c,
            Body {
                half_pitch: self.connectors(r).1,
                half_length: self.modules[r].design.body.length / 2.0,
                half_width: self.modules[r].design.body.width / 2.0,
            },
        ))
    }

    /// The capture of module `r`'s male connector behind module `f`'s female one.
    pub(super) fn capture_of(&self, f: usize, r: usize) -> Capture {
        let (socket, tip) = (self.connectors(f).0, self.connectors(r).1);
        let (mf, mr) = (&self.modules[f], &self.modules[r]);
        measure(
            mf.pose,
            mf.point_velocity(DVec2::new(socket, 0.0)),
            mr.pose,
            mr.point_velocity(DVec2::new(tip, 0.0)),
            (socket, tip),
        )
    }

    /// Module `m`'s connectors on its x axis (mm): the rear socket (negative) and the front tip.
    pub(super) fn connectors(&self, m: usize) -> (f64, f64) {
        self.modules.get(m).map_or_else(
            || {
                let half = self.params.geometry.p / 2.0;
                (-half, half)
            },
            |s| (s.design.connectors.rear, s.design.connectors.front),
        )
    }

    /// The front robot's tail and the rear robot's head, if they may be docked at all.
    fn ends(&self, front: usize, rear: usize) -> Result<(usize, usize), DockRefusal> {
        let fr = self.robot_of(front).ok_or(DockRefusal::NoModule(front))?;
        let rr = self.robot_of(rear).ok_or(DockRefusal::NoModule(rear))?;
        if fr.head() == rr.head() {
            return Err(DockRefusal::SameRobot);
        }
        let (f, r) = (fr.tail(), rr.head());
        // A connector is busy while a coupling at it is being made or undone.
        for l in self.links.iter().map(|e| &e.link) {
            let moving = !l.stage.locked() || l.stage == Stage::Unlatching;
            if l.front == f || (moving && l.rear == f) {
                return Err(DockRefusal::Busy(f));
            }
            if l.rear == r || (moving && l.front == r) {
                return Err(DockRefusal::Busy(r));
            }
        }
        let got = fr.modules.len() + rr.modules.len();
        if got > MAX_MODULES {
            return Err(DockRefusal::TooLong {
                got,
                max: MAX_MODULES,
            });
        }
        Ok((f, r))
    }

    /// Asks to dock the robot of `rear` behind the robot of `front`. Outside the
    /// capture tolerances it is refused, naming the measure, and nothing changes.
    pub fn dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let result = self.try_dock(front, rear);
        let message = match &result {
            Ok(()) => "accepted: the cone centres the modules, then the latch arms turn".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log(FloorEventKind::Dock, front, rear, result.is_ok(), message);
        result
    }

    fn try_dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let (f, r) = self.ends(front, rear)?;
        check(&self.capture_of(f, r), &self.params.docking).map_err(|e| match e {
            DockRefusal::Lateral { got, max, .. } => DockRefusal::Lateral {
                got,
                max,
                fix: self.lateral_manoeuvre(f, r).ok(),
            },
            other => other,
        })?;
        let path = (self.model == Model::Kinematic).then(|| self.centring_path(f, r));
        self.links.push(LinkEntry {
            link: Link {
                front: f,
                rear: r,
                stage: Stage::Centring,
                time: 0.0,
            },
            path,
        });
        self.autodocks.retain(|a| a.rear != r);
        // The mechanism holds both robots still until the pin locks.
        self.commands[r] = None;
        Ok(())
    }

    /// The rear robot's R pose now and once aligned exactly behind module `f`.
    fn centring_path(&self, f: usize, r: usize) -> (Pose, Pose) {
        let front = self.modules[f].pose;
        let Some(rear) = self.robot_of(r) else {
            return (front, front);
        };
        let head_x = rear.chain().axle_x(0);
        // The rear's cone tip on the front's socket.
        let gap = self.connectors(f).0 - self.connectors(r).1;
        let target = front.transform_point(DVec2::new(gap - head_x, 0.0));
        // The heading nearest the rear robot's, so the path does not spin a whole turn.
        let d = front.theta - rear.pose.theta;
        let theta =
            rear.pose.theta + d - (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        (rear.pose, Pose::new(target.x, target.y, theta))
    }

    /// Asks to undock between module `after` and the module behind it.
    pub fn undock(&mut self, after: usize) -> Result<(), DockRefusal> {
        let found = self
            .links
            .iter_mut()
            .find(|l| l.link.front == after && l.link.stage == Stage::Locked);
        let result = match found {
            Some(l) => {
                l.link.stage = Stage::Unlatching;
                l.link.time = 0.0;
                Ok(l.link.rear)
            }
            None if after >= self.modules.len() => Err(DockRefusal::NoModule(after)),
            None => Err(DockRefusal::NotDocked {
                front: after,
                rear: after + 1,
            }),
        };
        let rear = *result.as_ref().unwrap_or(&after);
        let message = match &result {
            Ok(_) => "accepted: the latch arms turn back".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log(FloorEventKind::Undock, after, rear, result.is_ok(), message);
        result.map(|_| ())
    }

    /// Starts the auto-dock controller: it drives the robot of `rear` into the rear
    /// connector of the robot of `front` and docks it, or reports why it cannot.
    pub fn auto_dock(&mut self, front: usize, rear: usize) -> Result<(), DockRefusal> {
        let result = self.ends(front, rear);
        if let Ok((f, r)) = result {
            self.autodocks.retain(|a| a.rear != r);
            self.autodocks.push(AutoDock::new(f, r));
        }
        let message = match &result {
            Ok(_) => "started".to_owned(),
            Err(e) => e.to_string(),
        };
        self.log(
            FloorEventKind::AutoDock,
            front,
            rear,
            result.is_ok(),
            message,
        );
        result.map(|_| ())
    }

    /// Moves every coupling on through its stages and turns the latch arms.
    pub(super) fn advance_mechanism(&mut self, dt: f64) {
        let d = self.params.docking;
        let travel = self.params.latch.travel;
        let engage = d.engage.to_radians().min(travel);
        let mut changed = false;
        let mut happened = Vec::new();
        let mut i = 0;
        while i < self.links.len() {
            let l = &mut self.links[i].link;
            l.time += dt;
            let arm = self.modules[l.rear].latch;
            let next = match l.stage {
                Stage::Centring if l.time >= d.centring_time => Some(Stage::Latching),
                Stage::Latching if arm >= engage => Some(Stage::Locked),
                Stage::Unlatching if arm < engage => Some(Stage::Separating),
                _ => None,
            };
            if let Some(s) = next {
                l.stage = s;
                l.time = 0.0;
                match s {
                    Stage::Locked => happened.push((FloorEventKind::Locked, l.front, l.rear)),
                    Stage::Separating => {
                        happened.push((FloorEventKind::Unlocked, l.front, l.rear));
                    }
                    _ => {}
                }
                changed |= matches!(s, Stage::Locked | Stage::Separating);
            }
            if l.stage == Stage::Separating && l.time >= d.separation / d.separation_speed {
                happened.push((FloorEventKind::Separated, l.front, l.rear));
                self.links.remove(i);
            } else {
                i += 1;
            }
        }
        for (kind, f, r) in happened {
            self.log(kind, f, r, true, format!("modules {f} and {r}"));
        }
        // Each arm turns towards its target at servo speed.
        let rate = d.servo_speed.to_radians() * dt;
        for m in 0..self.modules.len() {
            let target = self.latch_target(m);
            let a = &mut self.modules[m].latch;
            *a += (target - *a).clamp(-rate, rate);
        }
        if changed {
            self.rebuild_robots();
        }
    }

    /// A module's arm is up while any coupling it takes part in is latching or locked,
    /// except that the rear module of a coupling being undone turns its arm back.
    fn latch_target(&self, m: usize) -> f64 {
        let travel = self.params.latch.travel;
        let mut up = false;
        for e in &self.links {
            let l = &e.link;
            if l.rear == m && l.stage == Stage::Unlatching {
                return 0.0;
            }
            if (l.front == m || l.rear == m) && matches!(l.stage, Stage::Latching | Stage::Locked) {
                up = true;
            }
        }
        if up { travel } else { 0.0 }
    }

    /// Drives each auto-docking robot one step and docks it once in capture.
    pub(super) fn run_autodocks(&mut self, dt: f64) {
        let mut i = 0;
        while i < self.autodocks.len() {
            let mut a = self.autodocks[i].clone();
            let outcome = a.update(self, dt);
            self.autodocks[i] = a.clone();
            match outcome {
                Outcome::Driving => i += 1,
                Outcome::Dock => {
                    self.autodocks.remove(i);
                    let ok = self.dock(a.front, a.rear).is_ok();
                    self.log(
                        FloorEventKind::AutoDock,
                        a.front,
                        a.rear,
                        ok,
                        if ok {
                            "docked".to_owned()
                        } else {
                            "the final approach was refused".to_owned()
                        },
                    );
                }
                Outcome::Failed(why) => {
                    self.autodocks.remove(i);
                    self.log(FloorEventKind::AutoDock, a.front, a.rear, false, why);
                }
            }
        }
    }
}
