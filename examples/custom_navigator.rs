//! A navigator written outside the crate, run through the same batch machinery as the
//! built-in ones: a "surge and sweep" strategy (upwind while the odor was smelled in the
//! last few seconds, otherwise crosswind sweeps that widen with time), compared with the
//! moth-inspired instructor over 20 seeds of the paper's Test 2.
//!
//! Run: `cargo run --release --example custom_navigator`.

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use anfis_osl::experiment::summarize;
use anfis_osl::experiment::{NavigatorKind, Preset, Sweep, navigator_fn};
use anfis_osl::nav::{Decision, NavContext, Navigator, Phase, command_toward};
use anfis_osl::sim::Readings;

/// Upwind while the odor was met in the last `memory_s`; else crosswind legs that double
/// in length each time the robot turns back.
struct SurgeAndSweep {
    dt: f64,
    memory_s: f64,
    since_detection_s: f64,
    leg_s: f64,
    leg_elapsed_s: f64,
    side: f64,
}

impl SurgeAndSweep {
    fn new(ctx: NavContext) -> Self {
        Self {
            dt: ctx.dt,
            memory_s: 2.0,
            since_detection_s: f64::INFINITY,
            leg_s: 4.0,
            leg_elapsed_s: 0.0,
            side: 1.0,
        }
    }
}

impl Navigator for SurgeAndSweep {
    fn name(&self) -> &str {
        "surge-sweep"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        let upwind = r.wind_direction() + PI;
        if r.detected {
            self.since_detection_s = 0.0;
            self.leg_s = 4.0;
            self.leg_elapsed_s = 0.0;
        } else {
            self.since_detection_s += self.dt;
        }
        let (heading, phase) = if self.since_detection_s <= self.memory_s {
            (upwind, Phase::Surge)
        } else {
            self.leg_elapsed_s += self.dt;
            if self.leg_elapsed_s >= self.leg_s {
                self.side = -self.side;
                self.leg_elapsed_s = 0.0;
                self.leg_s = (self.leg_s * 2.0).min(60.0);
            }
            // Crosswind, a little upwind, so the sweeps drift toward the source.
            (upwind + self.side * (FRAC_PI_2 + 0.3), Phase::Cast)
        };
        Decision {
            psi_c: command_toward(r.psi, heading),
            phase,
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test2.ron");
    let preset = Preset::load(&path)?;
    let sweep = Sweep {
        presets: vec![("paper-test2".to_string(), preset)],
        navigators: vec![
            navigator_fn("surge-sweep", |p| {
                Ok(Box::new(SurgeAndSweep::new(p.nav_context())) as Box<dyn Navigator>)
            }),
            NavigatorKind::Moth.factory(None),
        ],
        starts: Vec::new(),
        seeds: (1..=20).collect(),
    };
    let records = sweep.run(&|| {})?;
    println!(
        "{:<12} {:<12} {:>8} {:>8} {:>13} {:>8} {:>8}",
        "preset", "navigator", "episodes", "success", "95% interval", "mean s", "median s"
    );
    for s in summarize(&records) {
        let time = |t: Option<f64>| t.map_or("-".to_string(), |t| format!("{t:.1}"));
        println!(
            "{:<12} {:<12} {:>8} {:>7.0}% {:>13} {:>8} {:>8}",
            s.preset,
            s.navigator,
            s.episodes,
            100.0 * s.success_rate,
            format!(
                "{:.0}-{:.0}%",
                100.0 * s.success_ci_low,
                100.0 * s.success_ci_high
            ),
            time(s.mean_time_s),
            time(s.median_time_s),
        );
    }
    Ok(())
}
