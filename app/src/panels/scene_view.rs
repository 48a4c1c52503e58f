//! The 3D scene in the central panel: the scene renderer draws into an off-screen
//! texture that egui shows as an image, and drags, scrolls and pinches move the camera.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use egui::{Rect, Sense, Ui};
use omnimod_sim::glam::DVec2;

use omnimod_scene::gpu::COLOR_FORMAT;
use omnimod_scene::{Camera, Projection, SceneRenderer, SceneSnapshot, SceneTheme};

#[derive(Debug, Default)]
pub struct SceneView {
    pub camera: Camera,
    gpu: Option<Gpu>,
    /// Where the scene was drawn last frame (points), for cropping a PNG of it.
    rect: Option<Rect>,
}

#[derive(Debug)]
struct Gpu {
    renderer: SceneRenderer,
    target: Option<Target>,
    /// Set by wgpu when the device is lost; the renderer is then rebuilt from whatever device eframe has next.
    lost: Arc<AtomicBool>,
}

impl Gpu {
    fn new(state: &eframe::egui_wgpu::RenderState) -> Self {
        let lost = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&lost);
        state
            .device
            .set_device_lost_callback(move |reason, message| {
                log::error!("the graphics device was lost ({reason:?}): {message}");
                flag.store(true, Ordering::Relaxed);
            });
        // wgpu panics on an error no scope catches; a student's app should log it and go on.
        state
            .device
            .on_uncaptured_error(Arc::new(|e| log::error!("wgpu: {e}")));
        Self {
            renderer: SceneRenderer::new(&state.device, &state.adapter),
            target: None,
            lost,
        }
    }
}

#[derive(Debug)]
struct Target {
    size: [u32; 2],
    view: wgpu::TextureView,
    id: egui::TextureId,
}

impl SceneView {
    pub fn rect(&self) -> Rect {
        self.rect.unwrap_or(Rect::NOTHING)
    }

    pub fn reset(&mut self) {
        self.camera = Camera {
            projection: self.camera.projection,
            ..Camera::default()
        };
    }

    /// Camera buttons above the scene.
    pub fn toolbar(&mut self, ui: &mut Ui) {
        ui.label("View:");
        let c = &mut self.camera;
        if ui
            .selectable_label(c.projection == Projection::Orbit, "Orbit")
            .clicked()
        {
            c.projection = Projection::Orbit;
        }
        if ui
            .selectable_label(c.projection == Projection::Top, "Top")
            .clicked()
        {
            c.projection = Projection::Top;
        }
        ui.checkbox(&mut c.follow, "Follow")
            .on_hover_text("Keep the robot in the middle of the view");
        if ui.button("Reset view").clicked() {
            self.reset();
        }
    }

    /// Shows `snapshot` in the rest of `ui`, following `robot` (world mm) if asked to.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        render_state: Option<&eframe::egui_wgpu::RenderState>,
        snapshot: &SceneSnapshot,
        robot: DVec2,
    ) {
        let (rect, response) = ui.allocate_exact_size(ui.available_size(), Sense::click_and_drag());
        self.rect = Some(rect);
        self.handle_input(ui, &response, rect);
        if self.camera.follow {
            self.camera.look_at(robot);
        }
        let Some(state) = render_state else {
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "The 3D view needs the wgpu renderer.",
                egui::FontId::proportional(16.0),
                ui.visuals().text_color(),
            );
            return;
        };
        let ppp = ui.ctx().pixels_per_point();
        let size = [
            (rect.width() * ppp).round().max(0.0) as u32,
            (rect.height() * ppp).round().max(0.0) as u32,
        ];
        let max = state.device.limits().max_texture_dimension_2d;
        // A zero-size panel (a minimised window) draws nothing rather than failing.
        if size[0] == 0 || size[1] == 0 || size[0] > max || size[1] > max {
            return;
        }
        if self
            .gpu
            .as_ref()
            .is_some_and(|g| g.lost.load(Ordering::Relaxed))
        {
            self.gpu = None;
        }
        let gpu = self.gpu.get_or_insert_with(|| Gpu::new(state));
        gpu.renderer.set_theme(scene_theme(ui.visuals()));
        // Labels are set at the UI's size: crisp on a high-DPI screen and at any UI scale.
        gpu.renderer.set_text_scale(ppp);
        let target = match gpu.target.take() {
            Some(t) if t.size == size => t,
            old => new_target(state, size, old.map(|t| t.id)),
        };
        gpu.renderer.render(
            &state.device,
            &state.queue,
            &target.view,
            &self.camera,
            snapshot,
        );
        let id = target.id;
        gpu.target = Some(target);
        ui.painter().image(
            id,
            rect,
            Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
            egui::Color32::WHITE,
        );
    }

    fn handle_input(&mut self, ui: &Ui, response: &egui::Response, rect: Rect) {
        let c = &mut self.camera;
        let height = f64::from(rect.height());
        let (multi, steps, pinch, shift) = ui.input(|i| {
            (
                i.multi_touch(),
                wheel_steps(&i.events),
                pinch(&i.events),
                i.modifiers.shift,
            )
        });
        if let Some(touch) = multi {
            // Two fingers: pinch zooms by the ratio of their spread, moving them together pans.
            c.zoom(f64::from(touch.zoom_delta));
            let d = touch.translation_delta;
            c.pan(f64::from(d.x), f64::from(d.y), height);
        } else if response.dragged() {
            let d = response.drag_delta();
            let pan = c.projection == Projection::Top
                || shift
                || response.dragged_by(egui::PointerButton::Secondary)
                || response.dragged_by(egui::PointerButton::Middle);
            if pan {
                c.pan(f64::from(d.x), f64::from(d.y), height);
            } else {
                c.orbit(f64::from(d.x), f64::from(d.y));
            }
        }
        if response.hovered() {
            c.zoom_steps(steps);
            if multi.is_none() {
                c.zoom(pinch);
            }
        }
    }
}

/// Points a browser scrolls for one mouse-wheel notch (about 100; the desktop's notch
/// is a line): a notch is one zoom step however far it scrolls.
const NOTCH_POINTS: f32 = 50.0;

/// The frame's wheel scrolling in zoom steps (positive comes closer): a notch is one step,
/// a trackpad's small scrolls a fraction of one. Read from the raw events, as egui's
/// smoothed delta scales with the platform's notch size (on the web, several steps a notch).
fn wheel_steps(events: &[egui::Event]) -> f64 {
    events
        .iter()
        .map(|e| match e {
            egui::Event::MouseWheel { unit, delta, .. } => {
                let notches = match unit {
                    egui::MouseWheelUnit::Point => delta.y / NOTCH_POINTS,
                    egui::MouseWheelUnit::Line | egui::MouseWheelUnit::Page => delta.y,
                };
                f64::from(notches.clamp(-1.0, 1.0))
            }
            _ => 0.0,
        })
        .sum()
}

/// A trackpad's pinch this frame, as a zoom factor (1 for none).
fn pinch(events: &[egui::Event]) -> f64 {
    events
        .iter()
        .filter_map(|e| match e {
            egui::Event::Zoom(f) if f.is_finite() && *f > 0.0 => Some(f64::from(*f)),
            _ => None,
        })
        .product()
}

/// The scene's palette for the app's theme. The scene keeps its light look under the dark
/// theme too (as it always had); the high-contrast theme, recognised by its black panels
/// and forced text colour, gives it a black floor with bright lines and marks, and every
/// label white on black.
fn scene_theme(visuals: &egui::Visuals) -> SceneTheme {
    let high_contrast =
        visuals.override_text_color.is_some() && visuals.panel_fill == egui::Color32::BLACK;
    if high_contrast {
        SceneTheme::high_contrast()
    } else {
        SceneTheme::default()
    }
}

fn new_target(
    state: &eframe::egui_wgpu::RenderState,
    size: [u32; 2],
    id: Option<egui::TextureId>,
) -> Target {
    let texture = state.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("scene view"),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: COLOR_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    let mut egui_renderer = state.renderer.write();
    let id = match id {
        Some(id) => {
            egui_renderer.update_egui_texture_from_wgpu_texture(
                &state.device,
                &view,
                wgpu::FilterMode::Linear,
                id,
            );
            id
        }
        None => {
            egui_renderer.register_native_texture(&state.device, &view, wgpu::FilterMode::Linear)
        }
    };
    Target { size, view, id }
}
