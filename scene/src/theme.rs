//! The scene's palette for the app's theme: the background, the floor and its grid,
//! how the marks drawn over it (trails, arrows, guides) are lifted, and the ink and
//! halo of its labels, so lines and text keep their contrast. The modules and wheels
//! keep their colours in every theme.
//!
//! The app passes one per frame from its own theme (`SceneRenderer::set_theme`):
//! `SceneTheme::default()` (the look the scene has always had) under its light and
//! dark themes, whose scene is the same pale floor, and `SceneTheme::high_contrast()`
//! under its high-contrast theme: a black floor with bright lines and white labels.

use crate::paint::Paint;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneTheme {
    /// The clear colour, which the far floor fades into.
    pub background: Paint,
    /// The floor, its 100 mm lines and its metre lines.
    pub floor: Paint,
    pub grid_minor: Paint,
    pub grid_major: Paint,
    /// What the oldest part of a trail fades towards: about the floor's colour.
    pub fade: Paint,
    /// How far the marks over the floor (trails, dashes, arrows, zones, guides, the goal)
    /// are mixed towards white (0 to 1): the dark ones would vanish on a dark floor.
    pub mark_lift: f32,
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
            floor: Paint::from_linear(0.93, 0.93, 0.90),
            grid_minor: Paint::from_linear(0.72, 0.73, 0.72),
            grid_major: Paint::from_linear(0.45, 0.47, 0.48),
            fade: crate::paint::colors::floor(),
            mark_lift: 0.0,
            halo: Paint::srgb(246, 246, 242),
            halo_opacity: 0.92,
            ink: Paint::srgb(20, 22, 28),
            ink_mix: 0.45,
            boxed: false,
        }
    }

    /// For a washed-out projector: a black floor with bright grid lines and marks, and
    /// every label white on a black box.
    pub fn high_contrast() -> Self {
        Self {
            background: Paint::srgb(0, 0, 0),
            floor: Paint::srgb(14, 14, 16),
            grid_minor: Paint::srgb(70, 72, 76),
            grid_major: Paint::srgb(190, 192, 196),
            fade: Paint::srgb(14, 14, 16),
            mark_lift: 0.45,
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

    /// The colour a mark painted `paint` is drawn in.
    pub fn mark(&self, paint: Paint) -> Paint {
        let white = Paint::srgb(255, 255, 255);
        let white = if paint.is_unlit() {
            white.unlit()
        } else {
            white
        };
        paint.mix(white, self.mark_lift)
    }
}
