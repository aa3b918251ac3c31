use super::*;
use crate::rational::rational_to_f64;
use crate::{ParametricMask, Scheme};

/// Phantom points needed at each end for every level: `ceil(w / 2) - 1` (module documentation).
fn phantoms(mask: &Mask) -> usize {
    let spread = (mask.last() - mask.first()) as u64;
    let twice_a_minus_1 = 2 * u64::from(mask.arity() - 1);
    (spread.div_ceil(twice_a_minus_1) as usize).saturating_sub(1)
}

/// The coarse polyline with `e` phantoms at each end (point-major, `dim` coordinates), the
/// extrapolation weights rounded once to `f64`.
fn extend(coords: &[f64], dim: usize, degree: usize, e: usize) -> Vec<f64> {
    let n = coords.len() / dim;
    let point = |k: usize| &coords[k * dim..(k + 1) * dim];
    let phantom = |j: usize, nearest: &dyn Fn(usize) -> usize| {
        let weights: Vec<f64> = phantom_weights(degree, j).iter().map(rational_to_f64).collect();
        (0..dim)
            .map(|d| weights.iter().enumerate().map(|(i, w)| w * point(nearest(i))[d]).sum::<f64>())
            .collect::<Vec<f64>>()
    };
    let mut out = Vec::with_capacity((n + 2 * e) * dim);
    for j in (1..=e).rev() {
        out.extend(phantom(j, &|i| i));
    }
    out.extend_from_slice(coords);
    for j in 1..=e {
        out.extend(phantom(j, &|i| n - 1 - i));
    }
    out
}

/// The reference: the open polyline `coords` refined `levels` times with `mask` and the
/// phantom ends, level by level and point by point.
///
/// Errors: fewer than 2 points, a ragged buffer, or a window that does not fit in memory.
pub(super) fn refine_open(mask: &Mask, coords: &[f64], dim: usize, levels: u32) -> Result<Vec<f64>> {
    if dim == 0 || coords.len() % dim != 0 {
        return Err(Error::RaggedBuffer { len: coords.len(), dim });
    }
    let n = coords.len() / dim;
    if n < 2 {
        return Err(Error::TooFewPoints { got: n, needed: 2, closed: false });
    }
    let e = phantoms(mask);
    let mut points = extend(coords, dim, end_degree(mask, n), e);
    // Absolute index of points[0]; the valid range shrinks by the mask's reach each level.
    let (a, k_min, k_max) = (i128::from(mask.arity()), i128::from(mask.first()), i128::from(mask.last()));
    let (mut lo, mut hi) = (-(e as i128), (n - 1 + e) as i128);
    let p = mask.coefficients_f64();
    for _ in 0..levels {
        // Point i reads j from ceil((i - k_max)/a) to floor((i - k_min)/a): all in lo..=hi.
        let (next_lo, next_hi) = (a * lo + k_max - (a - 1), a * hi + k_min + (a - 1));
        let count = usize::try_from(next_hi - next_lo + 1).map_err(|_| too_many())?;
        let mut next = vec![0.0; count.checked_mul(dim).ok_or_else(too_many)?];
        for (slot, i) in next.chunks_exact_mut(dim).zip(next_lo..) {
            // j with k_min <= i - a j <= k_max.
            for j in ceil_div(i - k_max, a)..=floor_div(i - k_min, a) {
                let w = p[(i - a * j - k_min) as usize];
                let src = &points[(j - lo) as usize * dim..][..dim];
                for (s, x) in slot.iter_mut().zip(src) {
                    *s += w * x;
                }
            }
        }
        (points, lo, hi) = (next, next_lo, next_hi);
    }
    let (start, count) = window(mask, n, levels).ok_or_else(too_many)?;
    let offset = usize::try_from(start - lo).map_err(|_| too_many())?;
    let count = usize::try_from(count).map_err(|_| too_many())?;
    Ok(points[offset * dim..(offset + count) * dim].to_vec())
}

fn user(a: u32, text: &str) -> Mask {
    ParametricMask::parse(a, text, None).unwrap().at(None).unwrap().mask
}

fn poly(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci)
}

/// The bi-infinite refinement of `f` sampled on many integers, at the window's indices.
fn bi_infinite(mask: &Mask, f: impl Fn(f64) -> f64, n: usize, levels: u32) -> Vec<f64> {
    let margin = 40usize;
    let samples: Vec<f64> = (0..n + 2 * margin).map(|k| f(k as f64 - margin as f64)).collect();
    // Refine the long open polyline with generous phantoms, then re-index: coarse k -> k - margin.
    let long = refine_open(mask, &samples, 1, levels).unwrap();
    let (start, count) = window(mask, n, levels).unwrap();
    let (long_start, _) = window(mask, n + 2 * margin, levels).unwrap();
    let shift = (start + (margin as i128) * i128::from(mask.arity()).pow(levels) - long_start) as usize;
    long[shift..shift + count as usize].to_vec()
}

fn masks() -> Vec<Mask> {
    vec![
        user(2, "1/4, 3/4, 3/4, 1/4"),
        user(2, "1/8, 1/2, 3/4, 1/2, 1/8"),
        user(3, "1/27, 4/27, 10/27, 16/27, 19/27, 16/27, 10/27, 4/27, 1/27"),
        user(2, "-1/16, 0, 9/16, 1, 9/16, 0, -1/16"),
        user(2, "0.68301270189221932, 1.1830127018922193, 0.31698729810778068, -0.18301270189221932"),
        Mask::from_scheme(&Scheme::new(5, 3).unwrap()),
        Mask::from_scheme(&Scheme::new(6, 4).unwrap()),
        Mask::from_scheme(&Scheme::new(3, 5).unwrap()),
    ]
}

#[test]
fn windows_and_phantom_counts() {
    let four = user(2, "-1/16, 0, 9/16, 1, 9/16, 0, -1/16");
    assert_eq!(phantoms(&four), 2);
    assert_eq!(window(&four, 5, 2), Some((0, 17)));
    let chaikin = user(2, "1/4, 3/4, 3/4, 1/4");
    assert_eq!(phantoms(&chaikin), 1);
    // s_1 = 1/2: points at parameters 1/4, 3/4, ...; (n - 1) a^L of them.
    assert_eq!(window(&chaikin, 5, 1), Some((1, 8)));
    assert_eq!(window(&chaikin, 5, 3), Some((4, 32)));
    assert_eq!(phantoms(&user(2, "2")), 0);
    assert_eq!(phantom_weights(2, 1), phantom_weights(2, 1));
    // The quadratic through 0, 1, 2 at -1: 3 P0 - 3 P1 + P2.
    let w: Vec<String> = phantom_weights(2, 1).iter().map(ToString::to_string).collect();
    assert_eq!(w, ["3", "-3", "1"]);
}

/// Samples of a polynomial of degree <= d are refined as if the polyline went on for ever.
#[test]
fn polynomial_generation_holds_up_to_the_ends() {
    for mask in masks() {
        let d = end_degree(&mask, 30);
        let c = [0.7, -1.3, 0.45, 0.21, -0.033, 0.004, -0.0003];
        for degree in 0..=d.min(6) {
            let f = |t: f64| poly(&c[..=degree], t / 4.0);
            for n in [d + 1, d + 3, 12] {
                let pts: Vec<f64> = (0..n).map(|k| f(k as f64)).collect();
                for levels in 1..=3 {
                    let open = refine_open(&mask, &pts, 1, levels).unwrap();
                    let reference = bi_infinite(&mask, f, n, levels);
                    assert_eq!(open.len(), reference.len());
                    for (i, (x, y)) in open.iter().zip(&reference).enumerate() {
                        assert!(
                            (x - y).abs() < 1e-9,
                            "{:?} degree {degree} n {n} L {levels} i {i}: {x} vs {y}",
                            mask.coefficients_f64()
                        );
                    }
                }
            }
        }
    }
}

/// Interpolatory masks reproduce: the window's point i of level L is f(i / a^L), ends included.
#[test]
fn reproduction_and_interpolation_at_the_ends() {
    for (n_pts, a) in [(4u32, 2u32), (6, 2), (3, 3), (5, 3), (4, 3)] {
        let mask = Mask::from_scheme(&Scheme::new(n_pts, a).unwrap());
        let c = [0.3, -0.8, 0.5, 0.12, -0.07, 0.01];
        let f = |t: f64| poly(&c[..n_pts as usize], t / 3.0);
        let pts: Vec<f64> = (0..9).map(|k| f(k as f64)).collect();
        let out = refine_open(&mask, &pts, 1, 3).unwrap();
        let scale = f64::from(a).powi(3);
        assert_eq!(out.len(), 8 * scale as usize + 1);
        for (i, y) in out.iter().enumerate() {
            assert!((y - f(i as f64 / scale)).abs() < 1e-10, "N={n_pts} a={a} i={i}");
        }
        assert_eq!(out[0], pts[0]);
        assert_eq!(out[out.len() - 1], pts[8]);
    }
}

/// At level 1 the family's masks with phantom ends give the family's one-sided Lagrange ends.
#[test]
fn family_masks_match_the_lagrange_ends_at_level_one() {
    for n_pts in 2..=12u32 {
        for a in [2u32, 3, 4, 5] {
            let Ok(s) = Scheme::new(n_pts, a) else { continue };
            let mask = Mask::from_scheme(&s);
            let pts: Vec<f64> = (0..n_pts as usize + 4).map(|i| ((i * i) as f64 * 0.37).sin()).collect();
            let family = Refiner::new(&s).refine(&pts, 1, 1, Topology::Open).unwrap();
            let phantom = refine_open(&mask, &pts, 1, 1).unwrap();
            assert_eq!(family.len(), phantom.len());
            for (i, (x, y)) in family.iter().zip(&phantom).enumerate() {
                assert!((x - y).abs() < 1e-9, "N={n_pts} a={a} i={i}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn exact_end_stencils_agree_with_the_refinement() {
    for mask in masks() {
        for n in [2usize, 3, 7] {
            let pts: Vec<f64> = (0..n).map(|i| ((i * i) as f64 * 0.37).cos()).collect();
            let out = refine_open(&mask, &pts, 1, 1).unwrap();
            for (i, y) in out.iter().enumerate() {
                let (indices, weights) = open_stencil(&mask, n, i).unwrap();
                let sum: f64 = indices.iter().zip(&weights).map(|(&k, w)| rational_to_f64(w) * pts[k]).sum();
                assert!((sum - y).abs() < 1e-12, "n={n} i={i}");
                // An affine combination: the weights sum to 1.
                assert_eq!(weights.iter().sum::<BigRational>(), BigRational::from_integer(1.into()));
            }
            assert!(open_stencil(&mask, n, out.len()).is_err());
        }
    }
}

#[test]
fn chaikin_open_curve_is_the_limit_of_the_extended_polygon() {
    // Quadratic phantoms (Chaikin generates quadratics): P_{-1} = 3 P0 - 3 P1 + P2, and the
    // curve's end is the quadratic B-spline's value there, (P_{-1} + 6 P0 + P1) / 8.
    let chaikin = user(2, "1/4, 3/4, 3/4, 1/4");
    assert_eq!(end_degree(&chaikin, 5), 2);
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    let out = refine_open(&chaikin, &pts, 2, 10).unwrap();
    assert_eq!(out.len(), 2 * 2 * 1024);
    let end = [(9.0 * 0.0 - 2.0 * 1.0 + 1.0) / 8.0, (9.0 * 0.0 - 2.0 * 0.0 + 1.0) / 8.0];
    assert!((out[0] - end[0]).hypot(out[1] - end[1]) < 1e-3, "{} {}", out[0], out[1]);
    // With linear phantoms instead the curve would end at P0 (the classical choice for
    // B-splines); the refinement with the generation degree keeps quadratics exact.
    let w = phantom_weights(1, 1);
    assert_eq!(w, [BigRational::from_integer(2.into()), BigRational::from_integer((-1).into())]);
}

/// The refiner (kernels, composite passes, planned phantoms) makes the reference's points.
/// Masks whose taps lie all to one side of their point: the blocks' windows do not contain them.
fn shifted_masks() -> Vec<Mask> {
    vec![
        Mask::parse(6, &["6"], Some(-1)).unwrap(),
        Mask::parse(2, &["1/2", "1", "1/2"], Some(2)).unwrap(),
        Mask::parse(3, &["1/3", "2/3", "1", "2/3", "1/3"], Some(-7)).unwrap(),
    ]
}

#[test]
fn the_refiner_makes_the_reference_points() {
    for mask in masks().into_iter().chain(shifted_masks()) {
        for composite in [true, false] {
            let r = Refiner::from_mask(&mask).with_composite_levels(composite);
            for (n, dim) in [(2usize, 2usize), (3, 1), (5, 3), (11, 2), (4, 4)] {
                let pts: Vec<f64> = (0..n * dim).map(|i| ((i * i) as f64 * 0.37).sin() * 3.0).collect();
                for levels in 0..=4 {
                    let fast = r.refine(&pts, dim, levels, Topology::Open).unwrap();
                    let slow = refine_open(&mask, &pts, dim, levels).unwrap();
                    assert_eq!(fast.len(), slow.len(), "n={n} L={levels}");
                    assert_eq!(fast.len() / dim, r.output_count(n, levels, Topology::Open).unwrap() as usize);
                    for (x, y) in fast.iter().zip(&slow) {
                        assert!(
                            (x - y).abs() < 1e-11,
                            "{:?} n={n} dim={dim} L={levels}: {x} vs {y}",
                            mask.coefficients_f64()
                        );
                    }
                }
            }
        }
    }
    // A workspace keeps the window's margin out of view.
    let mask = &masks()[0];
    let r = Refiner::from_mask(mask);
    let mut ws = Workspace::new();
    let pts = [0.0, 0.0, 1.0, 0.0, 1.0, 1.0];
    let view = r.refine_with(&mut ws, &pts, 2, 3, Topology::Open).unwrap().to_vec();
    assert_eq!(view, r.refine(&pts, 2, 3, Topology::Open).unwrap());
    assert_eq!(ws.as_ptr(), r.refine_with(&mut ws, &pts, 2, 3, Topology::Open).unwrap().as_ptr());
}
