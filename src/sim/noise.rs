//! Coloured noise for the wind boundary: a bank of independent second-order shaping filters
//! driven by white noise, integrated by Euler-Maruyama (Farrell 2002; pompy's
//! `ColouredNoiseGenerator`).

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use super::config::NoiseConfig;

/// `channels` filters with state (x, x'), each x'' + 2 z w x' + w^2 x = G w^2 n, where n is
/// white noise of variance zeta. The output of a channel is x (m/s).
#[derive(Debug, Clone)]
pub struct ColouredNoise {
    pos: Vec<f64>,
    vel: Vec<f64>,
    w2: f64,
    two_zw: f64,
    /// G w^2 sqrt(zeta): the input gain with the white noise's variance folded in.
    input_gain: f64,
}

impl ColouredNoise {
    /// All channels start at rest (zero output).
    pub fn new(cfg: &NoiseConfig, channels: usize) -> Self {
        let w = cfg.bandwidth;
        Self {
            pos: vec![0.0; channels],
            vel: vec![0.0; channels],
            w2: w * w,
            two_zw: 2.0 * cfg.damping * w,
            input_gain: cfg.gain * w * w * cfg.zeta.max(0.0).sqrt(),
        }
    }

    /// True when no channel can ever move (zeta or gain zero).
    pub fn is_off(&self) -> bool {
        self.input_gain == 0.0
    }

    pub fn output(&self) -> &[f64] {
        &self.pos
    }

    /// One Euler-Maruyama step of length `dt` (s): x += dt A x + B n sqrt(dt).
    pub fn update<R: Rng + ?Sized>(&mut self, dt: f64, rng: &mut R) {
        if self.is_off() {
            return;
        }
        let kick = self.input_gain * dt.sqrt();
        for (p, v) in self.pos.iter_mut().zip(self.vel.iter_mut()) {
            let n: f64 = StandardNormal.sample(rng);
            let (p0, v0) = (*p, *v);
            *p = p0 + dt * v0;
            *v = v0 + dt * (-self.w2 * p0 - self.two_zw * v0) + kick * n;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    #[test]
    fn stationary_std_matches_closed_form() {
        let cfg = NoiseConfig {
            zeta: 1.0,
            gain: 0.3,
            damping: 0.071,
            bandwidth: 0.71,
        };
        let mut noise = ColouredNoise::new(&cfg, 64);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let dt = 0.01;
        for _ in 0..20_000 {
            noise.update(dt, &mut rng);
        }
        let (mut sum, mut sum2, mut n) = (0.0, 0.0, 0.0);
        for step in 0..200_000 {
            noise.update(dt, &mut rng);
            if step % 50 == 0 {
                for &x in noise.output() {
                    sum += x;
                    sum2 += x * x;
                    n += 1.0;
                }
            }
        }
        let mean = sum / n;
        let std = (sum2 / n - mean * mean).sqrt();
        let expected = cfg.corner_std();
        assert!(
            (std - expected).abs() / expected < 0.08,
            "std {std} vs closed form {expected}"
        );
    }

    #[test]
    fn zero_zeta_is_silent() {
        let cfg = NoiseConfig {
            zeta: 0.0,
            ..NoiseConfig::default()
        };
        let mut noise = ColouredNoise::new(&cfg, 8);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        noise.update(0.1, &mut rng);
        assert!(noise.output().iter().all(|&x| x == 0.0));
    }
}
