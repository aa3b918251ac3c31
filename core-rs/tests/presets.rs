//! Each preset of the library against what its source states, with the certified analysis.

use asub::{b_spline, boundaries, parse_value, presets, smoothness, structure, sweep};
use asub::{Boundary, Mask, ParametricMask, Preset, Scheme, Smoothness};
use num_rational::BigRational;
use num_traits::ToPrimitive;

fn preset(id: &str) -> Preset {
    presets().into_iter().find(|p| p.id == id).unwrap_or_else(|| panic!("no preset {id}"))
}

fn parametric(p: &Preset) -> ParametricMask {
    ParametricMask::parse(p.arity, &p.mask, Some(p.first)).unwrap()
}

fn mask_at(p: &Preset, value: Option<&str>) -> Mask {
    let m = parametric(p);
    let value = value.or(p.parameter.as_ref().map(|q| q.value)).map(|v| parse_value("value", v).unwrap());
    m.at(value.as_ref()).unwrap().mask
}

fn analysed(p: &Preset, value: Option<&str>) -> Smoothness {
    smoothness(&mask_at(p, value)).unwrap()
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(n.into(), d.into())
}

#[test]
fn chaikin_is_the_quadratic_b_spline() {
    let s = analysed(&preset("chaikin"), None);
    assert!(s.holder.lower <= 2.0 && 2.0 <= s.holder.upper && s.holder.tightness() < 1e-9, "{:?}", s.holder);
    assert!((s.sobolev.unwrap() - 2.5).abs() < 1e-9);
    assert_eq!(s.class(), "C^1, not C^2");
}

#[test]
fn b_splines_of_any_degree_and_arity() {
    assert_eq!(preset("lane-riesenfeld").mask, "1/8, 1/2, 3/4, 1/2, 1/8");
    for (a, d) in [(2u32, 3u32), (2, 4), (3, 2), (3, 3), (4, 2), (5, 3)] {
        let s = analysed(&b_spline(a, d).unwrap(), None);
        let d = f64::from(d);
        assert!(
            s.holder.lower <= d && d <= s.holder.upper && s.holder.tightness() < 1e-8,
            "a={a} d={d} {:?}",
            s.holder
        );
        assert!((s.sobolev.unwrap() - (d + 0.5)).abs() < 1e-8, "a={a} d={d}");
        assert_eq!(s.continuity, d as i32 - 1);
    }
}

#[test]
fn four_point_scheme_at_one_sixteenth() {
    let p = preset("four-point");
    assert_eq!(mask_at(&p, None), Mask::from_scheme(&Scheme::new(4, 2).unwrap()));
    let s = analysed(&p, None);
    assert_eq!((s.holder.upper, s.class().as_str()), (2.0, "C^1, not C^2"));
}

fn located(found: &[Boundary], below: i32, above: i32) -> Vec<(f64, f64)> {
    found
        .iter()
        .filter(|b| b.below == below && b.above == above)
        .map(|b| (b.low.to_f64().unwrap(), b.high.to_f64().unwrap()))
        .collect()
}

/// Whether each boundary from `below` to `above` is a proven class change.
fn proven(found: &[Boundary], below: i32, above: i32) -> Vec<bool> {
    found.iter().filter(|b| b.below == below && b.above == above).map(Boundary::proven).collect()
}

/// Hechler, Mößner and Reif (2009): C^1 exactly for 0 < w < w*, w* the real root of
/// 32 w^3 + 4 w - 1 = 0 (0.192729...). The certified sweep finds its upper end to 1e-4.
#[test]
fn four_point_c1_range_of_hechler_moessner_reif() {
    let p = preset("four-point");
    let m = parametric(&p);
    let rows = sweep(&m, &q(-1, 16), &q(1, 4), 6, |_, _| true).unwrap();
    let found = boundaries(&m, &rows);
    let w_star = 0.192_729_249_264_812_f64;
    let up = located(&found, 1, 0);
    assert_eq!(up.len(), 1, "{found:?}");
    let (low, high) = up[0];
    assert!(high - low <= 1e-4 && low <= w_star + 1e-6 && w_star - 1e-4 <= high, "{low} {high}");
    // Proven on both sides: "C^1, not C^2" below, "C^0, not C^1" above.
    assert_eq!(proven(&found, 1, 0), [true]);
    let b = found.iter().find(|b| b.below == 1).unwrap();
    assert!(b.at_low.settled() && b.at_high.settled() && b.at_high.class == "C^0, not C^1", "{b:?}");
    // The lower end: certified C^1 starts just above 0 (the Hölder exponent tends to 1 there) ...
    let start = located(&found, 0, 1);
    assert_eq!(start.len(), 1, "{found:?}");
    assert!(start[0].0 >= 0.0 && start[0].1 < 0.02, "{start:?}");
    // ... and the class itself changes there: C^0 at w = 0 (linear interpolation, "C^0, not C^1"),
    // C^1 for every small w > 0 (Dyn, Gregory and Levin 1987), proven right above 0.
    assert_eq!(proven(&found, 0, 1), [true]);
    let b = found.iter().find(|b| b.above == 1).unwrap();
    assert!(b.at_low.settled() && b.at_high.settled() && b.at_low.class == "C^0, not C^1", "{b:?}");
}

#[test]
fn six_point_scheme() {
    let p = preset("six-point");
    assert_eq!(mask_at(&p, None), Mask::from_scheme(&Scheme::new(6, 2).unwrap()));
    let s = analysed(&p, None);
    assert!((s.holder.lower - 2.8301).abs() < 1e-4 && s.holder.tightness() < 1e-8, "{:?}", s.holder);
    assert_eq!(s.class(), "C^2, not C^3");
}

/// Hassan, Ivrissimtzis, Dodgson and Sabin (2002): C^2 for 1/15 < mu < 1/9.
#[test]
fn ternary_four_point_c2_range() {
    let p = preset("ternary-four-point");
    assert_eq!(mask_at(&p, Some("1/27")), Mask::from_scheme(&Scheme::new(4, 3).unwrap()));
    let m = parametric(&p);
    let rows = sweep(&m, &q(0, 1), &q(1, 6), 7, |_, _| true).unwrap();
    let found = boundaries(&m, &rows);
    let up = located(&found, 1, 2);
    let down = located(&found, 2, 1);
    assert_eq!((up.len(), down.len()), (1, 1), "{found:?}");
    // Certified C^2 at `high` of the first boundary and at `low` of the second: inside (1/15, 1/9),
    // and within 1e-4 of its ends.
    assert!(up[0].1 > 1.0 / 15.0 && up[0].1 - 1.0 / 15.0 < 1e-4, "{up:?}");
    assert!(down[0].0 < 1.0 / 9.0 && 1.0 / 9.0 - down[0].0 < 1e-4, "{down:?}");
    // Both are proven class changes: "C^1, not C^2" beside "C^2, not C^3".
    assert_eq!((proven(&found, 1, 2), proven(&found, 2, 1)), (vec![true], vec![true]));
    assert!(found.iter().all(|b| b.at_low.settled() && b.at_high.settled()), "{found:?}");
}

#[test]
fn daubechies_decimals_give_the_published_values() {
    // Daubechies and Lagarias (1992): 0.5500 and 1.0878; Villemoes (1994) / Eirola (1992): 1 and 1.4150.
    for (id, holder, sobolev, class) in
        [("daubechies-d4", 0.5500, 1.0, "C^0, not C^1"), ("daubechies-d6", 1.0878, 1.4150, "C^1, not C^2")]
    {
        let p = preset(id);
        let e = parametric(&p).at(None).unwrap();
        let snapped = e.snapped.expect("printed decimals are snapped");
        assert!(snapped.normalised && snapped.largest_change_f64() < 1e-15, "{snapped:?}");
        let s = smoothness(&e.mask).unwrap();
        assert!((s.holder.lower - holder).abs() < 5e-5 && s.holder.tightness() < 1e-8, "{id} {:?}", s.holder);
        assert!((s.sobolev.unwrap() - sobolev).abs() < 5e-5, "{id} {:?}", s.sobolev);
        assert_eq!(s.class(), class);
        let st = structure(&e.mask);
        assert!(!st.symmetric && !st.interpolatory);
    }
    // D4 exactly: 2 - log2(1 + sqrt 3).
    let s = analysed(&preset("daubechies-d4"), None);
    let exact = 2.0 - (1.0 + 3f64.sqrt()).log2();
    assert!(s.holder.lower <= exact + 1e-12 && exact - 1e-12 <= s.holder.upper, "{:?}", s.holder);
}

#[test]
fn lians_masks_are_the_family() {
    for (id, n, a) in [
        ("lian-3-point-ternary", 3u32, 3u32),
        ("lian-5-point-ternary", 5, 3),
        ("lian-3-point-5-ary", 3, 5),
        ("lian-5-point-5-ary", 5, 5),
        ("lian-4-point-ternary", 4, 3),
        ("lian-6-point-ternary", 6, 3),
    ] {
        let m = mask_at(&preset(id), None);
        assert_eq!(m, Mask::from_scheme(&Scheme::new(n, a).unwrap()), "{id}");
        let st = structure(&m);
        assert!(st.interpolatory && st.symmetric && st.reproduction == Some(n - 1), "{id}");
    }
    // (22): lambda_{3k-1} = 2/9, 8/9, -1/9 on k-1, k, k+1, i.e. p_2, p_-1, p_-4 (and mirrored).
    let m = mask_at(&preset("lian-3-point-ternary"), None);
    let expect = ["-1/9", "0", "2/9", "8/9", "1", "8/9", "2/9", "0", "-1/9"];
    assert_eq!(m.coefficients().iter().map(ToString::to_string).collect::<Vec<_>>(), expect);
}
