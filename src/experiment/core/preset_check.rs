//! A preset's checks: every field in range, the layout against the whole preset, and what an
//! episode would cost (simulation steps, map and belief cells), refused before it runs.

use super::preset::{MAX_BELIEF_WORK, MAX_MAP_CELLS, Preset};
use crate::base::{FieldErrors, Validate};

impl Validate for Preset {
    fn validate(&self, e: &mut FieldErrors) {
        for f in self.world_config().errors() {
            // The world's control step is the episode's.
            let path = if f.path == "dt" {
                "episode.dt".to_string()
            } else {
                f.path
            };
            e.push(path, f.message);
        }
        let ep = &self.episode;
        let t = ep.time_limit_s;
        e.need(t.is_finite() && t > 0.0, "episode.time_limit_s", "> 0 s", t);
        let r = ep.success_radius_m;
        e.need(
            r.is_finite() && r > 0.0,
            "episode.success_radius_m",
            "> 0 m",
            r,
        );
        let w = ep.warmup_s;
        e.need(w.is_finite() && w >= 0.0, "episode.warmup_s", ">= 0 s", w);
        e.nested("zigzag", &self.zigzag);
        e.nested("moth", &self.moth);
        e.nested("bayes", &self.bayes);
        e.nested("infotaxis", &self.infotaxis);
        validate_layout(self, e);
        e.at_most("episode.time_limit_s", t, 1e6, "s, eleven days of search");
        e.at_most("episode.success_radius_m", r, 1e4, "m, the largest area");
        e.at_most(
            "episode.warmup_s",
            w,
            1e5,
            "s, a day of plume before the search",
        );
        // What an episode costs, once every value is in range (the estimate needs them).
        if e.is_empty() {
            if let Some(why) = self.world_config().cost(w + t).excess() {
                e.push(
                    "episode",
                    format!("an episode (warm-up and search) costs {why}"),
                );
            }
            let cells = self.infotaxis.cells(&self.area);
            e.require(cells <= MAX_MAP_CELLS, "infotaxis.cell_m", || {
                format!(
                    "the infotaxis belief would have {cells:.3e} cells over the area, more than {MAX_MAP_CELLS:.0e}: use larger cells"
                )
            });
            let work = self.infotaxis.work(&self.area, t, self.episode.dt);
            e.require(work <= MAX_BELIEF_WORK, "infotaxis", || {
                format!(
                    "a search would visit {work:.3e} belief cells (cells x (decisions x (headings + 2) + steps)), more than {MAX_BELIEF_WORK:.0e}: use larger cells, fewer headings or a longer decide_every_s"
                )
            });
            let cells = self.bayes.map_cells(&self.area);
            e.require(cells <= MAX_MAP_CELLS, "bayes.cell_m", || {
                format!(
                    "the Bayesian map would have {cells:.3e} cells over the area, more than {MAX_MAP_CELLS:.0e}: use larger cells"
                )
            });
        }
    }
}

/// The checks of a preset's layout that need the whole preset: the draw fits the area, and
/// the fastest wind it can draw is affordable.
fn validate_layout(p: &Preset, e: &mut FieldErrors) {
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
