//! `asub sweep`: the smoothness of a mask against its parameter, as CSV (one line per value), or
//! with `--boundaries` where the certified class changes: `proven` says whether the class itself
//! changes there or only what the analysis can prove (then a line on stderr says what is left
//! open, and how: the 4-point scheme is C^1 for every small w > 0, but C^1 is proven only from
//! about w = 3/5120).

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
        "asub sweep: the certified class changes between {low} and {high}, a bracket {} wide: \
         wider than {BOUNDARY_TOLERANCE}, because the bisection stops after {MAX_BISECTION_STEPS} analyses",
        text(&b.width()),
    );
}

/// Hölder bounds as `[0.9927, 1.0028]`: to 4 decimals, or in full when those would not tell
/// them apart.
fn bounds_text(lower: f64, upper: f64) -> String {
    if (lower * 1e4).round() == (upper * 1e4).round() {
        format!("[{lower}, {upper}]")
    } else {
        format!("[{lower:.4}, {upper:.4}]")
    }
}

/// Says on stderr what a boundary that is not [`Boundary::proven`] leaves open: `C^m` is proven
/// on one side and neither proven nor refuted on the other (with its bounds, and why they stay
/// apart), so the class need not change there at all.
fn note_open(b: &Boundary) {
    let m = b.proven_class();
    let other = b.other_side();
    let (low, high) = format_bracket(&b.low, &b.high);
    let (at, open_at) = if b.below < b.above { (&high, &low) } else { (&low, &high) };
    let why = if other.stopped_early {
        ", the analysis ran out of time"
    } else if other.work_limited {
        ", the search used its whole work"
    } else {
        ""
    };
    let left = match (&other.error, other.holder_lower, other.holder_upper) {
        (Some(e), _, _) => format!("there is no analysis ({e})"),
        (None, Some(lo), Some(hi)) => {
            format!("C^{m} is neither proven nor refuted (Hölder bounds {}{why})", bounds_text(lo, hi))
        }
        _ => format!("C^{m} is neither proven nor refuted{why}"),
    };
    let _ = writeln!(
        std::io::stderr(),
        "asub sweep: between {low} and {high} only what the analysis proves changes, not the class: \
         C^{m} is proven at {at}; at {open_at} {left}",
    );
}

/// Computes the sweep of `--mask` over `--param NAME=LO:HI:COUNT` and writes it as CSV.
pub(super) fn sweep_csv(args: &Args, out: &mut impl Write) -> Result<(), Failure> {
    let text = args.mask.as_deref().ok_or_else(|| Failure::Input("missing --mask \"p_K,...\"".into()))?;
    let mask = user_mask(args, text)?;
    let (name, lo, hi, count) = sweep_range(args, &mask)?;
    let rows = sweep(&mask, &lo, &hi, count, |_, _| true)?;
    if args.boundaries {
        writeln!(out, "low,high,below,above,proven")?;
        for b in boundaries(&mask, &rows) {
            let (low, high) = format_bracket(&b.low, &b.high);
            writeln!(out, "{low},{high},{},{},{}", b.below, b.above, b.proven())?;
            if !b.within_tolerance() {
                note_wide(&b);
            }
            if !b.proven() {
                note_open(&b);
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
