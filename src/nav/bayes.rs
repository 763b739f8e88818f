//! Bayesian source-likelihood mapping (Pang & Farrell 2006): a probability map over grid
//! cells, updated every control step from detections and non-detections through a back-traced
//! wind history, and a planner that heads for the most probable cell.
//!
//! For each past release time t_i in the wind history, the release point that would put a
//! puff at the robot now is X_i = p_robot - sum of U dt from t_i to now, spread with variance
//! sigma_i^2 = sigma0^2 + spread d_i per axis, d_i = the back-traced travel |sum U dt| (m).
//! Release times are sampled every `release_every_m` of back-traced travel up to `history_m`,
//! so the same parameters serve slow and fast winds (at 0.1 m/s, 60 m of travel is 600 s). q_ij = cell area x N(c_j; X_i, sigma_i^2),
//! alpha_j = 1 - prod_i (1 - q_ij). Detection: P_j *= mu alpha_j + eps; non-detection:
//! P_j *= 1 - mu alpha_j; then normalise. The map and its update live in `bayes_map`.

use std::collections::VecDeque;

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::bayes_map::SourceMap;
use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, MapView, NavContext, Navigator, Phase, command_to_point};
use crate::base::{Checked, FieldErrors, Validate};
use crate::sim::geom::{distance, length};
use crate::sim::{Area, Readings};

/// Bayesian-inference parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BayesParams {
    /// Side of a map cell (m).
    pub cell_m: f64,
    /// Back-traced travel covered by the wind history (m).
    pub history_m: f64,
    /// The wind history is also cut at this age (s).
    pub max_history_s: f64,
    /// Spacing of the release points along the back-traced travel (m).
    pub release_every_m: f64,
    /// Spread of a back-traced release point at the robot: sigma^2 = sigma0_m^2 + spread_m x
    /// travel (m).
    pub sigma0_m: f64,
    /// Growth of that variance per metre of back-traced travel (m).
    pub spread_m: f64,
    /// The map is updated this often, with "detected" meaning a detection at any control step
    /// since the last update: consecutive steps see the same puffs, so they are not independent
    /// evidence (s).
    pub update_every_s: f64,
    /// A source within this distance of the robot would be detected: each update without a
    /// detection multiplies those cells by 1 - mu, so the planner does not park on a cell it
    /// cannot otherwise rule out (m).
    pub clear_radius_m: f64,
    /// The planner keeps its target cell while that cell's probability stays at least this
    /// fraction of the best cell's (1 = always the best cell).
    pub keep_target: f64,
    /// Probability of detecting a puff that reaches the robot (mu).
    pub mu: f64,
    /// Detection probability not explained by the model (eps).
    pub eps: f64,
    /// Declare when this much probability lies within `declare_radius_m` of the robot; 0 or
    /// above 1 disables declaring.
    pub declare_mass: f64,
    /// The radius of that declaration test around the target cell (m).
    pub declare_radius_m: f64,
}

impl Default for BayesParams {
    fn default() -> Self {
        Self {
            cell_m: 1.0,
            history_m: 60.0,
            max_history_s: 900.0,
            release_every_m: 1.0,
            sigma0_m: 2.0,
            spread_m: 0.5,
            update_every_s: 1.0,
            clear_radius_m: 3.0,
            keep_target: 0.5,
            mu: 0.95,
            eps: 0.05,
            declare_mass: 0.0,
            declare_radius_m: 2.0,
        }
    }
}

impl Validate for BayesParams {
    fn validate(&self, e: &mut FieldErrors) {
        let fin = |v: f64| v.is_finite();
        e.need(
            fin(self.cell_m) && self.cell_m >= 0.1,
            "cell_m",
            ">= 0.1 m",
            self.cell_m,
        );
        let h = self.history_m;
        e.need(
            fin(h) && h > 0.0 && h <= 1000.0,
            "history_m",
            "in (0, 1000] m",
            h,
        );
        let hs = self.max_history_s;
        e.need(
            fin(hs) && hs > 0.0 && hs <= 3600.0,
            "max_history_s",
            "in (0, 3600] s",
            hs,
        );
        let r = self.release_every_m;
        e.need(fin(r) && r >= 0.1, "release_every_m", ">= 0.1 m", r);
        e.need(
            fin(self.sigma0_m) && self.sigma0_m > 0.0,
            "sigma0_m",
            "> 0 m",
            self.sigma0_m,
        );
        let sp = self.spread_m;
        e.need(fin(sp) && sp >= 0.0, "spread_m", ">= 0 m", sp);
        let u = self.update_every_s;
        e.need(fin(u) && u > 0.0, "update_every_s", "> 0 s", u);
        let c = self.clear_radius_m;
        e.need(fin(c) && c >= 0.0, "clear_radius_m", ">= 0 m", c);
        let k = self.keep_target;
        e.need(k > 0.0 && k <= 1.0, "keep_target", "in (0, 1]", k);
        e.need(self.mu > 0.0 && self.mu <= 1.0, "mu", "in (0, 1]", self.mu);
        e.need(
            self.eps > 0.0 && self.eps < 1.0,
            "eps",
            "in (0, 1)",
            self.eps,
        );
        let dm = self.declare_mass;
        e.need(fin(dm) && dm >= 0.0, "declare_mass", ">= 0", dm);
        let dr = self.declare_radius_m;
        e.need(fin(dr) && dr > 0.0, "declare_radius_m", "> 0 m", dr);
        let m = "m, the largest area";
        e.at_most("cell_m", self.cell_m, 1e4, m);
        e.at_most("sigma0_m", self.sigma0_m, 1e4, m);
        e.at_most("spread_m", sp, 1e4, m);
        e.at_most("clear_radius_m", c, 1e4, m);
        e.at_most("declare_radius_m", dr, 1e4, m);
        e.at_most("update_every_s", u, 1e4, "s");
    }
}

impl BayesParams {
    /// Cells of the map over `area` (as a float: it can be huge for a tiny `cell_m`).
    pub fn map_cells(&self, area: &Area) -> f64 {
        let side = |extent: f64| (extent / self.cell_m).ceil().max(1.0);
        side(area.width()) * side(area.height())
    }

    /// Cell visits of a search of `seconds` (s) in control steps of `dt` (s): each update
    /// passes over the map a few times (the detection's scaling, the sum, the best cell) and
    /// adds every back-traced release point's window (3 sigma each way, sigma growing with
    /// the travel) after walking the wind history; updates x (3 x cells + release points x
    /// touched cells + history steps).
    pub fn work(&self, area: &Area, seconds: f64, dt: f64) -> f64 {
        let every = (self.update_every_s / dt).round().max(1.0) * dt;
        let updates = (seconds / every).ceil() + 1.0;
        let cells = self.map_cells(area);
        let releases = (self.history_m / self.release_every_m).floor().max(1.0);
        // The windows of releases spread evenly along the history, in at most 64 groups.
        let groups = releases.min(64.0);
        let touched: f64 = (0..groups as usize)
            .map(|g| {
                let travel = self.history_m * (g as f64 + 0.5) / groups;
                let sigma = (self.sigma0_m * self.sigma0_m + self.spread_m * travel).sqrt();
                let side = 6.0 * sigma / self.cell_m + 2.0;
                (side * side).min(cells)
            })
            .sum::<f64>()
            * (releases / groups);
        let history = (self.max_history_s / dt).ceil();
        updates * (3.0 * cells + touched + history)
    }
}

/// The Bayesian source-likelihood instructor.
#[derive(Debug, Clone)]
pub struct Bayes {
    p: BayesParams,
    ctx: NavContext,
    zigzag: Zigzag,
    map: SourceMap,
    /// Measured wind of each control step, newest last (m/s).
    wind: VecDeque<Vector2<f64>>,
    /// Back-traced release points (m) and their variances (m^2).
    releases: Vec<(Point2<f64>, f64)>,
    detected_once: bool,
    /// The cell the planner heads for; kept while it stays nearly as probable as the best, so
    /// the robot does not flip between two distant near-equal cells.
    target: Option<usize>,
    /// Detected at any step since the last map update; steps since then.
    detected_since_update: bool,
    steps_since_update: usize,
    declared: Option<Point2<f64>>,
    /// The map's most probable cell, found once per map update (the map changes once per
    /// `update_every_s`, while the planner and the estimate ask for it every control step).
    best: Option<usize>,
}

impl Bayes {
    /// A uniform map over the area; zigzag until the first detection.
    pub fn new(p: Checked<BayesParams>, zigzag: Checked<ZigzagParams>, ctx: NavContext) -> Self {
        let p = p.into_inner();
        let map = SourceMap::uniform(&ctx.area, p.cell_m);
        Self {
            zigzag: Zigzag::new(zigzag, ctx.clone()),
            map,
            p,
            ctx,
            wind: VecDeque::new(),
            releases: Vec::new(),
            detected_once: false,
            target: None,
            detected_since_update: false,
            steps_since_update: 0,
            declared: None,
            best: None,
        }
    }

    /// The map's most probable cell (cached until the map changes).
    fn best_cell(&mut self) -> usize {
        *self.best.get_or_insert_with(|| self.map.argmax())
    }

    /// The source probability map.
    pub fn source_map(&self) -> &SourceMap {
        &self.map
    }

    /// Back-traces the release points for the current position from the wind history: one
    /// every `release_every_m` of travel, up to `history_m`.
    fn back_trace(&mut self, r: &Readings) {
        self.releases.clear();
        let dt = self.ctx.dt;
        let mut at = r.position;
        let (mut travel, mut next) = (0.0, self.p.release_every_m);
        for w in self.wind.iter().rev() {
            at -= w * dt;
            travel += length(w) * dt;
            if travel >= next - 1e-9 {
                let s2 = self.p.sigma0_m * self.p.sigma0_m + self.p.spread_m * travel;
                self.releases.push((at, s2));
                next += self.p.release_every_m;
                if next > self.p.history_m {
                    break;
                }
            }
        }
    }
}

impl Navigator for Bayes {
    fn name(&self) -> &str {
        "bayes"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        if let Some(t) = self.declared {
            return Decision {
                psi_c: command_to_point(r, &t),
                phase: Phase::Declared,
            };
        }
        let cap = (self.p.max_history_s / self.ctx.dt).round() as usize;
        self.wind.push_back(r.wind);
        while self.wind.len() > cap.max(1) {
            self.wind.pop_front();
        }
        self.detected_since_update |= r.detected;
        self.steps_since_update += 1;
        let every = (self.p.update_every_s / self.ctx.dt).round().max(1.0) as usize;
        if self.steps_since_update >= every {
            self.back_trace(r);
            let p = &self.p;
            self.map.update(
                self.detected_since_update,
                &r.position,
                &self.releases,
                p.mu,
                p.eps,
                p.clear_radius_m,
            );
            self.detected_since_update = false;
            self.steps_since_update = 0;
            self.best = None;
        }
        self.detected_once |= r.detected;
        if !self.detected_once {
            return self.zigzag.decide(r);
        }
        let best = self.best_cell();
        let keep = self.target.filter(|&t| {
            self.map.p[t] >= self.p.keep_target * self.map.p[best]
                && distance(&self.map.centre(t), &r.position) > self.p.cell_m
        });
        let target = keep.unwrap_or(best);
        self.target = Some(target);
        let to = self.map.centre(target);
        if self.p.declare_mass > 0.0
            && self.p.declare_mass <= 1.0
            && distance(&to, &r.position) <= self.p.declare_radius_m
            && self.map.mass_near(&to, self.p.declare_radius_m) >= self.p.declare_mass
        {
            self.declared = Some(to);
            return Decision {
                psi_c: command_to_point(r, &to),
                phase: Phase::Declared,
            };
        }
        Decision {
            psi_c: command_to_point(r, &to),
            phase: Phase::Bayes,
        }
    }

    fn map(&self) -> Option<MapView<'_>> {
        Some(MapView {
            grid: self.map.cells.picture_grid(),
            values: &self.map.p,
        })
    }

    fn estimate(&self) -> Option<Point2<f64>> {
        if let Some(d) = self.declared {
            return Some(d);
        }
        self.detected_once.then(|| {
            let best = self.best.unwrap_or_else(|| self.map.argmax());
            self.map.centre(best)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::angle::wrap;

    fn reading(x: f64, y: f64, detected: bool) -> Readings {
        Readings {
            detected,
            ..Readings::at(0.0, x, y, 0.0, 1.0, 0.0)
        }
    }

    fn bayes() -> Bayes {
        Bayes::new(
            BayesParams::default().check().unwrap(),
            ZigzagParams::default().check().unwrap(),
            NavContext::default(),
        )
    }

    fn mass(map: &SourceMap, pred: impl Fn(f64, f64) -> bool) -> f64 {
        map.mass_where(|c| pred(c.x, c.y))
    }

    #[test]
    fn detections_move_mass_upwind_of_the_robot() {
        let mut b = bayes();
        let band = |x: f64, y: f64| x > 15.0 && x < 48.0 && y.abs() < 4.0;
        let before = mass(b.source_map(), band);
        for _ in 0..200 {
            b.decide(&reading(50.0, 0.0, false));
        }
        // 10 s of detections: 10 map updates.
        for _ in 0..100 {
            b.decide(&reading(50.0, 0.0, true));
        }
        let after = mass(b.source_map(), band);
        let downwind = mass(b.source_map(), |x, _| x > 52.0);
        eprintln!("upwind band {before} -> {after}");
        assert!(
            after > 10.0 * before,
            "the upwind band gains: {before} -> {after}"
        );
        assert!(
            downwind < after / 100.0,
            "downwind cells explain nothing: {downwind}"
        );
        let est = b.estimate().expect("an estimate after detecting");
        let (ex, ey) = (est.x, est.y);
        assert!(
            ex < 50.0 && ey.abs() < 4.0,
            "estimate upwind on the wind line: ({ex}, {ey})"
        );
    }

    #[test]
    fn planner_heads_to_the_most_probable_cell() {
        let mut b = bayes();
        b.detected_once = true;
        let peak = 70 * b.map.cells.nx + 20; // centre (20.5, 20.5)
        b.map.p.iter_mut().for_each(|v| *v = 1e-6);
        b.map.p[peak] = 1.0;
        let r = reading(60.0, -20.0, false);
        let d = b.decide(&r);
        assert_eq!(d.phase, Phase::Bayes);
        let h = wrap(r.psi - d.psi_c);
        let want = (20.5f64 + 20.0).atan2(20.5 - 60.0);
        assert!(
            wrap(h - want).abs() < 1e-9,
            "heading {h} toward the peak {want}"
        );
    }

    #[test]
    fn back_trace_follows_the_wind_history() {
        let mut b = bayes();
        for _ in 0..50 {
            b.wind.push_back(Vector2::new(1.0, 0.0));
        }
        b.back_trace(&reading(40.0, 5.0, false));
        // 50 steps of 0.1 m of travel: releases at 1, 2, 3, 4, 5 m upwind.
        assert_eq!(b.releases.len(), 5);
        for (k, &(at, s2)) in b.releases.iter().enumerate() {
            let (x, y) = (at.x, at.y);
            let d = (k + 1) as f64;
            assert!((x - (40.0 - d)).abs() < 1e-9 && y == 5.0);
            assert!((s2 - (4.0 + 0.5 * d)).abs() < 1e-9);
        }
    }
}
