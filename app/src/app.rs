//! The app: panels around the 3D scene. Data flows one way: the panels edit the
//! floor, the drive input and the routine; sim-core steps the model; the scene
//! draws a snapshot of it.

use omnimod_sim::scenario::FloorSetup;
use omnimod_sim::{Command, Motion, Pose, Scenario, Twist};
use serde::{Deserialize, Serialize};

use crate::drive::{DriveInput, KeysHeld};
use crate::exercises::{Exercises, Progress};
use crate::files::Files;
use crate::player::{Player, Recording};
use crate::routine_panel::RoutineAction;
use crate::saved::{Restored, Saved};
use crate::scene_view::SceneView;
use crate::settings::Settings;
use crate::world::{Body, World, WorldEdit};
use crate::{chain_panel, drive_panel, format, jacobian_panel, plots, routine_panel, share};
use omnimod_scene::SceneSnapshot;
use omnimod_scene::snapshot::{RobotState, RobotView, TrailKind, TrailView, ZoneView};

mod exercise;
mod menu;
mod playback;

/// What moves the selected robot: the live drive input, or the routine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Tab {
    #[default]
    Drive,
    Routine,
    /// Classroom exercises: the routine plays as in the Routine tab.
    Exercises,
}

/// A line under the menu: what just happened, or what went wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    pub text: String,
    pub error: bool,
}

#[derive(Debug)]
pub struct OmnimodApp {
    world: World,
    /// The selected robot's module the per-module buttons act on.
    module: usize,
    input: DriveInput,
    tab: Tab,
    player: Player,
    recording: Recording,
    /// The time the scene and plots show when the student scrubs back; `None` is now.
    scrub: Option<f64>,
    view: SceneView,
    settings: Settings,
    applied: Option<Settings>,
    notice: Option<Notice>,
    files: Files,
    /// What the file dialog that is open is for.
    file_purpose: Option<FilePurpose>,
    /// The text of the "Open link" window, while it is open.
    link_text: Option<String>,
    /// A PNG of the view was asked for: crop the screenshot to this rect (points) when it arrives.
    png_request: Option<egui::Rect>,
    /// Where the integration puts the screenshot once it has read the pixels.
    shot: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    frames: u64,
    /// The graphics backend in use ("webgpu", "webgl2", "vulkan", ...), once known.
    backend: Option<String>,
    /// Close the window after this many frames (the CI smoke test).
    frame_limit: Option<u64>,
    /// The last kinematic-versus-contact comparison of the routine, shown in its window.
    comparison: Option<crate::compare_panel::ComparisonView>,
    comparison_open: bool,
    /// The desktop's own file of our records (atomic writes); `None` on the web and in tests.
    #[cfg(not(target_arch = "wasm32"))]
    state_file: Option<crate::persist::StateFile>,
    /// The contact model's speed, measured at start when the page asks for it.
    pub contact_bench: Option<Vec<crate::bench::ContactSpeed>>,
    /// The Exercises tab: exercises, the student's attempt and progress.
    exercises: Exercises,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FilePurpose {
    OpenScenario,
    OpenExercise,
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
        file: Option<crate::persist::StateFile>,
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
            app.tell(
                format!(
                    "the last session could not be read ({why}); it starts afresh and a copy of the old one is kept"
                ),
                true,
            );
        }
        let (progress, unreadable) = Progress::restore(storage);
        app.exercises.progress = progress;
        if let Some(why) = unreadable {
            app.tell(
                format!("the saved exercise progress could not be read ({why}); starting afresh"),
                true,
            );
        }
        app
    }

    pub fn from_restored(r: Restored, frame_limit: Option<u64>) -> Self {
        Self {
            world: r.world,
            module: 0,
            input: r.input,
            tab: r.tab,
            player: Player {
                routine: r.routine,
                ..Player::default()
            },
            recording: Recording::default(),
            scrub: None,
            view: SceneView::default(),
            settings: r.settings,
            applied: None,
            notice: None,
            files: Files::default(),
            file_purpose: None,
            link_text: None,
            png_request: None,
            shot: std::sync::Arc::default(),
            frames: 0,
            backend: None,
            frame_limit,
            comparison: None,
            comparison_open: false,
            #[cfg(not(target_arch = "wasm32"))]
            state_file: None,
            contact_bench: None,
            exercises: Exercises::default(),
        }
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    pub fn notice(&self) -> Option<&Notice> {
        self.notice.as_ref()
    }

    pub fn tab(&self) -> Tab {
        self.tab
    }

    fn tell(&mut self, text: impl Into<String>, error: bool) {
        self.notice = Some(Notice {
            text: text.into(),
            error,
        });
    }

    fn apply(&mut self, edit: WorldEdit) {
        match self.world.apply(edit) {
            Ok(()) => {
                if let WorldEdit::Chain(crate::robot::ChainEdit::Add(crate::robot::End::Front, _)) =
                    edit
                {
                    self.module += 1;
                }
                let n = self.world.selected().robot.modules().len();
                self.module = self.module.min(n.saturating_sub(1));
                self.recording.clear();
                self.scrub = None;
            }
            Err(why) => self.tell(why, true),
        }
    }

    /// The scenario a link or file carries: the selected robot, where its routine starts, the routine.
    pub fn scenario(&self) -> Scenario {
        let body = self.world.selected();
        let start = if self.player.time > 0.0 {
            self.player.start
        } else {
            body.motion.pose()
        };
        let mut config = omnimod_sim::RunConfig::default();
        config.motor_limit.enforce = self.input.enforce_limit;
        let params = self.world.params();
        // The other robots go along, so a shared link shows the whole floor.
        let robots = self
            .world
            .bodies
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != self.world.selected)
            .map(|(_, b)| (b.robot.chain().clone(), b.motion.pose()))
            .collect();
        Scenario {
            chain: body.robot.chain().clone(),
            start_pose: start,
            routine: self.player.routine.clone(),
            config,
            floor: FloorSetup {
                robots,
                events: Vec::new(),
                model: self.world.model(),
                contact: params.contact,
                docking: params.docking,
                rollers: params.rollers,
                latch: params.latch,
            },
        }
    }

    /// Replaces the floor with `scenario`'s robot at its start, ready to play its routine.
    pub fn load(&mut self, scenario: Scenario) {
        let robot = crate::robot::Robot::from_chain(scenario.chain);
        let mut bodies = vec![Body::new(robot, scenario.start_pose)];
        for (chain, pose) in scenario.floor.robots {
            bodies.push(Body::new(crate::robot::Robot::from_chain(chain), pose));
        }
        bodies.truncate(crate::world::MAX_ROBOTS);
        let mut world = World::from_bodies(bodies, 0);
        let params = omnimod_sim::FloorParams {
            contact: scenario.floor.contact,
            docking: scenario.floor.docking,
            rollers: scenario.floor.rollers,
            latch: scenario.floor.latch,
            ..*world.params()
        };
        // A validated scenario's parameters are admissible; if not, the defaults stay.
        let _ = world.set_params(params);
        world.set_model(scenario.floor.model);
        self.world = world;
        self.exercises.left();
        self.comparison = None;
        self.module = 0;
        self.input.enforce_limit = scenario.config.motor_limit.enforce;
        self.player = Player {
            routine: scenario.routine,
            start: scenario.start_pose,
            speed: self.player.speed,
            ..Player::default()
        };
        self.tab = if self.player.routine.is_empty() {
            Tab::Drive
        } else {
            Tab::Routine
        };
        self.recording.clear();
        self.scrub = None;
    }

    /// Loads a shared link's scenario or exercise; a broken link changes nothing and says why.
    pub fn open_link(&mut self, link: &str) {
        match crate::exercises::teacher::from_link(link) {
            Ok(Some(e)) => {
                let title = e.title.clone();
                self.open_teacher_set(vec![e]);
                self.tell(
                    format!("Opened the exercise \"{title}\" from the link."),
                    false,
                );
                return;
            }
            Ok(None) => {}
            Err(e) => {
                self.tell(format!("{e}; nothing was loaded"), true);
                return;
            }
        }
        match share::from_link(link) {
            Ok(Some(scenario)) => {
                self.load(scenario);
                self.tell("Opened the scenario from the link.", false);
            }
            Ok(None) => {}
            Err(e) => self.tell(format!("{e}; nothing was loaded"), true),
        }
    }

    pub fn link(&self) -> String {
        share::fragment(&self.scenario())
    }

    /// Starts the routine, as the Play button does.
    pub fn play(&mut self) {
        self.tab = Tab::Routine;
        self.routine_action(RoutineAction::Play);
    }
    /// What the scene shows this frame: sim state only, read by the renderer.
    fn snapshot(&self, motion: Option<&Motion>) -> SceneSnapshot {
        let params = self.world.params();
        let mut robots = Vec::new();
        let mut trails = Vec::new();
        for (i, body) in self.world.bodies.iter().enumerate() {
            let chain = body.robot.chain();
            let mine = i == self.world.selected;
            let (twist, speeds) = self.world.live(i);
            let over = match (mine, motion) {
                (true, Some(m)) => &m.saturation.over_limit[..],
                _ => &[][..],
            };
            // Scrubbing shows the selected robot where the recording had it.
            let scrubbed = mine
                .then(|| self.scrub.and_then(|t| self.recording.at(t)))
                .flatten();
            let (pose, twist, speeds) = match scrubbed {
                Some(r) => (r.pose, r.twist, &r.wheel_speeds[..]),
                None => (body.motion.pose(), twist, &speeds[..]),
            };
            let latch_angles = self.world.latch_angles(i);
            robots.push(RobotView::new(
                &RobotState {
                    chain,
                    pose,
                    twist,
                    wheel_speeds: speeds,
                    over_limit: over,
                    phases: body.motion.phases(),
                    latch_angles: &latch_angles,
                },
                &params.rollers,
            ));
            trails.extend(body.motion.trail_views(chain));
        }
        if let Some(c) = &self.comparison {
            let [kinematic, contact] = c.paths();
            trails.push(TrailView {
                kind: TrailKind::Kinematic,
                points: kinematic,
            });
            trails.push(TrailView {
                kind: TrailKind::Contact,
                points: contact,
            });
        }
        let zones = self
            .world
            .capture_zones()
            .iter()
            .map(|z| ZoneView {
                socket: z.socket,
                heading: z.heading,
                lateral: params.docking.lateral,
                gap: params.docking.gap,
                inside: z.inside,
            })
            .collect();
        SceneSnapshot {
            robots,
            trails,
            rollers: params.rollers,
            latch: params.latch,
            time: self.world.selected().motion.time(),
            zones,
        }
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
        if self.backend.is_none() {
            self.backend = frame
                .wgpu_render_state()
                .map(|s| backend_name(s.adapter.get_info().backend));
        }
        if self.applied != Some(self.settings) {
            self.settings.apply(&ctx);
            self.applied = Some(self.settings);
        }
        self.file_events(&ctx);
        self.screenshot_events(&ctx);
        if self.tab == Tab::Drive {
            self.input.keys(KeysHeld::read(&ctx));
        }
        egui::Panel::top("menu").show(ui, |ui| self.menu(ui));

        let mut drive_motion = None;
        let mut compare = false;
        let mut action = None;
        let mut exercise_action = None;
        let mut edit = None;
        egui::Panel::left("robot")
            .default_size(360.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .id_salt("robot_scroll")
                    .show(ui, |ui| {
                        ui.heading("Robot");
                        edit = chain_panel::show(ui, &self.world, &mut self.module);
                        ui.separator();
                        self.physics(ui);
                        ui.separator();
                        ui.horizontal(|ui| {
                            ui.selectable_value(
                                &mut self.tab,
                                Tab::Drive,
                                egui::RichText::new("Drive").heading(),
                            );
                            ui.selectable_value(
                                &mut self.tab,
                                Tab::Routine,
                                egui::RichText::new("Routine").heading(),
                            );
                            ui.selectable_value(
                                &mut self.tab,
                                Tab::Exercises,
                                egui::RichText::new("Exercises").heading(),
                            );
                        });
                        let robot = &self.world.selected().robot;
                        match self.tab {
                            Tab::Drive => {
                                drive_motion = drive_panel::show(ui, robot, &mut self.input);
                            }
                            Tab::Routine => {
                                let wheels = robot.wheels().len();
                                compare = ui
                                    .button("Compare kinematic and contact models")
                                    .on_hover_text(
                                        "Run the routine in both models and show both paths \
                                         and their RMSE, as the paper's Figs 7-10",
                                    )
                                    .clicked();
                                action = routine_panel::show(ui, &mut self.player, wheels);
                            }
                            Tab::Exercises => {
                                let floor = crate::exercises::panel::Floor {
                                    wheels: robot.wheels().len(),
                                    modules: self.world.floor().modules().len(),
                                };
                                exercise_action = crate::exercises::panel::show(
                                    ui,
                                    &mut self.exercises,
                                    &mut self.player,
                                    floor,
                                );
                            }
                        }
                    });
            });
        if let Some(edit) = edit {
            self.apply(edit);
        }
        if let Some(action) = action {
            self.routine_action(action);
        }
        if let Some(action) = exercise_action {
            self.exercise_action(action);
        }
        if compare {
            self.compare();
        }
        egui::Panel::right("jacobian")
            .default_size(360.0)
            .show(ui, |ui| {
                ui.heading("Jacobian");
                egui::ScrollArea::vertical()
                    .id_salt("jacobian_scroll")
                    .show(ui, |ui| {
                        jacobian_panel::show(ui, &self.world.selected().robot);
                    });
            });

        let dt = f64::from(ui.input(|i| i.stable_dt));
        let motion = match self.tab {
            Tab::Drive => {
                if self.player.playing {
                    self.player.playing = false;
                }
                match &drive_motion {
                    Some(m) => {
                        let m = m.clone();
                        self.live_step(&m, dt);
                    }
                    None => self.idle_step(dt),
                }
                drive_motion
            }
            Tab::Routine | Tab::Exercises => {
                let pieces = self.player.advance(dt);
                if pieces.is_empty() {
                    self.idle_step(dt);
                }
                let played = self.play_pieces(&pieces);
                played.or_else(|| self.routine_motion_now())
            }
        };
        if motion.as_ref().is_some_and(|m| m.twist != Twist::ZERO) {
            self.scrub = None;
        }

        egui::Panel::bottom("plots")
            .resizable(true)
            .default_size(200.0)
            .show(ui, |ui| {
                self.scrubber(ui);
                plots::show(
                    ui,
                    &self.recording,
                    self.scrub.unwrap_or_else(|| self.recording.end()),
                );
            });

        let snapshot = self.snapshot(motion.as_ref());
        egui::CentralPanel::default().show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                if ui
                    .button("Reset pose")
                    .on_hover_text("Put the robot back at the origin")
                    .clicked()
                {
                    self.world.place_selected(Pose::ORIGIN);
                    self.recording.clear();
                    self.view.reset();
                }
                let pose = self.world.selected().motion.pose();
                let heading = (pose.theta.to_degrees() + 180.0).rem_euclid(360.0) - 180.0;
                ui.label(format!(
                    "R at x = {} mm, y = {} mm, heading {}°",
                    format::num(pose.x, 0),
                    format::num(pose.y, 0),
                    format::num(heading, 0)
                ));
                ui.separator();
                self.view.toolbar(ui);
            });
            let robot = self.world.selected().motion.pose().position();
            self.view.show(ui, frame, &snapshot, robot);
        });
        self.link_window(&ctx);
        self.export_window(&ctx);
        self.comparison_window(&ctx);

        let moving = motion.as_ref().is_some_and(|m| m.twist != Twist::ZERO)
            || self.player.playing
            || self.world.busy();
        if moving {
            ctx.request_repaint();
        }
        #[cfg(target_arch = "wasm32")]
        crate::web::publish(&self.summary());
        self.count_frame(&ctx);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        let saved = Saved::capture(
            &self.world,
            &self.player.routine,
            &self.input,
            self.settings,
            self.tab,
        );
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(file) = &mut self.state_file {
            {
                let mut layered = file.layer(Some(storage));
                saved.store(&mut layered);
                self.exercises.progress.store(&mut layered);
            }
            if let Err(e) = file.flush() {
                log::warn!("could not save the session: {e}");
            }
            return;
        }
        saved.store(storage);
        self.exercises.progress.store(storage);
    }
}

impl OmnimodApp {
    /// The routine's motion at the current time, for the arrows while paused.
    fn routine_motion_now(&self) -> Option<Motion> {
        let (_, command) = self.player.command_at(self.player.time)?;
        let command: Command = command.clone();
        self.world
            .selected()
            .robot
            .command(&command, &self.input.limit())
            .ok()
    }

    fn scrubber(&mut self, ui: &mut egui::Ui) {
        let end = self.recording.end();
        ui.horizontal(|ui| {
            ui.label("Recorded run:");
            let mut t = self.scrub.unwrap_or(end);
            let slider = ui.add_enabled(
                end > 0.0,
                egui::Slider::new(&mut t, 0.0..=end.max(1e-3))
                    .suffix(" s")
                    .fixed_decimals(2),
            );
            // Only the student's hand scrubs: the slider also reports a change when the run grows.
            let touched = slider.dragged() || slider.clicked() || slider.has_focus();
            if slider.changed() && touched {
                self.scrub = Some(t);
                self.player.playing = false;
            }
            if self.scrub.is_some() && ui.button("Back to now").clicked() {
                self.scrub = None;
            }
        });
    }
}

impl OmnimodApp {
    /// The model switch and the parameters a student explores.
    fn physics(&mut self, ui: &mut egui::Ui) {
        let mut model = self.world.model();
        let mut params = *self.world.params();
        let changed = egui::CollapsingHeader::new("Physics: model and parameters")
            .id_salt("physics")
            .show(ui, |ui| {
                crate::physics_panel::show(ui, &mut model, &mut params)
            })
            .body_returned
            .unwrap_or(false);
        if changed {
            self.world.set_model(model);
            if let Err(e) = self.world.set_params(params) {
                self.tell(format!("those parameters were refused: {e}"), true);
            }
            self.recording.clear();
        }
    }

    /// Runs the routine in both models (the paper's section IV) and opens the result.
    pub fn compare(&mut self) {
        let scenario = self.scenario();
        let preset = omnimod_sim::Preset::ALL.into_iter().find(|p| {
            let s = Scenario::preset(*p, omnimod_sim::PAPER_SEGMENT_S);
            s.chain.modules() == scenario.chain.modules() && s.routine == scenario.routine
        });
        match crate::compare_panel::run(&scenario, preset) {
            Ok(view) => {
                self.comparison = Some(view);
                self.comparison_open = true;
            }
            Err(e) => self.tell(format!("cannot compare: {e}"), true),
        }
    }

    pub fn comparison(&self) -> Option<&crate::compare_panel::ComparisonView> {
        self.comparison.as_ref()
    }

    fn comparison_window(&mut self, ctx: &egui::Context) {
        let Some(view) = &self.comparison else {
            return;
        };
        let mut open = self.comparison_open;
        egui::Window::new("Kinematic vs contact model")
            .open(&mut open)
            .default_width(440.0)
            .default_height(560.0)
            .show(ctx, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| crate::compare_panel::show(ui, view));
            });
        self.comparison_open = open;
        if !open {
            // Closing the window takes its paths out of the scene too.
            self.comparison = None;
        }
    }
}

/// The robot bodies, for the UI tests.
impl OmnimodApp {
    pub fn bodies(&self) -> &[Body] {
        &self.world.bodies
    }

    /// How many samples the recording of the run holds (bounded).
    pub fn recording_len(&self) -> usize {
        self.recording.records().len()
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
