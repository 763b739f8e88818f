//! A preset placed: with one seed's random layout applied, with its source or start moved
//! (`--source X,Y`, `--start X,Y`), and every preset of a sweep given sources or layouts. The
//! layout's region and its draw are [`layout`](super::layout)'s.

use std::borrow::Cow;

use nalgebra::Point2;

use super::layout::{Layout, LayoutConfig};
use super::preset::Preset;
use crate::base::{Checked, FieldErrors, Validate};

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

    /// The same preset with the robot starting at `start` (m); refused outside the area, and
    /// for a preset that draws its layout per seed.
    pub fn with_start(&self, start: Point2<f64>) -> Result<Checked<Preset>, FieldErrors> {
        refuse_with_layout(self, "start")?;
        let mut p = (**self).clone();
        p.robot.start = start;
        p.check()
    }

    /// The same preset with the chemical sensor reading the movie at `path` (its
    /// `plume_movie` section's other settings kept, or the defaults); the movie is opened,
    /// scanned and checked against the area.
    pub fn with_plume_movie(&self, path: &std::path::Path) -> Result<Checked<Preset>, FieldErrors> {
        let mut p = (**self).clone();
        let mut movie = p.plume_movie.take().unwrap_or_default();
        movie.path = path.to_path_buf();
        p.plume_movie = Some(movie);
        p.check()
    }
}

/// A preset with a layout draws its source and start per seed: fixing either is refused.
fn refuse_with_layout(p: &Preset, what: &str) -> Result<(), FieldErrors> {
    let mut e = FieldErrors::new();
    e.require(p.layout.is_none(), "layout", || {
        format!(
            "the preset draws its source and start per seed (its `layout` section): a fixed {what} does not apply"
        )
    });
    e.into_result(())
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
