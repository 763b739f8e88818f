//! The environment's pictures: `"rgb_array"` is the figure layer's trajectory figure (the
//! plume now, the path, the source and its success circle) as pixels; `"ansi"` is the
//! dashboard's field panel as text.

use anfis_osl::base::Checked;
use anfis_osl::experiment::{Episode, Preset};
use anfis_osl::nav::Phase;
use anfis_osl::plot::trajectory::{Trace, TracePoint, draw};
use anfis_osl::sim::{Picture, PictureGrid, Weighting};
use numpy::PyArray3;
use numpy::ndarray::Array3;
use pyo3::prelude::*;

use crate::error::{IntoPy, value_error};

/// Background cells of the RGB picture along its longer side.
const CELLS: usize = 120;

/// The episode's world drawn as an RGB image (height x width x 3).
pub fn rgb<'py>(
    py: Python<'py>,
    preset: &Checked<Preset>,
    ep: &Episode,
) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let world = ep.world();
    let a = &world.config().area;
    let (nx, ny) = if a.width() >= a.height() {
        (
            CELLS,
            ((CELLS as f64 * a.height() / a.width()).round() as usize).max(1),
        )
    } else {
        (
            ((CELLS as f64 * a.width() / a.height()).round() as usize).max(1),
            CELLS,
        )
    };
    let mut picture = Picture::new(PictureGrid::covering(a, nx, ny));
    world.picture(&mut picture, Weighting::Concentration);
    // The figure of the world's own preset (a moved source is drawn where it is).
    let mut shown: Preset = (**preset).clone();
    shown.source = world.config().source.clone();
    let mut points: Vec<TracePoint> = ep
        .trace()
        .iter()
        .map(|r| TracePoint {
            t: r.readings.t,
            x: r.readings.position.x,
            y: r.readings.position.y,
            phase: r.phase,
        })
        .collect();
    let now = ep.readings();
    points.push(TracePoint {
        t: now.t,
        x: now.position.x,
        y: now.position.y,
        phase: Phase::Zigzag,
    });
    let trace = Trace {
        label: "agent".into(),
        points,
    };
    let title = format!("t = {:.1} s", now.t);
    let svg = draw(&shown, &picture, &[trace], Some(&title));
    let (w, h, pixels) = anfis_osl::plot::rgb(&svg).py()?;
    let image =
        Array3::from_shape_vec((h, w, 3), pixels).map_err(|e| value_error(e.to_string()))?;
    Ok(PyArray3::from_owned_array(py, image))
}

/// The episode's world as the dashboard's field panel, `width` x `height` characters.
pub fn text(name: &str, ep: &Episode, width: u16, height: u16) -> Result<String, TextSizeError> {
    if !(20..=1000).contains(&width) || !(8..=1000).contains(&height) {
        return Err(TextSizeError { width, height });
    }
    let scene = anfis_osl::tui::Scene {
        title: format!(
            "plume · {name} · seed {} · t {:.1} s",
            ep.result().seed,
            ep.readings().t
        ),
        phases: &[],
        estimate_legend: false,
        world: ep.world(),
        trace: ep.trace(),
        map: None,
        estimate: None,
        robot: ep.world().robot().position,
        others: Vec::new(),
    };
    Ok(anfis_osl::tui::field_text(&scene, width, height))
}

/// A text picture of a size that cannot be drawn.
#[derive(Debug)]
pub struct TextSizeError {
    width: u16,
    height: u16,
}

impl std::fmt::Display for TextSizeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "a text picture of {} x {} characters: expected 20 to 1000 columns and 8 to 1000 rows",
            self.width, self.height
        )
    }
}

impl std::error::Error for TextSizeError {}
