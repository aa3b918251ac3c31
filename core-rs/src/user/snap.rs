//! Decimals from the literature: the nearest exact mask to a rounded one.
//!
//! A filter printed to 15-17 digits (Daubechies' `D4`, `D6`, ...) misses the normalisation
//! `sum_k p_k = a` and its sum rules by rounding only, but the analysis needs them exactly: with
//! one sum rule short, the Hölder bound of the difference scheme cannot exceed that order.
//!
//! The sum rules of order `K` are, with `u = k - k_min` and the moments
//! `m_t(r) = sum_{u = r mod a} u^t p_u`,
//!
//! `m_0(r) = 1` for every residue `r`, and `m_t(r) = m_t(0)` for `r = 1..a-1`, `t = 1..K-1`
//!
//! (`(1 + z + ... + z^(a-1))^K` divides the symbol iff `(z d/dz)^t P` vanishes at the
//! nontrivial `a`-th roots of unity for `t < K`, iff the moments are constant in `r`; they then
//! sum to `a`). A condition *holds to rounding* when its residual is at most [`TOLERANCE`] times
//! the sum of the absolute values of its terms.
//!
//! [`snap`] takes the largest `K` whose conditions all hold to rounding and solves, in exact
//! rationals, `min sum_u delta_u^2` subject to the `K (a - 1) + 1` conditions on `p + delta`
//! (the normalisation alone when `K = 0`): `delta = A^T (A A^T)^-1 (b - A p)`, the orthogonal
//! projection onto the masks with those sum rules. Coefficients typed as exact zeros, and for a
//! mask interpolatory as typed the taps `p_{ja}`, stay as typed where the conditions allow it,
//! so supports and interpolation survive. The projection commutes with reversing the mask, so a
//! symmetric mask stays symmetric.
//!
//! Beyond the tolerance nothing is changed (and a wrong sum is refused as for any mask).

use crate::error::{Error, Result};
use crate::linear::unique_solution;
use crate::symbol::divide_by_b;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Largest relative residual of a condition that still counts as rounding: `1e-12`.
pub const TOLERANCE: f64 = 1e-12;
/// Most coefficients a mask may have to be snapped (the exact projection is cubic in it).
pub const MAX_SNAP_LEN: usize = 256;
/// Most conditions imposed at once.
pub const MAX_SNAP_CONDITIONS: usize = 48;

/// What snapping changed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Snapped {
    /// Sum rules the snapped mask satisfies exactly (those imposed; at least as many as typed).
    pub sum_rules: u32,
    /// Sum rules the mask satisfied exactly as typed.
    pub sum_rules_as_typed: u32,
    /// Whether the typed coefficients did not sum to the arity.
    pub normalised: bool,
    /// `max_k |p_k(snapped) - p_k(typed)|`, exact.
    pub largest_change: BigRational,
    /// Whether typed zeros (and interpolatory taps) were kept; `false` when the conditions needed
    /// every coefficient to move.
    pub kept_typed_zeros: bool,
}

impl Snapped {
    /// [`Snapped::largest_change`] rounded to the nearest `f64`.
    pub fn largest_change_f64(&self) -> f64 {
        self.largest_change.to_f64().unwrap_or(f64::INFINITY)
    }
}

fn tolerance() -> BigRational {
    BigRational::new(BigInt::one(), BigInt::from(10).pow(12))
}

/// The exact sum-rule order of `p` (0 when its sum is not the arity).
fn exact_order(p: &[BigRational], arity: usize) -> u32 {
    let mut poly = p.to_vec();
    let mut order = 0;
    while let Some(q) = divide_by_b(&poly, arity) {
        order += 1;
        poly = q;
    }
    order
}

/// One linear condition `sum_u row[u] p_u = rhs`.
struct Condition {
    row: Vec<BigRational>,
    rhs: BigRational,
}

impl Condition {
    fn residual(&self, p: &[BigRational]) -> BigRational {
        let lhs: BigRational = self.row.iter().zip(p).filter(|(r, _)| !r.is_zero()).map(|(r, x)| r * x).sum();
        &self.rhs - lhs
    }

    /// `|residual| <= TOLERANCE * max(|rhs|, sum |row_u p_u|)`.
    fn holds_to_rounding(&self, p: &[BigRational]) -> bool {
        let terms: BigRational = self.row.iter().zip(p).map(|(r, x)| (r * x).abs()).sum();
        let scale = if terms > self.rhs.abs() { terms } else { self.rhs.abs() };
        self.residual(p).abs() <= tolerance() * scale
    }
}

/// The conditions of order `t` (module documentation), on `n` coefficients of arity `a`.
fn conditions(t: u32, n: usize, a: usize) -> Vec<Condition> {
    let power = |u: usize| BigRational::from_integer(BigInt::from(u).pow(t));
    if t == 0 {
        return (0..a)
            .map(|r| Condition {
                row: (0..n).map(|u| if u % a == r { BigRational::one() } else { BigRational::zero() }).collect(),
                rhs: BigRational::one(),
            })
            .collect();
    }
    (1..a)
        .map(|r| Condition {
            row: (0..n)
                .map(|u| match u % a {
                    x if x == r => power(u),
                    0 => -power(u),
                    _ => BigRational::zero(),
                })
                .collect(),
            rhs: BigRational::zero(),
        })
        .collect()
}

/// The nearest mask (module documentation) to `values = p_first, ...`, when the typed sum or
/// sum rules hold only to rounding; `None` when nothing needs snapping or the sum misses the
/// arity by more than rounding.
///
/// Returns the first index and coefficients of the snapped mask, and what changed. Errors when
/// a mask whose sum needs snapping is longer than [`MAX_SNAP_LEN`]; of longer masks with the
/// right sum, and beyond [`MAX_SNAP_CONDITIONS`] conditions, the sum rules are taken as typed.
pub fn snap(arity: u32, first: i64, values: &[BigRational]) -> Result<Option<(i64, Vec<BigRational>, Snapped)>> {
    let lead = values.iter().take_while(|c| c.is_zero()).count();
    let tail = values.iter().rev().take_while(|c| c.is_zero()).count();
    if lead == values.len() {
        return Ok(None);
    }
    let p = &values[lead..values.len() - tail];
    let first = first + lead as i64;
    let (a, n) = (arity as usize, p.len());
    let target = BigRational::from_integer(BigInt::from(arity));
    let sum: BigRational = p.iter().sum();
    let normalisation = Condition { row: vec![BigRational::one(); n], rhs: target.clone() };
    if sum != target && !normalisation.holds_to_rounding(p) {
        return Ok(None);
    }
    if n > MAX_SNAP_LEN {
        if sum == target {
            // Exact as typed; the sum rules of so long a mask are taken as they are.
            return Ok(None);
        }
        return Err(Error::InvalidMask {
            reason: format!(
                "the decimals sum to the arity only to rounding, and a mask of {n} coefficients is too large to \
                 snap (at most {MAX_SNAP_LEN}); give exact fractions"
            ),
        });
    }
    let typed = if sum == target { exact_order(p, a) } else { 0 };
    // The order whose conditions all hold to rounding; B^K must fit in the mask's length, and
    // the K (a - 1) + 1 conditions in MAX_SNAP_CONDITIONS.
    let most = ((n - 1) / (a - 1)).min((MAX_SNAP_CONDITIONS - 1) / (a - 1)) as u32;
    let mut order = 0;
    while order < most && conditions(order, n, a).iter().all(|c| c.holds_to_rounding(p)) {
        order += 1;
    }
    if order <= typed && sum == target {
        return Ok(None);
    }
    let mut imposed: Vec<Condition> = if order == 0 { vec![normalisation] } else { Vec::new() };
    for t in 0..order {
        imposed.extend(conditions(t, n, a));
    }
    let interpolatory_taps: Vec<bool> = (0..n).map(|u| (first + u as i64).rem_euclid(arity.into()) == 0).collect();
    let interpolatory = (0..n).filter(|&u| interpolatory_taps[u]).all(|u| {
        if first + u as i64 == 0 {
            p[u].is_one()
        } else {
            p[u].is_zero()
        }
    }) && (first..first + n as i64).contains(&0);
    let keep_interpolation = |u: usize| !(interpolatory && interpolatory_taps[u]);
    let free_sets: [Vec<bool>; 3] = [
        (0..n).map(|u| keep_interpolation(u) && !p[u].is_zero()).collect(),
        (0..n).map(keep_interpolation).collect(),
        vec![true; n],
    ];
    for (attempt, free) in free_sets.iter().enumerate() {
        let Some(delta) = least_change(&imposed, p, free) else { continue };
        let snapped: Vec<BigRational> = p.iter().zip(&delta).map(|(x, d)| x + d).collect();
        let sum_rules = exact_order(&snapped, a);
        if snapped.iter().sum::<BigRational>() != target || sum_rules < order {
            continue;
        }
        let largest_change = delta.iter().map(Signed::abs).max().unwrap_or_else(BigRational::zero);
        let kept_typed_zeros = attempt == 0;
        let report = Snapped {
            sum_rules,
            sum_rules_as_typed: typed,
            normalised: sum != target,
            largest_change,
            kept_typed_zeros,
        };
        return Ok(Some((first, snapped, report)));
    }
    Err(Error::InvalidMask { reason: format!("could not impose the {order} sum rules the decimals hold to rounding") })
}

/// The smallest `delta` (zero off `free`) with `A (p + delta) = b`, or `None` when there is none.
fn least_change(conditions: &[Condition], p: &[BigRational], free: &[bool]) -> Option<Vec<BigRational>> {
    let columns: Vec<usize> = (0..p.len()).filter(|&u| free[u]).collect();
    // Rows restricted to the free columns, with the residuals: reduce to independent rows.
    let mut rows: Vec<(Vec<BigRational>, BigRational)> =
        conditions.iter().map(|c| (columns.iter().map(|&u| c.row[u].clone()).collect(), c.residual(p))).collect();
    let independent = independent_rows(&mut rows)?;
    // delta_F = A^T y with (A A^T) y = r.
    let m = independent.len();
    let gram: Vec<Vec<BigRational>> = (0..m)
        .map(|i| {
            let mut line: Vec<BigRational> = (0..m)
                .map(|j| {
                    independent[i]
                        .0
                        .iter()
                        .zip(&independent[j].0)
                        .filter(|(x, y)| !x.is_zero() && !y.is_zero())
                        .map(|(x, y)| x * y)
                        .sum()
                })
                .collect();
            line.push(independent[i].1.clone());
            line
        })
        .collect();
    let unknowns = gram.len();
    let y = unique_solution(gram, unknowns)?;
    let mut delta = vec![BigRational::zero(); p.len()];
    for (k, &u) in columns.iter().enumerate() {
        delta[u] = independent
            .iter()
            .zip(&y)
            .filter(|((row, _), _)| !row[k].is_zero())
            .map(|((row, _), yi)| &row[k] * yi)
            .sum();
    }
    Some(delta)
}

/// Row-reduces `rows` (each `(coefficients, right-hand side)`) and returns a set of independent
/// rows with the same solutions, or `None` when they are inconsistent.
fn independent_rows(rows: &mut [(Vec<BigRational>, BigRational)]) -> Option<Vec<(Vec<BigRational>, BigRational)>> {
    let width = rows.first().map_or(0, |r| r.0.len());
    let mut pivot_row = 0;
    for col in 0..width {
        let Some(found) = (pivot_row..rows.len()).find(|&r| !rows[r].0[col].is_zero()) else { continue };
        rows.swap(pivot_row, found);
        let (head, rest) = rows.split_at_mut(pivot_row + 1);
        let pivot = &head[pivot_row];
        for row in rest.iter_mut() {
            if row.0[col].is_zero() {
                continue;
            }
            let f = &row.0[col] / &pivot.0[col];
            for (x, y) in row.0.iter_mut().zip(&pivot.0).skip(col) {
                if !y.is_zero() {
                    *x -= &f * y;
                }
            }
            row.1 -= &f * &pivot.1;
        }
        pivot_row += 1;
    }
    if rows[pivot_row..].iter().any(|(_, rhs)| !rhs.is_zero()) {
        return None;
    }
    Some(rows[..pivot_row].to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::user::parametric::ParametricMask;

    fn decimals(a: u32, text: &str) -> (crate::Mask, Option<Snapped>) {
        let e = ParametricMask::parse(a, text, None).unwrap().at(None).unwrap();
        (e.mask, e.snapped)
    }

    /// D4 normalised to sum 2, to 17 significant digits (from (1 +- sqrt 3)/4, (3 +- sqrt 3)/4).
    const D4: &str = "0.68301270189221932, 1.1830127018922193, 0.31698729810778068, -0.18301270189221932";

    #[test]
    fn rounded_d4_is_snapped_to_two_sum_rules() {
        let (mask, snapped) = decimals(2, D4);
        let s = snapped.expect("D4 to 17 digits needs snapping");
        assert_eq!((s.sum_rules_as_typed, s.sum_rules), (0, 2), "{s:?}");
        assert!(s.normalised && s.kept_typed_zeros);
        assert!(s.largest_change_f64() > 0.0 && s.largest_change_f64() < 1e-16, "{s:?}");
        assert_eq!(crate::symbol::sum_rule_order(&mask), 2);
        assert_eq!(mask.coefficients().iter().sum::<BigRational>(), BigRational::from_integer(2.into()));
    }

    #[test]
    fn exact_masks_and_exact_decimals_are_left_alone() {
        assert!(decimals(2, "-0.0625, 0, 0.5625, 1, 0.5625, 0, -0.0625").1.is_none());
        assert!(decimals(2, "0.25, 0.75, 0.75, 0.25").1.is_none());
        // Exact fractions are exact as typed: no decimal, no snapping, the sum is refused.
        let e = ParametricMask::parse(2, "1/2, 1, 1000000000000001/2000000000000000", None).unwrap().at(None);
        assert!(e.unwrap_err().to_string().contains("sum"));
        // A decimal sum off by more than rounding is refused as before.
        let e = ParametricMask::parse(2, "0.5, 1, 0.5000001", None).unwrap().at(None);
        assert!(e.unwrap_err().to_string().contains("sum"));
    }

    #[test]
    fn interpolatory_decimals_stay_interpolatory_and_symmetric() {
        // The 4-point scheme with w = 1/16 + 1e-17: two sum rules exactly, four to rounding.
        let (mask, snapped) = decimals(
            2,
            "-0.06250000000000001, 0, 0.56250000000000001, 1, 0.56250000000000001, 0, -0.06250000000000001",
        );
        let s = snapped.unwrap();
        assert_eq!((s.sum_rules_as_typed, s.sum_rules), (2, 4));
        assert!(mask.is_interpolatory() && mask.is_symmetric(), "{:?}", mask.coefficients());
        assert_eq!(mask.coefficient(-3), BigRational::new((-1).into(), 16.into()));
        assert!((s.largest_change_f64() - 1e-17).abs() < 1e-30);
    }

    #[test]
    fn sum_rules_beyond_the_tolerance_are_not_imposed() {
        // (1, 3, 3, 1)/4 perturbed by 1e-6 keeps one sum rule and is not snapped to three.
        let (mask, snapped) = decimals(2, "0.250001, 0.75, 0.749999, 0.25");
        assert!(snapped.is_none());
        assert_eq!(crate::symbol::sum_rule_order(&mask), 1);
    }

    #[test]
    fn long_masks_that_need_snapping_are_refused_clearly() {
        let mut c = vec!["0".to_string(); 300];
        c[0] = "1.0000000000000001".into();
        c[299] = "1".into();
        let e = ParametricMask::from_texts(2, &c, None).unwrap().at(None).unwrap_err().to_string();
        assert!(e.contains("too large to snap"), "{e}");
    }
}
