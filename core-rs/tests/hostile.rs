//! Hostile input against every public entry point of the core: each call returns a value or a
//! typed error, never panics, and nothing over the point budget is ever produced.
//!
//! The default run is sized for CI; a long run is `PROPTEST_CASES=100000 cargo test --release
//! -p asub --test hostile`.

use asub::{
    exact_mask_stencil, exact_stencil, sum_rule_order, Error, ExactStencil, Mask, Refiner, Scheme, Symbol, Topology,
    MAX_ARITY,
};
use num_rational::BigRational;
use proptest::prelude::*;

/// Coordinates from the nasty corners of f64 as well as ordinary ones.
fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e3f64..1e3,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(5e-324),
        1 => Just(-2.2e-308),
        1 => Just(1e300),
        1 => Just(-1.7e308),
        1 => Just(0.0),
        1 => Just(-0.0),
    ]
}

fn topology() -> impl Strategy<Value = Topology> {
    prop_oneof![Just(Topology::Closed), Just(Topology::Open)]
}

/// 300 cases per property by default (CI); `PROPTEST_CASES` sets more for a long run.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(300)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn refine_never_panics_and_respects_the_budget(
        points in 0u32..14,
        arity in prop_oneof![8 => 0u32..30, 1 => 0u32..1000],
        levels in 0u32..30,
        dim in 0usize..8,
        coords in prop::collection::vec(coordinate(), 0..40),
        topology in topology(),
        budget in prop_oneof![Just(asub::DEFAULT_BUDGET), 0u64..5000],
    ) {
        let scheme = match Scheme::new(points, arity) {
            Ok(s) => s,
            Err(e) => {
                let typed = matches!(
                    e,
                    Error::UnsupportedPoints { .. } | Error::UnsupportedArity { .. } | Error::EvenArityOddPoints { .. }
                );
                prop_assert!(typed, "unexpected error {:?}", e);
                return Ok(());
            }
        };
        let refiner = Refiner::new(&scheme).with_budget(budget);
        match refiner.refine(&coords, dim, levels, topology) {
            Ok(out) => {
                prop_assert!(dim >= 1 && coords.len() % dim == 0);
                prop_assert!((out.len() / dim) as u64 <= budget);
                prop_assert!(coords.iter().all(|c| c.is_finite()));
                prop_assert!(out.iter().all(|c| c.is_finite()), "finite input gave non-finite output");
                let n = coords.len() / dim;
                prop_assert_eq!(Some((out.len() / dim) as u128), refiner.output_count(n, levels, topology));
            }
            Err(e) => {
                // Every error has a one-line message.
                let msg = e.to_string();
                prop_assert!(!msg.is_empty() && !msg.contains('\n'));
            }
        }
    }

    #[test]
    fn exact_stencil_never_panics(
        points in 2u32..13, arity in 2u32..40, n in 0usize..50, i in 0usize..2000, topology in topology(),
    ) {
        if let Ok(scheme) = Scheme::new(points, arity) {
            if let Ok(st) = exact_stencil(&scheme, n, i, topology) {
                prop_assert_eq!(st.indices.len(), st.weights.len());
                prop_assert!(st.indices.iter().all(|&j| j < n));
                // Weights of an interpolatory rule sum to one.
                prop_assert_eq!(st.weights.iter().sum::<BigRational>(), BigRational::from_integer(1.into()));
            }
        }
    }

    #[test]
    fn stencils_of_any_size_never_panic(
        points in 2u32..13,
        arity in prop_oneof![4 => 2u32..12, 1 => 12u32..=MAX_ARITY],
        n in coarse_count(),
        index in refined_index(),
        topology in topology(),
    ) {
        if let Ok(scheme) = Scheme::new(points, arity) {
            let refiner = Refiner::new(&scheme);
            let i = index.resolve(refiner.output_count(n, 1, topology));
            let stencil = exact_stencil(&scheme, n, i, topology);
            prop_assert!(stencil_holds(stencil, n, i, &refiner, topology, true), "{n} {i}");
        }
    }

    #[test]
    fn mask_stencils_of_any_size_never_panic(
        mask in prop::sample::select(masks()),
        n in coarse_count(),
        index in refined_index(),
        topology in topology(),
    ) {
        let refiner = Refiner::from_mask(&mask);
        let i = index.resolve(refiner.output_count(n, 1, topology));
        let stencil = exact_mask_stencil(&mask, n, i, topology);
        let constants = sum_rule_order(&mask) >= 1;
        prop_assert!(stencil_holds(stencil, n, i, &refiner, topology, constants), "{mask:?} {n} {i}");
    }

    #[test]
    fn user_masks_never_panic(
        arity in 0u32..50,
        first in -100i64..100,
        coefficients in prop::collection::vec("-?[0-9]{0,4}(/[0-9]{1,3})?|[a-z.]{1,3}|1e[0-9]{1,4}", 0..30),
    ) {
        if let Ok(mask) = Mask::parse(arity, &coefficients, Some(first)) {
            let order = sum_rule_order(&mask);
            let symbol = Symbol::factor(&mask, order);
            prop_assert!(symbol.is_ok());
            let not_divisible = Err(Error::NotDivisible { power: order + 1, divides: order });
            prop_assert_eq!(Symbol::factor(&mask, order + 1), not_divisible);
            let _ = (mask.support(), mask.is_interpolatory(), mask.is_symmetric());
            let refiner = Refiner::from_mask(&mask);
            let r = refiner.refine(&[0.0, 1.0, 0.5], 1, 3, Topology::Closed);
            let fine = r.is_ok() || matches!(r, Err(Error::OutOfRange { .. }) | Err(Error::OverBudget { .. }));
            prop_assert!(fine, "unexpected {:?}", r);
            // Open polylines get phantom ends: points or a typed error, never a panic.
            let open = open_refinements(&refiner);
            prop_assert!(open.is_ok(), "unexpected {:?}", open);
        }
    }

    #[test]
    fn parsing_coefficients_never_panics(text in "\\PC{0,60}", arity in 0u32..5, first in prop::option::of(-3i64..3)) {
        match Mask::parse(arity, &[text.as_str()], first) {
            Ok(mask) => prop_assert_eq!(mask.coefficients().len(), 1),
            Err(e) => prop_assert!(!e.to_string().contains('\n')),
        }
    }
}

/// The largest exact masks: N = 11 at arity 1001 works, exactly.
#[test]
fn largest_arity_with_eleven_points_is_exact() {
    let scheme = Scheme::new(11, 1001).unwrap();
    let mask = Mask::from_scheme(&scheme);
    assert_eq!(mask.coefficients().len(), 11 * 1001);
    assert!(mask.is_interpolatory() && mask.is_symmetric());
    assert_eq!(sum_rule_order(&mask), 11);
    assert_eq!(Scheme::new(11, 1002).unwrap_err(), Error::UnsupportedArity { arity: 1002, max: MAX_ARITY });
}

/// Three open points refined 0 to 3 levels: the points the output count promises, or a typed
/// refusal; the first other outcome is returned.
fn open_refinements(refiner: &Refiner) -> Result<(), (u32, asub::Result<Vec<f64>>)> {
    for levels in 0..4 {
        let r = refiner.refine(&[0.0, 1.0, 0.25], 1, levels, Topology::Open);
        let fine = match &r {
            Ok(out) => Some(out.len() as u128) == refiner.output_count(3, levels, Topology::Open),
            Err(e) => matches!(e, Error::OutOfRange { .. } | Error::OverBudget { .. }),
        };
        if !fine {
            return Err((levels, r));
        }
    }
    Ok(())
}

/// Found by `user_masks_never_panic`: a one-tap mask whose tap lies left of its own coarse point
/// (`arity 6`, `first = -1`) planned open refinements whose blocks started after their source,
/// and the block offset wrapped below zero ("attempt to multiply with overflow" in phantom.rs).
#[test]
fn a_one_tap_mask_left_of_its_point_refines_open_polylines() {
    let mask = Mask::parse(6, &["6"], Some(-1)).unwrap();
    assert_eq!(open_refinements(&Refiner::from_mask(&mask)), Ok(()));
}

/// Coarse counts from none to the largest `usize`: small ones, wasm32's `u32::MAX`, and beyond.
fn coarse_count() -> impl Strategy<Value = usize> {
    prop_oneof![
        4 => 0usize..40,
        1 => Just(30_000_000usize),
        1 => Just(100_000_000usize),
        1 => Just(u32::MAX as usize),
        1 => Just(usize::MAX),
        1 => any::<usize>(),
    ]
}

/// A refined point index: counted from the start, from the end of the level (where the stencils
/// of huge polylines meet their right end), or anywhere.
#[derive(Clone, Copy, Debug)]
enum Index {
    Start(usize),
    End(usize),
    Any(usize),
}

impl Index {
    /// The index in a level of `count` points (`None`: more than 128 bits).
    fn resolve(self, count: Option<u128>) -> usize {
        match self {
            Index::Start(i) | Index::Any(i) => i,
            Index::End(back) => count
                .and_then(|c| c.checked_sub(1 + back as u128))
                .and_then(|i| usize::try_from(i).ok())
                .unwrap_or(usize::MAX),
        }
    }
}

fn refined_index() -> impl Strategy<Value = Index> {
    prop_oneof![
        3 => (0usize..100).prop_map(Index::Start),
        3 => (0usize..4).prop_map(Index::End),
        1 => any::<usize>().prop_map(Index::Any),
    ]
}

/// Masks of every kind for the stencils: Chaikin's, the 4-point tension mask, a one-tap mask
/// left of its point (which has no sum rule: some of its points have no taps), a mask with an
/// integer centre off 0, a wide ternary B-spline.
fn masks() -> Vec<Mask> {
    let parse = |a: u32, text: &str, first: Option<i64>| Mask::parse(a, &text.split(',').collect::<Vec<_>>(), first);
    vec![
        parse(2, "1/4,3/4,3/4,1/4", Some(-1)).unwrap(),
        parse(2, "-1/16,0,9/16,1,9/16,0,-1/16", None).unwrap(),
        parse(6, "6", Some(-1)).unwrap(),
        parse(2, "1/2,1,1/2", Some(0)).unwrap(),
        Mask::new(3, -4, asub::b_spline_coefficients(3, 4).unwrap()).unwrap(),
    ]
}

/// What a stencil of `i` among one level of `n` coarse points must be: indices into the polyline
/// with their weights, summing to 1 for a rule that reproduces `constants`, for exactly the
/// indices the level has; otherwise a one-line error, never a panic.
fn stencil_holds(
    stencil: asub::Result<ExactStencil>,
    n: usize,
    i: usize,
    refiner: &Refiner,
    t: Topology,
    constants: bool,
) -> bool {
    let in_level = n >= t.min_points() && refiner.output_count(n, 1, t).is_some_and(|c| (i as u128) < c);
    match stencil {
        Ok(st) => {
            let one = BigRational::from_integer(1.into());
            in_level
                && st.indices.len() == st.weights.len()
                && st.indices.iter().all(|&j| j < n)
                && (!constants || st.weights.iter().sum::<BigRational>() == one)
        }
        Err(e) => !in_level && !e.to_string().contains('\n'),
    }
}

/// The stencils of a polyline of `10^8` (or `2^64 - 1`) points are those of a short one,
/// shifted at the right end: their work does not depend on the count (a stencil of `10^8` open
/// points held 10^8 exact weights, 917 MB in wasm for 3e7, and trapped at 10^8).
#[test]
fn stencils_of_huge_polylines_are_those_of_short_ones() {
    let shifted = |st: ExactStencil, by: usize| ExactStencil {
        indices: st.indices.iter().map(|&j| j + by).collect(),
        weights: st.weights,
    };
    let family = Scheme::new(4, 2).unwrap();
    // The last: a level whose indices end past usize, of which only the start can be asked for.
    for big in [100_000_000usize, u32::MAX as usize, usize::MAX / 1024, usize::MAX] {
        for mask in masks() {
            let a = mask.arity() as usize;
            let (small, count) = (12usize, |n: usize| Refiner::from_mask(&mask).output_count(n, 1, Topology::Open));
            for i in 0..3 * a {
                let head = exact_mask_stencil(&mask, small, i, Topology::Open).unwrap();
                assert_eq!(exact_mask_stencil(&mask, big, i, Topology::Open).unwrap(), head, "{mask:?} {i}");
                let Ok(last) = usize::try_from(count(big).unwrap() - 1) else { continue };
                let tail = exact_mask_stencil(&mask, small, count(small).unwrap() as usize - 1 - i, Topology::Open);
                let far = exact_mask_stencil(&mask, big, last - i, Topology::Open).unwrap();
                assert_eq!(far, shifted(tail.unwrap(), big - small), "{mask:?} {i} from the end");
                let closed = exact_mask_stencil(&mask, big, a * big - 1 - i, Topology::Closed);
                assert!(closed.unwrap().indices.iter().all(|&j| j < big));
            }
        }
        // The family: "5 with 4294967295 coarse points" was out of range (the count overflowed).
        for topology in [Topology::Open, Topology::Closed] {
            assert_eq!(
                exact_stencil(&family, big, 5, topology).unwrap(),
                exact_stencil(&family, 12, 5, topology).unwrap()
            );
        }
        let Some(last) = (big - 1).checked_mul(2) else { continue };
        assert_eq!(exact_stencil(&family, big, last, Topology::Open).unwrap().indices, [big - 1]);
        let e = exact_stencil(&family, big, last + 1, Topology::Open).unwrap_err().to_string();
        assert!(e.ends_with(&format!("one level makes {} points, 0 to {last}", last as u128 + 1)), "{e}");
    }
}
