//! Refinement of polygons: closed (periodic) and open, points of dimension 1 to 4.
//!
//! One level maps `n` coarse points to `a n` (closed) or `a (n - 1) + 1` (open) points with
//! `lambda^{(n+1)}_i = sum_k p_{i - a k} lambda^{(n)}_k` (the paper's (3), (4)). The rule is split
//! by residue `r = i mod a` into `a` rows of weights ([`Stencils`]); each row is applied to a
//! contiguous window of coarse points, so the inner loop has no modulo except near the wrap.
//!
//! Open polylines use, near their ends, the one-sided Lagrange stencil of the same degree on the
//! `N` nearest coarse points (fewer when the polyline is shorter), so that polynomials of degree
//! `N - 1` are reproduced up to the ends. Old points are copied, so interpolation is bit-exact.
//!
//! The last `K` levels of a request (`a^K <= 256`) are one pass of the iterated mask
//! ([`Mask::iterated`], exact rationals rounded once) unless
//! [`Refiner::with_composite_levels`] turns that off: every output is then written once, and the
//! intermediate levels never reach memory. At the ends of open polylines, where the one-sided
//! rules act, those levels are still made one at a time.
//!
//! Every request is checked before any allocation: dimension, buffer shape, point count,
//! finiteness, and the output size against a point budget.

use crate::error::{Error, Result};
use crate::lagrange::lagrange_weights_f64;
use crate::mask::Mask;
use crate::scheme::Scheme;
use std::sync::OnceLock;
use wide::f64x2;

/// Largest point dimension accepted.
pub const MAX_DIM: usize = 4;
/// Default limit on the number of output points of one request.
pub const DEFAULT_BUDGET: u64 = 10_000_000;

/// Closed (periodic) polygon or open polyline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Topology {
    /// Periodic: point `n` is point `0`. Needs at least 3 points.
    Closed,
    /// Ends are kept; needs at least 2 points.
    Open,
}

impl Topology {
    /// Fewest points the topology accepts.
    pub fn min_points(self) -> usize {
        match self {
            Topology::Closed => 3,
            Topology::Open => 2,
        }
    }
}

/// One row of the refinement matrix: new point `a k + r` is
/// `sum_t weights[t] * coarse[k + offset + t]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Offset of the first coarse point used, relative to `k`.
    pub offset: i64,
    /// Weights `p_{r - a (offset + t)}`, nonzero at both ends.
    pub weights: Vec<f64>,
}

impl Row {
    fn is_identity(&self) -> bool {
        self.offset == 0 && self.weights == [1.0]
    }
}

/// The mask split by residue: row `r` makes the new points `a k + r`, `r = 0 .. a - 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct Stencils {
    arity: usize,
    rows: Vec<Row>,
}

impl Stencils {
    /// Rows of `mask`: row `r` takes `p_{r - a j}` for the coarse offsets `j` where it is nonzero.
    pub fn from_mask(mask: &Mask) -> Stencils {
        let a = i64::from(mask.arity());
        let p = mask.coefficients_f64();
        let rows = (0..a)
            .map(|r| {
                // j with first <= r - a j <= last.
                let j_lo = (r - mask.last()).div_euclid(a) + i64::from((r - mask.last()).rem_euclid(a) != 0);
                let j_hi = (r - mask.first()).div_euclid(a);
                let mut offset = j_lo;
                let mut weights: Vec<f64> = (j_lo..=j_hi).map(|j| p[(r - a * j - mask.first()) as usize]).collect();
                while weights.last() == Some(&0.0) {
                    weights.pop();
                }
                while weights.first() == Some(&0.0) {
                    weights.remove(0);
                    offset += 1;
                }
                if weights.is_empty() {
                    // A residue with no taps makes zeros; offset 0 keeps its (empty) window in range.
                    offset = 0;
                }
                Row { offset, weights }
            })
            .collect();
        Stencils { arity: a as usize, rows }
    }

    /// The arity `a`.
    pub fn arity(&self) -> usize {
        self.arity
    }

    /// The `a` rows, by residue.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// Smallest coarse offset any row uses.
    fn min_offset(&self) -> i64 {
        self.rows.iter().filter(|r| !r.weights.is_empty()).map(|r| r.offset).min().unwrap_or(0)
    }

    /// Largest coarse offset any row uses.
    fn max_offset(&self) -> i64 {
        self.rows
            .iter()
            .filter(|r| !r.weights.is_empty())
            .map(|r| r.offset + r.weights.len() as i64 - 1)
            .max()
            .unwrap_or(0)
    }
}

/// Refines polygons with one scheme (or one mask, closed only); reusable across calls.
#[derive(Clone, Debug)]
pub struct Refiner {
    stencils: Stencils,
    /// `N` for schemes of the family (enables open refinement with Lagrange ends).
    points: Option<usize>,
    budget: u64,
    /// Largest `sum_j |w_j|` over the interior rows: how much one level can grow a coordinate.
    interior_growth: f64,
    /// The same over the one-sided end stencils of open polylines with `N` points.
    end_growth: f64,
    /// The mask, kept to build the composite rules when a request first needs them.
    mask: Mask,
    /// Rules for `2, 3, ...` levels in one pass, while `a^K` stays small (see [`Composite`]);
    /// built on first use, since they cost up to ~10 ms for wide masks of large arity.
    composites: OnceLock<Vec<Composite>>,
    /// Whether [`Refiner::refine`] may use them.
    use_composites: bool,
}

impl Refiner {
    /// A refiner for a scheme of the family; both topologies are available.
    pub fn new(scheme: &Scheme) -> Refiner {
        let mask = Mask::from_scheme(scheme);
        let stencils = Stencils::from_mask(&mask);
        let points = scheme.points() as usize;
        Refiner {
            interior_growth: row_growth(&stencils),
            end_growth: end_growth(points, stencils.arity),
            mask,
            composites: OnceLock::new(),
            use_composites: true,
            stencils,
            points: Some(points),
            budget: DEFAULT_BUDGET,
        }
    }

    /// A refiner for an arbitrary mask; only closed polygons (open ends need a Lagrange degree).
    pub fn from_mask(mask: &Mask) -> Refiner {
        let stencils = Stencils::from_mask(mask);
        Refiner {
            interior_growth: row_growth(&stencils),
            end_growth: 0.0,
            mask: mask.clone(),
            composites: OnceLock::new(),
            use_composites: true,
            stencils,
            points: None,
            budget: DEFAULT_BUDGET,
        }
    }

    /// With `false`, every level is its own pass of (3), as in the paper; with `true` (the
    /// default) the last `K` levels of a request are one pass of the iterated rule
    /// ([`Mask::iterated`]) when `a^K <= 256`.
    ///
    /// Both compute the same points; they round differently. The iterated weights are exact
    /// rationals rounded once, so its points are as accurate or more, and the original points
    /// are copied bit for bit either way. Level by level, moreover, the points of level `L - 1`
    /// reappear bit for bit in level `L`; in one pass they agree to rounding.
    pub fn with_composite_levels(mut self, enabled: bool) -> Refiner {
        self.use_composites = enabled;
        self
    }

    /// Sets the limit on output points per request (default [`DEFAULT_BUDGET`]).
    pub fn with_budget(mut self, budget: u64) -> Refiner {
        self.budget = budget;
        self
    }

    /// The limit on output points per request.
    pub fn budget(&self) -> u64 {
        self.budget
    }

    /// The stencils used in the interior.
    pub fn stencils(&self) -> &Stencils {
        &self.stencils
    }

    /// Points after `levels` levels from `n` points: `n a^L` closed, `(n - 1) a^L + 1` open.
    ///
    /// `None` when the count does not fit in 128 bits.
    pub fn output_count(&self, n: usize, levels: u32, topology: Topology) -> Option<u128> {
        let a = self.stencils.arity as u128;
        let scale = a.checked_pow(levels)?;
        match topology {
            Topology::Closed => (n as u128).checked_mul(scale),
            Topology::Open => (n.saturating_sub(1) as u128).checked_mul(scale)?.checked_add(1),
        }
    }

    /// Checks a request and returns `(n, output point count)` without allocating.
    pub fn check(&self, coords: &[f64], dim: usize, levels: u32, topology: Topology) -> Result<(usize, usize)> {
        if !(1..=MAX_DIM).contains(&dim) {
            return Err(Error::UnsupportedDimension { dim });
        }
        if coords.len() % dim != 0 {
            return Err(Error::RaggedBuffer { len: coords.len(), dim });
        }
        let n = coords.len() / dim;
        let needed = topology.min_points();
        if n < needed {
            return Err(Error::TooFewPoints { got: n, needed, closed: topology == Topology::Closed });
        }
        if topology == Topology::Open && self.points.is_none() {
            return Err(Error::InvalidMask {
                reason: "open refinement needs a scheme of the family (its Lagrange degree sets the end stencils)"
                    .into(),
            });
        }
        let count = self.output_count(n, levels, topology);
        let within = count.filter(|&c| c <= u128::from(self.budget) && (c as usize).checked_mul(dim).is_some());
        let Some(count) = within else {
            return Err(Error::OverBudget { requested: count, budget: self.budget });
        };
        if let Some(i) = coords.iter().position(|c| !c.is_finite()) {
            return Err(Error::NonFinite { point: i / dim, coordinate: i % dim });
        }
        self.check_magnitude(coords, n, levels, topology)?;
        Ok((n, count as usize))
    }

    /// Refuses coordinates so large that `levels` levels could overflow to infinity.
    ///
    /// Each level maps `max |x|` to at most `g max |x|` with `g` the largest absolute row sum
    /// (the scheme's Lebesgue constant), so `max |x| g^L` below `f64::MAX / 4` guarantees finite
    /// output. For the paper's schemes `g` is near 1 and only coordinates near 1e300 are refused.
    fn check_magnitude(&self, coords: &[f64], n: usize, levels: u32, topology: Topology) -> Result<()> {
        let largest = coords.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        if largest == 0.0 || levels == 0 {
            return Ok(());
        }
        let growth = match (topology, self.points) {
            (Topology::Open, Some(points)) if n < points => {
                self.interior_growth.max(end_growth(n, self.stencils.arity))
            }
            (Topology::Open, _) => self.interior_growth.max(self.end_growth),
            (Topology::Closed, _) => self.interior_growth,
        };
        let log_bound = largest.ln() + f64::from(levels) * growth.max(1.0).ln();
        if log_bound < (f64::MAX / 4.0).ln() {
            Ok(())
        } else {
            Err(Error::OutOfRange {
                what: "coordinates",
                detail: format!(
                    "|x| up to {largest:e} could overflow after {levels} levels (each level can grow them by {growth:.3}); scale the points down"
                ),
            })
        }
    }

    /// Refines `levels` times; `coords` holds `n` points of `dim` coordinates, point-major.
    pub fn refine(&self, coords: &[f64], dim: usize, levels: u32, topology: Topology) -> Result<Vec<f64>> {
        let mut out = Vec::new();
        self.refine_into(coords, dim, levels, topology, &mut out)?;
        Ok(out)
    }

    /// [`Refiner::refine`] for closed polygons.
    pub fn refine_closed(&self, coords: &[f64], dim: usize, levels: u32) -> Result<Vec<f64>> {
        self.refine(coords, dim, levels, Topology::Closed)
    }

    /// [`Refiner::refine`] for open polylines.
    pub fn refine_open(&self, coords: &[f64], dim: usize, levels: u32) -> Result<Vec<f64>> {
        self.refine(coords, dim, levels, Topology::Open)
    }

    /// Like [`Refiner::refine`], writing into `out` (resized; its allocation is reused).
    pub fn refine_into(
        &self,
        coords: &[f64],
        dim: usize,
        levels: u32,
        topology: Topology,
        out: &mut Vec<f64>,
    ) -> Result<()> {
        let mut workspace = Workspace { buffers: [std::mem::take(out), Vec::new()], ..Workspace::default() };
        let len = self.refine_with(&mut workspace, coords, dim, levels, topology)?.len();
        let [mut result, _] = workspace.buffers;
        result.truncate(len);
        *out = result;
        Ok(())
    }

    /// Refines into the buffers of `workspace` and returns the refined points, borrowed from it.
    ///
    /// The buffers only ever grow: repeating a request of the same size (a point being dragged)
    /// allocates nothing and writes every output value exactly once.
    pub fn refine_with<'w>(
        &self,
        workspace: &'w mut Workspace,
        coords: &[f64],
        dim: usize,
        levels: u32,
        topology: Topology,
    ) -> Result<&'w [f64]> {
        let (n, count) = self.check(coords, dim, levels, topology)?;
        match dim {
            1 => self.run::<1>(coords, n, levels, topology, workspace),
            2 => self.run::<2>(coords, n, levels, topology, workspace),
            3 => self.run::<3>(coords, n, levels, topology, workspace),
            _ => self.run::<4>(coords, n, levels, topology, workspace),
        }
        Ok(&workspace.buffers[0][..count * dim])
    }

    fn run<const D: usize>(&self, coords: &[f64], n: usize, levels: u32, topology: Topology, ws: &mut Workspace) {
        let Workspace { buffers, ends } = ws;
        self.levels::<D>(coords, n, levels, topology, buffers, Some(ends));
    }

    /// The composite rules, built on first use.
    fn composites(&self) -> &[Composite] {
        self.composites.get_or_init(|| composites(&self.mask, &self.stencils, self.points.unwrap_or(0)))
    }

    /// The composite rule with the most levels, at most `levels`, that applies after the
    /// single levels before it: open polylines need room for the ends done level by level.
    fn composite_for(&self, n: usize, levels: u32, topology: Topology) -> Option<&Composite> {
        if !self.use_composites {
            return None;
        }
        if levels < 2 {
            return None;
        }
        // The most levels first; a short open polyline may only have room for fewer.
        self.composites().iter().rev().filter(|c| c.levels <= levels).find(|c| match topology {
            Topology::Closed => true,
            Topology::Open => {
                self.output_count(n, levels - c.levels, topology).is_some_and(|m| m > 2 * c.open_sub as u128)
            }
        })
    }

    /// Refines `levels` times from `src` (`n` points), ping-ponging between `buffers` so that
    /// the result lands in `buffers[0]`; returns its length. With `ends` (scratch for the ends
    /// of open polylines) the last levels may be one composite pass, without it every level
    /// is one pass of (3).
    fn levels<const D: usize>(
        &self,
        src: &[f64],
        n: usize,
        levels: u32,
        topology: Topology,
        buffers: &mut [Vec<f64>; 2],
        ends: Option<&mut [Vec<f64>; 2]>,
    ) -> usize {
        let grow = |buffer: &mut Vec<f64>, len: usize| {
            if buffer.len() < len {
                buffer.resize(len, 0.0);
            }
        };
        if levels == 0 {
            grow(&mut buffers[0], src.len());
            buffers[0][..src.len()].copy_from_slice(src);
            return src.len();
        }
        let mut composite = ends.and_then(|scratch| Some((self.composite_for(n, levels, topology)?, scratch)));
        let singles = levels - composite.as_ref().map_or(0, |(c, _)| c.levels);
        let passes = singles + u32::from(composite.is_some());
        let mut m = n;
        for pass in 1..=passes {
            let (first, second) = buffers.split_at_mut(1);
            let (dst, other) =
                if (passes - pass) % 2 == 0 { (&mut first[0], &second[0]) } else { (&mut second[0], &first[0]) };
            let src: &[f64] = if pass == 1 { src } else { &other[..m * D] };
            let step = composite.as_mut().filter(|_| pass > singles);
            let rows = step.as_ref().map_or(self.stencils.arity, |(c, _)| c.rows());
            let m_next = match topology {
                Topology::Closed => m * rows,
                Topology::Open => (m - 1) * rows + 1,
            };
            grow(dst, m_next * D);
            let dst = &mut dst[..m_next * D];
            match (topology, step) {
                (Topology::Closed, None) => {
                    closed_level::<D>(&self.stencils, src, dst, |s, d, ks| interior::<D>(&self.stencils, s, d, ks))
                }
                (Topology::Closed, Some((c, _))) => {
                    closed_level::<D>(&c.stencils, src, dst, |s, d, ks| interior_composite::<D>(c, s, d, ks))
                }
                (Topology::Open, None) => open_level::<D>(&self.stencils, self.points.unwrap_or(1), src, dst),
                (Topology::Open, Some((c, scratch))) => self.open_composite_level::<D>(c, src, dst, scratch),
            }
            m = m_next;
        }
        m * D
    }

    /// `K` levels of an open polyline in one pass: the ends, which the one-sided rules reach,
    /// come from refining the first and last `open_sub` points level by level (the same
    /// operations as the full polyline there, so the same bits); the rest is the composite rule.
    fn open_composite_level<const D: usize>(
        &self,
        c: &Composite,
        src: &[f64],
        dst: &mut [f64],
        scratch: &mut [Vec<f64>; 2],
    ) {
        let m = src.len() / D;
        let rows = c.rows();
        let [left, right] = c.open_ends;
        let sub = c.open_sub;
        let head = left * rows * D;
        self.levels::<D>(&src[..sub * D], sub, c.levels, Topology::Open, scratch, None);
        dst[..head].copy_from_slice(&scratch[0][..head]);
        let tail = (right * rows + 1) * D;
        let len = self.levels::<D>(&src[(m - sub) * D..], sub, c.levels, Topology::Open, scratch, None);
        let end = dst.len();
        dst[end - tail..].copy_from_slice(&scratch[0][len - tail..len]);
        interior_composite::<D>(c, src, dst, left..m - 1 - right);
    }
}

/// Buffers reused across calls of [`Refiner::refine_with`].
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    buffers: [Vec<f64>; 2],
    /// Scratch for the ends of open polylines refined in one composite pass.
    ends: [Vec<f64>; 2],
}

impl Workspace {
    /// An empty workspace; buffers grow on first use.
    pub fn new() -> Workspace {
        Workspace::default()
    }

    /// Address of the buffer that holds the last result (for zero-copy views from JavaScript).
    pub fn as_ptr(&self) -> *const f64 {
        self.buffers[0].as_ptr()
    }

    /// Bytes currently held by the buffers.
    pub fn bytes(&self) -> usize {
        self.buffers.iter().chain(&self.ends).map(|b| b.capacity() * std::mem::size_of::<f64>()).sum()
    }
}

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
/// This is the exact counterpart of what [`Refiner::refine`] computes in floating point, for
/// showing "which coarse points made this point, with which weights".
pub fn exact_stencil(scheme: &Scheme, n: usize, i: usize, topology: Topology) -> Result<ExactStencil> {
    use crate::lagrange::lagrange_weights;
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

/// Largest absolute row sum of the interior rows.
fn row_growth(st: &Stencils) -> f64 {
    st.rows.iter().map(|r| r.weights.iter().map(|w| w.abs()).sum::<f64>()).fold(1.0, f64::max)
}

/// Largest absolute sum of the Lagrange weights on `width` nodes at the points `s / a` of the
/// window: a bound for the one-sided end stencils of open polylines.
fn end_growth(width: usize, arity: usize) -> f64 {
    let mut w = vec![0.0; width];
    let a = arity as i64;
    (1..(width as i64 - 1) * a)
        .map(|s| {
            lagrange_weights_f64(width, s, a, &mut w);
            w.iter().map(|x| x.abs()).sum::<f64>()
        })
        .fold(1.0, f64::max)
}

#[inline(always)]
fn apply_row<const D: usize>(weights: &[f64], src: &[f64], first: usize, dst: &mut [f64]) {
    let mut acc = [0.0f64; D];
    let window = &src[first * D..(first + weights.len()) * D];
    for (w, p) in weights.iter().zip(window.chunks_exact(D)) {
        for d in 0..D {
            acc[d] += w * p[d];
        }
    }
    dst.copy_from_slice(&acc);
}

/// Most residues of a composite rule: with `a^K <= 256` its padded weights stay in L2 and
/// each block of `a^K` new points is long enough to amortise loading its window.
const MAX_COMPOSITE_ROWS: u32 = 256;
/// Widest window of a composite rule (the fixed-width kernels go up to 12 taps).
const MAX_COMPOSITE_WIDTH: usize = 12;

/// `K` levels in one pass: the rows of the iterated mask ([`Mask::iterated`]), padded with
/// zeros to one window of `width` coarse points, so that all `a^K` new points of coarse `k`
/// read the same points `k + lo .. k + lo + width`.
///
/// Each output is written once and nothing in between: for a level-8 ternary curve the
/// intermediate levels are a third of the traffic, and the one-level kernel's passes over them
/// are gone. Padding costs a few zero taps; `+ 0 * p` changes no bit of a finite sum.
#[derive(Clone, Debug)]
struct Composite {
    levels: u32,
    stencils: Stencils,
    lo: i64,
    width: usize,
    /// `a^K` rows of `width` weights, each in both lanes of an `f64x2`, so that a tap on a
    /// pair of coordinates is one vector multiply and one add (SSE2 natively, simd128 in wasm).
    lanes: Vec<f64x2>,
    /// The rows two by two, `(w_{2j}[t], w_{2j+1}[t])`, for the last coordinate of odd
    /// dimensions: one vector tap makes that coordinate of two new points.
    pairs: Vec<f64x2>,
    /// Coarse intervals at the left and right ends of an open polyline that the one-sided end
    /// rules reach within `K` levels; they are refined level by level.
    open_ends: [usize; 2],
    /// Points of the sub-polylines refined level by level at each end.
    open_sub: usize,
}

impl Composite {
    fn rows(&self) -> usize {
        self.stencils.arity
    }
}

/// The composite rules of `mask` for `K = 2, 3, ...` while `a^K <= MAX_COMPOSITE_ROWS` and the
/// window is at most `MAX_COMPOSITE_WIDTH`; `points` is `N` (0 for user masks: closed only).
fn composites(mask: &Mask, single: &Stencils, points: usize) -> Vec<Composite> {
    let mut out = Vec::new();
    // The window of every level count is about `(len - 1) / (a - 1)` points (the support of the
    // scaling function): a long user mask is refused here, before any product is computed.
    let spread = (mask.coefficients().len() - 1) / (mask.arity() as usize - 1);
    if spread > MAX_COMPOSITE_WIDTH {
        return out;
    }
    for levels in 2u32.. {
        if !mask.arity().checked_pow(levels).is_some_and(|rows| rows <= MAX_COMPOSITE_ROWS) {
            break;
        }
        let Ok(iterated) = mask.iterated(levels) else { break };
        let stencils = Stencils::from_mask(&iterated);
        if !stencils.rows.iter().flat_map(|r| &r.weights).all(|w| w.is_finite()) {
            // Products of huge user coefficients can round to infinity where one level at a
            // time stays finite (and cancels): keep to the levels that round.
            break;
        }
        let lo = stencils.min_offset();
        let width = (stencils.max_offset() - lo + 1) as usize;
        if width > MAX_COMPOSITE_WIDTH {
            break;
        }
        let mut padded = vec![0.0; stencils.arity * width];
        // Empty rows (residues without taps) stay zero; their offset means nothing.
        for (r, row) in stencils.rows.iter().enumerate().filter(|(_, row)| !row.weights.is_empty()) {
            let start = r * width + (row.offset - lo) as usize;
            padded[start..start + row.weights.len()].copy_from_slice(&row.weights);
        }
        let lanes = padded.iter().map(|&w| f64x2::splat(w)).collect();
        let pairs = padded
            .chunks(2 * width)
            .flat_map(|two| (0..width).map(move |t| f64x2::new([two[t], two.get(width + t).copied().unwrap_or(0.0)])))
            .collect();
        let (open_ends, open_sub) = open_margins(single, levels, lo, width, points);
        out.push(Composite { levels, stencils, lo, width, lanes, pairs, open_ends, open_sub });
    }
    out
}

/// How far the one-sided rules of open polylines reach in `levels` levels, in coarse intervals
/// from each end, and how many points the level-by-level sub-polylines at the ends need.
///
/// A point is *tainted* when an end rule went into it. With `T` tainted points at the left of
/// one level, interval `kappa` of the next is tainted when `kappa < S = -min_offset` (it uses
/// an end rule) or when it reads a tainted point (`kappa + min_offset < T`), so the next level
/// has `T' = a max(S, T - min_offset)` tainted points. At the right, `U' = a (max_offset + U - 1)`.
/// The composite rule is then exact for the intervals past both taints whose window fits.
fn open_margins(single: &Stencils, levels: u32, lo: i64, width: usize, points: usize) -> ([usize; 2], usize) {
    let a = single.arity as i64;
    let (min_offset, max_offset) = (single.min_offset(), single.max_offset());
    let (mut left_taint, mut right_taint) = (0i64, 0i64);
    for _ in 0..levels {
        left_taint = a * (-min_offset).max(left_taint - min_offset).max(0);
        right_taint = a * (max_offset + right_taint - 1).max(0);
    }
    let rows = a.pow(levels);
    let (t, u) = (left_taint.div_euclid(rows) + 1, right_taint.div_euclid(rows) + 1);
    let left = t.max(-lo).max(0);
    let right = u.max(lo + width as i64 - 2).max(0);
    // The left sub-polyline's own right end must not reach its first `left` intervals.
    let sub = (left + u).max(right + t) + 1;
    ([left as usize, right as usize], (sub as usize).max(points).max(2))
}

/// Writes the `a^K` new points of each coarse `k` in `ks` with a composite rule.
fn interior_composite<const D: usize>(c: &Composite, src: &[f64], dst: &mut [f64], ks: std::ops::Range<usize>) {
    // H = floor(D / 2) vectors hold pairs of coordinates; an odd last one goes two points at a time.
    match D {
        1 => interior_composite_lanes::<D, 0>(c, src, dst, ks),
        2 | 3 => interior_composite_lanes::<D, 1>(c, src, dst, ks),
        _ => interior_composite_lanes::<D, 2>(c, src, dst, ks),
    }
}

fn interior_composite_lanes<const D: usize, const H: usize>(
    c: &Composite,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    match c.width {
        1 => interior_block::<D, H, 1>(c, src, dst, ks),
        2 => interior_block::<D, H, 2>(c, src, dst, ks),
        3 => interior_block::<D, H, 3>(c, src, dst, ks),
        4 => interior_block::<D, H, 4>(c, src, dst, ks),
        5 => interior_block::<D, H, 5>(c, src, dst, ks),
        6 => interior_block::<D, H, 6>(c, src, dst, ks),
        7 => interior_block::<D, H, 7>(c, src, dst, ks),
        8 => interior_block::<D, H, 8>(c, src, dst, ks),
        9 => interior_block::<D, H, 9>(c, src, dst, ks),
        10 => interior_block::<D, H, 10>(c, src, dst, ks),
        11 => interior_block::<D, H, 11>(c, src, dst, ks),
        _ => interior_block::<D, H, 12>(c, src, dst, ks),
    }
}

/// Point-major: the window of coarse `k` stays in registers while its `a^K` new points are
/// made one after the other, each written once, in order.
///
/// Explicit `f64x2` lanes (the `wide` crate: SSE2 natively, simd128 in wasm) rather than
/// auto-vectorisation: left to itself LLVM vectorises across consecutive new points, which
/// needs shuffles of the window for every point and ran slower than one level at a time.
/// Coordinates go two at a time (`H` vectors per point); the last one of an odd dimension goes
/// two new points at a time, in a second pass over the block (still in L1), so that no lane
/// idles and the window of either pass fits in the registers.
fn interior_block<const D: usize, const H: usize, const W: usize>(
    c: &Composite,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    if ks.is_empty() {
        return;
    }
    let rows = c.rows();
    let copy_old = c.stencils.rows[0].is_identity();
    let out = &mut dst[ks.start * rows * D..ks.end * rows * D];
    for (block, k) in out.chunks_exact_mut(rows * D).zip(ks) {
        let first = (k as i64 + c.lo) as usize;
        let points = &src[first * D..(first + W) * D];
        if H > 0 {
            let window: [[f64x2; H]; W] = std::array::from_fn(|t| {
                std::array::from_fn(|h| f64x2::new([points[t * D + 2 * h], points[t * D + 2 * h + 1]]))
            });
            for (new, weights) in block.chunks_exact_mut(D).zip(c.lanes.chunks_exact(W)) {
                let weights: &[f64x2; W] = weights.try_into().expect("W taps");
                for (h, lane) in dot_split::<H, W>(weights, &window).iter().enumerate() {
                    let [x, y] = lane.to_array();
                    new[2 * h] = x;
                    new[2 * h + 1] = y;
                }
            }
        }
        if D % 2 == 1 {
            let last: [[f64x2; 1]; W] = std::array::from_fn(|t| [f64x2::splat(points[t * D + D - 1])]);
            // The last chunk holds one point when a^K is odd.
            for (two, weights) in block.chunks_mut(2 * D).zip(c.pairs.chunks_exact(W)) {
                let weights: &[f64x2; W] = weights.try_into().expect("W taps");
                let [sum] = dot_split::<1, W>(weights, &last);
                let [a, b] = sum.to_array();
                two[D - 1] = a;
                if two.len() == 2 * D {
                    two[2 * D - 1] = b;
                }
            }
        }
        if copy_old {
            block[..D].copy_from_slice(&src[k * D..(k + 1) * D]);
        }
    }
}

/// `sum_t w[t] p[t]` as two interleaved sums, even taps and odd taps, added at the end: half
/// the dependency chain of one running sum, so consecutive points overlap in the pipeline.
#[inline(always)]
fn dot_split<const H: usize, const W: usize>(w: &[f64x2; W], p: &[[f64x2; H]; W]) -> [f64x2; H] {
    let mut even = [f64x2::ZERO; H];
    let mut odd = [f64x2::ZERO; H];
    for t in 0..W {
        let sum = if t % 2 == 0 { &mut even } else { &mut odd };
        for h in 0..H {
            let term = w[t] * p[t][h];
            sum[h] = if t < 2 { term } else { sum[h] + term };
        }
    }
    if W == 1 {
        return even;
    }
    std::array::from_fn(|h| even[h] + odd[h])
}

/// The coarse indices `k` whose rows all read inside `0..n`: no wrap, no clamping.
fn interior_range(st: &Stencils, n: usize) -> std::ops::Range<usize> {
    let start = (-st.min_offset()).max(0) as usize;
    // A mask may use only negative (or only positive) offsets: clamp to the polygon.
    let end = (n as i64 - st.max_offset()).clamp(0, n as i64) as usize;
    start..end.max(start)
}

/// Writes the `a` new points of each interior `k`: the hot loop of every level.
///
/// Every scheme of the family has an identity row 0 and rows `1..a` of one width `N`; that
/// shape runs a kernel with the width and dimension known at compile time (unrolled, no bounds
/// checks in the taps loop). Other masks take the general loop.
fn interior<const D: usize>(st: &Stencils, src: &[f64], dst: &mut [f64], ks: std::ops::Range<usize>) {
    let uniform = st.rows[0].is_identity() && st.rows.len() > 1 && {
        let w = st.rows[1].weights.len();
        st.rows[1..].iter().all(|r| r.weights.len() == w)
    };
    if !uniform {
        return interior_general::<D>(st, src, dst, ks);
    }
    match st.rows[1].weights.len() {
        1 => interior_fixed::<D, 1>(st, src, dst, ks),
        2 => interior_fixed::<D, 2>(st, src, dst, ks),
        3 => interior_fixed::<D, 3>(st, src, dst, ks),
        4 => interior_fixed::<D, 4>(st, src, dst, ks),
        5 => interior_fixed::<D, 5>(st, src, dst, ks),
        6 => interior_fixed::<D, 6>(st, src, dst, ks),
        7 => interior_fixed::<D, 7>(st, src, dst, ks),
        8 => interior_fixed::<D, 8>(st, src, dst, ks),
        9 => interior_fixed::<D, 9>(st, src, dst, ks),
        10 => interior_fixed::<D, 10>(st, src, dst, ks),
        11 => interior_fixed::<D, 11>(st, src, dst, ks),
        12 => interior_fixed::<D, 12>(st, src, dst, ks),
        _ => interior_general::<D>(st, src, dst, ks),
    }
}

fn interior_fixed<const D: usize, const W: usize>(
    st: &Stencils,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    /// Coarse points per tile: the tile's `a BLOCK` new points stay in L1 across the row passes.
    const BLOCK: usize = 128;
    if ks.is_empty() {
        // Short polygons: the range may start past the end.
        return;
    }
    let a = st.arity;
    let out = &mut dst[ks.start * a * D..ks.end * a * D];
    let mut k0 = ks.start;
    // Residue-major within a tile: each row's weights stay in registers for a whole pass over
    // the tile, and the taps loop is one straight dot product per new point (f64x2 lanes under
    // simd128 and SSE2 alike, same operations in the same order).
    for tile in out.chunks_mut(BLOCK * a * D) {
        let len = tile.len() / (a * D);
        for (new, old) in tile.chunks_exact_mut(a * D).zip(src[k0 * D..(k0 + len) * D].chunks_exact(D)) {
            new[..D].copy_from_slice(old);
        }
        for (r, row) in st.rows.iter().enumerate().skip(1) {
            let w: [f64; W] = row.weights[..].try_into().expect("uniform rows");
            // Interior k satisfy k + offset >= 0.
            let first = (k0 as i64 + row.offset) as usize;
            // A sliding window of W points: one new point loaded per new output.
            let mut points = src[first * D..(first + len + W - 1) * D]
                .chunks_exact(D)
                .map(|p| <[f64; D]>::try_from(p).expect("D coordinates"));
            let mut window = [[0.0f64; D]; W];
            for slot in window.iter_mut().skip(1) {
                *slot = points.next().expect("W - 1 points");
            }
            for (new, next) in tile.chunks_exact_mut(a * D).zip(points) {
                for t in 1..W {
                    window[t - 1] = window[t];
                }
                window[W - 1] = next;
                new[r * D..(r + 1) * D].copy_from_slice(&dot::<D, W>(&w, &window));
            }
        }
        k0 += len;
    }
}

/// `sum_t w[t] p[t]` over the `W` points of `p`, coordinate by coordinate, in the order
/// `((0 + w_0 p_0) + w_1 p_1) + ...` that every path of this module uses, so all round alike.
#[inline(always)]
fn dot<const D: usize, const W: usize>(w: &[f64; W], p: &[[f64; D]; W]) -> [f64; D] {
    let mut acc = [0.0f64; D];
    for t in 0..W {
        for d in 0..D {
            acc[d] += w[t] * p[t][d];
        }
    }
    acc
}

fn interior_general<const D: usize>(st: &Stencils, src: &[f64], dst: &mut [f64], ks: std::ops::Range<usize>) {
    let a = st.arity;
    for k in ks {
        for (r, row) in st.rows.iter().enumerate() {
            let out = &mut dst[(k * a + r) * D..(k * a + r + 1) * D];
            if row.is_identity() {
                out.copy_from_slice(&src[k * D..(k + 1) * D]);
            } else {
                apply_row::<D>(&row.weights, src, (k as i64 + row.offset) as usize, out);
            }
        }
    }
}

/// One closed level: `dst[a k + r] = sum_t w_r[t] src[(k + o_r + t) mod n]`; `interior` writes
/// the `k` whose windows need no wrap.
fn closed_level<const D: usize>(
    st: &Stencils,
    src: &[f64],
    dst: &mut [f64],
    interior: impl FnOnce(&[f64], &mut [f64], std::ops::Range<usize>),
) {
    let n = src.len() / D;
    let a = st.arity;
    let inner = interior_range(st, n);
    interior(src, dst, inner.clone());
    // Near the wrap (and everywhere when the polygon is shorter than the stencil).
    for k in (0..inner.start.min(n)).chain(inner.end.max(inner.start).min(n)..n) {
        for (r, row) in st.rows.iter().enumerate() {
            let mut acc = [0.0f64; D];
            for (t, w) in row.weights.iter().enumerate() {
                let j = (k as i64 + row.offset + t as i64).rem_euclid(n as i64) as usize;
                for d in 0..D {
                    acc[d] += w * src[j * D + d];
                }
            }
            let out = &mut dst[(k * a + r) * D..(k * a + r + 1) * D];
            if row.is_identity() {
                out.copy_from_slice(&src[k * D..(k + 1) * D]);
            } else {
                out.copy_from_slice(&acc);
            }
        }
    }
}

/// One open level: interior rows as in the closed case; windows that would leave `0..n` are
/// clamped to the nearest `min(N, n)` points and use Lagrange weights on that window.
fn open_level<const D: usize>(st: &Stencils, points: usize, src: &[f64], dst: &mut [f64]) {
    let n = src.len() / D;
    let a = st.arity;
    let width = points.min(n);
    // The interior stencils are the Lagrange ones only when N points fit.
    let inner = if width == points { interior_range(st, n) } else { 0..0 };
    let inner = inner.start.min(n - 1)..inner.end.min(n - 1).max(inner.start.min(n - 1));
    interior::<D>(st, src, dst, inner.clone());
    let mut boundary = vec![0.0; width];
    for k in (0..inner.start).chain(inner.end..n - 1) {
        let base = k * a * D;
        for (r, row) in st.rows.iter().enumerate() {
            let out = &mut dst[base + r * D..base + (r + 1) * D];
            let first = k as i64 + row.offset;
            if r == 0 {
                out.copy_from_slice(&src[k * D..(k + 1) * D]);
            } else if first >= 0 && first + row.weights.len() as i64 <= n as i64 && row.weights.len() == width {
                apply_row::<D>(&row.weights, src, first as usize, out);
            } else {
                let lo = first.clamp(0, (n - width) as i64) as usize;
                let s = (k - lo) as i64 * a as i64 + r as i64;
                lagrange_weights_f64(width, s, a as i64, &mut boundary);
                apply_row::<D>(&boundary, src, lo, out);
            }
        }
    }
    let last = (n - 1) * a * D;
    dst[last..last + D].copy_from_slice(&src[(n - 1) * D..n * D]);
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn refiner(n: u32, a: u32) -> Refiner {
        Refiner::new(&Scheme::new(n, a).unwrap())
    }

    const SQUARE: [f64; 8] = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];

    #[test]
    fn counts() {
        let r = refiner(3, 3);
        assert_eq!(r.refine_closed(&SQUARE, 2, 4).unwrap().len(), 4 * 81 * 2);
        assert_eq!(r.refine_open(&SQUARE, 2, 2).unwrap().len(), (3 * 9 + 1) * 2);
        assert_eq!(r.refine_closed(&SQUARE, 2, 0).unwrap(), SQUARE.to_vec());
    }

    #[test]
    fn one_ternary_level_by_hand() {
        // Closed triangle in 1D: values 0, 9, 18 (period 3). New point 3k+1 = -1/9 x_{k-1} + 8/9 x_k + 2/9 x_{k+1}.
        let x = [0.0, 9.0, 18.0];
        let y = refiner(3, 3).refine_closed(&x, 1, 1).unwrap();
        assert_eq!(y.len(), 9);
        assert_eq!(y[0], 0.0);
        assert!((y[1] - (-18.0 / 9.0 * 1.0 + 0.0 + 2.0)).abs() < 1e-12); // -1/9*18 + 8/9*0 + 2/9*9
        assert!((y[2] - (2.0 / 9.0 * 0.0 + 8.0 / 9.0 * 9.0 - 1.0 / 9.0 * 18.0)).abs() < 1e-12);
        assert_eq!(y[3], 9.0);
    }

    #[test]
    fn errors_are_typed() {
        let r = refiner(3, 3);
        assert_eq!(r.refine_closed(&SQUARE, 0, 1), Err(Error::UnsupportedDimension { dim: 0 }));
        assert_eq!(r.refine_closed(&SQUARE, 5, 1), Err(Error::UnsupportedDimension { dim: 5 }));
        assert_eq!(r.refine_closed(&SQUARE[..7], 2, 1), Err(Error::RaggedBuffer { len: 7, dim: 2 }));
        assert_eq!(r.refine_closed(&SQUARE[..4], 2, 1), Err(Error::TooFewPoints { got: 2, needed: 3, closed: true }));
        assert_eq!(r.refine_open(&[], 2, 1), Err(Error::TooFewPoints { got: 0, needed: 2, closed: false }));
        let mut bad = SQUARE;
        bad[5] = f64::NAN;
        assert_eq!(r.refine_closed(&bad, 2, 1), Err(Error::NonFinite { point: 2, coordinate: 1 }));
        bad[5] = f64::INFINITY;
        assert!(r.refine_closed(&bad, 2, 0).is_err());
    }

    /// Found by the long hostile run: a one-tap mask at index 2 (only negative offsets, one
    /// empty residue row) used to index past the polygon.
    #[test]
    fn masks_with_one_sided_or_empty_rows() {
        let two = num_rational::BigRational::from_integer(2.into());
        let m = Mask::new(2, 2, vec![two]).unwrap();
        let out = Refiner::from_mask(&m).refine_closed(&[1.0, 2.0, 3.0], 1, 2).unwrap();
        assert_eq!(out.len(), 12);
        // p_2 = 2: new point 2k = 2 x_{k-1}, new point 2k+1 = 0.
        assert_eq!(
            Refiner::from_mask(&m).refine_closed(&[1.0, 2.0, 3.0], 1, 1).unwrap(),
            vec![6.0, 0.0, 2.0, 0.0, 4.0, 0.0]
        );
    }

    #[test]
    fn composite_rules_exist_where_they_pay() {
        let levels =
            |n, a| refiner(n, a).composites().iter().map(|c| (c.levels, c.rows(), c.width)).collect::<Vec<_>>();
        assert_eq!(levels(3, 3), [(2, 9, 4), (3, 27, 4), (4, 81, 4), (5, 243, 4)]);
        assert_eq!(levels(4, 2).last(), Some(&(8, 256, 6)));
        assert_eq!(levels(3, 17), []);
        assert_eq!(levels(12, 2), [], "a 12-tap binary window would pad past the kernels");
        // A long user mask is skipped without computing its powers.
        let ends = |i: i64| num_rational::BigRational::from_integer(i64::from(i == 0 || i == 4000).into());
        let long = Mask::new(2, -2000, (0..4001).map(ends).collect()).unwrap();
        assert_eq!(long.coefficients().len(), 4001);
        assert!(Refiner::from_mask(&long).composites().is_empty());
        // Weights that would round to infinity (10^400) are not used: one level at a time stays finite.
        let big = num_bigint::BigInt::from(10).pow(200);
        let wild =
            Mask::new(2, -1, vec![big.clone().into(), num_bigint::BigInt::from(2).into(), (-big).into()]).unwrap();
        let r = Refiner::from_mask(&wild);
        assert!(r.composites().is_empty());
        assert!(r.refine_closed(&[0.0, 1e-300, 0.0, 0.0], 1, 2).unwrap().iter().all(|v| v.is_finite()));
        // A short open polyline takes the largest composite that leaves room for its ends.
        let r = refiner(4, 2);
        let k = r.composite_for(6, 8, Topology::Open).map(|c| c.levels);
        assert!(matches!(k, Some(2..=7)), "{k:?}");
        assert_eq!(r.composite_for(1000, 8, Topology::Open).map(|c| c.levels), Some(8));

        // Level by level and in one pass: the same points to rounding, the original ones exactly.
        let pts: Vec<f64> = (0..40).map(|i| (f64::from(i) * 0.7).sin()).collect();
        let fast = refiner(3, 3).refine_closed(&pts, 2, 6).unwrap();
        let slow = refiner(3, 3).with_composite_levels(false).refine_closed(&pts, 2, 6).unwrap();
        assert!(fast.iter().zip(&slow).all(|(p, q)| (p - q).abs() < 1e-14));
        assert_ne!(fast, slow, "the composite pass rounds differently, so it did run");
    }

    #[test]
    fn workspace_reuse_gives_the_same_points() {
        let r = refiner(5, 3);
        let mut ws = Workspace::new();
        let big = r.refine_with(&mut ws, &SQUARE, 2, 4, Topology::Closed).unwrap().to_vec();
        let bytes = ws.bytes();
        let small = r.refine_with(&mut ws, &SQUARE, 2, 1, Topology::Open).unwrap().to_vec();
        assert_eq!(small, r.refine_open(&SQUARE, 2, 1).unwrap());
        assert_eq!(r.refine_with(&mut ws, &SQUARE, 2, 4, Topology::Closed).unwrap(), big.as_slice());
        assert_eq!(ws.bytes(), bytes, "no growth when repeating a request");
        assert_eq!(r.refine_with(&mut ws, &SQUARE, 2, 0, Topology::Closed).unwrap(), &SQUARE);
    }

    #[test]
    fn huge_coordinates_are_refused_not_overflowed() {
        let r = refiner(3, 3);
        let big: Vec<f64> = SQUARE.iter().map(|x| x * 1e300).collect();
        assert!(r.refine_closed(&big, 2, 3).unwrap().iter().all(|v| v.is_finite()));
        let huge: Vec<f64> = SQUARE.iter().map(|x| x * 1.7e308).collect();
        let e = r.refine_closed(&huge, 2, 3).unwrap_err();
        assert!(e.to_string().contains("overflow"), "{e}");
        // Open N = 11 ends extrapolate: large but finite inputs give finite outputs or an error.
        let r = refiner(11, 5);
        let pts: Vec<f64> = (0..12).map(|i| if i % 2 == 0 { 1e305 } else { -1e305 }).collect();
        match r.refine_open(&pts, 1, 4) {
            Ok(out) => assert!(out.iter().all(|v| v.is_finite())),
            Err(e) => assert!(matches!(e, Error::OutOfRange { .. })),
        }
        // Subnormals are fine.
        assert!(refiner(5, 3).refine_closed(&[5e-324, 0.0, -5e-324, 1e-310], 1, 3).is_ok());
    }

    #[test]
    fn budget_is_checked_before_allocating() {
        let r = refiner(3, 3);
        let e = r.refine_closed(&SQUARE, 2, 14).unwrap_err();
        assert_eq!(e, Error::OverBudget { requested: Some(4 * 3u128.pow(14)), budget: DEFAULT_BUDGET });
        assert!(e.to_string().contains("19131876"), "{e}");
        assert_eq!(
            r.refine_closed(&SQUARE, 2, u32::MAX).unwrap_err(),
            Error::OverBudget { requested: None, budget: DEFAULT_BUDGET }
        );
        let small = refiner(3, 3).with_budget(36);
        assert!(small.refine_closed(&SQUARE, 2, 2).is_ok());
        assert!(small.refine_closed(&SQUARE, 2, 3).is_err());
    }

    fn poly(c: &[f64], t: f64) -> f64 {
        c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci)
    }

    /// Open polylines reproduce polynomials of degree N - 1 up to the ends.
    #[test]
    fn open_reproduction_ends_included() {
        for n in 2..=12u32 {
            for a in [2u32, 3, 4, 5, 7] {
                let Ok(s) = Scheme::new(n, a) else { continue };
                let r = Refiner::new(&s);
                let c: Vec<f64> = (0..n).map(|i| 0.3 + 0.7 * f64::from(i % 3) - 0.2 * f64::from(i)).collect();
                for count in [2usize, 3, n as usize, n as usize + 5] {
                    // Keep the degree within what `count` points can reproduce.
                    let degree = (n as usize - 1).min(count - 1);
                    let coeffs = &c[..=degree];
                    let pts: Vec<f64> = (0..count).map(|i| poly(coeffs, i as f64 / 4.0)).collect();
                    let levels = 2;
                    let out = r.refine_open(&pts, 1, levels).unwrap();
                    let scale = f64::from(a).powi(levels as i32);
                    assert_eq!(out.len(), (count - 1) * scale as usize + 1);
                    let norm = pts.iter().fold(1.0f64, |m, p| m.max(p.abs()));
                    for (i, y) in out.iter().enumerate() {
                        let t = i as f64 / scale / 4.0;
                        let err = (y - poly(coeffs, t)).abs() / norm;
                        assert!(err < 1e-12, "N={n} a={a} count={count} i={i} err={err}");
                    }
                }
            }
        }
    }

    /// Closed refinement of samples of a polynomial reproduces it away from the wrap.
    #[test]
    fn closed_reproduction_in_the_interior() {
        let c = [1.0, -0.5, 0.25, 0.125, -0.0625, 0.03125];
        for n in [3u32, 4, 5, 6] {
            let coeffs = &c[..n as usize];
            let count = 30usize;
            let pts: Vec<f64> = (0..count).map(|i| poly(coeffs, i as f64 / 10.0)).collect();
            let out = refiner(n, 3).refine_closed(&pts, 1, 1).unwrap();
            for (i, y) in out.iter().enumerate().take(3 * (count - 6)).skip(3 * 6) {
                assert!((y - poly(coeffs, i as f64 / 30.0)).abs() < 1e-12, "N={n} i={i}");
            }
        }
    }

    #[test]
    fn short_closed_polygons_wrap_many_times() {
        // N = 11 on a triangle: the stencil spans the polygon several times.
        let r = refiner(11, 3);
        let out = r.refine_closed(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], 2, 3).unwrap();
        assert_eq!(out.len(), 3 * 27 * 2);
        assert!(out.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn symmetric_polygon_stays_symmetric() {
        // A regular polygon refined by a symmetric scheme stays invariant under rotation by one vertex.
        let n = 6;
        let pts: Vec<f64> = (0..n)
            .flat_map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                [t.cos(), t.sin()]
            })
            .collect();
        let out = refiner(5, 3).refine_closed(&pts, 2, 2).unwrap();
        let radii: Vec<f64> = out.chunks(2).map(|p| p[0].hypot(p[1])).collect();
        let per = radii.len() / n;
        for i in 0..radii.len() {
            assert!((radii[i] - radii[(i + per) % radii.len()]).abs() < 1e-12);
            // Mirror symmetry within one period.
            assert!((radii[i % per] - radii[(per - i % per) % per]).abs() < 1e-12);
        }
    }

    #[test]
    fn exact_stencils_agree_with_refinement() {
        for (n_pts, a) in [(3u32, 3u32), (5, 5), (4, 2), (6, 3), (2, 4)] {
            let s = Scheme::new(n_pts, a).unwrap();
            for topology in [Topology::Closed, Topology::Open] {
                let pts: Vec<f64> = (0..7).map(|i| ((i * i) as f64 * 0.37).sin()).collect();
                let out = Refiner::new(&s).refine(&pts, 1, 1, topology).unwrap();
                for (i, y) in out.iter().enumerate() {
                    let st = exact_stencil(&s, 7, i, topology).unwrap();
                    let sum: f64 = st
                        .indices
                        .iter()
                        .zip(&st.weights)
                        .map(|(&j, w)| crate::rational::rational_to_f64(w) * pts[j])
                        .sum();
                    assert!((sum - y).abs() < 1e-12, "N={n_pts} a={a} {topology:?} i={i}");
                }
                assert!(exact_stencil(&s, 7, out.len(), topology).is_err());
            }
        }
        assert_eq!(
            exact_stencil(&Scheme::new(3, 3).unwrap(), 4, 1, Topology::Closed)
                .unwrap()
                .weights
                .iter()
                .map(|w| w.to_string())
                .collect::<Vec<_>>(),
            ["-1/9", "8/9", "2/9"]
        );
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// Old points survive every level bit for bit, for every scheme, dimension and topology,
        /// in one composite pass and level by level alike; and the two compute the same points
        /// to rounding, at both ends of open polylines too (random points: an end rule taken for
        /// the interior one would be off by far more than rounding).
        #[test]
        fn interpolation_is_exact_and_composite_agrees_with_level_by_level(
            n_pts in prop::sample::select(vec![2u32, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]),
            a in 2u32..9,
            dim in 1usize..=4,
            count in 3usize..40,
            levels in 0u32..6,
            closed in any::<bool>(),
            seed in prop::collection::vec(-1e3f64..1e3, 160),
        ) {
            let Ok(s) = Scheme::new(n_pts, a) else { return Ok(()) };
            prop_assume!(u64::from(a).pow(levels) <= 4096);
            let fast = Refiner::new(&s);
            let slow = Refiner::new(&s).with_composite_levels(false);
            let pts = &seed[..count * dim];
            let topology = if closed { Topology::Closed } else { Topology::Open };
            let y = fast.refine(pts, dim, levels, topology).unwrap();
            let z = slow.refine(pts, dim, levels, topology).unwrap();
            prop_assert_eq!(y.len() / dim, fast.output_count(count, levels, topology).unwrap() as usize);
            prop_assert_eq!(y.len(), z.len());
            let step = (a as usize).pow(levels);
            for out in [&y, &z] {
                for i in 0..count {
                    prop_assert_eq!(&out[i * step * dim..(i * step + 1) * dim], &pts[i * dim..(i + 1) * dim]);
                }
            }
            // Rounding differs by a few ulps of the largest coordinate (1e3); end rules taken for
            // interior ones would differ by far more.
            for (i, (p, q)) in y.iter().zip(&z).enumerate() {
                prop_assert!((p - q).abs() <= 1e-10, "point {} coordinate {}: {} vs {}", i / dim, i % dim, p, q);
            }
        }

        /// Refinement is affine invariant: refining translated points translates the result.
        #[test]
        fn translation_invariant(
            a in prop::sample::select(vec![3u32, 5, 7]),
            shift in -100.0f64..100.0,
            seed in prop::collection::vec(-10.0f64..10.0, 8),
        ) {
            let r = refiner(5, a);
            let moved: Vec<f64> = seed.iter().map(|x| x + shift).collect();
            let y0 = r.refine_closed(&seed, 2, 2).unwrap();
            let y1 = r.refine_closed(&moved, 2, 2).unwrap();
            for (p, q) in y0.iter().zip(&y1) {
                prop_assert!((p + shift - q).abs() < 1e-9);
            }
        }
    }
}
