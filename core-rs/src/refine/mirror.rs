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
//! is busy in 3D too. Blocks written in more than one pass are made in a small staging buffer
//! and copied out in order ([`STAGED_VALUES`]); the others go straight to the output.

use super::composite::Composite;
use wide::f64x2;

/// Narrowest window folded. With the 3-point schemes' window of 4 points the direct kernels
/// make a coordinate with 4 products, and a large output is bound by memory, not by them:
/// folding saved nothing measurable (2D ternary 3-point, L = 8, 6.6M points, in wasm: direct
/// 15-19 ms, folded 16-17 ms, on a loaded machine). From 6 points on it pays: binary 4-point,
/// L = 8, direct 0.36 ms, folded 0.24 ms; 3D ternary 5-point, L = 6, 2.2-2.4 ms and 1.5-1.8 ms
/// (output in cache; see [`STAGED_VALUES`] for one that is not).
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

/// How the folded kernel goes over a block's rows: in one pass, all coordinates of a row at once
/// (the whole window in registers, `D H` vectors: fastest natively), or in one pass per pair of
/// coordinates and one for an odd last coordinate (`2 H` vectors: fastest in wasm, whose
/// optimising compiler spilled the 12 vectors of a 3D 5-point window to the stack). 3D ternary
/// 5-point, L = 6, output in cache: in wasm 1.53-1.69 ms in one pass, 1.34-1.47 ms by pairs;
/// natively about 500M and 430M points/s. Both make every coordinate with the same operations in
/// the same order, so the same bits (`kernel_tests` checks both).
pub(super) const PASS_PER_PAIR: bool = cfg!(target_arch = "wasm32");

/// Writes the `a^K` new points of each coarse `k` in `ks` with the folded rule of `c`.
pub(super) fn interior_folded<const D: usize>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    interior_folded_by::<D, PASS_PER_PAIR>(c, f, src, dst, ks)
}

/// [`interior_folded`] with the passes chosen (see [`PASS_PER_PAIR`]).
pub(super) fn interior_folded_by<const D: usize, const BY_PAIR: bool>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    dst: &mut [f64],
    ks: std::ops::Range<usize>,
) {
    match f.half {
        3 => folded_blocks::<D, 3, BY_PAIR>(c, f, src, dst, ks),
        4 => folded_blocks::<D, 4, BY_PAIR>(c, f, src, dst, ks),
        5 => folded_blocks::<D, 5, BY_PAIR>(c, f, src, dst, ks),
        _ => folded_blocks::<D, 6, BY_PAIR>(c, f, src, dst, ks),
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

/// Values made in the staging buffer before they are copied to the output (64 KiB), when the
/// rows are gone over once per coordinate pair and a point has more than two coordinates: each
/// cache line of a block is then written in two passes (the pairs, then the rest), which ran
/// far slower straight into an output that is not in cache than made in the stage and copied
/// out (3D ternary 5-point, L = 6, in wasm: 4.2-4.3 ms straight, 3.1-3.2 ms staged). Where a
/// pass writes every value of a block once (one or two coordinates, or one pass over the rows)
/// the values go straight to the output, which was faster: in wasm the binary 4-point case
/// (L = 8, 4 MB, taking turns with a copy and a fill) 0.31-0.33 ms straight, 0.39 ms staged;
/// natively, repeated back to back, 0.23 and 0.31 ms, and 3D 1.2 and 1.7 ms (taking turns with
/// `npm run bench`'s other contenders, the two were alike within its noise).
const STAGED_VALUES: usize = 8192;

/// Block by block: the window folded once, then the mirror pairs of rows, written as `A + B` at
/// the left row and `A - B` at its mirror, in the passes [`PASS_PER_PAIR`] describes; through the
/// staging buffer when those passes are more than one ([`STAGED_VALUES`]).
fn folded_blocks<const D: usize, const H: usize, const BY_PAIR: bool>(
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
    let out = &mut dst[ks.start * block..ks.end * block];
    if !(BY_PAIR && D > 2) {
        for (new, k) in out.chunks_exact_mut(block).zip(ks) {
            fold_block::<D, H, BY_PAIR>(c, f, src, k, new);
        }
        return;
    }
    let stage_len = (STAGED_VALUES / block).max(1) * block;
    let mut stage = vec![0.0; stage_len];
    let mut k = ks.start;
    for chunk in out.chunks_mut(stage_len) {
        let staged = &mut stage[..chunk.len()];
        for new in staged.chunks_exact_mut(block) {
            fold_block::<D, H, BY_PAIR>(c, f, src, k, new);
            k += 1;
        }
        chunk.copy_from_slice(staged);
    }
}

/// The `a^K` new points of coarse `k` into `block`.
#[inline(always)]
fn fold_block<const D: usize, const H: usize, const BY_PAIR: bool>(
    c: &Composite,
    f: &Folded,
    src: &[f64],
    k: usize,
    block: &mut [f64],
) {
    let (weights, middle) = f.weights.split_at(f.pairs * 3 * H);
    let first = (k as i64 + c.lo) as usize;
    let window = Window::<H>::fold::<D>(&src[first * D..(first + 2 * H) * D]);
    let (old, new) = block.split_at_mut(D);
    old.copy_from_slice(&src[k * D..(k + 1) * D]);
    let span = f.pairs * D;
    let (left, rest) = new.split_at_mut(span);
    let (centre, right) = rest.split_at_mut(rest.len() - span);
    if BY_PAIR {
        for j in 0..D.div_ceil(2) {
            fold_rows::<D, H>(&window, (weights, middle), (left, centre, right), j..j + 1);
        }
    } else {
        fold_rows::<D, H>(&window, (weights, middle), (left, centre, right), 0..D.div_ceil(2));
    }
}

/// The coordinate pairs `pairs` (pair `j` is coordinates `2j, 2j+1`, or the odd last one alone)
/// of every mirror pair of rows (`left` and `right`, with `weights`), and of the middle row
/// (`centre`, with `middle`) if there is one.
#[inline(always)]
fn fold_rows<const D: usize, const H: usize>(
    window: &Window<H>,
    (weights, middle): (&[f64x2], &[f64x2]),
    (left, centre, right): (&mut [f64], &mut [f64], &mut [f64]),
    pairs: std::ops::Range<usize>,
) {
    let rows = left.chunks_exact_mut(D).zip(right.rchunks_exact_mut(D)).zip(weights.chunks_exact(3 * H));
    for ((l, r), w) in rows {
        fold_row::<D, H>(window, w, pairs.clone(), l, Some(r));
    }
    if !middle.is_empty() {
        fold_row::<D, H>(window, middle, pairs, centre, None);
    }
}

/// The coordinate pairs `pairs` of one mirror pair of rows: `A + B` into `left`, `A - B` into
/// `mirror` (none for the middle row, its own mirror).
#[inline(always)]
fn fold_row<const D: usize, const H: usize>(
    window: &Window<H>,
    w: &[f64x2],
    pairs: std::ops::Range<usize>,
    left: &mut [f64],
    mut mirror: Option<&mut [f64]>,
) {
    for j in pairs {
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
