//! Lagrange basis weights, exact (rational) and in floating point.
//!
//! Every scheme of the family is Lagrange interpolation: the new point at parameter `t` is
//! `sum_j L_j(t) x_j` with `L_j(t) = prod_{i != j} (t - x_i) / (x_j - x_i)` on integer nodes.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Exact Lagrange weights `L_j(t)` on the integer `nodes` at `t = t_num / t_den` (`t_den > 0`).
///
/// The nodes must be distinct. With `t` written as `t_num / t_den`, each weight is the integer
/// quotient `prod_{i != j} (t_num - t_den x_i) / (t_den^(M-1) prod_{i != j} (x_j - x_i))`, in
/// lowest terms. It is computed in the smallest arithmetic that holds it (one `i128` quotient,
/// 256 bits, else big integers), always to the same exact value: a mask of `a = 1001` has up to
/// 12,000 weights, and a page waits for them.
pub fn lagrange_weights(nodes: &[i64], t_num: i64, t_den: i64) -> Vec<BigRational> {
    debug_assert!(t_den > 0);
    // Up to 7 nodes one i128 quotient is quickest; beyond, its numbers near 2^127 make the final
    // gcd slow (a 128-bit division per step) and the 256-bit path wins.
    let i128_first = nodes.len() <= 7;
    let weight = |j: usize| {
        let quick = if i128_first { weight_product_i128(nodes, j, t_num, t_den) } else { None };
        quick
            .or_else(|| weight_u256(nodes, j, t_num, t_den))
            .or_else(|| weight_product_i128(nodes, j, t_num, t_den))
            .unwrap_or_else(|| weight_by_factors(nodes, j, t_num, t_den))
    };
    (0..nodes.len()).map(weight).collect()
}
/// The weight as one quotient of two products in machine integers, reduced once at the end: the
/// quickest path, for all the family's schemes of up to 7 points at `a = 1001`. `None` on an
/// overflow.
fn weight_product_i128(nodes: &[i64], j: usize, t_num: i64, t_den: i64) -> Option<BigRational> {
    let mut num = 1i128;
    let mut den = i128::from(t_den).checked_pow(nodes.len().saturating_sub(1) as u32)?;
    for (i, &xi) in nodes.iter().enumerate() {
        if i != j {
            num = num.checked_mul(i128::from(t_num) - i128::from(t_den) * i128::from(xi))?;
            den = den.checked_mul(i128::from(nodes[j]) - i128::from(xi))?;
        }
    }
    if num == 0 {
        return Some(BigRational::zero());
    }
    // At most the smaller magnitude: it leaves i128 only when both are 2^127.
    let g = i128::try_from(gcd(num.unsigned_abs(), den.unsigned_abs())).ok()?;
    let (mut num, mut den) = (num / g, den / g);
    if den < 0 {
        (num, den) = (num.checked_neg()?, den.checked_neg()?);
    }
    Some(BigRational::new_raw(BigInt::from(num), BigInt::from(den)))
}

/// [`weight_by_factors`] in 256-bit machine arithmetic: the family's weights of up to 12 points at
/// `a = 1001` have numerators of about 250 bits, products of factors below `2^23`, and a big
/// integer (an allocation per operation) made them 100 ms of a page's start in wasm. `None` when a
/// factor is not below `2^32` or a product leaves 256 bits.
fn weight_u256(nodes: &[i64], j: usize, t_num: i64, t_den: i64) -> Option<BigRational> {
    let small = |x: i128| u32::try_from(x.unsigned_abs()).ok().filter(|&x| x != 0);
    let mut num = U256::ONE;
    let mut negative = false;
    let mut factors: Vec<u32> = Vec::with_capacity(2 * nodes.len());
    for (i, &xi) in nodes.iter().enumerate() {
        if i != j {
            let f = i128::from(t_num) - i128::from(t_den) * i128::from(xi);
            if f == 0 {
                return Some(BigRational::zero());
            }
            let gap = i128::from(nodes[j]) - i128::from(xi);
            negative ^= (f < 0) ^ (gap < 0);
            num.mul_small(small(f)?)?;
            factors.push(small(i128::from(t_den))?);
            factors.push(small(gap)?);
        }
    }
    // The reduction holds for any split of the denominator into factors: grouping them into
    // products below 2^32 takes a third of the steps.
    let mut chunks: Vec<u32> = Vec::with_capacity(factors.len());
    for f in factors {
        match chunks.last_mut() {
            Some(last) if u64::from(*last) * u64::from(f) <= u64::from(u32::MAX) => *last *= f,
            _ => chunks.push(f),
        }
    }
    let mut den = U256::ONE;
    for f in chunks {
        let g = gcd(u64::from(num.rem_small(f)), u64::from(f)) as u32;
        num.div_small(g);
        den.mul_small(f / g)?;
    }
    let sign = if negative { num_bigint::Sign::Minus } else { num_bigint::Sign::Plus };
    Some(BigRational::new_raw(BigInt::from_biguint(sign, num.to_biguint()), BigInt::from(den.to_biguint())))
}

/// An unsigned 256-bit integer as eight 32-bit limbs, least significant first: only what the
/// weights need (times, over and modulo a number below `2^32`), in 64-bit steps, which wasm and
/// every CPU do natively (128-bit division is a slow library call).
#[derive(Clone, Copy)]
struct U256([u32; 8]);

impl U256 {
    const ONE: U256 = U256([1, 0, 0, 0, 0, 0, 0, 0]);

    /// `self *= m`; `None` (and `self` spoilt) when the product leaves 256 bits.
    fn mul_small(&mut self, m: u32) -> Option<()> {
        let mut carry = 0u64;
        for limb in &mut self.0 {
            let wide = u64::from(*limb) * u64::from(m) + carry;
            *limb = wide as u32;
            carry = wide >> 32;
        }
        (carry == 0).then_some(())
    }

    /// `self % d` (`d > 0`).
    fn rem_small(&self, d: u32) -> u32 {
        self.0.iter().rev().fold(0u32, |r, &limb| (((u64::from(r) << 32) | u64::from(limb)) % u64::from(d)) as u32)
    }

    /// `self /= d` (`d > 0`; the remainder is dropped).
    fn div_small(&mut self, d: u32) {
        let mut r = 0u64;
        for limb in self.0.iter_mut().rev() {
            let wide = (r << 32) | u64::from(*limb);
            *limb = (wide / u64::from(d)) as u32;
            r = wide % u64::from(d);
        }
    }

    fn to_biguint(self) -> num_bigint::BigUint {
        num_bigint::BigUint::new(self.0.to_vec())
    }
}

/// The weight with a big-integer numerator, reduced without a big-integer gcd: the denominator
/// `t_den^(M-1) prod (x_j - x_i)` is a product of machine-sized factors, and dividing out
/// `gcd(num, f)` factor by factor leaves `num / gcd(num, den)` (for each prime `p` the steps take
/// `min(v_p(num), v_p(den))` in all). Each step is a big number modulo or over a small one.
fn weight_by_factors(nodes: &[i64], j: usize, t_num: i64, t_den: i64) -> BigRational {
    let mut num = BigInt::one();
    let mut factors: Vec<i128> = Vec::with_capacity(2 * nodes.len());
    for (i, &xi) in nodes.iter().enumerate() {
        if i != j {
            let f = i128::from(t_num) - i128::from(t_den) * i128::from(xi);
            if f == 0 {
                return BigRational::zero();
            }
            num *= f;
            factors.push(i128::from(t_den));
            factors.push(i128::from(nodes[j]) - i128::from(xi));
        }
    }
    let mut den = BigInt::one();
    for f in factors {
        let size = f.unsigned_abs();
        let rest = (&num % size).magnitude().to_u128().unwrap_or(0);
        let g = gcd(rest, size);
        num /= g;
        den *= f / g as i128;
    }
    if den.is_negative() {
        (num, den) = (-num, -den);
    }
    BigRational::new_raw(num, den)
}

/// Greatest common divisor by Euclid's algorithm, `gcd(0, b) = b`: for `u64` (native in wasm)
/// and for `u128` (the i128 quotient and the big-integer path).
fn gcd<T: Copy + PartialEq + Default + std::ops::Rem<Output = T>>(mut a: T, mut b: T) -> T {
    while a != T::default() {
        (a, b) = (b % a, a);
    }
    b
}

/// The weight `L_j(t)` of [`lagrange_weights`] in big integers throughout, reduced by
/// `BigRational::new`: the reference the other paths are tested against.
#[cfg(test)]
fn weight_big(nodes: &[i64], j: usize, t_num: i64, t_den: i64) -> BigRational {
    let mut num = BigInt::one();
    let mut den = BigInt::from(t_den).pow(nodes.len().saturating_sub(1) as u32);
    for (i, &xi) in nodes.iter().enumerate() {
        if i != j {
            num *= BigInt::from(t_num) - BigInt::from(t_den) * BigInt::from(xi);
            den *= BigInt::from(nodes[j]) - BigInt::from(xi);
        }
    }
    if num.is_zero() {
        BigRational::zero()
    } else {
        BigRational::new(num, den)
    }
}

/// Floating-point Lagrange weights on the nodes `0 ..= count - 1` at `t = s / a`, into `out`.
///
/// Each factor `s - a i` and `j - i` is an exact integer, so each weight carries at most about
/// `2 count` roundings: relative error below `1e-14` for the sizes used here. Used for the
/// one-sided stencils at the ends of open polylines, where the window depends on the length.
pub fn lagrange_weights_f64(count: usize, s: i64, a: i64, out: &mut [f64]) {
    let af = a as f64;
    for (j, w) in out.iter_mut().enumerate().take(count) {
        let mut num = 1.0;
        let mut den = 1.0;
        for i in 0..count {
            if i != j {
                num *= (s - a * i as i64) as f64;
                den *= (j as f64 - i as f64) * af;
            }
        }
        *w = num / den;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn quick_paths_give_the_big_integer_weights() {
        // The family's nodes (odd and even N up to 12) at phases of small and large arities: the
        // i128 quotient where it fits, and the factor-by-factor reduction always, give the
        // big-integer weight in the same lowest terms (the text of a coefficient must not
        // change); the i128 quotient fits for every N <= 7 at a = 1001.
        for points in 2..=12i64 {
            let nodes: Vec<i64> = if points % 2 == 1 {
                (-(points / 2)..=points / 2).collect()
            } else {
                (1 - points / 2..=points / 2).collect()
            };
            for a in [2i64, 3, 7, 64, 1000, 1001] {
                for l in (-a..=a).step_by((a / 16).max(1) as usize) {
                    for j in 0..nodes.len() {
                        let big = weight_big(&nodes, j, l, a);
                        let parts = |w: &BigRational| (w.numer().clone(), w.denom().clone());
                        match weight_product_i128(&nodes, j, l, a) {
                            Some(quick) => assert_eq!(parts(&quick), parts(&big), "N={points} a={a} l={l}"),
                            None => assert!(points > 7, "N={points} a={a} l={l} j={j} overflowed i128"),
                        }
                        assert_eq!(parts(&weight_by_factors(&nodes, j, l, a)), parts(&big), "N={points} a={a} l={l}");
                        let wide = weight_u256(&nodes, j, l, a).expect("the family fits 256 bits");
                        assert_eq!(parts(&wide), parts(&big), "N={points} a={a} l={l} (256 bits)");
                    }
                }
            }
        }
    }

    #[test]
    fn huge_nodes_and_parameters_leave_the_machine_paths() {
        // Factors of 2^80 and more fit neither path: the big-integer reduction answers, exactly.
        let nodes = [-(1i64 << 40), 0, 1 << 40, 3 << 40];
        let (t_num, t_den) = (3, (1i64 << 40) + 1);
        for j in 0..nodes.len() {
            assert!(weight_u256(&nodes, j, t_num, t_den).is_none());
            let big = weight_big(&nodes, j, t_num, t_den);
            assert_eq!(lagrange_weights(&nodes, t_num, t_den)[j], big);
        }
        let sum: BigRational = lagrange_weights(&nodes, t_num, t_den).into_iter().sum();
        assert_eq!(sum, BigRational::one());
    }

    #[test]
    fn ternary_three_point_weights() {
        // (22): new point 3k+1 = -1/9 x_{k-1} + 8/9 x_k + 2/9 x_{k+1}.
        assert_eq!(lagrange_weights(&[-1, 0, 1], 1, 3), vec![q(-1, 9), q(8, 9), q(2, 9)]);
        assert_eq!(lagrange_weights(&[-1, 0, 1], -1, 3), vec![q(2, 9), q(8, 9), q(-1, 9)]);
    }

    #[test]
    fn weights_at_a_node_are_a_unit_vector() {
        assert_eq!(lagrange_weights(&[-2, -1, 0, 1, 2], 0, 5), vec![q(0, 1), q(0, 1), q(1, 1), q(0, 1), q(0, 1)]);
    }

    #[test]
    fn float_weights_match_exact_ones() {
        let exact = lagrange_weights(&[0, 1, 2, 3, 4], 7, 5);
        let mut w = [0.0; 5];
        lagrange_weights_f64(5, 7, 5, &mut w);
        for (e, f) in exact.iter().zip(w) {
            let e = crate::rational::rational_to_f64(e);
            assert!((e - f).abs() <= 1e-15 * e.abs().max(1.0), "{e} {f}");
        }
    }
}
