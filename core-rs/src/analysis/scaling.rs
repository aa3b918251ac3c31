//! The scaling function `aphi` of a mask, by refining the delta sequence (the cascade
//! algorithm), sampled exactly on an a-adic grid.
//!
//! The paper's last paragraph of Section 2: start from `lambda^(0)_k = delta_{k,0}` and apply
//! `lambda^(n+1)_i = sum_k p_{i - a k} lambda^(n)_k` `L` times. After `L` levels
//! `lambda^(L)_i` is nonzero only for `k_min (a^L - 1)/(a - 1) <= i <= k_max (a^L - 1)/(a - 1)`.
//!
//! * For an **interpolatory** mask `lambda^(L)_i = phi(i / a^L)` exactly (up to `f64` rounding):
//!   `phi(j) = delta_{j,0}` and the two-scale equation `phi(x) = sum_k p_k phi(a x - k)` give
//!   `phi(i/a^(n+1)) = sum_k p_{i - a k} phi(k/a^n)`.
//! * For **any other** mask the cascade alone only approximates `phi` (Daubechies and Lagarias
//!   1991): at level 1 it is the mask itself, which for Chaikin's `1/4, 3/4, 3/4, 1/4` puts
//!   `1/4` where the quadratic B-spline is `1/8`. The samples are made exact with the values of
//!   `phi` at the integers (the system of [`integer_values`], solved in `f64`):
//!   `phi(i / a^L) = sum_j phi(j) lambda^(L)_{i-j}`.
//!   Where those are not found (a support of more than [`MAX_INTEGER_VALUES`] integers, or no
//!   single solution) the samples are the cascade's, and [`ScalingFunction::exact`] is `false`.
//!
//! The values are at `x_j = (first + j) / a^L`, `j = 0 .. count - 1`, with
//! `first = k_min (a^L - 1)/(a - 1) + j_0` (`j_0` the first integer with `phi(j_0) != 0`, 0 for an
//! interpolatory mask), inside the support `[k_min / (a - 1), k_max / (a - 1)]` of `phi`
//! ([`Mask::support`]); outside them `phi` is zero.

use super::integer_values::integer_values_f64;
#[cfg(doc)]
use super::integer_values::{integer_values, MAX_INTEGER_VALUES};
use crate::error::{number_text, Error, Result};
use crate::mask::Mask;

/// Default limit on the number of values of one request.
pub const DEFAULT_VALUE_BUDGET: u64 = 10_000_000;

/// Samples of a scaling function on the a-adic grid of one level.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalingFunction {
    /// The arity `a`.
    pub arity: u32,
    /// The number of levels `L`.
    pub levels: u32,
    /// Index `i_min` of the first value: `values[j]` is at `x = (i_min + j) / a^L`.
    pub first_index: i64,
    /// `phi` at `(first_index + j) / a^L`, `j = 0, 1, ...`.
    pub values: Vec<f64>,
    /// Whether `values` are `phi` at those points (up to `f64` rounding): always for an
    /// interpolatory mask, and for the others whose values at the integers were found; otherwise
    /// they are the cascade's approximation `lambda^(L)`.
    pub exact: bool,
}

impl ScalingFunction {
    /// The grid step `h = a^-L`.
    pub fn step(&self) -> f64 {
        f64::from(self.arity).powi(-(self.levels as i32))
    }

    /// The abscissa of `values[0]`, `i_min / a^L`.
    pub fn start(&self) -> f64 {
        self.first_index as f64 * self.step()
    }

    /// The abscissa of `values[j]`.
    pub fn x(&self, j: usize) -> f64 {
        (self.first_index + j as i64) as f64 * self.step()
    }
}

/// Number of values `L` levels of `mask` make: `(k_max - k_min)(a^L - 1)/(a - 1) + 1` for the
/// cascade, plus `j_1 - j_0` for the integers `j_0 ..= j_1` where `phi(j) != 0` (none for an
/// interpolatory mask; see [`scaling_function`]), or `None` beyond 128 bits.
pub fn value_count(mask: &Mask, levels: u32) -> Option<u128> {
    count_with(mask, levels, &integers(mask).1)
}

/// [`value_count`] with `phi` at the integers already found (they are solved for once a call).
fn count_with(mask: &Mask, levels: u32, at_integers: &[f64]) -> Option<u128> {
    cascade_count(mask, levels)?.checked_add(at_integers.len() as u128 - 1)
}

/// The cascade's number of values, `(k_max - k_min)(a^L - 1)/(a - 1) + 1`.
fn cascade_count(mask: &Mask, levels: u32) -> Option<u128> {
    let a = u128::from(mask.arity());
    let width = u128::try_from(mask.last() - mask.first()).ok()?;
    let power = a.checked_pow(levels)?;
    width.checked_mul((power - 1) / (a - 1))?.checked_add(1)
}

/// `phi` at the integers as doubles, `(j_0, values)`, and whether they are `phi`'s: the delta
/// at 0 where none are found (see [`integer_values`]), which leaves the cascade as it is.
fn integers(mask: &Mask) -> (i64, Vec<f64>, bool) {
    match integer_values_f64(mask) {
        Some((first, values)) => (first, values, true),
        None => (0, vec![1.0], false),
    }
}

/// Where the values of [`scaling_function`] lie: value `j` is at `x_j = (first + j) / scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScalingGrid {
    /// `k_min (a^L - 1) / (a - 1) + j_0`, the index of the first value.
    pub first: f64,
    /// `a^L`, the number of grid points per unit.
    pub scale: f64,
    /// The number of values, [`value_count`].
    pub count: u64,
    /// [`ScalingFunction::exact`].
    pub exact: bool,
}

/// The grid of `scaling_function(mask, levels)` without computing it; refuses, like it, more
/// than [`DEFAULT_VALUE_BUDGET`] values.
pub fn scaling_grid(mask: &Mask, levels: u32) -> Result<ScalingGrid> {
    let budget = DEFAULT_VALUE_BUDGET;
    let (j0, at_integers, exact) = integers(mask);
    let requested = count_with(mask, levels, &at_integers);
    let count = requested.filter(|&c| c <= u128::from(budget)).ok_or(Error::OverBudget { requested, budget })?;
    let a = f64::from(mask.arity());
    let scale = a.powi(levels as i32);
    let first = mask.first() as f64 * (scale - 1.0) / (a - 1.0) + j0 as f64;
    Ok(ScalingGrid { first, scale, count: count as u64, exact })
}

/// `phi` at `i / a^L` with the default budget of [`DEFAULT_VALUE_BUDGET`] values.
pub fn scaling_function(mask: &Mask, levels: u32) -> Result<ScalingFunction> {
    scaling_function_with_budget(mask, levels, DEFAULT_VALUE_BUDGET)
}

/// `phi` at `i / a^L` by `L` levels of the cascade, convolved with `phi` at the integers (see
/// the module's documentation); refuses, before allocating, more than `budget` values, and
/// values that overflow the doubles (a mask of huge weights: see [`finite`]).
pub fn scaling_function_with_budget(mask: &Mask, levels: u32, budget: u64) -> Result<ScalingFunction> {
    let (j0, at_integers, exact) = integers(mask);
    let count = count_with(mask, levels, &at_integers);
    match count {
        Some(c) if c <= u128::from(budget) => {}
        requested => return Err(Error::OverBudget { requested, budget }),
    }
    let a = mask.arity() as usize;
    let p = mask.coefficients_f64();
    let mut values = vec![1.0];
    let mut first = 0i64;
    for level in 1..=levels {
        let mut next = vec![0.0; a * (values.len() - 1) + p.len()];
        for (k, &v) in values.iter().enumerate() {
            if v != 0.0 {
                for (m, &pm) in p.iter().enumerate() {
                    next[a * k + m] += pm * v;
                }
            }
        }
        first = a as i64 * first + mask.first();
        values = next;
        finite(&values, level, levels)?;
    }
    if at_integers.len() > 1 || at_integers[0] != 1.0 {
        let mut sampled = vec![0.0; values.len() + at_integers.len() - 1];
        for (m, &lambda) in values.iter().enumerate() {
            for (t, &phi) in at_integers.iter().enumerate() {
                sampled[m + t] += phi * lambda;
            }
        }
        values = sampled;
        finite(&values, levels, levels)?;
    }
    Ok(ScalingFunction { arity: mask.arity(), levels, first_index: first + j0, values, exact })
}

/// Refuses values of the cascade past the doubles (level `level` of `levels`): a mask of huge
/// weights (a tension of `1e300`, a coefficient `1e400` that rounds to infinity) grows them
/// beyond `f64::MAX`, and infinities and NaN are no samples of `phi`. As `refine` refuses such a
/// mask's points, so the scaling function refuses its values, whatever `exact` says.
fn finite(values: &[f64], level: u32, levels: u32) -> Result<()> {
    if values.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    Err(Error::OutOfRange {
        what: "scaling function",
        detail: format!(
            "its values overflow the doubles at level {level} of {levels}: the mask's weights are too large: use \
             smaller ones"
        ),
    })
}

/// Divided differences of order `order` (0, 1 or 2) of the zero-extended samples `values` with
/// step `h`, for plotting derivatives.
///
/// * order 0: the values themselves (checked, as for the other orders);
/// * order 1: `(v_{j+1} - v_j)/h`, `values.len() + 1` numbers at the midpoints
///   `x_start + (j - 1/2) h`, `j = 0 ..= len` (a slope of `phi` where it is `C^1`);
/// * order 2: `(v_{j+1} - 2 v_j + v_{j-1})/h^2`, `values.len()` numbers at the sample points
///   (where `phi` is not `C^2` these grow like `h^(alpha - 2)`, which shows the kinks).
///
/// Errors: no values (the differences of nothing would be a lone `0` at order 1), a step that is
/// not a positive finite number, a value that is not finite, an order above 2, and differences
/// that overflow.
pub fn divided_differences(values: &[f64], h: f64, order: u32) -> Result<Vec<f64>> {
    if values.is_empty() {
        return Err(Error::OutOfRange { what: "values", detail: "none were given: at least one is needed".into() });
    }
    if !(h > 0.0 && h.is_finite()) {
        return Err(Error::OutOfRange {
            what: "step",
            detail: format!("must be a positive finite number, got {}", number_text(h)),
        });
    }
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        return Err(Error::OutOfRange {
            what: "values",
            detail: format!("value {i} is {}, not a finite number", number_text(values[i])),
        });
    }
    let at = |i: isize| if i < 0 || i as usize >= values.len() { 0.0 } else { values[i as usize] };
    let n = values.len() as isize;
    let out: Vec<f64> = match order {
        0 => values.to_vec(),
        1 => (0..=n).map(|j| (at(j) - at(j - 1)) / h).collect(),
        2 => (0..n).map(|j| (at(j + 1) - 2.0 * at(j) + at(j - 1)) / (h * h)).collect(),
        _ => {
            return Err(Error::OutOfRange {
                what: "derivative order",
                detail: format!("0, 1 or 2 allowed, got {order}"),
            })
        }
    };
    // A tiny step (a subnormal h, or h * h underflowing) or huge values overflow: say so rather
    // than return infinities.
    if out.iter().any(|v| !v.is_finite()) {
        return Err(Error::OutOfRange {
            what: "step",
            detail: format!(
                "h = {} is too small for these values: the differences of order {order} overflow",
                number_text(h)
            ),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scheme;

    fn family(n: u32, a: u32) -> Mask {
        Mask::from_scheme(&Scheme::new(n, a).unwrap())
    }

    #[test]
    fn one_level_is_the_mask_and_points_are_kept() {
        let m = family(3, 3);
        let phi = scaling_function(&m, 1).unwrap();
        assert_eq!(phi.first_index, -4);
        assert_eq!(phi.values, m.coefficients_f64());
        let phi = scaling_function(&m, 4).unwrap();
        // Interpolatory: phi(j) = delta_j exactly, at i = j a^L.
        for j in -1..=1i64 {
            let i = (j * 81 - phi.first_index) as usize;
            assert_eq!(phi.values[i], if j == 0 { 1.0 } else { 0.0 });
        }
        // phi(1/3) = p_1 = 8/9 at every level.
        assert!((phi.values[(27 - phi.first_index) as usize] - 8.0 / 9.0).abs() < 1e-15);
    }

    #[test]
    fn supports_of_figures_1_and_2() {
        for (n, a, r) in [(3, 3, 2.0), (3, 5, 1.75), (5, 3, 3.5), (5, 5, 3.0)] {
            let phi = scaling_function(&family(n, a), 5).unwrap();
            let last = phi.x(phi.values.len() - 1);
            // i_max / a^L = r (1 - a^-L): inside the support, approaching its end.
            let inside = r * (1.0 - f64::from(a).powi(-5));
            assert!((last - inside).abs() < 1e-12 && (phi.start() + inside).abs() < 1e-12, "{n} {a}");
            assert_eq!(phi.values.len() as u128, value_count(&family(n, a), 5).unwrap());
        }
    }

    #[test]
    fn partition_of_unity_and_reproduction_of_lines() {
        // sum_j phi(x - j) = 1 and sum_j j phi(x - j) = x at every grid point.
        let m = family(4, 3);
        let phi = scaling_function(&m, 3).unwrap();
        let step = 27i64;
        for offset in 0..step {
            let (mut s0, mut s1) = (0.0, 0.0);
            for (jj, v) in phi.values.iter().enumerate() {
                let i = phi.first_index + jj as i64;
                if (i - offset).rem_euclid(step) == 0 {
                    let j = -(i - offset) / step; // x = offset/27 = i/27 + j
                    s0 += v;
                    s1 += j as f64 * v;
                }
            }
            assert!((s0 - 1.0).abs() < 1e-13 && (s1 - offset as f64 / 27.0).abs() < 1e-12, "{offset}");
        }
    }

    /// The cubic B-spline on [-2, 2], in closed form.
    fn cubic_b_spline(x: f64) -> f64 {
        let t = x.abs();
        if t >= 2.0 {
            0.0
        } else if t >= 1.0 {
            (2.0 - t).powi(3) / 6.0
        } else {
            (4.0 - 6.0 * t * t + 3.0 * t.powi(3)) / 6.0
        }
    }

    #[test]
    fn approximating_masks_are_sampled_exactly() {
        let q = |p: i64, d: i64| num_rational::BigRational::new(p.into(), d.into());
        // Chaikin: the quadratic B-spline on [-1, 2], 1/8, 1/2, 3/4, 1/2, 1/8 at level 1, where
        // the cascade alone gives the mask, 1/4, 3/4, 3/4, 1/4 (from -1/2 on).
        let chaikin = Mask::new(2, -1, vec![q(1, 4), q(3, 4), q(3, 4), q(1, 4)]).unwrap();
        let phi = scaling_function(&chaikin, 1).unwrap();
        assert!(phi.exact);
        assert_eq!((phi.x(0), phi.values.clone()), (-0.5, vec![0.125, 0.5, 0.75, 0.5, 0.125]));
        let grid = scaling_grid(&chaikin, 1).unwrap();
        assert_eq!((grid.first, grid.count, grid.exact), (-1.0, 5, true));
        assert_eq!(value_count(&chaikin, 1), Some(5));
        // The cubic B-spline at level 4 against its closed form, over its whole support.
        let cubic = Mask::new(2, -2, vec![q(1, 8), q(1, 2), q(3, 4), q(1, 2), q(1, 8)]).unwrap();
        let phi = scaling_function(&cubic, 4).unwrap();
        assert!(phi.exact && phi.x(0) > -2.0 && phi.x(phi.values.len() - 1) < 2.0);
        for (j, v) in phi.values.iter().enumerate() {
            assert!((v - cubic_b_spline(phi.x(j))).abs() < 1e-15, "x = {}: {v}", phi.x(j));
        }
        // An interpolatory mask keeps the cascade's grid and values.
        let m = family(3, 3);
        let (phi, grid) = (scaling_function(&m, 3).unwrap(), scaling_grid(&m, 3).unwrap());
        assert!(phi.exact && grid.exact);
        assert_eq!((phi.first_index, phi.values.len() as u64), (-52, grid.count));
        // No single solution at the integers (no sum rule): the cascade, flagged as such.
        let no_rule = Mask::new(2, -1, vec![q(1, 1), q(0, 1), q(1, 1)]).unwrap();
        let phi = scaling_function(&no_rule, 2).unwrap();
        assert!(!phi.exact && !scaling_grid(&no_rule, 2).unwrap().exact);
        assert_eq!(phi.values.len() as u128, value_count(&no_rule, 2).unwrap());
    }

    #[test]
    fn values_past_the_doubles_are_refused_not_returned() {
        let tension = |w: &str| {
            let m = crate::ParametricMask::parse(2, "-w, 0, 1/2+w, 1, 1/2+w, 0, -w", None).unwrap();
            m.at(Some(&crate::parse_value("w", w).unwrap())).unwrap().mask
        };
        // At w = 1e300 level 1 is the mask (finite); level 2 reaches 1e600.
        let huge = tension("1e300");
        assert!(scaling_function(&huge, 1).unwrap().values.iter().all(|v| v.is_finite()));
        let e = scaling_function(&huge, 3).unwrap_err().to_string();
        assert_eq!(
            e,
            "scaling function out of range: its values overflow the doubles at level 2 of 3: the mask's weights are \
             too large: use smaller ones"
        );
        // A weight of 1e400 is infinite as a double: refused from level 1; level 0 is the delta.
        let beyond = tension("1e400");
        assert!(beyond.coefficients_f64().contains(&f64::INFINITY));
        assert!(scaling_function(&beyond, 1).unwrap_err().to_string().contains("at level 1 of 1"));
        assert_eq!(scaling_function(&beyond, 0).unwrap().values, [1.0]);
        // The grid does not depend on the values: it is still given.
        assert_eq!(scaling_grid(&huge, 3).unwrap().count, value_count(&huge, 3).unwrap() as u64);
    }

    #[test]
    fn budget_is_checked_before_allocating() {
        let m = family(5, 25);
        assert!(matches!(scaling_function(&m, 6), Err(Error::OverBudget { .. })));
        assert!(matches!(scaling_function(&m, 400), Err(Error::OverBudget { requested: None, .. })));
        assert!(scaling_function_with_budget(&m, 3, 2_000_000).is_ok());
    }

    #[test]
    fn divided_differences_of_a_hat() {
        // The linear B-spline hat: slopes 1 and -1, second differences at the kinks.
        let half = num_rational::BigRational::new(1.into(), 2.into());
        let m = Mask::new(2, -1, vec![half.clone(), num_rational::BigRational::from_integer(1.into()), half]).unwrap();
        let phi = scaling_function(&m, 2).unwrap();
        assert_eq!(phi.values, vec![0.25, 0.5, 0.75, 1.0, 0.75, 0.5, 0.25]);
        let d1 = divided_differences(&phi.values, phi.step(), 1).unwrap();
        assert_eq!(d1, vec![1.0, 1.0, 1.0, 1.0, -1.0, -1.0, -1.0, -1.0]);
        let d2 = divided_differences(&phi.values, phi.step(), 2).unwrap();
        assert_eq!(d2[3], -8.0);
        assert!(divided_differences(&phi.values, 0.0, 1).is_err());
        assert!(divided_differences(&phi.values, 0.25, 3).is_err());
        // A subnormal step overflows: refused, not answered with infinities; so are bad values.
        let e = divided_differences(&phi.values, 1e-320, 2).unwrap_err().to_string();
        assert!(e.contains("too small"), "{e}");
        assert!(divided_differences(&phi.values, 1e-160, 2).is_err(), "h * h underflows to 0");
        assert!(divided_differences(&[0.0, f64::NAN], 0.5, 1).is_err());
        assert!(divided_differences(&[0.0, f64::INFINITY], 0.5, 0).is_err());
        // Infinity is written as JavaScript writes it, and no values are refused, not answered [0].
        let e = divided_differences(&phi.values, f64::INFINITY, 1).unwrap_err().to_string();
        assert_eq!(e, "step out of range: must be a positive finite number, got Infinity");
        let e = divided_differences(&[0.0, f64::NEG_INFINITY], 0.5, 1).unwrap_err().to_string();
        assert!(e.ends_with("value 1 is -Infinity, not a finite number"), "{e}");
        assert_eq!(
            divided_differences(&[], 1.0, 1).unwrap_err().to_string(),
            "values out of range: none were given: at least one is needed"
        );
        assert_eq!(divided_differences(&[2.0], 1.0, 0).unwrap(), [2.0]);
        let e = divided_differences(&[2.0], 1.0, 3).unwrap_err().to_string();
        assert_eq!(e, "derivative order out of range: 0, 1 or 2 allowed, got 3");
    }
}
