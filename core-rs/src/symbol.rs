//! The factored two-scale symbol `aP(z) = z^s ((1/a)(1 - z^a)/(1 - z))^N S(z)` (Theorems 1, 2).
//!
//! The power of `B(z) = 1 + z + ... + z^(a-1) = (1 - z^a)/(1 - z)` that divides the symbol is the
//! order of the sum rules, which equals the degree of polynomial *generation* plus one. Division by
//! `B` is exact polynomial arithmetic: multiply by `(1 - z)`, then divide by `(1 - z^a)` with the
//! recurrence `q_i = e_i + q_{i-a}`; a nonzero remainder means `B` does not divide.

use crate::error::{Error, Result};
use crate::mask::Mask;
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// `aP(z) = z^shift ((1/a)(1 - z^a)/(1 - z))^power S(z)`, with `S(z) = sum_i factor[i] z^i`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    /// The exponent `s` of the leading monomial (the mask's first index, `(1 - 3a)/2` for `N = 3`).
    pub shift: i64,
    /// The power `N` of the normalised factor `(1/a) B(z)`.
    pub power: u32,
    /// Coefficients of `S(z)`, lowest degree first; `S(1) = 1`.
    pub factor: Vec<BigRational>,
}

impl Symbol {
    /// Factors `mask`'s symbol with the given power of `(1/a) B(z)`.
    ///
    /// With `Q(z) = sum_i p_{first+i} z^i`, `S = a^(power-1) Q / B^power`; fails with
    /// [`Error::NotDivisible`] when the division leaves a remainder.
    pub fn factor(mask: &Mask, power: u32) -> Result<Symbol> {
        let a = mask.arity() as usize;
        let (mut poly, denominator) = over_common_denominator(mask.coefficients());
        for done in 0..power {
            poly = divide_integers_by_b(&poly, a).ok_or(Error::NotDivisible { power, divides: done })?;
        }
        // a^(power-1) = a^power / a: a fraction at power 0 (a mask with no sum rule).
        let (up, down) = (BigInt::from(mask.arity()).pow(power), &denominator * BigInt::from(mask.arity()));
        let factor = poly.into_iter().map(|c| BigRational::new(c * &up, down.clone())).collect();
        Ok(Symbol { shift: mask.first(), power, factor })
    }

    /// Factors out the largest power of `(1/a) B(z)` that divides the symbol.
    pub fn factor_maximal(mask: &Mask) -> Symbol {
        let power = sum_rule_order(mask);
        Symbol::factor(mask, power).expect("the maximal power divides by construction")
    }
}

/// The order of the sum rules: the largest `k` with `B(z)^k | Q(z)`.
///
/// A convergent a-ary scheme has `k >= 1`; its limit functions generate polynomials of degree
/// `k - 1`.
pub fn sum_rule_order(mask: &Mask) -> u32 {
    let a = mask.arity() as usize;
    let (mut poly, _) = over_common_denominator(mask.coefficients());
    let mut order = 0;
    while let Some(q) = divide_integers_by_b(&poly, a) {
        order += 1;
        poly = q;
    }
    order
}

/// `c(z) / (1 + z + ... + z^(a-1))` when the division is exact, else `None`.
pub fn divide_by_b(c: &[BigRational], a: usize) -> Option<Vec<BigRational>> {
    let (numerators, denominator) = over_common_denominator(c);
    let q = divide_integers_by_b(&numerators, a)?;
    Some(q.into_iter().map(|n| BigRational::new(n, denominator.clone())).collect())
}

/// `c_i = n_i / d` with one denominator `d`, the least common multiple of the coefficients'.
///
/// The divisions by `B` then add integers: `B` is monic with integer coefficients, so the quotient
/// of an integer polynomial, when exact, has integer coefficients. In rationals every addition
/// reduced its sum by a gcd: the factored symbol of the 11-point scheme at `a = 1001` (11,000
/// coefficients, 11 divisions) took 350 ms in wasm, on the page's thread.
fn over_common_denominator(c: &[BigRational]) -> (Vec<BigInt>, BigInt) {
    let denominator = c.iter().fold(BigInt::one(), |l, r| l.lcm(r.denom()));
    let numerators = c.iter().map(|r| r.numer() * (&denominator / r.denom())).collect();
    (numerators, denominator)
}

/// [`divide_by_b`] of an integer polynomial: multiply by `(1 - z)`, then divide by `(1 - z^a)`
/// with the recurrence `q_i = e_i + q_{i-a}`; a nonzero remainder means `B` does not divide.
fn divide_integers_by_b(c: &[BigInt], a: usize) -> Option<Vec<BigInt>> {
    if c.len() < a || a == 0 {
        return None;
    }
    // e = c (1 - z), degree deg(c) + 1.
    let zero = BigInt::zero();
    let e = (0..=c.len()).map(|i| c.get(i).unwrap_or(&zero) - if i > 0 { &c[i - 1] } else { &zero });
    // q = e / (1 - z^a); degree len(e) - 1 - a.
    let qlen = c.len() + 1 - a;
    let mut q: Vec<BigInt> = Vec::with_capacity(c.len() + 1);
    for (i, ei) in e.enumerate() {
        let next = if i >= a { ei + &q[i - a] } else { ei };
        q.push(next);
    }
    if q[qlen..].iter().any(|r| !r.is_zero()) {
        return None;
    }
    q.truncate(qlen);
    Some(q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scheme::Scheme;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    fn symbol(n: u32, a: u32) -> Symbol {
        Symbol::factor(&Mask::from_scheme(&Scheme::new(n, a).unwrap()), n).unwrap()
    }

    #[test]
    fn theorem_1_for_every_odd_arity() {
        for a in (3..=25i64).step_by(2) {
            let s = symbol(3, a as u32);
            assert_eq!(s.shift, (1 - 3 * a) / 2);
            let a2 = a * a;
            assert_eq!(s.factor, vec![q(1 - a2, 8), q(3 + a2, 4), q(1 - a2, 8)], "a={a}");
        }
    }

    #[test]
    fn theorem_2_for_every_odd_arity() {
        for a in (3..=25i64).step_by(2) {
            let s = symbol(5, a as u32);
            assert_eq!(s.shift, (1 - 5 * a) / 2);
            let a2 = a * a;
            let s0 = q((a - 1) * (a + 1) * (3 * a - 1) * (3 * a + 1), 384);
            let s1 = q(-(a - 1) * (a + 1) * (9 * a2 + 19), 96);
            let s2 = q(115 + 50 * a2 + 27 * a2 * a2, 192);
            assert_eq!(s.factor, vec![s0.clone(), s1.clone(), s2, s1, s0], "a={a}");
        }
    }

    #[test]
    fn no_sum_rule_factors_with_power_zero() {
        // S = a^(0-1) Q = Q/a: the integer division a^0 / a once made every coefficient 0.
        let mask = Mask::new(3, 0, vec![q(2, 1), q(1, 1)]).unwrap();
        let s = Symbol::factor_maximal(&mask);
        assert_eq!((s.power, s.factor), (0, vec![q(2, 3), q(1, 3)]));
    }

    #[test]
    fn division_over_mixed_denominators_is_exact() {
        // (1/2 + z/3)(1 + z + z^2) for a = 3, and a remainder when B does not divide.
        let c = [q(1, 2), q(5, 6), q(5, 6), q(1, 3)];
        assert_eq!(divide_by_b(&c, 3), Some(vec![q(1, 2), q(1, 3)]));
        assert_eq!(divide_by_b(&[q(1, 2), q(5, 6), q(5, 7), q(1, 3)], 3), None);
        assert_eq!(divide_by_b(&[q(1, 7)], 3), None);
    }

    #[test]
    fn dyn_levin_gregory_factor() {
        // (-1 + 9z^2 + 16z^3 + 9z^4 - z^6)/16 = (1+z)^4 (-1 + 4z - z^2)/16, so S = (-1 + 4z - z^2)/2.
        let s = symbol(4, 2);
        assert_eq!(s.factor, vec![q(-1, 2), q(2, 1), q(-1, 2)]);
    }

    #[test]
    fn family_power_is_exactly_n() {
        for n in 2..=12u32 {
            for a in 2..=7u32 {
                let Ok(s) = Scheme::new(n, a) else { continue };
                let m = Mask::from_scheme(&s);
                assert_eq!(sum_rule_order(&m), n, "N={n} a={a}");
                let f = Symbol::factor(&m, n).unwrap();
                assert_eq!(f.factor.iter().sum::<BigRational>(), q(1, 1));
                assert_eq!(Symbol::factor(&m, n + 1), Err(Error::NotDivisible { power: n + 1, divides: n }));
            }
        }
    }

    #[test]
    fn remainder_is_detected() {
        let m = Mask::new(2, 0, vec![q(1, 1), q(1, 2), q(1, 2)]).unwrap();
        assert_eq!(sum_rule_order(&m), 0);
        assert!(divide_by_b(&[q(1, 1)], 2).is_none());
    }
}
