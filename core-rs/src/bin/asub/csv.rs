//! Points as CSV: read from standard input, written to standard output as they are formatted.
//!
//! Input: 1 to 4 numbers a line, `#` comments and blank lines skipped, a UTF-8 byte order mark at
//! the very start ignored. Output: one point a line in the shortest text that reads back as the
//! same `f64`, streamed through a buffer, so that memory holds the refined points and not also
//! their text. Exact values (`sweep`'s) past the range of an `f64` are written to 17 digits from
//! the exact value ([`format_rational`]).

use super::args::shown;
use super::Failure;
use num_bigint::BigUint;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};
use std::io::{BufRead, Write};

/// The byte order mark some editors write at the start of a UTF-8 file.
const BOM: char = '\u{feff}';

/// Reads CSV points: `(coordinates point after point, dimension)`.
pub(super) fn read_points(input: impl BufRead) -> Result<(Vec<f64>, usize), Failure> {
    let mut coords = Vec::new();
    let mut dim = 0usize;
    for (index, line) in input.lines().enumerate() {
        let number = index + 1;
        let line = line.map_err(|e| Failure::Input(format!("line {number}: cannot read input: {e}")))?;
        let line = if index == 0 { line.strip_prefix(BOM).unwrap_or(&line) } else { &line };
        let body = line.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let fields: Vec<&str> = body.split(',').map(str::trim).collect();
        if fields.len() > asub::MAX_DIM {
            let message = format!("line {number}: {} numbers, at most {} allowed", fields.len(), asub::MAX_DIM);
            return Err(Failure::Input(message));
        }
        if dim == 0 {
            dim = fields.len();
        } else if fields.len() != dim {
            return Err(Failure::Input(format!(
                "line {number}: {} numbers, but earlier lines have {dim}",
                fields.len()
            )));
        }
        for (column, field) in fields.iter().enumerate() {
            let at = format!("line {number}, column {}", column + 1);
            let value: f64 =
                field.parse().map_err(|_| Failure::Input(format!("{at}: {} is not a number", shown(field))))?;
            if !value.is_finite() {
                return Err(Failure::Input(format!("{at}: {} is not a finite number", shown(field))));
            }
            coords.push(value);
        }
    }
    if dim == 0 {
        return Err(Failure::Input("no points on standard input".into()));
    }
    Ok((coords, dim))
}

/// Shortest text that reads back as the same `f64`, in exponent form for very large or small.
pub(super) fn format_f64(x: f64, out: &mut impl Write) -> std::io::Result<()> {
    let magnitude = x.abs();
    if magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
        write!(out, "{x:e}")
    } else {
        write!(out, "{x}")
    }
}

/// The exact `q` as [`format_f64`] writes its nearest `f64`, unless that `f64` does not hold `q`
/// to 17 digits (`q` past the range of an `f64`, where it is infinite, zero or subnormal): then
/// `q` rounded to 17 significant digits from its exact value, in exponent form (`2.5e399`), never
/// `inf` or `NaN`.
pub(super) fn format_rational(q: &BigRational, out: &mut impl Write) -> std::io::Result<()> {
    let nearest = q.to_f64().unwrap_or(f64::NAN);
    if nearest.is_normal() || (nearest == 0.0 && q.is_zero()) {
        format_f64(nearest, out)
    } else {
        out.write_all(scientific(q, 17).as_bytes())
    }
}

/// Both ends of a bracket `low < high`, as [`format_rational`] writes them, unless that makes
/// them the same text (far from 0 the two may round to one double, or to one 17-digit number past
/// a double's range): then with as many significant digits as tell them apart.
pub(super) fn format_bracket(low: &BigRational, high: &BigRational) -> (String, String) {
    let text = |q: &BigRational| {
        let mut bytes = Vec::new();
        let _ = format_rational(q, &mut bytes);
        String::from_utf8_lossy(&bytes).into_owned()
    };
    let (mut l, mut h) = (text(low), text(high));
    let mut digits = 17;
    // Each doubling of the digits; the ends differ by at least 1e-4 and lie within about 1e400 of
    // 0 (the values a parameter takes), so some 410 digits always tell them apart.
    while l == h && low != high && !low.is_zero() && !high.is_zero() && digits < 2048 {
        digits *= 2;
        (l, h) = (scientific(low, digits), scientific(high, digits));
    }
    (l, h)
}

/// `q` (nonzero) rounded to `digits` significant digits (half away from zero), in exponent form
/// with trailing zeros dropped: `-1.25e-400`.
fn scientific(q: &BigRational, digits: u32) -> String {
    let (n, d) = (q.numer().magnitude(), q.denom().magnitude());
    let ten = BigUint::from(10u32);
    // 10^e <= n / d < 10^(e + 1): the digit counts give e or e - 1.
    let length = |x: &BigUint| x.to_string().len() as i64;
    let mut e = length(n) - length(d);
    let at_least = |e: i64| n * ten.pow(e.min(0).unsigned_abs() as u32) >= d * ten.pow(e.max(0) as u32);
    if !at_least(e) {
        e -= 1;
    }
    // m = round(n / d * 10^(digits - 1 - e)), digits digits (or digits + 1 when it rounds up to 10^digits).
    let shift = i64::from(digits) - 1 - e;
    let (num, den) = (n * ten.pow(shift.max(0) as u32), d * ten.pow(shift.min(0).unsigned_abs() as u32));
    let mut m = (num * 2u32 + &den) / (den * 2u32);
    if m >= ten.pow(digits) {
        m /= 10u32;
        e += 1;
    }
    let text = m.to_string();
    let (head, tail) = text.split_at(1);
    let tail = tail.trim_end_matches('0');
    let sign = if q.is_negative() { "-" } else { "" };
    if tail.is_empty() {
        format!("{sign}{head}e{e}")
    } else {
        format!("{sign}{head}.{tail}e{e}")
    }
}

/// Writes `coords` as CSV, `dim` numbers a line.
pub(super) fn write_points(coords: &[f64], dim: usize, out: &mut impl Write) -> std::io::Result<()> {
    for point in coords.chunks_exact(dim) {
        for (i, x) in point.iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            format_f64(*x, out)?;
        }
        out.write_all(b"\n")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;

    fn text(q: &BigRational) -> String {
        let mut out = Vec::new();
        format_rational(q, &mut out).unwrap();
        String::from_utf8(out).unwrap()
    }

    fn power(exponent: u32) -> BigRational {
        BigRational::from_integer(BigInt::from(10u32).pow(exponent))
    }

    #[test]
    fn values_past_an_f64_are_written_from_the_exact_value() {
        let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
        // Within the range of an f64: its shortest text, as before.
        assert_eq!(text(&q(1, 16)), "0.0625");
        assert_eq!(text(&q(0, 1)), "0");
        assert_eq!(text(&(power(300) * q(5, 2))), "2.5e300");
        // Past it: 17 significant digits, never inf, NaN or 0.
        assert_eq!(text(&power(400)), "1e400");
        assert_eq!(text(&-(power(400) * q(5, 2))), "-2.5e400");
        assert_eq!(text(&(power(400) / q(3, 1))), "3.3333333333333333e399");
        assert_eq!(text(&(power(400) * q(2, 3))), "6.6666666666666667e399");
        assert_eq!(text(&(q(1, 1) / power(400))), "1e-400");
        assert_eq!(text(&(q(-2, 3) / power(400))), "-6.6666666666666667e-401");
        // Subnormal: the digits an f64 has no room for.
        assert_eq!(text(&(q(1, 3) / power(310))), "3.3333333333333333e-311");
        // Rounding up to the next power of ten.
        let nines = BigRational::from_integer(BigInt::from(10u32).pow(400) - 1);
        assert_eq!(text(&nines), "1e400");
        assert_eq!(text(&(&nines / power(800))), "1e-400");
    }
}
