//! Docking events a student adds to an attempt: dock, undock or auto-dock at a
//! time, naming modules by number (the start chain's first, then each other robot's).

use omnimod_sim::exercise::Allowed;
use omnimod_sim::scenario::{Action, Event};
use serde_json::{Value, json};

/// The most events the editor holds; the built-in exercises need one or two.
pub const MAX_EVENT_ROWS: usize = 20;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventKind {
    Dock,
    Undock,
    AutoDock,
}

impl EventKind {
    pub const ALL: [Self; 3] = [Self::Dock, Self::Undock, Self::AutoDock];

    pub fn label(self) -> &'static str {
        match self {
            Self::Dock => "dock",
            Self::Undock => "undock",
            Self::AutoDock => "auto-dock",
        }
    }

    /// Whether an exercise allowing `allowed` lets the student use this kind: couple
    /// and uncouple with `docking`, auto-dock only with `auto_dock`.
    pub fn allowed(self, allowed: &Allowed) -> bool {
        match self {
            Self::Dock | Self::Undock => allowed.docking,
            Self::AutoDock => allowed.auto_dock,
        }
    }

    /// The kinds the event editor offers in an exercise allowing `allowed`.
    pub fn offered(allowed: &Allowed) -> Vec<Self> {
        Self::ALL
            .into_iter()
            .filter(|k| k.allowed(allowed))
            .collect()
    }

    fn key(self) -> &'static str {
        match self {
            Self::Dock => "dock",
            Self::Undock => "undock",
            Self::AutoDock => "auto_dock",
        }
    }
}

/// One event: at `at` s, dock (or auto-dock) the robot of module `rear` behind the
/// robot of module `front`; or undock after module `front`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventRow {
    pub kind: EventKind,
    pub at: f64,
    pub front: usize,
    pub rear: usize,
}

impl EventRow {
    /// The event as sim-core's scenario holds it.
    pub fn to_event(&self) -> Event {
        let action = match self.kind {
            EventKind::Dock => Action::Dock {
                front: self.front,
                rear: self.rear,
            },
            EventKind::AutoDock => Action::AutoDock {
                front: self.front,
                rear: self.rear,
            },
            EventKind::Undock => Action::Undock { after: self.front },
        };
        Event {
            at: self.at,
            action,
        }
    }

    /// The event in a scenario file's form.
    pub fn to_json(&self) -> Value {
        match self.kind {
            EventKind::Undock => json!({"at": self.at, "undock": {"after": self.front}}),
            kind => json!({"at": self.at, kind.key(): {"front": self.front, "rear": self.rear}}),
        }
    }

    /// A scenario file's event as a row; `None` for anything else.
    pub fn from_json(v: &Value) -> Option<Self> {
        let at = v.get("at")?.as_f64()?;
        let index = |v: &Value, key: &str| usize::try_from(v.get(key)?.as_u64()?).ok();
        if let Some(u) = v.get("undock") {
            return Some(Self {
                kind: EventKind::Undock,
                at,
                front: index(u, "after")?,
                rear: 0,
            });
        }
        let kind = [EventKind::Dock, EventKind::AutoDock]
            .into_iter()
            .find(|k| v.get(k.key()).is_some())?;
        let pair = v.get(kind.key())?;
        Some(Self {
            kind,
            at,
            front: index(pair, "front")?,
            rear: index(pair, "rear")?,
        })
    }

    /// "dock module 1 behind module 0 at 0.0 s", for the notice line.
    pub fn describe(&self) -> String {
        describe(&self.to_event())
    }
}

/// "dock module 1 behind module 0 at 0.0 s", for the notice line.
pub fn describe(event: &Event) -> String {
    match event.action {
        Action::Undock { after } => format!("undock after module {after} at {:.1} s", event.at),
        Action::Dock { front, rear } => {
            format!(
                "dock module {rear} behind module {front} at {:.1} s",
                event.at
            )
        }
        Action::AutoDock { front, rear } => {
            format!(
                "auto-dock module {rear} behind module {front} at {:.1} s",
                event.at
            )
        }
    }
}

/// The events due in the piece of routine from `t0` lasting `dt`: each fires once,
/// at the first step at or after its time, as in a scenario run.
pub fn due(events: &[Event], t0: f64, dt: f64) -> Vec<Event> {
    let mut due: Vec<Event> = events
        .iter()
        .filter(|e| e.at >= t0 && e.at < t0 + dt)
        .copied()
        .collect();
    due.sort_by(|a, b| a.at.total_cmp(&b.at));
    due
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use omnimod_sim::Exercise;
    use omnimod_sim::exercise::builtin;

    use super::*;

    fn row(kind: EventKind, at: f64, front: usize, rear: usize) -> EventRow {
        EventRow {
            kind,
            at,
            front,
            rear,
        }
    }

    #[test]
    fn rows_are_the_files_events() {
        assert_eq!(
            row(EventKind::Dock, 0.0, 0, 1).to_json(),
            json!({"at": 0.0, "dock": {"front": 0, "rear": 1}})
        );
        assert_eq!(
            row(EventKind::AutoDock, 2.5, 1, 0).to_json(),
            json!({"at": 2.5, "auto_dock": {"front": 1, "rear": 0}})
        );
        assert_eq!(
            row(EventKind::Undock, 4.0, 1, 7).to_json(),
            json!({"at": 4.0, "undock": {"after": 1}})
        );
        for r in [
            row(EventKind::Dock, 3.0, 1, 0),
            row(EventKind::AutoDock, 0.5, 0, 2),
            row(EventKind::Undock, 4.0, 1, 0),
        ] {
            assert_eq!(EventRow::from_json(&r.to_json()), Some(r));
        }
        assert_eq!(EventRow::from_json(&json!({"at": 1})), None);
        assert_eq!(
            EventRow::from_json(&json!({"dock": {"front": 0, "rear": 1}})),
            None
        );
        assert_eq!(
            EventRow::from_json(&json!({"at": 1, "dock": {"front": -1, "rear": 1}})),
            None
        );
    }

    #[test]
    fn the_checker_reads_rows_as_events() {
        let e: Exercise = builtin("couple-and-strafe").unwrap();
        let rows: Vec<EventRow> = e
            .solution
            .events
            .iter()
            .filter_map(EventRow::from_json)
            .collect();
        assert_eq!(rows, [row(EventKind::Dock, 0.0, 0, 1)]);
        let back: Vec<Value> = rows.iter().map(EventRow::to_json).collect();
        let a = omnimod_sim::Attempt {
            events: back,
            ..e.solution.clone()
        };
        assert!(omnimod_sim::exercise::check(&e, &a).passed);
    }

    #[test]
    fn only_the_allowed_kinds_are_offered() {
        let mut a = Allowed {
            docking: true,
            ..Allowed::default()
        };
        assert_eq!(EventKind::offered(&a), [EventKind::Dock, EventKind::Undock]);
        a.auto_dock = true;
        assert_eq!(EventKind::offered(&a), EventKind::ALL);
        a.docking = false;
        assert_eq!(EventKind::offered(&a), [EventKind::AutoDock]);
        a.auto_dock = false;
        assert!(EventKind::offered(&a).is_empty());
    }

    #[test]
    fn each_event_is_due_once() {
        let events = [
            row(EventKind::Dock, 0.0, 0, 1).to_event(),
            row(EventKind::Undock, 1.0, 0, 0).to_event(),
        ];
        assert_eq!(due(&events, 0.0, 0.25), [events[0]]);
        assert!(due(&events, 0.25, 0.5).is_empty());
        assert!(due(&events, 0.75, 0.25).is_empty());
        assert_eq!(due(&events, 1.0, 0.25), [events[1]]);
        assert!(due(&events, 1.25, 0.25).is_empty());
    }
}
