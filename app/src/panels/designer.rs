//! The "Module designer" window: a top view of the module where wheels are dragged
//! into place, each wheel's kind, angles, radius and rollers, the body and its
//! connectors, the gallery to start from, and J with what it means for a lone
//! module of the design, live as a wheel moves. "Save to palette" offers the design
//! in the Robot panel.
//!
//! Every control has a name a screen reader reads and works from the keyboard: the
//! wheels are picked by buttons and placed by their x and y as well as by dragging.

use egui::{
    Color32, DragValue, Pos2, Rect, Response, RichText, Role, Sense, Shape, Stroke, Ui, WidgetInfo,
    pos2, vec2,
};
use omnimod_sim::design::{GALLERY, gallery_design};
use omnimod_sim::exercise::Panel;
use omnimod_sim::glam::DVec2;
use omnimod_sim::{Design, Geometry, WheelKind, WheelSpec};

use super::view::View;
use crate::command::Command;
use crate::state::AppState;
use crate::state::designer::{
    BODY_MM, CONNECTOR_MM, Designer, DesignerEdit, MASS_KG, MAX_GAMMA_DEG, RADIUS_MM, REACH,
    ROLLERS, copy_of, wheel_words,
};
use crate::widgets::dial::{self, Reading};
use crate::widgets::format::hidden_line;
use crate::widgets::mobility;
use crate::widgets::palette::Palette;

/// What the top view's pointer is name for a screen reader.
pub const TOP_VIEW: &str = "Top view of the module: drag a wheel to move it";
/// How near (points) a press must be to a wheel's contact point to take hold of it.
const GRAB_POINTS: f32 = 18.0;
/// The smallest and largest top view (points).
const VIEW_POINTS: std::ops::RangeInclusive<f32> = 140.0..=340.0;
/// Room around the design in the top view (mm).
const VIEW_MARGIN: f64 = 50.0;

/// A wheel being dragged in the top view.
#[derive(Clone, Copy, Debug)]
struct Drag {
    wheel: usize,
    /// From the pointer to the contact point where it took hold (mm), so the wheel does not jump.
    grab: DVec2,
    /// The view's half size (mm) when the drag began: it holds still while the wheel moves.
    extent: f64,
}

/// Whether the window is open, and the drag in progress.
#[derive(Debug, Default)]
pub struct DesignerPanel {
    open: bool,
    drag: Option<Drag>,
}

impl DesignerPanel {
    pub fn open(&mut self) {
        self.open = true;
    }

    pub fn is_open(&self) -> bool {
        self.open
    }
}

impl View for DesignerPanel {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        if !self.open {
            self.drag = None;
            return;
        }
        let screen = ui.ctx().content_rect();
        let mut open = self.open;
        // Over the middle of the app, under the menu bar, within a window of any size.
        egui::Window::new("Module designer")
            .open(&mut open)
            .pivot(egui::Align2::CENTER_TOP)
            .default_pos(pos2(screen.center().x, screen.top() + 32.0))
            .default_width((screen.width() - 40.0).clamp(200.0, 560.0))
            .default_height((screen.height() - 80.0).clamp(160.0, 720.0))
            .max_height((screen.height() - 48.0).max(160.0))
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("designer_scroll")
                    .show(ui, |ui| self.show(ui, state, commands));
            });
        self.open = open;
    }
}

impl DesignerPanel {
    fn show(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>) {
        let designer = state.designer();
        let mut edits = Vec::new();
        gallery_row(ui, state, &mut edits);
        name_row(ui, designer, &mut edits);
        self.top_view(ui, designer, &mut edits);
        wheel_list(ui, designer, &mut edits);
        ui.separator();
        wheel_controls(ui, designer, &mut edits);
        body_controls(ui, designer.design(), &mut edits);
        if let Some(m) = designer.message() {
            let colour = if m.error {
                Palette::current(ui.ctx()).over_limit
            } else {
                ui.visuals().text_color()
            };
            ui.colored_label(colour, &m.text);
        }
        let save = ui
            .button("Save to palette")
            .on_hover_text("Offer this design in the Robot panel's palette, kept across restarts");
        ui.separator();
        analysis(ui, state);
        commands.extend(edits.into_iter().map(Command::Designer));
        if save.clicked() {
            commands.push(Command::SaveDesign);
        }
    }

    fn top_view(&mut self, ui: &mut Ui, designer: &Designer, edits: &mut Vec<DesignerEdit>) {
        let design = designer.design();
        // Square, and at most half the window's height so the controls show beside it.
        let tall = ui.ctx().content_rect().height() * 0.5;
        let side = ui
            .available_width()
            .min(tall)
            .clamp(*VIEW_POINTS.start(), *VIEW_POINTS.end());
        let (response, painter) = ui.allocate_painter(vec2(side, side), Sense::click_and_drag());
        response.widget_info(|| WidgetInfo::labeled(Role::Canvas, true, TOP_VIEW));
        let extent = self.drag.map_or_else(|| view_extent(design), |d| d.extent);
        let view = TopView::new(response.rect, extent);
        let nearest = |pos: Pos2| {
            design
                .wheels
                .iter()
                .enumerate()
                .map(|(i, w)| (i, view.to_screen(w.position()).distance(pos)))
                .filter(|(_, d)| *d <= GRAB_POINTS)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        };
        if response.drag_started() {
            let origin = ui.input(|i| i.pointer.press_origin());
            self.drag = origin.and_then(|o| {
                let wheel = nearest(o)?;
                Some(Drag {
                    wheel,
                    grab: design.wheels[wheel].position() - view.to_mm(o),
                    extent,
                })
            });
            if let Some(d) = self.drag {
                edits.push(DesignerEdit::Select(d.wheel));
            }
        }
        if let (Some(d), Some(pos)) = (self.drag, response.interact_pointer_pos())
            && response.dragged()
        {
            let to = view.to_mm(pos) + d.grab;
            let now = design.wheels.get(d.wheel).map(WheelSpec::position);
            if now.is_some_and(|p| p.distance(to.round()) >= 0.5) {
                edits.push(DesignerEdit::Move { wheel: d.wheel, to });
            }
        }
        if response.drag_stopped() {
            self.drag = None;
        }
        if response.clicked()
            && let Some(wheel) = response.interact_pointer_pos().and_then(nearest)
        {
            edits.push(DesignerEdit::Select(wheel));
        }
        view.draw(ui, &painter, designer);
        ui.weak(
            "Forward (x) is up and left (y) to the left, R at the cross. Each arrow shows \
             where a positive wheel speed drives its contact point; the short strokes are the \
             rollers' axles.",
        );
    }
}

/// Where the top view drawn in `rect` shows the point `p` (mm, module frame) of
/// `design` while nothing is dragged: for a pointer (or a test) to find a wheel.
pub fn screen_point(rect: Rect, design: &Design, p: DVec2) -> Pos2 {
    TopView::new(rect, view_extent(design)).to_screen(p)
}

/// The half size (mm) of the square the top view shows: the design and some room.
fn view_extent(design: &Design) -> f64 {
    let wheels = design.wheels.iter().map(|w| {
        let p = w.position();
        p.x.abs().max(p.y.abs()) + w.radius()
    });
    let body = design.body.length.max(design.body.width) / 2.0;
    let connectors = design.connectors.front.max(-design.connectors.rear);
    wheels
        .chain([body, connectors])
        .fold(100.0, f64::max)
        .min(REACH)
        + VIEW_MARGIN
}

/// The top view's square and its scale (points per mm); x forward is up, y left is left.
struct TopView {
    rect: Rect,
    scale: f32,
}

impl TopView {
    /// The view of a square `extent` mm each way from R in `rect`.
    fn new(rect: Rect, extent: f64) -> Self {
        Self {
            rect,
            scale: rect.width() / (2.0 * extent as f32),
        }
    }

    fn to_screen(&self, p: DVec2) -> Pos2 {
        let c = self.rect.center();
        pos2(c.x - p.y as f32 * self.scale, c.y - p.x as f32 * self.scale)
    }

    fn to_mm(&self, q: Pos2) -> DVec2 {
        let c = self.rect.center();
        DVec2::new(
            f64::from((c.y - q.y) / self.scale),
            f64::from((c.x - q.x) / self.scale),
        )
    }

    fn draw(&self, ui: &Ui, painter: &egui::Painter, designer: &Designer) {
        let design = designer.design();
        let palette = Palette::current(ui.ctx());
        let visuals = ui.visuals();
        let ink = visuals.text_color();
        let weak = visuals.weak_text_color();
        painter.rect_filled(self.rect, 4.0, visuals.extreme_bg_color);
        painter.rect_stroke(
            self.rect,
            4.0,
            Stroke::new(1.0, weak),
            egui::StrokeKind::Inside,
        );
        // The body's footprint and its connectors.
        let (l, w) = (design.body.length / 2.0, design.body.width / 2.0);
        let body = Rect::from_two_pos(
            self.to_screen(DVec2::new(l, w)),
            self.to_screen(DVec2::new(-l, -w)),
        );
        painter.rect_stroke(body, 3.0, Stroke::new(1.5, weak), egui::StrokeKind::Middle);
        let font = egui::FontId::proportional(11.0);
        let front = design.connectors.front;
        let cone = [
            DVec2::new(front, 10.0),
            DVec2::new(front, -10.0),
            DVec2::new(front + 14.0, 0.0),
        ]
        .map(|p| self.to_screen(p));
        painter.add(Shape::convex_polygon(
            cone.to_vec(),
            palette.module_design,
            Stroke::NONE,
        ));
        let rear = design.connectors.rear;
        let socket = [
            DVec2::new(rear + 8.0, 12.0),
            DVec2::new(rear, 12.0),
            DVec2::new(rear, -12.0),
            DVec2::new(rear + 8.0, -12.0),
        ]
        .map(|p| self.to_screen(p));
        painter.add(Shape::line(
            socket.to_vec(),
            Stroke::new(2.5, palette.module_design),
        ));
        painter.text(
            self.to_screen(DVec2::new(front + 18.0, 0.0)),
            egui::Align2::CENTER_BOTTOM,
            "front connector",
            font.clone(),
            weak,
        );
        painter.text(
            self.to_screen(DVec2::new(rear - 4.0, 0.0)),
            egui::Align2::CENTER_TOP,
            "rear connector",
            font.clone(),
            weak,
        );
        // R and the axes.
        let r = self.to_screen(DVec2::ZERO);
        let axis = 30.0 / self.scale.max(1e-3);
        painter.arrow(
            r,
            self.to_screen(DVec2::new(f64::from(axis), 0.0)) - r,
            Stroke::new(1.0, weak),
        );
        painter.arrow(
            r,
            self.to_screen(DVec2::new(0.0, f64::from(axis))) - r,
            Stroke::new(1.0, weak),
        );
        painter.text(
            self.to_screen(DVec2::new(f64::from(axis) + 4.0, 0.0)),
            egui::Align2::CENTER_BOTTOM,
            "x",
            font.clone(),
            weak,
        );
        painter.text(
            self.to_screen(DVec2::new(0.0, f64::from(axis) + 4.0)),
            egui::Align2::RIGHT_CENTER,
            "y",
            font.clone(),
            weak,
        );
        for (i, wheel) in design.wheels.iter().enumerate() {
            let selected = i == designer.selected();
            self.wheel(painter, wheel, selected, palette, ink);
            let p = self.to_screen(wheel.position());
            painter.text(
                p + vec2(9.0, -9.0),
                egui::Align2::LEFT_BOTTOM,
                format!("{}", i + 1),
                egui::FontId::proportional(13.0),
                if selected {
                    visuals.strong_text_color()
                } else {
                    ink
                },
            );
        }
    }

    fn wheel(
        &self,
        painter: &egui::Painter,
        wheel: &WheelSpec,
        selected: bool,
        palette: &Palette,
        ink: Color32,
    ) {
        let p = wheel.position();
        let outline = Stroke::new(
            if selected { 3.0 } else { 1.0 },
            if selected { palette.strong } else { ink },
        );
        let (s, c) = wheel.beta().sin_cos();
        // Along the wheel (its plane, where a positive speed drives) and along its axle.
        let along = DVec2::new(-s, c);
        let axle = DVec2::new(c, s);
        let r = wheel.radius();
        let half_width = (0.35 * r).clamp(5.0, 20.0);
        match wheel.kind() {
            WheelKind::Castor => {
                let centre = self.to_screen(p);
                let radius = (wheel.radius() as f32 * self.scale).max(4.0);
                painter.circle(
                    centre,
                    radius,
                    palette.module_ii.gamma_multiply(0.5),
                    outline,
                );
                painter.circle_filled(centre, 2.0, ink);
            }
            WheelKind::Swedish | WheelKind::Fixed => {
                let corners = [
                    p + along * r + axle * half_width,
                    p + along * r - axle * half_width,
                    p - along * r - axle * half_width,
                    p - along * r + axle * half_width,
                ]
                .map(|q| self.to_screen(q));
                let fill = if wheel.kind() == WheelKind::Fixed {
                    palette.module_i
                } else {
                    palette.module_design.gamma_multiply(0.45)
                };
                painter.add(Shape::convex_polygon(corners.to_vec(), fill, outline));
                if let WheelSpec::Swedish { gamma, .. } = *wheel {
                    // The rollers' axles: at gamma to the wheel's plane.
                    let a = wheel.beta() + gamma;
                    let roller = DVec2::new(a.sin(), -a.cos());
                    let len = half_width / gamma.cos().abs().max(0.2) * 0.9;
                    for k in [-0.6, 0.0, 0.6] {
                        let centre = p + along * (k * r);
                        let ends = [centre - roller * len, centre + roller * len]
                            .map(|q| self.to_screen(q));
                        painter.line_segment(ends, Stroke::new(1.5, ink));
                    }
                }
                // Where a positive wheel speed drives the contact point.
                let from = self.to_screen(p);
                let to = self.to_screen(p + along * (r * 1.4));
                painter.arrow(from, to - from, Stroke::new(1.5, palette.link));
            }
        }
    }
}

/// The built-in designs and the saved ones, each a button that starts the designer from it.
fn gallery_row(ui: &mut Ui, state: &AppState, edits: &mut Vec<DesignerEdit>) {
    ui.label(
        "Start from a built-in design or one of yours (the name changes nothing until you save):",
    );
    ui.horizontal_wrapped(|ui| {
        let g = Geometry::default();
        for name in GALLERY {
            if let Some(d) = gallery_design(name, &g)
                && ui
                    .button(format!("Start from {name}"))
                    .on_hover_text(gallery_hint(name))
                    .clicked()
            {
                edits.push(DesignerEdit::Start(copy_of(&d)));
            }
        }
        for d in state.saved_designs() {
            if ui
                .button(format!("Start from {}", d.name))
                .on_hover_text(
                    "One of your saved designs: saving it under its name again replaces it",
                )
                .clicked()
            {
                edits.push(DesignerEdit::Start(d.clone()));
            }
        }
    });
}

fn gallery_hint(name: &str) -> &'static str {
    match name {
        "I" => "The paper's module I: two Mecanum wheels, rollers at -45 and +45 deg",
        "II" => "The paper's module II: rollers mirrored from I",
        "omni" => "Omni wheels (rollers at 0 deg) on the paper's axle: both drive along x",
        "omni-x" => "Omni wheels turned 45 deg on the axle, as an X-drive's",
        "mecanum-30" => "The paper's layout with rollers at 30 deg",
        "mecanum-60" => "The paper's layout with rollers at 60 deg",
        "differential" => "Two conventional (fixed) wheels: a differential drive",
        "omni-3" => "Three omni wheels 120 deg apart: holonomic alone",
        _ => "A built-in design",
    }
}

fn name_row(ui: &mut Ui, designer: &Designer, edits: &mut Vec<DesignerEdit>) {
    ui.horizontal(|ui| {
        let label = ui.label("Design name");
        let mut name = designer.design().name.clone();
        let field = ui
            .add(
                egui::TextEdit::singleline(&mut name)
                    .desired_width(180.0)
                    .char_limit(40),
            )
            .labelled_by(label.id);
        if field.changed() {
            edits.push(DesignerEdit::Name(name));
        }
    });
}

fn wheel_list(ui: &mut Ui, designer: &Designer, edits: &mut Vec<DesignerEdit>) {
    let wheels = &designer.design().wheels;
    ui.horizontal_wrapped(|ui| {
        ui.label("Wheels:");
        for (i, w) in wheels.iter().enumerate() {
            if ui
                .selectable_label(designer.selected() == i, format!("Wheel {}", i + 1))
                .on_hover_text(wheel_words(w))
                .clicked()
            {
                edits.push(DesignerEdit::Select(i));
            }
        }
        let room = wheels.len() < omnimod_sim::design::MAX_WHEELS;
        if ui
            .add_enabled(room, egui::Button::new("Add a wheel"))
            .on_hover_text("A wheel like the selected one, at a free place")
            .on_disabled_hover_text("A module has at most 8 wheels")
            .clicked()
        {
            edits.push(DesignerEdit::AddWheel);
        }
        let n = designer.selected();
        if ui
            .add_enabled(
                wheels.len() > 1,
                egui::Button::new(format!("Remove wheel {}", n + 1)),
            )
            .on_disabled_hover_text("A module keeps at least one wheel")
            .clicked()
        {
            edits.push(DesignerEdit::RemoveWheel(n));
        }
    });
}

/// Names a number field for a screen reader (and for the UI tests).
fn named(response: &Response, name: &str) {
    response.widget_info(|| WidgetInfo::labeled(Role::SpinButton, true, name));
}

fn wheel_controls(ui: &mut Ui, designer: &Designer, edits: &mut Vec<DesignerEdit>) {
    let n = designer.selected();
    let Some(wheel) = designer.design().wheels.get(n) else {
        return;
    };
    ui.strong(format!("Wheel {}: {}", n + 1, wheel_words(wheel)));
    ui.horizontal_wrapped(|ui| {
        ui.label("Kind:");
        for (kind, text, hint) in [
            (
                WheelKind::Swedish,
                "Swedish",
                "Driven, with free rollers at gamma: gamma = 0 is an omni wheel, 45 deg Mecanum",
            ),
            (
                WheelKind::Fixed,
                "Fixed",
                "A driven conventional wheel: it rolls and does not slip sideways",
            ),
            (
                WheelKind::Castor,
                "Castor",
                "Support only: it turns freely and constrains nothing",
            ),
        ] {
            if ui
                .selectable_label(wheel.kind() == kind, text)
                .on_hover_text(hint)
                .clicked()
                && wheel.kind() != kind
            {
                edits.push(DesignerEdit::Kind { wheel: n, kind });
            }
        }
    });
    egui::Grid::new("designer_wheel").num_columns(2).show(ui, |ui| {
        let p = wheel.position();
        let (mut x, mut y) = (p.x, p.y);
        ui.label("x (mm, forward)");
        let fx = ui.add(DragValue::new(&mut x).range(-REACH..=REACH).speed(1.0).fixed_decimals(0));
        named(&fx, "Wheel x (mm)");
        ui.end_row();
        ui.label("y (mm, left)");
        let fy = ui.add(DragValue::new(&mut y).range(-REACH..=REACH).speed(1.0).fixed_decimals(0));
        named(&fy, "Wheel y (mm)");
        ui.end_row();
        if fx.changed() || fy.changed() {
            edits.push(DesignerEdit::Move {
                wheel: n,
                to: DVec2::new(x, y),
            });
        }
        if wheel.driven() {
            let mut beta = wheel.beta().to_degrees();
            ui.label("beta (deg): wheel angle");
            let f = ui.add(DragValue::new(&mut beta).range(-360.0..=360.0).speed(1.0).max_decimals(1).suffix("°"));
            named(&f, "Wheel angle beta (deg)");
            f.clone().on_hover_text("The wheel's angle from x: -90 deg is the paper's left wheel, +90 deg its right");
            let mut turned = beta;
            let d = dial::dial(
                ui,
                &mut turned,
                (-180.0..=180.0, Reading::Direction),
                90.0,
                "Wheel angle beta dial",
            );
            if f.changed() {
                edits.push(DesignerEdit::Beta { wheel: n, deg: beta });
            } else if d.changed() {
                edits.push(DesignerEdit::Beta { wheel: n, deg: turned });
            }
            ui.end_row();
            let mut radius = wheel.radius();
            ui.label("radius (mm)");
            let f = ui.add(
                DragValue::new(&mut radius)
                    .range(0.0..=*RADIUS_MM.end() * 2.0)
                    .speed(0.5)
                    .max_decimals(1),
            );
            named(&f, "Radius (mm)");
            if f.changed() {
                edits.push(DesignerEdit::Radius { wheel: n, mm: radius });
            }
            ui.end_row();
        }
        if let WheelSpec::Swedish { gamma, rollers, .. } = *wheel {
            let mut deg = gamma.to_degrees();
            ui.label("gamma (deg): roller angle");
            let f = ui.add(DragValue::new(&mut deg).range(-90.0..=90.0).speed(1.0).max_decimals(1).suffix("°"));
            named(&f, "Roller angle gamma (deg)");
            f.clone().on_hover_text(format!(
                "The rollers' angle to the wheel's plane, strictly inside (-90, 90) deg \
                 (the designer keeps it within ±{MAX_GAMMA_DEG}): 0 is an omni wheel, ±45 Mecanum"
            ));
            // The needle is the rollers' axle in the top view: at gamma to the wheel's plane.
            let mut turned = deg;
            let d = dial::dial(
                ui,
                &mut turned,
                (-MAX_GAMMA_DEG..=MAX_GAMMA_DEG, Reading::Line),
                wheel.beta().to_degrees() + 90.0,
                "Roller angle gamma dial",
            );
            if f.changed() {
                edits.push(DesignerEdit::Gamma { wheel: n, deg });
            } else if d.changed() {
                edits.push(DesignerEdit::Gamma { wheel: n, deg: turned });
            }
            ui.end_row();
            let mut count = rollers;
            ui.label("rollers");
            let f = ui.add(DragValue::new(&mut count).range(0..=*ROLLERS.end() * 2).speed(0.2));
            named(&f, "Rollers");
            if f.changed() {
                edits.push(DesignerEdit::Rollers { wheel: n, count });
            }
            ui.end_row();
        }
    });
}

fn body_controls(ui: &mut Ui, design: &Design, edits: &mut Vec<DesignerEdit>) {
    egui::CollapsingHeader::new("Body and connectors")
        .id_salt("designer_body")
        .show(ui, |ui| {
            let mut body = design.body;
            let mut c = design.connectors;
            let mut changed = false;
            let mut connectors = false;
            egui::Grid::new("designer_body_grid")
                .num_columns(2)
                .show(ui, |ui| {
                    for (text, name, value, range, speed) in [
                        (
                            "length (mm, along x)",
                            "Body length (mm)",
                            &mut body.length,
                            BODY_MM,
                            1.0,
                        ),
                        (
                            "width (mm, across)",
                            "Body width (mm)",
                            &mut body.width,
                            BODY_MM,
                            1.0,
                        ),
                        ("mass (kg)", "Body mass (kg)", &mut body.mass, MASS_KG, 0.01),
                    ] {
                        ui.label(text);
                        let f = ui.add(
                            DragValue::new(value)
                                .range(range)
                                .speed(speed)
                                .max_decimals(2),
                        );
                        named(&f, name);
                        changed |= f.changed();
                        ui.end_row();
                    }
                    ui.label("front connector (mm)");
                    let f = ui.add(
                        DragValue::new(&mut c.front)
                            .range(CONNECTOR_MM)
                            .speed(1.0)
                            .fixed_decimals(0),
                    );
                    named(&f, "Front connector x (mm)");
                    connectors |= f.changed();
                    ui.end_row();
                    ui.label("rear connector (mm)");
                    let f = ui.add(
                        DragValue::new(&mut c.rear)
                            .range(-*CONNECTOR_MM.end()..=-*CONNECTOR_MM.start())
                            .speed(1.0)
                            .fixed_decimals(0),
                    );
                    named(&f, "Rear connector x (mm)");
                    connectors |= f.changed();
                    ui.end_row();
                });
            if changed {
                edits.push(DesignerEdit::Body(body));
            }
            if connectors {
                edits.push(DesignerEdit::Connectors {
                    front: c.front,
                    rear: c.rear,
                });
            }
            ui.weak(
                "A module docks behind another with its front connector on the other's rear one.",
            );
        });
}

/// J of a lone module of the design and what it means, unless the exercise picked
/// hides them (they would give its answer away, as in the Jacobian panel).
fn analysis(ui: &mut Ui, state: &AppState) {
    let designer = state.designer();
    ui.strong("A lone module of this design");
    if state.hidden(Panel::Jacobian) {
        ui.label(hidden_line(Panel::Jacobian));
        return;
    }
    let a = match designer.analysis() {
        Ok(a) => a,
        Err(why) => {
            ui.colored_label(
                Palette::current(ui.ctx()).over_limit,
                format!("No J: {why}"),
            );
            return;
        }
    };
    ui.label("Wheel speeds (rad/s) = J · (vx, vy, ω), castors left out:");
    let rows = a.kinematics().jacobian().rows();
    let label = |i: usize| {
        let wheel = a.wheel_of_row(i).map_or(i, |w| w);
        RichText::new(format!("wheel {}", wheel + 1))
    };
    mobility::rows_table(
        ui,
        "designer_j",
        rows.iter().enumerate().map(|(i, r)| (label(i), *r)),
    );
    if state.hidden(Panel::Mobility) {
        ui.label(hidden_line(Panel::Mobility));
        return;
    }
    let m = a.mobility();
    ui.label(format!("This design: rank J = {}", m.rank));
    let sv: Vec<String> = m
        .singular_values
        .iter()
        .map(|s| crate::widgets::format::num(*s, 4))
        .collect();
    ui.label(format!("This design: singular values {}", sv.join(", ")));
    let fixed: Vec<String> = designer
        .design()
        .wheels
        .iter()
        .enumerate()
        .filter(|(_, w)| w.kind() == WheelKind::Fixed)
        .map(|(i, _)| format!("wheel {}", i + 1))
        .collect();
    mobility::kind_lines(
        ui,
        "designer_sliding",
        "A lone module of this design is ",
        m,
        a.closure(),
        &fixed,
    );
}
