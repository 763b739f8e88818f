//! Recording the simulator as a plume movie in plume_nav_sim's Zarr contract: after the
//! preset's warm-up, every 1/fps s, each pixel's mean concentration over its cell (the
//! puffs integrated over it, as a camera pixel integrates the light) and the wind at its
//! centre (m/s). The grid is in metres (1 grid unit = 1 m), pixels `cell` m square, origin at
//! the area's south-west corner, covering the area whole.

use std::path::{Path, PathBuf};

use nalgebra::Point2;

use crate::base::cost::{Allow, Estimate, check};
use crate::base::{Checked, FieldErrors};
use crate::experiment::core::preset::Preset;
use crate::experiment::error::ExperimentError;
use crate::sim::movie::{MovieGrid, WindLayout, ZarrWriter};
use crate::sim::{Environment, Picture, PictureGrid, Weighting};

/// The most pixels one frame may have.
pub const MAX_FRAME_PIXELS: f64 = 4e6;

/// What to record.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordSpec {
    /// Length of the movie (s), after the warm-up.
    pub seconds: f64,
    /// Frames per second (Hz); 1 / fps must be a whole number of control steps.
    pub fps: f64,
    /// Pixel size (m).
    pub cell_m: f64,
    /// Seed of the wind and plume noise.
    pub seed: u64,
}

/// What was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Recorded {
    /// The dataset.
    pub path: PathBuf,
    /// Its grid.
    pub grid: MovieGrid,
}

/// The movie's grid over `preset`'s area, and the control steps between frames; or every
/// field at fault.
pub fn plan(preset: &Preset, spec: &RecordSpec) -> Result<(MovieGrid, usize), FieldErrors> {
    let mut e = FieldErrors::new();
    e.need(
        spec.seconds.is_finite() && spec.seconds > 0.0,
        "seconds",
        "> 0 s",
        spec.seconds,
    );
    e.need(
        spec.fps.is_finite() && spec.fps > 0.0,
        "fps",
        "> 0 Hz",
        spec.fps,
    );
    e.need(
        spec.cell_m.is_finite() && spec.cell_m > 0.0,
        "cell",
        "> 0 m",
        spec.cell_m,
    );
    e.into_result(())?;
    let mut e = FieldErrors::new();
    let dt = preset.episode.dt;
    let per_frame = (1.0 / (spec.fps * dt)).round();
    e.require(
        per_frame >= 1.0 && ((1.0 / spec.fps) - per_frame * dt).abs() <= 1e-9 * per_frame.max(1.0),
        "fps",
        || {
            format!(
                "1 / fps = {} s must be a whole number of control steps (episode.dt = {dt} s)",
                1.0 / spec.fps
            )
        },
    );
    let a = &preset.area;
    let nx = (a.width() / spec.cell_m - 1e-9).ceil().max(2.0);
    let ny = (a.height() / spec.cell_m - 1e-9).ceil().max(2.0);
    e.require(nx * ny <= MAX_FRAME_PIXELS, "cell", || {
        format!("{nx} x {ny} pixels a frame, more than {MAX_FRAME_PIXELS:.0e}: use larger cells")
    });
    let frames = (spec.seconds * spec.fps).round().max(1.0);
    e.into_result(())?;
    let grid = MovieGrid {
        frames: frames as usize,
        ny: ny as usize,
        nx: nx as usize,
        fps: spec.fps,
        pixel_to_grid: (spec.cell_m, spec.cell_m),
        origin: (a.y_min, a.x_min),
    };
    Ok((grid, per_frame as usize))
}

/// Records `preset`'s world to `out` once its estimate (the world, a picture and the wind at
/// every pixel each frame, the file's bytes) is under the ceilings or `allow` lifts them;
/// `cli_args` go into the manifest.
pub fn record(
    preset: &Checked<Preset>,
    spec: &RecordSpec,
    out: &Path,
    cli_args: &[String],
    allow: Allow,
) -> Result<Recorded, ExperimentError> {
    let (grid, per_frame) =
        plan(preset, spec).map_err(|e| ExperimentError::invalid("record", e))?;
    let cfg = preset.world_config();
    let warm = preset.episode.warmup_s;
    let world = cfg.cost(warm + spec.seconds).estimate();
    let pixels = grid.frame_len() as f64;
    let frames = grid.frames as f64;
    let per = Estimate::new(
        frames
            * (cfg.picture_s(warm + spec.seconds, grid.nx as f64, grid.ny as f64) + pixels * 50e-9),
        frames * pixels * 12.0,
    );
    check(
        "the recording",
        world.plus(per),
        || {
            format!(
                "{} frames (seconds x fps) of {} x {} pixels (the area over cell)",
                grid.frames, grid.nx, grid.ny
            )
        },
        allow,
    )
    .map_err(|e| {
        let mut f = FieldErrors::new();
        f.push("seconds", e.to_string());
        ExperimentError::invalid("record", f)
    })?;
    let chunk_t = ((8 << 20) / (grid.frame_len() * 4)).max(1);
    let mut writer = ZarrWriter::create(
        out,
        grid.clone(),
        [chunk_t, grid.ny, grid.nx],
        WindLayout::Field,
        "float32",
        cli_args,
    )?;
    let mut env = Environment::new(preset.world(), spec.seed);
    env.warm_up(warm);
    let area = PictureGrid {
        x_min: grid.origin.1,
        x_max: grid.origin.1 + grid.nx as f64 * spec.cell_m,
        y_min: grid.origin.0,
        y_max: grid.origin.0 + grid.ny as f64 * spec.cell_m,
        nx: grid.nx,
        ny: grid.ny,
    };
    let mut picture = Picture::new(area);
    let (mut c, mut u, mut v) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..grid.frames {
        if k > 0 {
            for _ in 0..per_frame {
                env.advance();
            }
        }
        env.picture(&mut picture, Weighting::Concentration);
        c.clear();
        c.extend(picture.values.iter().map(|&x| x as f32));
        u.clear();
        v.clear();
        for i in 0..grid.ny {
            for j in 0..grid.nx {
                let (x, y) = grid.centre(i, j);
                let w = env.sense_wind(&Point2::new(x, y));
                u.push(w.x as f32);
                v.push(w.y as f32);
            }
        }
        writer.push(&c, Some((&u, &v)))?;
    }
    let path = writer.finish()?;
    Ok(Recorded { path, grid })
}
