//! Hostile input against every public entry point of the core: each call returns a value or a
//! typed error, never panics, and nothing over the point budget is ever produced.
//!
//! The default run is sized for CI; a long run is `PROPTEST_CASES=100000 cargo test --release
//! -p asub --test hostile`.

use asub::{exact_stencil, sum_rule_order, Error, Mask, Refiner, Scheme, Symbol, Topology, MAX_ARITY};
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
