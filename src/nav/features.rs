//! The memory behind the model inputs that remember (time since the last detection,
//! concentration memory, the last detection's place), and [`RowBuilder`], the small stateful
//! builder that turns each control step's readings into a model's input row. One builder
//! serves one search: the ANFIS navigator owns one, and the training-data generator replays a
//! search's trace through one, so a model is trained on exactly the rows it is later given.

use nalgebra::Point2;

use super::NavError;
use super::inputs::{Input, InputRow};
use crate::anfis::Model;
use crate::sim::Readings;

/// Time constant of the concentration memory's decay (s).
pub const RHO_MEMORY_S: f64 = 2.0;
/// Time constant of the detection rate's moving average (s).
pub const HIT_RATE_S: f64 = 5.0;
/// Time since the last detection saturates here, and is this before any detection (s).
pub const T_LAST_CAP_S: f64 = 60.0;

/// What the remembering inputs remember of a search so far. Updated once per control step
/// with that step's readings, from the start of the search (the zigzag phase included).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Memory {
    /// Time and place of the latest detection (s, m).
    pub last_detection: Option<(f64, Point2<f64>)>,
    /// Concentration memory: the reading's peak, decaying with [`RHO_MEMORY_S`]
    /// (concentration units).
    pub rho_peak: f64,
    /// Moving average of the detection indicator (1 detected, 0 not), time constant
    /// [`HIT_RATE_S`]: the fraction of recent steps that detected.
    pub hit_rate: f64,
    /// Time of the previous readings (s).
    last_t: Option<f64>,
}

impl Memory {
    /// Takes one control step's readings into account.
    pub fn update(&mut self, r: &Readings) {
        // The step since the previous readings (none before the first).
        let dt = self.last_t.map_or(0.0, |t| (r.t - t).max(0.0));
        self.last_t = Some(r.t);
        self.rho_peak = r.rho.max(self.rho_peak * (-dt / RHO_MEMORY_S).exp());
        let hit = if r.detected { 1.0 } else { 0.0 };
        let k = if dt > 0.0 {
            1.0 - (-dt / HIT_RATE_S).exp()
        } else {
            hit
        };
        self.hit_rate += k * (hit - self.hit_rate);
        if r.detected {
            self.last_detection = Some((r.t, r.position));
        }
    }

    /// Seconds since the latest detection, saturated at [`T_LAST_CAP_S`] (and that before
    /// any detection).
    pub fn t_since_detection(&self, t: f64) -> f64 {
        self.last_detection
            .map_or(T_LAST_CAP_S, |(at, _)| (t - at).clamp(0.0, T_LAST_CAP_S))
    }
}

/// Builds a model's input row step by step: the inputs and the memory they need.
///
/// ```
/// use anfis_osl::nav::{InputRow, RowBuilder};
/// use anfis_osl::sim::Readings;
///
/// let inputs = InputRow::from_names(&["rho", "t_last", "last_along"])?;
/// let mut b = RowBuilder::new(inputs);
/// // A detection at (50, 0) at t = 1 s in a wind toward +x...
/// let mut r = Readings::at(1.0, 50.0, 0.0, 0.0, 1.0, 0.0);
/// r.detected = true;
/// r.rho = 2.0;
/// assert_eq!(b.observe(&r), &[2.0, 0.0, 0.0]);
/// // ...then nothing at (53, 0), 3 m downwind of it, at t = 4 s.
/// let r = Readings::at(4.0, 53.0, 0.0, 0.0, 1.0, 0.0);
/// assert_eq!(b.observe(&r), &[0.0, 3.0, 3.0]);
/// # Ok::<(), anfis_osl::nav::NavError>(())
/// ```
#[derive(Debug, Clone)]
pub struct RowBuilder {
    inputs: InputRow,
    memory: Memory,
    row: Vec<f64>,
}

impl RowBuilder {
    /// A builder for a search that has not started.
    pub fn new(inputs: InputRow) -> Self {
        Self {
            row: vec![0.0; inputs.len()],
            inputs,
            memory: Memory::default(),
        }
    }

    /// A builder of the row `model` takes (its inputs by name: [`InputRow::for_model`]).
    pub fn for_model(model: &Model) -> Result<Self, NavError> {
        Ok(Self::new(InputRow::for_model(model)?))
    }

    /// The inputs built.
    pub fn inputs(&self) -> InputRow {
        self.inputs
    }

    /// The memory so far.
    pub fn memory(&self) -> &Memory {
        &self.memory
    }

    /// Takes one control step's readings (every step of the search, in order) and returns
    /// the row for them.
    pub fn observe(&mut self, r: &Readings) -> &[f64] {
        self.memory.update(r);
        self.inputs.fill_with(r, &self.memory, &mut self.row);
        &self.row
    }

    /// The row of the latest readings observed.
    pub fn row(&self) -> &[f64] {
        &self.row
    }
}

/// Whether any input of the row remembers (needs a [`RowBuilder`] fed every step).
pub fn remembers(inputs: &[Input]) -> bool {
    inputs.iter().any(|i| i.remembers())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_decays_and_keeps_the_last_detection() {
        let mut m = Memory::default();
        let mut r = Readings::at(0.0, 10.0, 5.0, 0.0, 1.0, 0.0);
        r.detected = true;
        r.rho = 4.0;
        m.update(&r);
        assert_eq!(m.rho_peak, 4.0);
        assert_eq!(m.hit_rate, 1.0);
        for k in 1..=20 {
            m.update(&Readings::at(
                0.1 * k as f64,
                10.0 + 0.1 * k as f64,
                5.0,
                0.0,
                1.0,
                0.0,
            ));
        }
        // 2 s later: the peak has decayed by e^-1, the rate by e^(-2/5).
        assert!(
            (m.rho_peak - 4.0 * (-1.0f64).exp()).abs() < 1e-9,
            "{}",
            m.rho_peak
        );
        assert!(
            (m.hit_rate - (-0.4f64).exp()).abs() < 1e-9,
            "{}",
            m.hit_rate
        );
        assert_eq!(m.last_detection, Some((0.0, Point2::new(10.0, 5.0))));
        assert!((m.t_since_detection(2.0) - 2.0).abs() < 1e-12);
        assert_eq!(m.t_since_detection(500.0), T_LAST_CAP_S);
        assert_eq!(Memory::default().t_since_detection(3.0), T_LAST_CAP_S);
    }
}
