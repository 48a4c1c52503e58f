//! The scene's palette for the app's theme: the background, and the ink and halo
//! of its labels, so text keeps its contrast. The parts (modules, wheels, the pale
//! floor) keep their colours in every theme.
//!
//! The app passes one per frame from its own theme (`SceneRenderer::set_theme`):
//! `SceneTheme::default()` (the look the scene has always had) under its light and
//! dark themes, whose scene is the same pale floor, and `SceneTheme::high_contrast()`
//! under its high-contrast theme.

use crate::paint::Paint;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneTheme {
    /// The clear colour, which the far floor fades into.
    pub background: Paint,
    /// The outline around every glyph.
    pub halo: Paint,
    /// How opaque the halo is (0 to 1).
    pub halo_opacity: f32,
    /// The colour labels are pulled towards by `ink_mix`.
    pub ink: Paint,
    /// 0 keeps each label's own colour (the ICR red, the zone's amber); 1 draws all in `ink`.
    pub ink_mix: f32,
    /// Each label on a box of its halo's colour, not only outlined.
    pub boxed: bool,
}

impl Default for SceneTheme {
    fn default() -> Self {
        Self::light()
    }
}

impl SceneTheme {
    /// The scene's usual look: a pale sky, labels in their colours darkened enough to
    /// read on the pale floor (the zone's amber would not), on a light halo.
    pub fn light() -> Self {
        Self {
            background: Paint::srgb(214, 222, 230),
            halo: Paint::srgb(246, 246, 242),
            halo_opacity: 0.92,
            ink: Paint::srgb(20, 22, 28),
            ink_mix: 0.45,
            boxed: false,
        }
    }

    /// For a washed-out projector: every label white on a black box.
    pub fn high_contrast() -> Self {
        Self {
            background: Self::light().background,
            halo: Paint::srgb(0, 0, 0),
            halo_opacity: 1.0,
            ink: Paint::srgb(255, 255, 255),
            ink_mix: 1.0,
            boxed: true,
        }
    }

    /// The colour a label painted `paint` is drawn in.
    pub fn text(&self, paint: Paint) -> Paint {
        paint.mix(self.ink, self.ink_mix)
    }
}
