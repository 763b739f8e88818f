//! Subtractive clustering (Chiu 1994), MATLAB's `subclust`: the data scaled to [0, 1] by
//! each column's range, the potential of every row sum_j exp(-4 ||(x_i - x_j) / r_a||^2),
//! the highest-potential row taken as a centre, the potentials reduced around it with
//! r_b = squash r_a, repeated while the best remaining potential passes the accept ratio
//! of the first centre's, or passes the reject ratio and lies far enough from every centre
//! (ratio + the least distance in radii >= 1; a row that fails is dropped and the next
//! tried). Sigmas of the Gaussian MFs are r_a (max - min) / sqrt(8), per column.

use crate::anfis::error::{AnfisError, Result, invalid_params};
use crate::base::FieldErrors;

/// MATLAB's subclust options (`ClusterInfluenceRange`, `SquashFactor`, `AcceptRatio`,
/// `RejectRatio`).
#[derive(Debug, Clone, PartialEq)]
pub struct SubclustOptions {
    /// Cluster radius per column in (0, 1] of its range; one value is used for every
    /// column (MATLAB's default 0.5).
    pub radii: Vec<f64>,
    /// Squash factor (> 0): reduction radius r_b = squash r_a (1.25).
    pub squash: f64,
    /// Accept ratio in (0, 1] (0.5).
    pub accept: f64,
    /// Reject ratio in [0, accept] (0.15).
    pub reject: f64,
}

impl Default for SubclustOptions {
    fn default() -> Self {
        SubclustOptions {
            radii: vec![0.5],
            squash: 1.25,
            accept: 0.5,
            reject: 0.15,
        }
    }
}

/// What `subclust` found.
#[derive(Debug, Clone, PartialEq)]
pub struct Subclust {
    /// Cluster centres (data rows), clusters x dims, row-major, in data units.
    pub centres: Vec<f64>,
    /// Per column, the Gaussian width r_a (max - min) / sqrt(8) (data units).
    pub sigmas: Vec<f64>,
}

impl SubclustOptions {
    /// Every bad option, for data of `dims` columns.
    pub(crate) fn errors(&self, dims: usize) -> FieldErrors {
        let mut e = FieldErrors::new();
        e.require(
            self.radii.len() == 1 || self.radii.len() == dims,
            "radius",
            || {
                format!(
                    "{} radii for {dims} columns: give one or one per column",
                    self.radii.len()
                )
            },
        );
        for (k, r) in self.radii.iter().enumerate() {
            e.require(*r > 0.0 && *r <= 1.0, &format!("radius[{k}]"), || {
                format!("{r} is outside (0, 1]")
            });
        }
        e.require(
            self.squash > 0.0 && self.squash.is_finite(),
            "squash",
            || "must be finite and > 0".into(),
        );
        e.require(self.accept > 0.0 && self.accept <= 1.0, "accept", || {
            format!("{} is outside (0, 1]", self.accept)
        });
        e.require(
            self.reject >= 0.0 && self.reject <= self.accept,
            "reject",
            || format!("{} is outside [0, accept]", self.reject),
        );
        e
    }
}

/// Subtractive clustering of `data` (rows x `dims`, row-major); bad options are all
/// reported at once (`AnfisError::InvalidParam`), a constant column is an error.
pub fn subclust(data: &[f64], dims: usize, opt: &SubclustOptions) -> Result<Subclust> {
    let rows = super::rows_of(data, dims)?;
    if let Some(e) = invalid_params(opt.errors(dims)) {
        return Err(e);
    }
    let radii: Vec<f64> = (0..dims)
        .map(|k| opt.radii[if opt.radii.len() == 1 { 0 } else { k }])
        .collect();
    let mut lo = vec![f64::INFINITY; dims];
    let mut hi = vec![f64::NEG_INFINITY; dims];
    for x in data.chunks_exact(dims) {
        for k in 0..dims {
            lo[k] = lo[k].min(x[k]);
            hi[k] = hi[k].max(x[k]);
        }
    }
    if let Some(k) = (0..dims).find(|&k| hi[k] == lo[k]) {
        return Err(AnfisError::InvalidData(format!(
            "column {} is constant ({}): it has no range to scale the radius by",
            k + 1,
            lo[k]
        )));
    }
    // Scaled to [0, 1] per column, then divided by the radius: distances in radii.
    let za: Vec<f64> = data
        .chunks_exact(dims)
        .flat_map(|x| {
            (0..dims)
                .map(|k| (x[k] - lo[k]) / (hi[k] - lo[k]) / radii[k])
                .collect::<Vec<_>>()
        })
        .collect();
    let dist2 = |a: usize, b: usize, scale: f64| -> f64 {
        (0..dims)
            .map(|k| {
                let d = (za[a * dims + k] - za[b * dims + k]) / scale;
                d * d
            })
            .sum()
    };
    let mut pot: Vec<f64> = (0..rows)
        .map(|i| (0..rows).map(|j| (-4.0 * dist2(i, j, 1.0)).exp()).sum())
        .collect();
    let argmax = |p: &[f64]| -> (usize, f64) {
        p.iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(bi, bv), (i, &v)| {
                if v > bv { (i, v) } else { (bi, bv) }
            })
    };
    let (mut best, mut best_pot) = argmax(&pot);
    let reference = best_pot;
    let mut chosen: Vec<usize> = Vec::new();
    while best_pot > 0.0 {
        let ratio = best_pot / reference;
        if ratio <= opt.reject {
            break;
        }
        if ratio <= opt.accept {
            let dmin = chosen
                .iter()
                .map(|&c| dist2(best, c, 1.0))
                .fold(f64::INFINITY, f64::min)
                .sqrt();
            if ratio + dmin < 1.0 {
                // Too close for its potential: drop this row and try the next best.
                pot[best] = 0.0;
                (best, best_pot) = argmax(&pot);
                continue;
            }
        }
        chosen.push(best);
        for (i, p) in pot.iter_mut().enumerate() {
            *p = (*p - best_pot * (-4.0 * dist2(i, best, opt.squash)).exp()).max(0.0);
        }
        (best, best_pot) = argmax(&pot);
    }
    let centres = chosen
        .iter()
        .flat_map(|&c| data[c * dims..(c + 1) * dims].to_vec())
        .collect();
    let sigmas = (0..dims)
        .map(|k| radii[k] * (hi[k] - lo[k]) / 8f64.sqrt())
        .collect();
    Ok(Subclust { centres, sigmas })
}
