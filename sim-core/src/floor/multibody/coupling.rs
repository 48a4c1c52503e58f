//! The couplings as joints between two chassis, front module's rear connector to rear
//! module's front one, made and undone as the mechanism moves a link through its stages.
//!
//! - Centring: the lead-in cone, a soft spring (and damper) pulling the connectors
//!   together and into line, `CENTRING_STIFFNESS` of the pin's.
//! - Latching, Locked, Unlatching: the cone is seated and the pin is in (or leaving) its
//!   holes. Translation is free within the pin's play and then meets the pin's
//!   stiffness (`joint_stiffness`); pitch and roll are held by the seated cone; yaw is
//!   free within the backlash (`ContactParams::backlash`, in total), where only the
//!   joint's friction acts, and then meets the torsion stiffness (`joint_torsion`).
//! - Separating (or no link): no joint.
//!
//! The stiffness beyond the play is a spring, not a softened limit: rapier's softness
//! (a constraint's natural frequency) lets a loaded joint creep on step after step, and
//! a pair of the paper's modules folds about its coupling (each module's free turn about
//! its Q is a turn about the coupling point) under the little the rollers resist. So each
//! step, [`World::hold_pins`] measures how far each pin stands in its play and sets the
//! joint's motors: a spring (a motor towards the edge of the play, of the pin's stiffness,
//! taken implicitly by rapier) on each axis beyond it, only friction inside.

use rapier3d_f64::prelude::{
    GenericJoint, GenericJointBuilder, ImpulseJointHandle, JointAxesMask, JointAxis, MotorModel,
};

use super::World;
use super::convert::{KG_M2, M, pose};
use crate::floor::contact::reduced;
use crate::floor::{FloorParams, Stage};

/// Stiffness of the cone while it centres the modules, relative to the locked pin (as
/// in the contact model).
const CENTRING_STIFFNESS: f64 = 0.05;
/// Damping ratio of the couplings (as in the contact model).
const DAMPING_RATIO: f64 = 0.5;
/// Friction inside the yaw free play, as a share of the torsion's critical damping.
const PLAY_FRICTION: f64 = 0.05;

/// How a joined link holds its two modules.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Hold {
    /// The cone's spring.
    Cone,
    /// The pin, with its play and the backlash.
    Pin,
}

impl Hold {
    /// How a link at `stage` holds, if it is joined.
    pub(super) fn of(stage: Stage) -> Option<Self> {
        match stage {
            Stage::Centring => Some(Self::Cone),
            Stage::Latching | Stage::Locked | Stage::Unlatching => Some(Self::Pin),
            Stage::Separating => None,
        }
    }
}

/// One coupling's joints.
#[derive(Clone, Debug)]
pub(super) struct Coupling {
    pub(super) front: usize,
    pub(super) rear: usize,
    pub(super) hold: Hold,
    pub(super) joints: Vec<ImpulseJointHandle>,
    /// A pin's springs beyond its play (none for the cone).
    pub(super) springs: Option<Springs>,
}

/// A link as the world needs it: (front, rear, how it holds), with the two modules'
/// (mass kg, yaw inertia kg mm^2) for its stiffness.
pub(super) struct Wanted {
    pub(super) front: usize,
    pub(super) rear: usize,
    pub(super) hold: Hold,
    pub(super) masses: [(f64, f64); 2],
    /// The front's rear socket and the rear's front cone, along their x axes (mm).
    pub(super) connectors: (f64, f64),
}

impl World {
    /// Makes the couplings' joints match `wanted`: joints of links gone or changed are
    /// removed, joints of new ones added.
    pub(super) fn sync_couplings(&mut self, wanted: &[Wanted], p: &FloorParams) {
        let mut i = 0;
        while i < self.couplings.len() {
            let c = &self.couplings[i];
            let keep = wanted
                .iter()
                .any(|w| w.front == c.front && w.rear == c.rear && w.hold == c.hold);
            if keep {
                i += 1;
            } else {
                let c = self.couplings.remove(i);
                for j in c.joints {
                    self.joints.remove(j, true);
                }
            }
        }
        for w in wanted {
            let have = self
                .couplings
                .iter()
                .any(|c| c.front == w.front && c.rear == w.rear);
            if !have {
                self.add_coupling(w, p);
            }
        }
    }

    fn add_coupling(&mut self, w: &Wanted, p: &FloorParams) {
        let (Some(f), Some(r)) = (self.modules.get(w.front), self.modules.get(w.rear)) else {
            return;
        };
        let (fc, rc) = (f.chassis, r.chassis);
        // The connectors sit at the front chassis's origin height.
        let socket = glam::DVec3::new(w.connectors.0, 0.0, 0.0);
        let cone = glam::DVec3::new(w.connectors.1, 0.0, f.ride - r.ride);
        let handles = joints(w.hold, w.masses, socket, cone, p)
            .into_iter()
            .map(|j| self.joints.insert(fc, rc, j, true))
            .collect();
        self.couplings.push(Coupling {
            front: w.front,
            rear: w.rear,
            hold: w.hold,
            joints: handles,
            springs: (w.hold == Hold::Pin).then(|| Springs::new(w.masses, p)),
        });
    }
}

/// The joints of a coupling of modules `masses` holding as `hold`, the socket at
/// `socket` (mm, the front chassis's frame) and the cone's tip at `cone` (the rear's).
pub(super) fn joints(
    hold: Hold,
    masses: [(f64, f64); 2],
    socket: glam::DVec3,
    cone: glam::DVec3,
    p: &FloorParams,
) -> Vec<GenericJoint> {
    let c = &p.contact;
    let m = reduced(masses[0].0, masses[1].0);
    let inertia = reduced(masses[0].1, masses[1].1) * KG_M2;
    let kt = c.joint_stiffness * 1000.0;
    let kr = c.joint_torsion;
    let frames = |b: GenericJointBuilder| {
        b.local_frame1(pose(socket, rapier3d_f64::prelude::Rotation::IDENTITY))
            .local_frame2(pose(cone, rapier3d_f64::prelude::Rotation::IDENTITY))
            .contacts_enabled(false)
    };
    match hold {
        Hold::Cone => {
            let (kt, kr) = (CENTRING_STIFFNESS * kt, CENTRING_STIFFNESS * kr);
            let ct = 2.0 * DAMPING_RATIO * (kt * m).sqrt();
            let cr = 2.0 * DAMPING_RATIO * (kr * inertia).sqrt();
            let mut b = frames(GenericJointBuilder::new(JointAxesMask::empty()));
            for (axis, k, d) in [
                (JointAxis::LinX, kt, ct),
                (JointAxis::LinY, kt, ct),
                (JointAxis::LinZ, kt, ct),
                (JointAxis::AngX, kr, cr),
                (JointAxis::AngY, kr, cr),
                (JointAxis::AngZ, kr, cr),
            ] {
                b = b
                    .motor_model(axis, MotorModel::ForceBased)
                    .motor_position(axis, 0.0, k, d);
            }
            vec![b.build()]
        }
        Hold::Pin => {
            let mut pin = frames(GenericJointBuilder::new(
                JointAxesMask::ANG_X | JointAxesMask::ANG_Y,
            ));
            for axis in SPRUNG {
                pin = pin
                    .motor_model(axis, MotorModel::ForceBased)
                    .motor_velocity(axis, 0.0, 0.0);
            }
            vec![pin.build()]
        }
    }
}

/// The pin's axes that are free within its play and sprung beyond it.
const SPRUNG: [JointAxis; 4] = [
    JointAxis::LinX,
    JointAxis::LinY,
    JointAxis::LinZ,
    JointAxis::AngZ,
];

/// A pin's springs beyond its play: (half the play, stiffness, damping, friction inside)
/// in translation (m, N/m, N s/m) and in yaw (rad, N m/rad, N m s/rad).
#[derive(Clone, Copy, Debug)]
pub(super) struct Springs {
    pub(super) translation: [f64; 4],
    pub(super) yaw: [f64; 4],
}

impl Springs {
    pub(super) fn new(masses: [(f64, f64); 2], p: &FloorParams) -> Self {
        let c = &p.contact;
        let m = reduced(masses[0].0, masses[1].0);
        let inertia = reduced(masses[0].1, masses[1].1) * KG_M2;
        let (kt, kr) = (c.joint_stiffness * 1000.0, c.joint_torsion);
        let (ct, cr) = (
            2.0 * DAMPING_RATIO * (kt * m).sqrt(),
            2.0 * DAMPING_RATIO * (kr * inertia).sqrt(),
        );
        Self {
            translation: [p.multibody.pin_play * M, kt, ct, PLAY_FRICTION * ct],
            yaw: [c.backlash.to_radians() / 2.0, kr, cr, PLAY_FRICTION * cr],
        }
    }
}

impl World {
    /// Sets each pin's springs for where it stands in its play now (see the module's
    /// documentation).
    pub(super) fn hold_pins(&mut self) {
        for c in &self.couplings {
            let (Some(springs), Some(&joint)) = (c.springs, c.joints.first()) else {
                continue;
            };
            let (Some(f), Some(r)) = (self.modules.get(c.front), self.modules.get(c.rear)) else {
                continue;
            };
            let (Some(fb), Some(rb)) = (self.bodies.get(f.chassis), self.bodies.get(r.chassis))
            else {
                continue;
            };
            let (fp, rp) = (*fb.position(), *rb.position());
            let Some(j) = self.joints.get_mut(joint, false) else {
                continue;
            };
            let data = &mut j.data;
            let rel = (fp * data.local_frame1).inverse() * (rp * data.local_frame2);
            let (yaw, _, _) = rel
                .rotation
                .to_euler(rapier3d_f64::math::glamx::EulerRot::ZYX);
            let at = [rel.translation.x, rel.translation.y, rel.translation.z, yaw];
            for (k, axis) in SPRUNG.into_iter().enumerate() {
                let [half, stiffness, damping, friction] = if k < 3 {
                    springs.translation
                } else {
                    springs.yaw
                };
                let edge = at[k].clamp(-half, half);
                if at[k].abs() <= half {
                    data.set_motor(axis, 0.0, 0.0, 0.0, friction);
                } else {
                    data.set_motor(axis, edge, 0.0, stiffness, damping);
                }
            }
        }
    }
}
