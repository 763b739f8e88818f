//! The model's input row: which inputs an ANFIS model takes, in which order, and the heading
//! convention it learns in. Defined once here; the ANFIS navigator, the training-data generator
//! and the dashboard's membership-function view all build their rows with [`InputRow`] (inputs
//! that remember through [`RowBuilder`](super::RowBuilder)). A model file records its inputs
//! by name; [`InputRow::for_model`] reads them back.
//!
//! The paper's six inputs (section II.C), in order, with the ranges they take (the default row,
//! [`InputRow::PAPER`]):
//! - `u_x`, `u_y`: the wind at the robot (m/s), inertial frame; about +/- (|U0| + 3 sigma).
//! - `rho`: the concentration reading, in [0, `sensor.max_reading`] (concentration units).
//! - `x`, `y`: the robot's position (m), inside the search area.
//! - `psi`: the heading, in [0, 2 pi) (rad, counter-clockwise from +x): see
//!   [`anfis_heading`].
//!
//! Inputs beyond the paper's, in the robot's own frame and the wind's, so that a model can
//! search wherever the source is (docs/navigators.md, "Model inputs"):
//! - `u`: the wind speed (m/s).
//! - `wind_rel`: the turn toward upwind, wrap(psi - (phi + pi)) (rad, in [-pi, pi], positive
//!   clockwise like psi_c; its cut, +/- pi, is facing downwind).
//! - `t_last`: time since the last detection (s), in [0, 60] (60 before any).
//! - `rho_mem`: concentration memory, the reading's peak decaying with a 2 s time constant.
//! - `hit_rate`: the detection indicator's moving average (5 s time constant), in [0, 1].
//! - `last_dist`: distance to the last detection's place (m).
//! - `last_bearing`: the turn toward the last detection's place (rad, as psi_c).
//! - `last_along`, `last_cross`: the robot's offset from the last detection's place along
//!   the wind measured now (m, positive downwind) and across it (m, positive to the left of
//!   downwind).
//!
//! The last-detection inputs are 0 before any detection; models see rows only after the first.

use super::NavError;
use super::memory::Memory;
use crate::anfis::Model;
use crate::sim::Readings;
use crate::sim::angle::wrap;
use crate::sim::geom::{bearing, distance};

/// One input a model can take: a reading, or a quantity built from the readings so far.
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
    /// Wind speed (m/s).
    WindSpeed,
    /// The turn toward upwind (rad, in [-pi, pi], positive clockwise).
    WindRel,
    /// Time since the last detection (s, saturating at 60).
    TimeSinceDetection,
    /// The reading's decaying peak (concentration units).
    RhoMemory,
    /// Moving average of the detection indicator, in [0, 1].
    HitRate,
    /// Distance to the last detection's place (m).
    LastDistance,
    /// The turn toward the last detection's place (rad, positive clockwise).
    LastBearing,
    /// Offset from the last detection's place along the wind (m, positive downwind).
    LastAlong,
    /// Offset from the last detection's place across the wind (m, positive to the left of
    /// downwind).
    LastCross,
}

impl Input {
    /// Every input, the paper's six first.
    pub const ALL: [Input; 15] = [
        Input::Ux,
        Input::Uy,
        Input::Rho,
        Input::X,
        Input::Y,
        Input::Psi,
        Input::WindSpeed,
        Input::WindRel,
        Input::TimeSinceDetection,
        Input::RhoMemory,
        Input::HitRate,
        Input::LastDistance,
        Input::LastBearing,
        Input::LastAlong,
        Input::LastCross,
    ];

    /// The name in data files and models (`u_x`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Input::Ux => "u_x",
            Input::Uy => "u_y",
            Input::Rho => "rho",
            Input::X => "x",
            Input::Y => "y",
            Input::Psi => "psi",
            Input::WindSpeed => "u",
            Input::WindRel => "wind_rel",
            Input::TimeSinceDetection => "t_last",
            Input::RhoMemory => "rho_mem",
            Input::HitRate => "hit_rate",
            Input::LastDistance => "last_dist",
            Input::LastBearing => "last_bearing",
            Input::LastAlong => "last_along",
            Input::LastCross => "last_cross",
        }
    }

    /// The input of a name.
    pub fn from_name(name: &str) -> Option<Input> {
        Input::ALL.into_iter().find(|i| i.name() == name)
    }

    /// Whether the input depends on earlier readings (needs a [`Memory`]).
    pub fn remembers(self) -> bool {
        matches!(
            self,
            Input::TimeSinceDetection
                | Input::RhoMemory
                | Input::HitRate
                | Input::LastDistance
                | Input::LastBearing
                | Input::LastAlong
                | Input::LastCross
        )
    }

    /// Its value in `r` for a search that remembers nothing before `r` (exact for the inputs
    /// that do not remember; see [`Input::value_with`]).
    #[inline]
    pub fn value(self, r: &Readings) -> f64 {
        self.value_with(r, &Memory::default())
    }

    /// Its value in `r`, with `memory` of the search so far (updated with `r` already).
    #[inline]
    pub fn value_with(self, r: &Readings, memory: &Memory) -> f64 {
        match self {
            Input::Ux => r.wind.x,
            Input::Uy => r.wind.y,
            Input::Rho => r.rho,
            Input::X => r.position.x,
            Input::Y => r.position.y,
            Input::Psi => anfis_heading(r.psi),
            Input::WindSpeed => r.wind_speed(),
            Input::WindRel => wrap(r.psi - (r.wind_direction() + std::f64::consts::PI)),
            Input::TimeSinceDetection => memory.t_since_detection(r.t),
            Input::RhoMemory => memory.rho_peak,
            Input::HitRate => memory.hit_rate,
            Input::LastDistance | Input::LastBearing | Input::LastAlong | Input::LastCross => {
                let Some((_, at)) = memory.last_detection else {
                    return 0.0;
                };
                match self {
                    Input::LastDistance => distance(&r.position, &at),
                    Input::LastBearing if at == r.position => 0.0,
                    Input::LastBearing => wrap(r.psi - bearing(&r.position, &at)),
                    _ => {
                        let u = r.wind_speed();
                        let (ax, ay) = if u > 0.0 {
                            (r.wind.x / u, r.wind.y / u)
                        } else {
                            (1.0, 0.0)
                        };
                        let d = r.position - at;
                        if self == Input::LastAlong {
                            d.x * ax + d.y * ay
                        } else {
                            d.y * ax - d.x * ay
                        }
                    }
                }
            }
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

/// Whether any of `inputs` remembers (needs a [`super::RowBuilder`] fed every step).
pub fn remembers(inputs: &[Input]) -> bool {
    inputs.iter().any(|i| i.remembers())
}

/// The most inputs a row may have (a grid partition of 2 MFs per input has 2^n rules).
pub const MAX_INPUTS: usize = 12;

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
    inputs: [Input; MAX_INPUTS],
    len: usize,
}

/// The name of the model's output: the heading command psi_c (rad, positive clockwise).
pub const OUTPUT: &str = "psi_c";

impl InputRow {
    /// The paper's six inputs: u_x, u_y, rho, x, y, psi (the first six of [`Input::ALL`]).
    pub const PAPER: InputRow = InputRow::first_of_all(6);

    /// The first `len` inputs of [`Input::ALL`] (`len` at most [`MAX_INPUTS`]).
    const fn first_of_all(len: usize) -> InputRow {
        let mut inputs = [Input::Ux; MAX_INPUTS];
        let mut k = 0;
        while k < len {
            inputs[k] = Input::ALL[k];
            k += 1;
        }
        InputRow { inputs, len }
    }

    /// A row of these inputs, in this order (1 to [`MAX_INPUTS`], none twice).
    pub fn new(inputs: &[Input]) -> Result<Self, NavError> {
        // At most a dozen named: the count says the rest.
        let names = || {
            inputs
                .iter()
                .take(12)
                .map(|i| i.name().to_string())
                .collect()
        };
        if inputs.is_empty() || inputs.len() > MAX_INPUTS {
            return Err(NavError::RowSize {
                count: inputs.len(),
                found: names(),
                max: MAX_INPUTS,
            });
        }
        if let Some(k) = (1..inputs.len()).find(|&k| inputs[..k].contains(&inputs[k])) {
            return Err(NavError::RepeatedInput(inputs[k].name().to_string()));
        }
        let mut row = [Input::Ux; MAX_INPUTS];
        row[..inputs.len()].copy_from_slice(inputs);
        Ok(Self {
            inputs: row,
            len: inputs.len(),
        })
    }

    /// The row of these input names ([`Input::name`]); a name no input has is refused.
    pub fn from_names(names: &[impl AsRef<str>]) -> Result<Self, NavError> {
        let inputs = names
            .iter()
            .map(|n| {
                Input::from_name(n.as_ref()).ok_or_else(|| NavError::UnknownInput {
                    name: crate::base::text::excerpt(n.as_ref()),
                    known: Input::ALL.iter().map(|i| i.name().to_string()).collect(),
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Self::new(&inputs)
    }

    /// The row a model takes, by the input names its file records. Models trained on a CSV
    /// file without a header carry MATLAB-style names (x1 .. x6) and are taken as the paper's
    /// six by position.
    pub fn for_model(model: &Model) -> Result<Self, NavError> {
        let names: Vec<&str> = model.inputs.iter().map(|i| i.name.as_str()).collect();
        let generic = names.len() == Self::PAPER.len()
            && names
                .iter()
                .enumerate()
                .all(|(k, n)| *n == format!("x{}", k + 1));
        if generic {
            return Ok(Self::PAPER);
        }
        Self::from_names(&names)
    }

    /// The inputs, in order.
    pub fn inputs(&self) -> &[Input] {
        &self.inputs[..self.len]
    }

    /// How many inputs.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the row is empty (a row never is).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether some input remembers earlier readings.
    pub fn remembers(&self) -> bool {
        remembers(self.inputs())
    }

    /// The input names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.inputs().iter().map(|i| i.name()).collect()
    }

    /// The data-file columns: the input names, then the output [`OUTPUT`].
    pub fn columns(&self) -> Vec<&'static str> {
        let mut c = self.names();
        c.push(OUTPUT);
        c
    }

    /// Fills `row` (one value per input) from the readings, remembering nothing before them
    /// (exact for rows that do not remember: [`InputRow::remembers`]).
    #[inline]
    pub fn fill(&self, r: &Readings, row: &mut [f64]) {
        self.fill_with(r, &Memory::default(), row);
    }

    /// Fills `row` from the readings and the memory of the search so far.
    #[inline]
    pub fn fill_with(&self, r: &Readings, memory: &Memory, row: &mut [f64]) {
        for (slot, input) in row.iter_mut().zip(self.inputs()) {
            *slot = input.value_with(r, memory);
        }
    }

    /// The row for these readings (as [`InputRow::fill`]).
    pub fn row(&self, r: &Readings) -> Vec<f64> {
        let mut v = vec![0.0; self.len()];
        self.fill(r, &mut v);
        v
    }

    /// Checks that `model` takes these inputs, in this order. Models trained on a CSV file
    /// without a header carry MATLAB-style names (x1 .. xn) and are accepted by position.
    pub fn check_model(&self, model: &Model) -> Result<(), NavError> {
        let found: Vec<String> = model
            .inputs
            .iter()
            .map(|i| crate::base::text::excerpt(&i.name))
            .collect();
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
        assert!(!InputRow::PAPER.remembers());
    }

    #[test]
    fn rows_by_name_and_the_wind_frame_inputs() {
        let names = [
            "wind_rel",
            "u",
            "last_along",
            "last_cross",
            "last_bearing",
            "last_dist",
        ];
        let row = InputRow::from_names(&names).expect("known names");
        assert_eq!(row.names(), names);
        assert!(row.remembers());
        // Wind toward +y (upwind is -y); the robot heads +x (psi = 0): upwind is a quarter
        // turn clockwise, +pi/2.
        let mut m = Memory::default();
        let mut r = Readings::at(0.0, 10.0, 10.0, 0.0, 0.0, 2.0);
        r.detected = true;
        m.update(&r);
        // 3 m downwind (+y) and 4 m to the right of downwind (+x) of that detection.
        let r = Readings::at(1.0, 14.0, 13.0, 0.0, 0.0, 2.0);
        m.update(&r);
        let mut v = vec![0.0; row.len()];
        row.fill_with(&r, &m, &mut v);
        let h = std::f64::consts::FRAC_PI_2;
        assert!((v[0] - h).abs() < 1e-12, "wind_rel {}", v[0]);
        assert_eq!(v[1], 2.0);
        assert!(
            (v[2] - 3.0).abs() < 1e-12 && (v[3] + 4.0).abs() < 1e-12,
            "{v:?}"
        );
        // The detection lies behind-left of a robot heading +x: bearing atan2(-3, -4).
        let want = wrap(-(-3.0f64).atan2(-4.0));
        assert!((v[4] - want).abs() < 1e-12, "{} vs {want}", v[4]);
        assert_eq!(v[5], 5.0);
    }

    #[test]
    fn unknown_repeated_and_too_many_inputs_are_refused() {
        let e = InputRow::from_names(&["u_x", "smell"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`smell`") && e.contains("t_last"), "{e}");
        let e = InputRow::from_names(&["rho", "rho"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`rho`") && e.contains("twice"), "{e}");
        let e = InputRow::new(&Input::ALL).unwrap_err().to_string();
        assert!(e.contains("12"), "{e}");
        assert!(InputRow::new(&[]).is_err());
    }
}
