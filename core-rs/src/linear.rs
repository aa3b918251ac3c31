//! Exact linear systems over the rationals: the one solver of the steps that must not round
//! (the snapping of printed decimals to the nearest mask with the wanted sum rules, and the values
//! of a scaling function at the integers).

use num_rational::BigRational;
use num_traits::Zero;

/// The solution of the system `rows` in `unknowns` unknowns (each row `unknowns` coefficients,
/// then its right side; as many rows as unknowns or more) by exact Gauss-Jordan elimination, or
/// `None` unless there is exactly one: a column without a pivot leaves an unknown free (many
/// solutions), and a left-over row that reads `0 = c`, `c != 0`, allows none.
pub(crate) fn unique_solution(mut rows: Vec<Vec<BigRational>>, unknowns: usize) -> Option<Vec<BigRational>> {
    for col in 0..unknowns {
        let pivot = (col..rows.len()).find(|&r| !rows[r][col].is_zero())?;
        rows.swap(col, pivot);
        let inverse = rows[col][col].recip();
        for x in rows[col].iter_mut() {
            *x *= &inverse;
        }
        let pivot_row = rows[col].clone();
        for (r, row) in rows.iter_mut().enumerate() {
            if r != col && !row[col].is_zero() {
                let factor = row[col].clone();
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *x -= &factor * p;
                }
            }
        }
    }
    if rows[unknowns..].iter().any(|row| !row[unknowns].is_zero()) {
        return None;
    }
    Some(rows[..unknowns].iter().map(|row| row[unknowns].clone()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;

    fn q(p: i64) -> BigRational {
        BigRational::from_integer(BigInt::from(p))
    }

    #[test]
    fn one_solution_none_or_many() {
        // x + y = 3, x - y = 1: (2, 1); a third row that agrees changes nothing.
        let rows = |third: i64| vec![vec![q(1), q(1), q(3)], vec![q(1), q(-1), q(1)], vec![q(2), q(0), q(third)]];
        assert_eq!(unique_solution(rows(4), 2), Some(vec![q(2), q(1)]));
        assert_eq!(unique_solution(rows(5), 2), None, "2x = 5 contradicts x = 2");
        // x + y = 1 twice: a line of solutions.
        assert_eq!(unique_solution(vec![vec![q(1), q(1), q(1)], vec![q(2), q(2), q(2)]], 2), None);
    }
}
