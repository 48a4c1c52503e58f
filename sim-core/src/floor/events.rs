//! What the docking mechanism did or refused, and what the bodies ran into, kept in
//! a bounded log.

use glam::DVec2;
use serde::Serialize;

use super::Floor;

/// Most events a floor keeps: past it the oldest half is dropped (and counted), so a
/// long lesson keeps its latest news in bounded memory.
pub const MAX_EVENTS: usize = 4096;

/// What kind of thing happened. Serialised by [`FloorEventKind::name`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FloorEventKind {
    /// A request to dock two robots.
    Dock,
    /// A request to undock after a module.
    Undock,
    /// An auto-dock started, docked, or gave up.
    AutoDock,
    /// A coupling's pin reached the locking holes: the two are one robot.
    Locked,
    /// A coupling's pin left the locking holes: the rear part backs away.
    Unlocked,
    /// The rear part has backed away; the coupling is gone.
    Separated,
    /// A robot could not follow its command (it stops).
    Command,
    /// Two modules of different robots started to touch: `front` is the module that
    /// ran into `rear`. Logged once per contact, when it starts.
    Bumped,
    /// A module's body started to touch a wall: `front` (and `rear`) is the module, and
    /// `wall` says which wall and where. Logged once per contact, when it starts.
    HitWall,
}

impl FloorEventKind {
    /// Every kind, in declaration order.
    pub const ALL: [Self; 9] = [
        Self::Dock,
        Self::Undock,
        Self::AutoDock,
        Self::Locked,
        Self::Unlocked,
        Self::Separated,
        Self::Command,
        Self::Bumped,
        Self::HitWall,
    ];

    /// The kind's name, as the CLI's JSON writes it (`dock`, `auto_dock`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Dock => "dock",
            Self::Undock => "undock",
            Self::AutoDock => "auto_dock",
            Self::Locked => "locked",
            Self::Unlocked => "unlocked",
            Self::Separated => "separated",
            Self::Command => "command",
            Self::Bumped => "bumped",
            Self::HitWall => "hit_wall",
        }
    }
}

impl std::fmt::Display for FloorEventKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Something the docking mechanism did or refused.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloorEvent {
    /// When it happened (s).
    pub t: f64,
    /// A request (`Dock`, `Undock`, `AutoDock`), a stage reached (`Locked`, `Unlocked`,
    /// `Separated`), a command the robot could not follow (`Command`), or two robots
    /// that started to touch (`Bumped`), or a module that started to touch a wall (`HitWall`).
    pub kind: FloorEventKind,
    /// The front module of the coupling (the robot's front module for `Command`, the
    /// module that ran into the other for `Bumped`, the module for `HitWall`).
    pub front: usize,
    /// The rear module of the coupling (the robot's front module for `Command`, the
    /// module run into for `Bumped`, the module again for `HitWall`).
    pub rear: usize,
    /// Whether the request was accepted (always true for a stage reached).
    pub ok: bool,
    /// What happened, or why it was refused, in one line.
    pub message: String,
    /// For `HitWall`, the wall and the point where the module met it; `None` otherwise
    /// (and then left out of the JSON, so the other kinds read as they always have).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wall: Option<WallTouch>,
}

/// Where a module started to touch a wall, as a `HitWall` event carries it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct WallTouch {
    /// The wall's number: its index in [`Floor::walls`], in the order they were added.
    pub wall: usize,
    /// Where the module's body meets it (world, mm).
    pub point: DVec2,
}

impl Floor {
    /// The latest events, oldest first (at most `MAX_EVENTS`).
    #[must_use]
    pub fn events(&self) -> &[FloorEvent] {
        &self.events
    }

    /// How many events there have ever been, kept or dropped: the difference between two
    /// readings is how many happened in between (the newest that many of `events`).
    #[must_use]
    pub fn event_count(&self) -> usize {
        self.dropped_events + self.events.len()
    }

    pub(super) fn log(
        &mut self,
        kind: FloorEventKind,
        front: usize,
        rear: usize,
        ok: bool,
        message: String,
    ) {
        self.record(FloorEvent {
            t: self.time,
            kind,
            front,
            rear,
            ok,
            message,
            wall: None,
        });
    }

    /// Keeps `event`; a full log first drops its oldest half.
    pub(super) fn record(&mut self, event: FloorEvent) {
        if self.events.len() >= MAX_EVENTS {
            let half = MAX_EVENTS / 2;
            self.events.drain(..half);
            self.dropped_events += half;
        }
        self.events.push(event);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_serialises_as_its_name() {
        for kind in FloorEventKind::ALL {
            let Ok(json) = serde_json::to_string(&kind) else {
                panic!("{kind:?} does not serialise");
            };
            assert_eq!(json, format!("\"{}\"", kind.name()));
        }
        assert_eq!(FloorEventKind::AutoDock.to_string(), "auto_dock");
    }
}
