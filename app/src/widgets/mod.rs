//! Small pieces the panels share: number formats, colours, the joystick, and the
//! settings' effect on egui.

pub mod format;
pub mod joystick;
pub mod palette;
pub mod settings;
