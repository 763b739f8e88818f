//! Races: searches beside the episode in its world, each ending as its own run would, each
//! counted under its name; the prompt refuses what cannot race without closing; a reset cuts
//! every running search short; the field and the status show every robot.

use std::path::Path;
use std::sync::Arc;

use crate::experiment::{NavigatorKind, build_navigator, run_episode};
use crate::tui::app::{App, Mode};
use crate::tui::keymap::{KeyCode, Keymap};
use crate::tui::model;
use crate::tui::theme::Marker;

use super::common::{code, preset_with, press};
use super::render::screen;

/// An app on the default preset (20 s warm-up, `limit_s` time limit) with the shipped model
/// driving, on `seed`, pausing when an episode ends.
fn app(limit_s: f64, seed: u64) -> App {
    let mut a = App::new(preset_with(20.0, limit_s), Keymap::default()).expect("app");
    let m = model::load(Path::new("models/fu-anfis.ron")).expect("shipped model");
    let path = Path::new("models/fu-anfis.ron");
    assert!(
        a.take_model(m, path.display().to_string(), Some(path.into()))
            .is_none()
    );
    a.episode_mut().set_seed(seed);
    a.episode_mut().set_auto_next(false);
    a
}

#[test]
fn each_search_of_a_race_ends_as_its_own_run_and_is_counted() {
    let mut a = app(200.0, 4);
    let said = a.set_race("moth bayes").expect("a race of three");
    assert_eq!(said, "race: anfis:fu-anfis.ron vs moth vs bayes");
    assert_eq!(a.episode().race().rivals().len(), 2);
    while !a.episode().over() {
        assert!(a.advance(500) > 0 || a.episode().over());
    }
    let p = a.preset().get().clone();
    let m = Arc::new(model::load(Path::new("models/fu-anfis.ron")).unwrap());
    let records = a.stats().records();
    assert_eq!(records.len(), 3, "every search counted once");
    for (kind, label) in [
        (NavigatorKind::Anfis, "anfis:fu-anfis.ron"),
        (NavigatorKind::Moth, "moth"),
        (NavigatorKind::Bayes, "bayes"),
    ] {
        let nav = build_navigator(kind, &p, Some(&m)).unwrap();
        let alone = run_episode(&p, nav, 4, false);
        let raced = &records
            .iter()
            .find(|r| r.navigator == label)
            .expect(label)
            .result;
        assert_eq!(
            (raced.outcome, raced.steps, raced.seed),
            (alone.outcome, alone.steps, alone.seed),
            "{label}"
        );
        assert_eq!(raced.time_s.to_bits(), alone.time_s.to_bits(), "{label}");
        assert_eq!(raced.final_x.to_bits(), alone.final_x.to_bits(), "{label}");
        assert_eq!(raced.path_length_m.to_bits(), alone.path_length_m.to_bits());
        let line = format!("{label}, seed 4: ");
        assert!(
            a.messages().iter().any(|m| m.text.starts_with(&line)),
            "a log line for {label}"
        );
    }
}

#[test]
fn the_field_and_the_status_show_every_robot_of_a_race() {
    let mut a = app(200.0, 4);
    a.set_race("moth").unwrap();
    // Both zigzag alike until the plume is found; then their paths part.
    let apart = |a: &App| {
        let rival = a.episode().race().rivals()[0]
            .episode()
            .world()
            .robot()
            .position;
        (rival - a.episode().get().world().robot().position).norm() > 1.0
    };
    while !apart(&a) && a.episode().get().outcome().is_none() {
        a.advance(10);
    }
    assert!(apart(&a), "the paths part before an end");
    let s = screen(&a, 80, 24, Marker::Braille, false);
    assert!(s.contains("race of 2") && s.contains("seed 4"), "{s}");
    // Without colour the second robot is its number, on the field and in the status.
    let status = s
        .lines()
        .find(|l| l.contains("2 moth "))
        .unwrap_or_else(|| panic!("{s}"));
    assert!(status.contains("surge") || status.contains("cast") || status.contains("zigzag"));
    let wide = screen(&a, 120, 40, Marker::Braille, false);
    assert!(wide.contains("race of 2") && wide.contains("seed 4") && wide.contains("2 moth "));
}

#[test]
fn the_race_prompt_refuses_what_cannot_race_and_stays_open() {
    let mut a = app(60.0, 4);
    press(&mut a, 'R');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("the race prompt opens");
    };
    assert_eq!(p.edit.text(), "moth", "the instructor offered");
    for (line, says) in [
        ("walrus", "`walrus`: not a navigator"),
        ("moth moth moth moth", "4 robots named"),
        ("models/none.ron", "models/none.ron"),
    ] {
        if let Mode::Prompt(p) = &mut a.mode {
            p.set_text(line);
        }
        code(&mut a, KeyCode::Enter);
        let Mode::Prompt(p) = &a.mode else {
            panic!("{line}: the prompt stays open");
        };
        let e = p.error.clone().unwrap_or_default();
        assert!(e.contains(says), "{line}: {e}");
        assert!(!a.episode().race().on());
    }
    if let Mode::Prompt(p) = &mut a.mode {
        p.set_text("builtin:fu-anfis.ron, zigzag");
    }
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    let labels: Vec<&str> = (a.episode().race().rivals().iter())
        .map(|r| r.entry().label.as_str())
        .collect();
    assert_eq!(labels, ["anfis:builtin:fu-anfis.ron", "zigzag"]);
    // An empty line ends the race.
    press(&mut a, 'R');
    if let Mode::Prompt(p) = &mut a.mode {
        p.set_text("");
    }
    code(&mut a, KeyCode::Enter);
    assert!(!a.episode().race().on() && a.episode().race().rivals().is_empty());
}

#[test]
fn a_reset_cuts_every_running_search_of_a_race_short() {
    let mut a = app(200.0, 4);
    a.set_race("moth").unwrap();
    a.advance(30);
    press(&mut a, 'r');
    let cut: Vec<&str> = a
        .messages()
        .iter()
        .filter(|m| m.text.contains("cut short"))
        .map(|m| m.text.as_str())
        .collect();
    assert_eq!(cut.len(), 2, "{cut:?}");
    assert!(cut.iter().any(|t| t.starts_with("moth, seed 4")), "{cut:?}");
    // The race goes on from the restarted episode.
    assert_eq!(a.episode().race().rivals().len(), 1);
    assert_eq!(a.episode().world().time_s(), 0.0);
}
