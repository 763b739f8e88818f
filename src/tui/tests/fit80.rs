//! Nothing the panels own is cut off at 80 x 24: the plume title keeps the seed for every
//! navigator (the preset's name shortened first), the status panel keeps the last result's
//! seed, the training panel its best checking RMSE and its rate.

use crate::anfis::EpochReport;
use crate::experiment::{NavigatorKind, Outcome};
use crate::tui::app::{App, Panel, TrainStatus, Training};
use crate::tui::episode_slot::LastResult;
use crate::tui::keymap::Keymap;
use crate::tui::theme::Marker;

use super::common::preset_with;
use super::render::screen;

const BIG_SEED: u64 = 9_223_372_036_854_775_000;

/// An app opened outside the repository (the preset named `builtin:default.ron`).
fn builtin_app() -> App {
    let mut a = App::new(preset_with(5.0, 300.0), Keymap::default()).expect("app");
    a.preset_mut().rename("builtin:default.ron".into());
    a
}

fn at_80x24(a: &App) -> String {
    screen(a, 80, 24, Marker::Braille, true)
}

/// The screen's row that contains `what`.
fn row_with<'a>(s: &'a str, what: &str) -> &'a str {
    s.lines()
        .find(|l| l.contains(what))
        .unwrap_or_else(|| panic!("no row with {what}:\n{s}"))
}

#[test]
fn the_plume_title_keeps_the_seed_for_every_navigator() {
    for kind in NavigatorKind::ALL {
        for seed in [1, BIG_SEED] {
            let mut a = builtin_app();
            a.episode_mut().choose(kind);
            a.episode_mut().set_seed(seed);
            a.reset();
            let s = at_80x24(&a);
            let top = s.lines().next().unwrap_or("");
            assert!(
                top.contains(&format!(" seed {seed} ─"))
                    || top.contains(&format!(" seed {seed} ┐")),
                "{kind} seed {seed}: the seed is cut: {top}"
            );
            if seed == 1 {
                // The plume panel is 48 wide: 44 characters of title unfocused.
                let nav = a.episode().nav();
                let full = format!("plume · builtin:default.ron · {nav} · seed 1");
                let want = if full.chars().count() <= 44 {
                    full
                } else {
                    format!("plume · default · {nav} · seed 1")
                };
                assert!(
                    top.contains(&format!("┌ {want} ")),
                    "{kind}: {want} (the preset shortened first, only when needed): {top}"
                );
            }
        }
    }
}

#[test]
fn the_status_keeps_the_last_results_seed() {
    for (seed, want) in [
        (12, "last  timeout 300.0 s, seed 12"),
        (BIG_SEED, "last  seed 9223372036854775000"),
    ] {
        let mut a = builtin_app();
        a.episode_mut().set_last_result(LastResult {
            outcome: Outcome::TimeLimit,
            time_s: 300.0,
            seed,
        });
        let s = at_80x24(&a);
        assert!(row_with(&s, "last  ").contains(want), "{want}:\n{s}");
    }
}

#[test]
fn the_training_panel_keeps_best_and_rate() {
    let mut a = builtin_app();
    let history = (1..=30)
        .map(|e| EpochReport {
            epoch: e,
            epochs: 100,
            rmse_train: 0.5 * (-(e as f64) / 10.0).exp() + 0.05,
            rmse_check: Some(0.6 * (-(e as f64) / 12.0).exp() + 0.08),
            step: 0.01,
            seconds: 0.013,
        })
        .collect();
    a.training_mut().show(Training {
        history,
        status: TrainStatus::Cancelled { kept: Some(28) },
        elapsed_s: 3.0,
        rows: Some((4512, 1504)),
        ..Training::default()
    });
    a.view_mut().focus_on(Panel::Training);
    let s = at_80x24(&a);
    assert!(row_with(&s, "train 0.").contains("check 0."), "{s}");
    assert!(
        s.contains("best check 0.1"),
        "the best checking RMSE is whole:\n{s}"
    );
    assert!(s.contains("kept its best, epoch 28"), "{s}");
    assert!(s.contains("76.9 ep/s"), "the rate is whole:\n{s}");
}
