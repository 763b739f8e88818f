//! Grid-partition initial parameters, MATLAB's genfis1 / `genparam` per family: m MFs on
//! [min, max] centred at linspace(min, max, m), with h = (max - min) / (2 (m - 1)) the
//! half spacing. genparam has no rule for the open-ended sigmf, smf and zmf (MATLAB's
//! genfis1 refuses them); ours is listed below and in docs/anfis.md.

use super::{Mf, MfKind};

/// The m MFs of one input with data range [lo, hi] (lo < hi, m >= 1). With m = 1 the
/// single MF is centred at the midpoint and h = (hi - lo) / 2 (our choice; its firing
/// strength normalises to 1 anyway).
pub(crate) fn grid_mfs(kind: MfKind, lo: f64, hi: f64, m: usize) -> Vec<Mf> {
    let span = hi - lo;
    let gap = if m > 1 { span / (m - 1) as f64 } else { span };
    // gaussmf and gbellmf keep the exact arithmetic of the first release: bit-identical
    // grids, so every result of the grid path (tests/anfis_sinc.rs, the shipped models)
    // stays as it was.
    let sigma = gap / (2.0 * (2.0 * std::f64::consts::LN_2).sqrt());
    let h = gap / 2.0;
    // genparam's sigmoid slope for dsigmf and psigmf: 10 m / (max - min).
    let slope = 10.0 * m as f64 / span;
    (0..m)
        .map(|a| {
            let c = if m > 1 {
                lo + span * a as f64 / (m - 1) as f64
            } else {
                0.5 * (lo + hi)
            };
            match kind {
                MfKind::Gauss => Mf::Gauss { sigma, c },
                MfKind::GBell => Mf::GBell { a: h, b: 2.0, c },
                MfKind::Tri => Mf::Tri {
                    a: c - 2.0 * h,
                    b: c,
                    c: c + 2.0 * h,
                },
                MfKind::Trap => Mf::Trap {
                    a: c - 1.4 * h,
                    b: c - 0.6 * h,
                    c: c + 0.6 * h,
                    d: c + 1.4 * h,
                },
                MfKind::Pi => Mf::Pi {
                    a: c - 1.4 * h,
                    b: c - 0.6 * h,
                    c: c + 0.6 * h,
                    d: c + 1.4 * h,
                },
                MfKind::Gauss2 => {
                    let s = 0.4 * h / (2.0 * std::f64::consts::LN_2).sqrt();
                    Mf::Gauss2 {
                        sigma1: s,
                        c1: c - 0.6 * h,
                        sigma2: s,
                        c2: c + 0.6 * h,
                    }
                }
                MfKind::DSig => Mf::DSig {
                    a1: slope,
                    c1: c - h,
                    a2: slope,
                    c2: c + h,
                },
                MfKind::PSig => Mf::PSig {
                    a1: slope,
                    c1: c - h,
                    a2: -slope,
                    c2: c + h,
                },
                // Ours: grade 0.5 at the centre, the spline's reach h on either side, and
                // sigmf's slope at the centre equal to smf's (a / 4 = 1 / h).
                MfKind::Sig => Mf::Sig { a: 4.0 / h, c },
                MfKind::S => Mf::S { a: c - h, b: c + h },
                MfKind::Z => Mf::Z { a: c - h, b: c + h },
            }
        })
        .collect()
}
