//! The ANFIS navigator (the paper's section II.D): zigzag until the first detection, then the
//! heading command a trained model gives for its input row, wrapped into [-pi, pi]. Phase
//! `anfis`. The row is the one the model's file names ([`InputRow::for_model`]: the paper's six
//! inputs u_x, u_y, rho, x, y, psi with psi in [0, 2 pi), or any of the inputs of
//! `nav::inputs`), built every step by a [`RowBuilder`] so that the inputs that remember see
//! the whole search.

use std::sync::Arc;

use super::features::RowBuilder;
use super::inputs::InputRow;
use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, NavContext, NavError, Navigator, Phase};
use crate::anfis::Model;
use crate::base::Checked;
use crate::sim::Readings;
use crate::sim::angle::wrap;

/// Drives the robot by a trained ANFIS model.
pub struct AnfisNav {
    model: Arc<Model>,
    rows: RowBuilder,
    zigzag: Zigzag,
    detected_once: bool,
}

impl AnfisNav {
    /// Refuses a model whose inputs the navigator cannot build (an error names the input).
    pub fn new(
        model: Arc<Model>,
        zigzag: Checked<ZigzagParams>,
        ctx: NavContext,
    ) -> Result<Self, NavError> {
        let rows = RowBuilder::for_model(&model)?;
        Ok(Self {
            model,
            rows,
            zigzag: Zigzag::new(zigzag, ctx),
            detected_once: false,
        })
    }

    /// The model driving.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The inputs the model is given.
    pub fn inputs(&self) -> InputRow {
        self.rows.inputs()
    }

    /// The row the model was given at the latest step (the latest readings' row before the
    /// first detection, when the model is not yet asked).
    pub fn row(&self) -> &[f64] {
        self.rows.row()
    }
}

impl Navigator for AnfisNav {
    fn name(&self) -> &str {
        "anfis"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        // Every step, so that the inputs that remember see the whole search.
        let row = self.rows.observe(r);
        self.detected_once |= r.detected;
        if !self.detected_once {
            return self.zigzag.decide(r);
        }
        // A model that cannot evaluate this row (it never can: the row is the model's) goes
        // straight.
        let psi_c = self.model.eval(row).map(wrap).unwrap_or(0.0);
        Decision {
            psi_c: if psi_c.is_finite() { psi_c } else { 0.0 },
            phase: Phase::Anfis,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anfis::MfKind;
    use crate::base::Validate;

    fn model(names: &[&str]) -> Model {
        let n = names.len();
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        let all = [
            [-2.0, 2.0],
            [-2.0, 2.0],
            [0.0, 10.0],
            [0.0, 100.0],
            [-50.0, 50.0],
            [-3.2, 3.2],
        ];
        let ranges: Vec<[f64; 2]> = (0..n).map(|k| all[k % 6]).collect();
        Model::grid(
            &names,
            &ranges,
            &vec![2; n],
            MfKind::Gauss,
            "psi_c",
            [-3.0, 3.0],
        )
        .expect("grid")
    }

    fn ctx() -> NavContext {
        NavContext::default()
    }

    fn zz() -> Checked<ZigzagParams> {
        ZigzagParams::default().check().unwrap()
    }

    const INPUTS: [&str; 6] = ["u_x", "u_y", "rho", "x", "y", "psi"];

    #[test]
    fn refuses_models_with_the_wrong_inputs() {
        let e = AnfisNav::new(Arc::new(model(&["u_x", "b"])), zz(), ctx())
            .err()
            .expect("refused");
        let e = e.to_string();
        assert!(e.contains("`b`") && e.contains("wind_rel"), "{e}");
        // Any order and subset of the known inputs is a row.
        let nav = AnfisNav::new(
            Arc::new(model(&["u_y", "u_x", "rho", "t_last"])),
            zz(),
            ctx(),
        )
        .expect("known inputs");
        assert_eq!(nav.inputs().names(), ["u_y", "u_x", "rho", "t_last"]);
        assert!(AnfisNav::new(Arc::new(model(&INPUTS)), zz(), ctx()).is_ok());
        assert!(
            AnfisNav::new(
                Arc::new(model(&["x1", "x2", "x3", "x4", "x5", "x6"])),
                zz(),
                ctx()
            )
            .is_ok()
        );
    }

    #[test]
    fn zigzag_then_the_models_wrapped_command() {
        let mut m = model(&INPUTS);
        // Constant output 4.0 rad in every rule: the command must wrap to 4 - 2 pi.
        let c: Vec<f64> = (0..m.n_rules())
            .flat_map(|_| [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.0])
            .collect();
        m.set_consequents(c).expect("consequents");
        let mut nav = AnfisNav::new(Arc::new(m), zz(), ctx()).expect("valid");
        let mut r = Readings::at(0.0, 60.0, -40.0, 0.0, 1.0, 0.0);
        assert_eq!(nav.decide(&r).phase, Phase::Zigzag);
        r.detected = true;
        let d = nav.decide(&r);
        assert_eq!(d.phase, Phase::Anfis);
        assert!(
            (d.psi_c - (4.0 - std::f64::consts::TAU)).abs() < 1e-9,
            "{}",
            d.psi_c
        );
        r.detected = false;
        assert_eq!(
            nav.decide(&r).phase,
            Phase::Anfis,
            "stays with the model after the first detection"
        );
    }
}
