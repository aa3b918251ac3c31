//! The values `phi(j)` of a scaling function at the integers, exactly, so that the cascade's
//! samples can be made exact for masks that are not interpolatory.
//!
//! The two-scale equation `phi(x) = sum_k p_k phi(a x - k)` at the integers reads
//! `phi(j) = sum_i p_{a j - i} phi(i)`: the vector `v = (phi(j))` of the integers `j` in the
//! support `[k_min / (a - 1), k_max / (a - 1)]` is an eigenvector of eigenvalue 1 of
//! `T = (p_{a j - i})_{j, i}`, normalised by `sum_j phi(j) = 1` (a mask with the sum rule
//! `sum_i p_{a j - i} = 1` has `1` as a left eigenvector of `T`). This is the usual start of the
//! exact evaluation of a refinable function at the a-adic points (as in Daubechies and Lagarias,
//! *Two-scale difference equations I*, SIAM J. Math. Anal. 22, 1991, for a = 2); here the vector
//! is taken only when the system has exactly one solution. An interpolatory mask has
//! `phi(j) = delta_{j,0}` without any solving.
//!
//! With `v`, `L` levels of the cascade `lambda^(L)` (the delta sequence refined `L` times) give
//! `phi` exactly at the a-adic points: `phi(x) = sum_m lambda^(L)_m phi(a^L x - m)`, so
//! `phi(i / a^L) = sum_j phi(j) lambda^(L)_{i - j}`.

use crate::linear::unique_solution;
use crate::mask::Mask;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

/// Most integers in a support solved for exactly (a dense rational system of that size; the
/// quadratic and cubic B-splines have 2 and 3, a 20-coefficient binary mask 19).
pub const MAX_INTEGER_VALUES: usize = 48;

/// `phi(j)` at the integers of the support, exactly, as `(j_0, [phi(j_0), phi(j_0 + 1), ...])`
/// with the zeros at both ends left out (`(0, [1])` for an interpolatory mask). `None` when the
/// support holds more than [`MAX_INTEGER_VALUES`] integers, or when eigenvalue 1 of `T` has no
/// eigenvector with `sum_j phi(j) = 1` or more than one (a mask without the sum rule, or one
/// whose cascade does not converge to a continuous `phi`).
pub fn integer_values(mask: &Mask) -> Option<(i64, Vec<BigRational>)> {
    if mask.is_interpolatory() {
        return Some((0, vec![BigRational::one()]));
    }
    let a = i64::from(mask.arity());
    let lo = mask.first().div_euclid(a - 1) + i64::from(mask.first().rem_euclid(a - 1) != 0);
    let hi = mask.last().div_euclid(a - 1);
    let n = usize::try_from(hi - lo + 1).ok().filter(|&n| (1..=MAX_INTEGER_VALUES).contains(&n))?;
    // Rows 0..n: (T - I) v = 0; row n: sum v = 1. Columns 0..n: v; column n: the right side.
    let mut rows: Vec<Vec<BigRational>> = (0..n)
        .map(|j| {
            let mut row: Vec<BigRational> =
                (0..n).map(|i| mask.coefficient(a * (lo + j as i64) - (lo + i as i64))).collect();
            row[j] -= BigRational::one();
            row.push(BigRational::zero());
            row
        })
        .collect();
    rows.push(vec![BigRational::one(); n + 1]);
    let v = unique_solution(rows, n)?;
    let first = v.iter().position(|x| !x.is_zero())?;
    let last = v.iter().rposition(|x| !x.is_zero())?;
    Some((lo + first as i64, v[first..=last].to_vec()))
}

/// [`integer_values`] as doubles, or `None` where it is `None` or a value does not round to a
/// finite double.
pub fn integer_values_f64(mask: &Mask) -> Option<(i64, Vec<f64>)> {
    let (first, v) = integer_values(mask)?;
    let v: Option<Vec<f64>> = v.iter().map(|x| x.to_f64().filter(|f| f.is_finite())).collect();
    Some((first, v?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;

    fn q(p: i64, d: i64) -> BigRational {
        BigRational::new(BigInt::from(p), BigInt::from(d))
    }

    fn mask(arity: u32, first: i64, coefficients: &[(i64, i64)]) -> Mask {
        Mask::new(arity, first, coefficients.iter().map(|&(p, d)| q(p, d)).collect()).unwrap()
    }

    #[test]
    fn b_splines_have_their_known_values_at_the_integers() {
        // Chaikin (the quadratic B-spline on [-1, 2]): phi(0) = phi(1) = 1/2.
        let chaikin = mask(2, -1, &[(1, 4), (3, 4), (3, 4), (1, 4)]);
        assert_eq!(integer_values(&chaikin), Some((0, vec![q(1, 2), q(1, 2)])));
        // The cubic B-spline on [-2, 2]: 1/6, 2/3, 1/6.
        let cubic = mask(2, -2, &[(1, 8), (1, 2), (3, 4), (1, 2), (1, 8)]);
        assert_eq!(integer_values(&cubic), Some((-1, vec![q(1, 6), q(2, 3), q(1, 6)])));
        // The ternary quadratic B-spline, (1 + z + z^2)^3 / 9, on [-1, 2]: 1/2 at 0 and 1 too.
        let ternary = mask(3, -2, &[(1, 9), (3, 9), (6, 9), (7, 9), (6, 9), (3, 9), (1, 9)]);
        assert_eq!(integer_values(&ternary), Some((0, vec![q(1, 2), q(1, 2)])));
    }

    #[test]
    fn interpolatory_masks_are_delta_and_bad_ones_have_none() {
        let dlg = mask(2, -3, &[(-1, 16), (0, 1), (9, 16), (1, 1), (9, 16), (0, 1), (-1, 16)]);
        assert_eq!(integer_values(&dlg), Some((0, vec![BigRational::one()])));
        // Without the sum rule (p_0 = 0, p_-1 + p_1 = 2) eigenvalue 1 has a plane of eigenvectors.
        let no_rule = mask(2, -1, &[(1, 1), (0, 1), (1, 1)]);
        assert_eq!(integer_values(&no_rule), None);
        let lopsided = mask(2, 0, &[(3, 2), (1, 2)]);
        assert_eq!(integer_values(&lopsided), None, "sum rule fails: p_0 = 3/2, p_1 = 1/2");
    }
}
