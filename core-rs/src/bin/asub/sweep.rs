//! `asub sweep`: the smoothness of a mask against its parameter, as CSV (one line per value), or
//! with `--boundaries` where the certified class changes.

use super::args::{shown, Args};
use super::csv::{format_bracket, format_f64, format_rational};
use super::mask::{named, user_mask};
use super::Failure;
use asub::{
    boundaries, sweep, Boundary, ParametricMask, BOUNDARY_TOLERANCE, MAX_BISECTION_STEPS, MAX_SWEEP_COUNT,
    MIN_SWEEP_COUNT,
};
use num_rational::BigRational;
use std::io::Write;

/// One CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// `NAME=LO:HI:COUNT` of `sweep`: the name, both ends exact, the count.
fn sweep_range(args: &Args, mask: &ParametricMask) -> Result<(String, BigRational, BigRational, usize), Failure> {
    let Some(name) = mask.parameter() else {
        return Err(Failure::Input("the mask has no parameter to sweep".into()));
    };
    let given = args.param.as_deref().ok_or_else(|| Failure::Input(format!("missing --param {name}=LO:HI:COUNT")))?;
    let parts: Vec<&str> = named(given, name)?.split(':').collect();
    let [lo, hi, count] = parts[..] else {
        return Err(Failure::Input(format!("--param expects {name}=LO:HI:COUNT, got {}", shown(given))));
    };
    let count: usize = count.trim().parse().map_err(|_| {
        let range = format!("from {MIN_SWEEP_COUNT} to {MAX_SWEEP_COUNT}");
        Failure::Input(format!("COUNT must be a whole number {range}, got {}", shown(count)))
    })?;
    Ok((name.to_string(), asub::parse_value(name, lo)?, asub::parse_value(name, hi)?, count))
}

/// A number of a row, empty when there is none (or it is not finite).
fn cell(x: Option<f64>, out: &mut impl Write) -> std::io::Result<()> {
    match x.filter(|v| v.is_finite()) {
        Some(v) => format_f64(v, out),
        None => Ok(()),
    }
}

/// Says on stderr that the bracket of `b` is wider than the tolerance: its bisection used its
/// [`MAX_BISECTION_STEPS`] first (the line in the CSV is the bracket found). The output is not
/// stopped when stderr cannot be written.
fn note_wide(b: &Boundary) {
    let text = |q: &BigRational| {
        let mut bytes = Vec::new();
        let _ = format_rational(q, &mut bytes);
        String::from_utf8_lossy(&bytes).into_owned()
    };
    let (low, high) = format_bracket(&b.low, &b.high);
    let _ = writeln!(
        std::io::stderr(),
        "asub sweep: the class changes between {low} and {high}, a bracket {} wide: wider than {BOUNDARY_TOLERANCE}, \
         because the bisection stops after {MAX_BISECTION_STEPS} analyses",
        text(&b.width()),
    );
}

/// Computes the sweep of `--mask` over `--param NAME=LO:HI:COUNT` and writes it as CSV.
pub(super) fn sweep_csv(args: &Args, out: &mut impl Write) -> Result<(), Failure> {
    let text = args.mask.as_deref().ok_or_else(|| Failure::Input("missing --mask \"p_K,...\"".into()))?;
    let mask = user_mask(args, text)?;
    let (name, lo, hi, count) = sweep_range(args, &mask)?;
    let rows = sweep(&mask, &lo, &hi, count, |_, _| true)?;
    if args.boundaries {
        writeln!(out, "low,high,below,above")?;
        for b in boundaries(&mask, &rows) {
            let (low, high) = format_bracket(&b.low, &b.high);
            writeln!(out, "{low},{high},{},{}", b.below, b.above)?;
            if !b.within_tolerance() {
                note_wide(&b);
            }
        }
        return Ok(());
    }
    writeln!(out, "{},holder_lower,holder_upper,sobolev,class", csv_field(&name))?;
    for row in &rows {
        format_rational(&row.value, out)?;
        for x in [row.holder_lower, row.holder_upper, row.sobolev] {
            out.write_all(b",")?;
            cell(x, out)?;
        }
        writeln!(out, ",{}", csv_field(&row.class))?;
    }
    Ok(())
}
