//! The contact model's step: every module a planar rigid body with its design's
//! motor-driven wheels, friction at each roller (a fixed wheel's tyre grips across
//! as well as along), load on the castors and the latch's caster, and spring-damper
//! couplings.
//!
//! Velocities are advanced implicitly: friction (a regularised Coulomb law, taken
//! with its secant so it never overshoots), the motors' torque-speed lines and the
//! couplings' springs and dampers all go into one banded system per group of
//! joined modules, `(M + dt D + dt^2 K) u' = M u + dt f`. Positions then follow
//! with the new velocities (semi-implicit Euler), so a 1 ms step is stable for any
//! admissible stiffness. The parameters are in `floor/params.rs`.
//!
//! Bodies of different robots push each other apart with a stiff penalty spring and
//! damper at each point where one reaches into the other (`push`). The spring goes
//! into the same implicit system as everything else, the groups in touch solved
//! together, so it is as stable as the couplings are and may be as stiff. Walls push
//! the bodies that reach into them the same way, as bodies that never move.

mod band;
mod push;

pub(super) use band::BandCholesky;
use push::{BodyContact, WallContact};

use glam::DVec2;

use super::events::FloorEventKind;
use super::params::{ContactParams, GRAVITY};
use super::{Floor, Model, Stage};
use crate::design::WheelKind;
use crate::module::Wheel;
use crate::routine::Command;
use crate::twist::Twist;

/// Unknowns of a module's body: vx, vy, omega (world frame). Its wheel speeds follow,
/// as many per module as the group's module with the most driven wheels has.
const BODY_DOF: usize = 3;
/// Stiffness of a coupling while the cone centres it, relative to the locked pin.
const CENTRING_STIFFNESS: f64 = 0.05;
/// Damping ratio of the couplings (and of the bodies' contacts).
const JOINT_DAMPING: f64 = 0.5;
/// Height (mm) over which the caster's load fades as its arm lifts it off the floor.
const CASTER_CLEARANCE: f64 = 1.0;

impl Floor {
    pub(super) fn step_contact(&mut self, dt: f64) {
        self.command_wheels();
        let groups = self.joined_groups();
        let contacts = self.body_contacts(&groups);
        let walls = self.wall_contacts();
        for island in push::islands(&groups, &contacts) {
            self.step_group(&island, &contacts, &walls, dt);
        }
        self.update_robots();
        self.note_contacts(&[]);
        self.note_wall_contacts();
    }

    /// Each robot's command as wheel speed set points for its modules' motors.
    pub(super) fn command_wheels(&mut self) {
        for i in 0..self.robots.len() {
            let command = self
                .centring_command(i)
                .unwrap_or_else(|| self.command_of(i));
            let limit = self.params.motor_limit;
            let speeds = match self.robots[i].kinematics.motion(&command, &limit) {
                Ok(m) => m.wheel_speeds,
                Err(e) => {
                    let head = self.robots[i].head();
                    self.commands[head] = None;
                    self.log(FloorEventKind::Command, head, head, false, e.to_string());
                    vec![0.0; self.robots[i].chain().wheel_count()]
                }
            };
            let mut at = 0;
            for &m in &self.robots[i].modules {
                let cmd = &mut self.modules[m].wheel_command;
                for c in cmd.iter_mut() {
                    *c = speeds.get(at).copied().unwrap_or(0.0);
                    at += 1;
                }
            }
        }
    }

    /// While the cone centres it, the rear robot drives its connector onto the socket.
    fn centring_command(&self, i: usize) -> Option<Command> {
        if self.model == Model::Kinematic {
            return None;
        }
        let head = self.robots[i].head();
        let l = self
            .links
            .iter()
            .map(|e| &e.link)
            .find(|l| l.rear == head && l.stage == Stage::Centring)?;
        let c = self.capture_of(l.front, l.rear);
        let d = self.params.docking;
        let t = (d.centring_time / 2.0).max(0.05);
        let v = d.approach_speed;
        Some(Command::Twist(Twist::new(
            (c.gap / t).clamp(-v, v),
            (-c.lateral / t).clamp(-v, v),
            -c.heading.to_radians() / t,
        )))
    }

    /// Modules joined by a connector, each run listed front to rear.
    fn joined_groups(&self) -> Vec<Vec<usize>> {
        let n = self.modules.len();
        let mut behind = vec![None; n];
        let mut has_front = vec![false; n];
        for e in &self.links {
            if e.link.stage.joined() {
                behind[e.link.front] = Some(e.link.rear);
                has_front[e.link.rear] = true;
            }
        }
        (0..n)
            .filter(|&m| !has_front[m])
            .map(|head| {
                let mut g = vec![head];
                while let Some(next) = g.last().and_then(|&m| behind[m]) {
                    if g.contains(&next) {
                        break;
                    }
                    g.push(next);
                }
                g
            })
            .collect()
    }

    /// Steps modules solved together: joined groups one after another, and the
    /// contacts between them and with the walls.
    fn step_group(
        &mut self,
        group: &[usize],
        contacts: &[BodyContact],
        walls: &[WallContact],
        dt: f64,
    ) {
        let c = self.params.contact;
        let latch = self.params.latch;
        let rollers = self.params.rollers;
        let dof = self.group_dof(group);
        let n = group.len() * dof;
        let joints = if group.len() > 1 { dof + 2 } else { dof - 1 };
        let bw = joints.max(push::bandwidth(group, contacts, dof));
        let mut solver = std::mem::replace(&mut self.solver, BandCholesky::zeros(0, 0));
        solver.reset(n, bw);
        let mut u = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        let jw = c.wheel_inertia;
        let motor = c.motor();
        let eps = c.slip_speed;
        let mut loads = Vec::with_capacity(group.len());

        for (k, &m) in group.iter().enumerate() {
            let b = k * dof;
            let (mass, inertia) = self.mass_of(m);
            let s = &self.modules[m];
            let body = [s.velocity.x, s.velocity.y, s.velocity.z];
            for (d, (v, inertia)) in body.into_iter().zip([mass, mass, inertia]).enumerate() {
                u[b + d] = v;
                solver.add(b + d, b + d, inertia);
                rhs[b + d] = inertia * v;
            }
            for w in 0..dof - BODY_DOF {
                let v = s.wheel_speed.get(w).copied().unwrap_or(0.0);
                u[b + BODY_DOF + w] = v;
                solver.add(b + BODY_DOF + w, b + BODY_DOF + w, jw);
                rhs[b + BODY_DOF + w] = jw * v;
            }
            let lift = latch.caster_lift(s.latch);
            let caster_share = c.caster_load * (1.0 - lift / CASTER_CLEARANCE).clamp(0.0, 1.0);
            let weight = mass * GRAVITY;
            let supports = s.design.wheels.len().max(1) as f64;
            let wheel_load = weight * (1.0 - caster_share) / supports;
            // Newtons, for the module's state: a lumped model's loads are static and equal.
            loads.push((m, wheel_load / 1000.0, weight * caster_share / 1000.0));
            let rot = DVec2::from_angle(s.pose.theta);
            for (w, local) in s.design.driven_wheels(0, 0.0).enumerate() {
                let rho = rot.rotate(local.position);
                let drive = rot.rotate(local.drive_direction());
                let axis = rot.rotate(local.roller_axis());
                let across = axis.perp();
                let radius = rolling_radius(
                    &local,
                    &c,
                    roller_count(s.kind.paper().is_some(), &local, &rollers),
                    s.wheel_angle[w],
                );
                let wi = b + BODY_DOF + w;
                // A fixed wheel's tyre grips across as well as along; rollers spin freely across.
                let sideways = if local.kind == WheelKind::Fixed {
                    c.friction
                } else {
                    c.roller_resistance
                };
                for (dir, coeff) in [(axis, c.friction), (across, sideways)] {
                    let row = [
                        (b, dir.x),
                        (b + 1, dir.y),
                        (b + 2, dir.dot(rho.perp())),
                        (wi, -radius * drive.dot(dir)),
                    ];
                    let slip: f64 = row.iter().map(|&(i, v)| v * u[i]).sum();
                    let damping = coeff * wheel_load / (slip * slip + eps * eps).sqrt();
                    solver.add_outer(&row, dt * damping);
                }
                // The motor's torque, linear in the new speed on the side of the duty's
                // limit it is on now, goes into the implicit step: it never overshoots.
                let (k, set_point) = motor.linear(s.wheel_command[w], s.wheel_speed[w]);
                solver.add(wi, wi, dt * k);
                rhs[wi] += dt * k * set_point;
            }
            let caster = DVec2::new(latch.caster_x(s.latch), 0.0);
            let loads = std::iter::once((caster, weight * caster_share))
                .chain(s.design.castors().map(|p| (p, wheel_load)));
            for (at, load) in loads.filter(|(_, l)| *l > 0.0) {
                let rho = rot.rotate(at);
                let v = s.point_velocity(at);
                let damping = c.caster_resistance * load / (v.length_squared() + eps * eps).sqrt();
                solver.add_outer(&[(b, 1.0), (b + 2, -rho.y)], dt * damping);
                solver.add_outer(&[(b + 1, 1.0), (b + 2, rho.x)], dt * damping);
            }
        }
        self.add_joints(group, &mut solver, &mut rhs, dt, dof);
        self.add_pushes(group, contacts, &mut solver, &mut rhs, dt, dof);
        self.add_wall_pushes(group, walls, &mut solver, &mut rhs, dt, dof);

        if !solver.solve(&mut rhs) || rhs.iter().any(|v| !v.is_finite()) {
            // Cannot happen for admissible parameters (the matrix is positive definite);
            // if it does, the group stops rather than carrying a NaN.
            rhs.iter_mut().for_each(|v| *v = 0.0);
            self.log(
                FloorEventKind::Command,
                group[0],
                group[0],
                false,
                "the contact solver failed; the robot stopped".to_owned(),
            );
        }
        self.solver = solver;
        for (m, wheel, caster) in loads {
            let s = &mut self.modules[m];
            s.wheel_load.iter_mut().for_each(|l| *l = wheel);
            s.caster_load = caster;
        }
        self.integrate_group(group, &rhs, dt, dof);
    }

    fn add_joints(
        &self,
        group: &[usize],
        solver: &mut BandCholesky,
        rhs: &mut [f64],
        dt: f64,
        dof: usize,
    ) {
        let c = self.params.contact;
        for k in 1..group.len() {
            let (f, r) = (group[k - 1], group[k]);
            let ((mf, jf), (mr, jr)) = (self.mass_of(f), self.mass_of(r));
            let (meff, ieff) = (reduced(mf, mr), reduced(jf, jr));
            let Some(link) = self
                .links
                .iter()
                .map(|e| &e.link)
                .find(|l| l.front == f && l.rear == r && l.stage.joined())
            else {
                continue;
            };
            let scale = if link.stage == Stage::Centring {
                CENTRING_STIFFNESS
            } else {
                1.0
            };
            let kt = c.joint_stiffness * 1000.0 * scale;
            let ct = 2.0 * JOINT_DAMPING * (kt * meff).sqrt();
            let kr = c.joint_torsion * 1e6 * scale;
            let cr = 2.0 * JOINT_DAMPING * (kr * ieff).sqrt();
            let (bf, br) = ((k - 1) * dof, k * dof);
            let (mf, mr) = (&self.modules[f], &self.modules[r]);
            let socket = DVec2::new(mf.design.connectors.rear, 0.0);
            let cone = DVec2::new(mr.design.connectors.front, 0.0);
            let rf = DVec2::from_angle(mf.pose.theta).rotate(socket);
            let rr = DVec2::from_angle(mr.pose.theta).rotate(cone);
            let e = (mf.pose.position() + rf) - (mr.pose.position() + rr);
            for axis in 0..2 {
                let row = [
                    (bf + axis, 1.0),
                    (bf + 2, rf.perp()[axis]),
                    (br + axis, -1.0),
                    (br + 2, -rr.perp()[axis]),
                ];
                solver.add_outer(&row, dt * (ct + dt * kt));
                for (i, v) in row {
                    rhs[i] -= dt * kt * e[axis] * v;
                }
            }
            let half_play = c.backlash.to_radians() / 2.0;
            let twist = mf.pose.theta - mr.pose.theta;
            let beyond = twist - twist.clamp(-half_play, half_play);
            let row = [(bf + 2, 1.0), (br + 2, -1.0)];
            if beyond == 0.0 {
                // Inside the free play only the joint's friction acts.
                solver.add_outer(&row, dt * 0.05 * cr);
            } else {
                solver.add_outer(&row, dt * (cr + dt * kr));
                for (i, v) in row {
                    rhs[i] -= dt * kr * beyond * v;
                }
            }
        }
    }

    /// Moves a group's modules with their new velocities and updates wheels and rollers.
    fn integrate_group(&mut self, group: &[usize], u: &[f64], dt: f64, dof: usize) {
        let c = self.params.contact;
        let motor = c.motor();
        let rollers = self.params.rollers;
        let tau = std::f64::consts::TAU;
        for (k, &m) in group.iter().enumerate() {
            let b = k * dof;
            let s = &mut self.modules[m];
            s.velocity = glam::DVec3::new(u[b], u[b + 1], u[b + 2]);
            for (w, speed) in s.wheel_speed.iter_mut().enumerate() {
                *speed = u[b + BODY_DOF + w];
                let duty = motor.duty(s.wheel_command[w], *speed);
                s.energy += dt * motor.battery_power(duty, *speed);
            }
            s.pose.x += dt * u[b];
            s.pose.y += dt * u[b + 1];
            s.pose.theta += dt * u[b + 2];
            let rot = DVec2::from_angle(s.pose.theta);
            let design = std::sync::Arc::clone(&s.design);
            for (w, local) in design.driven_wheels(0, 0.0).enumerate() {
                let rho = rot.rotate(local.position);
                let axis = rot.rotate(local.roller_axis());
                let drive = rot.rotate(local.drive_direction());
                let radius = rolling_radius(
                    &local,
                    &c,
                    roller_count(s.kind.paper().is_some(), &local, &rollers),
                    s.wheel_angle[w],
                );
                let point = s.velocity.truncate() + s.velocity.z * rho.perp();
                let slip = point - drive * (radius * s.wheel_speed[w]);
                if local.kind == WheelKind::Fixed {
                    s.axle_slip[w] = slip.length();
                    s.roller_rate[w] = 0.0;
                } else {
                    s.axle_slip[w] = slip.dot(axis);
                    s.roller_rate[w] = -slip.dot(axis.perp()) / rollers.radius;
                }
                s.wheel_angle[w] = (s.wheel_angle[w] + dt * s.wheel_speed[w]).rem_euclid(tau);
                s.encoder[w] += dt * s.wheel_speed[w];
                s.roller_angle[w] = (s.roller_angle[w] + dt * s.roller_rate[w]).rem_euclid(tau);
            }
            if !(s.pose.is_finite() && s.velocity.is_finite()) {
                // Never reached for admissible inputs (tested); a safeguard against carrying NaN.
                s.velocity = glam::DVec3::ZERO;
                s.wheel_speed.iter_mut().for_each(|w| *w = 0.0);
                if !s.pose.is_finite() {
                    s.pose = crate::twist::Pose::ORIGIN;
                }
            }
        }
    }
}

/// The wheel's rolling radius at wheel angle `angle`: it dips by the ripple between
/// two rollers, once per roller as the wheel turns (a fixed wheel's tyre is round).
fn rolling_radius(wheel: &Wheel, c: &ContactParams, count: u32, angle: f64) -> f64 {
    let phase = f64::from(count) * angle;
    wheel.radius - c.roller_ripple * 0.5 * (1.0 - phase.cos())
}

/// Rollers on a wheel: the physics panel's count for the paper's modules, a design's
/// own for the others (none on a fixed wheel).
fn roller_count(paper: bool, wheel: &Wheel, rollers: &crate::roller::Rollers) -> u32 {
    if paper && wheel.kind == WheelKind::Swedish {
        rollers.count
    } else {
        wheel.rollers
    }
}

/// The reduced mass (or inertia) of two bodies joined by a spring.
pub(super) fn reduced(a: f64, b: f64) -> f64 {
    a * b / (a + b).max(f64::MIN_POSITIVE)
}

impl Floor {
    /// Unknowns per module in `group`: the body's and the most driven wheels any has.
    fn group_dof(&self, group: &[usize]) -> usize {
        BODY_DOF
            + group
                .iter()
                .map(|&m| self.modules[m].wheel_speed.len())
                .max()
                .unwrap_or(0)
    }

    /// Module `m`'s mass (kg) and moment of inertia about its origin (kg mm^2): the
    /// physics panel's for the paper's modules, a design's own for the others.
    pub(super) fn mass_of(&self, m: usize) -> (f64, f64) {
        let c = self.params.contact;
        match self.modules.get(m) {
            Some(s) if s.kind.paper().is_none() => (s.design.body.mass, s.design.body.inertia()),
            _ => (c.module_mass, c.module_inertia()),
        }
    }
}
