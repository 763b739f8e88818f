//! Fuzzy c-means, MATLAB's `fcm`: exponent m (2), at most 100 iterations, stop when the
//! objective improves by less than 1e-5; the initial partition is random (MATLAB's
//! `initfcm`: uniform memberships, each row's normalised to sum 1), here drawn from a seed.

use crate::anfis::error::{AnfisError, Result, invalid_params};
use crate::base::{FieldErrors, Validate};
use rand::{RngExt, SeedableRng};

/// MATLAB's fcm options (`fcmOptions`: Exponent, MaxNumIteration, MinImprovement) and the
/// seed of the initial partition.
#[derive(Debug, Clone, PartialEq)]
pub struct FcmOptions {
    /// Number of clusters (>= 2, at most the number of rows).
    pub clusters: usize,
    /// Fuzzy partition exponent (> 1; MATLAB's default 2).
    pub exponent: f64,
    /// Most iterations (>= 1; MATLAB's default 100).
    pub max_iterations: usize,
    /// Stop when the objective improves by less than this (>= 0; MATLAB's 1e-5).
    pub min_improvement: f64,
    /// Seed of the random initial partition (same seed, same result).
    pub seed: u64,
}

impl FcmOptions {
    /// MATLAB's defaults for `clusters` clusters, seed 1.
    pub fn new(clusters: usize) -> FcmOptions {
        FcmOptions {
            clusters,
            exponent: 2.0,
            max_iterations: 100,
            min_improvement: 1e-5,
            seed: 1,
        }
    }

    fn check_for(&self, rows: usize, e: &mut FieldErrors) {
        e.require(self.clusters >= 2, "clusters", || "need at least 2".into());
        e.require(self.clusters <= rows, "clusters", || {
            format!(
                "{} clusters for {rows} rows: at most one per row",
                self.clusters
            )
        });
        e.require(
            self.exponent > 1.0 && self.exponent.is_finite(),
            "exponent",
            || "must be finite and > 1".into(),
        );
        e.require(self.max_iterations >= 1, "max_iterations", || {
            "must be at least 1".into()
        });
        e.require(
            self.min_improvement >= 0.0 && self.min_improvement.is_finite(),
            "min_improvement",
            || "must be finite and >= 0".into(),
        );
    }
}

impl Validate for FcmOptions {
    fn validate(&self, e: &mut FieldErrors) {
        self.check_for(usize::MAX, e);
    }
}

/// What `fcm` found.
#[derive(Debug, Clone, PartialEq)]
pub struct Fcm {
    /// Cluster centres, clusters x dims, row-major (data units).
    pub centres: Vec<f64>,
    /// Memberships, clusters x rows, row-major; each row's memberships sum to 1.
    pub memberships: Vec<f64>,
    /// The objective sum_i sum_k u_ik^m ||x_k - c_i||^2 after each iteration.
    pub objective: Vec<f64>,
}

/// Fuzzy c-means of `data` (rows x `dims`, row-major) with MATLAB's iteration: centres from
/// the memberships, the objective, memberships from the distances; stops after
/// `max_iterations` or when the objective improves by less than `min_improvement`.
/// Every bad option is reported at once (`AnfisError::InvalidParams`).
pub fn fcm(data: &[f64], dims: usize, opt: &FcmOptions) -> Result<Fcm> {
    let rows = super::rows_of(data, dims)?;
    let mut errors = FieldErrors::new();
    opt.check_for(rows, &mut errors);
    if let Some(e) = invalid_params(errors) {
        return Err(e);
    }
    let c = opt.clusters;
    let m = opt.exponent;
    // initfcm: uniform random memberships, each data row's normalised to sum 1.
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(opt.seed);
    let mut u = vec![0.0; c * rows];
    for k in 0..rows {
        let col: Vec<f64> = (0..c).map(|_| rng.random::<f64>()).collect();
        let s: f64 = col.iter().sum();
        for i in 0..c {
            u[i * rows + k] = col[i] / s;
        }
    }
    let mut centres = vec![0.0; c * dims];
    let mut objective = Vec::new();
    let mut d2 = vec![0.0; c * rows];
    for it in 0..opt.max_iterations {
        // Centres: sum_k u^m x_k / sum_k u^m.
        for i in 0..c {
            let mut w = 0.0;
            let ci = &mut centres[i * dims..(i + 1) * dims];
            ci.fill(0.0);
            for (k, x) in data.chunks_exact(dims).enumerate() {
                let um = u[i * rows + k].powf(m);
                w += um;
                ci.iter_mut().zip(x).for_each(|(a, b)| *a += um * b);
            }
            ci.iter_mut().for_each(|a| *a /= w);
        }
        // Squared distances and the objective with the memberships that made the centres.
        let mut obj = 0.0;
        for i in 0..c {
            let ci = &centres[i * dims..(i + 1) * dims];
            for (k, x) in data.chunks_exact(dims).enumerate() {
                let s: f64 = x.iter().zip(ci).map(|(a, b)| (a - b) * (a - b)).sum();
                d2[i * rows + k] = s;
                obj += s * u[i * rows + k].powf(m);
            }
        }
        objective.push(obj);
        // Memberships: u_ik = d_ik^(-2/(m-1)) / sum_j d_jk^(-2/(m-1)); a row on a centre
        // belongs to it alone.
        let e = -1.0 / (m - 1.0);
        for k in 0..rows {
            if let Some(on) = (0..c).find(|&i| d2[i * rows + k] == 0.0) {
                for i in 0..c {
                    u[i * rows + k] = if i == on { 1.0 } else { 0.0 };
                }
                continue;
            }
            let t: Vec<f64> = (0..c).map(|i| d2[i * rows + k].powf(e)).collect();
            let s: f64 = t.iter().sum();
            for i in 0..c {
                u[i * rows + k] = t[i] / s;
            }
        }
        if it > 0 && (objective[it] - objective[it - 1]).abs() < opt.min_improvement {
            break;
        }
    }
    if centres.iter().any(|v| !v.is_finite()) {
        return Err(AnfisError::Numerical("fcm: centres are not finite".into()));
    }
    Ok(Fcm {
        centres,
        memberships: u,
        objective,
    })
}
