//! Exact rational numbers at the edges: parsing user text and converting to `f64`.
//!
//! The arithmetic itself is `num-rational`'s [`BigRational`] (arbitrary precision, so overflow
//! cannot happen). This module only reads `"3"`, `"-7/243"`, `"0.125"` or `"1e-3"` exactly and
//! formats values as `"num/den"` or `"int"` (the `Display` of [`BigRational`]).

use crate::error::{Error, Result};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

/// Longest coefficient text accepted, to bound the size of the big integers a user can create.
const MAX_TEXT: usize = 200;
/// Largest decimal exponent accepted in `1e-3` style input.
const MAX_EXPONENT: i64 = 400;

/// Largest integer magnitude every smaller one of which an `f64` holds exactly: `2^53`.
const EXACT_INT: u64 = 1 << 53;

/// The `f64` nearest to `q` (ties to even).
///
/// When numerator and denominator are both at most `2^53` in magnitude they are exact `f64`s,
/// and IEEE 754 division rounds their quotient correctly: the same value `num-rational`'s
/// general conversion finds, at a small part of its cost (a mask of `a = 1001` has thousands
/// of such coefficients). Larger ones take that general path.
pub fn rational_to_f64(q: &BigRational) -> f64 {
    let small = |x: &BigInt| x.magnitude().to_u64().is_some_and(|m| m <= EXACT_INT);
    if small(q.numer()) && small(q.denom()) {
        if let (Some(n), Some(d)) = (q.numer().to_f64(), q.denom().to_f64()) {
            return n / d;
        }
    }
    q.to_f64().unwrap_or(f64::NAN)
}

/// Parses an exact rational: an integer, `num/den`, or a decimal with optional exponent.
///
/// Decimals are read exactly: `"0.1"` is `1/10`, not the nearest `f64`.
pub fn parse_rational(text: &str) -> Result<BigRational> {
    let s = text.trim();
    let bad = |why: &str| Error::InvalidMask { reason: format!("{why} in coefficient {:?}", truncate(s)) };
    if s.is_empty() {
        return Err(bad("empty text"));
    }
    if s.len() > MAX_TEXT {
        return Err(bad(&format!("more than {MAX_TEXT} characters")));
    }
    if let Some((n, d)) = s.split_once('/') {
        let num = parse_decimal(n).ok_or_else(|| bad("not a number before '/'"))?;
        let den = parse_decimal(d).ok_or_else(|| bad("not a number after '/'"))?;
        if den.is_zero() {
            return Err(bad("division by zero"));
        }
        return Ok(num / den);
    }
    parse_decimal(s).ok_or_else(|| bad("not a number"))
}

fn truncate(s: &str) -> String {
    s.chars().take(40).collect()
}

/// `[+-]digits[.digits][(e|E)[+-]digits]`, exactly.
fn parse_decimal(text: &str) -> Option<BigRational> {
    let s = text.trim();
    let (mantissa, exponent) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i64>().ok()?),
        None => (s, 0),
    };
    if exponent.abs() > MAX_EXPONENT {
        return None;
    }
    let (negative, digits) = match mantissa.as_bytes().first()? {
        b'-' => (true, &mantissa[1..]),
        b'+' => (false, &mantissa[1..]),
        _ => (false, mantissa),
    };
    let (int_part, frac_part) = digits.split_once('.').unwrap_or((digits, ""));
    if int_part.is_empty() && frac_part.is_empty() {
        return None;
    }
    if !int_part.bytes().chain(frac_part.bytes()).all(|b| b.is_ascii_digit()) {
        return None;
    }
    let all = format!("{int_part}{frac_part}");
    let mut num: BigInt = all.parse().ok()?;
    if negative {
        num = -num;
    }
    let scale = exponent - frac_part.len() as i64;
    let ten = BigInt::from(10);
    Some(if scale >= 0 {
        BigRational::from_integer(num * ten.pow(scale as u32))
    } else {
        BigRational::new(num, ten.pow((-scale) as u32))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The division shortcut gives num-rational's correctly rounded value, bit for bit,
        /// including at the 2^53 edges.
        #[test]
        fn small_rationals_convert_as_the_general_path(
            n in -(1i64 << 53)..=(1i64 << 53),
            d in 1i64..=(1i64 << 53),
            shift in 0u32..=53,
        ) {
            for (num, den) in [(n, d), (n >> shift, d), (n, (d >> shift).max(1)), (n | 1, (1i64 << 53) - 1)] {
                let x = q(num, den);
                prop_assert_eq!(rational_to_f64(&x).to_bits(), x.to_f64().unwrap().to_bits());
            }
        }
    }

    #[test]
    fn large_rationals_take_the_general_path() {
        let big = BigRational::new(BigInt::from(3) << 200, (BigInt::from(1) << 199) + 1);
        assert_eq!(rational_to_f64(&big), big.to_f64().unwrap());
        assert_eq!(rational_to_f64(&q((1 << 53) + 1, 3)), q((1 << 53) + 1, 3).to_f64().unwrap());
    }

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn parses_exactly() {
        assert_eq!(parse_rational("3").unwrap(), q(3, 1));
        assert_eq!(parse_rational(" -7/243 ").unwrap(), q(-7, 243));
        assert_eq!(parse_rational("0.1").unwrap(), q(1, 10));
        assert_eq!(parse_rational("-.5").unwrap(), q(-1, 2));
        assert_eq!(parse_rational("1e-3").unwrap(), q(1, 1000));
        assert_eq!(parse_rational("2.5E2").unwrap(), q(250, 1));
        assert_eq!(parse_rational("1.5/0.5").unwrap(), q(3, 1));
    }

    #[test]
    fn refuses_garbage() {
        for s in ["", "abc", "1/0", "1/", "/2", "--1", "1e", "1e999999", "0x10", ".", "NaN", "inf", "1,5"] {
            assert!(parse_rational(s).is_err(), "{s:?}");
        }
        let e = parse_rational(&"9".repeat(500)).unwrap_err().to_string();
        assert!(e.starts_with("invalid mask: more than 200 characters in coefficient"), "{e}");
    }

    #[test]
    fn formats_as_fraction_or_integer() {
        assert_eq!(q(-7, 243).to_string(), "-7/243");
        assert_eq!(q(6, 3).to_string(), "2");
        assert_eq!(rational_to_f64(&q(1, 3)), 1.0 / 3.0);
    }
}
