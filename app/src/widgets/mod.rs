//! Small pieces the panels share: number formats, colours, the joystick, the angle dial, the plots
//! of a run, and the settings' effect on egui.

pub mod dial;
pub mod format;
pub mod joystick;
pub mod mobility;
pub mod palette;
pub mod run_plot;
pub mod settings;
