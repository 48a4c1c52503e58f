//! The line under the menu: what the student's last action did, or why it was refused.
//!
//! A message belongs to the action that caused it: the next action takes it away, and
//! one about a state (two robots touching) goes when that state is gone, so nothing
//! stale stays on screen.

/// What the line says, and how long it stays.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    pub text: String,
    pub error: bool,
    /// The technical detail behind a short message (a parser's words), shown on request.
    pub details: Option<String>,
    /// The action can be undone from the line itself ("paper-3 replaced your robot — Undo").
    pub undo: bool,
    pub lasts: Lasts,
}

/// When a notice goes by itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lasts {
    /// Until the student does something else.
    NextAction,
    /// While these two floor modules touch (a bump), or until the next action.
    Contact { a: usize, b: usize },
}

impl Notice {
    pub fn new(text: impl Into<String>, error: bool) -> Self {
        Self {
            text: text.into(),
            error,
            details: None,
            undo: false,
            lasts: Lasts::NextAction,
        }
    }

    #[must_use]
    pub fn with_details(mut self, details: impl Into<String>) -> Self {
        self.details = Some(details.into());
        self
    }

    #[must_use]
    pub fn with_undo(mut self) -> Self {
        self.undo = true;
        self
    }

    #[must_use]
    pub fn lasting(mut self, lasts: Lasts) -> Self {
        self.lasts = lasts;
        self
    }
}
