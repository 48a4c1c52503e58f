//! Where the scene is seen from: an orbit camera (drag, scroll, pinch), a pan,
//! following the robot, and a top-down orthographic view.
//!
//! World units are mm, z up. Matrices are built relative to a local origin near
//! the target (a whole number of metres), so f32 keeps its precision however far
//! the robot drives.

use omnimod_sim::glam::camera::rh::{proj::directx, view};
use omnimod_sim::glam::{DVec2, DVec3, Mat4, Vec3};

use crate::snapshot::SceneSnapshot;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Projection {
    #[default]
    Orbit,
    /// Looking straight down, orthographic: distances on the floor read true.
    Top,
}

impl Projection {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "orbit" => Some(Self::Orbit),
            "top" => Some(Self::Top),
            _ => None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub projection: Projection,
    /// The point looked at (world mm).
    pub target: DVec3,
    /// Around z, from +x (rad).
    pub yaw: f64,
    /// Above the floor (rad).
    pub pitch: f64,
    /// From the target (mm); in the top view, half the visible height.
    pub distance: f64,
    /// Keep the target on the robot.
    pub follow: bool,
}

pub const MIN_DISTANCE: f64 = 80.0;
pub const MAX_DISTANCE: f64 = 100_000.0;
const MIN_PITCH: f64 = 0.05;
const MAX_PITCH: f64 = 1.55;
/// How much nearer one zoom step (a mouse-wheel notch) comes: a fixed fraction of the
/// distance, so each notch looks the same at every distance and the whole floor to one
/// module is about twenty notches.
pub const ZOOM_STEP: f64 = 0.1;
/// Vertical field of view of the orbit camera.
const FOV_Y: f32 = 0.75;

impl Default for Camera {
    fn default() -> Self {
        Self {
            projection: Projection::Orbit,
            target: DVec3::new(0.0, 0.0, 40.0),
            // From behind and to the right of a robot heading +x.
            yaw: -2.3,
            pitch: 0.62,
            distance: 900.0,
            follow: false,
        }
    }
}

/// What the renderer needs from a camera for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// World position of the local origin (mm, whole metres).
    pub origin: DVec3,
    pub view_proj: Mat4,
    /// Camera position in local coordinates.
    pub eye: Vec3,
    /// Unit vectors on the floor: to the view's right and away from the viewer (labels read along them).
    pub right: DVec2,
    pub forward: DVec2,
}

impl Camera {
    /// Turns the orbit by a drag of `dx`, `dy` pixels.
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw = (self.yaw - dx * 0.008).rem_euclid(std::f64::consts::TAU);
        self.pitch = (self.pitch + dy * 0.006).clamp(MIN_PITCH, MAX_PITCH);
    }

    /// Slides the target by a drag of `dx`, `dy` pixels in a view `height` pixels tall.
    pub fn pan(&mut self, dx: f64, dy: f64, height: f64) {
        if !(dx.is_finite() && dy.is_finite() && height.is_finite() && height > 0.0) {
            return;
        }
        let mm_per_px = self.visible_height() / height;
        let (forward, right) = self.floor_axes();
        let shift = (right * -dx + forward * dy) * mm_per_px;
        self.target += DVec3::new(shift.x, shift.y, 0.0);
        self.follow = false;
    }

    /// Zooms by `factor` (above 1 comes closer).
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(MIN_DISTANCE, MAX_DISTANCE);
        }
    }

    /// Zooms by `steps` wheel notches (positive comes closer; fractions for a trackpad's
    /// small scrolls), each `ZOOM_STEP` of the distance.
    pub fn zoom_steps(&mut self, steps: f64) {
        if steps.is_finite() {
            // 200 steps span more than the whole range; more would overflow the factor.
            self.zoom((1.0 - ZOOM_STEP).powf(-steps.clamp(-200.0, 200.0)));
        }
    }

    /// Looks at the floor point `p` (world mm), keeping the height of the target.
    pub fn look_at(&mut self, p: DVec2) {
        if p.is_finite() {
            self.target.x = p.x;
            self.target.y = p.y;
        }
    }

    /// Frames the floor rectangle `min`..`max` (world mm) in a view of `aspect` width over height.
    pub fn frame(&mut self, min: DVec2, max: DVec2, aspect: f64) {
        if !(min.is_finite() && max.is_finite() && aspect.is_finite() && aspect > 0.0) {
            return;
        }
        self.look_at((min + max) / 2.0);
        let size = (max - min).abs();
        // Half the height to show, with a margin, so both width and height fit.
        let half = (size.y.max(size.x / aspect) / 2.0 * 1.25).max(250.0);
        self.distance = match self.projection {
            Projection::Top => half,
            Projection::Orbit => half / f64::from(FOV_Y / 2.0).tan() * 1.1,
        }
        .clamp(MIN_DISTANCE, MAX_DISTANCE);
    }

    /// How much floor (mm) the view shows from top to bottom, near the target.
    pub fn visible_height(&self) -> f64 {
        match self.projection {
            Projection::Top => 2.0 * self.distance,
            Projection::Orbit => 2.0 * self.distance * f64::from(FOV_Y / 2.0).tan(),
        }
    }

    /// Unit vectors on the floor: away from the camera, and to its right.
    pub fn floor_axes(&self) -> (DVec2, DVec2) {
        match self.projection {
            Projection::Top => (DVec2::Y, DVec2::X),
            Projection::Orbit => {
                let forward = -DVec2::new(self.yaw.cos(), self.yaw.sin());
                (forward, DVec2::new(forward.y, -forward.x))
            }
        }
    }

    /// The matrices for a view `aspect` wide over tall.
    pub fn view(&self, aspect: f32) -> View {
        let aspect = if aspect.is_finite() && aspect > 0.0 {
            aspect
        } else {
            1.0
        };
        let origin = (self.target / 1000.0).round() * 1000.0;
        let origin = DVec3::new(origin.x, origin.y, 0.0);
        let target = (self.target - origin).as_vec3();
        let distance = self.distance.clamp(MIN_DISTANCE, MAX_DISTANCE) as f32;
        let (look, proj, eye) = match self.projection {
            Projection::Orbit => {
                let (sy, cy) = (self.yaw as f32).sin_cos();
                let (sp, cp) = (self.pitch as f32).sin_cos();
                let eye = target + Vec3::new(cy * cp, sy * cp, sp) * distance;
                let look = view::look_at_mat4(eye, target, Vec3::Z);
                let proj = directx::perspective(FOV_Y, aspect, distance * 0.02, distance * 40.0);
                (look, proj, eye)
            }
            Projection::Top => {
                let eye = target + Vec3::Z * (distance * 4.0 + 1000.0);
                let look = view::look_at_mat4(eye, target, Vec3::Y);
                let h = distance;
                let w = h * aspect;
                let proj = directx::orthographic(-w, w, -h, h, 1.0, distance * 8.0 + 4000.0);
                (look, proj, eye)
            }
        };
        let (forward, right) = self.floor_axes();
        View {
            origin,
            view_proj: proj * look,
            eye,
            right,
            forward,
        }
    }
}

/// A camera that shows the whole path so far and the robot, in a view `aspect` wide.
pub fn framed(snapshot: &SceneSnapshot, projection: Projection, aspect: f64) -> Camera {
    let mut min = DVec2::splat(f64::INFINITY);
    let mut max = DVec2::splat(f64::NEG_INFINITY);
    let mut add = |p: DVec2| {
        min = min.min(p);
        max = max.max(p);
    };
    for trail in &snapshot.trails {
        for &(_, p) in &trail.points {
            add(p);
        }
    }
    for robot in &snapshot.robots {
        let front = robot.modules.first().map_or(0.0, |m| m.axle_x) + 160.0;
        let rear = robot.modules.last().map_or(0.0, |m| m.axle_x) - 160.0;
        for corner in [
            DVec2::new(front, 160.0),
            DVec2::new(front, -160.0),
            DVec2::new(rear, 160.0),
            DVec2::new(rear, -160.0),
        ] {
            add(robot.pose.transform_point(corner));
        }
    }
    let mut camera = Camera {
        projection,
        ..Camera::default()
    };
    if min.is_finite() && max.is_finite() {
        camera.frame(min, max, aspect);
    }
    camera.target = DVec3::new(camera.target.x, camera.target.y, 40.0);
    camera
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_projects_to_the_centre() {
        for projection in [Projection::Orbit, Projection::Top] {
            let camera = Camera {
                projection,
                target: DVec3::new(12_345.0, -6_789.0, 40.0),
                ..Camera::default()
            };
            let view = camera.view(16.0 / 9.0);
            let local = (camera.target - view.origin).as_vec3();
            let clip = view.view_proj * local.extend(1.0);
            let ndc = clip.truncate() / clip.w;
            assert!(
                ndc.x.abs() < 1e-4 && ndc.y.abs() < 1e-4,
                "{projection:?} {ndc}"
            );
            assert!(
                (0.0..=1.0).contains(&ndc.z),
                "{projection:?} depth {}",
                ndc.z
            );
        }
    }

    #[test]
    fn the_top_view_has_x_to_the_right_and_y_up() {
        let camera = Camera {
            projection: Projection::Top,
            ..Camera::default()
        };
        let view = camera.view(1.0);
        let ndc = |p: Vec3| {
            let c = view.view_proj * (p - view.origin.as_vec3()).extend(1.0);
            c.truncate() / c.w
        };
        let centre = ndc(camera.target.as_vec3());
        assert!(ndc(camera.target.as_vec3() + Vec3::X * 100.0).x > centre.x);
        assert!(ndc(camera.target.as_vec3() + Vec3::Y * 100.0).y > centre.y);
    }

    #[test]
    fn controls_stay_in_range_and_ignore_nan() {
        let mut camera = Camera::default();
        camera.orbit(0.0, 1e9);
        assert!(camera.pitch <= MAX_PITCH);
        camera.zoom(1e-12);
        assert!(camera.distance <= MAX_DISTANCE);
        let before = camera;
        camera.orbit(f64::NAN, 1.0);
        camera.pan(1.0, f64::INFINITY, 100.0);
        camera.zoom(f64::NAN);
        camera.look_at(DVec2::new(f64::NAN, 0.0));
        assert_eq!(camera, before);
    }

    /// Distances of a 16:9 orbit view framing a classroom's 6 m x 4 m floor, and framing one module.
    fn floor_and_module_distances() -> (f64, f64) {
        let aspect = 16.0 / 9.0;
        let mut floor = Camera::default();
        floor.frame(
            DVec2::new(-3000.0, -2000.0),
            DVec2::new(3000.0, 2000.0),
            aspect,
        );
        let mut module = Camera::default();
        module.frame(DVec2::new(-90.0, -90.0), DVec2::new(90.0, 90.0), aspect);
        (floor.distance, module.distance)
    }

    #[test]
    fn zoom_went_from_the_whole_floor_to_one_module_in_five_wheel_clicks() {
        let (floor, module) = floor_and_module_distances();
        let mut camera = Camera {
            distance: floor,
            ..Camera::default()
        };
        let mut clicks = 0;
        while camera.distance > module && clicks < 1000 {
            let before = camera.distance;
            camera.zoom_steps(1.0);
            // Each click is the same fraction of the distance it starts from.
            assert!((camera.distance / before - (1.0 - ZOOM_STEP)).abs() < 1e-9);
            clicks += 1;
        }
        assert!(
            (15..=25).contains(&clicks),
            "{clicks} clicks from {floor} mm to {module} mm"
        );
        // And back out the same way; the distance stays within its limits.
        camera.zoom_steps(-1e6);
        assert!((camera.distance - MAX_DISTANCE).abs() < 1e-9);
        camera.zoom_steps(1e6);
        assert!((camera.distance - MIN_DISTANCE).abs() < 1e-9);
        camera.zoom_steps(f64::NAN);
        assert!((camera.distance - MIN_DISTANCE).abs() < 1e-9);
    }

    #[test]
    fn framing_fits_the_rectangle() {
        let mut camera = Camera {
            projection: Projection::Top,
            ..Camera::default()
        };
        camera.frame(DVec2::new(-1000.0, -200.0), DVec2::new(3000.0, 200.0), 2.0);
        let view = camera.view(2.0);
        for p in [
            Vec3::new(-1000.0, -200.0, 0.0),
            Vec3::new(3000.0, 200.0, 0.0),
        ] {
            let c = view.view_proj * (p - view.origin.as_vec3()).extend(1.0);
            let ndc = c.truncate() / c.w;
            assert!(ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0, "{p} at {ndc}");
        }
    }
}
