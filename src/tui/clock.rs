//! The simulation clock: speed levels (real time x0.25 .. x100 and "max"), the fixed-step
//! accumulator that turns wall time into whole control steps, and the speed achieved over the
//! last seconds (a heavy preset at x50 may step at x20). Plain arithmetic, no timers: the loop
//! in `run.rs` feeds it wall time.

use std::collections::VecDeque;

/// Wall time (s) over which the achieved speed is measured.
const RATE_WINDOW_S: f64 = 2.0;
/// Below this fraction of the asked speed, the status shows the achieved one.
const LAG: f64 = 0.9;

/// Real-time factors; `None` is "as fast as possible".
pub const SPEEDS: [Option<f64>; 10] = [
    Some(0.25),
    Some(0.5),
    Some(1.0),
    Some(2.0),
    Some(5.0),
    Some(10.0),
    Some(20.0),
    Some(50.0),
    Some(100.0),
    None,
];

/// Index of "max" in [`SPEEDS`]; speed-up stops there.
pub const MAX_INDEX: usize = SPEEDS.len() - 1;
/// The speed the dashboard opens at (x5).
pub const DEFAULT_INDEX: usize = 4;

/// The current speed and the time owed to the simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    pub speed_index: usize,
    /// Simulated seconds owed but not yet stepped.
    accumulator: f64,
    /// (wall s, simulated s) of the latest running turns, at most [`RATE_WINDOW_S`] of wall
    /// time, at the current speed.
    recent: VecDeque<(f64, f64)>,
}

impl Default for Clock {
    fn default() -> Self {
        Self {
            speed_index: DEFAULT_INDEX,
            accumulator: 0.0,
            recent: VecDeque::new(),
        }
    }
}

impl Clock {
    /// The real-time factor, `None` for "max".
    pub fn factor(&self) -> Option<f64> {
        SPEEDS[self.speed_index.min(MAX_INDEX)]
    }

    pub fn label(&self) -> String {
        match self.factor() {
            Some(f) if f < 1.0 => format!("x{f}"),
            Some(f) => format!("x{f:.0}"),
            None => "max".to_string(),
        }
    }

    pub fn faster(&mut self) {
        self.speed_index = (self.speed_index + 1).min(MAX_INDEX);
        self.accumulator = 0.0;
        self.recent.clear();
    }

    pub fn slower(&mut self) {
        self.speed_index = self.speed_index.saturating_sub(1);
        self.accumulator = 0.0;
        self.recent.clear();
    }

    /// Counts a running turn: `wall_s` of wall time in which `sim_s` were simulated.
    pub fn record(&mut self, wall_s: f64, sim_s: f64) {
        if !(wall_s.is_finite() && sim_s.is_finite() && wall_s >= 0.0) {
            return;
        }
        self.recent.push_back((wall_s, sim_s));
        let mut wall: f64 = self.recent.iter().map(|(w, _)| w).sum();
        while wall > RATE_WINDOW_S && self.recent.len() > 1 {
            if let Some((w, _)) = self.recent.pop_front() {
                wall -= w;
            }
        }
    }

    /// The real-time factor achieved over the last [`RATE_WINDOW_S`] of running, once there
    /// is half a window of it.
    pub fn achieved(&self) -> Option<f64> {
        let (wall, sim) = self
            .recent
            .iter()
            .fold((0.0, 0.0), |(w, s), (dw, ds)| (w + dw, s + ds));
        (wall >= RATE_WINDOW_S / 2.0).then(|| sim / wall)
    }

    /// What the status shows while running when the asked speed is not reached (or at "max",
    /// what it reaches): `x50 at x19`, `max at x23`; `None` when the asked speed is reached.
    pub fn lag_label(&self) -> Option<String> {
        let a = self.achieved()?;
        let shown = if a < 1.0 {
            format!("x{a:.2}")
        } else {
            format!("x{a:.0}")
        };
        match self.factor() {
            Some(f) if a >= LAG * f => None,
            _ => Some(format!("{} at {shown}", self.label())),
        }
    }

    /// Forgets owed time (on pause, reset or when the simulation could not keep up).
    pub fn clear(&mut self) {
        self.accumulator = 0.0;
    }

    /// Adds `wall_s` seconds of wall time and returns how many control steps of `dt` are now
    /// owed (at "max": `usize::MAX`, the caller caps the work by wall time). Steps owed beyond
    /// `cap` are dropped, so a slow frame never makes the simulation spiral.
    pub fn owed_steps(&mut self, wall_s: f64, dt: f64, cap: usize) -> usize {
        let Some(f) = self.factor() else {
            return usize::MAX;
        };
        self.accumulator += wall_s.max(0.0) * f;
        let n = (self.accumulator / dt + 1e-9).floor();
        let n = if n.is_finite() && n > 0.0 {
            n as usize
        } else {
            0
        };
        let n = n.min(cap);
        self.accumulator = (self.accumulator - n as f64 * dt).clamp(0.0, dt);
        n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn real_time_steps_accumulate() {
        let mut c = Clock {
            speed_index: 2,
            ..Clock::default()
        };
        assert_eq!(c.label(), "x1");
        // 1/30 s frames at x1 with dt = 0.1: one step every third frame.
        let steps: usize = (0..30).map(|_| c.owed_steps(1.0 / 30.0, 0.1, 1000)).sum();
        assert_eq!(steps, 10);
    }

    #[test]
    fn speeds_are_bounded() {
        let mut c = Clock::default();
        for _ in 0..20 {
            c.faster();
        }
        assert_eq!(c.factor(), None);
        assert_eq!(c.label(), "max");
        for _ in 0..20 {
            c.slower();
        }
        assert_eq!(c.factor(), Some(0.25));
        assert_eq!(c.label(), "x0.25");
    }

    #[test]
    fn the_achieved_speed_is_shown_when_it_lags_the_asked_one() {
        let mut c = Clock {
            speed_index: 7,
            ..Clock::default()
        };
        assert_eq!(c.label(), "x50");
        // Half a second: not measured yet.
        (0..15).for_each(|_| c.record(1.0 / 30.0, 50.0 / 30.0));
        assert_eq!(c.achieved(), None);
        // At the asked speed: nothing to say.
        (0..60).for_each(|_| c.record(1.0 / 30.0, 50.0 / 30.0));
        assert!((c.achieved().unwrap() - 50.0).abs() < 1e-9);
        assert_eq!(c.lag_label(), None);
        // The preset is heavy: 19 simulated seconds a wall second; the old turns leave the
        // window.
        (0..60).for_each(|_| c.record(1.0 / 30.0, 19.0 / 30.0));
        assert_eq!(c.lag_label().as_deref(), Some("x50 at x19"));
        // A new speed starts a new measure; "max" always says what it reaches.
        for _ in 0..5 {
            c.faster();
        }
        assert_eq!(c.lag_label(), None);
        (0..60).for_each(|_| c.record(1.0 / 30.0, 23.0 / 30.0));
        assert_eq!(c.lag_label().as_deref(), Some("max at x23"));
    }

    #[test]
    fn cap_drops_the_excess() {
        let mut c = Clock {
            speed_index: 8,
            ..Clock::default()
        };
        assert_eq!(c.owed_steps(10.0, 0.1, 50), 50);
        assert!(c.owed_steps(0.0, 0.1, 50) <= 1);
    }
}
