//! Errors of the model itself (scenario files have their own, in `scenario`).

/// Something a caller asked of the model that it cannot be.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A chain's module count outside 1 to `MAX_MODULES`.
    #[error("a chain has 1 to {max} modules, got {0}", max = crate::MAX_MODULES)]
    ChainLength(usize),
    /// A length of the geometry outside `Geometry::RANGE`.
    #[error("geometry {field} must be between {lo} and {hi} mm, got {}", crate::text::quoted_number(*.value), lo = crate::Geometry::RANGE.start(), hi = crate::Geometry::RANGE.end())]
    Geometry {
        /// Which length (`r`, `w` or `p`).
        field: &'static str,
        /// The length given (mm).
        value: f64,
    },
    /// Wheel speeds that do not match the chain's wheels.
    #[error("this chain has {expected} wheels, got {got} wheel speeds")]
    WheelCount {
        /// The chain's wheel count.
        expected: usize,
        /// The number of speeds given.
        got: usize,
    },
    /// A quantity that must be finite is not.
    #[error("{what} must be a finite number, got {}", crate::text::quoted_number(*.value))]
    NotFinite {
        /// What it is.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A motor limit that is zero, negative, not finite or absurd (rpm).
    #[error("the motor limit must be a positive number of rpm, got {0}")]
    MotorLimit(f64),
    /// A step that is not positive and finite (s).
    #[error("the step dt must be a positive, finite time, got {0} s")]
    Step(f64),
    /// A segment duration that is not positive and finite (s).
    #[error("a segment lasts a positive, finite time, got {0} s")]
    Duration(f64),
    /// A module design that cannot be built (the message names the field).
    #[error("{0}")]
    Design(String),
    /// A run that would take more than `limits::STEPS` steps.
    #[error("the run would take {steps:.0} steps; at most {max:.0}", max = crate::limits::STEPS)]
    TooManySteps {
        /// The steps it would take.
        steps: f64,
    },
}
