//! The model's input row: which readings an ANFIS model takes, in which order, and the heading
//! convention it learns in. Defined once here; the ANFIS navigator, the training-data generator
//! and the dashboard's membership-function view all build their rows with [`InputRow`].
//!
//! The paper's six inputs (section II.C), in order, with the ranges they take:
//! - `u_x`, `u_y`: the wind at the robot (m/s), inertial frame; about +/- (|U0| + 3 sigma).
//! - `rho`: the concentration reading, in [0, `sensor.max_reading`] (concentration units).
//! - `x`, `y`: the robot's position (m), inside the search area.
//! - `psi`: the heading, in [0, 2 pi) (rad, counter-clockwise from +x): see
//!   [`anfis_heading`].

use crate::anfis::Model;
use crate::sim::Readings;

use super::NavError;

/// One input a model can take from the readings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Input {
    /// Wind component along x (m/s).
    Ux,
    /// Wind component along y (m/s).
    Uy,
    /// Concentration reading (concentration units).
    Rho,
    /// Position along x (m).
    X,
    /// Position along y (m).
    Y,
    /// Heading in [0, 2 pi) (rad).
    Psi,
}

impl Input {
    /// The name in data files and models (`u_x`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Input::Ux => "u_x",
            Input::Uy => "u_y",
            Input::Rho => "rho",
            Input::X => "x",
            Input::Y => "y",
            Input::Psi => "psi",
        }
    }

    /// The input of a name.
    pub fn from_name(name: &str) -> Option<Input> {
        InputRow::PAPER
            .inputs()
            .iter()
            .copied()
            .find(|i| i.name() == name)
    }

    /// Its value in `r`.
    #[inline]
    pub fn value(self, r: &Readings) -> f64 {
        match self {
            Input::Ux => r.wind.x,
            Input::Uy => r.wind.y,
            Input::Rho => r.rho,
            Input::X => r.position.x,
            Input::Y => r.position.y,
            Input::Psi => anfis_heading(r.psi),
        }
    }
}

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

/// An ordered set of inputs: the row a model takes.
///
/// ```
/// use anfis_osl::nav::InputRow;
/// use anfis_osl::sim::Readings;
///
/// // At (60, -40) heading -90 deg (south) in a wind of (1, 0.2) m/s, smelling 0.5:
/// let mut r = Readings::at(10.0, 60.0, -40.0, -std::f64::consts::FRAC_PI_2, 1.0, 0.2);
/// r.rho = 0.5;
/// let row = InputRow::PAPER.row(&r);
/// assert_eq!(InputRow::PAPER.names(), ["u_x", "u_y", "rho", "x", "y", "psi"]);
/// assert_eq!(&row[..5], &[1.0, 0.2, 0.5, 60.0, -40.0]);
/// // The heading goes to the model in [0, 2 pi): south is 3 pi / 2, not -pi / 2.
/// assert!((row[5] - 1.5 * std::f64::consts::PI).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputRow {
    inputs: &'static [Input],
}

/// The name of the model's output: the heading command psi_c (rad, positive clockwise).
pub const OUTPUT: &str = "psi_c";

impl InputRow {
    /// The paper's six inputs: u_x, u_y, rho, x, y, psi.
    pub const PAPER: InputRow = InputRow {
        inputs: &[
            Input::Ux,
            Input::Uy,
            Input::Rho,
            Input::X,
            Input::Y,
            Input::Psi,
        ],
    };

    /// The inputs, in order.
    pub fn inputs(&self) -> &'static [Input] {
        self.inputs
    }

    /// How many inputs.
    pub fn len(&self) -> usize {
        self.inputs.len()
    }

    /// Whether the row is empty (it never is for [`InputRow::PAPER`]).
    pub fn is_empty(&self) -> bool {
        self.inputs.is_empty()
    }

    /// The input names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.inputs.iter().map(|i| i.name()).collect()
    }

    /// The data-file columns: the input names, then the output [`OUTPUT`].
    pub fn columns(&self) -> Vec<&'static str> {
        let mut c = self.names();
        c.push(OUTPUT);
        c
    }

    /// Fills `row` (one value per input) from the readings.
    #[inline]
    pub fn fill(&self, r: &Readings, row: &mut [f64]) {
        for (slot, input) in row.iter_mut().zip(self.inputs) {
            *slot = input.value(r);
        }
    }

    /// The row for these readings.
    pub fn row(&self, r: &Readings) -> Vec<f64> {
        let mut v = vec![0.0; self.len()];
        self.fill(r, &mut v);
        v
    }

    /// Checks that `model` takes these inputs, in this order. Models trained on a CSV file
    /// without a header carry MATLAB-style names (x1 .. xn) and are accepted by position.
    pub fn check_model(&self, model: &Model) -> Result<(), NavError> {
        let found: Vec<String> = model.inputs.iter().map(|i| i.name.clone()).collect();
        let expected: Vec<String> = self.names().iter().map(|s| s.to_string()).collect();
        if found.len() != expected.len() {
            return Err(NavError::InputCount { found, expected });
        }
        let generic = found
            .iter()
            .enumerate()
            .all(|(k, n)| *n == format!("x{}", k + 1));
        if !generic && found != expected {
            return Err(NavError::InputNames { found, expected });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_row_in_order_with_the_heading_in_0_2pi() {
        let r = Readings::at(3.0, 60.0, -40.0, -2.0, 0.5, -0.1);
        let mut r = r;
        r.rho = 1.5;
        let row = InputRow::PAPER.row(&r);
        let psi = -2.0 + std::f64::consts::TAU;
        assert_eq!(row, vec![0.5, -0.1, 1.5, 60.0, -40.0, psi]);
        assert_eq!(
            InputRow::PAPER.columns(),
            ["u_x", "u_y", "rho", "x", "y", "psi", "psi_c"]
        );
        assert_eq!(Input::from_name("rho"), Some(Input::Rho));
    }
}
