//! The ANFIS navigator (the paper's section II.D): zigzag until the first detection, then the
//! heading command a trained model gives for the six sensor inputs
//! (u_x, u_y, rho, x, y, psi with psi in [0, 2 pi): see [`anfis_heading`]), wrapped into
//! [-pi, pi]. Phase `anfis`.

use std::sync::Arc;

use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, NavContext, Navigator, Phase, command_toward};
use crate::anfis::Model;
use crate::sim::Readings;
use crate::sim::angle::wrap;

/// The heading as the model sees it: psi in [0, 2 pi) (rad, counter-clockwise from +x).
///
/// The compass's [-pi, pi] puts its cut at pi, which is upwind in the paper's tests (wind along
/// +x): the heading the robot holds most of the time after the first detection. A grid of MFs
/// over [-pi, pi] sees headings just either side of upwind at opposite ends of the input's range
/// and cannot learn that they ask for the same small correction; over [0, 2 pi) the cut lies
/// at 0, downwind, where a searching robot rarely points.
pub fn anfis_heading(psi: f64) -> f64 {
    psi.rem_euclid(std::f64::consts::TAU)
}

/// The inputs the model must take, in order.
pub const INPUTS: [&str; 6] = ["u_x", "u_y", "rho", "x", "y", "psi"];

/// Checks that a model takes the six OSL inputs. Models trained on a CSV without a header
/// carry MATLAB-style names (x1 .. x6) and are accepted by position.
pub fn check_model(model: &Model) -> Result<(), String> {
    let names: Vec<&str> = model.inputs.iter().map(|i| i.name.as_str()).collect();
    if names.len() != INPUTS.len() {
        return Err(format!(
            "the model has {} inputs ({}); the ANFIS navigator needs 6: {}",
            names.len(),
            names.join(", "),
            INPUTS.join(", ")
        ));
    }
    let generic = names
        .iter()
        .enumerate()
        .all(|(k, n)| *n == format!("x{}", k + 1));
    if !generic && names != INPUTS {
        return Err(format!(
            "the model's inputs are {}; the ANFIS navigator needs {}, in that order",
            names.join(", "),
            INPUTS.join(", ")
        ));
    }
    Ok(())
}

pub struct AnfisNav {
    model: Arc<Model>,
    zigzag: Zigzag,
    detected_once: bool,
}

impl AnfisNav {
    /// Refuses a model that does not take the six OSL inputs.
    pub fn new(model: Arc<Model>, zigzag: ZigzagParams, ctx: NavContext) -> Result<Self, String> {
        check_model(&model)?;
        Ok(Self {
            model,
            zigzag: Zigzag::new(zigzag, ctx),
            detected_once: false,
        })
    }

    pub fn model(&self) -> &Model {
        &self.model
    }
}

impl Navigator for AnfisNav {
    fn name(&self) -> &'static str {
        "anfis"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        self.detected_once |= r.detected;
        if !self.detected_once {
            let h = self.zigzag.heading(r);
            return Decision {
                psi_c: command_toward(r.psi, h),
                phase: Phase::Zigzag,
            };
        }
        let x = [r.u_x, r.u_y, r.rho, r.x, r.y, anfis_heading(r.psi)];
        // A model that cannot evaluate this row (it never can after check_model) goes straight.
        let psi_c = self.model.eval(&x).map(wrap).unwrap_or(0.0);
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
    use crate::sim::Area;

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
        NavContext {
            area: Area::default(),
            dt: 0.1,
        }
    }

    #[test]
    fn refuses_models_with_the_wrong_inputs() {
        let e = AnfisNav::new(Arc::new(model(&["a", "b"])), ZigzagParams::default(), ctx())
            .err()
            .expect("refused");
        assert!(e.contains("2 inputs") && e.contains("u_x"), "{e}");
        let e = AnfisNav::new(
            Arc::new(model(&["u_y", "u_x", "rho", "x", "y", "psi"])),
            ZigzagParams::default(),
            ctx(),
        )
        .err()
        .expect("refused");
        assert!(e.contains("in that order"), "{e}");
        assert!(AnfisNav::new(Arc::new(model(&INPUTS)), ZigzagParams::default(), ctx()).is_ok());
        assert!(
            AnfisNav::new(
                Arc::new(model(&["x1", "x2", "x3", "x4", "x5", "x6"])),
                ZigzagParams::default(),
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
        let mut nav = AnfisNav::new(Arc::new(m), ZigzagParams::default(), ctx()).expect("valid");
        let mut r = Readings {
            x: 60.0,
            y: -40.0,
            u: 1.0,
            u_x: 1.0,
            ..Readings::default()
        };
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
