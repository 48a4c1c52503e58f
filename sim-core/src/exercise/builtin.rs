//! The built-in exercises, embedded from `sim-core/exercises/` in teaching order.

use super::Exercise;

/// (id, file text) of every built-in exercise, level by level.
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "lone-drive",
        include_str!("../../exercises/lone-drive.json"),
    ),
    ("lone-rank", include_str!("../../exercises/lone-rank.json")),
    (
        "free-point",
        include_str!("../../exercises/free-point.json"),
    ),
    (
        "parallel-park",
        include_str!("../../exercises/parallel-park.json"),
    ),
    (
        "lone-underactuated",
        include_str!("../../exercises/lone-underactuated.json"),
    ),
    (
        "lone-constraint",
        include_str!("../../exercises/lone-constraint.json"),
    ),
    (
        "lone-mobility",
        include_str!("../../exercises/lone-mobility.json"),
    ),
    ("no-strafe", include_str!("../../exercises/no-strafe.json")),
    (
        "tight-slot",
        include_str!("../../exercises/tight-slot.json"),
    ),
    (
        "couple-and-strafe",
        include_str!("../../exercises/couple-and-strafe.json"),
    ),
    (
        "spin-wheels",
        include_str!("../../exercises/spin-wheels.json"),
    ),
    (
        "fighting-wheels",
        include_str!("../../exercises/fighting-wheels.json"),
    ),
    (
        "order-matters",
        include_str!("../../exercises/order-matters.json"),
    ),
    (
        "omni-holonomic",
        include_str!("../../exercises/omni-holonomic.json"),
    ),
    (
        "differential-mobility",
        include_str!("../../exercises/differential-mobility.json"),
    ),
    ("place-icr", include_str!("../../exercises/place-icr.json")),
    (
        "icr-of-wheels",
        include_str!("../../exercises/icr-of-wheels.json"),
    ),
    ("top-speed", include_str!("../../exercises/top-speed.json")),
    (
        "motor-limit",
        include_str!("../../exercises/motor-limit.json"),
    ),
    (
        "dock-alignment",
        include_str!("../../exercises/dock-alignment.json"),
    ),
    (
        "fastest-way",
        include_str!("../../exercises/fastest-way.json"),
    ),
    (
        "slippery-floor",
        include_str!("../../exercises/slippery-floor.json"),
    ),
    (
        "encoder-odometry",
        include_str!("../../exercises/encoder-odometry.json"),
    ),
    ("backlash", include_str!("../../exercises/backlash.json")),
    ("paper-gap", include_str!("../../exercises/paper-gap.json")),
    (
        "singular-pitch",
        include_str!("../../exercises/singular-pitch.json"),
    ),
    (
        "singular-why",
        include_str!("../../exercises/singular-why.json"),
    ),
    (
        "singular-roller",
        include_str!("../../exercises/singular-roller.json"),
    ),
];

/// Every built-in exercise. A file that does not parse is left out; a test makes sure none is.
#[must_use]
pub fn builtins() -> Vec<Exercise> {
    BUILTIN
        .iter()
        .filter_map(|(_, text)| Exercise::from_json(text).ok())
        .collect()
}

/// The built-in exercise `id`.
#[must_use]
pub fn builtin(id: &str) -> Option<Exercise> {
    BUILTIN
        .iter()
        .find(|(i, _)| *i == id)
        .and_then(|(_, text)| Exercise::from_json(text).ok())
}
