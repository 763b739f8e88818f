//! The wind's sub-step rule: how many explicit sub-steps one control step needs to stay
//! stable. The wind field steps by it and [`super::WorldConfig::cost`] counts with it.

use super::config::{Area, NoiseConfig, WindConfig};

/// Sub-steps per second the explicit scheme needs to stay stable on this grid: diffusion needs
/// dt <= 1 / (Kx/dx^2 + Ky/dy^2), advection dt <= min(dx, dy) / |u| and, against the centred
/// advection term, dt <= 2 (K/2) / |u|^2. |u| is bounded generously by the mean plus five
/// corner standard deviations; a safety factor of 0.8 on top.
pub(crate) fn substeps_per_s(area: &Area, cfg: &WindConfig, noise: &NoiseConfig) -> f64 {
    let (ix, iy) = cfg.nodes;
    let dx = area.width() / (ix.max(2) - 1) as f64;
    let dy = area.height() / (iy.max(2) - 1) as f64;
    let diff_rate = cfg.k_x / (dx * dx) + cfg.k_y / (dy * dy);
    // Without noise the field stays uniform at U0 and no scheme is unstable; with it, the
    // centred advection term needs diffusion (infinitely many sub-steps without any: the
    // configuration check refuses K = 0 with noise on).
    let noisy = noise.is_on();
    let speed = speed_bound(cfg, noise);
    let adv_rate = speed / dx.min(dy);
    let centred_rate = if noisy {
        speed * speed / cfg.k_x.min(cfg.k_y)
    } else {
        0.0
    };
    // The corners' noise filters are integrated with the same sub-steps. Explicit Euler on
    // x'' + 2 z w x' + w^2 x is stable for h < 2 z / w when underdamped (h < 2 / |fastest
    // eigenvalue| when overdamped), but near that limit it loses most of its damping and the
    // noise's variance grows several-fold; a quarter of the limit keeps it within about 25%.
    let (z, w) = (noise.damping, noise.bandwidth);
    let filter_rate = 4.0
        * match noisy {
            false => 0.0,
            true if z < 1.0 => w / (2.0 * z),
            true => (z * w + w * (z * z - 1.0).sqrt()) / 2.0,
        };
    diff_rate.max(adv_rate).max(centred_rate).max(filter_rate) / 0.8
}

/// The wind speed (m/s) the sub-steps are sized for: |U0| plus five corner standard
/// deviations, a generous bound on what the corners reach.
pub(super) fn speed_bound(cfg: &WindConfig, noise: &NoiseConfig) -> f64 {
    (cfg.u0.x.hypot(cfg.u0.y) + 5.0 * noise.corner_std()).max(1e-9)
}

/// Sub-steps of one control step of `dt` (s) at `per_s` sub-steps per second: at least one.
pub(crate) fn substeps(dt: f64, per_s: f64) -> f64 {
    (dt * per_s).ceil().max(1.0)
}
