//! Drawing tests with ratatui's TestBackend: insta snapshots at 80 x 24 and 160 x 48 (fixed
//! seed, fixed number of steps, so the screens are deterministic), and a sweep over tiny sizes
//! that must never panic.

use std::path::Path;

use crate::experiment::Preset;
use crate::tui::app::App;
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, Keymap};
use crate::tui::theme::Colors;
use crate::tui::{Marker, Theme, Ui};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

use super::common::{preset_with, six_input_model};

/// An app on the default preset (60 s warm-up) `steps` steps in, paused, named as the
/// dashboard names the shipped file.
pub fn app(steps: usize) -> App {
    let mut a = App::new(preset_with(60.0, 300.0), Keymap::default()).expect("app");
    a.preset_mut().rename("default.ron".into());
    a.advance(steps);
    a.episode_mut().set_paused(true);
    a
}

fn colors(color: bool) -> Colors {
    if color { Colors::Ansi16 } else { Colors::None }
}

/// The screen drawn at `w` x `h`, as TestBackend writes it.
pub fn screen(app: &App, w: u16, h: u16, marker: Marker, color: bool) -> String {
    let mut term = Terminal::new(TestBackend::new(w, h)).expect("test terminal");
    let mut ui = Ui::new(Theme::new(colors(color)), marker);
    term.draw(|f| ui.draw(f, app)).expect("draw");
    // (TestBackend's own text form cannot show a zero-width screen.)
    if w == 0 {
        return String::new();
    }
    term.backend().to_string()
}

#[test]
fn snapshot_80x24_braille() {
    insta::assert_snapshot!(screen(&app(300), 80, 24, Marker::Braille, true));
}

#[test]
fn snapshot_160x48_braille() {
    insta::assert_snapshot!(screen(&app(300), 160, 48, Marker::Braille, true));
}

#[test]
fn snapshot_160x48_halfblock_no_color() {
    insta::assert_snapshot!(screen(&app(300), 160, 48, Marker::HalfBlock, false));
}

#[test]
fn snapshot_80x24_block_help() {
    let mut a = app(100);
    handle_key(&mut a, Key::ch('?'));
    insta::assert_snapshot!(screen(&a, 80, 24, Marker::Block, true));
}

#[test]
fn snapshot_160x48_form() {
    let mut a = app(100);
    handle_key(&mut a, Key::ch('e'));
    insta::assert_snapshot!(screen(&a, 160, 48, Marker::Braille, true));
}

#[test]
fn tiny_sizes_never_panic() {
    let a = app(20);
    let mut help = app(5);
    handle_key(&mut help, Key::ch('?'));
    let mut form = app(5);
    handle_key(&mut form, Key::ch('e'));
    for marker in [Marker::Braille, Marker::HalfBlock, Marker::Block] {
        for w in 0..=20 {
            for h in 0..=10 {
                for app in [&a, &help, &form] {
                    let _ = screen(app, w, h, marker, true);
                }
            }
        }
        // Around the smallest size the panels are drawn at.
        for (w, h) in [(59, 15), (60, 16), (61, 17), (60, 40), (300, 16), (60, 100)] {
            for app in [&a, &help, &form] {
                let _ = screen(app, w, h, marker, false);
            }
        }
    }
}

#[test]
fn too_small_says_so() {
    let s = screen(&app(1), 40, 10, Marker::Braille, true);
    assert!(s.contains("too small"), "{s}");
}

/// An app running the navigator `name` (when this build has one), `steps` steps in.
fn nav_app(name: &str, steps: usize) -> Option<App> {
    let kind = crate::experiment::NavigatorKind::ALL
        .into_iter()
        .find(|k| k.name() == name)?;
    let mut a = app(0);
    a.episode_mut().choose(kind);
    a.reset();
    a.advance(steps);
    a.episode_mut().set_paused(true);
    Some(a)
}

#[test]
fn snapshot_160x48_bayes() {
    let Some(a) = nav_app("bayes", 400) else {
        eprintln!("SKIPPED: no bayes navigator in this build");
        return;
    };
    insta::assert_snapshot!(screen(&a, 160, 48, Marker::Braille, true));
}

#[test]
fn the_bayes_map_overlay_toggles() {
    map_overlay_toggles("bayes");
}

#[test]
fn the_infotaxis_belief_overlay_toggles() {
    map_overlay_toggles("infotaxis");
}

/// The navigator `name`'s map is drawn as cell backgrounds once it says more than its prior
/// (seed 2 detects before step 400; `tests/map.rs` has the shading rule), and `m` hides it.
fn map_overlay_toggles(name: &str) {
    let Some(kind) = crate::experiment::NavigatorKind::ALL
        .into_iter()
        .find(|k| k.name() == name)
    else {
        eprintln!("SKIPPED: no {name} navigator in this build");
        return;
    };
    let mut a = app(0);
    a.episode_mut().choose(kind);
    a.episode_mut().set_seed(2);
    a.reset();
    a.advance(500);
    a.episode_mut().set_paused(true);
    assert!(
        a.episode().get().navigator().map().is_some(),
        "{name} exposes a map"
    );
    let theme = Theme::new(Colors::Ansi16);
    let overlay_cells = |a: &App| {
        let mut term = Terminal::new(TestBackend::new(160, 48)).unwrap();
        let mut ui = Ui::new(Theme::new(Colors::Ansi16), Marker::Braille);
        term.draw(|f| ui.draw(f, a)).unwrap();
        term.backend()
            .buffer()
            .content()
            .iter()
            .filter(|c| theme.map[1..].contains(&c.bg))
            .count()
    };
    let on = overlay_cells(&a);
    handle_key(&mut a, Key::ch('m'));
    let off = overlay_cells(&a);
    assert!(on > 0, "{name}'s map shows");
    assert_eq!(off, 0, "m hides it");
}

#[test]
fn snapshot_160x48_model_and_training() {
    use crate::anfis::EpochReport;
    use crate::tui::app::{TrainStatus, Training};
    let mut a = app(300);
    a.take_model(six_input_model(), "grid.ron".into(), None);
    let history = (1..=30)
        .map(|e| EpochReport {
            epoch: e,
            epochs: 50,
            rmse_train: 0.5 * (-(e as f64) / 10.0).exp() + 0.05,
            rmse_check: Some(0.6 * (-(e as f64) / 12.0).exp() + 0.08),
            step: 0.01 * 1.1f64.powi(e as i32 / 4),
            seconds: 0.1,
        })
        .collect();
    a.training_mut().show(Training {
        history,
        status: TrainStatus::Running,
        elapsed_s: 3.0,
        rows: Some((4512, 1504)),
        ..Training::default()
    });
    insta::assert_snapshot!(screen(&a, 160, 48, Marker::Braille, true));
    a.view_mut().focus_on(crate::tui::app::Panel::Training);
    let small = screen(&a, 80, 24, Marker::Braille, true);
    assert!(small.contains("epoch 30/50"), "{small}");
}

#[test]
fn the_bar_and_the_help_follow_the_keymap() {
    let km = Keymap::with_overrides(r#"{ "quit": ["ctrl-q"], "help": ["h"] }"#, "k.ron").unwrap();
    let p = Preset::load(Path::new("presets/default.ron")).unwrap();
    let mut a = App::new(p, km).unwrap();
    let s = screen(&a, 160, 48, Marker::Braille, true);
    let bar = s.lines().last().unwrap_or("");
    assert!(
        bar.contains("ctrl-q quit") && bar.contains(" h help"),
        "{bar}"
    );
    handle_key(&mut a, Key::ch('h'));
    let s = screen(&a, 160, 48, Marker::Braille, true);
    assert!(
        s.contains("help: keys") && s.contains("ctrl-q  Quit"),
        "{s}"
    );
}
