//! The level drivers: single levels (closed and open) and the composite pass, ping-ponging
//! between the two buffers of a [`Workspace`] so that the result lands in the first.

use super::composite::{composites, Composite};
use super::kernels::{apply_row, interior, interior_composite};
use super::stencils::{interior_range, Stencils};
use super::{grow, Refiner, Topology, Workspace};
use crate::error::Result;
use crate::lagrange::lagrange_weights_f64;

impl Refiner {
    pub(super) fn run<const D: usize>(
        &self,
        coords: &[f64],
        n: usize,
        levels: u32,
        topology: Topology,
        ws: &mut Workspace,
    ) -> Result<()> {
        let Workspace { buffers, ends, .. } = ws;
        self.levels::<D>(coords, n, levels, topology, buffers, Some(ends)).map(|_| ())
    }

    /// The composite rules, built on first use.
    pub(super) fn composites(&self) -> &[Composite] {
        self.composites.get_or_init(|| composites(&self.mask, &self.stencils, self.points.unwrap_or(0)))
    }

    /// The composite rule with the most levels, at most `levels`, that applies after the
    /// single levels before it: open polylines need room for the ends done level by level.
    pub(super) fn composite_for(&self, n: usize, levels: u32, topology: Topology) -> Option<&Composite> {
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
    ) -> Result<usize> {
        if levels == 0 {
            grow(&mut buffers[0], src.len())?;
            buffers[0][..src.len()].copy_from_slice(src);
            return Ok(src.len());
        }
        let mut composite = ends.and_then(|scratch| Some((self.composite_for(n, levels, topology)?, scratch)));
        let singles = levels - composite.as_ref().map_or(0, |(c, _)| c.levels);
        let passes = singles + u32::from(composite.is_some());
        let composite_rows = composite.as_ref().map(|(c, _)| c.rows());
        let rows_of = |pass: u32| match composite_rows {
            Some(rows) if pass > singles => rows,
            _ => self.stencils.arity,
        };
        // Both buffers at the sizes the passes will write, before any is made: a request the
        // allocator cannot hold is refused at once, not after its first levels.
        let mut need = [0usize; 2];
        let mut m = n;
        for pass in 1..=passes {
            m = next_count(m, rows_of(pass), topology);
            let slot = &mut need[((passes - pass) % 2) as usize];
            *slot = (*slot).max(m * D);
        }
        grow(&mut buffers[0], need[0])?;
        grow(&mut buffers[1], need[1])?;
        let mut m = n;
        for pass in 1..=passes {
            let (first, second) = buffers.split_at_mut(1);
            let (dst, other) =
                if (passes - pass) % 2 == 0 { (&mut first[0], &second[0]) } else { (&mut second[0], &first[0]) };
            let src: &[f64] = if pass == 1 { src } else { &other[..m * D] };
            let m_next = next_count(m, rows_of(pass), topology);
            let step = composite.as_mut().filter(|_| pass > singles);
            let dst = &mut dst[..m_next * D];
            match (topology, step) {
                (Topology::Closed, None) => {
                    closed_level::<D>(&self.stencils, src, dst, |s, d, ks| interior::<D>(&self.stencils, s, d, ks))
                }
                (Topology::Closed, Some((c, _))) => {
                    closed_level::<D>(&c.stencils, src, dst, |s, d, ks| interior_composite::<D>(c, s, d, ks))
                }
                (Topology::Open, None) => open_level::<D>(&self.stencils, self.points.unwrap_or(1), src, dst),
                (Topology::Open, Some((c, scratch))) => self.open_composite_level::<D>(c, src, dst, scratch)?,
            }
            m = m_next;
        }
        Ok(m * D)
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
    ) -> Result<()> {
        let m = src.len() / D;
        let rows = c.rows();
        let [left, right] = c.open_ends;
        let sub = c.open_sub;
        let head = left * rows * D;
        self.levels::<D>(&src[..sub * D], sub, c.levels, Topology::Open, scratch, None)?;
        dst[..head].copy_from_slice(&scratch[0][..head]);
        let tail = (right * rows + 1) * D;
        let len = self.levels::<D>(&src[(m - sub) * D..], sub, c.levels, Topology::Open, scratch, None)?;
        let end = dst.len();
        dst[end - tail..].copy_from_slice(&scratch[0][len - tail..len]);
        interior_composite::<D>(c, src, dst, left..m - 1 - right);
        Ok(())
    }
}

/// Points after one pass of `rows` rows from `m` points.
fn next_count(m: usize, rows: usize, topology: Topology) -> usize {
    match topology {
        Topology::Closed => m * rows,
        Topology::Open => (m - 1) * rows + 1,
    }
}

/// One closed level: `dst[a k + r] = sum_t w_r[t] src[(k + o_r + t) mod n]`. `interior` writes
/// the blocks of the `k` in a range whose windows need no wrap; the others go through it too,
/// on a copy of the points they read laid out without the wrap ([`wrapped_blocks`]).
fn closed_level<const D: usize>(
    st: &Stencils,
    src: &[f64],
    dst: &mut [f64],
    interior: impl Fn(&[f64], &mut [f64], std::ops::Range<usize>),
) {
    let n = src.len() / D;
    let inner = interior_range(st, n);
    interior(src, dst, inner.clone());
    // The k near the wrap (every k when the polygon is shorter than the stencil): those after
    // the interior, then those before it, consecutive modulo n.
    let (before, after) = (inner.start.min(n), inner.end.max(inner.start).min(n));
    wrapped_blocks::<D>(st, src, dst, after, n - after + before, interior);
}

/// The blocks of the `count` coarse `k = first, first + 1, ..` (mod n) by the interior kernel,
/// run on a copy of the points their windows read, `ext[j] = src[(first + j - pad) mod n]`, so
/// that the points near the wrap are made with the same operations, in the same order, as all
/// the others. Before, a scalar loop made them: the same bits for single levels, but a closed
/// curve of a few control points has most of its points there (in wasm, binary 4-point, L = 8,
/// from 6 points: 0.027-0.029 ms, now 0.005; from 20: 0.018-0.033, now 0.009), and in the
/// composite passes they rounded unlike the others, so that the points depended on where the
/// polygon started.
fn wrapped_blocks<const D: usize>(
    st: &Stencils,
    src: &[f64],
    dst: &mut [f64],
    first: usize,
    count: usize,
    interior: impl Fn(&[f64], &mut [f64], std::ops::Range<usize>),
) {
    if count == 0 {
        return;
    }
    let n = src.len() / D;
    let block = st.arity * D;
    let pad = (-st.min_offset()).max(0) as usize;
    let reach = st.max_offset().max(0) as usize;
    let coarse = |j: usize| (first + j + n - pad % n) % n;
    let mut ext = Vec::with_capacity((pad + count + reach) * D);
    for j in 0..pad + count + reach {
        ext.extend_from_slice(&src[coarse(j) * D..(coarse(j) + 1) * D]);
    }
    let mut out = vec![0.0; (pad + count) * block];
    interior(&ext, &mut out, pad..pad + count);
    for (i, made) in out[pad * block..].chunks_exact(block).enumerate() {
        let k = (first + i) % n;
        dst[k * block..(k + 1) * block].copy_from_slice(made);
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
