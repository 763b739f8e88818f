//! Membership functions (gaussmf, gbellmf): values and derivatives with respect to
//! their parameters, in MATLAB's parameter order (gaussmf [sigma c], gbellmf [a b c]).

use serde::{Deserialize, Serialize};

/// Which family of membership function an input uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MfKind {
    /// `gaussmf`: exp(-(x - c)^2 / (2 sigma^2)).
    Gauss,
    /// `gbellmf`: 1 / (1 + |(x - c) / a|^(2 b)).
    GBell,
}

impl MfKind {
    /// Every family, in the order the command line and the dashboard list them.
    pub const ALL: [MfKind; 2] = [MfKind::Gauss, MfKind::GBell];

    /// The short name on the command line and in the dashboard: `gauss` or `gbell`.
    pub fn name(self) -> &'static str {
        match self {
            MfKind::Gauss => "gauss",
            MfKind::GBell => "gbell",
        }
    }

    /// MATLAB's name of the family.
    pub fn matlab_name(self) -> &'static str {
        match self {
            MfKind::Gauss => "gaussmf",
            MfKind::GBell => "gbellmf",
        }
    }

    /// Parse a MATLAB name (`gaussmf`, `gbellmf`).
    pub fn from_matlab_name(name: &str) -> Option<MfKind> {
        match name {
            "gaussmf" => Some(MfKind::Gauss),
            "gbellmf" => Some(MfKind::GBell),
            _ => None,
        }
    }

    /// Number of parameters (gaussmf 2, gbellmf 3).
    pub fn n_params(self) -> usize {
        match self {
            MfKind::Gauss => 2,
            MfKind::GBell => 3,
        }
    }
}

/// One membership function with its parameters (units of the input it belongs to;
/// `b` of gbellmf is dimensionless).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mf {
    /// gaussmf [sigma c]: width sigma > 0, centre c.
    Gauss {
        /// Standard deviation (input units, > 0).
        sigma: f64,
        /// Centre (input units).
        c: f64,
    },
    /// gbellmf [a b c]: half width a > 0, slope b, centre c.
    GBell {
        /// Half width at grade 0.5 (input units, > 0).
        a: f64,
        /// Slope exponent (dimensionless).
        b: f64,
        /// Centre (input units).
        c: f64,
    },
}

/// Smallest width the gradient step may leave: keeps widths positive (MATLAB is silent;
/// a width of exactly 0 would make the MF a spike and its derivative infinite).
pub const MIN_WIDTH: f64 = 1e-9;

impl Mf {
    /// The family.
    pub fn kind(&self) -> MfKind {
        match self {
            Mf::Gauss { .. } => MfKind::Gauss,
            Mf::GBell { .. } => MfKind::GBell,
        }
    }

    /// Build from MATLAB-ordered parameters; `None` if the count is wrong.
    pub fn from_params(kind: MfKind, p: &[f64]) -> Option<Mf> {
        match (kind, p) {
            (MfKind::Gauss, [sigma, c]) => Some(Mf::Gauss {
                sigma: *sigma,
                c: *c,
            }),
            (MfKind::GBell, [a, b, c]) => Some(Mf::GBell {
                a: *a,
                b: *b,
                c: *c,
            }),
            _ => None,
        }
    }

    /// Parameters in MATLAB order.
    pub fn params(&self) -> Vec<f64> {
        match *self {
            Mf::Gauss { sigma, c } => vec![sigma, c],
            Mf::GBell { a, b, c } => vec![a, b, c],
        }
    }

    /// Width parameter (sigma or a), which must stay positive.
    pub fn width(&self) -> f64 {
        match *self {
            Mf::Gauss { sigma, .. } => sigma,
            Mf::GBell { a, .. } => a,
        }
    }

    /// Membership grade at `x`, in [0, 1].
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        match *self {
            Mf::Gauss { sigma, c } => {
                let d = x - c;
                (-(d * d) / (2.0 * sigma * sigma)).exp()
            }
            Mf::GBell { a, b, c } => {
                let t = ((x - c) / a).powi(2);
                1.0 / (1.0 + t.powf(b))
            }
        }
    }

    /// Grade at `x` and its derivatives with respect to the parameters (MATLAB order),
    /// written into `d[..n_params]`.
    #[inline]
    pub fn eval_grad(&self, x: f64, d: &mut [f64; 3]) -> f64 {
        match *self {
            Mf::Gauss { sigma, c } => {
                let dx = x - c;
                let s2 = sigma * sigma;
                let mu = (-(dx * dx) / (2.0 * s2)).exp();
                d[0] = mu * dx * dx / (s2 * sigma);
                d[1] = mu * dx / s2;
                mu
            }
            Mf::GBell { a, b, c } => {
                let dx = x - c;
                let t = (dx / a).powi(2);
                let u = t.powf(b);
                if !u.is_finite() {
                    // b < 0 at the centre (or overflow): grade 0 and flat.
                    d[..3].fill(0.0);
                    return 0.0;
                }
                let mu = 1.0 / (1.0 + u);
                let m2u = mu * mu * u;
                d[0] = 2.0 * b * m2u / a;
                d[1] = if t > 0.0 { -m2u * t.ln() } else { 0.0 };
                d[2] = if dx != 0.0 { 2.0 * b * m2u / dx } else { 0.0 };
                mu
            }
        }
    }

    /// Subtract `delta` (MATLAB order) from the parameters, keeping the width >= MIN_WIDTH.
    pub(crate) fn step(&mut self, delta: &[f64]) {
        match self {
            Mf::Gauss { sigma, c } => {
                *sigma = (*sigma - delta[0]).max(MIN_WIDTH);
                *c -= delta[1];
            }
            Mf::GBell { a, b, c } => {
                *a = (*a - delta[0]).max(MIN_WIDTH);
                *b -= delta[1];
                *c -= delta[2];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fd_check(mf: Mf, x: f64) {
        let mut d = [0.0; 3];
        mf.eval_grad(x, &mut d);
        let p = mf.params();
        for k in 0..p.len() {
            let h = 1e-6 * p[k].abs().max(1.0);
            let mut hi = p.clone();
            hi[k] += h;
            let mut lo = p.clone();
            lo[k] -= h;
            let fd = (Mf::from_params(mf.kind(), &hi).unwrap().eval(x)
                - Mf::from_params(mf.kind(), &lo).unwrap().eval(x))
                / (2.0 * h);
            approx::assert_abs_diff_eq!(d[k], fd, epsilon = 1e-7);
        }
    }

    #[test]
    fn gauss_values_and_derivatives() {
        let mf = Mf::Gauss { sigma: 2.0, c: 1.0 };
        approx::assert_abs_diff_eq!(mf.eval(1.0), 1.0);
        approx::assert_abs_diff_eq!(mf.eval(3.0), (-0.5f64).exp(), epsilon = 1e-15);
        for x in [-3.0, 0.0, 1.0, 2.5, 7.0] {
            fd_check(mf, x);
        }
    }

    #[test]
    fn gbell_values_and_derivatives() {
        let mf = Mf::GBell {
            a: 2.0,
            b: 3.0,
            c: 1.0,
        };
        approx::assert_abs_diff_eq!(mf.eval(1.0), 1.0);
        approx::assert_abs_diff_eq!(mf.eval(3.0), 0.5, epsilon = 1e-15);
        for x in [-3.0, 0.0, 1.5, 2.5, 7.0] {
            fd_check(mf, x);
        }
    }
}
