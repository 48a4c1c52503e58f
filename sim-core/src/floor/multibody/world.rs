//! The rapier world of the floor: its sets, the solver's settings and the floor itself
//! (the ground and the walls), and what ties each rapier body to a module.

use rapier3d_f64::prelude::*;

use super::convert::{M, metres};
use super::dispatch::ConvexContacts;
use super::{MultibodyParams, World};
use crate::floor::Wall;

/// Collision groups: the ground, the walls, the chassis boxes, and what treads the floor
/// (rollers, tyres, caster balls). Treads meet only the ground; a chassis meets the
/// ground, the walls and other chassis; the couplings switch off the contact between
/// the two chassis they join.
pub(super) const GROUND: Group = Group::GROUP_1;
pub(super) const WALL: Group = Group::GROUP_2;
pub(super) const CHASSIS: Group = Group::GROUP_3;
pub(super) const TREAD: Group = Group::GROUP_4;

/// A contact's natural frequency (Hz) and damping ratio (see [`World::new`]).
const CONTACT_FREQUENCY: f64 = 250.0;
const CONTACT_DAMPING: f64 = 2.0;
/// Height of a wall (mm): above any chassis.
const WALL_HEIGHT: f64 = 200.0;

/// rapier's scale for its tolerances (m): the robot is a tenth of a metre, not rapier's
/// human-sized metre, so contacts are predicted 2 mm ahead, not 20 mm (fewer contacts
/// between rollers and the floor to solve), and penetration is pushed out at most at
/// 0.3 m/s.
const LENGTH_UNIT: f64 = 0.1;

impl World {
    /// An empty world: the ground, no walls, no modules, stepped as `p` says.
    pub(super) fn new(p: &MultibodyParams, friction: f64) -> Self {
        // rapier softens a contact by its effective mass: at its default (60 Hz) a 6 g
        // roller's contact is a 1 N/mm spring and a loaded roller sinks millimetres. At
        // 250 Hz it is 15 N/mm, a rubber roller's (it sinks 0.15 mm under its 2.5 N), and
        // overdamped as rubber is. Stiffer, at 0.5 ms substeps, the rollers chatter: at
        // 500 Hz a lone module hopped off the floor within seconds of turning. Stated in
        // Hz, the spring is the same whatever the step.
        let contact = SpringCoefficients::new(CONTACT_FREQUENCY, CONTACT_DAMPING);
        let integration = IntegrationParameters {
            length_unit: LENGTH_UNIT,
            num_solver_iterations: (p.solver_iterations.round() as usize).max(1),
            num_internal_pgs_iterations: (p.pgs_iterations.round() as usize).max(1),
            contact_softness: contact,
            static_contact_softness: contact,
            // Stiff chains of light rollers on heavier hubs converge better from the
            // last step's joint impulses.
            warmstart_joints: true,
            // Coulomb friction at each contact point: rapier's simplified model adds a
            // twist friction that resists a roller turning about the contact normal (a
            // roller off the wheel's bottom has that turn), which a point contact does not
            // resist, and it held a strafing pair to 80 % of its speed.
            friction_model: FrictionModel::Coulomb,
            ..IntegrationParameters::default()
        };
        let mut colliders = ColliderSet::new();
        let ground = colliders.insert(
            ColliderBuilder::new(SharedShape::halfspace(Vector::Z))
                .friction(friction)
                .collision_groups(InteractionGroups::new(
                    GROUND,
                    CHASSIS | TREAD,
                    InteractionTestMode::And,
                ))
                .user_data(u128::MAX)
                .build(),
        );
        Self {
            bodies: RigidBodySet::new(),
            colliders,
            joints: ImpulseJointSet::new(),
            multibody: MultibodyJointSet::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::default(),
            narrow_phase: NarrowPhase::with_query_dispatcher(ConvexContacts),
            soft: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            pipeline: PhysicsPipeline::new(),
            integration,
            ground,
            walls: Vec::new(),
            modules: Vec::new(),
            couplings: Vec::new(),
            loads: Default::default(),
            written: Vec::new(),
        }
    }

    /// Puts a wall on the floor: a fixed box as high as [`WALL_HEIGHT`].
    pub(super) fn add_wall(&mut self, wall: &Wall) {
        let half = |v: f64| v * M / 2.0;
        let pose = Pose3::from_parts(
            metres(wall.centre.extend(WALL_HEIGHT / 2.0)),
            super::convert::yaw(wall.theta),
        );
        let handle = self.colliders.insert(
            ColliderBuilder::cuboid(half(wall.length), half(wall.width), half(WALL_HEIGHT))
                .position(pose)
                .collision_groups(InteractionGroups::new(
                    WALL,
                    CHASSIS,
                    InteractionTestMode::And,
                ))
                .user_data(u128::MAX - 1)
                .build(),
        );
        self.walls.push(handle);
    }

    /// One rapier step of `dt` seconds.
    pub(super) fn step(&mut self, dt: f64) {
        self.integration.dt = dt;
        self.pipeline.step(
            Vector::new(0.0, 0.0, -crate::floor::params::GRAVITY * M),
            &self.integration,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.joints,
            &mut self.multibody,
            &mut self.soft,
            &mut self.ccd,
            &(),
            &(),
        );
    }
}
