//! The lower bound's search: every product up to a length, scored by `rho(A_w)^{1/|w|}`.

use super::super::budget::{Deadline, Every};
use super::super::linalg::Mat;

/// Largest `rho(A_w)^{1/|w|}` over all words of length `1..=L`, `sum_l m^l <= words`.
/// A score `rho(A_w)^{1/|w|}` with its word.
pub(super) type Scored = (f64, Vec<usize>);

/// The best word and the (up to 8) words within `1e-9` of it, for the invariant polytope.
/// Stops early, with what it has scored, when `deadline` passes.
pub(super) fn enumerate_products(mats: &[Mat], words: usize, deadline: &Deadline) -> (Scored, Vec<Scored>) {
    let m = mats.len();
    let d = mats[0].dim();
    let mut best = (0.0f64, vec![0usize]);
    let mut near: Vec<(f64, Vec<usize>)> = Vec::new();
    // Longest length L with sum_{l <= L} m^l <= words (at least 1).
    let mut max_len = 0;
    let mut total = 0usize;
    let mut layer = 1usize;
    while max_len < 64 {
        layer = layer.saturating_mul(m);
        if max_len >= 1 && total.saturating_add(layer) > words {
            break;
        }
        total = total.saturating_add(layer);
        max_len += 1;
    }
    // Depth-first over words; products[l] is the product of the first l + 1 letters.
    let mut products: Vec<Mat> = (0..max_len).map(|_| Mat::zeros(d)).collect();
    let mut word: Vec<usize> = Vec::with_capacity(max_len);
    let mut next: Vec<usize> = vec![0];
    let mut clock = Every::per_flops(12 * d * d * d);
    while let Some(top) = next.last_mut() {
        let letter = *top;
        if letter >= m {
            next.pop();
            word.pop();
            continue;
        }
        if clock.passed(deadline) {
            break;
        }
        *top += 1;
        let l = word.len();
        if l == 0 {
            products[0] = mats[letter].clone();
        } else {
            let (head, tail) = products.split_at_mut(l);
            head[l - 1].mul_into(&mats[letter], &mut tail[0]);
        }
        word.push(letter);
        // The spectral radius only depends on the word up to rotation: score necklaces once.
        if is_lyndon(&word) {
            if let Some(r) = products[l].spectral_radius() {
                let score = r.powf(1.0 / (l + 1) as f64);
                if score > best.0 * (1.0 - 1e-9) && near.len() < 64 {
                    near.push((score, word.clone()));
                }
                if score > best.0 * (1.0 + 1e-9) {
                    best = (score, word.clone());
                }
            }
        }
        if l + 1 < max_len {
            next.push(0);
        } else {
            word.pop();
        }
    }
    let dominant = near.into_iter().filter(|(s, _)| *s >= best.0 * (1.0 - 1e-9)).take(8).collect();
    (best, dominant)
}

/// `max_{|w| = len} ||fl(A_w)||_inf^{1/len}` over every word of length `len` (a floating-point
/// estimate, to compare coordinates, not a bound), taking its multiply-adds from `flops`; `None`
/// when `flops` runs out or `deadline` passes first.
pub(super) fn norm_rate(mats: &[Mat], len: usize, flops: &mut u64, deadline: &Deadline) -> Option<f64> {
    let m = mats.len();
    let d = mats[0].dim();
    let cost = (d * d * d) as u64;
    let mut products: Vec<Mat> = (0..len).map(|_| Mat::zeros(d)).collect();
    let mut next: Vec<usize> = vec![0];
    let mut worst = 0.0f64;
    let mut clock = Every::per_flops(2 * d * d * d);
    while let Some(top) = next.last_mut() {
        let letter = *top;
        if letter >= m {
            next.pop();
            continue;
        }
        if *flops < cost || clock.passed(deadline) {
            return None;
        }
        *top += 1;
        let l = next.len() - 1;
        if l == 0 {
            products[0] = mats[letter].clone();
        } else {
            *flops -= cost;
            let (head, tail) = products.split_at_mut(l);
            head[l - 1].mul_into(&mats[letter], &mut tail[0]);
        }
        if l + 1 < len {
            next.push(0);
        } else {
            worst = worst.max(products[l].norm_inf());
        }
    }
    Some(worst.powf(1.0 / len as f64))
}

/// Whether `w` is a Lyndon word: strictly smaller than its other rotations, so aperiodic. The
/// spectral radius of a product depends on its word only up to rotation, and
/// `rho(A_u^k)^{1/(k|u|)} = rho(A_u)^{1/|u|}`, so Lyndon words are the only ones to score.
pub(super) fn is_lyndon(w: &[usize]) -> bool {
    let n = w.len();
    (1..n).all(|s| {
        for i in 0..n {
            let (x, y) = (w[(i + s) % n], w[i]);
            if x != y {
                return x > y;
            }
        }
        false
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_norm_rate_is_the_largest_product_norm_of_its_length() {
        // A = [[1/2, 1], [0, 1/4]], B = diag(1/2, 1/2): of AA = [[1/4, 3/4], [0, 1/16]], AB, BA
        // (both [[1/4, 1/2], [0, 1/8]]) and BB = diag(1/4, 1/4), AA has the largest row sum, 1.
        let a = Mat::from_rows(2, vec![0.5, 1.0, 0.0, 0.25]);
        let b = Mat::from_rows(2, vec![0.5, 0.0, 0.0, 0.5]);
        let mut flops = 1000;
        assert_eq!(norm_rate(&[a.clone(), b.clone()], 2, &mut flops, &Deadline::never()), Some(1.0));
        assert_eq!(flops, 1000 - 4 * 8, "one 2 x 2 product per word of length 2");
        // Length 1: the row sums of A, 3/2.
        assert_eq!(norm_rate(&[a.clone(), b.clone()], 1, &mut flops, &Deadline::never()), Some(1.5));
        // Out of flops: no estimate.
        assert_eq!(norm_rate(&[a, b], 2, &mut 20, &Deadline::never()), None);
    }

    #[test]
    fn necklaces() {
        assert!(is_lyndon(&[0, 0, 1]));
        assert!(!is_lyndon(&[0, 1, 0]));
        assert!(!is_lyndon(&[0, 1, 0, 1]));
        assert!(!is_lyndon(&[1, 0]));
        assert!(is_lyndon(&[1]) && !is_lyndon(&[0, 0]));
    }
}
