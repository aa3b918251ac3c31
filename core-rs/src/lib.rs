//! # asub: exact a-ary interpolatory subdivision
//!
//! The a-ary 3-point and 5-point interpolatory schemes of J.-A. Lian, *On a-ary subdivision for
//! curve design II* (2008), and the whole Lagrange family around them (the 4- and 6-point schemes
//! of Part I, Dyn-Levin-Gregory, Weissman), computed exactly:
//!
//! * [`Scheme`]: which `(points N, arity a)` exist;
//! * [`Mask`]: the two-scale coefficients `p_k` as exact rationals, support, symmetry;
//! * [`Symbol`]: the factorisation `aP(z) = z^s ((1/a)(1-z^a)/(1-z))^N S(z)` (Theorems 1, 2);
//! * [`Refiner`]: refinement of closed and open polygons in 1 to 4 dimensions;
//! * [`scaling_function`]: the scaling function `aphi` by the cascade (Figs. 1 and 2);
//! * [`structure`]: interpolation, sum rules, generation and reproduction degrees, symmetry;
//! * [`smoothness`]: certified Hölder bounds (joint spectral radius of the difference scheme),
//!   the L2-Sobolev exponent and the `C^k` class, for any arity;
//! * [`AnalysisReport`]: all of the analysis as one JSON object (the CLI's and the wasm face's);
//! * [`reduce`]: a refined polyline reduced to what a screen shows (half a pixel), for drawing.
//!
//! ```
//! use asub::{Mask, Refiner, Scheme, Topology};
//! let scheme = Scheme::new(3, 3)?; // the ternary 3-point scheme (22)
//! let mask = Mask::from_scheme(&scheme);
//! assert_eq!(mask.coefficient(1).to_string(), "8/9");
//! let square = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
//! let curve = Refiner::new(&scheme).refine(&square, 2, 4, Topology::Closed)?;
//! assert_eq!(curve.len(), 2 * 4 * 81);
//! # Ok::<(), asub::Error>(())
//! ```
//!
//! No entry point panics on user input: each returns [`Result`] with a typed [`Error`].

// Lower modules never import higher ones: error <- rational <- linear <- lagrange <- scheme <- mask <- symbol
// <- {refine, analysis} <- user <- report <- wasm; error <- screen <- reduce (drawing, apart from the
// maths).
mod analysis;
mod error;
mod lagrange;
mod linear;
mod mask;
mod rational;
mod reduce;
mod refine;
mod report;
mod scheme;
mod screen;
mod symbol;
mod user;

#[cfg(target_arch = "wasm32")]
mod wasm;

pub use analysis::{
    divided_differences, integer_values, integer_values_within, scaling_function, scaling_function_with_budget,
    scaling_grid, smoothness, smoothness_within, sobolev_exponent, structure, value_count, Deadline, HolderBounds,
    JsrBounds, ScalingFunction, ScalingGrid, Smoothness, Structure, Witness, DEFAULT_ANALYSIS_MS, DEFAULT_VALUE_BUDGET,
    MAX_INTEGER_VALUES,
};
pub use error::{Error, Result};
pub use mask::{Mask, MaskSteps, MAX_ITERATED_BITS, MAX_MASK_LEN};
pub use reduce::{nearest, reduce, Reduced, Screen};
pub use refine::{
    exact_mask_stencil, exact_stencil, ExactStencil, Refiner, Row, Stencils, Topology, Workspace, DEFAULT_BUDGET,
    DEFAULT_MEMORY_LIMIT, MAX_DIM,
};
pub use report::{
    AnalysisReport, BoundaryReport, HolderReport, IntegerValuesReport, JsrReport, MaskCheckReport, MaskReport,
    MethodReport, ParameterReport, PresetReport, SnappedReport, SweepReport, SweepRowReport, SymbolReport,
    MAX_REPORTED_INTEGER_VALUES,
};
pub use scheme::{Scheme, MAX_ARITY};
pub use screen::{Affine, Camera, Neighbourhood, ScreenMap, ScreenPoint};
/// The order of the sum rules of a mask, the largest `k` with `B(z)^k | P(z)`: re-exported for
/// callers that need only this number (it is also [`Structure::sum_rules`]).
pub use symbol::sum_rule_order;
pub use symbol::Symbol;
pub use user::{
    b_spline, b_spline_coefficients, boundaries, boundary_between, lian, parse_value, presets, smoothness_at, sweep,
    sweep_values, Boundary, Citation, Evaluated, ExprError, ParametricMask, Polynomial, Preset, PresetParameter,
    Snapped, SweepRow, BOUNDARY_TOLERANCE, MAX_BISECTION_STEPS, MAX_BITS, MAX_B_SPLINE_DEGREE, MAX_COEFFICIENT_CHARS,
    MAX_DECIMAL_EXPONENT, MAX_DEGREE, MAX_DIGITS, MAX_MASK_TEXT, MAX_NAME_CHARS, MAX_NESTING, MAX_POWER,
    MAX_SNAP_CONDITIONS, MAX_SNAP_LEN, MAX_SWEEP_COUNT, MIN_SWEEP_COUNT, SNAP_TOLERANCE,
};
