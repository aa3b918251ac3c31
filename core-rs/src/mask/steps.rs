//! The mask of a scheme of the family made in steps, and its rounding a slice at a time, for a
//! caller that must not hold its thread long (a web page, a task at a time): at 12 points and
//! a = 1000 the `N a` exact Lagrange weights and their rounding took 60 ms in one wasm call.

use super::Mask;
use crate::lagrange::lagrange_weights;
use crate::rational::rational_to_f64;
use crate::scheme::Scheme;
use num_rational::BigRational;
use num_traits::Zero;

/// [`Mask::from_scheme`], a few phases `l` (each `N` weights) at a time.
#[derive(Clone, Debug)]
pub struct MaskSteps {
    arity: u32,
    nodes: Vec<i64>,
    lowest: i64,
    /// The next phase to make and the last one.
    next: i64,
    end: i64,
    coefficients: Vec<BigRational>,
}

impl MaskSteps {
    /// Nothing made yet.
    pub fn new(scheme: &Scheme) -> MaskSteps {
        let a = i64::from(scheme.arity());
        let nodes: Vec<i64> = scheme.node_offsets().collect();
        let lowest = scheme.phases().start() - a * nodes[nodes.len() - 1];
        let highest = scheme.phases().end() - a * nodes[0];
        MaskSteps {
            arity: scheme.arity(),
            lowest,
            next: *scheme.phases().start(),
            end: *scheme.phases().end(),
            coefficients: vec![BigRational::zero(); (highest - lowest + 1) as usize],
            nodes,
        }
    }

    /// Makes the weights of up to `phases` more phases; true once every phase is made.
    pub fn step(&mut self, phases: usize) -> bool {
        let a = i64::from(self.arity);
        for _ in 0..phases {
            if self.next > self.end {
                break;
            }
            let l = self.next;
            for (j, w) in self.nodes.iter().zip(lagrange_weights(&self.nodes, l, a)) {
                self.coefficients[(l - a * j - self.lowest) as usize] = w;
            }
            self.next += 1;
        }
        self.next > self.end
    }

    /// The mask, the phases not made yet made now.
    pub fn finish(mut self) -> Mask {
        self.step(usize::MAX);
        Mask::trimmed(self.arity, self.lowest, self.coefficients)
    }
}

impl Mask {
    /// Rounds up to `count` more coefficients into `done` (the first ones rounded so far), and
    /// once all are, keeps them as [`Mask::coefficients_f64`]; true then (at once if they were).
    pub fn round_step(&self, done: &mut Vec<f64>, count: usize) -> bool {
        if self.rounded.get().is_some() {
            return true;
        }
        let from = done.len().min(self.coefficients.len());
        let to = from.saturating_add(count).min(self.coefficients.len());
        done.extend(self.coefficients[from..to].iter().map(rational_to_f64));
        if done.len() < self.coefficients.len() {
            return false;
        }
        let _ = self.rounded.set(std::mem::take(done));
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn in_steps_of_any_size_the_same_mask() {
        for (n, a) in [(3, 3), (4, 2), (5, 7), (6, 4), (11, 9), (12, 25)] {
            let scheme = Scheme::new(n, a).unwrap();
            let whole = Mask::from_scheme(&scheme);
            for size in [1, 3, 1000] {
                let mut steps = MaskSteps::new(&scheme);
                let mut calls = 1;
                while !steps.step(size) {
                    calls += 1;
                }
                assert_eq!(calls, (scheme.phases().count()).div_ceil(size).max(1), "{n} {a} {size}");
                assert_eq!(steps.finish(), whole, "{n} {a} {size}");
            }
            // Finished before every step: the rest is made then.
            let mut steps = MaskSteps::new(&scheme);
            steps.step(1);
            assert_eq!(steps.finish(), whole);
        }
    }

    #[test]
    fn rounds_a_slice_at_a_time_then_keeps_the_rounding() {
        let mask = Mask::from_scheme(&Scheme::new(6, 5).unwrap());
        let all: Vec<f64> = mask.coefficients().iter().map(rational_to_f64).collect();
        let mut done = Vec::new();
        let mut calls = 1;
        while !mask.round_step(&mut done, 7) {
            calls += 1;
            assert!(mask.rounded.get().is_none());
        }
        assert_eq!(calls, all.len().div_ceil(7));
        assert_eq!(mask.coefficients_f64(), all.as_slice());
        assert!(mask.round_step(&mut Vec::new(), 1));
    }

    #[test]
    fn rounds_once_and_copies_keep_the_rounding() {
        let m = Mask::from_scheme(&Scheme::new(5, 7).unwrap());
        assert!(m.rounded.get().is_none());
        let rounded = m.coefficients_f64().to_vec();
        assert_eq!(rounded, m.coefficients().iter().map(rational_to_f64).collect::<Vec<_>>());
        assert!(std::ptr::eq(m.coefficients_f64(), m.coefficients_f64()));
        let copy = m.clone();
        assert_eq!(copy.rounded.get(), Some(&rounded));
        // Equality is the coefficients', rounded or not.
        assert_eq!(Mask::from_scheme(&Scheme::new(5, 7).unwrap()), m);
        assert_ne!(Mask::from_scheme(&Scheme::new(5, 9).unwrap()), m);
    }
}
