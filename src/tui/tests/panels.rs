//! Each panel at 80 x 24 and 120 x 40, focused (zoomed at 80 x 24, where it shares the
//! column), shows the seed where it names one and every number it owns, computed here from
//! the state it draws: nothing it owns is cut at either size.

use crate::anfis::EpochReport;
use crate::experiment::NavigatorKind;
use crate::tui::app::{App, Panel, TrainStatus, Training};
use crate::tui::keymap::Keymap;
use crate::tui::theme::Marker;

use super::common::preset_with;
use super::render::screen;

const SIZES: [(u16, u16); 2] = [(80, 24), (120, 40)];

/// `a` with `panel` focused, drawn at `w` x `h` (zoomed at 80 columns).
fn panel_screen(a: &mut App, panel: Panel, (w, h): (u16, u16)) -> String {
    a.view_mut().focus_on(panel);
    a.view_mut().set_zoom(w <= 80);
    let s = screen(a, w, h, Marker::Braille, false);
    a.view_mut().set_zoom(false);
    s
}

/// A bayes search of seed 7 with a moth racing beside it, 40 s in.
fn racing() -> App {
    let mut a = App::new(preset_with(20.0, 300.0), Keymap::default()).expect("app");
    a.episode_mut().choose(NavigatorKind::Bayes);
    a.episode_mut().set_seed(7);
    a.set_race("moth").expect("race");
    a.advance(400);
    a
}

#[test]
fn the_field_names_the_preset_the_race_and_the_seed_at_both_sizes() {
    let mut a = racing();
    for size in SIZES {
        let s = panel_screen(&mut a, Panel::Field, size);
        let top = s.lines().next().unwrap_or_default();
        assert!(top.contains("race of 2 · seed 7"), "{size:?}: {top}");
    }
}

#[test]
fn the_status_shows_every_reading_and_each_racers_state_at_both_sizes() {
    let mut a = racing();
    let ep = a.episode().get();
    let (r, d) = *ep.last().expect("a step");
    let world = ep.world();
    let rival = &a.episode().race().rivals()[0];
    let phase = rival.episode().last().expect("a step").1.phase;
    let want = [
        format!("time {:.1} s", world.time_s()),
        format!("rho  {:.4}", r.rho),
        format!("{:.2} m/s", r.wind_speed()),
        format!("psi_c {:.0}°", d.psi_c.to_degrees().round() + 0.0),
        format!("searching, {:.1} m off", world.distance_to_source()),
        format!("2 moth {}", phase.name()),
        format!("puffs {}", world.plume().len()),
    ];
    for size in SIZES {
        let s = panel_screen(&mut a, Panel::Status, size);
        for w in &want {
            assert!(s.contains(w.as_str()), "{size:?}: {w:?} missing:\n{s}");
        }
    }
}

#[test]
fn the_training_panel_shows_its_epoch_rmses_best_and_rate_at_both_sizes() {
    let mut a = App::new(preset_with(5.0, 300.0), Keymap::default()).expect("app");
    let history: Vec<EpochReport> = (1..=30)
        .map(|e| EpochReport {
            epoch: e,
            epochs: 100,
            rmse_train: 0.5 * (-(e as f64) / 10.0).exp() + 0.05,
            rmse_check: Some(0.6 * (-(e as f64) / 12.0).exp() + 0.08),
            step: 0.01,
            seconds: 0.013,
        })
        .collect();
    let last = history[29].clone();
    let best = (history.iter())
        .min_by(|x, y| x.rmse_check.partial_cmp(&y.rmse_check).expect("finite"))
        .expect("epochs")
        .clone();
    a.training_mut().show(Training {
        history: history.clone(),
        status: TrainStatus::Running,
        elapsed_s: 3.0,
        rows: Some((4512, 1504)),
        ..Training::default()
    });
    for size in SIZES {
        let s = panel_screen(&mut a, Panel::Training, size);
        for w in [
            "epoch 30/100".to_string(),
            format!("{:.4}", last.rmse_train),
            format!("{:.4}", last.rmse_check.unwrap_or_default()),
            format!("best check {:.4}", best.rmse_check.unwrap_or_default()),
            "4512".to_string(),
            "1504".to_string(),
        ] {
            assert!(s.contains(&w), "{size:?}: {w:?} missing:\n{s}");
        }
    }
}

#[test]
fn the_statistics_show_every_count_and_the_cut_column_at_both_sizes() {
    let mut a = App::new(preset_with(20.0, 2.0), Keymap::default()).expect("app");
    a.episode_mut().set_auto_next(true);
    // Ten 2 s episodes end by their time limit; one more is cut short by a reset.
    while a.stats().records().len() < 10 {
        a.advance(20);
    }
    a.advance(5);
    a.reset();
    let found = a
        .stats()
        .records()
        .iter()
        .filter(|r| r.result.success)
        .count();
    let n = a.stats().records().len();
    for size in SIZES {
        let s = panel_screen(&mut a, Panel::Stats, size);
        let row = s
            .lines()
            .find(|l| l.contains(&format!("{found}/{n}")))
            .unwrap_or_else(|| panic!("{size:?}: no {found}/{n} row:\n{s}"));
        assert!(
            row.trim_end_matches(['│', ' ', '"']).ends_with('1'),
            "{size:?}: cut 1: {row}"
        );
    }
}
