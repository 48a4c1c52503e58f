//! Undo and redo for every edit of the robots, the routine and the floor: each edit
//! keeps what the floor was before it, so a preset that replaced the student's robot
//! is one Ctrl+Z away.

use omnimod_sim::scenario::Event;
use omnimod_sim::{Chain, FloorParams, Model, Pose, Scenario, Segment, Wall};

/// At most this many edits can be undone: memory stays bounded in a long lesson.
pub const MAX_UNDO: usize = 64;
/// Edits of one kind closer together than this (s) are one step (a slider's drag, typing).
const MERGE_S: f64 = 1.0;

/// What an edit changed, so a run of the same kind can be one undo step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EditKind {
    /// A chain edit, a robot added or taken off, a dock or undock, a pose reset.
    Robots,
    Routine,
    Physics,
    /// A scenario, preset, link or file replaced the whole floor.
    Replace,
}

impl EditKind {
    fn merges(self) -> bool {
        matches!(self, Self::Routine | Self::Physics)
    }
}

/// Everything an edit can change: the robots and their poses, the routine and its
/// events, the model and its parameters, and the walls a scenario brought.
#[derive(Clone, Debug, PartialEq)]
pub struct Floorplan {
    pub bodies: Vec<(Chain, Pose)>,
    pub selected: usize,
    pub routine: Vec<Segment>,
    pub events: Vec<Event>,
    pub start: Pose,
    pub model: Model,
    pub params: FloorParams,
    pub walls: Vec<Wall>,
    pub loaded: Option<Box<Scenario>>,
}

#[derive(Clone, Debug)]
struct Entry {
    label: String,
    before: Floorplan,
}

#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<Entry>,
    redo: Vec<Entry>,
    /// The kind and time of the last edit kept, to merge a drag into one step.
    last: Option<(EditKind, f64)>,
}

impl History {
    /// Keeps `before` as the floor an edit made at time `now` (s) changed.
    pub fn record(
        &mut self,
        kind: EditKind,
        label: impl Into<String>,
        before: Floorplan,
        now: f64,
    ) {
        let merge = kind.merges()
            && self
                .last
                .is_some_and(|(k, t)| k == kind && (now - t).abs() < MERGE_S)
            && !self.undo.is_empty();
        self.last = Some((kind, now));
        self.redo.clear();
        if merge {
            return;
        }
        if self.undo.len() >= MAX_UNDO {
            self.undo.remove(0);
        }
        self.undo.push(Entry {
            label: label.into(),
            before,
        });
    }

    /// What Undo would undo, for its button.
    pub fn undo_label(&self) -> Option<&str> {
        self.undo.last().map(|e| e.label.as_str())
    }

    pub fn redo_label(&self) -> Option<&str> {
        self.redo.last().map(|e| e.label.as_str())
    }

    /// The floor to go back to, given the floor now (kept for Redo), and what was undone.
    pub fn undo(&mut self, now: Floorplan) -> Option<(Floorplan, String)> {
        let entry = self.undo.pop()?;
        self.last = None;
        self.redo.push(Entry {
            label: entry.label.clone(),
            before: now,
        });
        Some((entry.before, entry.label))
    }

    pub fn redo(&mut self, now: Floorplan) -> Option<(Floorplan, String)> {
        let entry = self.redo.pop()?;
        self.last = None;
        self.undo.push(Entry {
            label: entry.label.clone(),
            before: now,
        });
        Some((entry.before, entry.label))
    }

    /// How many edits can be undone.
    pub fn depth(&self) -> usize {
        self.undo.len()
    }
}

#[allow(clippy::unwrap_used)]
#[cfg(test)]
mod tests {
    use super::*;

    fn plan(n: usize) -> Floorplan {
        Floorplan {
            bodies: Vec::new(),
            selected: n,
            routine: Vec::new(),
            events: Vec::new(),
            start: Pose::ORIGIN,
            model: Model::Kinematic,
            params: FloorParams::default(),
            walls: Vec::new(),
            loaded: None,
        }
    }

    #[test]
    fn undo_then_redo_walks_back_and_forth() {
        let mut h = History::default();
        h.record(EditKind::Robots, "add", plan(0), 0.0);
        h.record(EditKind::Robots, "remove", plan(1), 5.0);
        let (back, label) = h.undo(plan(2)).unwrap();
        assert_eq!((back.selected, label.as_str()), (1, "remove"));
        let (back, _) = h.undo(plan(1)).unwrap();
        assert_eq!(back.selected, 0);
        assert!(h.undo(plan(0)).is_none());
        let (fwd, label) = h.redo(plan(0)).unwrap();
        assert_eq!((fwd.selected, label.as_str()), (1, "add"));
        let (fwd, _) = h.redo(plan(1)).unwrap();
        assert_eq!(fwd.selected, 2);
        assert!(h.redo(plan(2)).is_none());
    }

    #[test]
    fn a_drag_is_one_step_and_a_new_edit_clears_redo() {
        let mut h = History::default();
        for k in 0..30 {
            h.record(
                EditKind::Routine,
                "edit the routine",
                plan(k),
                f64::from(k as u8) * 0.1,
            );
        }
        assert_eq!(h.depth(), 1);
        assert_eq!(h.undo(plan(99)).unwrap().0.selected, 0);
        assert!(h.redo_label().is_some());
        h.record(EditKind::Robots, "add", plan(5), 10.0);
        assert!(h.redo_label().is_none());
    }

    #[test]
    fn history_is_bounded() {
        let mut h = History::default();
        for k in 0..(3 * MAX_UNDO) {
            h.record(EditKind::Robots, "add", plan(k), k as f64);
        }
        assert_eq!(h.depth(), MAX_UNDO);
    }
}
