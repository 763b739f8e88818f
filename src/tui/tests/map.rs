//! The navigators' maps over the plume panel: a cell is shaded by how many times the average
//! cell it holds, so a uniform map (the prior before a detection), or one that has only ruled
//! out the cells searched, shades nothing and the plume stays visible; the source and the
//! robot never sit on the map's colour.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Color;

use crate::nav::MapView;
use crate::sim::{PictureGrid, Point2};
use crate::tui::render::field::{FieldScratch, Scene, render};
use crate::tui::theme::{Colors, Marker, Theme};

use super::render::app;

const W: u16 = 80;
const H: u16 = 24;
/// The map's cells.
const NX: usize = 40;
const NY: usize = 30;

/// The plume panel of the default preset's warmed-up world with the map `f(centre, source,
/// robot)` on a 40 x 30 grid over the area, in the 16-colour theme.
fn draw(f: impl Fn(Point2<f64>, Point2<f64>, Point2<f64>) -> f64) -> (Buffer, Theme) {
    let a = app(300);
    let world = a.episode().get().world();
    let area = &world.config().area;
    let grid = PictureGrid::covering(area, NX, NY);
    let (source, robot) = (world.config().source.position, world.robot().position);
    let values: Vec<f64> = (0..NX * NY)
        .map(|k| {
            let (i, j) = (k % NX, k / NX);
            let x = area.x_min + (i as f64 + 0.5) / NX as f64 * area.width();
            let y = area.y_min + (j as f64 + 0.5) / NY as f64 * area.height();
            f(Point2::new(x, y), source, robot)
        })
        .collect();
    let theme = Theme::new(Colors::Ansi16);
    let scene = Scene {
        title: "plume · test".into(),
        phases: &[],
        estimate_legend: false,
        world,
        trace: &[],
        map: Some(MapView {
            grid,
            values: &values,
        }),
        estimate: None,
        robot,
        others: Vec::new(),
    };
    let area = Rect::new(0, 0, W, H);
    let mut buf = Buffer::empty(area);
    let mut scratch = FieldScratch::default();
    render(
        &scene,
        &theme,
        Marker::Braille,
        &mut scratch,
        area,
        &mut buf,
        false,
    );
    (buf, theme)
}

/// Cells of the field shaded by the map (the bottom border, whose scale shows the shades,
/// left out).
fn shaded(buf: &Buffer, theme: &Theme) -> usize {
    let a = buf.area;
    (a.y..a.y + a.height - 1)
        .flat_map(|y| (a.x..a.x + a.width).map(move |x| (x, y)))
        .filter_map(|p| buf.cell(p))
        .filter(|c| theme.map[1..].contains(&c.bg))
        .count()
}

fn plume_cells(buf: &Buffer) -> usize {
    buf.content()
        .iter()
        .filter(|c| {
            c.symbol()
                .chars()
                .any(|ch| ('\u{2801}'..='\u{28ff}').contains(&ch))
        })
        .count()
}

fn cell_of<'a>(buf: &'a Buffer, symbol: &str) -> &'a ratatui::buffer::Cell {
    buf.content()
        .iter()
        .find(|c| c.symbol() == symbol)
        .unwrap_or_else(|| panic!("no {symbol} drawn"))
}

#[test]
fn a_uniform_map_shades_nothing_and_the_plume_shows() {
    let (buf, theme) = draw(|_, _, _| 1.0 / 1200.0);
    assert_eq!(shaded(&buf, &theme), 0, "a uniform prior is not painted");
    assert!(plume_cells(&buf) > 20, "the plume is drawn under it");
}

#[test]
fn a_map_that_only_ruled_out_the_cells_searched_shades_nothing() {
    // The Bayesian map before a detection: the cells near the path ruled out, the rest
    // (slightly above the average) all alike; relative to its range this was solid.
    let (buf, theme) = draw(|p, _, r| if (p - r).norm() < 15.0 { 0.0 } else { 1.0 });
    assert_eq!(
        shaded(&buf, &theme),
        0,
        "nothing stands out, nothing is painted"
    );
}

#[test]
fn a_concentrated_map_is_shaded_where_it_is_likely_and_nowhere_else() {
    // Twenty times as likely within 10 m of the source: a few dozen cells of the plot.
    let near = |p: Point2<f64>, s: Point2<f64>| (p - s).norm() < 10.0;
    let (buf, theme) = draw(|p, s, _| if near(p, s) { 20.0 } else { 1.0 });
    let n = shaded(&buf, &theme);
    let cells = usize::from(W - 2 - 5) * usize::from(H - 3);
    assert!(n > 10, "the likely cells are shaded: {n}");
    assert!(n < cells / 5, "the rest is not: {n} of {cells}");
    let east = buf.cell((W - 4, 3)).map(|c| c.bg);
    assert!(
        !east.is_some_and(|bg| theme.map[1..].contains(&bg)),
        "far from the source nothing is shaded"
    );
}

#[test]
fn the_source_and_the_robot_keep_their_own_background_on_the_map() {
    // The map peaks at the source and at the robot, so their cells are at the top shade.
    let (buf, theme) = draw(|p, s, r| {
        if (p - s).norm() < 8.0 || (p - r).norm() < 8.0 {
            1000.0
        } else {
            1.0
        }
    });
    assert!(shaded(&buf, &theme) > 10, "the map is drawn");
    for mark in ["◎", "●"] {
        let c = cell_of(&buf, mark);
        assert_eq!(
            c.bg,
            Color::Reset,
            "{mark} is not drawn on the map's colour"
        );
        assert_ne!(c.fg, c.bg, "{mark} is visible");
    }
}

#[test]
fn the_legend_names_the_estimate_for_every_navigator_that_draws_one() {
    use crate::experiment::NavigatorKind;
    for (kind, named) in [
        (NavigatorKind::Bayes, true),
        (NavigatorKind::Infotaxis, true),
        (NavigatorKind::Zigzag, false),
    ] {
        let mut a = super::common::app();
        a.episode_mut().choose(kind);
        a.reset();
        a.advance(5);
        let scene = Scene::of_app(&a);
        assert_eq!(scene.estimate_legend, named, "{kind}");
        // Whatever draws an estimate names it.
        assert!(scene.estimate.is_none() || scene.estimate_legend, "{kind}");
        // At 80 x 24 the legend is whole: shorter words rather than a cut one.
        let s = super::render::screen(&a, 80, 24, Marker::Braille, false);
        let bottom = s.lines().find(|l| l.contains("robot")).unwrap_or_default();
        let legend = bottom.split('┘').next().unwrap_or_default();
        assert!(legend.contains(&format!("{kind} ")), "{kind}: {legend}");
        if named {
            let word = legend.rsplit('×').next().unwrap_or_default();
            let word = word.trim_end_matches('─');
            assert!(word == " est " || word == " estimate ", "{kind}: {legend}");
        }
    }
}

/// The legend's colour scales: the plume's levels with the detection mark, and the map's
/// shades where a map is drawn (from 120 columns); words shorten before a scale goes.
#[test]
fn the_legend_shows_the_colour_scales_that_fit() {
    use crate::experiment::NavigatorKind;
    for (kind, map) in [(NavigatorKind::Bayes, true), (NavigatorKind::Moth, false)] {
        let mut a = super::common::app();
        a.episode_mut().choose(kind);
        a.reset();
        a.advance(5);
        for (w, h) in [(80, 24), (120, 40)] {
            let s = super::render::screen(&a, w, h, Marker::Braille, true);
            let bottom = s.lines().find(|l| l.contains("robot")).unwrap_or_default();
            let legend = bottom.split('┘').next().unwrap_or_default();
            assert!(legend.contains("ρ■■■■|■■"), "{kind} {w}x{h}: {legend}");
            // (At 80 x 24 the map's scale does not fit beside the rest: it goes first.)
            if w > 80 {
                assert_eq!(legend.contains(" p   "), map, "{kind} {w}x{h}: {legend}");
            }
            assert!(legend.contains("zigzag "), "{kind} {w}x{h}: {legend}");
        }
        // Without colour the plume is dot density: no colour scale.
        let plain = super::render::screen(&a, 80, 24, Marker::Braille, false);
        assert!(!plain.contains('ρ'), "{plain}");
    }
}
