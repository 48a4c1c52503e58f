//! Edits that can be undone, and the notice rules that go with actions.

use omnimod_sim::Scenario;

use super::AppState;
use super::chain_model::{ChainEdit, ChainModel, End};
use super::history::{EditKind, Floorplan};
use super::notice::{Lasts, Notice};
use super::world::{Body, World, WorldEdit};

impl AppState {
    /// The student did something: a message about an earlier action goes.
    pub fn acted(&mut self) {
        // A bump's message stays while the bodies touch (driving on does not unsay it).
        if self
            .notice
            .as_ref()
            .is_some_and(|n| n.lasts == Lasts::NextAction)
        {
            self.notice = None;
        }
    }

    /// The floor was rebuilt: module numbers in a lasting message may mean other modules.
    pub(super) fn floor_rebuilt(&mut self) {
        if self
            .notice
            .as_ref()
            .is_some_and(|n| n.lasts != Lasts::NextAction)
        {
            self.notice = None;
        }
    }

    /// What the floor is now, for the undo history.
    pub(super) fn floorplan(&self) -> Floorplan {
        Floorplan {
            bodies: self
                .world
                .bodies
                .iter()
                .map(|b| (b.robot.chain().clone(), b.track.pose()))
                .collect(),
            selected: self.world.selected,
            routine: self.player.routine.clone(),
            events: self.player.events.clone(),
            start: self.player.start,
            model: self.world.model(),
            params: *self.world.params(),
            walls: self.world.walls().to_vec(),
            loaded: self.loaded.clone(),
        }
    }

    /// Puts a kept floor back, at rest: the routine at its start, nothing recorded.
    /// A saved design the floor uses under its name takes the floor's wheels again.
    pub(super) fn restore(&mut self, plan: Floorplan) {
        let bodies = plan
            .bodies
            .into_iter()
            .map(|(chain, pose)| Body::new(ChainModel::from_chain(chain), pose))
            .collect();
        let mut world = World::from_bodies(bodies, plan.selected);
        world.set_walls(plan.walls);
        // Kept parameters were admissible when they were kept.
        let _ = world.set_params(plan.params);
        world.set_model(plan.model);
        self.world = world;
        self.floor_rebuilt();
        self.player.routine = plan.routine;
        self.player.events = plan.events;
        self.player.start = plan.start;
        self.player.time = 0.0;
        self.player.playing = false;
        self.loaded = plan.loaded;
        self.recording.clear();
        self.scrub = None;
        self.motion = None;
        self.comparison = None;
        self.sync_palette_with_floor();
    }

    /// Keeps `before` in the history as the floor an edit changed.
    pub(super) fn remember(&mut self, kind: EditKind, label: impl Into<String>, before: Floorplan) {
        self.history.record(kind, label, before, self.clock);
    }

    pub fn undo_label(&self) -> Option<&str> {
        self.history.undo_label()
    }

    pub fn redo_label(&self) -> Option<&str> {
        self.history.redo_label()
    }

    /// Undoes the last edit and says which.
    pub fn undo(&mut self) {
        let now = self.floorplan();
        match self.history.undo(now) {
            Some((plan, label)) => {
                self.restore(plan);
                self.tell(format!("Undone: {label}."), false);
            }
            None => self.tell("There is nothing to undo.", false),
        }
    }

    pub fn redo(&mut self) {
        let now = self.floorplan();
        match self.history.redo(now) {
            Some((plan, label)) => {
                self.restore(plan);
                self.tell(format!("Redone: {label}."), false);
            }
            None => self.tell("There is nothing to redo.", false),
        }
    }

    /// Replaces the floor with `scenario` (a preset, a link, a file) and says what it
    /// replaced, with Undo on the same line.
    pub fn replace_with(&mut self, scenario: Scenario, what: &str) {
        let before = self.floorplan();
        let replaced = self.describe_floor();
        self.load(scenario);
        self.remember(EditKind::Replace, format!("open {what}"), before);
        let text = format!("Opened {what}; it replaced {replaced}.");
        self.notify(Notice::new(text, false).with_undo());
    }

    /// "your 4-module robot", "your lone module", "your 3 robots".
    fn describe_floor(&self) -> String {
        match self.world.bodies.as_slice() {
            [one] => match one.robot.modules().len() {
                1 => "your lone module".to_owned(),
                n => format!("your {n}-module robot"),
            },
            many => format!("your {} robots", many.len()),
        }
    }

    /// What an edit does, for the Undo button.
    pub(super) fn edit_label(edit: &WorldEdit) -> Option<String> {
        let robot = |i: usize| format!("robot {}", i + 1);
        Some(match edit {
            WorldEdit::Chain(ChainEdit::Add(end, ty)) => {
                let end = match end {
                    End::Front => "front",
                    End::Rear => "rear",
                };
                format!("add {ty} at the {end}")
            }
            WorldEdit::Chain(ChainEdit::Remove(k)) => format!("remove M{}", k + 1),
            WorldEdit::Chain(ChainEdit::Swap(k)) => format!("swap M{}", k + 1),
            WorldEdit::Chain(ChainEdit::MoveForward(k)) => format!("move M{} forward", k + 1),
            WorldEdit::AddRobot(ty) => format!("add a lone {ty}"),
            WorldEdit::RemoveRobot(i) => format!("take {} off the floor", robot(*i)),
            WorldEdit::Dock { front, rear } | WorldEdit::AutoDock { front, rear } => {
                format!("dock {} behind {}", robot(*rear), robot(*front))
            }
            WorldEdit::Undock { robot: i, at } => {
                format!("undock {} between M{at} and M{}", robot(*i), at + 1)
            }
            WorldEdit::Select(_) => return None,
        })
    }

    pub fn notify(&mut self, notice: Notice) {
        self.notice = Some(notice);
    }
}
