//! The multibody model (in progress): every chassis, wheel, roller and caster a rapier body.

mod params;

pub use params::MultibodyParams;

use super::Floor;

/// The rapier world of the floor's modules.
#[derive(Clone, Debug, Default)]
pub(super) struct World;

impl Floor {
    /// One multibody step. Until the rapier world lands this runs the contact model.
    pub(super) fn step_multibody(&mut self, dt: f64) {
        self.step_contact(dt);
    }
}
