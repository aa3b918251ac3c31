//! Exact stencils: which coarse points make one refined point, with which rational weights.

use super::Topology;
use crate::error::{Error, Result};
use crate::lagrange::lagrange_weights;
use crate::mask::Mask;
use crate::scheme::Scheme;

/// The exact rule that makes one refined point: coarse indices and rational weights.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExactStencil {
    /// Indices into the coarse polygon (already wrapped for closed polygons; may repeat when the
    /// stencil is wider than a short closed polygon).
    pub indices: Vec<usize>,
    /// `p_{i - a k}` in the interior (Tables I and II), one-sided Lagrange weights at open ends.
    pub weights: Vec<num_rational::BigRational>,
}

/// The stencil of the refined point `i` of one level applied to `n` coarse points.
///
/// This is the exact counterpart of what [`Refiner::refine`](crate::Refiner::refine) computes in floating point, for
/// showing "which coarse points made this point, with which weights".
pub fn exact_stencil(scheme: &Scheme, n: usize, i: usize, topology: Topology) -> Result<ExactStencil> {
    let needed = topology.min_points();
    if n < needed {
        return Err(Error::TooFewPoints { got: n, needed, closed: topology == Topology::Closed });
    }
    let a = scheme.arity() as usize;
    let count = match topology {
        Topology::Closed => n.checked_mul(a),
        Topology::Open => (n - 1).checked_mul(a).map(|c| c + 1),
    };
    if !matches!(count, Some(c) if i < c) {
        return Err(Error::OutOfRange { what: "refined point index", detail: format!("{i} with {n} coarse points") });
    }
    let (k, r) = ((i / a) as i64, (i % a) as i64);
    if r == 0 {
        return Ok(ExactStencil {
            indices: vec![k as usize],
            weights: vec![num_rational::BigRational::from_integer(1.into())],
        });
    }
    let nodes: Vec<i64> = scheme.node_offsets().collect();
    let a_i = a as i64;
    // Phase l and centre c with i = a c + l, l in the scheme's phase range.
    let (c, l) = if scheme.phases().contains(&r) { (k, r) } else { (k + 1, r - a_i) };
    match topology {
        Topology::Closed => {
            let weights = lagrange_weights(&nodes, l, a_i);
            let indices = nodes.iter().map(|j| (c + j).rem_euclid(n as i64) as usize).collect();
            Ok(ExactStencil { indices, weights })
        }
        Topology::Open => {
            let width = (scheme.points() as usize).min(n) as i64;
            let lo = (c + nodes[0]).clamp(0, n as i64 - width);
            let window: Vec<i64> = (0..width).collect();
            let weights = lagrange_weights(&window, (c - lo) * a_i + l, a_i);
            Ok(ExactStencil { indices: (lo..lo + width).map(|x| x as usize).collect(), weights })
        }
    }
}

/// The stencil of the refined point `i` of one level of `mask` applied to `n` coarse points:
/// `p_{i - a j}` on the coarse points `j` (wrapped for closed polygons); for open polylines, the
/// point `i` of the kept window with the phantoms' extrapolation folded in (see
/// the `phantom` module of `refine`), so the weights are on the real points only.
pub fn exact_mask_stencil(mask: &Mask, n: usize, i: usize, topology: Topology) -> Result<ExactStencil> {
    let needed = topology.min_points();
    if n < needed {
        return Err(Error::TooFewPoints { got: n, needed, closed: topology == Topology::Closed });
    }
    if topology == Topology::Open {
        let (indices, weights) = super::phantom::open_stencil(mask, n, i)?;
        return Ok(ExactStencil { indices, weights });
    }
    let a = i64::from(mask.arity());
    if !n.checked_mul(a as usize).is_some_and(|count| i < count) {
        return Err(Error::OutOfRange { what: "refined point index", detail: format!("{i} with {n} coarse points") });
    }
    let i = i as i64;
    // j with first <= i - a j <= last.
    let (lo, hi) = (
        (i - mask.last()).div_euclid(a) + i64::from((i - mask.last()).rem_euclid(a) != 0),
        (i - mask.first()).div_euclid(a),
    );
    let (indices, weights) = (lo..=hi)
        .map(|j| (j.rem_euclid(n as i64) as usize, mask.coefficient(i - a * j)))
        .filter(|(_, w)| !num_traits::Zero::is_zero(w))
        .unzip();
    Ok(ExactStencil { indices, weights })
}
