//! What every MF's parameters must satisfy (finite values, positive widths, ordered
//! breakpoints), checked on load and kept by each learning step.

use super::Mf;

/// Smallest width the gradient step may leave: keeps widths positive (MATLAB is silent;
/// a width of exactly 0 would make the MF a spike and its derivative infinite).
pub const MIN_WIDTH: f64 = 1e-9;

/// Which constraint a family's parameters carry.
enum Rule {
    /// These parameter indices are widths, > 0.
    Widths(&'static [usize]),
    /// The first n parameters are breakpoints, non-decreasing.
    Ordered(usize),
    /// Any finite values (the sigmoids' slopes may have either sign).
    Free,
}

impl Mf {
    fn rule(&self) -> Rule {
        match self {
            Mf::Gauss { .. } | Mf::GBell { .. } => Rule::Widths(&[0]),
            Mf::Gauss2 { .. } => Rule::Widths(&[0, 2]),
            Mf::Tri { .. } => Rule::Ordered(3),
            Mf::Trap { .. } | Mf::Pi { .. } => Rule::Ordered(4),
            Mf::S { .. } | Mf::Z { .. } => Rule::Ordered(2),
            Mf::DSig { .. } | Mf::PSig { .. } | Mf::Sig { .. } => Rule::Free,
        }
    }

    /// The first broken constraint: the parameter index at fault and what is wrong
    /// (`None` if the parameters are valid).
    pub fn check(&self) -> Option<(usize, String)> {
        let p = self.params();
        if let Some(k) = p.iter().position(|v| !v.is_finite()) {
            return Some((k, format!("{} is not finite", p[k])));
        }
        match self.rule() {
            Rule::Widths(ks) => ks
                .iter()
                .find(|&&k| p[k] <= 0.0)
                .map(|&k| (k, format!("width {} must be positive", p[k]))),
            Rule::Ordered(n) => (1..n).find(|&k| p[k] < p[k - 1]).map(|k| {
                (
                    k,
                    format!(
                        "breakpoints {:?} of {} must be in non-decreasing order",
                        &p[..n],
                        self.kind().matlab_name()
                    ),
                )
            }),
            Rule::Free => None,
        }
    }

    /// Subtract `delta` (MATLAB order) from the parameters, then restore the constraints:
    /// widths at least [`MIN_WIDTH`], breakpoints sorted (a step that carried one past its
    /// neighbour swaps their roles, so the shape stays one MATLAB accepts).
    pub(crate) fn step(&mut self, delta: &[f64]) {
        let mut p = self.array();
        let n = self.kind().n_params();
        for (v, dv) in p.iter_mut().zip(delta).take(n) {
            *v -= dv;
        }
        match self.rule() {
            Rule::Widths(ks) => ks.iter().for_each(|&k| p[k] = p[k].max(MIN_WIDTH)),
            Rule::Ordered(n) => p[..n].sort_by(f64::total_cmp),
            Rule::Free => {}
        }
        *self = Mf::from_array(self.kind(), p);
    }
}
