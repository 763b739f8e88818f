//! The plume field: the concentration picture (splatted puffs) on a log scale in braille,
//! half-block or block characters, wind arrows on a coarse grid, the Bayesian map as a
//! background overlay, the path coloured by phase, the source, the robot and axes in metres;
//! the title names the preset, the navigator and the seed, the bottom border is the legend.

use crate::sim::{Picture, PictureGrid, Point2, Weighting};
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use super::dots::braille_bit;
use crate::experiment::{NavigatorKind, TraceRow};
use crate::nav::{MapView, Phase};
use crate::sim::World;
use crate::tui::app::App;
use crate::tui::theme::{LEVELS, Marker, Theme};

/// What the field draws: a world, the path so far and what the navigator shows of itself.
/// The dashboard draws its episode ([`Scene::of_app`]); the Python environment's `"ansi"`
/// rendering draws its own.
pub struct Scene<'a> {
    /// The panel's title.
    pub title: String,
    /// The phases the legend lists (the navigator's, [`NavigatorKind::phases`]).
    pub phases: &'a [Phase],
    /// Whether the legend names the estimate's mark (every navigator's that draws one).
    pub estimate_legend: bool,
    /// The world.
    pub world: &'a World,
    /// The path so far, each step in its phase.
    pub trace: &'a [TraceRow],
    /// The navigator's map, drawn as the background.
    pub map: Option<MapView<'a>>,
    /// The navigator's source estimate (m).
    pub estimate: Option<Point2<f64>>,
    /// Where the robot is drawn (m): the world's robot, or a replayed trace's position.
    pub robot: Point2<f64>,
    /// Other robots in the same world (a replay of several traces), drawn after the first.
    pub others: Vec<Racer<'a>>,
}

/// Another robot in a scene: its path and position, drawn in racer colour `k`
/// (`Theme::racer`; numbered `k + 2` without colour).
#[derive(Debug, Clone, Copy)]
pub struct Racer<'a> {
    /// Its path so far.
    pub trace: &'a [TraceRow],
    /// Where it is (m).
    pub robot: Point2<f64>,
    /// Its place among the others (0 for the second robot).
    pub k: usize,
}

impl<'a> Scene<'a> {
    /// The dashboard's episode.
    pub fn of_app(app: &'a App) -> Self {
        let ep = app.episode().get();
        let nav = app.episode().nav();
        // The plume as far as the race has run (a rival may run on after the episode ended).
        let world = app.episode().world();
        // A recorded plume says so: the field is the movie's frame, not the simulator's.
        let plume = match world.environment().movie() {
            Some(_) => "recorded plume",
            None => "plume",
        };
        let rivals = app.episode().race().rivals();
        let others = (rivals.iter().enumerate())
            .map(|(k, r)| Racer {
                trace: r.episode().trace(),
                robot: r.episode().world().robot().position,
                k,
            })
            .collect();
        // A race names its size, not every navigator (the status lists them).
        let who = match rivals.len() {
            0 => nav.to_string(),
            n => format!("race of {}", n + 1),
        };
        Scene {
            title: format!(
                "{plume} · {} · {who} · seed {}",
                app.preset().name(),
                app.episode().seed()
            ),
            phases: nav.phases(),
            // Bayes and infotaxis always draw one once searching; the others (an ANFIS
            // navigator's finder) when they have one.
            estimate_legend: matches!(nav, NavigatorKind::Bayes | NavigatorKind::Infotaxis)
                || ep.navigator().estimate().is_some(),
            world,
            trace: ep.trace(),
            map: if app.view().show_map() {
                ep.navigator().map()
            } else {
                None
            },
            estimate: ep.navigator().estimate(),
            robot: ep.world().robot().position,
            others,
        }
    }
}

/// Wind arrows across and down the field.
const ARROWS_X: usize = 8;
const ARROWS_Y: usize = 6;
/// Columns kept for the y labels.
const Y_LABEL_W: u16 = 5;

/// The reusable picture buffer (one splat per frame, no allocation once sized).
#[derive(Default)]
pub struct FieldScratch {
    picture: Option<Picture>,
}

/// Intensity level 0..=LEVELS of a concentration: half-decade steps, level 5 starting at the
/// detection threshold (so levels 5 and 6 are what the sensor detects).
fn level(v: f64, bounds: &[f64; LEVELS]) -> usize {
    bounds.iter().take_while(|&&b| v >= b).count()
}

fn level_bounds(threshold: f64) -> [f64; LEVELS] {
    let t = threshold.max(1e-12);
    let s = 10f64.sqrt();
    [t / 100.0, t / (10.0 * s), t / 10.0, t / s, t, t * s]
}

/// How many times the average cell a map's cell must hold to be shaded at levels 1, 2, 3.
const MAP_TIMES: [f64; 3] = [2.0, 8.0, 32.0];

/// The average of a map's values (what every cell of a uniform map holds), when it is a
/// positive finite number.
fn map_mean(values: &[f64]) -> Option<f64> {
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    (mean.is_finite() && mean > 0.0).then_some(mean)
}

/// The shade (0 none .. 3) of a map's value `v` against the map's average.
fn map_level(v: f64, mean: f64) -> usize {
    MAP_TIMES.iter().take_while(|&&t| v >= t * mean).count()
}

/// Dots of a braille cell lit from `level`: an ordered dither, so faint plume is sparse.
const DITHER: [[usize; 2]; 4] = [[1, 4], [5, 2], [3, 6], [6, 3]];

fn arrow(u: f64, v: f64) -> char {
    const ARROWS: [char; 8] = ['→', '↗', '↑', '↖', '←', '↙', '↓', '↘'];
    let a = v.atan2(u);
    let k = (a / std::f64::consts::FRAC_PI_4).round() as i64;
    ARROWS[k.rem_euclid(8) as usize]
}

fn shade(level: usize) -> char {
    match level {
        0 => ' ',
        1 | 2 => '░',
        3 | 4 => '▒',
        5 => '▓',
        _ => '█',
    }
}

/// The legend: the symbols, and the path's colours (letters without colour) in the phases
/// of the running navigator ([`NavigatorKind::phases`], so a new navigator needs nothing here).
/// Where the full words do not fit in `room` columns, shorter ones are used (`src`, `est`),
/// then the phases' first four letters, so nothing is cut at 80 columns.
/// The colour scales: the plume's levels (half decades, `|` at the detection threshold:
/// what is right of it the sensor detects) and, with a map drawn, the map's shades (2, 8 and
/// 32 times the average cell). Only with colour: without, levels are dot densities.
fn scales(theme: &Theme, map: bool) -> Vec<Span<'static>> {
    let mut spans = vec![Span::raw("ρ")];
    for l in 1..=LEVELS {
        if l == LEVELS - 1 {
            spans.push(Span::raw("|"));
        }
        spans.push(Span::styled("■", Style::new().fg(theme.plume[l])));
    }
    spans.push(Span::raw(" "));
    if map {
        spans.push(Span::raw("p"));
        for k in 1..theme.map.len() {
            spans.push(Span::styled(" ", Style::new().bg(theme.map[k])));
        }
        spans.push(Span::raw(" "));
    }
    spans
}

/// The bottom border: markers, the phases' path colours, the estimate, then the colour
/// scales; where the room is short, words shorten first, then the scales go (the map's
/// first).
fn legend(
    theme: &Theme,
    phases: &[Phase],
    estimate: bool,
    map: bool,
    room: usize,
) -> Line<'static> {
    let build = |short: bool, phase_len: usize, scale: Option<bool>| {
        let mut spans = vec![
            Span::styled(" ◎", theme.source),
            Span::raw(if short { " src " } else { " source " }),
            Span::styled("●", theme.robot),
            Span::raw(" robot "),
        ];
        // Without colour the path is the phase's letter: `z=zigzag`.
        let eq = if theme.color { "" } else { "=" };
        for &ph in phases {
            spans.push(Span::styled(
                theme.phase_char(ph).to_string(),
                theme.phase(ph),
            ));
            let name: String = ph.name().chars().take(phase_len).collect();
            spans.push(Span::raw(format!("{eq}{name} ")));
        }
        if estimate {
            spans.push(Span::styled("×", theme.estimate));
            spans.push(Span::raw(if short { " est " } else { " estimate " }));
        }
        if let Some(map) = scale.filter(|_| theme.color) {
            spans.extend(scales(theme, map));
        }
        Line::from(spans)
    };
    let forms = [(false, usize::MAX), (true, usize::MAX), (true, 4)];
    let kept: &[Option<bool>] = if map {
        &[Some(true), Some(false), None]
    } else {
        &[Some(false), None]
    };
    kept.iter()
        .copied()
        .flat_map(|s| forms.map(|(short, len)| (short, len, s)))
        .map(|(short, len, s)| build(short, len, s))
        .find(|l| l.width() <= room)
        .unwrap_or_else(|| build(true, 4, None))
}

/// Draws the field panel into `area`.
pub fn render(
    scene: &Scene<'_>,
    theme: &Theme,
    marker: Marker,
    scratch: &mut FieldScratch,
    area: Rect,
    buf: &mut Buffer,
    focused: bool,
) {
    // The title's room: the width less the corners, the spaces around it and the focus mark.
    let room = usize::from(area.width).saturating_sub(4 + usize::from(focused));
    let title = super::title::fit(&scene.title, room);
    // The legend's room: the width less the two corners.
    let legend_room = usize::from(area.width).saturating_sub(2);
    let block = super::block(title, focused, theme).title_bottom(legend(
        theme,
        scene.phases,
        scene.estimate_legend,
        scene.map.is_some(),
        legend_room,
    ));
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.width <= Y_LABEL_W + 2 || inner.height < 3 {
        return;
    }
    let plot = Rect {
        x: inner.x + Y_LABEL_W,
        y: inner.y,
        width: inner.width - Y_LABEL_W,
        height: inner.height - 1,
    };
    let world = scene.world;
    let a = &world.config().area;
    let (sx, sy) = match marker {
        Marker::Braille => (2, 4),
        Marker::HalfBlock => (1, 2),
        Marker::Block => (1, 1),
    };
    let grid = PictureGrid::covering(a, plot.width as usize * sx, plot.height as usize * sy);
    let pic = match &mut scratch.picture {
        Some(p) if p.grid == grid => p,
        slot => slot.insert(Picture::new(grid)),
    };
    world.picture(pic, Weighting::Concentration);
    let bounds = level_bounds(world.config().sensor.threshold);
    // Level of sub-pixel (px, py), py = 0 at the top of the plot.
    let lv = |px: usize, py: usize| -> usize {
        let j = grid.ny - 1 - py;
        level(pic.values[j * grid.nx + px], &bounds)
    };

    // Map overlay: the background of each cell by how many times the average cell it holds
    // (MAP_TIMES), so a uniform map (the prior before a detection), or one that has only ruled
    // out the cells searched, shades nothing and the plume under it stays visible.
    let map = scene.map;
    let average = map.and_then(|m| map_mean(m.values));
    let to_world = |cx: u16, cy: u16| -> Point2<f64> {
        let x = a.x_min + (cx as f64 + 0.5) / plot.width as f64 * a.width();
        let y = a.y_max - (cy as f64 + 0.5) / plot.height as f64 * a.height();
        Point2::new(x, y)
    };

    for cy in 0..plot.height {
        for cx in 0..plot.width {
            let (px, py) = (cx as usize * sx, cy as usize * sy);
            let Some(cell) = buf.cell_mut((plot.x + cx, plot.y + cy)) else {
                continue;
            };
            match marker {
                Marker::Braille => {
                    let (mut bits, mut top) = (0u8, 0);
                    for (dy, row) in DITHER.iter().enumerate() {
                        for (dx, &need) in row.iter().enumerate() {
                            let l = lv(px + dx, py + dy);
                            top = top.max(l);
                            if l >= need {
                                bits |= braille_bit(dx, dy);
                            }
                        }
                    }
                    if bits != 0 {
                        let ch = char::from_u32(0x2800 + bits as u32).unwrap_or(' ');
                        cell.set_char(ch).set_fg(theme.plume[top]);
                    }
                }
                Marker::HalfBlock => {
                    let (t, b) = (lv(px, py), lv(px, py + 1));
                    if t + b > 0 {
                        if theme.color {
                            cell.set_char('▀')
                                .set_fg(theme.plume[t])
                                .set_bg(theme.plume[b]);
                        } else {
                            cell.set_char(shade(t.max(b)));
                        }
                    }
                }
                Marker::Block => {
                    let l = lv(px, py);
                    if l > 0 {
                        cell.set_char(shade(l)).set_fg(theme.plume[l]);
                    }
                }
            }
            if let (Some(m), Some(mean)) = (map, average) {
                let (p, g) = (to_world(cx, cy), &m.grid);
                let i = ((p.x - g.x_min) / (g.x_max - g.x_min) * g.nx as f64) as usize;
                let j = ((p.y - g.y_min) / (g.y_max - g.y_min) * g.ny as f64) as usize;
                if let Some(&v) = m
                    .values
                    .get(j.min(g.ny.saturating_sub(1)) * g.nx + i.min(g.nx.saturating_sub(1)))
                {
                    let k = map_level(v, mean);
                    if k > 0 {
                        if theme.color {
                            cell.set_bg(theme.map[k]);
                        } else if k == 3 && cell.symbol() == " " {
                            cell.set_char('+');
                        }
                    }
                }
            }
        }
    }

    // Wind arrows where the plume leaves room.
    for j in 0..ARROWS_Y {
        for i in 0..ARROWS_X {
            let cx = ((i as f64 + 0.5) / ARROWS_X as f64 * plot.width as f64) as u16;
            let cy = ((j as f64 + 0.5) / ARROWS_Y as f64 * plot.height as f64) as u16;
            let w = world.wind().at(&to_world(cx, cy));
            if let Some(cell) = buf.cell_mut((plot.x + cx, plot.y + cy))
                && cell.symbol() == " "
            {
                cell.set_char(arrow(w.x, w.y)).set_style(theme.wind);
            }
        }
    }

    let to_cell = |p: &Point2<f64>| -> Option<(u16, u16)> {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let fx = (p.x - a.x_min) / a.width();
        let fy = (a.y_max - p.y) / a.height();
        if !(0.0..=1.0).contains(&fx) || !(0.0..=1.0).contains(&fy) {
            return None;
        }
        let cx = ((fx * plot.width as f64) as u16).min(plot.width - 1);
        let cy = ((fy * plot.height as f64) as u16).min(plot.height - 1);
        Some((plot.x + cx, plot.y + cy))
    };
    let mut put = |p: &Point2<f64>, ch: char, style: Style| {
        if let Some(pos) = to_cell(p)
            && let Some(cell) = buf.cell_mut(pos)
        {
            // (Without the map's background, so a marker never sits colour on colour.)
            cell.set_char(ch).set_bg(Color::Reset).set_style(style);
        }
    };
    for row in scene.trace {
        put(
            &row.readings.position,
            theme.phase_char(row.phase),
            theme.phase(row.phase),
        );
    }
    if let Some(est) = scene.estimate {
        put(&est, '×', theme.estimate);
    }
    for r in &scene.others {
        let style = theme.racer(r.k);
        for row in r.trace {
            put(&row.readings.position, theme.phase_char(row.phase), style);
        }
    }
    put(&world.config().source.position, '◎', theme.source);
    for r in &scene.others {
        put(&r.robot, theme.racer_char(r.k), theme.racer(r.k));
    }
    put(&scene.robot, '●', theme.robot);

    axes(
        theme,
        inner,
        plot,
        (a.x_min, a.x_max),
        (a.y_min, a.y_max),
        buf,
    );
}

fn axes(theme: &Theme, inner: Rect, plot: Rect, xr: (f64, f64), yr: (f64, f64), buf: &mut Buffer) {
    let rows = [0, plot.height / 2, plot.height - 1];
    for (k, &row) in rows.iter().enumerate() {
        let v = yr.1 - (yr.1 - yr.0) * [0.0, 0.5, 1.0][k];
        let label = format!("{v:>4.0}");
        buf.set_stringn(
            inner.x,
            plot.y + row,
            &label,
            Y_LABEL_W as usize - 1,
            theme.axis,
        );
    }
    let y = plot.y + plot.height;
    let ticks = if plot.width >= 40 { 5 } else { 3 };
    for k in 0..ticks {
        let f = k as f64 / (ticks - 1) as f64;
        let v = xr.0 + (xr.1 - xr.0) * f;
        let label = if k == ticks - 1 {
            format!("{v:.0} m")
        } else {
            format!("{v:.0}")
        };
        let col = (f * (plot.width - 1) as f64) as u16;
        let x = (plot.x + col).saturating_sub(if k == 0 { 0 } else { label.len() as u16 / 2 });
        let x = x.min((plot.x + plot.width).saturating_sub(label.len() as u16));
        buf.set_stringn(x, y, &label, label.len(), theme.axis);
    }
    buf.set_stringn(inner.x, y, "m", 1, theme.axis);
}
