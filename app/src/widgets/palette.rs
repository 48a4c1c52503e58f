//! Colours shared by the panels and the top view, so a module type looks the
//! same everywhere.

use egui::Color32;
use omnimod_sim::ModuleType;

pub fn module(ty: ModuleType) -> Color32 {
    match ty {
        ModuleType::I => Color32::from_rgb(70, 130, 200),
        ModuleType::II => Color32::from_rgb(225, 140, 45),
    }
}

/// Wheels asked to spin faster than the motors can.
pub const OVER_LIMIT: Color32 = Color32::from_rgb(220, 50, 50);
