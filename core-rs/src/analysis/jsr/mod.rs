//! Certified bounds on the joint spectral radius of a finite set of exact rational matrices.
//!
//! The joint spectral radius (Rota and Strang, 1960) of `{A_0, ..., A_{m-1}}` is
//! `rho = lim_n max_{|w| = n} ||A_w||^{1/n}`, `A_w = A_{w_1} ... A_{w_n}`. For every product,
//! `rho(A_w)^{1/|w|} <= rho <= ||A_w||^{1/|w|}`-type bounds hold (Daubechies and Lagarias, *Sets
//! of matrices all infinite products of which converge*, 1992), and this module computes both
//! sides:
//!
//! * **lower bound**: the largest `rho(A_w)^{1/|w|}` over all words up to a length (and every
//!   product met in the tree below). The best product is then *certified* in exact arithmetic:
//!   its characteristic polynomial is computed with rationals and a sign change of it around the
//!   floating-point eigenvalue proves a real eigenvalue of at least that modulus; when the
//!   eigenvalue is exactly `+-base^-m` (integer Hölder exponents, as for the 4-point scheme) this
//!   is recognised exactly. Complex dominant eigenvalues get a relative margin of
//!   [`COMPLEX_MARGIN`] instead.
//! * **upper bound**: first an invariant polytope around the dominant products' leading
//!   eigenvectors ([`super::polytope`], proven with rounding bounded a priori, or exactly; when it
//!   closes the bounds agree to about `1e-10`), else the branch-and-bound algorithm of Gripenberg
//!   (*Computing the joint spectral radius*, Linear Algebra Appl. 234, 1996). Every infinite word
//!   is covered by a prefix that can be cut into blocks each of norm at most `r^{length}`, hence
//!   `rho <= r`. Norms are the maximum-row-sum norm of the exact matrices; floating-point rounding
//!   of every product is bounded a priori (`|fl(A_w) - A_w| <= gamma_{n(d+1)} |A_{w_1}| ... |A_{w_n}|`, Higham,
//!   *Accuracy and Stability of Numerical Algorithms*, section 3.5) and added, so the bound is
//!   rigorous, not just a floating-point estimate.
//!
//! Before the search the matrices are replaced by an exactly similar set `Y A_i Y^{-1}` (the
//! similarity computed in rationals, so the joint spectral radius is unchanged) where `Y` comes
//! from an ellipsoid fitted to the products found so far: that makes the norm nearly extremal
//! and the branch-and-bound shallow.

// Index loops mirror the matrix formulas; `!(x > 0.0)` deliberately also rejects NaN.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

mod branch;
mod certify;
mod ellipsoid;
mod products;

use super::budget::Deadline;
use super::linalg::{gamma, Mat, RatMat};
use branch::branch_and_bound;
use certify::certify;
use ellipsoid::ellipsoid_similarity;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use products::{enumerate_products, norm_rate, Scored};

/// Relative margin taken off a floating-point spectral radius that could not be certified
/// exactly (complex or multiple dominant eigenvalue).
pub const COMPLEX_MARGIN: f64 = 1e-7;

/// How much work the bounds may take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JsrBudget {
    /// Words whose products are enumerated exhaustively for the lower bound.
    pub words: usize,
    /// Floating-point multiply-adds allowed in the branch and bound (over all its passes).
    pub flops: u64,
    /// Longest product in the branch and bound.
    pub depth: usize,
    /// When every step stops, whatever work it has left.
    pub deadline: Deadline,
}

impl Default for JsrBudget {
    /// About a tenth of a second of native work for a 5 x 5 problem, and the default deadline.
    fn default() -> JsrBudget {
        JsrBudget { words: 20_000, flops: 60_000_000, depth: 100, deadline: Deadline::default() }
    }
}

/// A product `A_word` whose spectral radius proves the lower bound.
#[derive(Clone, Debug, PartialEq)]
pub struct Witness {
    /// Indices of the factors, leftmost first.
    pub word: Vec<usize>,
    /// Certified lower bound of `rho(A_word)` (not yet the `1/len` root).
    pub radius: f64,
    /// `Some(m)` when `rho(A_word) >= base^-m` holds exactly (an eigenvalue `+-base^-m`).
    pub exact_power: Option<u64>,
    /// How the radius was certified: `"exact"`, `"sign change"`, `"margin"`, `"trace"`.
    pub certificate: &'static str,
}

/// Certified `lower <= rho <= upper`.
#[derive(Clone, Debug, PartialEq)]
pub struct JsrBounds {
    /// Lower bound: `witness.radius^(1/|word|)`.
    pub lower: f64,
    /// Upper bound from the branch and bound (or exact for `1 x 1` matrices).
    pub upper: f64,
    /// The product behind the lower bound.
    pub witness: Witness,
    /// Longest product the branch and bound used.
    pub depth: usize,
    /// Nodes the branch and bound visited.
    pub nodes: u64,
    /// Whether the bounds are exact (`1 x 1` matrices: the radius is `max |a_i|`).
    pub exact: bool,
    /// How the upper bound was proven: `"exact"`, `"invariant polytope"`, `"branch and bound"`.
    pub upper_certificate: &'static str,
    /// Whether the deadline cut a step short: the bounds hold, but the whole computation would
    /// make them tighter.
    pub stopped_early: bool,
    /// Whether the branch and bound used its whole work (products of [`JsrBudget::depth`]
    /// factors, [`JsrBudget::flops`] multiply-adds) within the deadline and left the bounds more
    /// than a millionth apart: more time would not narrow them, a larger budget of work might.
    pub work_limited: bool,
}

/// Bounds on the joint spectral radius of `mats` (all of the same side, at least one).
///
/// `base`, when given, is tried as an exact eigenvalue modulus `base^-m` of the best product.
/// Each step may use only part of the time left before `budget.deadline`, so that the next one
/// can still turn its work into bounds; [`JsrBounds::stopped_early`] says whether one was cut.
/// `containing`, when given, is a set of matrices (in better conditioned coordinates) whose joint
/// spectral radius is at least that of `mats`: the upper bound is searched on it when the exact
/// similarity that conditions `mats` runs out of time.
pub fn jsr_bounds(mats: &[RatMat], base: Option<u32>, budget: JsrBudget, containing: Option<&[RatMat]>) -> JsrBounds {
    let d = mats[0].dim();
    if d == 1 {
        return scalar_bounds(mats, base);
    }
    let floats: Vec<Mat> = mats.iter().map(RatMat::to_f64).collect();
    let deadline = &budget.deadline;
    // Lower bound: all words up to the enumerable length.
    let enumeration = deadline.share(0.3);
    let (best, dominant) = enumerate_products(&floats, budget.words, &enumeration);
    let mut cut = enumeration.passed();
    // An invariant polytope, when it closes, proves that the best product is extremal.
    let words: Vec<Vec<usize>> = dominant.into_iter().map(|(_, w)| w).collect();
    let polytope = deadline.share(0.8);
    let mut limited = false;
    let (best, upper, depth, nodes, upper_certificate) =
        match super::polytope::certify_upper(mats, &floats, best.0, &words, &polytope) {
            Some(upper) => (best, upper, 0, 0, "invariant polytope"),
            None => {
                cut |= polytope.passed();
                let (best, upper, depth, nodes, searched_in_time) = search(mats, &floats, best, budget, containing);
                cut |= !searched_in_time;
                limited = searched_in_time && !cut && upper > best.0 * (1.0 + 1e-6);
                (best, upper, depth, nodes, "branch and bound")
            }
        };
    let witness = certify(mats, &floats, &best.1, base, deadline);
    cut |= deadline.passed();
    let lower = witness.radius.powf(1.0 / witness.word.len() as f64) * (1.0 - 4.0 * f64::EPSILON);
    JsrBounds {
        lower,
        upper: upper.max(lower),
        witness,
        depth,
        nodes,
        exact: false,
        upper_certificate,
        stopped_early: cut,
        work_limited: limited,
    }
}

/// The upper bound of the branch and bound after an exact similarity fitted to the products
/// seen, and the best product it met: `(best, upper, depth used, nodes, whether it finished
/// in its time)`.
fn search(
    mats: &[RatMat],
    floats: &[Mat],
    mut best: Scored,
    budget: JsrBudget,
    containing: Option<&[RatMat]>,
) -> (Scored, f64, usize, u64, bool) {
    let ellipsoid = budget.deadline.share(0.4);
    let similar = ellipsoid_similarity(mats, floats, best.0, &ellipsoid);
    let mut in_time = similar.is_some() || !ellipsoid.passed();
    // Scale by a power of two near the radius (exact) so that long products neither underflow
    // nor overflow.
    let scale = if best.0 > 0.0 && best.0.is_finite() { 2f64.powi(best.0.log2().round() as i32) } else { 1.0 };
    let scaled = |set: &[Mat]| -> Vec<Mat> {
        set.iter()
            .map(|t| {
                let mut t = t.clone();
                t.scale(1.0 / scale);
                t
            })
            .collect()
    };
    let mut flops_left = budget.flops;
    let transformed = match (similar, containing) {
        (Some(similar), _) => nearer_extremal(scaled(&similar), scaled(floats), &mut flops_left, &ellipsoid),
        // Out of time: the products' norms in the original coordinates bound the radius better
        // than those in an ill-conditioned basis, and every word names the same letters.
        (None, Some(wider)) if !in_time => scaled(&wider.iter().map(RatMat::to_f64).collect::<Vec<_>>()),
        (None, _) => scaled(floats),
    };
    best.0 /= scale;
    let deadline = budget.deadline.share(0.9);
    let mut nodes = 0u64;
    let mut upper = f64::INFINITY;
    let mut depth_used = 0;
    for delta in [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10] {
        let run = branch_and_bound(&transformed, &mut best, (delta, budget.depth), &mut flops_left, &deadline);
        nodes += run.nodes;
        if run.upper < upper {
            upper = run.upper;
            depth_used = run.depth;
        }
        if flops_left == 0 || upper <= best.0 * (1.0 + 1e-12) {
            break;
        }
        if deadline.passed() {
            in_time = false;
            break;
        }
    }
    best.0 *= scale;
    upper *= scale * (1.0 + f64::EPSILON);
    (best, upper, depth_used, nodes, in_time)
}

/// Of the ellipsoid's coordinates and the given ones, the set whose maximum-row-sum norm is
/// nearer extremal: the one with the smaller `max_{|w| = L} ||A_w||_inf^{1/|w|}` (the bound a
/// branch and bound of depth `L` without cuts proves), `L <= 8` the longest length with
/// `m^L <=` [`CHOICE_WORDS`] (at least 1); the ellipsoid's set on a tie, or when `deadline`
/// passes or the flops run out first. The ellipsoid makes the 2-norm nearly extremal, but the
/// branch and bound measures the maximum row sum, which can exceed it by `sqrt(d)`: where the
/// given coordinates are already good (the restriction's dominant basis often is, long masks
/// most of all) the similarity makes the search longer. Either set is exactly similar to the
/// exact matrices, so the bound holds with both; the products' multiply-adds are taken from
/// `flops`, the branch and bound's budget.
fn nearer_extremal(similar: Vec<Mat>, given: Vec<Mat>, flops: &mut u64, deadline: &Deadline) -> Vec<Mat> {
    let m = similar.len();
    let mut len = 1;
    while len < 8 && m.saturating_pow(len as u32 + 1) <= CHOICE_WORDS {
        len += 1;
    }
    let rate_similar = norm_rate(&similar, len, flops, deadline);
    let rate_given = norm_rate(&given, len, flops, deadline);
    match (rate_similar, rate_given) {
        (Some(s), Some(g)) if g < s => given,
        _ => similar,
    }
}

/// Most words scored by [`nearer_extremal`] per set of matrices.
const CHOICE_WORDS: usize = 64;

/// One-dimensional matrices commute: the joint spectral radius is `max |a_i|`, exactly.
fn scalar_bounds(mats: &[RatMat], base: Option<u32>) -> JsrBounds {
    let (index, value) = mats
        .iter()
        .enumerate()
        .map(|(i, m)| (i, m.get(0, 0).abs()))
        .max_by(|x, y| x.1.cmp(&y.1))
        .expect("at least one matrix");
    let exact_power = base.and_then(|b| exact_power_of(&value, b));
    let r = crate::rational::rational_to_f64(&value);
    // Round outward so that the true value is inside even after conversion.
    let lower = r * (1.0 - f64::EPSILON);
    let upper = r * (1.0 + f64::EPSILON);
    JsrBounds {
        lower,
        upper,
        witness: Witness { word: vec![index], radius: lower, exact_power, certificate: "exact" },
        depth: 1,
        nodes: mats.len() as u64,
        exact: true,
        upper_certificate: "exact",
        stopped_early: false,
        work_limited: false,
    }
}

/// `Some(m)` when `value == base^-m` exactly, `m >= 0`.
fn exact_power_of(value: &BigRational, base: u32) -> Option<u64> {
    if !value.numer().is_one() {
        return None;
    }
    let b = BigInt::from(base);
    let mut den = value.denom().clone();
    let mut m = 0u64;
    while den > BigInt::one() {
        if !(&den % &b).is_zero() {
            return None;
        }
        den /= &b;
        m += 1;
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rat(n: usize, v: &[(i64, i64)]) -> RatMat {
        RatMat::from_fractions(n, v)
    }

    #[test]
    fn commuting_diagonal_pair() {
        // diag(1/2, 1/3) and diag(1/5, 3/4): rho = 3/4 exactly (attained by the second).
        let a = rat(2, &[(1, 2), (0, 1), (0, 1), (1, 3)]);
        let b = rat(2, &[(1, 5), (0, 1), (0, 1), (3, 4)]);
        let r = jsr_bounds(&[a, b], None, JsrBudget::default(), None);
        assert!(r.lower <= 0.75 && 0.75 <= r.upper, "{r:?}");
        assert!(r.upper - r.lower < 1e-6, "{r:?}");
        assert_eq!(r.witness.certificate, "sign change");
    }

    #[test]
    fn classic_pair_with_jsr_golden_ratio() {
        // A = [[1,1],[0,1]], B = [[1,0],[1,1]]: rho = golden ratio, attained by AB (radius phi^2).
        let a = rat(2, &[(1, 1), (1, 1), (0, 1), (1, 1)]);
        let b = rat(2, &[(1, 1), (0, 1), (1, 1), (1, 1)]);
        let golden = (1.0 + 5f64.sqrt()) / 2.0;
        let r = jsr_bounds(&[a, b], None, JsrBudget::default(), None);
        assert!(r.lower <= golden && golden <= r.upper, "{r:?}");
        assert!((r.lower - golden).abs() < 1e-9, "{r:?}");
        assert!(r.upper - r.lower < 0.05, "{r:?}");
    }

    #[test]
    fn the_search_keeps_the_coordinates_nearer_extremal() {
        // diag(1/2, 1/4) has maximum row sum 1/2, its radius; similar to it by [[1, 8], [0, 1]],
        // [[1/2, -2], [0, 1/4]] has 5/2 (its square 3/2 over two factors): the first is kept,
        // whichever side it is on; on a tie the ellipsoid's.
        let good = vec![Mat::from_rows(2, vec![0.5, 0.0, 0.0, 0.25])];
        let bad = vec![Mat::from_rows(2, vec![0.5, -2.0, 0.0, 0.25])];
        let never = Deadline::never();
        let mut flops = 1_000;
        assert_eq!(nearer_extremal(bad.clone(), good.clone(), &mut flops, &never), good);
        assert_eq!(nearer_extremal(good.clone(), bad.clone(), &mut flops, &never), good);
        assert_eq!(nearer_extremal(bad.clone(), bad.clone(), &mut flops, &never), bad);
        // Without flops for the products, the ellipsoid's, as before the choice.
        assert_eq!(nearer_extremal(bad.clone(), good, &mut 0, &never), bad);
    }

    #[test]
    fn scalar_case_is_exact() {
        let r = jsr_bounds(
            &[rat(1, &[(-1, 9)]), rat(1, &[(1, 3)]), rat(1, &[(-1, 9)])],
            Some(3),
            JsrBudget::default(),
            None,
        );
        assert!(r.exact);
        assert_eq!(r.witness.exact_power, Some(1));
        assert!(r.lower <= 1.0 / 3.0 && 1.0 / 3.0 <= r.upper);
    }
}
