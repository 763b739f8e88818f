//! The MF families: MATLAB's names (and the short aliases `gauss`, `gbell`), parameter
//! counts, and the order the command line and the dashboard list them in.

use serde::{Deserialize, Serialize};

/// Which family of membership function an input uses (MATLAB's `anfis` trains all of them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MfKind {
    /// `gaussmf [sigma c]`: exp(-(x - c)^2 / (2 sigma^2)).
    Gauss,
    /// `gbellmf [a b c]`: 1 / (1 + |(x - c) / a|^(2 b)).
    GBell,
    /// `trimf [a b c]`: max(min((x - a) / (b - a), (c - x) / (c - b)), 0).
    Tri,
    /// `trapmf [a b c d]`: max(min((x - a) / (b - a), 1, (d - x) / (d - c)), 0).
    Trap,
    /// `gauss2mf [sigma1 c1 sigma2 c2]`: left Gaussian below c1, right one above c2, 1 between.
    Gauss2,
    /// `pimf [a b c d]`: smf [a b] times zmf [c d].
    Pi,
    /// `dsigmf [a1 c1 a2 c2]`: |sigmf [a1 c1] - sigmf [a2 c2]|.
    DSig,
    /// `psigmf [a1 c1 a2 c2]`: sigmf [a1 c1] times sigmf [a2 c2].
    PSig,
    /// `sigmf [a c]`: 1 / (1 + exp(-a (x - c))).
    Sig,
    /// `smf [a b]`: the S-shaped spline from 0 at a to 1 at b.
    S,
    /// `zmf [a b]`: the Z-shaped spline from 1 at a to 0 at b.
    Z,
}

/// The most parameters any family has (trapmf, gauss2mf, pimf, dsigmf, psigmf: 4).
pub const MAX_PARAMS: usize = 4;

impl MfKind {
    /// Every family, in the order the command line and the dashboard list them (the two
    /// original families first).
    pub const ALL: [MfKind; 11] = [
        MfKind::Gauss,
        MfKind::GBell,
        MfKind::Tri,
        MfKind::Trap,
        MfKind::Gauss2,
        MfKind::Pi,
        MfKind::DSig,
        MfKind::PSig,
        MfKind::Sig,
        MfKind::S,
        MfKind::Z,
    ];

    /// The short name on the command line and in the dashboard: `gauss`, `gbell`, and
    /// MATLAB's name for the others (`trimf`, ...).
    pub fn name(self) -> &'static str {
        match self {
            MfKind::Gauss => "gauss",
            MfKind::GBell => "gbell",
            other => other.matlab_name(),
        }
    }

    /// MATLAB's name of the family.
    pub fn matlab_name(self) -> &'static str {
        match self {
            MfKind::Gauss => "gaussmf",
            MfKind::GBell => "gbellmf",
            MfKind::Tri => "trimf",
            MfKind::Trap => "trapmf",
            MfKind::Gauss2 => "gauss2mf",
            MfKind::Pi => "pimf",
            MfKind::DSig => "dsigmf",
            MfKind::PSig => "psigmf",
            MfKind::Sig => "sigmf",
            MfKind::S => "smf",
            MfKind::Z => "zmf",
        }
    }

    /// Parse a MATLAB name (`gaussmf`, `trimf`, ...).
    pub fn from_matlab_name(name: &str) -> Option<MfKind> {
        MfKind::ALL.into_iter().find(|k| k.matlab_name() == name)
    }

    /// Parse a MATLAB name or a short alias (`gauss`, `gbell`), as `train --mf` takes them.
    pub fn from_name(name: &str) -> Option<MfKind> {
        MfKind::ALL
            .into_iter()
            .find(|k| k.name() == name || k.matlab_name() == name)
    }

    /// Every accepted name, for error messages: `gaussmf (gauss), gbellmf (gbell), trimf, ...`.
    pub fn names_list() -> String {
        let names: Vec<String> = MfKind::ALL
            .iter()
            .map(|k| match (k.name(), k.matlab_name()) {
                (a, b) if a == b => a.to_string(),
                (a, b) => format!("{b} ({a})"),
            })
            .collect();
        names.join(", ")
    }

    /// Number of parameters (MATLAB's).
    pub fn n_params(self) -> usize {
        match self {
            MfKind::Gauss | MfKind::Sig | MfKind::S | MfKind::Z => 2,
            MfKind::GBell | MfKind::Tri => 3,
            MfKind::Trap | MfKind::Gauss2 | MfKind::Pi | MfKind::DSig | MfKind::PSig => 4,
        }
    }
}
