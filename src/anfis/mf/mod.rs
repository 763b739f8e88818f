//! Membership functions, every family MATLAB's `anfis` trains: values and derivatives with
//! respect to their parameters, in MATLAB's parameter order (`kind.rs` the names and
//! counts, `shapes.rs` the piecewise and sigmoidal formulas, `constrain.rs` what stays
//! true while learning, `init.rs` the grid's initial parameters).

mod constrain;
mod init;
mod kind;
mod shapes;
#[cfg(test)]
mod tests;

pub use constrain::MIN_WIDTH;
pub(crate) use init::grid_mfs;
pub use kind::{MAX_PARAMS, MfKind};

/// One membership function with its parameters (input units, except the dimensionless
/// `b` of gbellmf and the slopes `a` of the sigmoids, in 1 / input units).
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
    /// trimf [a b c], a <= b <= c: feet a and c, peak b.
    Tri {
        /// Left foot (input units).
        a: f64,
        /// Peak (input units).
        b: f64,
        /// Right foot (input units).
        c: f64,
    },
    /// trapmf [a b c d], a <= b <= c <= d: feet a and d, shoulders b and c.
    Trap {
        /// Left foot (input units).
        a: f64,
        /// Left shoulder (input units).
        b: f64,
        /// Right shoulder (input units).
        c: f64,
        /// Right foot (input units).
        d: f64,
    },
    /// gauss2mf [sigma1 c1 sigma2 c2]: widths > 0.
    Gauss2 {
        /// Width of the left Gaussian (input units, > 0).
        sigma1: f64,
        /// Centre of the left Gaussian (input units).
        c1: f64,
        /// Width of the right Gaussian (input units, > 0).
        sigma2: f64,
        /// Centre of the right Gaussian (input units).
        c2: f64,
    },
    /// pimf [a b c d], a <= b <= c <= d: feet a and d, shoulders b and c.
    Pi {
        /// Left foot (input units).
        a: f64,
        /// Left shoulder (input units).
        b: f64,
        /// Right shoulder (input units).
        c: f64,
        /// Right foot (input units).
        d: f64,
    },
    /// dsigmf [a1 c1 a2 c2]: |sigmf [a1 c1] - sigmf [a2 c2]|.
    DSig {
        /// Slope of the first sigmoid (1 / input units).
        a1: f64,
        /// Crossover of the first sigmoid (input units).
        c1: f64,
        /// Slope of the second sigmoid (1 / input units).
        a2: f64,
        /// Crossover of the second sigmoid (input units).
        c2: f64,
    },
    /// psigmf [a1 c1 a2 c2]: sigmf [a1 c1] times sigmf [a2 c2].
    PSig {
        /// Slope of the first sigmoid (1 / input units).
        a1: f64,
        /// Crossover of the first sigmoid (input units).
        c1: f64,
        /// Slope of the second sigmoid (1 / input units).
        a2: f64,
        /// Crossover of the second sigmoid (input units).
        c2: f64,
    },
    /// sigmf [a c]: 1 / (1 + exp(-a (x - c))).
    Sig {
        /// Slope (1 / input units).
        a: f64,
        /// Crossover at grade 0.5 (input units).
        c: f64,
    },
    /// smf [a b], a <= b: 0 up to a, 1 from b on.
    S {
        /// Foot (input units).
        a: f64,
        /// Shoulder (input units).
        b: f64,
    },
    /// zmf [a b], a <= b: 1 up to a, 0 from b on.
    Z {
        /// Shoulder (input units).
        a: f64,
        /// Foot (input units).
        b: f64,
    },
}

impl Mf {
    /// The family.
    pub fn kind(&self) -> MfKind {
        match self {
            Mf::Gauss { .. } => MfKind::Gauss,
            Mf::GBell { .. } => MfKind::GBell,
            Mf::Tri { .. } => MfKind::Tri,
            Mf::Trap { .. } => MfKind::Trap,
            Mf::Gauss2 { .. } => MfKind::Gauss2,
            Mf::Pi { .. } => MfKind::Pi,
            Mf::DSig { .. } => MfKind::DSig,
            Mf::PSig { .. } => MfKind::PSig,
            Mf::Sig { .. } => MfKind::Sig,
            Mf::S { .. } => MfKind::S,
            Mf::Z { .. } => MfKind::Z,
        }
    }

    /// Build from MATLAB-ordered parameters; `None` if the count is wrong.
    pub fn from_params(kind: MfKind, p: &[f64]) -> Option<Mf> {
        if p.len() != kind.n_params() {
            return None;
        }
        let mut a = [0.0; MAX_PARAMS];
        a[..p.len()].copy_from_slice(p);
        Some(Mf::from_array(kind, a))
    }

    /// Build from MATLAB-ordered parameters padded to `MAX_PARAMS`.
    pub(crate) fn from_array(kind: MfKind, p: [f64; MAX_PARAMS]) -> Mf {
        let [p0, p1, p2, p3] = p;
        match kind {
            MfKind::Gauss => Mf::Gauss { sigma: p0, c: p1 },
            MfKind::GBell => Mf::GBell {
                a: p0,
                b: p1,
                c: p2,
            },
            MfKind::Tri => Mf::Tri {
                a: p0,
                b: p1,
                c: p2,
            },
            MfKind::Trap => Mf::Trap {
                a: p0,
                b: p1,
                c: p2,
                d: p3,
            },
            MfKind::Gauss2 => Mf::Gauss2 {
                sigma1: p0,
                c1: p1,
                sigma2: p2,
                c2: p3,
            },
            MfKind::Pi => Mf::Pi {
                a: p0,
                b: p1,
                c: p2,
                d: p3,
            },
            MfKind::DSig => Mf::DSig {
                a1: p0,
                c1: p1,
                a2: p2,
                c2: p3,
            },
            MfKind::PSig => Mf::PSig {
                a1: p0,
                c1: p1,
                a2: p2,
                c2: p3,
            },
            MfKind::Sig => Mf::Sig { a: p0, c: p1 },
            MfKind::S => Mf::S { a: p0, b: p1 },
            MfKind::Z => Mf::Z { a: p0, b: p1 },
        }
    }

    /// Parameters in MATLAB order, padded with zeros to `MAX_PARAMS` (no allocation).
    #[inline]
    pub(crate) fn array(&self) -> [f64; MAX_PARAMS] {
        match *self {
            Mf::Gauss { sigma, c } => [sigma, c, 0.0, 0.0],
            Mf::GBell { a, b, c } | Mf::Tri { a, b, c } => [a, b, c, 0.0],
            Mf::Trap { a, b, c, d } | Mf::Pi { a, b, c, d } => [a, b, c, d],
            Mf::Gauss2 {
                sigma1,
                c1,
                sigma2,
                c2,
            } => [sigma1, c1, sigma2, c2],
            Mf::DSig { a1, c1, a2, c2 } | Mf::PSig { a1, c1, a2, c2 } => [a1, c1, a2, c2],
            Mf::Sig { a, c } => [a, c, 0.0, 0.0],
            Mf::S { a, b } | Mf::Z { a, b } => [a, b, 0.0, 0.0],
        }
    }

    /// Parameters in MATLAB order.
    pub fn params(&self) -> Vec<f64> {
        self.array()[..self.kind().n_params()].to_vec()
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
            _ => self.eval_grad(x, &mut [0.0; MAX_PARAMS]),
        }
    }

    /// Grade at `x` and its derivatives with respect to the parameters (MATLAB order),
    /// written into `d[..n_params]` (the rest zeroed).
    #[inline]
    pub fn eval_grad(&self, x: f64, d: &mut [f64; MAX_PARAMS]) -> f64 {
        *d = [0.0; MAX_PARAMS];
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
                    return 0.0;
                }
                let mu = 1.0 / (1.0 + u);
                let m2u = mu * mu * u;
                d[0] = 2.0 * b * m2u / a;
                d[1] = if t > 0.0 { -m2u * t.ln() } else { 0.0 };
                d[2] = if dx != 0.0 { 2.0 * b * m2u / dx } else { 0.0 };
                mu
            }
            Mf::Tri { a, b, c } => shapes::tri(x, [a, b, c], d),
            Mf::Trap { a, b, c, d: e } => shapes::trap(x, [a, b, c, e], d),
            Mf::Gauss2 {
                sigma1,
                c1,
                sigma2,
                c2,
            } => shapes::gauss2(x, [sigma1, c1, sigma2, c2], d),
            Mf::Pi { a, b, c, d: e } => shapes::pi(x, [a, b, c, e], d),
            Mf::DSig { a1, c1, a2, c2 } => shapes::dsig(x, [a1, c1, a2, c2], d),
            Mf::PSig { a1, c1, a2, c2 } => shapes::psig(x, [a1, c1, a2, c2], d),
            Mf::Sig { a, c } => shapes::sigmf(x, [a, c], d),
            Mf::S { a, b } => shapes::smf(x, [a, b], d),
            Mf::Z { a, b } => shapes::zmf(x, [a, b], d),
        }
    }
}
