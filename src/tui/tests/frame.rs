//! Exported frames: the view as text and an SVG figure in `figures/`, named after the
//! preset, the navigators, the seed and the time, never replacing a file, never written
//! through a `figures` that leads elsewhere.

use std::path::Path;

use crate::tui::app::App;
use crate::tui::keymap::Keymap;
use crate::tui::{FigureWriter, FrameFigure};

use super::common::preset_with;

/// The figure writer the binary hands the dashboard (cmd/tui.rs), on a coarser picture.
fn writer() -> FigureWriter {
    use crate::plot::{trajectory, write_figure};
    FigureWriter(std::sync::Arc::new(|f: &FrameFigure<'_>, path: &Path| {
        let svg = trajectory::draw_now(f.preset, f.world, &f.paths, &f.title, 50);
        write_figure(path, &svg)
            .map(drop)
            .map_err(|e| e.to_string())
    }))
}

fn app(root: &Path) -> App {
    let mut a = App::new(preset_with(20.0, 100.0), Keymap::default()).expect("app");
    a.preset_mut().rename("short.ron".into());
    a.episode_mut()
        .choose(crate::experiment::NavigatorKind::Bayes);
    a.episode_mut().set_seed(4);
    a.set_root(root.to_path_buf());
    a.set_figure_writer(Some(writer()));
    a.set_race("moth").expect("race");
    a.advance(300);
    a
}

#[test]
fn a_frame_is_written_as_text_and_svg_named_after_what_it_shows() {
    let dir = tempfile::tempdir().unwrap();
    let a = app(dir.path());
    let said = a.export_frame((80, 24)).expect("written");
    let stem = "short-bayes-vs-moth-seed4-t30.0s";
    let (txt, svg) = (
        dir.path().join(format!("figures/{stem}.txt")),
        dir.path().join(format!("figures/{stem}.svg")),
    );
    assert!(said.contains(&txt.display().to_string()), "{said}");
    let text = std::fs::read_to_string(&txt).unwrap();
    assert_eq!(text.lines().count(), 24, "{text}");
    assert!(
        text.contains("race of 2 · seed 4") && text.contains("2 moth "),
        "{text}"
    );
    assert!(text.contains("time 30.0 s"), "{text}");
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert!(figure.contains("<svg xmlns"), "{}", &figure[..100]);
    assert!(figure.contains("short.ron · bayes vs moth · seed 4 · t = 30.0 s"));
    assert!(figure.contains("data-label=\"bayes\"") && figure.contains("data-label=\"moth\""));
    // Again at the same time: a fresh name, the first files kept.
    let again = a.export_frame((120, 40)).expect("written");
    assert!(again.contains(&format!("{stem}-2.txt")), "{again}");
    assert_eq!(std::fs::read_to_string(&txt).unwrap(), text);
    let wide = std::fs::read_to_string(dir.path().join(format!("figures/{stem}-2.txt"))).unwrap();
    assert_eq!(wide.lines().count(), 40);
    assert_eq!(
        std::fs::read_dir(dir.path().join("figures"))
            .unwrap()
            .count(),
        4
    );
}

#[test]
fn a_figures_link_leading_elsewhere_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let elsewhere = tempfile::tempdir().unwrap();
    std::os::unix::fs::symlink(elsewhere.path(), dir.path().join("figures")).unwrap();
    let a = app(dir.path());
    let e = a.export_frame((80, 24)).unwrap_err().to_string();
    assert!(e.contains("figures/ leads outside this folder"), "{e}");
    assert_eq!(std::fs::read_dir(elsewhere.path()).unwrap().count(), 0);
}

#[test]
fn without_a_figure_writer_the_text_is_written_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let mut a = app(dir.path());
    a.set_figure_writer(None);
    let said = a.export_frame((80, 24)).expect("written");
    assert!(said.contains("no SVG"), "{said}");
    assert_eq!(
        std::fs::read_dir(dir.path().join("figures"))
            .unwrap()
            .count(),
        1
    );
}
