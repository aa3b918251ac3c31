//! Folded composite rules: the rows of a symmetric scheme come in mirror pairs, and each pair is
//! made with half the multiplications.
//!
//! In the composite rule of coarse `k` ([`Composite`]), row `r` makes the point at `k + r/a^K`
//! from the window `p_0 .. p_{W-1}` (coarse `k + lo ..`). A symmetric mask makes the point at
//! `k + 1 - r/a^K`, row `r' = a^K - r`, with the same weights read backwards:
//! `w_{r'}[t] = w_r[W-1-t]`. With `s_t = p_t + p_{W-1-t}`, `d_t = p_t - p_{W-1-t}` and
//! `alpha_t = (w_r[t] + w_r[W-1-t]) / 2`, `beta_t = (w_r[t] - w_r[W-1-t]) / 2` (`t < W/2`):
//!
//! `new_r = A + B`, `new_{r'} = A - B`, `A = sum_t alpha_t s_t`, `B = sum_t beta_t d_t`,
//!
//! `W` products for two points instead of `2W`: the folding of a linear-phase FIR filter. The
//! window's sums and differences are made once per coarse point and coordinate and serve all
//! `a^K - 1` new rows. The rounding differs from the direct sums by a few ulps of the window's
//! largest point (as the composite pass already differs from one level at a time); row 0 (the
//! old point, for an interpolatory scheme) is still copied, so interpolation stays bit-exact.
//!
//! A pair of coordinates is one vector, `(x, y)`, of sums or differences, times weights in both
//! lanes; an odd last coordinate is `(s_t, d_t)` times `(alpha_t, beta_t)`, so that every lane
//! is busy in 3D too. The mirrored rows go straight to the output or, where that was faster, to
//! a buffer copied in after the left half ([`mirror_buffered`]).

use super::composite::Composite;
use wide::f64x2;

/// Narrowest window folded. With the 3-point schemes' window of 4 points the direct kernels
/// make a coordinate with 4 products, and a large output is bound by memory, not by them:
/// folding saved nothing measurable (2D ternary 3-point, L = 8, 6.6M points, in wasm: direct
/// 15-19 ms, folded 16-17 ms, on a loaded machine). From 6 points on it pays: binary 4-point,
/// L = 8, direct 0.36 ms, folded 0.24 ms; 3D ternary 5-point, L = 6, 2.2-2.4 ms and 1.5-1.8 ms
/// (output in cache; see [`mirror_buffered`] for one that is not).
pub(super) const MIN_FOLDED_WIDTH: usize = 6;

/// The mirror pairs of a composite rule, folded.
#[derive(Clone, Debug)]
pub(super) struct Folded {
    /// Half the window: the pairs of points `(t, W-1-t)`.
    pub(super) half: usize,
    /// Left rows `1 ..= pairs`, whose mirrors are rows `a^K - 1, a^K - 2, ..`.
    pub(super) pairs: usize,
    /// For rows `1 ..= pairs`, then the middle row `a^K / 2` (its own mirror, `beta = 0`) when
    /// `a^K` is even: `3 half` vectors a row, `alpha_t` in both lanes, `beta_t` in both lanes,
    /// then `(alpha_t, beta_t)` (coordinates in pairs use the first two, an odd last one the third).
    pub(super) weights: Vec<f64x2>,
}

impl Folded {
    /// The folded rule of `padded` (`rows` rows of `width` weights, row 0 first), or `None` unless
    /// row 0 is the identity at the window's left centre (an interpolatory rule), the width is
    /// even and at least [`MIN_FOLDED_WIDTH`], and every other row `r` is row `rows - r`
    /// backwards, bit for bit.
    pub(super) fn new(padded: &[f64], rows: usize, width: usize) -> Option<Folded> {
        let half = width / 2;
        if width % 2 != 0 || width < MIN_FOLDED_WIDTH || rows < 2 || padded.len() != rows * width {
            return None;
        }
        let row = |r: usize| &padded[r * width..(r + 1) * width];
        let identity = row(0).iter().enumerate().all(|(t, &w)| w == if t + 1 == half { 1.0 } else { 0.0 });
        let mirrored = (1..rows).all(|r| row(r).iter().zip(row(rows - r).iter().rev()).all(|(p, q)| p == q));
        if !identity || !mirrored {
            return None;
        }
        let pairs = (rows - 1) / 2;
        let folded = |r: usize| {
            let u = row(r);
            let alpha: Vec<f64> = (0..half).map(|t| (u[t] + u[width - 1 - t]) * 0.5).collect();
            let beta: Vec<f64> = (0..half).map(|t| (u[t] - u[width - 1 - t]) * 0.5).collect();
            let both = alpha.iter().zip(&beta).map(|(&a, &b)| f64x2::new([a, b]));
            let splats = alpha.iter().chain(&beta).map(|&w| f64x2::splat(w));
            splats.chain(both).collect::<Vec<_>>()
        };
        let middle = (rows % 2 == 0).then_some(rows / 2);
        let weights: Vec<f64x2> = (1..=pairs).chain(middle).flat_map(folded).collect();
        // Huge user coefficients can overflow in `w + w'` where the direct sums stay finite.
        let finite = weights.iter().flat_map(|v| v.to_array()).all(f64::is_finite);
        finite.then_some(Folded { half, pairs, weights })
    }
}

/// Whether a block's mirrored rows (`A - B`, the right half) are made in a buffer of their own
/// and copied in after the left half and the middle row, so that the block is written in one
/// ascending stream of stores, rather than written where they belong, from both ends at once.
/// In wasm the buffer is as fast or faster in every dimension: 3D ternary 5-point, L = 6, the
/// output not in cache, 2.9-3.1 ms against 3.0-3.2 ms for the former passes by coordinate pair
/// through a 64 KiB stage (in cache 2.4 against 2.6 ms); 1D, L = 7, 3.4 against 4.5 ms from both
/// ends; 4D 3.7 against 3.8-4.0 ms. In 2D both ways were as fast on an Intel Xeon host (binary
/// 4-point, L = 8: 0.31-0.34 against 0.33-0.34 ms), and on an AMD Zen 3 host, in turns in one
/// process, the buffer made binary 4-point L = 8 1.12-1.25x and 2D ternary 5-point L = 6
/// 1.19-1.30x as fast (binary 6-point 0.96-1.03x). Also tried on that host and slower
/// (0.75-0.85x): a load of each line of the block two or four blocks ahead of its stores, and
/// whole blocks (one or four) made in a buffer and copied in. Natively, with the whole window in
/// registers, from both ends (3D in cache 1.4 ms, through the buffer 1.7 ms).
pub(super) const fn mirror_buffered() -> bool {
    cfg!(target_arch = "wasm32")
}

/// Writes the `a^K` new points of each coarse `k` in `ks` with the folded rule of `c`.
pub(super) fn interior_folded<const D: usize>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    if mirror_buffered() {
        interior_folded_by::<D, true>(c, f, src, dst, ks)
    } else {
        interior_folded_by::<D, false>(c, f, src, dst, ks)
    }
}

/// [`interior_folded`] with the mirrored rows buffered or not (see [`mirror_buffered`]).
pub(super) fn interior_folded_by<const D: usize, const BUFFERED: bool>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    match f.half {
        3 => folded_blocks::<D, 3, BUFFERED>(c, f, src, dst, ks),
        4 => folded_blocks::<D, 4, BUFFERED>(c, f, src, dst, ks),
        5 => folded_blocks::<D, 5, BUFFERED>(c, f, src, dst, ks),
        _ => folded_blocks::<D, 6, BUFFERED>(c, f, src, dst, ks),
    }
}

/// The window of one coarse point, folded: for the coordinate pairs `(0, 1)`, `(2, 3)` the sums
/// `s_t` and differences `d_t` as vectors over the pair; for an odd last coordinate `(s_t, d_t)`.
struct Window<const H: usize> {
    sums: [[f64x2; 2]; H],
    diffs: [[f64x2; 2]; H],
    odd: [f64x2; H],
}

impl<const H: usize> Window<H> {
    #[inline(always)]
    fn fold<const D: usize>(points: &[f64]) -> Window<H> {
        let p = |t: usize, d: usize| points[t * D + d];
        // Both pair slots exist whatever D is; those past D (never read) repeat the last coordinate.
        let pair = |t: usize, j: usize| f64x2::new([p(t, (2 * j).min(D - 1)), p(t, (2 * j + 1).min(D - 1))]);
        let mirror = |t: usize| 2 * H - 1 - t;
        let at = |t: usize| (p(t, D - 1), p(mirror(t), D - 1));
        Window {
            sums: std::array::from_fn(|t| std::array::from_fn(|j| pair(t, j) + pair(mirror(t), j))),
            diffs: std::array::from_fn(|t| std::array::from_fn(|j| pair(t, j) - pair(mirror(t), j))),
            odd: std::array::from_fn(|t| {
                let (u, v) = at(t);
                f64x2::new([u + v, u - v])
            }),
        }
    }
}

/// Block by block: the window folded once, then the mirror pairs of rows, `A + B` at the left
/// row and `A - B` at its mirror (through one buffer, reused from block to block, when
/// `BUFFERED`).
fn folded_blocks<const D: usize, const H: usize, const BUFFERED: bool>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    if ks.is_empty() {
        return;
    }
    debug_assert_eq!(2 * H, c.width);
    let block = c.rows() * D;
    let mut mirror = vec![0.0; if BUFFERED { f.pairs * D } else { 0 }];
    for (new, k) in dst[ks.start * block..ks.end * block].chunks_exact_mut(block).zip(ks) {
        fold_block::<D, H, BUFFERED>(c, f, src, k, new, &mut mirror);
    }
}

/// The `a^K` new points of coarse `k` into `block`.
#[inline(always)]
fn fold_block<const D: usize, const H: usize, const BUFFERED: bool>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    k: usize,
    block: &mut [f64],
    mirror: &mut [f64],
) {
    let (weights, middle) = f.weights.split_at(f.pairs * 3 * H);
    let first = (k as i64 + c.lo) as usize;
    let window = Window::<H>::fold::<D>(&src[first * D..(first + 2 * H) * D]);
    let (old, new) = block.split_at_mut(D);
    old.copy_from_slice(&src[k * D..(k + 1) * D]);
    let span = f.pairs * D;
    let (left, rest) = new.split_at_mut(span);
    let (centre, right) = rest.split_at_mut(rest.len() - span);
    if BUFFERED {
        fold_rows::<D, H>(&window, (weights, middle), (left, centre, mirror));
        right.copy_from_slice(mirror);
    } else {
        fold_rows::<D, H>(&window, (weights, middle), (left, centre, right));
    }
}

/// Every mirror pair of rows (`left` and `right`, with `weights`), and the middle row (`centre`,
/// with `middle`) if there is one.
#[inline(always)]
fn fold_rows<const D: usize, const H: usize>(
    window: &Window<H>,
    (weights, middle): (&[f64x2], &[f64x2]),
    (left, centre, right): (&mut [f64], &mut [f64], &mut [f64]),
) {
    let rows = left.chunks_exact_mut(D).zip(right.rchunks_exact_mut(D)).zip(weights.chunks_exact(3 * H));
    for ((l, r), w) in rows {
        fold_row::<D, H>(window, w, l, Some(r));
    }
    if !middle.is_empty() {
        fold_row::<D, H>(window, middle, centre, None);
    }
}

/// One mirror pair of rows, coordinate pair by coordinate pair (`2j, 2j+1`, or an odd last one
/// alone): `A + B` into `left`, `A - B` into `mirror` (none for the middle row, its own mirror).
#[inline(always)]
fn fold_row<const D: usize, const H: usize>(
    window: &Window<H>,
    w: &[f64x2],
    left: &mut [f64],
    mut mirror: Option<&mut [f64]>,
) {
    for j in 0..D.div_ceil(2) {
        if 2 * j + 1 < D {
            let (plus, minus) = fold_pair::<H>(w, &window.sums, &window.diffs, j);
            left[2 * j..2 * j + 2].copy_from_slice(&plus);
            if let Some(m) = mirror.as_deref_mut() {
                m[2 * j..2 * j + 2].copy_from_slice(&minus);
            }
        } else {
            let [plus, minus] = fold_odd::<H>(w, &window.odd);
            left[D - 1] = plus;
            if let Some(m) = mirror.as_deref_mut() {
                m[D - 1] = minus;
            }
        }
    }
}

/// `sum_t w[t] v[t]`, one running sum from `t = 0`.
#[inline(always)]
fn dot<const H: usize>(w: &[f64x2], v: &[f64x2; H]) -> f64x2 {
    let mut acc = w[0] * v[0];
    for t in 1..H {
        acc += w[t] * v[t];
    }
    acc
}

/// Two coordinates of a mirror pair of rows (`w`: the row's `3 H` weight vectors): `A + B` of
/// the left row and `A - B` of its mirror, `A = sum_t alpha_t s_t`, `B = sum_t beta_t d_t`.
#[inline(always)]
fn fold_pair<const H: usize>(
    w: &[f64x2],
    sums: &[[f64x2; 2]; H],
    diffs: &[[f64x2; 2]; H],
    j: usize,
) -> ([f64; 2], [f64; 2]) {
    let a = dot::<H>(&w[..H], &std::array::from_fn(|t| sums[t][j]));
    let b = dot::<H>(&w[H..2 * H], &std::array::from_fn(|t| diffs[t][j]));
    ((a + b).to_array(), (a - b).to_array())
}

/// An odd last coordinate of a mirror pair of rows: `(A, B)` in one vector from the
/// `(alpha_t, beta_t)` weights and `(s_t, d_t)` window, then `[A + B, A - B]`.
#[inline(always)]
fn fold_odd<const H: usize>(w: &[f64x2], odd: &[f64x2; H]) -> [f64; 2] {
    let ab = dot(&w[2 * H..3 * H], odd);
    let [a, b] = ab.to_array();
    let swapped = f64x2::new([b, a]);
    [(ab + swapped).to_array()[0], (ab - swapped).to_array()[0]]
}
