//! The membership-function panel as shapes: the shipped six-input model zoomed at 80 x 24
//! gives every input at least two rows of curves, each MF its own colour (and, without
//! colour, its own stroke and its number at its peak), the reading's grades whole, and the
//! firing rules beside; the same from 80 x 24 to 200 x 60. Snapshots at 80 x 24 and 120 x 40.

use std::path::Path;

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use crate::tui::Ui;
use crate::tui::app::{App, Panel};
use crate::tui::model::{self, InputView};
use crate::tui::render::mf_input;
use crate::tui::render::mfs::plan;
use crate::tui::theme::{Colors, Marker, Theme};

use super::render::{app, screen};

/// The default app 300 steps in, the shipped FU-ANFIS model driving (its readings known).
fn shipped() -> App {
    let mut a = app(0);
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis.ron");
    let m = model::load(&path).expect("the shipped model");
    a.take_model(m, "models/fu-anfis.ron".into(), Some(path));
    a.reset();
    a.advance(300);
    a.view_mut().focus_on(Panel::Mfs);
    a
}

fn buffer(a: &App, w: u16, h: u16, colors: Colors) -> Buffer {
    let mut term = Terminal::new(TestBackend::new(w, h)).expect("test terminal");
    let mut ui = Ui::new(Theme::new(colors), Marker::Braille);
    term.draw(|f| ui.draw(f, a)).expect("draw");
    term.backend().buffer().clone()
}

fn view(a: &App) -> Vec<InputView> {
    let m = a.model().get().expect("a model");
    let r = a.episode().get().last().map(|(r, _)| r);
    model::mf_view(m, r).inputs
}

#[test]
fn zoomed_at_80x24_every_input_has_two_rows_or_more_and_its_grades_whole() {
    let mut a = shipped();
    a.view_mut().set_zoom(true);
    let s = screen(&a, 80, 24, Marker::Braille, true);
    let inputs = view(&a);
    assert_eq!(inputs.len(), 6);
    let m = a.model().get().expect("model");
    let got = model::mf_view(m, a.episode().get().last().map(|(r, _)| r));
    let p = plan(&got, Rect::new(0, 0, 78, 20));
    assert!(p.rows >= 2, "{p:?}\n{s}");
    assert!(p.rules_beside.is_some(), "the rules go beside:\n{s}");
    assert!(s.contains("rules firing now"), "{s}");
    for i in &inputs {
        let row = s
            .lines()
            .find(|l| l.contains(&format!("│{} ", i.name)))
            .unwrap_or_else(|| panic!("no row for {}:\n{s}", i.name));
        assert!(row.contains(&mf_input::head(i)), "{}: {row}", i.name);
        let grades = mf_input::grades(i).join(" ");
        assert!(!grades.is_empty(), "{} has a reading", i.name);
        assert!(
            s.contains(&grades),
            "{}: the grades {grades} whole:\n{s}",
            i.name
        );
    }
    insta::assert_snapshot!("mfs_80x24_zoomed", s);
}

#[test]
fn each_mf_has_its_own_colour_and_without_colour_its_number() {
    let mut a = shipped();
    a.view_mut().set_zoom(true);
    let theme = Theme::new(Colors::Ansi16);
    let buf = buffer(&a, 80, 24, Colors::Ansi16);
    // The first input's block: rows 1.. of the screen, right of the label column.
    let colours: std::collections::HashSet<_> = buf
        .content()
        .iter()
        .filter(|c| {
            c.symbol()
                .chars()
                .any(|ch| ('\u{2801}'..='\u{28ff}').contains(&ch))
        })
        .map(|c| c.fg)
        .collect();
    for k in 0..2 {
        let want = theme.mf[k].fg.expect("a colour");
        assert!(
            colours.contains(&want),
            "MF {} in {want:?}: {colours:?}",
            k + 1
        );
    }
    let mono = screen(&a, 80, 24, Marker::Braille, false);
    let m = a.model().get().expect("model");
    let got = model::mf_view(m, a.episode().get().last().map(|(r, _)| r));
    let p = plan(&got, Rect::new(0, 0, 78, 20));
    let (from, to) = (
        usize::from(p.label_w) + 2,
        79 - usize::from(p.rules_beside.unwrap_or(0)),
    );
    let rows: Vec<String> = mono
        .lines()
        .map(|l| {
            l.trim_matches('"')
                .chars()
                .skip(from)
                .take(to - from)
                .collect()
        })
        .collect();
    for i in 0..6 {
        let block = &rows[1 + 3 * i..4 + 3 * i];
        for digit in ['1', '2'] {
            assert!(
                block.iter().any(|r| r.contains(digit)),
                "input {i}: MF {digit} numbered at its peak: {block:?}\n{mono}"
            );
        }
    }
}

#[test]
fn more_rows_as_the_terminal_grows_and_nothing_breaks_up_to_200x60() {
    let mut a = shipped();
    a.view_mut().set_zoom(true);
    let m = a.model().get().expect("model").clone();
    let got = model::mf_view(&m, a.episode().get().last().map(|(r, _)| r));
    let mut last = 0;
    for (w, h) in [(80, 24), (100, 30), (120, 40), (160, 48), (200, 60)] {
        let p = plan(&got, Rect::new(0, 0, w - 2, h - 4));
        assert!(p.rows >= last && p.rows >= 2, "{w}x{h}: {p:?}");
        last = p.rows;
        let s = screen(&a, w, h, Marker::Braille, true);
        assert!(s.contains("rules firing now"), "{w}x{h}\n{s}");
        assert!(
            !s.contains("inputs shown"),
            "{w}x{h}: every input shown\n{s}"
        );
    }
    assert!(last >= 8, "200 x 60 gives each input {last} rows");
}

#[test]
fn snapshots_at_80x24_and_120x40_unzoomed() {
    let a = shipped();
    let s = screen(&a, 80, 24, Marker::Braille, true);
    for i in view(&a) {
        let grades = mf_input::grades(&i).join(" ");
        assert!(
            s.contains(&grades),
            "{}: {grades} whole at 80 x 24:\n{s}",
            i.name
        );
    }
    insta::assert_snapshot!("mfs_80x24", s);
    let big = screen(&a, 120, 40, Marker::Braille, true);
    insta::assert_snapshot!("mfs_120x40", big);
    let mut z = a;
    z.view_mut().set_zoom(true);
    insta::assert_snapshot!(
        "mfs_120x40_zoomed",
        screen(&z, 120, 40, Marker::Braille, true)
    );
}
