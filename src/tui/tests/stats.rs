//! The statistics panel: one line per (preset, navigator) group, episodes cut short by a
//! reset, a switch or another preset counted in their own column, the table narrowed by rule
//! and scrolled by the keymap's keys, and one line in the message log per episode that hides
//! no more important message.

use nalgebra::Point2;

use crate::experiment::core::batch::EpisodeRecord;
use crate::experiment::{EpisodeResult, Outcome};
use crate::tui::app::{App, Panel};
use crate::tui::keymap::{KeyCode, Keymap};
use crate::tui::messages::Level;
use crate::tui::render::stats::{Body, table};
use crate::tui::theme::Marker;

use super::common::{code, preset_with, press};
use super::render::screen;

/// An app whose episodes end by their time limit after 2 s (20 steps).
fn short_app() -> App {
    let mut a = App::new(preset_with(20.0, 2.0), Keymap::default()).expect("app");
    a.preset_mut().rename("short.ron".into());
    a
}

fn record(preset: &str, navigator: &str, seed: u64, found: bool, time_s: f64) -> EpisodeRecord {
    let outcome = if found {
        Outcome::Found
    } else {
        Outcome::TimeLimit
    };
    EpisodeRecord {
        preset: preset.into(),
        navigator: navigator.into(),
        start_x: 90.0,
        start_y: 0.0,
        result: EpisodeResult {
            navigator: navigator.into(),
            seed,
            success: found,
            outcome,
            time_s,
            first_detection_s: None,
            path_length_m: 0.0,
            final_x: 0.0,
            final_y: 0.0,
            steps: 0,
            trace: Vec::new(),
        },
    }
}

fn episode_lines(a: &App) -> Vec<String> {
    a.messages()
        .iter()
        .filter(|m| m.level == Level::Episode)
        .map(|m| m.text.clone())
        .collect()
}

#[test]
fn a_reset_a_switch_and_a_new_seed_before_the_end_are_counted_as_cut() {
    let mut a = short_app();
    press(&mut a, 'r');
    assert_eq!(
        a.stats().cut(),
        0,
        "an episode that took no step is not cut"
    );
    a.advance(5);
    press(&mut a, 'r');
    assert_eq!(a.stats().cut(), 1);
    let rows = a.stats().rows();
    assert_eq!(rows.len(), 1);
    assert_eq!((rows[0].navigator.as_str(), rows[0].cut), ("zigzag", 1));
    assert_eq!(rows[0].summary, None, "no episode of the group ended");
    a.advance(5);
    press(&mut a, 's');
    assert_eq!(a.stats().cut(), 2);
    a.advance(5);
    press(&mut a, 'N');
    assert_eq!(a.stats().cut(), 3);
    let next = a.episode().nav().to_string();
    a.advance(30);
    let rows = a.stats().rows();
    assert_eq!(rows[0].cut, 3, "the cuts are the old navigator's");
    assert_eq!(rows[1].navigator, next);
    assert_eq!(
        (rows[1].cut, rows[1].summary.as_ref().map(|s| s.episodes)),
        (0, Some(1))
    );
    assert!(
        a.stats().records().len() == 1,
        "a cut episode is not exported"
    );
    let lines = episode_lines(&a);
    assert_eq!(
        &lines[..3],
        [
            "zigzag, seed 1: cut short at 0.5 s (stats: cut)",
            "zigzag, seed 1: cut short at 0.5 s (stats: cut)",
            "zigzag, seed 2: cut short at 0.5 s (stats: cut)",
        ],
        "the seed is the one that ran, not the next"
    );
}

#[test]
fn another_preset_counts_the_cut_under_the_preset_it_ran_on() {
    let mut a = short_app();
    a.advance(5);
    let other = preset_with(20.0, 3.0);
    a.switch_preset(other, "other.ron".into(), 4)
        .expect("switch");
    let rows = a.stats().rows();
    assert_eq!(rows.len(), 1);
    assert_eq!((rows[0].preset.as_str(), rows[0].cut), ("short.ron", 1));
}

#[test]
fn each_ended_episode_leaves_one_line_in_the_log() {
    let mut a = short_app();
    a.advance(65);
    let n = a.stats().records().len();
    assert!(n >= 3, "{n}");
    let lines = episode_lines(&a);
    assert_eq!(lines.len(), n);
    assert_eq!(lines[0], "zigzag, seed 1: time limit at 2.0 s");
    assert_eq!(lines[1], "zigzag, seed 2: time limit at 2.0 s");
}

#[test]
fn an_episodes_line_does_not_hide_a_warning_or_fresh_news() {
    let mut a = short_app();
    press(&mut a, 'x');
    let warning = a.message().map(str::to_string);
    assert_eq!(warning.as_deref(), Some("no training is running"));
    a.advance(65);
    assert_eq!(
        a.message().map(str::to_string),
        warning,
        "the warning stays"
    );
    press(&mut a, 'n');
    a.advance(15);
    assert!(a.message().unwrap_or("").starts_with("next navigator"));
    a.advance(25);
    assert!(
        a.message().unwrap_or("").contains(": time limit at 2.0 s"),
        "{:?}",
        a.message()
    );
}

#[test]
fn the_table_shortens_names_then_leaves_out_the_median_the_interval_and_the_mean() {
    let mut a = short_app();
    for (k, nav) in ["zigzag", "anfis:fu-anfis.ron"].into_iter().enumerate() {
        for seed in 0..4 {
            a.stats_mut().push(record(
                "default.ron",
                nav,
                seed,
                seed.is_multiple_of(2),
                40.0 + 3.0 * seed as f64 + k as f64,
            ));
        }
    }
    a.stats_mut()
        .push_cut("default.ron", "moth", Point2::new(90.0, 0.0));
    let rows = a.stats().rows();
    let wide = table(rows, 78, ("default.ron", "zigzag"));
    assert!(wide.dropped.is_empty());
    assert_eq!(
        wide.header,
        "navigator          found  %    ci mean  med cut"
    );
    assert_eq!(
        wide.body,
        vec![
            Body::Preset("default.ron".into()),
            Body::Group(
                "moth                 0/0  -     -    -    -   1".into(),
                false
            ),
            Body::Group(
                "anfis:fu-anfis.ron   2/4 50 15-85 44.0 44.0   0".into(),
                false
            ),
            Body::Group(
                "zigzag               2/4 50 15-85 43.0 43.0   0".into(),
                true
            ),
        ]
    );
    let narrow = table(rows, 30, ("default.ron", "zigzag"));
    assert_eq!(narrow.dropped, ["med"]);
    assert_eq!(narrow.header, "nav    found  %    ci mean cut");
    assert!(
        narrow
            .body
            .contains(&Body::Group("fu-an…   2/4 50 15-85 44.0   0".into(), false)),
        "{:?}",
        narrow.body
    );
    let narrower = table(rows, 24, ("default.ron", "zigzag"));
    assert_eq!(narrower.dropped, ["med", "ci"]);
    assert_eq!(narrower.header, "nav    found  % mean cut");
    let wider = table(rows, 40, ("default.ron", "zigzag"));
    assert!(wider.dropped.is_empty(), "from 120 columns every column");
    assert!(
        wider.body.contains(&Body::Group(
            "fu-anfis      2/4 50 15-85 44.0 44.0   0".into(),
            false
        )),
        "{:?}",
        wider.body
    );
    // The built-in model's name loses `builtin:` before it is cut.
    let mut b = short_app();
    b.stats_mut().push(record(
        "builtin:default.ron",
        "anfis:builtin:fu-anfis.ron",
        1,
        true,
        60.0,
    ));
    let built_in = table(b.stats().rows(), 40, ("builtin:default.ron", "zigzag"));
    assert!(
        matches!(&built_in.body[1], Body::Group(l, _) if l.starts_with("fu-anfis ")),
        "{:?}",
        built_in.body
    );
}

#[test]
fn s80x24_statistics_table_scrolls_when_zoomed() {
    let mut a = short_app();
    let navs = ["zigzag", "moth", "bayes", "infotaxis", "anfis:fu-anfis.ron"];
    for p in [
        "default.ron",
        "default.ron*1",
        "default.ron*2",
        "narrow.ron",
    ] {
        for (k, nav) in navs.iter().enumerate() {
            for seed in 0..3 {
                let found = (seed + k as u64).is_multiple_of(2);
                a.stats_mut().push(record(
                    p,
                    nav,
                    seed,
                    found,
                    30.0 + 7.0 * seed as f64 + k as f64,
                ));
            }
        }
    }
    a.stats_mut()
        .push_cut("narrow.ron", "moth", Point2::new(90.0, 0.0));
    a.episode_mut().set_paused(true);
    a.view_mut().focus_on(Panel::Stats);
    let s = screen(&a, 80, 24, Marker::Braille, true);
    assert!(s.contains("nav    found  %    ci mean cut"), "{s}");
    assert!(s.contains("1-9/24 up/down · z: med"), "{s}");
    insta::assert_snapshot!("s80x24_statistics_table", s);
    press(&mut a, 'z');
    let top = screen(&a, 80, 24, Marker::Braille, true);
    assert!(
        top.contains("navigator          found  %    ci mean  med cut"),
        "{top}"
    );
    assert!(top.contains("rows 1-18 of 24 · up/down scroll"), "{top}");
    insta::assert_snapshot!("s80x24_statistics_zoomed", top);
    code(&mut a, KeyCode::Up);
    assert_eq!(a.view().stats_scroll(), 0, "up stops at the top");
    code(&mut a, KeyCode::Down);
    assert_eq!(a.view().stats_scroll(), 1);
    code(&mut a, KeyCode::PageDown);
    assert_eq!(
        a.view().stats_scroll(),
        6,
        "a page down stops at the last row"
    );
    let end = screen(&a, 80, 24, Marker::Braille, true);
    assert!(end.contains("rows 7-24 of 24"), "{end}");
    assert!(
        end.contains("default.ron\u{20}"),
        "the oldest preset is reached: {end}"
    );
    code(&mut a, KeyCode::PageUp);
    assert_eq!(a.view().stats_scroll(), 0);
    a.view_mut().focus_on(Panel::Mfs);
    code(&mut a, KeyCode::Down);
    assert!(
        a.message().unwrap_or("").contains("scrolls the statistics"),
        "{:?}",
        a.message()
    );
}
