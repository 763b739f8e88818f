//! The memory behind the model inputs that remember (time since the last detection,
//! concentration memory, the last detection's place): what [`super::RowBuilder`] keeps and
//! [`super::InputRow::fill_with`] reads.

use nalgebra::Point2;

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
