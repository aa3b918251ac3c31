//! The L2-Sobolev exponent of a refinable function.
//!
//! `s(phi) = sup { s : phi in H^s }` from the transition (cascade) operator of the
//! autocorrelation of the reduced symbol (Villemoes, *Wavelet analysis of refinement equations*,
//! SIAM J. Math. Anal. 25, 1994; Eirola 1992; Jia 1995): with `m_0 = a^(k-1) Q` (so
//! `m_0(1) = 1`) and `c_n = sum_j m_{0,j} m_{0,j+n}`, the matrix `(W)_{l,m} = a c_{a l - m}` on
//! `|l|, |m| <= ceil(M / (a - 1))` has spectral radius `rho_2` and
//! `s = k - log_a(rho_2) / 2` (for a B-spline of order `k`: `rho_2 = a`, `s = k - 1/2`). This is
//! a floating-point value (no rigorous margin), exact for stable `phi`.

// Index loops mirror the matrix formulas; `!(x > 0.0)` deliberately also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::budget::Deadline;
use super::difference::difference_mask;
use super::linalg::Mat;
use crate::mask::Mask;
use crate::symbol::sum_rule_order;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// Largest side of the Sobolev transition matrix.
pub const MAX_SOBOLEV_DIMENSION: usize = 129;

/// The L2-Sobolev exponent `s = k - log_a(rho_2) / 2` (module documentation).
pub fn sobolev_exponent(mask: &Mask) -> Option<f64> {
    let k = sum_rule_order(mask);
    if k == 0 {
        return None;
    }
    let q = difference_mask(mask, k).ok()?;
    sobolev_exponent_of(&q, mask.arity(), k, &Deadline::never())
}

/// [`sobolev_exponent`] of the reduced mask `q` (`k` differences taken), or `None` when the
/// deadline passes first.
///
/// Only the `c_n` the matrix reads are summed, each `|n|` once: `n = a l - m` for
/// `|l|, |m| <= ceil(M / (a - 1))` and `|n| <= M`, exactly (a mask of 6,000 coefficients at
/// `a = 1001` summed all `2 M + 1`, 25 million rational products, in 35 s past its deadline).
pub(super) fn sobolev_exponent_of(q: &[BigRational], arity: u32, k: u32, deadline: &Deadline) -> Option<f64> {
    let a = arity as usize;
    let m = q.len() - 1;
    let half = m.div_ceil(a - 1);
    let side = 2 * half + 1;
    if side > MAX_SOBOLEV_DIMENSION {
        return None;
    }
    // m_0 = a^(k-1) q; c_n = sum_j m0_j m0_{j+n} = c_{-n} (index n + M).
    let scale = BigRational::from_integer(BigInt::from(arity).pow(k - 1));
    let m0: Vec<BigRational> = q.iter().map(|x| x * &scale).collect();
    let mut c = vec![BigRational::zero(); 2 * m + 1];
    let mut summed = vec![false; m + 1];
    for li in 0..side as i64 {
        for mi in 0..side as i64 {
            let n = (a as i64 * (li - half as i64) - (mi - half as i64)).unsigned_abs() as usize;
            if n > m || summed[n] {
                continue;
            }
            if deadline.passed() {
                return None;
            }
            let cn: BigRational = m0.iter().zip(&m0[n..]).map(|(x, y)| x * y).sum();
            c[m - n] = cn.clone();
            c[m + n] = cn;
            summed[n] = true;
        }
    }
    let cf: Vec<f64> = c.iter().map(crate::rational::rational_to_f64).collect();
    let mut w = Mat::zeros(side);
    for li in 0..side {
        let l = li as i64 - half as i64;
        for mi in 0..side {
            let mm = mi as i64 - half as i64;
            let n = a as i64 * l - mm;
            if n.unsigned_abs() as usize <= m {
                w.set(li, mi, a as f64 * cf[(n + m as i64) as usize]);
            }
        }
    }
    let rho = w.spectral_radius()?;
    if !(rho > 0.0) {
        return None;
    }
    Some(f64::from(k) - rho.ln() / (2.0 * (arity as f64).ln()))
}
