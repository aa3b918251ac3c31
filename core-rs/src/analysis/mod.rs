//! Analysis of a mask: its structure (exact), its scaling function (the cascade) and the
//! smoothness of its limit (certified bounds), with the linear algebra these need.
//!
//! Data flows one way: `budget` <- `linalg` <- `polytope` <- `jsr` <- `difference`, `sobolev` <-
//! `smoothness`; `structure` and `integer_values` only read the mask, `scaling` reads
//! `integer_values`.

mod budget;
mod difference;
mod integer_values;
mod jsr;
mod linalg;
mod polytope;
mod scaling;
mod smoothness;
mod sobolev;
mod structure;

pub use budget::{Deadline, DEFAULT_ANALYSIS_MS};
pub use integer_values::{integer_values, integer_values_within, MAX_INTEGER_VALUES};
pub use jsr::{JsrBounds, Witness};
pub use scaling::{
    divided_differences, scaling_function, scaling_function_with_budget, scaling_grid, value_count, ScalingFunction,
    ScalingGrid, DEFAULT_VALUE_BUDGET,
};
pub use smoothness::{smoothness, smoothness_within, HolderBounds, Smoothness};
pub use sobolev::sobolev_exponent;
pub use structure::{structure, Structure};
