//! The next episode, warmed up ahead of time: an episode's world needs a warm-up (150 s of
//! plume at dt = 0.1 s, tens of milliseconds) before the robot starts, which would stall the
//! screen at every reset. While one episode runs, the next seed's is built on a worker thread;
//! a reset that asks for exactly that episode takes it, any other builds its own (or, when the
//! warm-up is costly, has one built in the background). The result is the same either way:
//! the world depends only on the preset and the seed.

use std::sync::{Arc, mpsc};

use super::error::{Refusal, TuiError};
use crate::anfis::Model;
use crate::base::Checked;
use crate::experiment::{Episode, NavigatorKind, Preset, build_navigator};

/// Builds an episode now (`model` drives the anfis navigator); an error says why the navigator
/// cannot run.
pub fn build(
    preset: &Checked<Preset>,
    nav: NavigatorKind,
    model: Option<&Arc<Model>>,
    seed: u64,
) -> Result<Episode, TuiError> {
    let navigator = build_navigator(nav, preset, model)?;
    Ok(Episode::new(preset, navigator, seed, true))
}

/// One episode being built in the background.
pub struct Prefetch {
    preset: Checked<Preset>,
    nav: NavigatorKind,
    model: Option<Arc<Model>>,
    seed: u64,
    rx: mpsc::Receiver<Result<Episode, TuiError>>,
}

impl Prefetch {
    /// Starts building; `None` if no thread could be started (the reset then builds it).
    pub fn start(
        preset: &Checked<Preset>,
        nav: NavigatorKind,
        model: Option<&Arc<Model>>,
        seed: u64,
    ) -> Option<Prefetch> {
        let (tx, rx) = mpsc::channel();
        let p = preset.clone();
        let m = model.cloned();
        std::thread::Builder::new()
            .name("episode-prefetch".into())
            .spawn(move || {
                let _ = tx.send(build(&p, nav, m.as_ref(), seed));
            })
            .ok()?;
        Some(Prefetch {
            preset: preset.clone(),
            nav,
            model: model.cloned(),
            seed,
            rx,
        })
    }

    /// Whether it builds exactly this episode.
    pub fn is_for(
        &self,
        preset: &Checked<Preset>,
        nav: NavigatorKind,
        model: Option<&Arc<Model>>,
        seed: u64,
    ) -> bool {
        let same_model = match (&self.model, model) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        self.seed == seed && self.nav == nav && same_model && &self.preset == preset
    }

    /// The navigator it builds for.
    pub fn nav(&self) -> NavigatorKind {
        self.nav
    }
    /// The seed it builds.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The episode, waiting for it (the builder thread always sends).
    pub fn wait(self) -> Result<Episode, TuiError> {
        self.rx
            .recv()
            .unwrap_or_else(|_| Err(Refusal::BuilderStopped.into()))
    }

    /// The episode if it is built, without waiting.
    pub fn try_take(&mut self) -> Option<Result<Episode, TuiError>> {
        match self.rx.try_recv() {
            Ok(r) => Some(r),
            Err(mpsc::TryRecvError::Empty) => None,
            Err(mpsc::TryRecvError::Disconnected) => Some(Err(Refusal::BuilderStopped.into())),
        }
    }
}
