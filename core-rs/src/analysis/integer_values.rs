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
/// eigenvector with `sum_j phi(j) = 1` or more than one. One solution does not make a scaling
/// function: `1, 1/2, 1/2` (no sum rule, no limit) has one, `1/2, 1/2`; a caller wanting point
/// values asks for continuity first. Exact, and so slow for wide supports of big rationals (45
/// integers of a binary mask of 47 coefficients: 1.8 s); the samples use [`integer_values_f64`].
pub fn integer_values(mask: &Mask) -> Option<(i64, Vec<BigRational>)> {
    integer_values_within(mask, MAX_INTEGER_VALUES)
}

/// [`integer_values`] for supports of at most `most` integers (and at most
/// [`MAX_INTEGER_VALUES`]): `None` for wider ones, without solving. The analysis report asks with
/// a smaller bound, as it is made at every change of a mask (a B-spline's 23 integers took
/// 0.15 s natively, 31 took 0.5 s).
pub fn integer_values_within(mask: &Mask, most: usize) -> Option<(i64, Vec<BigRational>)> {
    if mask.is_interpolatory() {
        return Some((0, vec![BigRational::one()]));
    }
    let a = i64::from(mask.arity());
    let (lo, n) = integer_range(mask).filter(|&(_, n)| n <= most)?;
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

/// `phi` at the integers as doubles, for sampling: [`integer_values`] for an interpolatory mask,
/// else the same system solved in `f64` with partial pivoting. Exact rationals cost too much
/// here: a binary mask of 47 coefficients (45 integers) took 1.8 s natively, and a plot asks for
/// its grid and values several times. `None` where the system has no single solution to
/// rounding (a pivot or the left-over row's residual under `1e-9` of the largest entry), or
/// more than [`MAX_INTEGER_VALUES`] integers.
pub fn integer_values_f64(mask: &Mask) -> Option<(i64, Vec<f64>)> {
    if mask.is_interpolatory() {
        return Some((0, vec![1.0]));
    }
    let (lo, n) = integer_range(mask)?;
    let a = i64::from(mask.arity());
    let p = |k: i64| mask.coefficient(k).to_f64().filter(|x| x.is_finite());
    let mut rows = Vec::with_capacity(n + 1);
    for j in 0..n {
        let mut row = (0..n).map(|i| p(a * (lo + j as i64) - (lo + i as i64))).collect::<Option<Vec<f64>>>()?;
        row[j] -= 1.0;
        row.push(0.0);
        rows.push(row);
    }
    rows.push(vec![1.0; n + 1]);
    let v = solve_f64(rows, n)?;
    // Where the exact values are 0 (at the support's ends) the solve leaves rounding residue.
    let largest = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let nonzero = |x: &f64| x.abs() > 1e-13 * largest;
    let first = v.iter().position(nonzero)?;
    let last = v.iter().rposition(nonzero)?;
    Some((lo + first as i64, v[first..=last].to_vec()))
}

/// The first integer of the support and how many there are, at most [`MAX_INTEGER_VALUES`].
fn integer_range(mask: &Mask) -> Option<(i64, usize)> {
    let a = i64::from(mask.arity());
    let lo = mask.first().div_euclid(a - 1) + i64::from(mask.first().rem_euclid(a - 1) != 0);
    let hi = mask.last().div_euclid(a - 1);
    let n = usize::try_from(hi - lo + 1).ok().filter(|&n| (1..=MAX_INTEGER_VALUES).contains(&n))?;
    Some((lo, n))
}

/// [`unique_solution`] in `f64`: Gauss-Jordan with partial pivoting; `None` when a pivot or the
/// left-over rows' right sides are not clear of rounding.
fn solve_f64(mut rows: Vec<Vec<f64>>, unknowns: usize) -> Option<Vec<f64>> {
    let scale = rows.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let tolerance = 1e-9 * scale;
    for col in 0..unknowns {
        let pivot = (col..rows.len()).max_by(|&r, &s| rows[r][col].abs().total_cmp(&rows[s][col].abs()))?;
        if rows[pivot][col].abs() <= tolerance {
            return None;
        }
        rows.swap(col, pivot);
        let inverse = 1.0 / rows[col][col];
        for x in rows[col].iter_mut() {
            *x *= inverse;
        }
        let pivot_row = rows[col].clone();
        for (r, row) in rows.iter_mut().enumerate() {
            if r != col && row[col] != 0.0 {
                let factor = row[col];
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *x -= factor * p;
                }
            }
        }
    }
    if rows[unknowns..].iter().any(|row| row[unknowns].abs() > tolerance) {
        return None;
    }
    Some(rows[..unknowns].iter().map(|row| row[unknowns]).collect())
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
        for m in [&no_rule, &lopsided] {
            assert_eq!(integer_values_f64(m), None);
        }
    }

    #[test]
    fn doubles_agree_with_the_exact_values() {
        let chaikin = mask(2, -1, &[(1, 4), (3, 4), (3, 4), (1, 4)]);
        assert_eq!(integer_values_f64(&chaikin), Some((0, vec![0.5, 0.5])));
        for (a, degree) in [(2, 3), (2, 9), (3, 4), (5, 3), (2, 20)] {
            let m = Mask::new(a, -3, crate::b_spline_coefficients(a, degree).unwrap()).unwrap();
            let (first, exact) = integer_values(&m).unwrap();
            let (first_f64, v) = integer_values_f64(&m).unwrap();
            // The doubles leave out values under 1e-13 of the largest (degree 20: 1/20! and so on).
            let at = |j: i64| usize::try_from(j - first_f64).ok().and_then(|i| v.get(i)).copied().unwrap_or(0.0);
            for (i, x) in exact.iter().enumerate() {
                let y = at(first + i as i64);
                assert!((x.to_f64().unwrap() - y).abs() < 1e-14, "a = {a}, degree {degree}: {x} against {y}");
            }
            assert!(first_f64 >= first && v.len() <= exact.len(), "a = {a}, degree {degree}");
        }
    }
}
