//! Tests of refinement: counts, errors, exact interpolation, reproduction, the composite pass.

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
    assert_eq!(r.refine_closed(&SQUARE, 0, 1), Err(Error::UnsupportedDimension { dim: 0, max: MAX_DIM }));
    assert_eq!(r.refine_closed(&SQUARE, 5, 1), Err(Error::UnsupportedDimension { dim: 5, max: MAX_DIM }));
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

/// The 5-point rules read 7 points of their 8-point window in two segments (the left and the
/// right half of the interval); the 3-point and 4-point rules need their whole window.
#[test]
fn composite_windows_are_trimmed_to_the_nonzero_taps() {
    let shape = |n, a| {
        let r = refiner(n, a);
        let c = r.composites().last().cloned().expect("a composite rule");
        // The segments cover the rows in order, the second one shifted to the window's end.
        let mut next = 0;
        for s in &c.segments {
            assert_eq!((s.first_row, s.shift == 0), (next, next == 0), "N={n} a={a}");
            assert!(s.shift + c.taps == c.width || s.shift == 0);
            next += s.rows;
        }
        assert_eq!(next, c.rows());
        (c.width, c.taps, c.segments.len())
    };
    assert_eq!(shape(5, 3), (8, 7, 2));
    assert_eq!(shape(3, 3), (4, 4, 1));
    assert_eq!(shape(4, 2), (6, 6, 1));
    // Every weight left out is zero.
    for (n, a) in [(5u32, 3u32), (5, 5), (7, 3), (6, 2), (3, 7)] {
        let r = refiner(n, a);
        for c in r.composites() {
            for (row, stencil) in c.stencils.rows.iter().enumerate() {
                let seg = c.segments.iter().find(|s| (s.first_row..s.first_row + s.rows).contains(&row)).unwrap();
                let start = c.lo + seg.shift as i64;
                let inside = |j: i64| (start..start + c.taps as i64).contains(&j);
                let offsets = (stencil.offset..).zip(&stencil.weights);
                assert!(offsets.filter(|(_, w)| **w != 0.0).all(|(j, _)| inside(j)), "N={n} a={a} row {row}");
            }
        }
    }
}

#[test]
fn composite_rules_exist_where_they_pay() {
    let levels = |n, a| refiner(n, a).composites().iter().map(|c| (c.levels, c.rows(), c.width)).collect::<Vec<_>>();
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
    let wild = Mask::new(2, -1, vec![big.clone().into(), num_bigint::BigInt::from(2).into(), (-big).into()]).unwrap();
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
    assert!(e.to_string().contains("overflow") && e.to_string().contains("scale the points down"), "{e}");
    // A mask that grows the points by 1e300 a level is named as the cause, in a short message (its
    // growth was printed as a 300-digit integer).
    let big = num_bigint::BigInt::from(10).pow(300);
    let wild = Mask::new(2, -1, vec![big.clone().into(), num_bigint::BigInt::from(2).into(), (-big).into()]).unwrap();
    let e = Refiner::from_mask(&wild).refine_closed(&SQUARE, 2, 2).unwrap_err().to_string();
    assert!(e.contains("grow them by 2.000e300") && e.contains("the mask's weights are too large"), "{e}");
    assert!(e.len() < 200, "{e}");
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
fn the_end_rules_bound_is_made_at_the_first_open_request() {
    // `N a` one-sided Lagrange rows: 30 ms of a page's task at 12 points, a = 1000, for closed curves
    // that never use them.
    let r = refiner(12, 1000);
    let pts: Vec<f64> = (0..24).map(f64::from).collect();
    r.refine_closed(&pts, 2, 1).unwrap();
    assert!(r.end_growth.get().is_none());
    r.refine_open(&pts, 2, 1).unwrap();
    let made = *r.end_growth.get().expect("made by the open request");
    assert_eq!(made, end_growth(12, 1000));
    assert!(made > 1.0);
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

/// Memory the allocator cannot give, within every limit, is a refusal and leaves the workspace as
/// it was: growing the buffers level by level aborted (in wasm, a trap that broke the module's
/// objects once other results held its 4 GiB). Here 4 * 3^36 2D points pass both limits, and
/// their 9.6e18 bytes are more than any allocation may be (`isize::MAX`).
#[test]
fn memory_the_allocator_cannot_give_is_refused() {
    let r = refiner(3, 3).with_budget(u64::MAX).with_memory_limit(u64::MAX);
    let mut workspace = Workspace::new();
    let e = r.refine_with(&mut workspace, &SQUARE, 2, 36, Topology::Closed).unwrap_err();
    assert!(matches!(e, Error::OutOfMemory { requested } if requested == 16 * 4 * 3u128.pow(36)), "{e:?}");
    assert!(e.to_string().contains("held by other results"), "{e}");
    assert_eq!(workspace.bytes(), 0, "a refused request keeps nothing");
    assert_eq!(r.refine_with(&mut workspace, &SQUARE, 2, 2, Topology::Closed).unwrap().len(), 2 * 36);
    // The buffers are made at the sizes the passes write: one composite pass (3^2 rows) needs no
    // second buffer, where growing it level by level doubled capacities.
    let held = workspace.bytes();
    assert_eq!(held, 8 * 2 * 36, "{held}");
}

/// Whatever the point budget says, a request whose buffers pass the memory limit is refused
/// before anything is allocated; the estimate covers what the refinement really allocates.
#[test]
fn memory_is_checked_before_allocating() {
    let unlimited = refiner(3, 3).with_budget(u64::MAX);
    let e = unlimited.refine_closed(&SQUARE, 2, 20).unwrap_err();
    assert!(matches!(e, Error::OverMemory { requested: Some(_), limit: DEFAULT_MEMORY_LIMIT }), "{e:?}");
    assert!(e.to_string().starts_with("refusing to allocate "), "{e}");
    let needed = unlimited.memory_needed(4, 2, 5, Topology::Closed).unwrap();
    assert_eq!(needed, 8 * 2 * (4 * 243 + 4 * 81));
    let tight = refiner(3, 3).with_memory_limit(needed as u64);
    assert!(tight.refine_closed(&SQUARE, 2, 5).is_ok());
    assert!(matches!(tight.refine_closed(&SQUARE, 2, 6), Err(Error::OverMemory { .. })));
    for (topology, levels) in [(Topology::Closed, 6), (Topology::Open, 6), (Topology::Open, 1)] {
        let r = refiner(5, 3);
        let pts: Vec<f64> = (0..30).map(|i| f64::from(i).sin()).collect();
        let mut ws = Workspace::new();
        r.refine_with(&mut ws, &pts, 3, levels, topology).unwrap();
        let needed = r.memory_needed(10, 3, levels, topology).unwrap();
        assert!(ws.bytes() as u128 <= needed + 64, "{topology:?} {levels}: {} > {needed}", ws.bytes());
    }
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

/// A closed polygon has no first point: starting it `s` points later starts its refinement `s a^L`
/// points later, bit for bit. The points near the wrap go through the same kernels as the others
/// (on a copy laid out without the wrap), so no point depends on where the polygon was cut, in
/// one level at a time and in the composite passes alike, and for polygons shorter than the
/// window (which wrap more than once).
#[test]
fn closed_refinement_does_not_depend_on_the_first_point() {
    let user = crate::mask::Mask::new(
        2,
        -1,
        [1, 3, 3, 1].map(|c| num_rational::BigRational::new(c.into(), 4.into())).to_vec(),
    );
    let mut refiners: Vec<(String, Refiner)> = [(4, 2), (5, 3), (3, 3), (6, 2), (3, 5)]
        .into_iter()
        .flat_map(|(n, a)| {
            [true, false].map(|c| (format!("N={n} a={a} composite {c}"), refiner(n, a).with_composite_levels(c)))
        })
        .collect();
    refiners.push(("cubic B-spline".to_string(), Refiner::from_mask(&user.unwrap())));
    for (label, r) in &refiners {
        for (count, dim, levels) in [(3, 2, 4), (5, 3, 3), (12, 2, 5), (40, 1, 6), (9, 4, 3)] {
            let pts: Vec<f64> = (0..count * dim).map(|i| (i as f64 * 0.77).sin() * 3.0 + 0.1).collect();
            let out = r.refine_closed(&pts, dim, levels).unwrap();
            let per = out.len() / count;
            for s in 1..count {
                let turned = [&pts[s * dim..], &pts[..s * dim]].concat();
                let got = r.refine_closed(&turned, dim, levels).unwrap();
                let want = [&out[s * per..], &out[..s * per]].concat();
                let differs = want.iter().zip(&got).position(|(p, q)| p.to_bits() != q.to_bits());
                assert_eq!(differs, None, "{label}: {count} points of dim {dim}, L = {levels}, shifted by {s}");
            }
        }
    }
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
