//! An on-screen joystick for touch screens: drag the knob, the robot translates
//! that way (up is forward, left is left); let go and it springs back.

use egui::{Color32, Sense, Stroke, Ui, Vec2};

const SIZE: f32 = 110.0;

/// Draws the stick; while it is dragged returns its deflection (forward, left), each -1 to 1,
/// and on release (0, 0) once.
pub fn show(ui: &mut Ui) -> Option<(f64, f64)> {
    let (rect, response) = ui.allocate_exact_size(Vec2::splat(SIZE), Sense::drag());
    let centre = rect.center();
    let radius = SIZE / 2.0 - 8.0;
    let mut knob = centre;
    let mut out = None;
    if response.dragged()
        && let Some(pointer) = response.interact_pointer_pos()
    {
        let mut d = pointer - centre;
        if d.length() > radius {
            d = d.normalized() * radius;
        }
        knob = centre + d;
        out = Some((f64::from(-d.y / radius), f64::from(-d.x / radius)));
    } else if response.drag_stopped() {
        out = Some((0.0, 0.0));
    }
    let painter = ui.painter();
    let visuals = ui.visuals();
    painter.circle(
        centre,
        radius + 6.0,
        visuals.extreme_bg_color,
        Stroke::new(1.5, visuals.text_color()),
    );
    painter.line_segment(
        [centre - Vec2::Y * radius, centre + Vec2::Y * radius],
        Stroke::new(1.0, visuals.weak_text_color()),
    );
    painter.line_segment(
        [centre - Vec2::X * radius, centre + Vec2::X * radius],
        Stroke::new(1.0, visuals.weak_text_color()),
    );
    painter.circle_filled(knob, 16.0, Color32::from_rgb(70, 130, 200));
    response.on_hover_text("Drag: up drives forward, left strafes left");
    out
}
