//! The two-scale sequence (mask) of a scheme, exactly, in the paper's normalisation.
//!
//! The symbol is `aP(z) = (1/a) sum_k p_k z^k`, so `sum_k p_k = a`, and for an interpolatory
//! scheme `p_0 = 1` and `p_{ja} = 0` for `j != 0`. One level of refinement is
//! `lambda^{(n+1)}_i = sum_k p_{i - a k} lambda^{(n)}_k` (the paper's (3) and (4)).
//!
//! For the family of [`Scheme`]s, `p_{l - a j} = L_j(l / a)`: the Lagrange weight of coarse node
//! `k + j` for the new point `a k + l` (see [`crate::scheme`]).

mod iterated;
mod steps;

pub use iterated::MAX_ITERATED_BITS;
pub use steps::MaskSteps;

use crate::error::{Error, Result};
use crate::rational::{parse_rational, rational_to_f64};
use crate::scheme::Scheme;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::sync::OnceLock;

/// Largest number of coefficients accepted in a user mask.
pub const MAX_MASK_LEN: usize = 20_000;
/// A finitely supported mask `p_first, ..., p_last` with arity `a`, exact.
///
/// Invariants: at least one coefficient; the first and last are nonzero; `sum p_k = a`.
#[derive(Clone, Debug)]
pub struct Mask {
    arity: u32,
    first: i64,
    coefficients: Vec<BigRational>,
    /// The coefficients rounded, made at the first ask and kept: the drawing rules and each
    /// scaling function use them, and rounding the 12,000 big rationals of 12 points at a = 1000
    /// took 30 ms in wasm, every time.
    rounded: OnceLock<Vec<f64>>,
}

/// Equal masks: same arity, first index and coefficients (what is rounded so far is no part of it).
impl PartialEq for Mask {
    fn eq(&self, other: &Mask) -> bool {
        (self.arity, self.first, &self.coefficients) == (other.arity, other.first, &other.coefficients)
    }
}

impl Eq for Mask {}

impl Mask {
    /// The mask of a scheme of the family, from exact Lagrange weights (the paper's (5)-(11)), in
    /// one go ([`MaskSteps`] makes it a few phases at a time).
    pub fn from_scheme(scheme: &Scheme) -> Mask {
        MaskSteps::new(scheme).finish()
    }

    /// A user mask `p_first, p_first+1, ...`; zeros at either end are trimmed.
    ///
    /// Errors: arity outside `2..=MAX_ARITY`, no nonzero coefficient, more than
    /// [`MAX_MASK_LEN`] coefficients, or a sum other than `a`.
    pub fn new(arity: u32, first: i64, coefficients: Vec<BigRational>) -> Result<Mask> {
        if !(2..=crate::scheme::MAX_ARITY).contains(&arity) {
            return Err(Error::UnsupportedArity { arity, max: crate::scheme::MAX_ARITY });
        }
        if coefficients.len() > MAX_MASK_LEN {
            return Err(Error::InvalidMask {
                reason: format!("{} coefficients, at most {MAX_MASK_LEN} allowed", coefficients.len()),
            });
        }
        if first.unsigned_abs() > (MAX_MASK_LEN as u64) * 2 {
            return Err(Error::InvalidMask {
                reason: format!(
                    "first index {first} is too far from 0: it may be from -{max} to {max}",
                    max = (MAX_MASK_LEN as u64) * 2
                ),
            });
        }
        if coefficients.iter().all(Zero::is_zero) {
            return Err(Error::InvalidMask { reason: "all coefficients are zero".into() });
        }
        let sum: BigRational = coefficients.iter().sum();
        if sum != BigRational::from_integer(arity.into()) {
            return Err(Error::InvalidMask {
                reason: format!(
                    "the coefficients sum to {sum}, not to the arity {arity} \
                     (normalisation aP(z) = (1/a) sum p_k z^k, aP(1) = 1){}",
                    normalisation_hint(&sum, arity)
                ),
            });
        }
        Ok(Mask::trimmed(arity, first, coefficients))
    }

    /// A user mask from text: `coefficients[i]` is `p_{first + i}`, each an integer, a fraction
    /// or a decimal (`"3"`, `"-7/243"`, `"0.125"`, `"1e-3"`), read exactly; `first` `None` centres
    /// the mask ([`Mask::centred_first`]). Then as [`Mask::new`].
    pub fn parse<S: AsRef<str>>(arity: u32, coefficients: &[S], first: Option<i64>) -> Result<Mask> {
        let parsed = coefficients.iter().map(|c| parse_rational(c.as_ref())).collect::<Result<Vec<_>>>()?;
        let first = first.unwrap_or_else(|| Mask::centred_first(parsed.len()));
        Mask::new(arity, first, parsed)
    }

    /// The first index that centres `len` coefficients: `-floor((len - 1) / 2)`, so that `p_0` is
    /// the middle one (the left one of the middle two for an even length).
    pub fn centred_first(len: usize) -> i64 {
        -((len as i64 - 1) / 2)
    }

    fn trimmed(arity: u32, mut first: i64, mut coefficients: Vec<BigRational>) -> Mask {
        while coefficients.last().is_some_and(Zero::is_zero) {
            coefficients.pop();
        }
        let lead = coefficients.iter().take_while(|c| c.is_zero()).count();
        coefficients.drain(..lead);
        first += lead as i64;
        Mask { arity, first, coefficients, rounded: OnceLock::new() }
    }

    /// The arity `a`.
    pub fn arity(&self) -> u32 {
        self.arity
    }

    /// Index of the first nonzero coefficient, `k_min`.
    pub fn first(&self) -> i64 {
        self.first
    }

    /// Index of the last nonzero coefficient, `k_max`.
    pub fn last(&self) -> i64 {
        self.first + self.coefficients.len() as i64 - 1
    }

    /// `p_{k_min}, ..., p_{k_max}`.
    pub fn coefficients(&self) -> &[BigRational] {
        &self.coefficients
    }

    /// `p_k` (zero outside the mask).
    pub fn coefficient(&self, k: i64) -> BigRational {
        let i = k - self.first;
        if i < 0 || i >= self.coefficients.len() as i64 {
            BigRational::zero()
        } else {
            self.coefficients[i as usize].clone()
        }
    }

    /// The coefficients rounded to the nearest `f64` (rounded once, at the first call).
    pub fn coefficients_f64(&self) -> &[f64] {
        self.rounded.get_or_init(|| self.coefficients.iter().map(rational_to_f64).collect())
    }

    /// Support of the scaling function: `[k_min / (a - 1), k_max / (a - 1)]`.
    ///
    /// The support `[l, r]` of `phi` satisfies `l = (l + k_min)/a`, `r = (r + k_max)/a` (the
    /// argument after Theorem 2); for `N = 3` this is `+-(3a - 1) / (2(a - 1))`.
    pub fn support(&self) -> [BigRational; 2] {
        let d = BigInt::from(self.arity - 1);
        [BigRational::new(self.first.into(), d.clone()), BigRational::new(self.last().into(), d)]
    }

    /// Interpolatory: `p_0 = 1` and `p_{ja} = 0` for every `j != 0`, so that old points stay.
    pub fn is_interpolatory(&self) -> bool {
        let a = i64::from(self.arity);
        if self.coefficient(0) != BigRational::one() {
            return false;
        }
        let lo = self.first.div_euclid(a);
        let hi = self.last().div_euclid(a);
        (lo..=hi).filter(|&j| j != 0).all(|j| self.coefficient(j * a).is_zero())
    }

    /// Symmetric: `p_{k_min + i} = p_{k_max - i}` for every `i` (about the centre `(k_min + k_max)/2`).
    pub fn is_symmetric(&self) -> bool {
        self.coefficients.iter().eq(self.coefficients.iter().rev())
    }

    /// Largest absolute value of a coefficient (for display scaling).
    pub fn max_abs(&self) -> BigRational {
        self.coefficients.iter().map(|c| c.abs()).max().unwrap_or_else(BigRational::zero)
    }
}

/// What to do when a mask sums to another common normalisation: filters are often printed with
/// `sum h_k = sqrt(a)` (orthonormal wavelets, e.g. Daubechies' tables) or `sum h_k = 1`; this mask
/// is `sqrt(a)` or `a` times those. Empty when the sum is neither (to 1e-9, relative).
fn normalisation_hint(sum: &BigRational, arity: u32) -> String {
    let (sum, a) = (rational_to_f64(sum), f64::from(arity));
    let near = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y;
    if near(sum, a.sqrt()) {
        format!("; they look like a filter that sums to sqrt({arity}): multiply each by sqrt({arity}) = {}", a.sqrt())
    } else if near(sum, 1.0) {
        format!("; they look like a filter that sums to 1: multiply each by {arity}")
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    fn mask(n: u32, a: u32) -> Mask {
        Mask::from_scheme(&Scheme::new(n, a).unwrap())
    }

    /// The paper's (5)-(7) (with erratum 2: the end tap (3a-1)/2 is nonzero).
    fn three_point_closed_form(a: i64, k: i64) -> BigRational {
        let k = k.abs();
        let a2 = a * a;
        if k <= (a - 1) / 2 {
            q((a + k) * (a - k), a2)
        } else if k <= (3 * a - 1) / 2 {
            q((a - k) * (2 * a - k), 2 * a2)
        } else {
            q(0, 1)
        }
    }

    /// The paper's (8)-(11) (with erratum 3).
    fn five_point_closed_form(a: i64, k: i64) -> BigRational {
        let k = k.abs();
        let a4 = a * a * a * a;
        if k <= (a - 1) / 2 {
            q((a - k) * (a + k) * (2 * a - k) * (2 * a + k), 4 * a4)
        } else if k <= (3 * a - 1) / 2 {
            q((a - k) * (a + k) * (2 * a - k) * (3 * a - k), 6 * a4)
        } else if k <= (5 * a - 1) / 2 {
            q((a - k) * (2 * a - k) * (3 * a - k) * (4 * a - k), 24 * a4)
        } else {
            q(0, 1)
        }
    }

    #[test]
    fn a_filter_in_another_normalisation_is_refused_with_the_factor_that_fixes_it() {
        // Daubechies' D4 as printed in orthonormal form (sum sqrt 2), and the 4-point mask over 2.
        let d4 = ["0.48296291314453416", "0.8365163037378079", "0.22414386804201339", "-0.12940952255126037"];
        let e = Mask::parse(2, &d4, None).unwrap_err().to_string();
        assert!(e.contains("sums to sqrt(2): multiply each by sqrt(2) = 1.414"), "{e}");
        let halves = ["-1/32", "0", "9/32", "1/2", "9/32", "0", "-1/32"];
        let e = Mask::parse(2, &halves, None).unwrap_err().to_string();
        assert!(e.contains("sums to 1: multiply each by 2"), "{e}");
        let e = Mask::parse(2, &["1", "1", "1"], None).unwrap_err().to_string();
        assert!(e.ends_with("aP(1) = 1)"), "no hint for a sum that is neither: {e}");
    }

    #[test]
    fn ternary_rules_22_and_23_coefficient_by_coefficient() {
        // (22): lambda_{3k-1} = 2/9, 8/9, -1/9 on k-1, k, k+1; p_{l - 3j} = weight of k+j.
        let m = mask(3, 3);
        assert_eq!(m.first(), -4);
        let expect3 = [
            (-1, -1, q(2, 9)),
            (-1, 0, q(8, 9)),
            (-1, 1, q(-1, 9)),
            (1, -1, q(-1, 9)),
            (1, 0, q(8, 9)),
            (1, 1, q(2, 9)),
        ];
        for (l, j, w) in expect3 {
            assert_eq!(m.coefficient(l - 3 * j), w, "l={l} j={j}");
        }
        let m = mask(5, 3);
        let expect5 = [
            (-1, -2, q(-7, 243)),
            (-1, -1, q(70, 243)),
            (-1, 0, q(70, 81)),
            (-1, 1, q(-35, 243)),
            (-1, 2, q(5, 243)),
            (1, -2, q(5, 243)),
            (1, -1, q(-35, 243)),
            (1, 0, q(70, 81)),
            (1, 1, q(70, 243)),
            (1, 2, q(-7, 243)),
        ];
        for (l, j, w) in expect5 {
            assert_eq!(m.coefficient(l - 3 * j), w, "l={l} j={j}");
        }
    }

    #[test]
    fn closed_forms_5_to_11_for_every_odd_arity() {
        for a in (3..=25).step_by(2) {
            let m3 = mask(3, a as u32);
            assert_eq!((m3.first(), m3.last()), (-(3 * a - 1) / 2, (3 * a - 1) / 2));
            for k in -(3 * a)..=(3 * a) {
                assert_eq!(m3.coefficient(k), three_point_closed_form(a, k), "a={a} k={k}");
            }
            let m5 = mask(5, a as u32);
            assert_eq!((m5.first(), m5.last()), (-(5 * a - 1) / 2, (5 * a - 1) / 2));
            for k in -(5 * a)..=(5 * a) {
                assert_eq!(m5.coefficient(k), five_point_closed_form(a, k), "a={a} k={k}");
            }
        }
    }

    /// Tables I/II and (12)-(17): row l of the table is the new point a k + l.
    #[test]
    fn tables_one_and_two_match_explicit_rules_12_to_17() {
        for a in [5i64, 7] {
            let m3 = mask(3, a as u32);
            let m5 = mask(5, a as u32);
            let a2 = a * a;
            let a4 = a2 * a2;
            for l in 1..=(a - 1) / 2 {
                // (14): new point a k + l.
                assert_eq!(m3.coefficient(l + a), q(-l * (a - l), 2 * a2));
                assert_eq!(m3.coefficient(l), q((a - l) * (a + l), a2));
                assert_eq!(m3.coefficient(l - a), q(l * (a + l), 2 * a2));
                // (12): new point a k - (a+1)/2 + l, i.e. phase ll = l - (a+1)/2.
                let ll = l - (a + 1) / 2;
                assert_eq!(m3.coefficient(ll + a), q((a + 1 - 2 * l) * (3 * a + 1 - 2 * l), 8 * a2));
                assert_eq!(m3.coefficient(ll), q((a - 1 + 2 * l) * (3 * a + 1 - 2 * l), 4 * a2));
                assert_eq!(m3.coefficient(ll - a), q(-(a + 1 - 2 * l) * (a - 1 + 2 * l), 8 * a2));
                // (17)
                assert_eq!(m5.coefficient(l + 2 * a), q(l * (a - l) * (a + l) * (2 * a - l), 24 * a4));
                assert_eq!(m5.coefficient(l + a), q(-l * (a - l) * (2 * a - l) * (2 * a + l), 6 * a4));
                assert_eq!(m5.coefficient(l), q((a - l) * (a + l) * (2 * a - l) * (2 * a + l), 4 * a4));
                assert_eq!(m5.coefficient(l - a), q(l * (a + l) * (2 * a - l) * (2 * a + l), 6 * a4));
                assert_eq!(m5.coefficient(l - 2 * a), q(-l * (a - l) * (a + l) * (2 * a + l), 24 * a4));
                // (15)
                let (p, r, s, t) = (a - 1 + 2 * l, a + 1 - 2 * l, 3 * a + 1 - 2 * l, 5 * a + 1 - 2 * l);
                let u = 3 * a - 1 + 2 * l;
                assert_eq!(m5.coefficient(ll + 2 * a), q(-p * r * s * t, 384 * a4));
                assert_eq!(m5.coefficient(ll + a), q(r * u * s * t, 96 * a4));
                assert_eq!(m5.coefficient(ll), q(p * u * s * t, 64 * a4));
                assert_eq!(m5.coefficient(ll - a), q(-r * p * u * t, 96 * a4));
                assert_eq!(m5.coefficient(ll - 2 * a), q(r * p * s * u, 384 * a4));
            }
        }
    }

    #[test]
    fn dyn_levin_gregory_and_weissman() {
        let m = mask(4, 2);
        assert_eq!(m.first(), -3);
        assert_eq!(m.coefficients(), &[q(-1, 16), q(0, 1), q(9, 16), q(1, 1), q(9, 16), q(0, 1), q(-1, 16)]);
        let m = mask(6, 2);
        let expect: Vec<BigRational> = [3, 0, -25, 0, 150, 256, 150, 0, -25, 0, 3].iter().map(|&c| q(c, 256)).collect();
        assert_eq!(m.first(), -5);
        assert_eq!(m.coefficients(), expect.as_slice());
    }

    #[test]
    fn family_masks_are_interpolatory_symmetric_and_sum_to_a() {
        for n in 2..=12u32 {
            for a in 2..=9u32 {
                let Ok(s) = Scheme::new(n, a) else { continue };
                let m = Mask::from_scheme(&s);
                assert!(m.is_interpolatory(), "{n} {a}");
                assert!(m.is_symmetric(), "{n} {a}");
                assert_eq!(m.coefficients().iter().sum::<BigRational>(), q(a.into(), 1));
                assert_eq!(m.first(), -m.last());
            }
        }
    }

    #[test]
    fn supports_of_figures_1_and_2() {
        assert_eq!(mask(3, 3).support(), [q(-2, 1), q(2, 1)]);
        assert_eq!(mask(3, 5).support(), [q(-7, 4), q(7, 4)]);
        assert_eq!(mask(5, 3).support(), [q(-7, 2), q(7, 2)]);
        assert_eq!(mask(5, 5).support(), [q(-3, 1), q(3, 1)]);
        for a in (3..=25i64).step_by(2) {
            let s = mask(3, a as u32).support();
            assert_eq!(s[1], q(3 * a - 1, 2 * (a - 1)));
            let s = mask(5, a as u32).support();
            assert_eq!(s[1], q(5 * a - 1, 2 * (a - 1)));
        }
        assert_eq!(mask(4, 2).support(), [q(-3, 1), q(3, 1)]);
    }

    #[test]
    fn user_masks_are_validated_and_trimmed() {
        let m = Mask::new(2, -2, vec![q(0, 1), q(1, 2), q(1, 1), q(1, 2), q(0, 1)]).unwrap();
        assert_eq!((m.first(), m.last()), (-1, 1));
        assert!(m.is_interpolatory());
        assert!(Mask::new(2, 0, vec![q(1, 1), q(1, 2)]).unwrap_err().to_string().contains("sum"));
        assert!(Mask::new(2, 0, vec![q(0, 1)]).is_err());
        assert!(Mask::new(1, 0, vec![q(1, 1)]).is_err());
        let big = Mask::from_scheme(&Scheme::new(11, 1001).unwrap());
        assert_eq!(big.coefficients().len(), 11 * 1001);
    }
}
