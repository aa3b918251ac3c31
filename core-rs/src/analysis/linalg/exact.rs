//! Exact rational matrices: the steps of the analysis that must not be rounded.

use super::super::budget::Deadline;
use super::Mat;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// A square matrix of exact rationals, row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RatMat {
    n: usize,
    a: Vec<BigRational>,
}

impl RatMat {
    /// The `n x n` zero matrix.
    pub fn zeros(n: usize) -> RatMat {
        RatMat { n, a: vec![BigRational::zero(); n * n] }
    }

    /// The `n x n` matrix of the fractions `p/q` in `entries`, row by row (for tests).
    #[cfg(test)]
    pub fn from_fractions(n: usize, entries: &[(i64, i64)]) -> RatMat {
        let mut m = RatMat::zeros(n);
        for (k, &(p, q)) in entries.iter().enumerate() {
            m.a[k] = BigRational::new(p.into(), q.into());
        }
        m
    }

    /// Side length.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Entry `(i, j)`.
    pub fn get(&self, i: usize, j: usize) -> &BigRational {
        &self.a[i * self.n + j]
    }

    /// Sets entry `(i, j)`.
    pub fn set(&mut self, i: usize, j: usize, v: BigRational) {
        self.a[i * self.n + j] = v;
    }

    /// `self * other`, exactly, or `None` when `deadline` passes first (checked row by row: a
    /// product of large rationals can take seconds).
    pub fn mul_within(&self, other: &RatMat, deadline: &Deadline) -> Option<RatMat> {
        let n = self.n;
        let mut out = RatMat::zeros(n);
        for i in 0..n {
            if deadline.passed() {
                return None;
            }
            for k in 0..n {
                let x = &self.a[i * n + k];
                if x.is_zero() {
                    continue;
                }
                for j in 0..n {
                    let y = &other.a[k * n + j];
                    if !y.is_zero() {
                        out.a[i * n + j] += x * y;
                    }
                }
            }
        }
        Some(out)
    }

    /// The entries rounded to the nearest `f64`.
    pub fn to_f64(&self) -> Mat {
        Mat { n: self.n, a: self.a.iter().map(crate::rational::rational_to_f64).collect() }
    }
}

/// A rational matrix as `B / D`, `B` an integer matrix and `D > 0` a common denominator: the
/// form the fraction-free determinant wants.
#[derive(Clone, Debug)]
pub struct ScaledMat {
    n: usize,
    b: Vec<BigInt>,
    d: BigInt,
}

impl ScaledMat {
    /// `m` over the least common multiple of its denominators.
    pub fn from_rational(m: &RatMat) -> ScaledMat {
        let d = m.a.iter().fold(BigInt::one(), |d, v| num_integer::Integer::lcm(&d, v.denom()));
        let b = m.a.iter().map(|v| v.numer() * (&d / v.denom())).collect();
        ScaledMat { n: m.n, b, d }
    }

    /// The sign of `det(x I - A)`, the characteristic polynomial at `x`, exactly: `-1`, `0` or
    /// `1`; `None` when `deadline` passes first.
    ///
    /// With `A = B / D` and `x = p / q`, `det(x I - A) = (q D)^-n det(p D I - q B)`, so the sign is
    /// that of the integer determinant, computed by Bareiss's fraction-free elimination (every
    /// division exact, integers growing only linearly): far cheaper than the polynomial's
    /// coefficients.
    pub fn characteristic_sign(&self, x: &BigRational, deadline: &Deadline) -> Option<i8> {
        let n = self.n;
        let (p, q) = (x.numer() * &self.d, x.denom());
        let mut m: Vec<Vec<BigInt>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let diagonal = if i == j { p.clone() } else { BigInt::zero() };
                        diagonal - q * &self.b[i * n + j]
                    })
                    .collect()
            })
            .collect();
        bareiss_sign(&mut m, deadline)
    }
}

/// The sign of the determinant of the integer matrix `m` (destroyed) by Bareiss's elimination:
/// after step `k`, `m[i][j] = (m[k][k] m[i][j] - m[i][k] m[k][j]) / m[k-1][k-1]`, exactly, and the
/// last pivot is the determinant (times the sign of the row swaps).
fn bareiss_sign(m: &mut [Vec<BigInt>], deadline: &Deadline) -> Option<i8> {
    let n = m.len();
    let mut sign = 1i8;
    let mut previous = BigInt::one();
    for k in 0..n {
        if deadline.passed() {
            return None;
        }
        let Some(pivot) = (k..n).find(|&r| !m[r][k].is_zero()) else { return Some(0) };
        if pivot != k {
            m.swap(pivot, k);
            sign = -sign;
        }
        let (done, rest) = m.split_at_mut(k + 1);
        let row = &done[k];
        for other in rest.iter_mut() {
            for j in k + 1..n {
                other[j] = (&other[j] * &row[k] - &other[k] * &row[j]) / &previous;
            }
            other[k] = BigInt::zero();
        }
        previous = row[k].clone();
    }
    Some(if previous.is_positive() { sign } else { -sign })
}

/// The exact rational equal to the finite `f64` `x`.
pub fn f64_to_rational(x: f64) -> Option<BigRational> {
    BigRational::from_float(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn characteristic_signs_exactly() {
        let mut m = RatMat::zeros(2);
        m.set(0, 0, q(1, 2));
        m.set(0, 1, q(1, 3));
        m.set(1, 1, q(-1, 4));
        // det(x I - M) = (x - 1/2)(x + 1/4): zero at the eigenvalues, negative between them.
        let never = Deadline::never();
        let m = ScaledMat::from_rational(&m);
        let sign = |x: BigRational| m.characteristic_sign(&x, &never).unwrap();
        assert_eq!([sign(q(1, 2)), sign(q(-1, 4)), sign(q(0, 1)), sign(q(1, 1)), sign(q(-1, 1))], [0, 0, -1, 1, 1]);
        // A swap of rows on the way: [[0, 2], [3, 0]] has det(x I - M) = x^2 - 6.
        let mut s = RatMat::zeros(2);
        s.set(0, 1, q(2, 1));
        s.set(1, 0, q(3, 1));
        let s = ScaledMat::from_rational(&s);
        let sign = |x: BigRational| s.characteristic_sign(&x, &never).unwrap();
        assert_eq!([sign(q(0, 1)), sign(q(49, 20)), sign(q(12, 5)), sign(q(-5, 2))], [-1, 1, -1, 1]);
        // Against a 4 x 4 with known eigenvalues 1, 2, 3, 4 (a companion matrix).
        let mut c = RatMat::zeros(4);
        for (k, v) in [0, 0, 0, -24, 1, 0, 0, 50, 0, 1, 0, -35, 0, 0, 1, 10].iter().enumerate() {
            c.set(k / 4, k % 4, q(*v, 1));
        }
        // c^2 has eigenvalues 1, 4, 9, 16; a product stops at a passed deadline.
        let c2 = ScaledMat::from_rational(&c.mul_within(&c, &never).unwrap());
        assert_eq!(
            [c2.characteristic_sign(&q(9, 1), &never), c2.characteristic_sign(&q(3, 1), &never)],
            [Some(0), Some(-1)]
        );
        assert!(c.mul_within(&c, &Deadline::after_ms(0)).is_none());
        let c = ScaledMat::from_rational(&c);
        let sign = |x: BigRational| c.characteristic_sign(&x, &never).unwrap();
        assert_eq!(sign(q(3, 1)), 0);
        assert_eq!([sign(q(1, 2)), sign(q(3, 2)), sign(q(5, 2)), sign(q(7, 2)), sign(q(9, 2))], [1, -1, 1, -1, 1]);
        assert_eq!(c.characteristic_sign(&q(1, 2), &Deadline::after_ms(0)), None);
    }
}
