//! Smoothness against the shape parameter: the certified analysis of a parametric mask at
//! equally spaced exact values, and the places where the certified class changes.
//!
//! The values are `lo + (hi - lo) j / (count - 1)`, `j = 0 .. count - 1`, exact rationals, so
//! `lo` and `hi` are both analysed and no rounding drifts along the range. At each value the mask
//! is evaluated exactly ([`ParametricMask::at`]) and analysed by [`crate::smoothness`] (the
//! default work budget and time budget): certified Hölder bounds, the Sobolev estimate and the
//! class. Where two neighbouring values have different certified classes (the largest `m` with
//! `C^m` proven), [`boundaries`] bisects, in exact rationals, until the interval is at most
//! [`BOUNDARY_TOLERANCE`] wide, or [`MAX_BISECTION_STEPS`] values have been analysed (a range too
//! wide for plain halving to finish in the steps left is split by magnitude, so that `[0, 1e300]`
//! takes tens of steps, not a thousand; every other range is halved as it always was). The
//! boundary so found is that of the *certified* class: near a boundary where the Hölder exponent
//! tends to an integer only slowly (the 4-point scheme at `w -> 0+`), the proof of `C^m` needs a
//! tighter bound than the work budget allows, and the certified region ends a little inside the
//! true one.
//!
//! So a change of the certified class is one of two kinds, and [`Boundary::proven`] tells them
//! apart. Where one side proves `C^m` and the other proves "not `C^m`" (the 4-point scheme at
//! `w* = 0.19273`: "C^1, not C^2" below, "C^0, not C^1" above) the class itself changes in the
//! bracket. Where the other side leaves `C^m` open (its bounds bracket the integer `m`: "C^0, not
//! C^2" at `w = 1/2048`, the search having used its whole work) only what the analysis can prove
//! changes there, and nothing is known of the class: the 4-point scheme is `C^1` for every
//! `0 < w < w*` (Dyn, Gregory and Levin 1987; Hechler, Mößner and Reif 2009), yet `C^1` is proven
//! only from about `w = 3/5120`.

use crate::analysis::smoothness;
use crate::error::{Error, Result};
use crate::user::parametric::ParametricMask;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Most values in one sweep.
pub const MAX_SWEEP_COUNT: usize = 10_000;
/// Fewest values in one sweep (its two ends).
pub const MIN_SWEEP_COUNT: usize = 2;
/// Width to which class boundaries are located: `1e-4`.
pub const BOUNDARY_TOLERANCE: f64 = 1e-4;
/// Most values analysed to locate one class boundary. These steps locate to
/// [`BOUNDARY_TOLERANCE`] any boundary up to about `1e12` in magnitude, whatever the range (one
/// too wide for halving to finish in the steps left is split by magnitude until it is not:
/// `[0, 2.5e307]` takes about 50 steps in all); the bracket of a boundary farther out is reported as
/// these steps leave it ([`Boundary::within_tolerance`] is `false`), rather than analysing the
/// mask at a thousand values.
pub const MAX_BISECTION_STEPS: u32 = 64;

/// The analysis at one parameter value.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// The parameter value, exact.
    pub value: BigRational,
    /// Certified lower Hölder bound (`None` when the analysis failed).
    pub holder_lower: Option<f64>,
    /// Upper Hölder bound.
    pub holder_upper: Option<f64>,
    /// L2-Sobolev exponent estimate.
    pub sobolev: Option<f64>,
    /// Largest `m` with `C^m` proven; `-1` when not even continuity is proven.
    pub continuity: i32,
    /// Smallest `j` with "not `C^j`" proven, if any: `Some(0)` also for a mask that satisfies no
    /// sum rule (the scheme does not converge, so there is no continuous limit). The class is
    /// settled when `j = continuity + 1`; below `j - 1` it leaves `C^(continuity + 1)` open.
    pub not_continuity: Option<u32>,
    /// The class in words ("C^1, not C^2", "does not converge", ...).
    pub class: String,
    /// Whether the search for the bounds used its whole fixed work and left them apart (more time
    /// would not narrow them), as [`crate::AnalysisReport::work_limited`].
    pub work_limited: bool,
    /// Whether the analysis ran out of time: the bounds hold but are not tight.
    pub stopped_early: bool,
    /// Whether the typed decimals were snapped at this value.
    pub snapped: bool,
    /// Why there is no analysis, when there is none.
    pub error: Option<String>,
}

impl SweepRow {
    /// The value rounded to `f64`.
    pub fn value_f64(&self) -> f64 {
        self.value.to_f64().unwrap_or(f64::NAN)
    }

    /// Whether the class is settled: `C^m` and "not `C^(m + 1)`" both proven (or "not `C^0`"
    /// with nothing proven). `false` for a value without an analysis.
    pub fn settled(&self) -> bool {
        self.not_continuity.map(i64::from) == Some(i64::from(self.continuity) + 1)
    }

    /// Whether "not `C^m`" is proven here.
    pub fn refutes(&self, m: i32) -> bool {
        self.not_continuity.is_some_and(|j| i64::from(j) <= i64::from(m))
    }
}

/// `lo <= hi`, or an error saying which way a range goes.
fn ordered(lo: &BigRational, hi: &BigRational) -> Result<()> {
    if lo > hi {
        let detail = format!("{lo} is above hi = {hi}: a range goes up from lo to hi");
        return Err(Error::OutOfRange { what: "lo", detail });
    }
    Ok(())
}

/// `count` equally spaced exact values from `lo` to `hi` inclusive.
///
/// Errors: `count` outside `2..=10_000`, or `lo > hi`.
pub fn sweep_values(lo: &BigRational, hi: &BigRational, count: usize) -> Result<Vec<BigRational>> {
    if !(MIN_SWEEP_COUNT..=MAX_SWEEP_COUNT).contains(&count) {
        return Err(Error::OutOfRange {
            what: "sweep count",
            detail: format!("{count} values, from {MIN_SWEEP_COUNT} to {MAX_SWEEP_COUNT} allowed"),
        });
    }
    ordered(lo, hi)?;
    let steps = BigInt::from(count - 1);
    Ok((0..count).map(|j| lo + (hi - lo) * BigRational::new(BigInt::from(j), steps.clone())).collect())
}

/// The analysis of `mask` at `value` (a row; failures are recorded in it, not returned).
pub fn smoothness_at(mask: &ParametricMask, value: &BigRational) -> SweepRow {
    let failed = |error: String, class: &str| SweepRow {
        value: value.clone(),
        holder_lower: None,
        holder_upper: None,
        sobolev: None,
        continuity: -1,
        not_continuity: None,
        class: class.into(),
        work_limited: false,
        stopped_early: false,
        snapped: false,
        error: Some(error),
    };
    let evaluated = match mask.at(Some(value)) {
        Ok(e) => e,
        Err(e) => return failed(e.to_string(), "not a mask"),
    };
    match smoothness(&evaluated.mask) {
        Ok(s) => SweepRow {
            value: value.clone(),
            holder_lower: Some(s.holder.lower),
            holder_upper: Some(s.holder.upper),
            sobolev: s.sobolev,
            continuity: s.continuity,
            not_continuity: s.not_continuity,
            class: s.class(),
            // As the analysis report says it: never both (out of time, more time may narrow them).
            work_limited: s.jsr.work_limited && !s.stopped_early,
            stopped_early: s.stopped_early,
            snapped: evaluated.snapped.is_some(),
            error: None,
        },
        Err(e) => {
            let diverges = crate::symbol::sum_rule_order(&evaluated.mask) == 0;
            let class = if diverges { "does not converge" } else { "not analysed" };
            let not_continuity = diverges.then_some(0);
            SweepRow { snapped: evaluated.snapped.is_some(), not_continuity, ..failed(e.to_string(), class) }
        }
    }
}

/// The analysis at `count` values from `lo` to `hi`; `progress(done, count)` is called after
/// each value and stops the sweep when it returns `false` (the rows so far are returned).
pub fn sweep(
    mask: &ParametricMask,
    lo: &BigRational,
    hi: &BigRational,
    count: usize,
    mut progress: impl FnMut(usize, usize) -> bool,
) -> Result<Vec<SweepRow>> {
    if mask.parameter().is_none() {
        return Err(Error::InvalidMask { reason: "the mask has no parameter to sweep".into() });
    }
    let values = sweep_values(lo, hi, count)?;
    let mut rows = Vec::with_capacity(count);
    for (done, value) in values.iter().enumerate() {
        rows.push(smoothness_at(mask, value));
        if !progress(done + 1, count) {
            break;
        }
    }
    Ok(rows)
}

/// A change of the certified class between two parameter values at most
/// [`BOUNDARY_TOLERANCE`] apart (unless [`MAX_BISECTION_STEPS`] did not take it so far: see
/// [`Boundary::within_tolerance`]): a change of the class itself when [`Boundary::proven`], else
/// only of what the analysis can prove (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Boundary {
    /// The value on the low side.
    pub low: BigRational,
    /// The value on the high side.
    pub high: BigRational,
    /// Certified continuity (largest `m` with `C^m` proven, `-1` none) at `low`.
    pub below: i32,
    /// The same at `high`.
    pub above: i32,
    /// The analysis at `low`.
    pub at_low: SweepRow,
    /// The analysis at `high`.
    pub at_high: SweepRow,
}

/// [`BOUNDARY_TOLERANCE`], exact.
fn tolerance() -> BigRational {
    BigRational::new(BigInt::from(1), BigInt::from(10_000))
}

impl Boundary {
    /// `high - low`, exact.
    pub fn width(&self) -> BigRational {
        &self.high - &self.low
    }

    /// Whether the bracket is at most [`BOUNDARY_TOLERANCE`] wide: `false` when the bisection
    /// used its [`MAX_BISECTION_STEPS`] first.
    pub fn within_tolerance(&self) -> bool {
        self.width() <= tolerance()
    }

    /// The higher of the two certified classes, `m`: `C^m` is proven on one side.
    pub fn proven_class(&self) -> i32 {
        self.below.max(self.above)
    }

    /// The side that does not prove `C^m` ([`Boundary::proven_class`]): `at_low` or `at_high`.
    pub fn other_side(&self) -> &SweepRow {
        if self.below < self.above {
            &self.at_low
        } else {
            &self.at_high
        }
    }

    /// Whether the class itself changes in the bracket: the other side proves "not `C^m`". When
    /// it does not, `C^m` is neither proven nor refuted there (its bounds bracket the integer, or
    /// it has no analysis) and only what the analysis can prove changes.
    pub fn proven(&self) -> bool {
        self.other_side().refutes(self.proven_class())
    }
}

/// The class boundaries between neighbouring rows of a sweep, each bisected to
/// [`BOUNDARY_TOLERANCE`] (in at most [`MAX_BISECTION_STEPS`] analyses).
pub fn boundaries(mask: &ParametricMask, rows: &[SweepRow]) -> Vec<Boundary> {
    rows.windows(2)
        .filter(|pair| pair[0].continuity != pair[1].continuity)
        .map(|pair| bisect(mask, &pair[0], &pair[1]))
        .collect()
}

/// The class boundary between `lo` and `hi`, bisected to [`BOUNDARY_TOLERANCE`]; `None` when
/// their certified classes agree.
///
/// Errors: `lo > hi` (as [`sweep_values`]), refused before anything is analysed; it answered
/// `None`, "the same class on both sides", for a reversed range across a boundary.
pub fn boundary_between(mask: &ParametricMask, lo: &BigRational, hi: &BigRational) -> Result<Option<Boundary>> {
    ordered(lo, hi)?;
    let (below, above) = (smoothness_at(mask, lo), smoothness_at(mask, hi));
    Ok((below.continuity != above.continuity).then(|| bisect(mask, &below, &above)))
}

/// Bisects between two values of different certified class, in exact rationals.
fn bisect(mask: &ParametricMask, low: &SweepRow, high: &SweepRow) -> Boundary {
    bisect_with(|value| smoothness_at(mask, value), low, high)
}

/// Bisects between two rows of different class, `analyse(value)` the row at a value: at most
/// [`MAX_BISECTION_STEPS`] values are tried, split by [`split`].
fn bisect_with(mut analyse: impl FnMut(&BigRational) -> SweepRow, low: &SweepRow, high: &SweepRow) -> Boundary {
    let tolerance = tolerance();
    let (mut lo, mut hi) = (low.value.clone(), high.value.clone());
    let (mut at_low, mut at_high) = (low.clone(), high.clone());
    for step in 0..MAX_BISECTION_STEPS {
        let width = &hi - &lo;
        if width <= tolerance {
            break;
        }
        // Halving while it can still reach the tolerance in the steps left (so that every range
        // plain halving could finish is bisected exactly as before the cap), by magnitude beyond.
        let halvings_reach = &tolerance * BigRational::from_integer(BigInt::one() << (MAX_BISECTION_STEPS - step));
        let mid = if width <= halvings_reach { midpoint(&lo, &hi) } else { split(&lo, &hi) };
        let row = analyse(&mid);
        // The half whose ends still differ, the low one first: the lowest change is found.
        if row.continuity == at_low.continuity {
            (lo, at_low) = (mid, row);
        } else {
            (hi, at_high) = (mid, row);
        }
    }
    Boundary { low: lo, high: hi, below: at_low.continuity, above: at_high.continuity, at_low, at_high }
}

/// `(lo + hi) / 2`.
fn midpoint(lo: &BigRational, hi: &BigRational) -> BigRational {
    (lo + hi) / BigRational::from_integer(BigInt::from(2))
}

/// Where to split `[lo, hi]` (`lo < hi`) too wide for plain halving to finish in the steps left:
/// the midpoint, unless the interval spans magnitudes of
/// more than a factor 4 beyond 1, where the midpoint would take one step for each power of two
/// (a thousand for `[0, 1e300]`). There it is `0` when the ends have opposite signs, and
/// otherwise a power of two at about the geometric mean of the ends' magnitudes (the low one
/// taken as at least 1): a boundary anywhere in `[0, 2^k]` is then bracketed between powers of
/// two in about `log2 k` steps.
fn split(lo: &BigRational, hi: &BigRational) -> BigRational {
    let one = BigRational::one();
    let four = BigRational::from_integer(BigInt::from(4));
    if lo.is_negative() && hi.is_positive() {
        if -lo > four || *hi > four {
            return BigRational::zero();
        }
    } else if hi.is_positive() || lo.is_negative() {
        // Both ends on one side of 0 (one of them maybe 0): the magnitudes, small then large.
        let (small, large) = if hi.is_positive() { (lo.clone(), hi.clone()) } else { (-hi, -lo) };
        let small = if small > one { small } else { one };
        if large > &small * &four {
            // floor(log2) of both is at least 0 and differs by at least 2, so the power of two
            // 2^m, m = ceil((e_small + e_large) / 2), is strictly between them.
            let m = (floor_log2(&small) + floor_log2(&large)).div_ceil(2);
            let power = BigRational::from_integer(BigInt::one() << m);
            return if hi.is_positive() { power } else { -power };
        }
    }
    midpoint(lo, hi)
}

/// `floor(log2(q))` for `q >= 1`.
fn floor_log2(q: &BigRational) -> u64 {
    let (n, d) = (q.numer().magnitude(), q.denom().magnitude());
    // n / d lies in (2^(bits(n) - bits(d) - 1), 2^(bits(n) - bits(d) + 1)).
    let e = n.bits().saturating_sub(d.bits());
    if *n >= d << e {
        e
    } else {
        e.saturating_sub(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn values_are_exact_and_inclusive() {
        let v = sweep_values(&q(0, 1), &q(1, 3), 4).unwrap();
        assert_eq!(v, [q(0, 1), q(1, 9), q(2, 9), q(1, 3)]);
        assert_eq!(sweep_values(&q(1, 2), &q(1, 2), 2).unwrap(), [q(1, 2), q(1, 2)]);
        for bad in [0usize, 1, MAX_SWEEP_COUNT + 1] {
            let e = sweep_values(&q(0, 1), &q(1, 1), bad).unwrap_err().to_string();
            assert!(e.contains("10000"), "{e}");
        }
        assert!(sweep_values(&q(1, 1), &q(0, 1), 3).is_err());
        assert_eq!(sweep_values(&q(0, 1), &q(1, 1), MAX_SWEEP_COUNT).unwrap().len(), MAX_SWEEP_COUNT);
    }

    /// The boundary that `bisect_with` finds for a class that changes at `at`, and the values
    /// it tried.
    fn located(at: &BigRational, lo: &BigRational, hi: &BigRational) -> (Boundary, usize) {
        let mut tried = 0;
        let class = |v: &BigRational| {
            tried += 1;
            settled(v, i32::from(v < at))
        };
        let b = bisect_with(class, &settled(lo, 1), &settled(hi, 0));
        (b, tried)
    }

    /// A row of settled class `C^c, not C^(c + 1)` at `value`.
    fn settled(value: &BigRational, c: i32) -> SweepRow {
        row(value, c, Some((c + 1) as u32))
    }

    fn row(value: &BigRational, continuity: i32, not_continuity: Option<u32>) -> SweepRow {
        SweepRow {
            value: value.clone(),
            holder_lower: Some(0.5),
            holder_upper: Some(0.5),
            sobolev: None,
            continuity,
            not_continuity,
            class: String::new(),
            work_limited: false,
            stopped_early: false,
            snapped: false,
            error: None,
        }
    }

    #[test]
    fn bisection_over_many_powers_of_two_splits_by_magnitude() {
        let huge = BigRational::from_integer(BigInt::from(10u32).pow(307)) * q(5, 2);
        // The 4-point scheme's boundary near w = 0.19 between w = 0 and the sweep's next value
        // 2.5e307: about 1040 halvings; split by magnitude until halving can finish, then halved.
        let steps = MAX_BISECTION_STEPS as usize;
        let (b, tried) = located(&q(19273, 100_000), &q(0, 1), &huge);
        assert!(b.within_tolerance() && b.low < q(19273, 100_000) && q(19273, 100_000) <= b.high, "{b:?}");
        assert!(tried <= steps, "{tried}");
        // The same below 0, across 0, and for a boundary far out.
        let (b, tried) = located(&q(-19273, 100_000), &-&huge, &q(0, 1));
        assert!(b.within_tolerance() && b.low < q(-19273, 100_000) && tried <= steps, "{b:?} {tried}");
        let (b, tried) = located(&q(3, 7), &-&huge, &huge);
        assert!(b.within_tolerance() && b.low < q(3, 7) && q(3, 7) <= b.high && tried <= steps, "{b:?} {tried}");
        let far = BigRational::from_integer(BigInt::from(10u64).pow(12)) + q(1, 3);
        let (b, tried) = located(&far, &q(0, 1), &huge);
        assert!(tried <= MAX_BISECTION_STEPS as usize, "{tried}");
        assert!(b.within_tolerance() && b.low < far && far <= b.high, "{b:?}");
        // Where plain halving finishes in the steps, it is what is done: the same brackets as
        // before the cap (here [1/10, 10], which a split by magnitude would have cut at 1).
        let (b, tried) = located(&q(19273, 100_000), &q(1, 8), &q(1, 4));
        assert_eq!((b.low, b.high, tried), (q(3157, 16384), q(1579, 8192), 11));
        let (b, _) = located(&q(1, 1), &q(1, 10), &q(10, 1));
        let mut halved = (q(1, 10), q(10, 1));
        while &halved.1 - &halved.0 > tolerance() {
            let mid = midpoint(&halved.0, &halved.1);
            halved = if mid < q(1, 1) { (mid, halved.1) } else { (halved.0, mid) };
        }
        assert_eq!((b.low, b.high), halved);
    }

    #[test]
    fn bisection_stops_after_its_steps() {
        // A boundary at 1e300 + 1/3 cannot be located to 1e-4 in 64 steps: the bracket is
        // reported as it stands, still around the change.
        let huge = BigRational::from_integer(BigInt::from(10u32).pow(300));
        let at = &huge + q(1, 3);
        let (b, tried) = located(&at, &q(0, 1), &(&huge * q(4, 1)));
        assert_eq!(tried, MAX_BISECTION_STEPS as usize);
        assert!(!b.within_tolerance() && b.low < at && at <= b.high, "{b:?}");
        for (lo, hi) in [(q(0, 1), q(1, 1)), (q(-1, 1), q(0, 1)), (q(0, 1), q(5, 1)), (q(-5, 1), q(0, 1))] {
            let m = split(&lo, &hi);
            assert!(lo < m && m < hi, "{lo} {m} {hi}");
        }
        assert_eq!(floor_log2(&q(1, 1)), 0);
        assert_eq!(floor_log2(&q(7, 2)), 1);
        assert_eq!(floor_log2(&q(8, 1)), 3);
        assert_eq!(floor_log2(&q(17, 2)), 3);
    }

    #[test]
    fn a_reversed_range_is_refused_not_read_as_one_class() {
        let m = ParametricMask::parse(2, "-w, 0, 1/2+w, 1, 1/2+w, 0, -w", None).unwrap();
        let e = boundary_between(&m, &q(1, 4), &q(1, 8)).unwrap_err().to_string();
        assert_eq!(e, "lo out of range: 1/4 is above hi = 1/8: a range goes up from lo to hi");
        assert_eq!(sweep_values(&q(1, 4), &q(1, 8), 3).unwrap_err().to_string(), e);
        assert!(boundary_between(&m, &q(1, 8), &q(1, 4)).unwrap().is_some());
    }

    #[test]
    fn a_boundary_is_proven_only_when_the_other_side_refutes_the_class() {
        let (lo, hi) = (q(0, 1), q(1, 1));
        let boundary = |at_low: SweepRow, at_high: SweepRow| Boundary {
            low: at_low.value.clone(),
            high: at_high.value.clone(),
            below: at_low.continuity,
            above: at_high.continuity,
            at_low,
            at_high,
        };
        // "C^0, not C^2" beside "C^1, not C^2": C^1 is open on the low side (the 4-point scheme
        // near w = 0), so only what is proven changes.
        let open = boundary(row(&lo, 0, Some(2)), settled(&hi, 1));
        assert!(!open.at_low.settled() && open.at_high.settled());
        assert_eq!((open.proven_class(), open.other_side().value.clone()), (1, lo.clone()));
        assert!(!open.proven());
        // Either way round, and with nothing refuted at all.
        assert!(!boundary(settled(&lo, 1), row(&hi, 0, None)).proven());
        // "C^1, not C^2" beside "C^0, not C^1" (the 4-point scheme at w* = 0.19273): proven.
        let change = boundary(settled(&lo, 1), settled(&hi, 0));
        assert!(change.proven() && change.at_low.settled() && change.at_high.settled());
        // Not C^2 proven below, C^2 above: the class changes, whatever C^1 does below.
        assert!(boundary(row(&lo, 0, Some(2)), settled(&hi, 2)).proven());
        // A value without analysis proves nothing; one that does not converge is not C^0.
        let m = ParametricMask::parse(2, "w, 1, 1/2", None).unwrap();
        let none = smoothness_at(&m, &q(1, 1));
        assert_eq!((none.class.as_str(), none.not_continuity), ("not a mask", None));
        assert!(!boundary(settled(&lo, 0), SweepRow { value: hi.clone(), ..none }).proven());
        let d = ParametricMask::parse(2, "1+w, 1-w", Some(0)).unwrap();
        let diverges = smoothness_at(&d, &q(1, 2));
        assert_eq!((diverges.class.as_str(), diverges.not_continuity), ("does not converge", Some(0)));
        assert!(diverges.settled() && boundary(settled(&lo, 0), SweepRow { value: hi, ..diverges }).proven());
    }

    #[test]
    fn a_sweep_records_failures_and_can_stop() {
        let m = ParametricMask::parse(2, "w, 1, 1/2", None).unwrap();
        let rows = sweep(&m, &q(1, 2), &q(1, 1), 3, |_, _| true).unwrap();
        // Only w = 1/2 sums to 2 (the hat function, C^0); the other values are not masks.
        assert_eq!(rows.len(), 3);
        assert!(rows[0].error.is_none(), "{:?}", rows[0]);
        assert!(rows[1].error.as_deref().unwrap().contains("sum"), "{:?}", rows[1]);
        assert_eq!(rows[1].class, "not a mask");
        let mut seen = 0;
        let stopped = sweep(&m, &q(0, 1), &q(1, 1), 10, |done, _| {
            seen = done;
            done < 2
        });
        assert_eq!((stopped.unwrap().len(), seen), (2, 2));
        let constant = ParametricMask::parse(2, "1/2, 1, 1/2", None).unwrap();
        assert!(sweep(&constant, &q(0, 1), &q(1, 1), 2, |_, _| true).is_err());
    }
}
