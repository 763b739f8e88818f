//! Source placement: a preset with its source moved (`--source X,Y`), and seeded random
//! layouts, where each seed draws the source, the robot's start and optionally the mean wind
//! from a documented region, so that training and evaluation can range over layouts no search
//! shares.
//!
//! A layout ([`LayoutConfig`], the preset's `layout` section) is drawn per episode seed from
//! its own random stream ([`Stream::Layout`](crate::base::Stream)), independent of the wind and plume
//! streams: the same seed gives the same layout whatever the navigator, and seeds 1001..
//! (training) never give the layouts of seeds 1..100 (evaluation). The draw:
//!
//! 1. the mean wind U0, if `wind_speed_m_s` / `wind_direction_deg` are given: speed and
//!    direction uniform in their ranges; the corner noise gain scales with the speed and the
//!    puffs' dispersion sigma with its square root, as in the paper's presets (turbulence
//!    intensity and spread per metre downwind kept as the preset's);
//! 2. the source uniform in `source_x` x `source_y`;
//! 3. the start `d` downwind of the source along U0 and `c` across it, `d` uniform in
//!    `downwind_m`, `|c|` uniform in `crosswind_m`, either side with equal chance;
//! 4. a draw whose source or start lies closer than `margin_m` to the area's border is
//!    rejected and steps 2-3 are drawn again (the layouts are those of the region that fit).

use nalgebra::{Point2, Vector2};
use rand::RngExt;
use serde::{Deserialize, Serialize};

use crate::base::{FieldErrors, Stream, Validate};
use crate::sim::Area;

/// Draws tried before a seed's layout falls back to the region's first fitting layout.
const TRIES: usize = 10_000;

/// Where random layouts are drawn (see the module's documentation). Ranges are `(low, high)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LayoutConfig {
    /// Range of the source's x (m).
    pub source_x: (f64, f64),
    /// Range of the source's y (m).
    pub source_y: (f64, f64),
    /// Range of the start's distance downwind of the source, along the mean wind (m).
    pub downwind_m: (f64, f64),
    /// Range of the start's distance across the mean wind from the source, either side (m).
    pub crosswind_m: (f64, f64),
    /// Source and start keep at least this far inside the area (m).
    pub margin_m: f64,
    /// Range of the mean wind speed |U0| (m/s); `None` keeps the preset's.
    pub wind_speed_m_s: Option<(f64, f64)>,
    /// Range of the mean wind's direction (deg, counter-clockwise from +x, the way the air
    /// moves); `None` keeps the preset's.
    pub wind_direction_deg: Option<(f64, f64)>,
}

impl Default for LayoutConfig {
    /// The region of the paper's layout widened: the source in the upwind half of the area,
    /// the start 30-50 m downwind and up to 40 m across (the paper's start is 40 m downwind
    /// of its source and 40 m across).
    fn default() -> Self {
        Self {
            source_x: (10.0, 50.0),
            source_y: (-30.0, 30.0),
            downwind_m: (30.0, 50.0),
            crosswind_m: (0.0, 40.0),
            margin_m: 5.0,
            wind_speed_m_s: None,
            wind_direction_deg: None,
        }
    }
}

/// One seed's layout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// The source (m).
    pub source: Point2<f64>,
    /// The robot's start (m).
    pub start: Point2<f64>,
    /// The mean wind U0 (m/s).
    pub u0: Vector2<f64>,
}

fn range_ok(e: &mut FieldErrors, path: &str, (lo, hi): (f64, f64), min: f64, max: f64) {
    e.require(
        lo.is_finite() && hi.is_finite() && min <= lo && lo <= hi && hi <= max,
        path,
        || format!("must be (low, high) with {min} <= low <= high <= {max}, got ({lo}, {hi})"),
    );
}

impl Validate for LayoutConfig {
    fn validate(&self, e: &mut FieldErrors) {
        let big = 1e4;
        range_ok(e, "source_x", self.source_x, -1e6, 1e6);
        range_ok(e, "source_y", self.source_y, -1e6, 1e6);
        range_ok(e, "downwind_m", self.downwind_m, 0.0, big);
        range_ok(e, "crosswind_m", self.crosswind_m, 0.0, big);
        let m = self.margin_m;
        e.need(
            m.is_finite() && (0.0..=big).contains(&m),
            "margin_m",
            "in [0, 1e4] m",
            m,
        );
        if let Some(s) = self.wind_speed_m_s {
            range_ok(e, "wind_speed_m_s", s, 0.01, 30.0);
        }
        if let Some(d) = self.wind_direction_deg {
            range_ok(e, "wind_direction_deg", d, -360.0, 360.0);
        }
    }
}

impl LayoutConfig {
    /// The layout of `seed` in `area` around the mean wind `u0` (m/s): see the module's
    /// documentation. A region where no draw fits gives its last draw clamped into the area
    /// (preset checks refuse such regions first: [`LayoutConfig::fits`]).
    pub fn draw(&self, area: &Area, u0: Vector2<f64>, seed: u64) -> Layout {
        let mut rng = Stream::Layout.of(seed);
        let mut uniform = |(lo, hi): (f64, f64)| lo + (hi - lo) * rng.random::<f64>();
        let u0 = if self.wind_speed_m_s.is_none() && self.wind_direction_deg.is_none() {
            u0
        } else {
            let speed = self.wind_speed_m_s.map_or(u0.norm(), &mut uniform);
            let angle = self
                .wind_direction_deg
                .map_or(u0.y.atan2(u0.x), |d| uniform(d).to_radians());
            Vector2::new(angle.cos(), angle.sin()) * speed
        };
        // Downwind along U0 (along +x when there is no wind).
        let along = if u0.norm() > 0.0 {
            u0 / u0.norm()
        } else {
            Vector2::new(1.0, 0.0)
        };
        let across = Vector2::new(-along.y, along.x);
        let inside = |p: &Point2<f64>| {
            let m = self.margin_m;
            p.x >= area.x_min + m
                && p.x <= area.x_max - m
                && p.y >= area.y_min + m
                && p.y <= area.y_max - m
        };
        let mut last = None;
        for _ in 0..TRIES {
            let source = Point2::new(uniform(self.source_x), uniform(self.source_y));
            let d = uniform(self.downwind_m);
            let c = uniform(self.crosswind_m);
            let side = if uniform((0.0, 1.0)) < 0.5 { -1.0 } else { 1.0 };
            let start = source + along * d + across * (side * c);
            if inside(&source) && inside(&start) {
                return Layout { source, start, u0 };
            }
            last = Some((source, start));
        }
        let (source, start) = last.unwrap_or((area.centre(), area.centre()));
        Layout {
            source: area.clamp(&source),
            start: area.clamp(&start),
            u0,
        }
    }

    /// Whether a draw fits the area: the first seeds' draws are tried (a region that fits
    /// nowhere, or only by rare chance, is refused before any episode runs).
    pub fn fits(&self, area: &Area, u0: Vector2<f64>) -> bool {
        (0..8).all(|seed| {
            let l = self.draw(area, u0, seed);
            let m = self.margin_m;
            let ok = |p: &Point2<f64>| {
                p.x >= area.x_min + m
                    && p.x <= area.x_max - m
                    && p.y >= area.y_min + m
                    && p.y <= area.y_max - m
            };
            ok(&l.source) && ok(&l.start)
        })
    }
}
