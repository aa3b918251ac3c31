//! The `k`-th difference scheme of a mask and its matrices: `Q = P / B^k`, the `a` matrices
//! `(T_eps)_{t,u} = q_{eps + a t - u}` that act on its row windows, and their restriction to the
//! smallest invariant subspace containing `e_0`, all exact (used by the smoothness analysis).

// Index loops mirror the matrix formulas.
#![allow(clippy::needless_range_loop)]

use super::budget::Deadline;
use super::linalg::RatMat;
use crate::error::{Error, Result};
use crate::mask::Mask;
use crate::symbol::divide_by_b;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The `k`-th difference mask `Q = P / B^k`, coefficients `q_0 .. q_M`.
pub fn difference_mask(mask: &Mask, k: u32) -> Result<Vec<BigRational>> {
    let a = mask.arity() as usize;
    let mut poly = mask.coefficients().to_vec();
    for done in 0..k {
        poly = divide_by_b(&poly, a).ok_or(Error::NotDivisible { power: k, divides: done })?;
    }
    Ok(poly)
}

/// The `a` matrices `(T_eps)_{t,u} = q_{eps + a t - u}`, `t, u = 0 .. D-1`, `D = floor(M/(a-1)) + 1`.
pub fn restricted_matrices(q: &[BigRational], arity: u32) -> Vec<RatMat> {
    let a = arity as usize;
    let m = q.len() - 1;
    let d = m / (a - 1) + 1;
    (0..a)
        .map(|eps| {
            let mut t = RatMat::zeros(d);
            for row in 0..d {
                for col in 0..d {
                    let idx = eps as i64 + (a * row) as i64 - col as i64;
                    if idx >= 0 && (idx as usize) < q.len() {
                        t.set(row, col, q[idx as usize].clone());
                    }
                }
            }
            t
        })
        .collect()
}

fn apply(t: &RatMat, v: &[BigRational]) -> Vec<BigRational> {
    let d = t.dim();
    (0..d)
        .map(|i| {
            let mut s = BigRational::zero();
            for (j, x) in v.iter().enumerate() {
                let e = t.get(i, j);
                if !e.is_zero() && !x.is_zero() {
                    s += e * x;
                }
            }
            s
        })
        .collect()
}

/// The restriction of `mats` to the smallest subspace `S` containing `e_0` and invariant under
/// all of them (exact); `None` when `deadline` passes first.
///
/// `S` is spanned by the orbit vectors `T_w e_0`, but those are no basis to compute in: they can
/// be nearly dependent (for the 4-point scheme with tension `w`, two of them are `O(w)` apart from
/// the span of the others, and the restricted matrices had entries `1 / (8 w)`), and every
/// floating-point step after this one (the ellipsoid's Gram matrix, the branch and bound's
/// norms, the polytope) inherits that condition number. So `S` gets a *dominant* reduced echelon
/// basis ([`dominant_basis`]): vectors `b_j` with `b_j[p_i] = delta_ij` at pivot positions
/// `p_0 .. p_{r-1}` and every entry at most 2 in magnitude. The coordinates of `x in S` are then
/// `x[p_i]` and the restricted matrices are `C_ij = (T b_j)[p_i]`, with
/// `||x[p]||_inf <= ||x||_inf <= 2 r ||x[p]||_inf`: within a factor `2 r` of the full space's norms
/// whatever the mask. The similarity is exact, so the joint spectral radius is that of `S`.
pub fn restrict_to_orbit(mats: &[RatMat], deadline: &Deadline) -> Option<Vec<RatMat>> {
    let d = mats[0].dim();
    let mut e0 = vec![BigRational::zero(); d];
    e0[0] = BigRational::one();
    // Orbit vectors and an echelon copy (row, pivot column) to test independence.
    let mut basis: Vec<Vec<BigRational>> = Vec::new();
    let mut echelon: Vec<(Vec<BigRational>, usize)> = Vec::new();
    let add = |v: Vec<BigRational>, basis: &mut Vec<Vec<BigRational>>, echelon: &mut Vec<(Vec<BigRational>, usize)>| {
        let mut r = v.clone();
        for (row, p) in echelon.iter() {
            if !r[*p].is_zero() {
                let f = &r[*p] / &row[*p];
                for (x, y) in r.iter_mut().zip(row) {
                    if !y.is_zero() {
                        *x -= &f * y;
                    }
                }
            }
        }
        if let Some(p) = r.iter().position(|x| !x.is_zero()) {
            echelon.push((r, p));
            basis.push(v);
            true
        } else {
            false
        }
    };
    add(e0, &mut basis, &mut echelon);
    let mut i = 0;
    while i < basis.len() && basis.len() < d {
        if deadline.passed() {
            return None;
        }
        for t in mats {
            let v = apply(t, &basis[i]);
            add(v, &mut basis, &mut echelon);
            if basis.len() == d {
                break;
            }
        }
        i += 1;
    }
    if basis.len() == d {
        // Whole space: keep the original coordinates.
        return Some(mats.to_vec());
    }
    let (basis, pivots) = dominant_basis(echelon, deadline)?;
    let r = basis.len();
    mats.iter()
        .map(|t| {
            if deadline.passed() {
                return None;
            }
            let mut c = RatMat::zeros(r);
            for (j, b) in basis.iter().enumerate() {
                let image = apply(t, b);
                for (i, &p) in pivots.iter().enumerate() {
                    c.set(i, j, image[p].clone());
                }
            }
            Some(c)
        })
        .collect()
}

/// A basis of the span of the echelon rows `(row, pivot)` (each row zero at the pivots of the
/// rows before it, nonzero at its own) that is reduced and *dominant*: `b_j[p_i] = delta_ij` and
/// `|b_j[k]| <= 2` for every entry; with its pivots. `None` when `deadline` passes first.
///
/// Back substitution makes the reduced echelon form. Then while some `|b_j[k]| > 2` (`k` not a
/// pivot), `k` replaces `p_j` as pivot (`b_j /= b_j[k]`, `b_i -= b_i[k] b_j` for `i != j`): the
/// determinant of the pivot rows of any fixed basis grows by `|b_j[k]| > 2` at each exchange, and
/// it is bounded over the finitely many choices of pivots, so this ends (the "maxvol" idea of
/// Goreinov and Tyrtyshnikov, *The maximal-volume concept in approximation by low-rank
/// matrices*, 2001, here in exact arithmetic).
fn dominant_basis(
    echelon: Vec<(Vec<BigRational>, usize)>,
    deadline: &Deadline,
) -> Option<(Vec<Vec<BigRational>>, Vec<usize>)> {
    let (mut rows, mut pivots): (Vec<Vec<BigRational>>, Vec<usize>) = echelon.into_iter().unzip();
    // Pivot on (j, k): b_j[k] becomes 1 and every other row 0 at k.
    let pivot_on = |rows: &mut Vec<Vec<BigRational>>, j: usize, k: usize| {
        let p = rows[j][k].clone();
        rows[j].iter_mut().for_each(|x| *x /= &p);
        let row = rows[j].clone();
        for i in (0..rows.len()).filter(|&i| i != j) {
            let f = rows[i][k].clone();
            if !f.is_zero() {
                for (x, y) in rows[i].iter_mut().zip(&row) {
                    if !y.is_zero() {
                        *x -= &f * y;
                    }
                }
            }
        }
    };
    for j in 0..rows.len() {
        pivot_on(&mut rows, j, pivots[j]);
    }
    let two = BigRational::from_integer(2.into());
    loop {
        if deadline.passed() {
            return None;
        }
        let large = (0..rows.len())
            .flat_map(|j| (0..rows[j].len()).map(move |k| (j, k)))
            .find(|&(j, k)| rows[j][k].abs() > two);
        let Some((j, k)) = large else { return Some((rows, pivots)) };
        pivot_on(&mut rows, j, k);
        pivots[j] = k;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rational::parse_rational;

    fn q(text: &str) -> BigRational {
        parse_rational(text).unwrap()
    }

    fn rows(entries: &[&[&str]]) -> Vec<Vec<BigRational>> {
        entries.iter().map(|r| r.iter().map(|x| q(x)).collect()).collect()
    }

    /// Whether `basis` is reduced at `pivots` (`b_j[p_i] = delta_ij`) with every entry at most 2.
    fn dominant(basis: &[Vec<BigRational>], pivots: &[usize]) -> bool {
        let two = q("2");
        basis.iter().enumerate().all(|(j, b)| {
            b.iter().all(|x| x.abs() <= two)
                && pivots.iter().enumerate().all(|(i, &p)| b[p] == if i == j { q("1") } else { q("0") })
        })
    }

    #[test]
    fn the_basis_is_reduced_and_dominant() {
        // span{(1, 3, 5), (0, 1, 7)}: the reduced echelon form at pivots 0, 1 is (1, 0, -16),
        // (0, 1, 7); -16 is too large, so column 2 becomes the first pivot: (-1/16, 0, 1),
        // (7/16, 1, 0).
        let echelon = vec![(rows(&[&["1", "3", "5"]])[0].clone(), 0), (rows(&[&["0", "1", "7"]])[0].clone(), 1)];
        let (basis, pivots) = dominant_basis(echelon, &Deadline::never()).unwrap();
        assert_eq!(pivots, vec![2, 1]);
        assert_eq!(basis, rows(&[&["-1/16", "0", "1"], &["7/16", "1", "0"]]));
        assert!(dominant(&basis, &pivots));
        // Already dominant: only normalised.
        let echelon = vec![(rows(&[&["2", "1", "0"]])[0].clone(), 0)];
        let (basis, pivots) = dominant_basis(echelon, &Deadline::never()).unwrap();
        assert_eq!((basis, pivots), (rows(&[&["1", "1/2", "0"]]), vec![0]));
        assert!(dominant_basis(vec![(rows(&[&["1", "9"]])[0].clone(), 0)], &Deadline::after_ms(0)).is_none());
    }

    #[test]
    fn a_nearly_dependent_orbit_restricts_to_well_conditioned_matrices() {
        // The 4-point scheme with tension w = 1e-300: the orbit of e_0 spans e_0 .. e_3 (the
        // matrices never reach e_4), but its vectors T_w e_0 are O(w) apart from each other's
        // span, and in their basis T_0 had the entry 1 / (8 w) = 1.25e299. In the dominant basis
        // the restriction is the leading 4 x 4 block itself.
        let w = q("1e-300");
        let (half, zero, one) = (q("1/2"), q("0"), q("1"));
        let p = vec![-w.clone(), zero.clone(), &half + &w, one, &half + &w, zero, -w];
        let mask = Mask::new(2, -3, p).unwrap();
        let full = restricted_matrices(&difference_mask(&mask, 2).unwrap(), 2);
        let restricted = restrict_to_orbit(&full, &Deadline::never()).unwrap();
        for (c, t) in restricted.iter().zip(&full) {
            assert_eq!(c.dim(), 4);
            for i in 0..4 {
                for j in 0..4 {
                    assert_eq!(c.get(i, j), t.get(i, j), "({i}, {j})");
                }
            }
            assert!(c.to_f64().norm_inf() <= t.to_f64().norm_inf());
        }
        assert!(restrict_to_orbit(&full, &Deadline::after_ms(0)).is_none());
    }
}
