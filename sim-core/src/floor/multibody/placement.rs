//! Where a module's bodies are put as it is built, and the collision groups they join.

use rapier3d_f64::prelude::{
    Group, InteractionGroups, InteractionTestMode, Pose3, RigidBodyBuilder, Rotation, Vector,
};

/// Membership `member` of the collision groups, meeting those in `filter`.
pub(super) fn groups(member: Group, filter: Group) -> InteractionGroups {
    InteractionGroups::new(member, filter, InteractionTestMode::And)
}

/// Where a module being built is and how it moves: every body starts moving with its
/// chassis.
#[derive(Clone, Copy, Debug)]
pub(super) struct Placement {
    pub(super) chassis: Pose3,
    pub(super) linvel: Vector,
    pub(super) angvel: Vector,
}

impl Placement {
    /// A dynamic body at `at`, moving with the chassis.
    pub(super) fn body(&self, at: Pose3) -> RigidBodyBuilder {
        let r = at.translation - self.chassis.translation;
        RigidBodyBuilder::dynamic()
            .pose(at)
            .linvel(self.linvel + self.angvel.cross(r))
            .angvel(self.angvel)
            .can_sleep(false)
    }

    /// The chassis's angular velocity (rad/s, world).
    pub(super) fn angvel(&self) -> Vector {
        self.angvel
    }
}

/// The rotation of a frame turned by `angle` about its own x axis.
pub(super) fn about_x(angle: f64) -> Rotation {
    Rotation::from_rotation_x(angle)
}
