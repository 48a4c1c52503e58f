//! The narrow phase's contact dispatch, cut to the shapes this model builds.
//!
//! Every collider here is convex: chassis and wall boxes, hub cylinders, barrel rollers
//! (rounded convex hulls), caster balls and the floor's half-space. Parry's default
//! dispatcher sends such a pair to `contact_manifold_convex_convex`, and that is all this
//! one does, so contacts are exactly the default's. What it leaves out is the default's
//! code for meshes, height fields, voxels and compound shapes, and its shape casts and
//! distance queries, which nothing here asks for (no sensors, no CCD, no scene queries):
//! about 60 KB of the web page's download, gzipped (BENCHMARKS.md).

use rapier3d_f64::geometry::{ContactData, ContactManifoldData};
use rapier3d_f64::math::{Pose, Real, Vector};
use rapier3d_f64::parry::query::details::NormalConstraints;
use rapier3d_f64::parry::query::{
    ClosestPoints, Contact, ContactManifold, ContactManifoldsWorkspace, DefaultQueryDispatcher,
    NonlinearRigidMotion, PersistentQueryDispatcher, QueryDispatcher, ShapeCastHit,
    ShapeCastOptions, ShapeDistance, ShapeIntersection, Unsupported,
};
use rapier3d_f64::parry::shape::{Shape, ShapeType};

/// Contacts between convex shapes, as parry's default computes them; anything else is
/// [`Unsupported`] (rapier then skips the pair).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ConvexContacts;

type Manifold = ContactManifold<ContactManifoldData, ContactData>;

impl PersistentQueryDispatcher<ContactManifoldData, ContactData> for ConvexContacts {
    fn contact_manifolds(
        &self,
        pos12: &Pose,
        g1: &dyn Shape,
        g2: &dyn Shape,
        prediction: Real,
        manifolds: &mut Vec<Manifold>,
        _workspace: &mut Option<ContactManifoldsWorkspace>,
    ) -> Result<(), Unsupported> {
        // The pairs parry's default sends anywhere but to its convex-convex case.
        let special = |g: &dyn Shape| {
            g.as_composite_shape().is_some()
                || matches!(
                    g.shape_type(),
                    ShapeType::TriMesh | ShapeType::HeightField | ShapeType::Voxels
                )
        };
        if special(g1) || special(g2) {
            return Err(Unsupported);
        }
        if manifolds.is_empty() {
            manifolds.push(ContactManifold::new());
        }
        let Some(manifold) = manifolds.first_mut() else {
            return Err(Unsupported);
        };
        self.contact_manifold_convex_convex(pos12, g1, g2, None, None, prediction, manifold)
    }

    fn contact_manifold_convex_convex(
        &self,
        pos12: &Pose,
        g1: &dyn Shape,
        g2: &dyn Shape,
        normals1: Option<&dyn NormalConstraints>,
        normals2: Option<&dyn NormalConstraints>,
        prediction: Real,
        manifold: &mut Manifold,
    ) -> Result<(), Unsupported> {
        PersistentQueryDispatcher::<ContactManifoldData, ContactData>::contact_manifold_convex_convex(
            &DefaultQueryDispatcher,
            pos12,
            g1,
            g2,
            normals1,
            normals2,
            prediction,
            manifold,
        )
    }
}

impl QueryDispatcher for ConvexContacts {
    fn intersection_test(
        &self,
        _pos12: &Pose,
        _g1: &dyn Shape,
        _g2: &dyn Shape,
    ) -> Result<ShapeIntersection, Unsupported> {
        Err(Unsupported)
    }

    fn distance(
        &self,
        _pos12: &Pose,
        _g1: &dyn Shape,
        _g2: &dyn Shape,
    ) -> Result<ShapeDistance, Unsupported> {
        Err(Unsupported)
    }

    fn contact(
        &self,
        _pos12: &Pose,
        _g1: &dyn Shape,
        _g2: &dyn Shape,
        _prediction: Real,
    ) -> Result<Option<Contact>, Unsupported> {
        Err(Unsupported)
    }

    fn closest_points(
        &self,
        _pos12: &Pose,
        _g1: &dyn Shape,
        _g2: &dyn Shape,
        _max_dist: Real,
    ) -> Result<ClosestPoints, Unsupported> {
        Err(Unsupported)
    }

    fn cast_shapes(
        &self,
        _pos12: &Pose,
        _local_vel12: Vector,
        _g1: &dyn Shape,
        _g2: &dyn Shape,
        _options: ShapeCastOptions,
    ) -> Result<Option<ShapeCastHit>, Unsupported> {
        Err(Unsupported)
    }

    fn cast_shapes_nonlinear(
        &self,
        _motion1: &NonlinearRigidMotion,
        _g1: &dyn Shape,
        _motion2: &NonlinearRigidMotion,
        _g2: &dyn Shape,
        _start_time: Real,
        _end_time: Real,
        _stop_at_penetration: bool,
    ) -> Result<Option<ShapeCastHit>, Unsupported> {
        Err(Unsupported)
    }
}

#[cfg(test)]
mod tests {
    // Bit for bit is the point: the floats are compared exactly.
    #![allow(clippy::unwrap_used, clippy::float_cmp)]

    use rapier3d_f64::prelude::NarrowPhase;

    use crate::floor::{Floor, FloorParams, Model, Wall};
    use crate::{Command, ModuleType, Pose, Twist};

    /// Two robots and a wall, the world's narrow phase parry's default dispatcher's or ours.
    fn floor(default_dispatch: bool) -> Floor {
        let mut f = Floor::new(FloorParams::default(), Model::Multibody).unwrap();
        f.add_robot(&[ModuleType::I, ModuleType::II], Pose::ORIGIN)
            .unwrap();
        f.add_robot(&[ModuleType::II], Pose::new(-300.0, 40.0, 0.3))
            .unwrap();
        f.add_wall(Wall {
            centre: glam::DVec2::new(250.0, 0.0),
            theta: 1.2,
            length: 400.0,
            width: 20.0,
        })
        .unwrap();
        f.set_command(0, Command::Twist(Twist::new(150.0, 60.0, 0.4)))
            .unwrap();
        f.set_command(1, Command::Twist(Twist::new(120.0, 0.0, -0.8)))
            .unwrap();
        // The world built as the first step would, before anything is in its islands.
        let mut world = f.world_now();
        world.narrow_phase = if default_dispatch {
            NarrowPhase::new()
        } else {
            NarrowPhase::with_query_dispatcher(super::ConvexContacts)
        };
        world.written = f.modules.iter().map(|s| s.pose).collect();
        f.world = Some(world);
        f
    }

    #[test]
    fn the_cut_dispatch_gives_the_default_dispatchers_contacts_bit_for_bit() {
        let (mut ours, mut default) = (floor(false), floor(true));
        // Long enough for the pair to drive into the wall and the chassis to bump.
        for _ in 0..1500 {
            ours.step(0.002);
            default.step(0.002);
        }
        for (a, b) in ours.modules().iter().zip(default.modules()) {
            assert_eq!(a.pose, b.pose);
            assert_eq!(a.wheel_load, b.wheel_load);
            assert_eq!(a.caster_load, b.caster_load);
        }
        assert!(
            ours.modules()[0].pose.x > 50.0,
            "the robot drove: {:?}",
            ours.modules()[0].pose
        );
    }
}
