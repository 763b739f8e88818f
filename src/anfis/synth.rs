//! Deterministic synthetic data sets for benchmarks (`bench.rs`): shaped like the paper's
//! fused set (6 inputs u_x, u_y, rho, x, y, psi; output a heading command in rad).

use super::train_data::TrainData;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Rows of the paper's fused training set (Table II).
pub(crate) const FUSED_ROWS: usize = 16823;

/// `rows` samples with `inputs` columns (the first six as in the paper, further ones
/// uniform in [0, 1]), from `seed`. The output is a smooth nonlinear heading command.
pub(crate) fn fused_like(rows: usize, inputs: usize, seed: u64) -> TrainData {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let ranges = [
        (0.0, 2.0),
        (-0.5, 0.5),
        (0.0, 6.0),
        (0.0, 100.0),
        (-50.0, 50.0),
        (-std::f64::consts::PI, std::f64::consts::PI),
    ];
    let mut x = Vec::with_capacity(rows * inputs);
    let mut y = Vec::with_capacity(rows);
    for _ in 0..rows {
        let start = x.len();
        for k in 0..inputs {
            let (lo, hi) = ranges.get(k).copied().unwrap_or((0.0, 1.0));
            x.push(rng.random_range(lo..hi));
        }
        let v = &x[start..];
        let g = |k: usize| v.get(k).copied().unwrap_or(0.0);
        // Toward the source (20, 0) when odour is sensed, upwind otherwise.
        let to_source = (-g(4)).atan2(20.0 - g(3));
        let upwind = (-g(1)).atan2(-g(0).max(1e-3));
        let blend = (g(2) / 6.0).clamp(0.0, 1.0);
        let target = blend * to_source + (1.0 - blend) * upwind;
        y.push((target - g(5)).sin() + 0.05 * (v.iter().sum::<f64>() * 0.1).cos());
    }
    let names = ["ux", "uy", "rho", "x", "y", "psi"];
    // Every value is finite and x has `inputs` columns: valid by construction.
    TrainData {
        input_names: (0..inputs)
            .map(|k| {
                names
                    .get(k)
                    .map_or_else(|| format!("x{}", k + 1), |n| n.to_string())
            })
            .collect(),
        output_name: "psi_c".into(),
        x,
        y,
    }
}
