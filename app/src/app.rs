//! The app shell: eframe's `App`. Each frame it lays the panels out (they read the
//! state and push commands), applies the commands in one place, steps the simulation,
//! and decides whether to paint again. Files, links and exports are its input and output.

mod handle;
mod layout;
mod lms;
mod summary;

use crate::command::Command;
use crate::io::files::Files;
use crate::io::saved::{Restored, Saved};
use crate::io::{progress_store, share};
use crate::panels::Panels;
use crate::state::AppState;

/// What a file dialog that is open was opened for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FilePurpose {
    OpenScenario,
    OpenExercise,
    OpenHandIns,
    /// The student's hand-in is being saved: `count` exercises, `left_out` made under another name.
    HandIn {
        count: usize,
        left_out: usize,
    },
}

#[derive(Debug)]
pub struct OmnimodApp {
    state: AppState,
    panels: Panels,
    /// This frame's commands, applied after the layout.
    commands: Vec<Command>,
    /// egui's context, for the clipboard and screenshots when a command asks (set each frame).
    ctx: Option<egui::Context>,
    /// The settings egui has in effect, to notice a change.
    applied: Option<crate::state::settings::Settings>,
    files: Files,
    file_purpose: Option<FilePurpose>,
    /// A PNG of the view was asked for: crop the screenshot to this rect (points) when it arrives.
    png_request: Option<egui::Rect>,
    /// Where the integration puts the screenshot once it has read the pixels.
    shot: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    frames: u64,
    /// The graphics backend in use ("webgpu", "webgl2", "vulkan", ...), once known.
    backend: Option<String>,
    /// Close the window after this many frames (the CI smoke test).
    frame_limit: Option<u64>,
    /// The desktop's own file of our records (atomic writes); `None` on the web and in tests.
    #[cfg(not(target_arch = "wasm32"))]
    state_file: Option<crate::io::persist::StateFile>,
    /// The contact model's speed, measured at start when the page asks for it.
    pub contact_bench: Option<Vec<crate::platform::bench::ContactSpeed>>,
    /// The wall clock (s) the simulation is paced by, so a slow model cannot freeze
    /// the UI; `None` (tests, screenshots) steps every frame whole.
    clock: Option<fn() -> f64>,
}

impl OmnimodApp {
    /// `link` is a shared link's text (the page's URL fragment on the web), loaded if it carries a scenario.
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        frame_limit: Option<u64>,
        link: Option<&str>,
    ) -> Self {
        let mut app = Self::from_storage(cc.storage, frame_limit);
        if let Some(link) = link {
            app.open_link(link);
        }
        app
    }

    /// The desktop app: our records from their own atomically written file, over eframe's.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new_desktop(
        cc: &eframe::CreationContext<'_>,
        frame_limit: Option<u64>,
        file: Option<crate::io::persist::StateFile>,
    ) -> Self {
        let Some(file) = file else {
            return Self::new(cc, frame_limit, None);
        };
        let mut app = {
            let reading = file.reading(cc.storage);
            Self::from_storage(Some(&reading), frame_limit)
        };
        app.state_file = Some(file);
        app
    }

    /// The app as the last session left it: its saved state and the exercise progress.
    pub fn from_storage(storage: Option<&dyn eframe::Storage>, frame_limit: Option<u64>) -> Self {
        let restored = Saved::restore(storage);
        let lost = restored.unreadable.clone();
        let mut app = Self::from_restored(restored, frame_limit);
        if let Some(why) = lost {
            app.state.tell(
                format!(
                    "the last session could not be read ({why}); it starts afresh and a copy of the old one is kept"
                ),
                true,
            );
        }
        let (progress, unreadable) = progress_store::restore(storage);
        app.state.exercises_mut().progress = progress;
        if let Some(why) = unreadable {
            app.state.tell(
                format!("the saved exercise progress could not be read ({why}); starting afresh"),
                true,
            );
        }
        app
    }

    pub fn from_restored(r: Restored, frame_limit: Option<u64>) -> Self {
        Self {
            state: r.into_state(),
            panels: Panels::default(),
            commands: Vec::new(),
            ctx: None,
            applied: None,
            files: Files::default(),
            file_purpose: None,
            png_request: None,
            shot: std::sync::Arc::default(),
            frames: 0,
            backend: None,
            frame_limit,
            #[cfg(not(target_arch = "wasm32"))]
            state_file: None,
            contact_bench: None,
            clock: None,
        }
    }

    /// Paces the simulation by `now` (seconds): each frame simulates only what fits in
    /// its share of the frame (`state/pace.rs`).
    pub fn use_clock(&mut self, now: fn() -> f64) {
        self.clock = Some(now);
    }

    /// Gives a comparison under way its slice of the frame: slices of steps until a
    /// quarter of a 60 Hz frame has gone (by the clock), or one fixed slice where there
    /// is no clock (tests, screenshots), so every frame stays responsive. True while it runs.
    fn run_comparison(&mut self) -> bool {
        const SLICE: usize = 200;
        const BUDGET_S: f64 = 0.004;
        const UNTIMED_SLICES: usize = 10;
        let Some(now) = self.clock else {
            return self.state.advance_comparison(SLICE * UNTIMED_SLICES);
        };
        let start = now();
        while self.state.advance_comparison(SLICE) {
            if now() - start > BUDGET_S {
                return true;
            }
        }
        false
    }

    /// Uses `dialog` instead of the platform's file dialog (tests answer it themselves).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn use_file_dialog(&mut self, dialog: Box<dyn crate::io::files::Dialog>) {
        self.files = Files::with_dialog(dialog);
    }

    /// What the app knows, as the panels read it.
    pub fn state(&self) -> &AppState {
        &self.state
    }

    /// Applies one command now, as if a panel had pushed it this frame.
    pub fn command(&mut self, command: Command) {
        self.handle(command);
    }

    /// The link that opens this robot and its routine.
    pub fn link(&self) -> String {
        share::fragment(&self.state.scenario())
    }

    fn count_frame(&mut self, ctx: &egui::Context) {
        self.frames += 1;
        if let Some(limit) = self.frame_limit {
            if self.frames >= limit {
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            // Frames must keep coming even when nothing moves, or the count stalls.
            ctx.request_repaint();
        }
    }
}

impl eframe::App for OmnimodApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.ctx = Some(ctx.clone());
        if self.backend.is_none() {
            self.backend = frame
                .wgpu_render_state()
                .map(|s| backend_name(s.adapter.get_info().backend));
        }
        let settings = self.state.settings();
        if self.applied != Some(settings) {
            crate::widgets::settings::apply(settings, &ctx);
            self.applied = Some(settings);
        }
        self.file_events(&ctx);
        self.screenshot_events(&ctx);
        self.panels
            .scene
            .set_render_state(frame.wgpu_render_state());
        self.layout(ui);
        for command in std::mem::take(&mut self.commands) {
            self.handle(command);
        }
        let dt = f64::from(ctx.input(|i| i.stable_dt));
        match self.clock {
            Some(now) => self.state.frame_paced(dt, &now),
            None => self.state.frame(dt),
        }
        if self.run_comparison() {
            ctx.request_repaint();
        }
        if self.state.moving() {
            ctx.request_repaint();
        }
        self.count_frame(&ctx);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        let state = &self.state;
        let saved = Saved::capture(
            state.world(),
            &state.player().routine,
            state.input(),
            state.settings(),
            state.tab(),
        )
        .with_palette(state.saved_designs());
        let progress = &state.exercises().progress;
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(file) = &mut self.state_file {
            {
                let mut layered = file.layer(Some(storage));
                saved.store(&mut layered);
                progress_store::store(progress, &mut layered);
            }
            if let Err(e) = file.flush() {
                log::warn!("could not save the session: {e}");
            }
            return;
        }
        saved.store(storage);
        progress_store::store(progress, storage);
    }
}

/// The backend as a browser test or a student would name it.
fn backend_name(backend: wgpu::Backend) -> String {
    match backend {
        wgpu::Backend::BrowserWebGpu => "webgpu".to_owned(),
        wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "webgl2".to_owned(),
        other => format!("{other:?}").to_lowercase(),
    }
}
