//! Errors of the model itself (scenario files have their own, in `scenario`).

/// Something a caller asked of the model that it cannot be.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("a chain has 1 to {max} modules, got {0}", max = crate::MAX_MODULES)]
    ChainLength(usize),
    #[error("geometry {field} must be between {lo} and {hi} mm, got {value}", lo = crate::Geometry::RANGE.start(), hi = crate::Geometry::RANGE.end())]
    Geometry { field: &'static str, value: f64 },
    #[error("this chain has {expected} wheels, got {got} wheel speeds")]
    WheelCount { expected: usize, got: usize },
    #[error("{what} must be a finite number, got {value}")]
    NotFinite { what: &'static str, value: f64 },
    #[error("the motor limit must be a positive number of rpm, got {0}")]
    MotorLimit(f64),
    #[error("the step dt must be a positive, finite time, got {0} s")]
    Step(f64),
    #[error("a segment lasts a positive, finite time, got {0} s")]
    Duration(f64),
    #[error("the run would take {steps:.0} steps; at most {max:.0}", max = crate::limits::STEPS)]
    TooManySteps { steps: f64 },
}
