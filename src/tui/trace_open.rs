//! `o` on a trace (`run --trace` CSV): the search replayed full screen in the dashboard, in
//! the world of the dashboard's preset and seed (`anfis-osl replay`'s screen and checks: every
//! row's readings against that world, so a trace of another preset or seed is refused,
//! naming its first differing row). Simulating the world again costs what the dashboard's
//! cost model says; past [`MAX_REPLAY_S`] the trace is refused in favour of `anfis-osl replay`.

use std::path::Path;

use crate::experiment::{Replay, read_trace};

use super::app::{App, Mode};
use super::cost;
use super::error::{Refusal, TuiError};
use super::replay::ReplayView;
use super::replay_screen::ReplayPlayer;

/// Most wall time re-simulating a trace's world may take in the dashboard (s): the screen
/// waits for it.
pub const MAX_REPLAY_S: f64 = 2.0;

/// Whether `path` names a trace (a `.csv` file) rather than a preset.
pub fn is_trace(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"))
}

impl App {
    /// Replays the trace at `path` in the preset's world of the dashboard's seed.
    pub fn open_trace(&mut self, path: &Path) -> Result<String, TuiError> {
        let rows = read_trace(path)?;
        let preset = self.preset().get();
        let c = cost::estimate(preset);
        let wall_s = c.warmup_s + rows.len() as f64 * c.step_s;
        if wall_s.is_nan() || wall_s > MAX_REPLAY_S {
            return Err(Refusal::CannotRun(format!(
                "replaying {} here would take about {wall_s:.0} s (at most {MAX_REPLAY_S} s in \
                 the dashboard): use anfis-osl replay",
                path.display()
            ))
            .into());
        }
        let seed = self.episode().seed();
        let name = self.preset().name().to_string();
        let file = crate::base::text::path(path).to_string();
        let replay = Replay::new(preset, &name, seed, rows, &file).map_err(|e| {
            Refusal::CannotRun(format!(
                "{e}; here the dashboard's preset and seed are used: open the preset it ran \
                 with (o) and set its seed (e)"
            ))
        })?;
        let short = path
            .file_name()
            .map_or_else(|| file.clone(), |n| n.to_string_lossy().into_owned());
        let view = ReplayView {
            files: vec![short.clone()],
            preset: name,
            seed,
            playing: false,
            speed: 1.0,
        };
        self.mode = Mode::Replay(Box::new(ReplayPlayer::new(vec![replay], view)));
        Ok(format!("replaying {short} (seed {seed}); q goes back"))
    }
}
