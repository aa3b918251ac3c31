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
/// showing "which coarse points made this point, with which weights". Its work does not depend
/// on `n`: the counts and indices are in 128 bits, so any `n` and `i` get a stencil or an error.
pub fn exact_stencil(scheme: &Scheme, n: usize, i: usize, topology: Topology) -> Result<ExactStencil> {
    too_few(n, topology)?;
    let a = i128::from(scheme.arity());
    let count = match topology {
        Topology::Closed => n as u128 * a as u128,
        Topology::Open => (n as u128 - 1) * a as u128 + 1,
    };
    in_range(i, n, count)?;
    let (k, r) = (i as i128 / a, i as i128 % a);
    if r == 0 {
        return Ok(ExactStencil {
            indices: vec![k as usize],
            weights: vec![num_rational::BigRational::from_integer(1.into())],
        });
    }
    let nodes: Vec<i64> = scheme.node_offsets().collect();
    // Phase l and centre c with i = a c + l, l in the scheme's phase range.
    let (c, l) = if scheme.phases().contains(&(r as i64)) { (k, r) } else { (k + 1, r - a) };
    match topology {
        Topology::Closed => {
            let weights = lagrange_weights(&nodes, l as i64, a as i64);
            let indices = nodes.iter().map(|&j| (c + i128::from(j)).rem_euclid(n as i128) as usize).collect();
            Ok(ExactStencil { indices, weights })
        }
        Topology::Open => {
            let width = (scheme.points() as usize).min(n) as i128;
            let lo = (c + i128::from(nodes[0])).clamp(0, n as i128 - width);
            let window: Vec<i64> = (0..width as i64).collect();
            // c - lo is within the window's width of 0, whatever n is.
            let weights = lagrange_weights(&window, ((c - lo) * a + l) as i64, a as i64);
            Ok(ExactStencil { indices: (lo..lo + width).map(|x| x as usize).collect(), weights })
        }
    }
}

/// The stencil of the refined point `i` of one level of `mask` applied to `n` coarse points:
/// `p_{i - a j}` on the coarse points `j` (wrapped for closed polygons); for open polylines, the
/// point `i` of the kept window with the phantoms' extrapolation folded in (see
/// the `phantom` module of `refine`), so the weights are on the real points only. As for
/// [`exact_stencil`], the work does not depend on `n`.
pub fn exact_mask_stencil(mask: &Mask, n: usize, i: usize, topology: Topology) -> Result<ExactStencil> {
    too_few(n, topology)?;
    if topology == Topology::Open {
        let (indices, weights) = super::phantom::open_stencil(mask, n, i)?;
        return Ok(ExactStencil { indices, weights });
    }
    let a = i128::from(mask.arity());
    in_range(i, n, n as u128 * a as u128)?;
    let i = i as i128;
    let (first, last) = (i128::from(mask.first()), i128::from(mask.last()));
    // j with first <= i - a j <= last.
    let (lo, hi) = ((i - last).div_euclid(a) + i128::from((i - last).rem_euclid(a) != 0), (i - first).div_euclid(a));
    let (indices, weights) = (lo..=hi)
        .map(|j| (j.rem_euclid(n as i128) as usize, mask.coefficient((i - a * j) as i64)))
        .filter(|(_, w)| !num_traits::Zero::is_zero(w))
        .unzip();
    Ok(ExactStencil { indices, weights })
}

/// Refuses fewer coarse points than `topology` needs.
fn too_few(n: usize, topology: Topology) -> Result<()> {
    let needed = topology.min_points();
    if n < needed {
        return Err(Error::TooFewPoints { got: n, needed, closed: topology == Topology::Closed });
    }
    Ok(())
}

/// Refuses a refined point index `i` at or past `count`, the points one level makes from `n`.
pub(super) fn in_range(i: usize, n: usize, count: u128) -> Result<()> {
    if (i as u128) < count {
        return Ok(());
    }
    let made = match count {
        0 => "no points".to_string(),
        c => format!("{c} points, 0 to {}", c - 1),
    };
    Err(Error::OutOfRange {
        what: "refined point index",
        detail: format!("{i} with {n} coarse points: one level makes {made}"),
    })
}
