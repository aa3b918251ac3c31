//! Schemes the user designs: masks typed as text (decimals from the literature and one shape
//! parameter included), their end treatment on open polylines, a library of masks from the
//! literature, and the smoothness of a parametric mask against its parameter.
//!
//! Data flows one way: `polynomial` <- `expr` <- `snap` <- `parametric` <- {`sweep`, `presets`}. Open polylines
//! of masks (phantom ends) are the refiner's business (`refine/phantom.rs`).

mod expr;
mod parametric;
mod polynomial;
mod presets;
mod snap;
mod sweep;

pub use expr::{
    ExprError, Polynomial, MAX_BITS, MAX_COEFFICIENT_CHARS, MAX_DECIMAL_EXPONENT, MAX_DEGREE, MAX_DIGITS,
    MAX_NAME_CHARS, MAX_NESTING, MAX_POWER,
};
pub use parametric::{parse_value, Evaluated, ParametricMask, MAX_MASK_TEXT};
pub use presets::{
    b_spline, b_spline_coefficients, lian, presets, Citation, Preset, PresetParameter, MAX_B_SPLINE_DEGREE,
};
pub use snap::{Snapped, MAX_SNAP_CONDITIONS, MAX_SNAP_LEN, TOLERANCE as SNAP_TOLERANCE};
pub use sweep::{
    boundaries, boundary_between, smoothness_at, sweep, sweep_values, Boundary, SweepRow, BOUNDARY_TOLERANCE,
    MAX_BISECTION_STEPS, MAX_SWEEP_COUNT, MIN_SWEEP_COUNT,
};
