//! A grid over the puffs for point concentration when puffs are many. Each cell lists the
//! puffs whose centres lay in it when the grid was built, and the largest reach among them (a
//! puff adds to the concentration only within its reach, sqrt(CUTOFF_R2) = 7 radii); a query
//! visits the cells within the largest reach of the point, skips those whose puffs all fall
//! short of it, and sums the contributions it finds in the puffs' own order. The terms are the
//! direct sum's terms and the order is the direct sum's order, so the value is the direct
//! sum's to the bit.
//!
//! Puffs move little per step, so a grid serves later states too: the query widens every
//! cell by how far any puff has drifted and grown since the build, and sums the puffs released
//! since then directly. A removed puff (at the border) shifts the others' places, so the grid
//! is then rebuilt, as it is once the drift passes a quarter of a cell.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

use super::kernel::{CUTOFF_R2, contribution};

/// From this many puffs on, a plume state queried more than once is summed through the index
/// (`cargo bench --bench sim`, docs/benchmarks.md).
const INDEX_MIN_PUFFS: usize = 500;

/// Slack (m per m of cell) against rounding in the cell arithmetic: a skipped cell must be
/// skippable for certain.
const SLACK: f64 = 1e-6;

/// The grid: cells of one typical reach (about seven typical puff radii), never more cells
/// than about three per puff.
#[derive(Debug, Clone)]
pub(crate) struct PuffIndex {
    /// Lower-left corner of cell (0, 0) (m).
    x0: f64,
    y0: f64,
    /// Cell side (m) and its inverse.
    h: f64,
    inv_h: f64,
    nx: usize,
    ny: usize,
    /// Cell c's puffs are `order[start[c]..start[c + 1]]`, ascending.
    start: Vec<u32>,
    order: Vec<u32>,
    /// Largest squared reach, CUTOFF_R2 r^2 (m^2), of each cell's puffs at the build.
    reach2: Vec<f64>,
    /// Largest squared reach of any puff at the build (m^2).
    max_reach2: f64,
    /// The puffs at the build (m, m, m^2): later states are measured against them.
    xs: Vec<f64>,
    ys: Vec<f64>,
    r2s: Vec<f64>,
}

/// How far a later state's puffs are from the grid's: the largest drift (m) and growth of r^2
/// (m^2) of any indexed puff.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Drift {
    moved_m: f64,
    grown_m2: f64,
}

impl Drift {
    /// A state that is the grid's own.
    pub const NONE: Drift = Drift {
        moved_m: 0.0,
        grown_m2: 0.0,
    };
}

impl PuffIndex {
    /// Indexes the puffs given as columns (m, m, m^2).
    pub fn build(xs: &[f64], ys: &[f64], r2s: &[f64]) -> Self {
        let n = xs.len();
        let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        let (mut sum_r2, mut max_r2) = (0.0, 0.0f64);
        for k in 0..n {
            x_lo = x_lo.min(xs[k]);
            x_hi = x_hi.max(xs[k]);
            y_lo = y_lo.min(ys[k]);
            y_hi = y_hi.max(ys[k]);
            sum_r2 += r2s[k];
            max_r2 = max_r2.max(r2s[k]);
        }
        if n == 0 {
            (x_lo, x_hi, y_lo, y_hi) = (0.0, 0.0, 0.0, 0.0);
        }
        let per = n.max(1) as f64;
        let (w, ht) = (x_hi - x_lo, y_hi - y_lo);
        let typical = (CUTOFF_R2 * sum_r2 / per).sqrt();
        let h = typical
            .max((w * ht / per).sqrt())
            .max(w.max(ht) / per)
            .max(1e-6);
        let inv_h = 1.0 / h;
        let nx = (w * inv_h) as usize + 1;
        let ny = (ht * inv_h) as usize + 1;
        let cells = nx * ny;
        // A counting sort by cell keeps each cell's puffs in ascending order.
        let mut start = vec![0u32; cells + 1];
        let mut reach2 = vec![0.0f64; cells];
        let mut cell = Vec::with_capacity(n);
        for k in 0..n {
            let i = (((xs[k] - x_lo) * inv_h) as usize).min(nx - 1);
            let j = (((ys[k] - y_lo) * inv_h) as usize).min(ny - 1);
            let c = j * nx + i;
            cell.push(c as u32);
            start[c + 1] += 1;
            reach2[c] = reach2[c].max(CUTOFF_R2 * r2s[k]);
        }
        for c in 0..cells {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n];
        for (k, &c) in cell.iter().enumerate() {
            order[fill[c as usize] as usize] = k as u32;
            fill[c as usize] += 1;
        }
        Self {
            x0: x_lo,
            y0: y_lo,
            h,
            inv_h,
            nx,
            ny,
            start,
            order,
            reach2,
            max_reach2: CUTOFF_R2 * max_r2,
            xs: xs.to_vec(),
            ys: ys.to_vec(),
            r2s: r2s.to_vec(),
        }
    }

    /// How far the puffs `xs, ys, r2s` (the indexed ones first, in order, then those released
    /// since) are from the grid's; `None` when the grid no longer serves them well (drifted
    /// past a quarter of a cell, or too many puffs unindexed).
    pub fn drift(&self, xs: &[f64], ys: &[f64], r2s: &[f64]) -> Option<Drift> {
        let n0 = self.xs.len();
        if xs.len() < n0 || xs.len() - n0 > n0 / 8 {
            return None;
        }
        let (mut moved2, mut grown) = (0.0f64, 0.0f64);
        for k in 0..n0 {
            let (dx, dy) = (xs[k] - self.xs[k], ys[k] - self.ys[k]);
            moved2 = moved2.max(dx * dx + dy * dy);
            grown = grown.max(r2s[k] - self.r2s[k]);
        }
        let moved_m = moved2.sqrt();
        (moved_m <= 0.25 * self.h).then_some(Drift {
            moved_m,
            grown_m2: grown,
        })
    }

    /// The sum over puffs of their contribution at (x, y) (before the factor Q / (2 pi)^1.5),
    /// equal to the direct sum over every puff; `drift` is the puffs' from the grid's.
    pub fn sum(&self, x: f64, y: f64, drift: Drift, xs: &[f64], ys: &[f64], r2s: &[f64]) -> f64 {
        let margin = drift.moved_m + SLACK * self.h;
        let grown = CUTOFF_R2 * drift.grown_m2;
        let reach = (self.max_reach2 + grown).sqrt() + margin;
        let span = |p: f64, origin: f64, n: usize| {
            let lo = ((p - reach - origin) * self.inv_h).floor();
            let hi = ((p + reach - origin) * self.inv_h).floor();
            if hi < 0.0 || lo >= n as f64 {
                None
            } else {
                Some((lo.max(0.0) as usize, (hi as usize).min(n - 1)))
            }
        };
        let mut hits: Vec<(u32, f64)> = Vec::new();
        if let (Some((i_lo, i_hi)), Some((j_lo, j_hi))) =
            (span(x, self.x0, self.nx), span(y, self.y0, self.ny))
        {
            for j in j_lo..=j_hi {
                let cy = self.y0 + j as f64 * self.h;
                let dy = (cy - y).max(y - (cy + self.h)).max(0.0);
                for i in i_lo..=i_hi {
                    let c = j * self.nx + i;
                    let cx = self.x0 + i as f64 * self.h;
                    let dx = (cx - x).max(x - (cx + self.h)).max(0.0);
                    let near = (dx * dx + dy * dy).sqrt() - margin;
                    if near > 0.0 && near * near >= self.reach2[c] + grown {
                        continue;
                    }
                    let puffs = &self.order[self.start[c] as usize..self.start[c + 1] as usize];
                    for &k in puffs {
                        let k = k as usize;
                        if let Some(v) = contribution(x, y, xs[k], ys[k], r2s[k]) {
                            hits.push((k as u32, v));
                        }
                    }
                }
            }
        }
        hits.sort_unstable_by_key(|&(k, _)| k);
        let mut c = hits.iter().fold(0.0, |c, &(_, v)| c + v);
        // The puffs released since the build come last in the plume, and last here.
        for k in self.xs.len()..xs.len() {
            if let Some(v) = contribution(x, y, xs[k], ys[k], r2s[k]) {
                c += v;
            }
        }
        c
    }
}

/// The index a plume keeps, carried from state to state while no puff is removed. It serves a
/// state queried more than once: one query, a single robot's sensor, costs less summed
/// directly; several, robots sharing a world or a transect, do not. A state whose predecessor
/// was queried more than once is taken to be so too (robots in lockstep), so its first query
/// already uses the index.
#[derive(Default)]
pub(crate) struct IndexCache {
    /// Queries of the current state.
    queries: AtomicUsize,
    /// The previous state was queried more than once.
    busy: bool,
    /// The grid serving the current state and the drift from it, settled on its second query.
    current: OnceLock<Option<(Arc<PuffIndex>, Drift)>>,
    /// The grid of an earlier state.
    carried: Option<Arc<PuffIndex>>,
}

impl IndexCache {
    /// The puffs changed (moved, grew, were released); `removed`: some were removed.
    pub fn next_state(&mut self, removed: bool) {
        let served = self.current.take().flatten().map(|(grid, _)| grid);
        let carried = served.or_else(|| self.carried.take());
        self.carried = if removed { None } else { carried };
        let queries = std::mem::take(self.queries.get_mut());
        self.busy = queries > 1;
    }

    /// The sum at (x, y) through the index, or `None` when the direct sum is the cheaper one.
    pub fn sum(&self, x: f64, y: f64, xs: &[f64], ys: &[f64], r2s: &[f64]) -> Option<f64> {
        let earlier = self.queries.fetch_add(1, Ordering::Relaxed);
        if xs.len() < INDEX_MIN_PUFFS || (earlier == 0 && !self.busy) {
            return None;
        }
        let served = self.current.get_or_init(|| {
            let carried = self.carried.as_ref().and_then(|grid| {
                let drift = grid.drift(xs, ys, r2s)?;
                Some((Arc::clone(grid), drift))
            });
            carried.or_else(|| Some((Arc::new(PuffIndex::build(xs, ys, r2s)), Drift::NONE)))
        });
        let (grid, drift) = served.as_ref()?;
        Some(grid.sum(x, y, *drift, xs, ys, r2s))
    }

    /// Whether a grid serves the current state.
    pub fn is_indexed(&self) -> bool {
        matches!(self.current.get(), Some(Some(_)))
    }
}

impl Clone for IndexCache {
    /// A copy starts without an index (it is rebuilt when needed).
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl std::fmt::Debug for IndexCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.is_indexed() {
            "indexed"
        } else {
            "not indexed"
        })
    }
}

#[cfg(test)]
mod tests;
