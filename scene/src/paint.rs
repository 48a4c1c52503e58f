//! Colours of the scene: sRGB as designed, linear as lit, and the palette of parts.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    rgb: [f32; 3],
    unlit: f32,
}

impl Paint {
    pub fn srgb(r: u8, g: u8, b: u8) -> Self {
        Self {
            rgb: [r, g, b].map(|c| srgb_to_linear(f32::from(c) / 255.0)),
            unlit: 0.0,
        }
    }

    /// A colour given in linear light, as a shader computes it.
    pub fn from_linear(r: f32, g: f32, b: f32) -> Self {
        Self {
            rgb: [r, g, b],
            unlit: 0.0,
        }
    }

    pub fn is_unlit(self) -> bool {
        self.unlit > 0.5
    }

    /// Relative luminance (0 black to 1 white), for contrast.
    pub fn luminance(self) -> f32 {
        0.2126 * self.rgb[0] + 0.7152 * self.rgb[1] + 0.0722 * self.rgb[2]
    }

    pub fn unlit(self) -> Self {
        Self { unlit: 1.0, ..self }
    }

    /// Mixes towards `other` by `t` (0 keeps self).
    pub fn mix(self, other: Self, t: f32) -> Self {
        let t = t.clamp(0.0, 1.0);
        Self {
            rgb: [0, 1, 2].map(|i| self.rgb[i] + (other.rgb[i] - self.rgb[i]) * t),
            unlit: self.unlit + (other.unlit - self.unlit) * t,
        }
    }

    pub fn linear(self) -> [f32; 3] {
        self.rgb
    }

    /// Linear RGB and the unlit factor, as an instance's colour.
    pub fn instance_color(self) -> [f32; 4] {
        [self.rgb[0], self.rgb[1], self.rgb[2], self.unlit]
    }

    /// sRGB-encoded (0 to 1), as stored in the colour target.
    pub fn encoded(self) -> [f32; 3] {
        self.rgb.map(|c| {
            if c <= 0.003_130_8 {
                c * 12.92
            } else {
                1.055 * c.powf(1.0 / 2.4) - 0.055
            }
        })
    }
}

pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub mod colors {
    use super::Paint;
    use omnimod_sim::ModuleType;

    /// The paper's type I blue, II orange; any other design green.
    pub fn module(ty: Option<ModuleType>) -> Paint {
        match ty {
            Some(ModuleType::I) => Paint::srgb(70, 130, 200),
            Some(ModuleType::II) => Paint::srgb(225, 140, 45),
            None => Paint::srgb(60, 150, 110),
        }
    }
    pub fn floor() -> Paint {
        Paint::srgb(236, 236, 231)
    }
    pub fn frame() -> Paint {
        Paint::srgb(72, 76, 82)
    }
    pub fn dark() -> Paint {
        Paint::srgb(38, 40, 44)
    }
    pub fn metal() -> Paint {
        Paint::srgb(175, 178, 182)
    }
    pub fn roller() -> Paint {
        Paint::srgb(150, 154, 160)
    }
    /// A conventional wheel's rubber tyre.
    pub fn tyre() -> Paint {
        Paint::srgb(30, 31, 34)
    }
    pub fn hub() -> Paint {
        Paint::srgb(238, 196, 50)
    }
    pub fn over_limit() -> Paint {
        Paint::srgb(220, 50, 50)
    }
    /// A module's type on its deck, outlined in the frame's colour.
    pub fn label() -> Paint {
        Paint::srgb(250, 250, 250).unlit()
    }
    pub fn ink() -> Paint {
        Paint::srgb(70, 72, 78).unlit()
    }
    pub fn velocity() -> Paint {
        Paint::srgb(30, 60, 160)
    }
    pub fn wheel_velocity() -> Paint {
        Paint::srgb(25, 140, 70)
    }
    pub fn icr() -> Paint {
        Paint::srgb(200, 30, 60)
    }
    pub fn free() -> Paint {
        Paint::srgb(140, 60, 190)
    }
    pub fn reference_trail() -> Paint {
        Paint::srgb(40, 42, 48)
    }
    /// The comparison's paths: the paper's analytical model and the physical one, in
    /// the colours of the comparison window's plots.
    pub fn kinematic_path() -> Paint {
        Paint::srgb(60, 150, 90)
    }
    pub fn contact_path() -> Paint {
        Paint::srgb(200, 70, 160)
    }
    /// An exercise's target: the ghost robot and its tolerances.
    pub fn goal() -> Paint {
        Paint::srgb(0, 125, 160)
    }
    /// A socket's axis while a module is steered into it.
    pub fn guide() -> Paint {
        Paint::srgb(60, 70, 200)
    }
    /// A capture zone: green when a dock would be accepted, amber while outside it.
    pub fn capture_inside() -> Paint {
        Paint::srgb(30, 170, 70)
    }
    pub fn capture_outside() -> Paint {
        Paint::srgb(235, 170, 20)
    }
    /// A wall: a mid grey, darker than the pale floor and lighter than the
    /// high-contrast one, so it stands out on both without a theme of its own.
    pub fn wall() -> Paint {
        Paint::srgb(128, 130, 134)
    }
}
