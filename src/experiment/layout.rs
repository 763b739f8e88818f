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

use std::borrow::Cow;

use nalgebra::{Point2, Vector2};
use rand::RngExt;
use serde::{Deserialize, Serialize};

use super::preset::Preset;
use crate::base::{Checked, FieldErrors, Stream, Validate};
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

impl Preset {
    /// This preset with one seed's layout applied (source, start, and the wind with its
    /// noise gain and puff dispersion scaled to the drawn speed); `None` without a layout.
    pub fn layout_for_seed(&self, seed: u64) -> Option<(Layout, Preset)> {
        let cfg = self.layout.as_ref()?;
        let l = cfg.draw(&self.area, self.wind.u0, seed);
        let mut p = self.clone();
        p.source.position = l.source;
        p.robot.start = l.start;
        let ratio = l.u0.norm() / self.wind.u0.norm();
        if cfg.wind_speed_m_s.is_some() && ratio.is_finite() {
            p.noise.gain *= ratio;
            p.plume.sigma *= ratio.sqrt();
        }
        p.wind.u0 = l.u0;
        Some((l, p))
    }
}

impl Checked<Preset> {
    /// The preset an episode of `seed` runs: this one, or with the seed's layout applied
    /// (valid: the preset's check tried the layout's extremes).
    pub fn for_seed(&self, seed: u64) -> Cow<'_, Checked<Preset>> {
        match self.layout_for_seed(seed) {
            None => Cow::Borrowed(self),
            Some((_, p)) => Cow::Owned(Checked::assume_valid(p)),
        }
    }

    /// The same preset with the source at `source` (m); refused outside the area, and for a
    /// preset that draws its layout per seed.
    pub fn with_source(&self, source: Point2<f64>) -> Result<Checked<Preset>, FieldErrors> {
        refuse_with_layout(self, "source")?;
        let mut p = (**self).clone();
        p.source.position = source;
        p.check()
    }
}

/// A preset with a layout draws its source and start per seed: fixing either is refused.
pub(super) fn refuse_with_layout(p: &Preset, what: &str) -> Result<(), FieldErrors> {
    let mut e = FieldErrors::new();
    e.require(p.layout.is_none(), "layout", || {
        format!(
            "the preset draws its source and start per seed (its `layout` section): a fixed {what} does not apply"
        )
    });
    e.into_result(())
}

/// The checks of a preset's layout that need the whole preset: the draw fits the area, and
/// the fastest wind it can draw is affordable.
pub(super) fn validate_in_preset(p: &Preset, e: &mut FieldErrors) {
    let Some(cfg) = &p.layout else { return };
    e.nested("layout", cfg);
    if !e.is_empty() {
        return;
    }
    let u0 = p.wind.u0;
    if cfg.wind_speed_m_s.is_some() {
        e.require(u0.norm() > 0.0, "layout.wind_speed_m_s", || {
            "needs a preset wind.u0 other than (0, 0): the drawn wind scales its noise and dispersion"
                .to_string()
        });
    }
    e.require(cfg.fits(&p.area, u0), "layout", || {
        "no source and start of this region fit inside the area with the margin: widen the ranges or shrink margin_m"
            .to_string()
    });
    if let Some((_, hi)) = cfg.wind_speed_m_s
        && u0.norm() > 0.0
    {
        let mut fastest = p.clone();
        fastest.layout = None;
        let ratio = hi / u0.norm();
        fastest.noise.gain *= ratio;
        fastest.plume.sigma *= ratio.sqrt();
        fastest.wind.u0 = u0 * ratio;
        for f in fastest.errors() {
            e.push(
                "layout.wind_speed_m_s",
                format!("at its highest speed ({hi} m/s) the preset fails: {}", f),
            );
        }
    }
}

/// Presets with their names, as the sweeps take them.
type Named = Vec<(String, Checked<Preset>)>;

/// Every preset with every source: named `NAME source (X, Y)`, in preset-major order; `sources`
/// empty gives the presets as they are. An error names the preset and the source.
pub fn with_sources(
    presets: Vec<(String, Checked<Preset>)>,
    sources: &[Point2<f64>],
) -> Result<Named, (String, FieldErrors)> {
    if sources.is_empty() {
        return Ok(presets);
    }
    let mut out = Vec::with_capacity(presets.len() * sources.len());
    for (name, p) in presets {
        for s in sources {
            let named = format!("{name} source ({}, {})", s.x, s.y);
            match p.with_source(*s) {
                Ok(v) => out.push((named, v)),
                Err(e) => return Err((named, e)),
            }
        }
    }
    Ok(out)
}

/// Every preset with the default random layout where it has none, named `NAME (random
/// layouts)`.
pub fn with_random_layouts(
    presets: Vec<(String, Checked<Preset>)>,
) -> Result<Named, (String, FieldErrors)> {
    presets
        .into_iter()
        .map(|(name, p)| {
            if p.layout.is_some() {
                return Ok((name, p));
            }
            let mut raw = p.into_inner();
            raw.layout = Some(LayoutConfig::default());
            let named = format!("{name} (random layouts)");
            match raw.check() {
                Ok(v) => Ok((named, v)),
                Err(e) => Err((named, e)),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn preset(src: &str) -> Checked<Preset> {
        Preset::parse(src, "t.ron").unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn layouts_lie_in_the_region_downwind_and_depend_on_the_seed_only() {
        let p = preset("(wind: (u0: (1.0, 0.0)), layout: Some(()))");
        let cfg = LayoutConfig::default();
        let mut sources = Vec::new();
        for seed in 1..200 {
            let l = cfg.draw(&p.area, p.wind.u0, seed);
            assert_eq!(
                l,
                cfg.draw(&p.area, p.wind.u0, seed),
                "same seed, same layout"
            );
            let (s, st) = (l.source, l.start);
            assert!((10.0..=50.0).contains(&s.x) && (-30.0..=30.0).contains(&s.y));
            let d = st - s;
            assert!((30.0..=50.0).contains(&d.x), "downwind band: {d:?}");
            assert!(d.y.abs() <= 40.0 + 1e-9, "crosswind band: {d:?}");
            assert!(st.x <= 95.0 && st.y.abs() <= 45.0, "margin: {st:?}");
            sources.push(s);
            let run = p.for_seed(seed);
            assert_eq!(run.source.position, s);
            assert_eq!(run.robot.start, st);
        }
        sources.dedup();
        assert_eq!(sources.len(), 199, "every seed its own source");
    }

    #[test]
    fn a_drawn_wind_scales_the_noise_and_the_dispersion() {
        let p = preset(
            "(wind: (u0: (1.0, 0.0)), noise: (gain: 0.6), plume: (sigma: 0.5), \
             layout: Some((wind_speed_m_s: Some((0.5, 2.0)), wind_direction_deg: Some((-20.0, 20.0)))))",
        );
        for seed in 1..50 {
            let run = p.for_seed(seed);
            let u = run.wind.u0.norm();
            assert!((0.5..=2.0).contains(&u));
            assert!(run.wind.u0.y.atan2(run.wind.u0.x).to_degrees().abs() <= 20.0 + 1e-9);
            assert!((run.noise.gain - 0.6 * u).abs() < 1e-12);
            assert!((run.plume.sigma - 0.5 * u.sqrt()).abs() < 1e-12);
            let d = run.robot.start - run.source.position;
            assert!(d.dot(&run.wind.u0) > 0.0, "the start is downwind");
        }
    }

    #[test]
    fn regions_that_cannot_fit_and_fixed_sources_with_layouts_are_refused() {
        let e = Preset::parse("(layout: Some((downwind_m: (200.0, 300.0))))", "bad.ron")
            .unwrap_err()
            .to_string();
        assert!(e.contains("field `layout`") && e.contains("fit"), "{e}");
        let e = Preset::parse("(layout: Some((source_x: (50.0, 10.0))))", "bad.ron")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("bad.ron:1:") && e.contains("layout.source_x"),
            "{e}"
        );
        let e = Preset::parse(
            "(layout: Some((wind_speed_m_s: Some((0.5, 29.0)))))",
            "bad.ron",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("layout.wind_speed_m_s"), "{e}");
        let p = preset("(layout: Some(()))");
        let e = p
            .with_source(Point2::new(30.0, 0.0))
            .unwrap_err()
            .to_string();
        assert!(e.contains("layout"), "{e}");
        assert!(p.with_start(Point2::new(60.0, 0.0)).is_err());
        let plain = preset("()");
        assert!(matches!(plain.for_seed(3), Cow::Borrowed(_)));
        let moved = plain.with_source(Point2::new(30.0, -10.0)).expect("inside");
        assert_eq!(moved.source.position, Point2::new(30.0, -10.0));
        assert!(plain.with_source(Point2::new(130.0, 0.0)).is_err());
    }
}
