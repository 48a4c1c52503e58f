//! The module's proportions as drawn (mm). The paper gives the coupled pair as
//! 278.5 x 176 x 95 mm; these reproduce it with the model's r = 27.3, w = 66, p = 132:
//! length 132 + 2 x 64 + 15.5 (male) + 3 (female lip), width 2 x (66 + 22), height 95.

/// Half the chassis length, axle to front face.
pub const HALF_LENGTH: f64 = 64.0;
/// Half the chassis width, inside the wheels.
pub const HALF_WIDTH: f64 = 40.0;
pub const BOTTOM: f64 = 40.0;
pub const TOP: f64 = 80.0;
pub const DECK: f64 = 4.0;
/// The latch servo on the deck, up to the paper's 95 mm height.
pub const SERVO: f64 = 11.0;
/// Height of the wheel axle (the wheel radius, 27.3 mm, rounded for the motors).
pub const AXLE_Z: f64 = 27.3;
/// Wheel width including its side plates: 2 x (66 + 22) = 176 mm across.
pub const WHEEL_WIDTH: f64 = 44.0;
pub const MALE_BLOCK: f64 = 8.0;
pub const MALE_CONE: f64 = 7.5;
pub const FEMALE_LIP: f64 = 3.0;
pub const CONNECTOR_Z: f64 = 58.0;
/// The latch arm's pivot, behind the axle.
pub const LATCH_PIVOT_X: f64 = -38.0;
/// How far the latch's pivot sits inside the rear face (the paper's: 64 - 38 mm).
pub const LATCH_PIVOT_INSET: f64 = HALF_LENGTH + LATCH_PIVOT_X;
/// How far a connector's face is inside the point where two modules' connectors meet:
/// the paper's 66 mm half pitch against its 64 mm half length.
pub const CONNECTOR_INSET: f64 = 2.0;
/// Clearance between the chassis and a wheel (the paper's: 66 - 22 - 40 mm).
pub const WHEEL_GAP: f64 = 4.0;
/// A conventional wheel's tyre, across.
pub const TYRE_WIDTH: f64 = 26.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_coupled_pair_has_the_papers_size() {
        let p = 132.0;
        let length = p + 2.0 * HALF_LENGTH + MALE_BLOCK + MALE_CONE + FEMALE_LIP;
        let width = 2.0 * (66.0 + WHEEL_WIDTH / 2.0);
        let height = TOP + DECK + SERVO;
        assert!((length - 278.5).abs() < 1e-9);
        assert!((width - 176.0).abs() < 1e-9);
        assert!((height - 95.0).abs() < 1e-9);
    }
}
