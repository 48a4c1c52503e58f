//! What the app knows: the floor and its robots, the drive input, the routine and its
//! recording, the scrubbed time, the exercises, the last comparison and the notice line.
//!
//! It knows no egui, no panel and no app shell (a workspace test checks it): panels
//! read it and push [`crate::command::Command`]s, the shell applies them through the
//! methods here, and [`AppState::frame`] steps the simulation.

pub mod chain_model;
pub mod comparison;
pub mod designer;
pub mod designing;
pub mod drive;
mod editing;
pub mod exercises;
mod exercising;
mod handing;
pub mod history;
pub mod notice;
pub mod pace;
pub mod player;
pub mod settings;
mod snapshot;
mod step;
pub mod track;
pub mod world;

use omnimod_sim::scenario::FloorSetup;
use omnimod_sim::{Motion, Pose, Preset, Scenario, Segment};
use serde::{Deserialize, Serialize};

use self::chain_model::ChainModel;
use self::comparison::{ComparisonView, Pending};
use self::designer::Designer;
use self::drive::DriveInput;
use self::exercises::Exercises;
use self::history::{EditKind, History};
pub use self::notice::{Lasts, Notice};
use self::player::{Player, Recording};
use self::settings::Settings;
use self::world::{Body, World, WorldEdit};

/// What moves the selected robot: the live drive input, or the routine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Tab {
    #[default]
    Drive,
    Routine,
    /// Classroom exercises: the routine plays as in the Routine tab.
    Exercises,
}

/// One of the playback buttons, in the Routine tab or an exercise's routine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Playback {
    Play,
    Pause,
    Step,
    /// Back to the routine's start: pose, clock and recording.
    Reset,
}

/// What the student asks of the picked exercise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseStep {
    /// Put the picked exercise's start on the floor, with an empty routine.
    Start,
    /// Back to the start, keeping the routine to edit.
    TryAgain,
    ShowAnswer,
    /// Judge the attempt; a routine then plays in the scene before the verdict shows.
    Check,
    /// Stop playing the checked attempt and show its verdict now.
    Skip,
}

#[derive(Debug)]
pub struct AppState {
    world: World,
    input: DriveInput,
    tab: Tab,
    player: Player,
    recording: Recording,
    /// The time the scene and plots show when the student scrubs back; `None` is now.
    scrub: Option<f64>,
    settings: Settings,
    notice: Option<Notice>,
    /// The last comparison of the routine (kinematic against contact or multibody), while its window is open.
    comparison: Option<ComparisonView>,
    /// A comparison still running, a slice of steps per frame.
    comparing: Option<Pending>,
    exercises: Exercises,
    /// What the selected robot's wheels were told in the last frame, for the scene's arrows.
    motion: Option<Motion>,
    /// The scenario last loaded, while it has docking events: a reset puts its whole
    /// floor back, since the events may have docked or split its robots.
    loaded: Option<Box<Scenario>>,
    /// The edits that can be undone and redone.
    history: History,
    /// Seconds of frames since the app started: the history merges a drag's edits by it.
    clock: f64,
    /// The module designer's design and what it does.
    designer: Designer,
    /// The designs saved from the designer, offered in the palette after the built-in ones.
    palette: Vec<omnimod_sim::Design>,
    /// How fast the simulation keeps up with real time (`pace.rs`, `step.rs`).
    pace: pace::Pace,
    /// The selected robot's battery energy when the recorded run began (J).
    energy_base: Option<f64>,
}

impl Default for AppState {
    fn default() -> Self {
        Self::new(
            World::default(),
            Preset::Paper2.routine(omnimod_sim::PAPER_SEGMENT_S),
            DriveInput::default(),
            Settings::default(),
            Tab::Drive,
        )
    }
}

impl AppState {
    pub fn new(
        world: World,
        routine: Vec<Segment>,
        input: DriveInput,
        settings: Settings,
        tab: Tab,
    ) -> Self {
        Self {
            world,
            input,
            tab,
            player: Player {
                routine,
                ..Player::default()
            },
            recording: Recording::default(),
            scrub: None,
            settings,
            notice: None,
            comparison: None,
            comparing: None,
            exercises: Exercises::default(),
            motion: None,
            loaded: None,
            history: History::default(),
            clock: 0.0,
            designer: Designer::default(),
            palette: Vec::new(),
            pace: pace::Pace::default(),
            energy_base: None,
        }
    }

    pub fn world(&self) -> &World {
        &self.world
    }

    /// The robot bodies on the floor, the selected one among them.
    pub fn bodies(&self) -> &[Body] {
        &self.world.bodies
    }

    pub fn input(&self) -> &DriveInput {
        &self.input
    }

    pub fn tab(&self) -> Tab {
        self.tab
    }

    pub fn player(&self) -> &Player {
        &self.player
    }

    pub fn recording(&self) -> &Recording {
        &self.recording
    }

    /// How many samples the recording of the run holds (bounded).
    pub fn recording_len(&self) -> usize {
        self.recording.records().len()
    }

    pub fn scrub(&self) -> Option<f64> {
        self.scrub
    }

    pub fn settings(&self) -> Settings {
        self.settings
    }

    pub fn notice(&self) -> Option<&Notice> {
        self.notice.as_ref()
    }

    pub fn comparison(&self) -> Option<&ComparisonView> {
        self.comparison.as_ref()
    }

    pub fn exercises(&self) -> &Exercises {
        &self.exercises
    }

    pub fn exercises_mut(&mut self) -> &mut Exercises {
        &mut self.exercises
    }

    /// The selected robot's chain and its kinematic model.
    pub fn robot(&self) -> &ChainModel {
        &self.world.selected().robot
    }

    /// The selected robot's wheel encoders (rad turned since the floor started, in the
    /// Jacobian's order): never hidden, since odometry is worked out from them.
    pub fn encoders(&self) -> Vec<f64> {
        self.world.encoders(self.world.selected)
    }

    /// The motion the selected robot was last told, while something drives it.
    pub fn motion(&self) -> Option<&Motion> {
        self.motion.as_ref()
    }

    /// Whether anything moves, so the shell keeps repainting.
    pub fn moving(&self) -> bool {
        self.motion
            .as_ref()
            .is_some_and(|m| m.twist != omnimod_sim::Twist::ZERO)
            || self.player.playing
            || self.world.busy()
    }

    pub fn tell(&mut self, text: impl Into<String>, error: bool) {
        self.notify(Notice::new(text, error));
    }

    pub fn dismiss_notice(&mut self) {
        self.notice = None;
    }

    pub fn set_tab(&mut self, tab: Tab) {
        self.tab = tab;
    }

    pub fn set_settings(&mut self, settings: Settings) {
        self.settings = settings;
    }

    pub fn set_input(&mut self, input: DriveInput) {
        self.input = input;
    }

    /// The drive keys held this frame; pressing one after none is an action.
    pub fn keys(&mut self, held: drive::KeysHeld) {
        let before = self.input.driving_by_keys();
        self.input.keys(held);
        if !before && self.input.driving_by_keys() {
            self.acted();
        }
    }

    pub fn set_routine(&mut self, routine: Vec<Segment>) {
        if routine != self.player.routine {
            // An edit while a checked attempt plays would play a routine the checker did not judge.
            self.skip_check();
            let before = self.floorplan();
            self.remember(EditKind::Routine, "edit the routine", before);
            self.player.routine = routine;
        }
    }

    pub fn set_playback_speed(&mut self, speed: f64) {
        if speed.is_finite() {
            self.player.speed = speed.clamp(
                *player::PLAYBACK_SPEEDS.start(),
                *player::PLAYBACK_SPEEDS.end(),
            );
        }
    }

    /// Shows the recording at `t` (pausing the routine), or the live state for `None`.
    pub fn scrub_to(&mut self, t: Option<f64>) {
        self.scrub = t.filter(|t| t.is_finite());
        if self.scrub.is_some() {
            self.player.playing = false;
        }
    }

    /// Applies a floor edit; one that cannot be done leaves everything unchanged and says why.
    pub fn edit(&mut self, edit: WorldEdit) {
        let added = match &edit {
            WorldEdit::Chain(chain_model::ChainEdit::Add(_, kind)) | WorldEdit::AddRobot(kind) => {
                Some(kind)
            }
            _ => None,
        };
        if let Some(why) = added.and_then(|k| self.clashes_on_floor(k)) {
            self.tell(why, true);
            return;
        }
        let before = self.floorplan();
        let label = Self::edit_label(&edit);
        match self.world.apply(edit) {
            Ok(()) => {
                if let Some(label) = label {
                    self.remember(EditKind::Robots, label, before);
                }
                self.floor_rebuilt();
                // The floor is the student's now, not the loaded scenario's.
                self.loaded = None;
                self.recording.clear();
                self.scrub = None;
            }
            Err(why) => self.tell(why, true),
        }
    }

    /// Puts the selected robot back at the origin.
    pub fn reset_pose(&mut self) {
        let before = self.floorplan();
        self.remember(EditKind::Robots, "reset the pose", before);
        self.world.place_selected(Pose::ORIGIN);
        self.loaded = None;
        self.recording.clear();
    }

    /// The model switch and the parameters; refused parameters change nothing and say why.
    pub fn set_physics(&mut self, model: omnimod_sim::Model, params: omnimod_sim::FloorParams) {
        if model == self.world.model() && params == *self.world.params() {
            return;
        }
        let before = self.floorplan();
        if let Err(e) = self.world.set_physics(model, params) {
            self.tell(format!("those parameters were refused: {e}"), true);
            return;
        }
        self.remember(EditKind::Physics, "change the physics", before);
        self.loaded = None;
        self.pace.forget();
        self.recording.clear();
    }

    /// The scenario a link or file carries: the selected robot, where its routine starts,
    /// the routine, and the other robots, so a shared link shows the whole floor.
    pub fn scenario(&self) -> Scenario {
        let body = self.world.selected();
        let start = if self.player.time > 0.0 {
            self.player.start
        } else {
            body.track.pose()
        };
        let mut config = omnimod_sim::RunConfig::default();
        config.motor_limit.enforce = self.input.enforce_limit;
        let params = self.world.params();
        let robots = self
            .world
            .bodies
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != self.world.selected)
            .map(|(_, b)| (b.robot.chain().clone(), b.track.pose()))
            .collect();
        Scenario {
            chain: body.robot.chain().clone(),
            start_pose: start,
            routine: self.player.routine.clone(),
            config,
            floor: FloorSetup {
                robots,
                events: self.player.events.clone(),
                walls: self.world.walls().to_vec(),
                model: self.world.model(),
                contact: params.contact,
                multibody: params.multibody,
                docking: params.docking,
                rollers: params.rollers,
                latch: params.latch,
            },
        }
    }

    /// Replaces the floor with `scenario`'s robots at their start, ready to play its routine.
    pub fn load(&mut self, mut scenario: Scenario) {
        self.take_designs(&mut scenario);
        self.loaded = (!scenario.floor.events.is_empty()).then(|| Box::new(scenario.clone()));
        let robot = ChainModel::from_chain(scenario.chain);
        let mut bodies = vec![Body::new(robot, scenario.start_pose)];
        for (chain, pose) in std::mem::take(&mut scenario.floor.robots) {
            bodies.push(Body::new(ChainModel::from_chain(chain), pose));
        }
        bodies.truncate(world::MAX_ROBOTS);
        let mut world = World::from_bodies(bodies, 0);
        world.set_walls(std::mem::take(&mut scenario.floor.walls));
        let params = omnimod_sim::FloorParams {
            contact: scenario.floor.contact,
            multibody: scenario.floor.multibody,
            docking: scenario.floor.docking,
            rollers: scenario.floor.rollers,
            latch: scenario.floor.latch,
            ..*world.params()
        };
        // A validated scenario's parameters are admissible; if not, the defaults stay.
        let _ = world.set_params(params);
        world.set_model(scenario.floor.model);
        self.world = world;
        self.pace.forget();
        self.floor_rebuilt();
        // A link or file opens at rest, paused at its routine's start.
        self.input.twist = omnimod_sim::Twist::ZERO;
        self.input.wheels.iter_mut().for_each(|w| *w = 0.0);
        self.exercises.left();
        self.comparison = None;
        self.input.enforce_limit = scenario.config.motor_limit.enforce;
        self.player = Player {
            routine: scenario.routine,
            events: scenario.floor.events,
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
        self.motion = None;
    }

    /// Loads one of the paper's routines and says so.
    pub fn load_preset(&mut self, preset: Preset) {
        self.replace_with(
            Scenario::preset(preset, omnimod_sim::PAPER_SEGMENT_S),
            &format!("the paper's routine {}", preset.name()),
        );
    }

    /// Starts the routine, as the Play button does.
    pub fn play(&mut self) {
        self.tab = Tab::Routine;
        self.playback(Playback::Play);
    }
}
