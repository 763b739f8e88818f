//! Standard normal draws in bulk: the puffs' random walk takes two a puff a step, drawn here
//! before the puffs move rather than between their updates, from the same stream in the same
//! order, so the values and the stream's state after are those of the draws one at a time.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// Two columns of normals, `a[k]` and `b[k]` the k-th pair of draws (x, then y). Scratch:
/// a clone has the same room but no values, as they are drawn anew before each use.
#[derive(Debug, Default)]
pub(super) struct NormalPairs {
    pub a: Vec<f64>,
    pub b: Vec<f64>,
}

impl Clone for NormalPairs {
    fn clone(&self) -> Self {
        Self {
            a: Vec::with_capacity(self.a.len()),
            b: Vec::with_capacity(self.b.len()),
        }
    }
}

impl NormalPairs {
    /// Draws `n` pairs from `rng`: a[0], b[0], a[1], b[1], ... in that order.
    pub fn draw<R: Rng + ?Sized>(&mut self, n: usize, rng: &mut R) {
        self.a.resize(n, 0.0);
        self.b.resize(n, 0.0);
        let (a, b) = (&mut self.a[..n], &mut self.b[..n]);
        for k in 0..n {
            a[k] = StandardNormal.sample(rng);
            b[k] = StandardNormal.sample(rng);
        }
    }
}
