//! Smoothness of the limit function `phi` of a mask: Hölder bounds, the L2-Sobolev exponent and
//! the `C^k` class, for any arity.
//!
//! # Convention
//!
//! The Hölder exponent reported is the *critical* one, `alpha(phi) = sup { alpha : phi in C^alpha }`,
//! where for `alpha = m + beta`, `0 < beta <= 1`, `C^alpha` means `C^m` with an `m`-th derivative
//! that is `beta`-Hölder. So the cubic B-spline has `alpha = 3` (it is `C^2` with a Lipschitz
//! second derivative), the binary 4-point scheme (Dyn, Levin and Gregory 1987) has `alpha = 2`
//! (it is `C^1`, not `C^2`) and the Daubechies `D4` scaling function has `alpha = 0.5500...`.
//!
//! # Method: the difference scheme and its joint spectral radius
//!
//! With `P(z) = sum_k p_k z^k` (so `P(1) = a`) and `k` sum rules, `P(z) = B(z)^k Q(z)`,
//! `B(z) = (1 - z^a)/(1 - z)` ([`crate::symbol`]). `Q` is the mask of the `k`-th *difference
//! scheme*: `Delta^k S_P = S_Q Delta^k` (Dyn, *Subdivision schemes in CAGD*, 1992; Dyn and Levin,
//! Acta Numerica 2002, for any arity). Writing `q` for its coefficients shifted to `q_0 .. q_M`,
//! the `n`-fold scheme acts on the row windows
//! `r_e = (q^[n]_{e + a^n t})_{t = 0..D-1}`, `D = floor(M / (a - 1)) + 1`, by
//! `r_{e + a^n eps} = T_eps r_e` with the `a` matrices `(T_eps)_{t,u} = q_{eps + a t - u}`,
//! starting from `r = e_0`; so `||S_Q^n||_inf = max_{|w| = n} ||T_w e_0||_1` and the decay rate
//! of `k`-th differences is the joint spectral radius `rho` of the `T_eps` restricted to the
//! smallest invariant subspace containing `e_0`, computed here exactly in rationals.
//! Then (Rioul, *Simple regularity criteria for subdivision schemes*, SIAM J. Math. Anal. 23,
//! 1992; Daubechies and Lagarias, *Two-scale difference equations II*, SIAM J. Math. Anal. 23,
//! 1992; for any arity Cavaretta, Dahmen and Micchelli 1991 and Jia, *Subdivision schemes in L_p
//! spaces*, Adv. Comput. Math. 3, 1995)
//!
//! `alpha(phi) = -log_a rho`  (equivalently `k - log_a rho'` with `rho' = a^k rho` the radius of
//! the divided-difference scheme `a^k Q`),
//!
//! where `>=` holds for every mask and `=` when the integer shifts of `phi` are stable, which is
//! automatic for an interpolatory mask with a continuous limit (`phi(j) = delta_j`). The bounds on
//! `rho` come from [`super::jsr`] and are certified (exact rationals where it matters, rounding
//! errors bounded a priori elsewhere). The lower Hölder bound is `-log_a` of the upper JSR bound;
//! the upper Hölder bound is `-log_a` of the lower one (a product's spectral radius).
//!
//! # `C^m` class
//!
//! `C^m` is claimed when the lower bound exceeds `m` (Dyn's criterion: the divided-difference
//! scheme `a^m P / B^m` converges iff the next difference scheme is contractive, i.e.
//! `a^m rho < 1`). "Not `C^j`" is claimed only when proven: the upper bound is below `j`, or equals
//! `j` exactly through an eigenvalue `+-a^(-j |w|)` of a product (then `k`-th differences of the
//! samples do not decay faster than `h^j`, impossible for a `C^j` function when `k > j`), or
//! `j >= k` (a stable `C^j` refinable function needs `j + 1` sum rules).
//!
//! # L2-Sobolev exponent
//!
//! From the transition operator of the autocorrelation of the reduced symbol (see the `sobolev`
//! module): a floating-point value, exact for stable `phi`.

// `!(x > 0.0)` deliberately also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::budget::Deadline;
use super::difference::{difference_mask, restrict_to_orbit, restricted_matrices};
use super::jsr::{jsr_bounds, JsrBounds, JsrBudget};
use super::sobolev::sobolev_exponent_of;
use crate::error::{Error, Result};
use crate::mask::Mask;
use crate::symbol::sum_rule_order;

/// Largest window side `D = floor(M / (a - 1)) + 1` of the difference scheme analysed.
pub const MAX_DIMENSION: usize = 32;

/// Absolute margin on the Hölder bounds for the rounding of `log`.
const LOG_MARGIN: f64 = 1e-12;

/// Certified bounds on the critical Hölder exponent.
#[derive(Clone, Debug, PartialEq)]
pub struct HolderBounds {
    /// `alpha >= lower` (for every mask).
    pub lower: f64,
    /// `alpha <= upper` (when the shifts of `phi` are stable; see [`Smoothness::stable`]).
    pub upper: f64,
    /// `Some((m, n))` when `upper = m / n` exactly (an eigenvalue `+-a^-m` of an `n`-fold product).
    pub upper_exact: Option<(u64, usize)>,
}

impl HolderBounds {
    /// `upper - lower`.
    pub fn tightness(&self) -> f64 {
        self.upper - self.lower
    }
}

/// Everything [`smoothness`] finds.
#[derive(Clone, Debug, PartialEq)]
pub struct Smoothness {
    /// The number `k` of factors `B(z)` taken out (the sum-rule order).
    pub differences: u32,
    /// Side of the difference scheme's window, `D`.
    pub window: usize,
    /// Dimension of the invariant subspace the joint spectral radius is computed on.
    pub dimension: usize,
    /// Bounds on the joint spectral radius of the `k`-th difference scheme.
    pub jsr: JsrBounds,
    /// Bounds on the Hölder exponent.
    pub holder: HolderBounds,
    /// The L2-Sobolev exponent, when the transition matrix is small enough.
    pub sobolev: Option<f64>,
    /// Largest `m` with `phi in C^m` proven; `-1` when not even continuity is proven.
    pub continuity: i32,
    /// Smallest `j` with `phi not in C^j` proven, if any.
    pub not_continuity: Option<u32>,
    /// Whether the upper bounds are unconditional: true for interpolatory masks with a continuous
    /// limit; otherwise they hold when the integer shifts of `phi` are stable.
    pub stable: bool,
    /// Whether the deadline cut the work short: the bounds are still proven, but not as tight as
    /// the whole analysis would make them (more time may narrow them).
    pub stopped_early: bool,
}

impl Smoothness {
    /// "C^1, not C^2", "C^0", "not proven continuous", "not continuous" (discontinuity proven:
    /// `not_continuity = 0`, which says all there is; "not proven continuous, not C^0" said it twice).
    pub fn class(&self) -> String {
        let known =
            if self.continuity >= 0 { format!("C^{}", self.continuity) } else { "not proven continuous".into() };
        match self.not_continuity {
            Some(0) => "not continuous".into(),
            Some(j) => format!("{known}, not C^{j}"),
            None => known,
        }
    }
}

/// The smoothness of `mask`'s limit function with the default work budget and deadline
/// ([`super::DEFAULT_ANALYSIS_MS`] from now).
pub fn smoothness(mask: &Mask) -> Result<Smoothness> {
    smoothness_with_budget(mask, JsrBudget::default())
}

/// The smoothness of `mask`'s limit function, stopping every step at `deadline` with the bounds
/// it has proven so far ([`Smoothness::stopped_early`] says whether it did).
pub fn smoothness_within(mask: &Mask, deadline: Deadline) -> Result<Smoothness> {
    smoothness_with_budget(mask, JsrBudget { deadline, ..JsrBudget::default() })
}

/// The smoothness of `mask`'s limit function (see the module documentation).
///
/// Errors: [`Error::InvalidMask`] when the mask has no sum rule (the scheme cannot converge), and
/// [`Error::OutOfRange`] when the difference scheme's window exceeds [`MAX_DIMENSION`].
pub fn smoothness_with_budget(mask: &Mask, budget: JsrBudget) -> Result<Smoothness> {
    let a = mask.arity();
    let k = sum_rule_order(mask);
    if k == 0 {
        return Err(Error::InvalidMask {
            reason: "the mask satisfies no sum rule (sum_j p_{r + a j} = 1 for every r fails), \
                     so the scheme does not converge"
                .into(),
        });
    }
    let q = difference_mask(mask, k)?;
    let window = (q.len() - 1) / (a as usize - 1) + 1;
    if window > MAX_DIMENSION {
        return Err(Error::OutOfRange {
            what: "difference scheme",
            detail: format!(
                "its window has {window} entries, at most {MAX_DIMENSION} are analysed \
                 (the mask is too long for its arity)"
            ),
        });
    }
    // First, and in a share of the time: usually microseconds, but a long mask of high arity sums
    // many exact products.
    let sobolev_time = budget.deadline.share(0.2);
    let sobolev = sobolev_exponent_of(&q, a, k, &sobolev_time);
    let sobolev_cut = sobolev.is_none() && sobolev_time.passed();
    let full = restricted_matrices(&q, a);
    // Without the restriction (out of time) the radius of the whole space still bounds the
    // restricted one from above, so the lower Hölder bound holds; products of the whole space
    // prove nothing about the subspace, so the upper one is k (see `not_smooth_from`).
    let restriction = restrict_to_orbit(&full, &budget.deadline.share(0.5));
    let restricted = restriction.is_some();
    let mats = restriction.as_deref().unwrap_or(&full);
    let dimension = mats[0].dim();
    let jsr = jsr_bounds(mats, Some(a), budget, restricted.then_some(full.as_slice()));
    let stopped_early = jsr.stopped_early || !restricted || sobolev_cut;
    let ln_a = f64::from(a).ln();
    let lower = -jsr.upper.ln() / ln_a - LOG_MARGIN;
    let (upper, upper_exact) = match jsr.witness.exact_power {
        _ if !restricted => (f64::from(k), None),
        Some(m) => {
            let n = jsr.witness.word.len();
            let value = m as f64 / n as f64;
            let exact = m % n as u64 == 0;
            (if exact { value } else { value + LOG_MARGIN }, Some((m, n)))
        }
        None => (-jsr.lower.ln() / ln_a + LOG_MARGIN, None),
    };
    // A 1 x 1 reduction is exact: when its radius is a^-m the exponent is m exactly.
    let lower = match (jsr.exact, upper_exact) {
        (true, Some((m, n))) if m % n as u64 == 0 => upper,
        _ => lower,
    };
    // k bounds the exponent of a stable phi as in `not_smooth_from` (a stable C^j refinable
    // function has j + 1 sum rules), which matters when a witness out of time is weak.
    let (upper, upper_exact) =
        if upper > f64::from(k) || !upper.is_finite() { (f64::from(k), None) } else { (upper, upper_exact) };
    let upper = upper.max(lower);
    let continuity = if lower > 0.0 { lower.ceil() as i32 - 1 } else { -1 };
    let not_continuity = not_smooth_from(upper, upper_exact, k);
    let stable = mask.is_interpolatory() && lower > 0.0;
    Ok(Smoothness {
        differences: k,
        window,
        dimension,
        holder: HolderBounds { lower, upper, upper_exact },
        jsr,
        sobolev,
        continuity,
        not_continuity,
        stable,
        stopped_early,
    })
}

/// Smallest `j` with "not `C^j`" proven (see the module documentation).
fn not_smooth_from(upper: f64, upper_exact: Option<(u64, usize)>, k: u32) -> Option<u32> {
    if !upper.is_finite() {
        return None;
    }
    // alpha <= upper < j  =>  not C^j.
    let mut j = if upper < 0.0 { 0 } else { upper.floor() as u32 + 1 };
    if let Some((m, n)) = upper_exact {
        if m % n as u64 == 0 {
            let exact = (m / n as u64) as u32;
            if exact < k {
                j = j.min(exact);
            }
        }
    }
    Some(j.min(k))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rational::parse_rational;
    use crate::Scheme;
    use num_rational::BigRational;
    use num_traits::Zero;

    fn family(n: u32, a: u32) -> Mask {
        Mask::from_scheme(&Scheme::new(n, a).unwrap())
    }

    fn user(a: u32, first: i64, coefficients: &[&str]) -> Mask {
        Mask::new(a, first, coefficients.iter().map(|s| parse_rational(s).unwrap()).collect()).unwrap()
    }

    /// Empirical rate of k-th differences of the cascade, an independent check:
    /// `-log_a(max|Delta^k lambda^(n+1)| / max|Delta^k lambda^(n)|)`.
    fn cascade_rate(mask: &Mask, n: u32, p: f64) -> f64 {
        let k = sum_rule_order(mask);
        let norm = |level: u32| {
            let phi = super::super::scaling::scaling_function(mask, level).unwrap();
            let mut v = phi.values.clone();
            for _ in 0..k {
                v = v.windows(2).map(|w| w[1] - w[0]).collect();
            }
            if p.is_infinite() {
                v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
            } else {
                v.iter().map(|x| x * x).sum::<f64>().sqrt()
            }
        };
        -(norm(n + 1) / norm(n)).ln() / f64::from(mask.arity()).ln()
    }

    #[test]
    fn dyn_levin_gregory_is_c1_not_c2_with_holder_2() {
        let s = smoothness(&family(4, 2)).unwrap();
        assert!(s.holder.lower <= 2.0 && 2.0 <= s.holder.upper, "{s:?}");
        assert_eq!(s.holder.upper, 2.0);
        assert!(s.holder.tightness() < 1e-9, "{s:?}");
        assert_eq!(s.jsr.upper_certificate, "invariant polytope");
        assert_eq!((s.continuity, s.not_continuity), (1, Some(2)));
        // Sobolev exponent 2.44077 (cf. Villemoes 1994 / Eirola 1992 for the 4-point function);
        // independent check from the l2 decay of 4th differences of the cascade:
        // ||Delta^4 lambda^n||_2 ~ a^{-n (s - 1/2)}.
        let sob = s.sobolev.unwrap();
        assert!((sob - 2.44077).abs() < 1e-4, "{sob}");
        let rate = 0.5 + cascade_rate(&family(4, 2), 16, 2.0);
        assert!((rate - sob).abs() < 0.02, "{rate} vs {sob}");
        assert_eq!(s.class(), "C^1, not C^2");
        assert!(s.stable);
    }

    #[test]
    fn the_four_point_scheme_with_a_tiny_tension_is_nearly_lipschitz() {
        // p = (-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w): C^1 for 0 < w < 1/8 (Dyn, Gregory and Levin
        // 1987) with exponent -log2 rho(T_0) = 1 + 4 w / ln 2 + O(w^2) -> 1 as w -> 0. The orbit
        // basis of the restriction had condition number ~ 1 / w: for w = 1e-6 .. 1e-100 the
        // bounds were [0.9899, 1 + 5.8 w] (work-limited), for 1e-300 the ellipsoid's Gram matrix
        // overflowed and the lower bound was -330.
        let four_point = |w: &str| {
            let coefficients = [format!("-{w}"), "0".into(), format!("1/2+{w}"), "1".into()];
            let half: Vec<BigRational> = coefficients
                .iter()
                .map(|c| c.split('+').map(|t| parse_rational(t).unwrap()).fold(BigRational::zero(), |s, t| s + t))
                .collect();
            let mut p = half.clone();
            p.extend(half.into_iter().rev().skip(1));
            smoothness(&Mask::new(2, -3, p).unwrap()).unwrap()
        };
        let mut lower_at_1e100 = f64::NAN;
        for (w, exponent) in [("1e-6", 1.0 + 4e-6 / std::f64::consts::LN_2), ("1e-100", 1.0), ("1e-300", 1.0)] {
            let s = four_point(w);
            let h = &s.holder;
            assert!(h.lower <= exponent + 1e-9 && exponent - 1e-9 <= h.upper, "{w}: {s:?}");
            assert!(h.lower > 1.0 - 2e-12 && h.tightness() < 1e-6, "{w}: {s:?}");
            assert!(!s.jsr.work_limited && !s.stopped_early, "{w}: {s:?}");
            match w {
                "1e-6" => assert_eq!(s.class(), "C^1, not C^2"),
                "1e-100" => lower_at_1e100 = h.lower,
                _ => assert!(h.lower >= lower_at_1e100 - 1e-12 && h.upper >= lower_at_1e100, "{s:?}"),
            }
        }
    }

    #[test]
    fn weissman_six_point() {
        let s = smoothness(&family(6, 2)).unwrap();
        // Known: 2.830 (e.g. Rioul 1992, Daubechies-Lagarias 1992).
        assert!((s.holder.lower - 2.8301).abs() < 1e-4 && s.holder.tightness() < 1e-8, "{s:?}");
        assert!((cascade_rate(&family(6, 2), 16, f64::INFINITY) - 2.830).abs() < 0.02);
        assert_eq!((s.continuity, s.not_continuity), (2, Some(3)));
    }

    #[test]
    fn cubic_b_spline_has_holder_3_and_sobolev_3_5() {
        let m = user(2, -2, &["1/8", "1/2", "3/4", "1/2", "1/8"]);
        let s = smoothness(&m).unwrap();
        assert!(s.holder.lower <= 3.0 && 3.0 <= s.holder.upper && s.holder.tightness() < 1e-9, "{s:?}");
        assert_eq!(s.continuity, 2);
        assert_eq!(s.not_continuity, Some(3));
        assert!((s.sobolev.unwrap() - 3.5).abs() < 1e-12);
        assert!(!s.stable, "B-splines are not interpolatory: the upper bound assumes stability");
    }

    #[test]
    fn a_long_mask_of_high_arity_keeps_to_its_deadline() {
        // p = (1 + z + .. + z^1000) q, q positive (one sum rule): 4,000 coefficients at a = 1001.
        // Its Sobolev step summed every autocorrelation coefficient of the reduced mask (3,000
        // long) exactly, 9 million rational products, whatever the deadline; it now sums the 25 a
        // 7 x 7 matrix reads.
        let a = 1001;
        let q: Vec<i64> = (0..3000).map(|i| 1 + i % 7).collect();
        let total: i64 = q.iter().sum();
        let mut p = vec![0i64; q.len() + a - 1];
        for (i, x) in q.iter().enumerate() {
            for j in 0..a {
                p[i + j] += x;
            }
        }
        let p = p.into_iter().map(|x| BigRational::new(x.into(), total.into())).collect();
        let m = Mask::new(a as u32, 0, p).unwrap();
        let start = std::time::Instant::now();
        let s = smoothness_within(&m, Deadline::after_ms(300)).unwrap();
        assert!(start.elapsed().as_secs_f64() < 3.0, "{:?}", start.elapsed());
        assert!(s.sobolev.is_some() || s.stopped_early, "{s:?}");
        // With no time at all: no Sobolev value, and said so (the old step computed it anyway).
        let s = smoothness_within(&m, Deadline::after_ms(0)).unwrap();
        assert!(s.sobolev.is_none() && s.stopped_early, "{:?}", s.sobolev);
        // With time, the value: phi is the box of [0, 1] smoothed by q, so s >= 1/2.
        let s = smoothness_within(&m, Deadline::after_ms(20_000)).unwrap();
        assert!(s.sobolev.is_some_and(|x| x >= 0.5), "{:?}", s.sobolev);
    }

    #[test]
    fn daubechies_d4() {
        // p = (1 + s, 3 + s, 3 - s, 1 - s)/4, s = sqrt(3) to 40 digits (any s keeps 2 sum rules).
        let x = "0.4330127018922193233818615853764680917357"; // sqrt(3)/4
        let coefficients = [format!("0.25+{x}"), format!("0.75+{x}"), format!("0.75-{x}"), format!("0.25-{x}")];
        let parsed: Vec<BigRational> = coefficients
            .iter()
            .map(|c| {
                let (l, r) = c.split_at(4);
                let (sign, r) = r.split_at(1);
                let (l, r) = (parse_rational(l).unwrap(), parse_rational(r).unwrap());
                if sign == "+" {
                    l + r
                } else {
                    l - r
                }
            })
            .collect();
        let m = Mask::new(2, 0, parsed).unwrap();
        let s = smoothness(&m).unwrap();
        // Daubechies and Lagarias (1992): alpha(D4) = 0.5500 (= 2 - log2(1 + sqrt 3)).
        let exact = 2.0 - (1.0 + 3f64.sqrt()).log2();
        assert!(s.holder.lower <= exact && exact <= s.holder.upper, "{s:?}");
        assert!((s.holder.lower - 0.5500).abs() < 1e-4 && s.holder.tightness() < 1e-9);
        assert_eq!(s.class(), "C^0, not C^1");
        // D4 is in H^s exactly for s < 1 (Villemoes 1994; Eirola 1992).
        assert!((s.sobolev.unwrap() - 1.0).abs() < 1e-9, "{:?}", s.sobolev);
    }

    #[test]
    fn ternary_three_point_22() {
        let s = smoothness(&family(3, 3)).unwrap();
        // The 1 x 1 reduction makes the bound exact: rho = max |q_eps| = 1/3, alpha = 1.
        assert_eq!(s.dimension, 1);
        assert!((s.holder.lower - 1.0).abs() < 1e-11, "{s:?}");
        assert_eq!(s.holder.upper, 1.0);
        assert_eq!((s.continuity, s.not_continuity), (0, Some(1)));
        // Cascade check: k-th differences decay like 3^(-1) per level.
        assert!((cascade_rate(&family(3, 3), 5, f64::INFINITY) - 1.0).abs() < 1e-6);
        // So the derived scheme's second differences do not vanish: (22) is C^0 but not C^1.
        assert_eq!(s.class(), "C^0, not C^1");
    }

    #[test]
    fn ternary_five_point_23_is_c1_not_c2() {
        let s = smoothness(&family(5, 3)).unwrap();
        assert!((s.holder.lower - 1.5764).abs() < 1e-4 && s.holder.tightness() < 1e-8, "{s:?}");
        assert_eq!(s.class(), "C^1, not C^2");
        assert!((cascade_rate(&family(5, 3), 9, f64::INFINITY) - s.holder.lower).abs() < 0.02);
        let sob = s.sobolev.unwrap();
        assert!((0.5 + cascade_rate(&family(5, 3), 9, 2.0) - sob).abs() < 0.03, "{sob}");
    }

    #[test]
    fn large_arities_are_exact_and_fast() {
        // For a >= N the reduced problem is 1 x 1: alpha = -log_a max |q_eps| exactly.
        for (n, a) in [(3u32, 25u32), (5, 25), (4, 12), (6, 12), (3, 101)] {
            let s = smoothness(&family(n, a)).unwrap();
            assert!(s.jsr.exact && s.holder.tightness() < 1e-9, "{n} {a}");
        }
        // a-ary 3-point: q = S / a^2 with S = ((1-a^2)/8, (3+a^2)/4, (1-a^2)/8), so
        // alpha = log_a(4 a^2 / (a^2 + 3)), which tends to 0: the schemes get rougher with a.
        for a in [5u32, 7, 25] {
            let af = f64::from(a);
            let exact = (4.0 * af * af / (af * af + 3.0)).ln() / af.ln();
            let s = smoothness(&family(3, a)).unwrap();
            assert!(s.holder.lower <= exact && exact <= s.holder.upper, "{a}");
        }
    }

    #[test]
    fn no_sum_rule_is_refused_and_long_masks_are_bounded() {
        let m = user(2, 0, &["1", "1/2", "1/2"]);
        assert!(matches!(smoothness(&m), Err(Error::InvalidMask { .. })));
        // A long (non-interpolatory) mask: the window is too large for the analysis.
        let long: Vec<BigRational> = (0..200).map(|_| BigRational::new(1.into(), 100.into())).collect();
        let m = Mask::new(2, 0, long).unwrap();
        assert!(matches!(smoothness(&m), Err(Error::OutOfRange { .. })));
    }
}
