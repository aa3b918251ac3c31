//! Open polylines for mask schemes: phantom points beyond the ends, extrapolated by a
//! polynomial, and the window of the bi-infinite refinement that is kept.
//!
//! A mask has no end rules of its own. Here the coarse polyline `P_0 .. P_{n-1}` is extended
//! once, before refining, by `E` phantom points at each end:
//!
//! `P_{-j} = sum_{i=0}^{d} L_i(-j) P_i`, `P_{n-1+j} = sum_{i=0}^{d} L_i(-j) P_{n-1-i}` (`j = 1..E`),
//!
//! the polynomial of degree `d` through the `d + 1` nearest points, evaluated at the phantom
//! (`L_i` the Lagrange basis on the nodes `0..=d`). The extended polygon is then refined as a
//! bi-infinite one (only points whose whole stencil exists are made) and, at level `L`, the
//! points whose parameter lies in the coarse polyline's `[0, n - 1]` are kept.
//!
//! * **Parameters.** Level `L` is the mask `q^(L)` of [`crate::Mask::iterated`], with support
//!   `[k_min, k_max] (a^L - 1)/(a - 1)`. Its point `i` sits at parameter `(i - s_L) / a^L`,
//!   `s_L = (k_min + k_max)(a^L - 1) / (2 (a - 1))` the centre of that support (so that for a
//!   symmetric mask each point sits at the centre of its basis function). The kept window is
//!   `ceil(s_L) <= i <= floor(s_L + a^L (n - 1))`: `(n - 1) a^L + 1` points when `s_L` is an
//!   integer (every mask centred at 0, the family's masks included), `(n - 1) a^L` when it is a
//!   half-integer (Chaikin's, for example), whose end points then approach the ends level by level.
//! * **Phantoms needed.** The window's points need coarse points down to
//!   `-(w/2)(1 - a^-L)`, `w = (k_max - k_min)/(a - 1)` the support length of `phi`, so
//!   `E = ceil(w / 2) - 1` phantoms serve every level ([`phantoms`]).
//! * **Polynomials up to the ends.** With `d` the generation degree (sum rules minus one,
//!   [`end_degree`]), samples of a polynomial of degree `<= d` are extended exactly, so the
//!   window is exactly the bi-infinite refinement of those samples: polynomial generation and
//!   reproduction hold up to the ends, as far as the mask has them. The limit curve is the
//!   restriction of `sum_k P_k phi(t - k)` over the extended polygon, so it has the mask's
//!   smoothness up to the ends as well.
//! * For interpolatory masks the kept window starts and ends at the coarse end points, which it
//!   keeps; an interpolatory scheme of the family gives, at level 1, its own one-sided Lagrange
//!   values (the centred stencil then reads only phantoms and the first `N` points, all on the
//!   same polynomial). The family itself keeps its one-sided Lagrange ends.
//!
//! [`Refiner`] makes these points with the kernels of the family, composite passes included: the
//! passes are planned backwards from the window (each block of `a^K` new points reads a fixed
//! window of the level before), the coarse polyline is extended by exactly the phantoms the
//! plan reads, and every pass computes only the blocks the next one needs. The tests compare it
//! with a plain point-by-point reference.

use super::composite::Composite;
use super::kernels::{interior, interior_composite};
use super::{grow, Refiner, Topology, Workspace};
use crate::error::{Error, Result};
use crate::lagrange::{lagrange_weights, lagrange_weights_f64};
use crate::mask::Mask;
use crate::symbol::sum_rule_order;
use num_rational::BigRational;
use num_traits::Zero;
use std::collections::BTreeMap;

/// Highest extrapolation degree used at the ends (the family's highest is `N - 1 = 11`).
pub const MAX_END_DEGREE: usize = 11;

/// The degree `d` of the extrapolating polynomial for `mask` on `n` points: the generation
/// degree (sum rules minus one), at most `n - 1` and at most [`MAX_END_DEGREE`].
pub fn end_degree(mask: &Mask, n: usize) -> usize {
    let generation = (sum_rule_order(mask) as usize).saturating_sub(1);
    generation.min(n.saturating_sub(1)).min(MAX_END_DEGREE)
}

/// Exact weights of the phantom at distance `j >= 1` beyond an end, on the `degree + 1` points
/// nearest that end (nearest first): `L_i(-j)` on the nodes `0..=degree`.
pub fn phantom_weights(degree: usize, j: usize) -> Vec<BigRational> {
    let nodes: Vec<i64> = (0..=degree as i64).collect();
    lagrange_weights(&nodes, -(j as i64), 1)
}

/// The kept window of level `levels` on `n` coarse points: `(first index, count)` in the
/// indexing where coarse point `k` has index `k` (module documentation). `None` when it does
/// not fit in 128 bits.
pub fn window(mask: &Mask, n: usize, levels: u32) -> Option<(i128, u128)> {
    let a = i128::from(mask.arity());
    let scale = a.checked_pow(levels)?;
    // 2 s_L = (k_min + k_max)(a^L - 1)/(a - 1), an integer.
    let twice_centre = i128::from(mask.first() + mask.last()).checked_mul((scale - 1) / (a - 1))?;
    let start = ceil_div(twice_centre, 2);
    let end = floor_div(twice_centre.checked_add(scale.checked_mul(2 * (n as i128 - 1))?)?, 2);
    Some((start, u128::try_from(end - start + 1).ok()?))
}

/// The passes of an open refinement with a mask, planned backwards from the kept window.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Plan {
    /// Per pass: new points per coarse point, and the first and last coarse offsets a block reads.
    passes: Vec<(i128, i128, i128)>,
    /// Per pass: the first and last block (coarse index of the level before) to compute.
    blocks: Vec<(i128, i128)>,
    /// The coarse indices read by the first pass (below 0 and above `n - 1`: phantoms).
    coarse: (i128, i128),
    /// The kept window of the last level: first index and count.
    window: (i128, u128),
    /// Levels of the composite rule that makes the last pass, if one does.
    composite: Option<u32>,
}

impl Plan {
    /// Phantoms read beyond each end.
    pub(super) fn phantoms(&self, n: usize) -> (usize, usize) {
        let left = (-self.coarse.0).max(0) as usize;
        let right = (self.coarse.1 - (n as i128 - 1)).max(0) as usize;
        (left, right)
    }
}

impl Refiner {
    /// The composite rule used for the last levels of an open mask refinement, if any: the
    /// ends need no rules of their own, so any rule that fits the level count will do.
    fn open_mask_composite(&self, levels: u32) -> Option<&Composite> {
        self.composite_for(0, levels, Topology::Closed)
    }

    /// The plan of `levels` levels of an open polyline of `n` points (module documentation).
    pub(super) fn open_mask_plan(&self, n: usize, levels: u32) -> Option<Plan> {
        let a = self.stencils.arity as i128;
        let composite = self.open_mask_composite(levels);
        let singles = levels - composite.map_or(0, |c| c.levels);
        // A block's window is widened to take in its own coarse point: the kernels index a block
        // and its window from the same start, so a window wholly right of it (a mask whose taps
        // all lie left of their point, as `arity 6, first = -1, [6]`) would start after the
        // block and its offset wrap below zero. The extra point read is a phantom at most.
        let reach = |lo: i64, hi: i64| (i128::from(lo).min(0), i128::from(hi).max(0));
        let (lo, hi) = reach(self.stencils.min_offset(), self.stencils.max_offset());
        let mut passes = vec![(a, lo, hi); singles as usize];
        if let Some(c) = composite {
            let (lo, hi) = reach(c.lo, c.lo + c.width as i64 - 1);
            passes.push((c.rows() as i128, lo, hi));
        }
        let window = window(&self.mask, n, levels)?;
        let mut need = (window.0, window.0.checked_add(i128::try_from(window.1).ok()?)? - 1);
        let mut blocks = vec![(0, 0); passes.len()];
        for (p, &(rows, lo, hi)) in passes.iter().enumerate().rev() {
            blocks[p] = (floor_div(need.0, rows), floor_div(need.1, rows));
            need = (blocks[p].0 + lo, blocks[p].1 + hi);
        }
        Some(Plan { passes, blocks, coarse: need, window, composite: composite.map(|c| c.levels) })
    }

    /// Largest factor by which the phantoms of `plan` can exceed the largest coordinate.
    pub(super) fn phantom_growth(&self, plan: &Plan, n: usize) -> f64 {
        let (left, right) = plan.phantoms(n);
        let degree = end_degree(&self.mask, n);
        let mut w = vec![0.0; degree + 1];
        (1..=left.max(right))
            .map(|j| {
                lagrange_weights_f64(degree + 1, -(j as i64), 1, &mut w);
                w.iter().map(|x| x.abs()).sum::<f64>()
            })
            .fold(1.0, f64::max)
    }

    /// Refines the open polyline `coords` (`n` points) with the plan; the window lands in
    /// `ws.buffers[0]` from point `ws.start / D` on. Returns the number of values.
    pub(super) fn run_open_mask<const D: usize>(
        &self,
        coords: &[f64],
        n: usize,
        plan: &Plan,
        ws: &mut Workspace,
    ) -> Result<usize> {
        let Workspace { buffers, ends, start } = ws;
        let count = plan.window.1 as usize;
        if plan.passes.is_empty() {
            grow(&mut buffers[0], count * D)?;
            buffers[0][..count * D].copy_from_slice(coords);
            *start = 0;
            return Ok(count * D);
        }
        extend_into::<D>(coords, n, end_degree(&self.mask, n), plan.coarse, &mut ends[0])?;
        let composite = plan.composite.and_then(|k| self.composites().iter().find(|c| c.levels == k));
        let passes = plan.passes.len();
        // Both buffers at the sizes the passes will write, first (see `levels`).
        let mut need = [0usize; 2];
        let mut lo = plan.coarse.0;
        for (p, (&(rows, _, _), &(_, last))) in plan.passes.iter().zip(&plan.blocks).enumerate() {
            let slot = &mut need[(passes - 1 - p) % 2];
            *slot = (*slot).max((last - lo + 1) as usize * rows as usize * D);
            lo *= rows;
        }
        grow(&mut buffers[0], need[0])?;
        grow(&mut buffers[1], need[1])?;
        let mut src_lo = plan.coarse.0;
        let mut src_len = (plan.coarse.1 - plan.coarse.0 + 1) as usize;
        for (p, (&(rows, _, _), &(first, last))) in plan.passes.iter().zip(&plan.blocks).enumerate() {
            let (head, tail) = buffers.split_at_mut(1);
            let (dst, other) =
                if (passes - 1 - p) % 2 == 0 { (&mut head[0], &tail[0]) } else { (&mut tail[0], &head[0]) };
            let src: &[f64] = if p == 0 { &ends[0][..src_len * D] } else { &other[..src_len * D] };
            let ks = (first - src_lo) as usize..(last - src_lo + 1) as usize;
            let len = ks.end * rows as usize;
            match composite.filter(|_| p + 1 == passes) {
                Some(c) => interior_composite::<D>(c, src, &mut dst[..len * D], ks),
                None => interior::<D>(&self.stencils, src, &mut dst[..len * D], ks),
            }
            src_lo *= rows;
            src_len = len;
        }
        *start = (plan.window.0 - src_lo) as usize * D;
        Ok(count * D)
    }
}

/// The coarse indices `range` of the polyline extended by phantoms (module documentation),
/// into `out`; the extrapolation weights are the `f64` Lagrange weights (exact integer factors).
fn extend_into<const D: usize>(
    coords: &[f64],
    n: usize,
    degree: usize,
    range: (i128, i128),
    out: &mut Vec<f64>,
) -> Result<()> {
    let len = (range.1 - range.0 + 1) as usize;
    grow(out, len * D)?;
    let mut w = vec![0.0; degree + 1];
    for (slot, k) in out.chunks_exact_mut(D).zip(range.0..=range.1) {
        let (j, nearest): (i128, &dyn Fn(usize) -> usize) = if k < 0 {
            (-k, &|i| i)
        } else if k >= n as i128 {
            (k - (n as i128 - 1), &|i| n - 1 - i)
        } else {
            slot.copy_from_slice(&coords[k as usize * D..(k as usize + 1) * D]);
            continue;
        };
        lagrange_weights_f64(degree + 1, -(j as i64), 1, &mut w);
        slot.fill(0.0);
        for (i, wi) in w.iter().enumerate() {
            for (s, x) in slot.iter_mut().zip(&coords[nearest(i) * D..(nearest(i) + 1) * D]) {
                *s += wi * x;
            }
        }
    }
    Ok(())
}

/// `floor(x / y)` for `y > 0`.
fn floor_div(x: i128, y: i128) -> i128 {
    x.div_euclid(y)
}

/// `ceil(x / y)` for `y > 0`.
fn ceil_div(x: i128, y: i128) -> i128 {
    -(-x).div_euclid(y)
}

fn too_many() -> Error {
    Error::OverBudget { requested: None, budget: crate::refine::DEFAULT_BUDGET }
}

/// Exact weights of the level-1 point `i` of the window on the `n` coarse points (the mask's
/// taps composed with the phantoms' extrapolation): the end stencils, and in the interior the
/// mask itself. Indices are 0-based into the coarse polyline, increasing; weights on the same
/// index are added up. Only the indices the taps reach are held (a few, whatever `n` is: an
/// open polyline of `10^8` points has the stencil of one of `10`).
pub fn open_stencil(mask: &Mask, n: usize, i: usize) -> Result<(Vec<usize>, Vec<BigRational>)> {
    if n < 2 {
        return Err(Error::TooFewPoints { got: n, needed: 2, closed: false });
    }
    let (start, count) = window(mask, n, 1).ok_or_else(too_many)?;
    super::exact::in_range(i, n, count)?;
    let absolute = start + i as i128;
    let (a, k_min, k_max) = (i128::from(mask.arity()), i128::from(mask.first()), i128::from(mask.last()));
    let degree = end_degree(mask, n);
    let mut weights: BTreeMap<usize, BigRational> = BTreeMap::new();
    let mut add = |k: usize, w: BigRational| *weights.entry(k).or_default() += w;
    for j in ceil_div(absolute - k_max, a)..=floor_div(absolute - k_min, a) {
        let p = mask.coefficient((absolute - a * j) as i64);
        if j < 0 {
            for (k, w) in phantom_weights(degree, (-j) as usize).into_iter().enumerate() {
                add(k, &p * w);
            }
        } else if j >= n as i128 {
            for (k, w) in phantom_weights(degree, (j - n as i128 + 1) as usize).into_iter().enumerate() {
                add(n - 1 - k, &p * w);
            }
        } else {
            add(j as usize, p);
        }
    }
    Ok(weights.into_iter().filter(|(_, w)| !w.is_zero()).unzip())
}

#[cfg(test)]
mod tests;
