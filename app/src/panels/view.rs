//! What every panel is (egui's demo `View`).

use egui::Ui;

use crate::command::Command;
use crate::state::AppState;

/// A panel or window of the app: it draws itself from the state and says what should
/// change as commands; it holds only its own UI state.
pub trait View {
    fn ui(&mut self, ui: &mut Ui, state: &AppState, commands: &mut Vec<Command>);
}
