//! A top-down 2D view of the robot on a 100 mm grid, drawn with egui's painter.
//! It stands in for the wgpu 3D scene until that exists.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Ui, pos2, vec2};
use omnimod_sim::glam::DVec2;
use omnimod_sim::{Pose, Twist};

use crate::motion::Motion;
use crate::palette;
use crate::robot::{Drive, Robot};

const GRID_MM: f64 = 100.0;
/// Half the width (mm) of a wheel's tread as drawn.
const WHEEL_HALF_WIDTH: f64 = 10.0;
/// Gap (mm) left between docked modules so each reads as its own body.
const DOCK_GAP: f64 = 4.0;
/// The view shows at least this much floor (mm), so a short chain's grid and
/// path stay readable instead of one module filling the screen.
const MIN_SPAN_MM: f64 = 900.0;

const TRAIL: (u8, u8, u8) = (90, 200, 120);
const VELOCITY: Color32 = Color32::from_rgb(60, 200, 90);
/// The arrow shows this many seconds of motion: at the speeds a 30 rpm wheel
/// allows, one second is too short an arrow to read.
const ARROW_S: f64 = 2.0;

/// Where the view looks (world mm). It stays put until the robot nears an
/// edge and then pans with it, so motion reads against a still grid.
#[derive(Debug, Default)]
pub struct Camera {
    centre: DVec2,
}

impl Camera {
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

/// World (mm, y up) to screen (pixels, y down).
struct View {
    rect: Rect,
    centre: DVec2,
    scale: f64,
}

impl View {
    fn to_screen(&self, p: DVec2) -> Pos2 {
        let d = (p - self.centre) * self.scale;
        let c = self.rect.center();
        pos2(c.x + d.x as f32, c.y - d.y as f32)
    }

    fn half_extent(&self) -> DVec2 {
        DVec2::new(f64::from(self.rect.width()), f64::from(self.rect.height())) / (2.0 * self.scale)
    }
}

pub fn show(
    ui: &mut Ui,
    robot: &Robot,
    drive: Option<&Drive>,
    motion: &Motion,
    camera: &mut Camera,
) {
    let (response, painter) = ui.allocate_painter(ui.available_size(), Sense::hover());
    let rect = response.rect;
    if rect.width() < 1.0 || rect.height() < 1.0 {
        return;
    }
    let chain_len = robot.chain().len() as f64 * robot.chain().geometry().p;
    let span = (1.6 * chain_len).max(MIN_SPAN_MM);
    let scale = f64::from(rect.width().min(rect.height())) / span;
    let pose = motion.pose();
    let mut view = View {
        rect,
        centre: camera.centre,
        scale,
    };
    follow(camera, &view, pose.position(), chain_len / 2.0 + GRID_MM);
    view.centre = camera.centre;

    let visuals = ui.visuals();
    painter.rect_filled(rect, 0.0, visuals.extreme_bg_color);
    grid(&painter, &view, visuals.weak_text_color());
    trail(&painter, &view, motion);
    robot_shapes(&painter, &view, robot, drive, pose, visuals.text_color());
    if let Some(drive) = drive {
        velocity(&painter, &view, pose, drive.achieved);
    }
    painter.text(
        rect.left_bottom() + vec2(8.0, -8.0),
        Align2::LEFT_BOTTOM,
        "grid 100 mm · green arrow: where R goes in 2 s · trail: path of R",
        FontId::proportional(12.0),
        visuals.weak_text_color(),
    );
}

/// Pans the camera just enough to keep `target` (with `margin` mm around it) in view.
fn follow(camera: &mut Camera, view: &View, target: DVec2, margin: f64) {
    let room = (view.half_extent() - DVec2::splat(margin)).max(DVec2::ZERO);
    camera.centre = camera.centre.clamp(target - room, target + room);
}

fn grid(painter: &egui::Painter, view: &View, colour: Color32) {
    let minor = Stroke::new(1.0, colour.gamma_multiply(0.25));
    let major = Stroke::new(1.0, colour.gamma_multiply(0.6));
    // Below a few pixels the minor lines blur into a grey sheet; keep the metre lines.
    let show_minor = GRID_MM * view.scale >= 6.0;
    let half = view.half_extent();
    let lo = view.centre - half;
    let hi = view.centre + half;
    let lines = |from: f64, to: f64| (from / GRID_MM).ceil() as i64..=(to / GRID_MM).floor() as i64;
    for i in lines(lo.x, hi.x) {
        let x = i as f64 * GRID_MM;
        if i % 10 == 0 || show_minor {
            let stroke = if i % 10 == 0 { major } else { minor };
            let a = view.to_screen(DVec2::new(x, lo.y));
            let b = view.to_screen(DVec2::new(x, hi.y));
            painter.line_segment([a, b], stroke);
        }
    }
    for j in lines(lo.y, hi.y) {
        let y = j as f64 * GRID_MM;
        if j % 10 == 0 || show_minor {
            let stroke = if j % 10 == 0 { major } else { minor };
            let a = view.to_screen(DVec2::new(lo.x, y));
            let b = view.to_screen(DVec2::new(hi.x, y));
            painter.line_segment([a, b], stroke);
        }
    }
}

fn trail(painter: &egui::Painter, view: &View, motion: &Motion) {
    let points = motion.trail();
    let n = points.len().max(1) as f32;
    let (r, g, b) = TRAIL;
    for (i, (a, b_)) in points.iter().zip(points.iter().skip(1)).enumerate() {
        // Older points fade out, so the direction of travel can be read off the trail.
        let alpha = (30.0 + 225.0 * i as f32 / n) as u8;
        let colour = Color32::from_rgba_unmultiplied(r, g, b, alpha);
        painter.line_segment(
            [view.to_screen(*a), view.to_screen(*b_)],
            Stroke::new(2.0, colour),
        );
    }
}

/// A rectangle given in the robot frame, drawn where the pose puts it.
fn body_rect(view: &View, pose: Pose, centre: DVec2, half: DVec2) -> Vec<Pos2> {
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .into_iter()
        .map(|(sx, sy)| view.to_screen(pose.transform_point(centre + half * DVec2::new(sx, sy))))
        .collect()
}

fn robot_shapes(
    painter: &egui::Painter,
    view: &View,
    robot: &Robot,
    drive: Option<&Drive>,
    pose: Pose,
    text: Color32,
) {
    let chain = robot.chain();
    let g = chain.geometry();
    let outline = Stroke::new(1.0, text.gamma_multiply(0.8));
    let body_half = DVec2::new(
        g.p / 2.0 - DOCK_GAP,
        (g.w - WHEEL_HALF_WIDTH - DOCK_GAP).max(4.0),
    );
    let font = FontId::proportional((body_half.y * view.scale * 0.45).clamp(0.0, 16.0) as f32);
    for (k, ty) in chain.modules().iter().enumerate() {
        let centre = DVec2::new(chain.axle_x(k), 0.0);
        let corners = body_rect(view, pose, centre, body_half);
        painter.add(Shape::convex_polygon(
            corners,
            palette::module(*ty),
            outline,
        ));
        if font.size >= 8.0 {
            let at = view.to_screen(pose.transform_point(centre));
            painter.text(
                at,
                Align2::CENTER_CENTER,
                format!("M{} {ty}", k + 1),
                font.clone(),
                Color32::WHITE,
            );
        }
    }
    // A chevron on the front module shows which way x_R points.
    let nose = chain.axle_x(0) + body_half.x;
    let c = body_half.y * 0.35;
    let chevron = [
        DVec2::new(nose - 1.2 * c, c),
        DVec2::new(nose - 0.2 * c, 0.0),
        DVec2::new(nose - 1.2 * c, -c),
    ]
    .map(|p| view.to_screen(pose.transform_point(p)));
    painter.line(chevron.to_vec(), Stroke::new(2.5, Color32::WHITE));

    let over = drive.map(|d| d.over_limit.as_slice()).unwrap_or_default();
    for (i, wheel) in robot.wheels().iter().enumerate() {
        let fill = if over.get(i).copied().unwrap_or(false) {
            palette::OVER_LIMIT
        } else {
            Color32::from_gray(55)
        };
        let corners = body_rect(
            view,
            pose,
            wheel.position,
            DVec2::new(g.r, WHEEL_HALF_WIDTH),
        );
        painter.add(Shape::convex_polygon(corners, fill, outline));
        // Stripes along the ground roller's axis: the one direction this wheel pins.
        let axis = wheel.roller_axis() * (WHEEL_HALF_WIDTH * 0.9);
        for s in [-0.55, 0.0, 0.55] {
            let c = wheel.position + DVec2::new(s * g.r, 0.0);
            let ends = [c - axis, c + axis].map(|p| view.to_screen(pose.transform_point(p)));
            painter.line_segment(ends, Stroke::new(1.0, Color32::from_gray(170)));
        }
    }

    if let Some((q, _)) = robot.kinematics().free_motion() {
        let at = view.to_screen(pose.transform_point(q));
        let stroke = Stroke::new(2.0, text);
        painter.line_segment([at - vec2(6.0, 6.0), at + vec2(6.0, 6.0)], stroke);
        painter.line_segment([at - vec2(6.0, -6.0), at + vec2(6.0, -6.0)], stroke);
        painter.text(
            at + vec2(8.0, -8.0),
            Align2::LEFT_BOTTOM,
            "Q",
            FontId::proportional(14.0),
            text,
        );
    }
    painter.circle_filled(view.to_screen(pose.position()), 3.0, text);
}

/// The velocity of R as an arrow and the turn as an arc, both over [`ARROW_S`].
fn velocity(painter: &egui::Painter, view: &View, pose: Pose, twist: Twist) {
    let origin = view.to_screen(pose.position());
    let v = pose.world_twist(twist.to_vec()).truncate() * (view.scale * ARROW_S);
    let arrow = vec2(v.x as f32, -v.y as f32);
    if arrow.length() > 2.0 {
        painter.arrow(origin, arrow, Stroke::new(2.5, VELOCITY));
    }
    if twist.omega.abs() > 1e-3 {
        // Screen y points down, so a positive (counter-clockwise) turn is a negative screen angle.
        let start = -pose.theta as f32;
        let sweep = -(twist.omega * ARROW_S) as f32;
        let radius = 30.0;
        let points: Vec<Pos2> = (0..=24)
            .map(|i| origin + radius * egui::Vec2::angled(start + sweep * i as f32 / 24.0))
            .collect();
        if let Some(end) = points.last() {
            painter.circle_filled(*end, 3.5, VELOCITY);
        }
        painter.line(points, Stroke::new(2.0, VELOCITY));
    }
}
