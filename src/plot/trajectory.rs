//! Trajectory figures (the paper's Figs. 4, 8, 9): the paths of one or more `--trace` files over
//! the time-mean concentration picture of the preset's plume (log-scaled grey), each path drawn
//! in segments coloured by the navigator's phase, with the source, the starts and a legend.

use std::path::Path;

use super::axes::Frame;
use super::input::{Column, Table, read_text};
use super::item::{Anchor, Stroke};
use super::legend::{Swatch, legend};
use super::svg::Svg;
use super::{PlotError, Result};
use crate::base::Validate;
use crate::experiment::{Preset, TRACE_COLUMNS};
use crate::nav::Phase;
use crate::sim::{Picture, PictureGrid, Weighting, World};

/// One step of a trace: what the figure needs of a trace row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracePoint {
    /// Time since the episode's start (s).
    pub t: f64,
    /// Robot position x (m).
    pub x: f64,
    /// Robot position y (m).
    pub y: f64,
    /// The navigator's phase at this step (the path's colour).
    pub phase: Phase,
}

/// A trace to draw and its legend label.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// Legend label (and the start's label when several traces share a figure).
    pub label: String,
    /// The steps in time order.
    pub points: Vec<TracePoint>,
}

/// Colours as in the paper's figures.
pub(crate) fn phase_color(p: Phase) -> &'static str {
    match p {
        Phase::Zigzag => "black",
        Phase::Surge => "#e41a1c",
        Phase::Cast => "#e6ab02",
        Phase::Bayes => "#7b3294",
        Phase::Anfis => "#00b7c7",
        Phase::Infotaxis => "#2c7bb6",
        Phase::Declared => "#1a9850",
    }
}

/// Parses trace CSV (`anfis-osl run --trace`): the `t`, `x`, `y` and `phase` columns, in any
/// order among others; `file` names it in errors.
pub fn parse_trace(text: &str, file: &str) -> Result<Vec<TracePoint>> {
    let table = Table::parse(text, file)?;
    let (ct, cx, cy, cp) = (
        // The columns `run --trace` writes (experiment::core::trace owns the format).
        table.column(TRACE_COLUMNS[0])?,
        table.column(TRACE_COLUMNS[1])?,
        table.column(TRACE_COLUMNS[2])?,
        table.column(TRACE_COLUMNS[7])?,
    );
    // The figure draws t, x, y and the phase, but a trace with a NaN or an infinity anywhere
    // is not one `run` wrote: every other numeric column present must hold a finite number
    // (or nothing, where a column may be empty: the estimate).
    let others: Vec<Column> = TRACE_COLUMNS
        .iter()
        .enumerate()
        .filter(|(k, _)| ![0, 1, 2, 7].contains(k))
        .filter_map(|(_, name)| table.optional_column(name))
        .collect();
    let mut points = Vec::with_capacity(table.rows().len());
    for row in table.rows() {
        for &c in &others {
            if !row.text(c).is_empty() {
                row.number(c)?;
            }
        }
        let name = row.text(cp);
        let phase = Phase::from_name(name).ok_or_else(|| {
            row.error(format!(
                "unknown phase `{name}` (expected zigzag, surge, cast, bayes, anfis or declared)"
            ))
        })?;
        points.push(TracePoint {
            t: row.number(ct)?,
            x: row.number(cx)?,
            y: row.number(cy)?,
            phase,
        });
    }
    if points.is_empty() {
        return Err(PlotError::Invalid {
            file: file.to_string(),
            message: "the trace has no rows".to_string(),
        });
    }
    Ok(points)
}

/// Reads a trace file.
pub fn read_trace(path: &Path) -> Result<Vec<TracePoint>> {
    parse_trace(&read_text(path)?, &path.display().to_string())
}

/// The time-mean concentration picture of the preset's plume over an `nx` x `ny` grid of the
/// search area: the world of `seed` is warmed up as for an episode, then sampled every
/// `sample_s` seconds for `span_s` seconds (the robot's search time). The plume does not depend
/// on the robot, so this is the plume the traces of that seed met.
pub fn mean_picture(
    preset: &Preset,
    seed: u64,
    span_s: f64,
    sample_s: f64,
    nx: usize,
    ny: usize,
) -> Result<Picture> {
    let checked = preset
        .clone()
        .check()
        .map_err(|errors| PlotError::World { errors })?;
    let mut world = World::new(checked.world(), seed);
    world.warm_up(preset.episode.warmup_s);
    let grid = PictureGrid::covering(&preset.area, nx.max(1), ny.max(1));
    let dt = preset.episode.dt;
    let steps = (span_s.max(0.0) / dt).round() as usize;
    let every = ((sample_s / dt).round() as usize).max(1);
    let mut mean = Picture::new(grid);
    let mut snap = Picture::new(grid);
    let mut samples = 0usize;
    for k in 0..=steps {
        if k % every == 0 {
            world.picture(&mut snap, Weighting::Concentration);
            for (m, v) in mean.values.iter_mut().zip(&snap.values) {
                *m += v;
            }
            samples += 1;
        }
        if k < steps {
            world.advance_environment();
        }
    }
    let n = samples.max(1) as f64;
    mean.values.iter_mut().for_each(|v| *v /= n);
    Ok(mean)
}

/// What [`mean_picture`] costs: the world warmed up and run for `span_s` (s), a picture of
/// `grid` x `grid` cells every `sample_s` (s), checked against the ceilings before it runs.
pub fn check_mean_picture(
    preset: &Preset,
    span_s: f64,
    sample_s: f64,
    grid: usize,
    allow: crate::base::Allow,
) -> std::result::Result<crate::base::Estimate, crate::base::TooCostly> {
    let world = preset.world_config();
    let lifetime = preset.episode.warmup_s + span_s.max(0.0);
    let samples = (span_s.max(0.0) / sample_s.max(preset.episode.dt)).floor() + 1.0;
    let g = grid.max(1) as f64;
    let pictures = samples * world.picture_s(lifetime, g, g);
    let e = world
        .cost(lifetime)
        .estimate()
        .plus(crate::base::Estimate::new(pictures, 2.0 * g * g * 8.0));
    crate::base::cost::check(
        "the trajectory's mean picture",
        e,
        || {
            format!(
                "{samples:.0} pictures (the traces' span {span_s:.0} s over --sample-s {sample_s}) of {grid} x {grid} cells (--grid), after episode.warmup_s = {} s",
                preset.episode.warmup_s
            )
        },
        allow,
    )
}

/// Grey levels of the background.
const LEVELS: usize = 24;

/// Points of a path closer than this to the last kept one are dropped (m).
const MIN_STEP_M: f64 = 0.3;

const DASHES: [Option<&str>; 4] = [None, Some("7 4"), Some("2 3"), Some("9 3 2 3")];

/// The figure of a world as it is now: its concentration picture (`n` x `n` cells of the
/// area) behind the paths of `paths` (label, rows), titled `title` (the dashboard's exported
/// frame).
pub fn draw_now(
    preset: &Preset,
    world: &World,
    paths: &[(String, &[crate::experiment::TraceRow])],
    title: &str,
    n: usize,
) -> Svg {
    let mut picture = Picture::new(PictureGrid::covering(&preset.area, n.max(1), n.max(1)));
    world.picture(&mut picture, Weighting::Concentration);
    let traces: Vec<Trace> = (paths.iter())
        .map(|(label, rows)| Trace {
            label: label.clone(),
            points: (rows.iter())
                .map(|r| TracePoint {
                    t: r.readings.t,
                    x: r.readings.position.x,
                    y: r.readings.position.y,
                    phase: r.phase,
                })
                .collect(),
        })
        .collect();
    draw(preset, &picture, &traces, Some(title))
}

/// Draws the figure: `picture` as background (usually [`mean_picture`]), then the traces.
pub fn draw(preset: &Preset, picture: &Picture, traces: &[Trace], title: Option<&str>) -> Svg {
    let a = &preset.area;
    let scale = 520.0 / a.width().max(a.height());
    let (left, top) = (62.0, if title.is_some() { 34.0 } else { 16.0 });
    let frame = Frame {
        left,
        top,
        width: a.width() * scale,
        height: a.height() * scale,
        x0: a.x_min,
        x1: a.x_max,
        y0: a.y_min,
        y1: a.y_max,
    };
    let mut svg = Svg::new(left + frame.width + 220.0, top + frame.height + 52.0);
    if let Some(t) = title {
        svg.text(left + frame.width / 2.0, 20.0, 14.0, Anchor::Middle, t);
    }
    background(&mut svg, &frame, picture);

    // Source: the success circle and a dot.
    let (sx, sy) = frame.point(preset.source.position.x, preset.source.position.y);
    let r = preset.episode.success_radius_m * scale;
    svg.circle(sx, sy, r, "none", Some(Stroke::solid("#1a9850", 1.0)));
    svg.circle(sx, sy, 3.5, "#1a9850", None);

    let mut phases_seen: Vec<Phase> = Vec::new();
    for (k, trace) in traces.iter().enumerate() {
        let dash = DASHES[k % DASHES.len()];
        svg.group("trace", &[("data-label", &trace.label)], |svg| {
            for (phase, pts) in segments(&trace.points) {
                if !phases_seen.contains(&phase) {
                    phases_seen.push(phase);
                }
                let px: Vec<(f64, f64)> = pts.iter().map(|&(x, y)| frame.point(x, y)).collect();
                svg.polyline(
                    &px,
                    Stroke {
                        color: phase_color(phase),
                        width: 1.6,
                        dash,
                    },
                );
            }
        });
        if let Some(p0) = trace.points.first() {
            let (x, y) = frame.point(p0.x, p0.y);
            svg.circle(x, y, 4.0, "white", Some(Stroke::solid("black", 1.2)));
            if traces.len() > 1 {
                svg.text(x + 6.0, y - 6.0, 11.0, Anchor::Start, &trace.label);
            }
        }
    }
    frame.axes(&mut svg, "x (m)", "y (m)");

    let mut entries: Vec<(Swatch, String)> = phases_seen
        .iter()
        .map(|&p| {
            (
                Swatch::Line(Stroke::solid(phase_color(p), 2.0)),
                p.name().to_string(),
            )
        })
        .collect();
    entries.push((Swatch::Dot("#1a9850"), "source".to_string()));
    entries.push((Swatch::Ring("black"), "start".to_string()));
    entries.push((
        Swatch::Box("#8c8c8c"),
        "mean concentration (log)".to_string(),
    ));
    if traces.len() > 1 {
        for (k, t) in traces.iter().enumerate() {
            let s = Stroke {
                color: "#444444",
                width: 1.6,
                dash: DASHES[k % DASHES.len()],
            };
            entries.push((Swatch::Line(s), t.label.clone()));
        }
    }
    legend(&mut svg, left + frame.width + 12.0, top, &entries);
    svg
}

/// Splits a path into runs of one phase, each run starting where the previous one ended (so the
/// drawn path is continuous), thinned to points at least [`MIN_STEP_M`] apart.
pub(crate) fn segments(points: &[TracePoint]) -> Vec<(Phase, Vec<(f64, f64)>)> {
    let mut out: Vec<(Phase, Vec<(f64, f64)>)> = Vec::new();
    for (k, p) in points.iter().enumerate() {
        let last_of_run = points.get(k + 1).is_none_or(|n| n.phase != p.phase);
        match out.last_mut() {
            Some((phase, pts)) if *phase == p.phase => {
                let far = pts
                    .last()
                    .is_none_or(|&(x, y)| (p.x - x).hypot(p.y - y) >= MIN_STEP_M);
                if far || last_of_run {
                    pts.push((p.x, p.y));
                }
            }
            prev => {
                let mut pts = Vec::new();
                if let Some((_, before)) = prev
                    && let Some(&end) = before.last()
                {
                    pts.push(end);
                }
                pts.push((p.x, p.y));
                out.push((p.phase, pts));
            }
        }
    }
    out
}

/// The picture as grey cells on a log scale from max / 1000 (white) to max (dark grey); each
/// row's runs of equal level are one rectangle, so the SVG stays small.
fn background(svg: &mut Svg, frame: &Frame, picture: &Picture) {
    let g = picture.grid;
    let max = picture.max();
    if !(max > 0.0 && max.is_finite()) {
        return;
    }
    let floor = max * 1e-3;
    let span = (max / floor).ln();
    let level = |v: f64| -> usize {
        if v <= floor {
            0
        } else {
            (((v / floor).ln() / span * LEVELS as f64).ceil() as usize).clamp(1, LEVELS)
        }
    };
    let (cw, ch) = (g.cell_w(), g.cell_h());
    // Crisp edges: anti-aliased cell borders would show as seams between the cells.
    svg.group("plume", &[("shape-rendering", "crispEdges")], |svg| {
        for j in 0..g.ny {
            let mut i = 0;
            while i < g.nx {
                let l = level(picture.at(i, j));
                let mut end = i + 1;
                while end < g.nx && level(picture.at(end, j)) == l {
                    end += 1;
                }
                if l > 0 {
                    let grey = 245 - (l * 190 / LEVELS) as u32;
                    let x0 = frame.px(g.x_min + i as f64 * cw);
                    let x1 = frame.px(g.x_min + end as f64 * cw);
                    let y_top = frame.py(g.y_min + (j + 1) as f64 * ch);
                    let y_bot = frame.py(g.y_min + j as f64 * ch);
                    svg.rect(
                        x0,
                        y_top,
                        x1 - x0,
                        y_bot - y_top,
                        &format!("#{grey:02x}{grey:02x}{grey:02x}"),
                    );
                }
                i = end;
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRACE: &str = "t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y
0.0,60,-40,1.57,0,1,0,zigzag,0,,
0.1,60,-39,1.57,0,1,0,zigzag,0,,
0.2,60,-38,1.57,0.5,1,0,surge,0,,
0.3,59,-38,3.14,0.5,1,0,surge,0,,
0.4,58,-38,3.14,0,1,0,cast,0,,
0.5,58,-37,1.57,0,1,0,cast,0,,
0.6,57,-37,3.14,0.4,1,0,surge,0,,
0.7,56,-37,3.14,0.4,1,0,declared,0,56,-37
";

    #[test]
    fn trace_parses_with_phases() {
        let pts = parse_trace(TRACE, "t.csv").unwrap();
        assert_eq!(pts.len(), 8);
        assert_eq!(pts[2].phase, Phase::Surge);
        assert_eq!(pts[7].phase, Phase::Declared);
        let segs = segments(&pts);
        let phases: Vec<Phase> = segs.iter().map(|s| s.0).collect();
        assert_eq!(
            phases,
            [
                Phase::Zigzag,
                Phase::Surge,
                Phase::Cast,
                Phase::Surge,
                Phase::Declared
            ]
        );
        // Each run starts where the previous ended: the drawn path is continuous.
        for w in segs.windows(2) {
            assert_eq!(w[0].1.last(), w[1].1.first());
        }
    }
}
