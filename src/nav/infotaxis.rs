//! Infotaxis (Vergassola, Villermaux & Shraiman, Nature 2007) in this continuous world: a
//! belief over source cells, updated every decision window from detections and non-detections
//! through a mean-plume likelihood (`infotaxis_belief`), and a heading chosen among candidate
//! headings as the one whose point `lookahead_m` ahead minimises the expected entropy of the
//! belief (the chance of ending the search there included). Zigzag until the first detection,
//! as every navigator here, or `zigzag_max_s` at most (0: infotaxis from the start); the
//! belief learns from the non-detections meanwhile. Phases `zigzag`, `infotaxis`, `declared`.
//!
//! The likelihood's plume axis is the robot's own measured wind, averaged over the last
//! `wind_window_s`; the spread of the measured direction over that window is the meander
//! that widens the plume. Declare rule (optional): when the robot is within
//! `declare_radius_m` of the most probable cell and at least `declare_mass` of the belief lies
//! within that radius of it, the cell's centre is declared the source.

use std::collections::VecDeque;

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::infotaxis_belief::{Belief, PlumeLikelihood, circular_std};
use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, MapView, NavContext, Navigator, Phase, command_to_point, command_toward};
use crate::base::{Checked, FieldErrors, Validate};
use crate::sim::geom::{direction, distance};
use crate::sim::{Area, Readings};

/// What a decision minimises over the candidates' outcomes. Written by name as a string
/// (`objective: "entropy"`), so that a preset passes through parameter sweeps, which handle
/// presets as RON values (where a bare variant name would be lost).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(into = "String", try_from = "String")]
pub enum Objective {
    /// The expected entropy of the belief (Vergassola et al. 2007): infotaxis proper.
    Entropy,
    /// Space-aware infotaxis (Loisy & Eloy 2022): the expected log2 of the mean distance to
    /// the source plus half the entropy's volume of possible cells, which trades some
    /// exploration for heading toward the belief's mass.
    SpaceAware,
}

impl Objective {
    /// The name in presets.
    pub fn name(self) -> &'static str {
        match self {
            Objective::Entropy => "entropy",
            Objective::SpaceAware => "space_aware",
        }
    }
}

impl From<Objective> for String {
    fn from(o: Objective) -> String {
        o.name().to_string()
    }
}

impl TryFrom<String> for Objective {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        [Objective::Entropy, Objective::SpaceAware]
            .into_iter()
            .find(|o| o.name() == s)
            .ok_or_else(|| format!("unknown objective `{s}` (entropy or space_aware)"))
    }
}

/// Infotaxis parameters (the preset's `infotaxis` section).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InfotaxisParams {
    /// Side of a belief cell (m).
    pub cell_m: f64,
    /// The belief is updated and a heading chosen this often; "detected" means a detection at
    /// any control step of the window (s).
    pub decide_every_s: f64,
    /// What a decision minimises.
    pub objective: Objective,
    /// Candidate headings, evenly spaced around the current one (the current one included).
    pub headings: usize,
    /// Each candidate is judged at the point this far ahead along it (m).
    pub lookahead_m: f64,
    /// The search ends when the robot comes this close to the source (m; the preset's
    /// `episode.success_radius_m`): the capture disk of the expected entropy, and the cells
    /// ruled out around the robot at every step.
    pub capture_radius_m: f64,
    /// Puffs the source releases per second (the presets' `source.release_rate`).
    pub rate_hz: f64,
    /// The sensor detects a puff whose centre is this close (m).
    pub reach_m: f64,
    /// Probability of a detection the plume model cannot explain (eps).
    pub eps: f64,
    /// The plume's width at the source and the radius of its near field (m).
    pub near_m: f64,
    /// The puffs' crosswind variance per metre downwind (m^2 / m; sigma^2 / U, 0.25 m in the
    /// paper's presets).
    pub spread_m: f64,
    /// Factor on the measured wind direction's standard deviation: the meander's angle.
    pub meander: f64,
    /// The meander's angle is at least this (deg).
    pub min_meander_deg: f64,
    /// The measured wind is averaged over this window for the plume's axis and meander (s).
    pub wind_window_s: f64,
    /// Exponent on a window's likelihood in the update: 1 counts every window as independent
    /// evidence; below 1 counts consecutive windows, which see the same meander, partly.
    pub evidence: f64,
    /// Share of the uniform belief mixed in at every update: a source the model has ruled
    /// out is never ruled out for good.
    pub mix: f64,
    /// Declare when this much belief lies within `declare_radius_m` of the most probable
    /// cell and the robot is there; 0 or above 1 never declares.
    pub declare_mass: f64,
    /// The radius of that test (m).
    pub declare_radius_m: f64,
    /// Zigzag until the first detection (as every navigator here) or for this long at most
    /// (s; the zigzag's leg by default), then infotaxis, on the non-detections alone if need
    /// be; 0: infotaxis from the start (docs/navigators.md measures these).
    pub zigzag_max_s: f64,
    /// At the first step, rule out the cells downwind of the start (along the measured
    /// wind): the plume is searched for upwind, as by the zigzag of every navigator here. A
    /// uniform prior (`false`) keeps their mass, and the non-detections, which say nothing
    /// of a source downwind, leave the most of it there and draw the search downwind.
    pub upwind_prior: bool,
}

impl Default for InfotaxisParams {
    fn default() -> Self {
        Self {
            cell_m: 1.0,
            decide_every_s: 1.0,
            objective: Objective::Entropy,
            headings: 8,
            lookahead_m: 2.0,
            capture_radius_m: 2.0,
            rate_hz: 10.0,
            reach_m: 0.5,
            eps: 0.05,
            near_m: 1.0,
            spread_m: 0.25,
            meander: 2.0,
            min_meander_deg: 2.0,
            wind_window_s: 5.0,
            evidence: 0.5,
            mix: 1e-4,
            declare_mass: 0.0,
            declare_radius_m: 2.0,
            zigzag_max_s: 120.0,
            upwind_prior: true,
        }
    }
}

/// The most candidate headings.
pub const MAX_HEADINGS: usize = 64;

impl Validate for InfotaxisParams {
    fn validate(&self, e: &mut FieldErrors) {
        let fin = |v: f64| v.is_finite();
        let c = self.cell_m;
        e.need(fin(c) && c >= 0.1, "cell_m", ">= 0.1 m", c);
        e.at_most("cell_m", c, 1e4, "m, the largest area");
        let d = self.decide_every_s;
        e.need(fin(d) && d > 0.0, "decide_every_s", "> 0 s", d);
        e.at_most("decide_every_s", d, 1e4, "s");
        let h = self.headings;
        e.require((1..=MAX_HEADINGS).contains(&h), "headings", || {
            format!("must be 1 to {MAX_HEADINGS}, got {h}")
        });
        for (path, v) in [
            ("lookahead_m", self.lookahead_m),
            ("capture_radius_m", self.capture_radius_m),
            ("near_m", self.near_m),
            ("reach_m", self.reach_m),
            ("declare_radius_m", self.declare_radius_m),
        ] {
            e.need(fin(v) && v > 0.0, path, "> 0 m", v);
            e.at_most(path, v, 1e4, "m, the largest area");
        }
        let rate = self.rate_hz;
        e.need(fin(rate) && rate > 0.0, "rate_hz", "> 0 puffs/s", rate);
        e.at_most("rate_hz", rate, 1e6, "puffs/s");
        e.need(
            self.eps > 0.0 && self.eps < 1.0,
            "eps",
            "in (0, 1)",
            self.eps,
        );
        let s = self.spread_m;
        e.need(fin(s) && s >= 0.0, "spread_m", ">= 0 m", s);
        e.at_most("spread_m", s, 1e4, "m^2 / m");
        let m = self.meander;
        e.need(fin(m) && m >= 0.0, "meander", ">= 0", m);
        e.at_most("meander", m, 100.0, "times the measured spread");
        let md = self.min_meander_deg;
        e.need(
            fin(md) && (0.0..=90.0).contains(&md),
            "min_meander_deg",
            "in [0, 90] deg",
            md,
        );
        let w = self.wind_window_s;
        e.need(fin(w) && w > 0.0, "wind_window_s", "> 0 s", w);
        e.at_most("wind_window_s", w, 3600.0, "s");
        let b = self.evidence;
        e.need(fin(b) && b > 0.0 && b <= 1.0, "evidence", "in (0, 1]", b);
        let x = self.mix;
        e.need(fin(x) && (0.0..1.0).contains(&x), "mix", "in [0, 1)", x);
        let z = self.zigzag_max_s;
        e.need(fin(z) && z >= 0.0, "zigzag_max_s", ">= 0 s", z);
        e.at_most("zigzag_max_s", z, 1e6, "s");
        let dm = self.declare_mass;
        e.need(fin(dm) && dm >= 0.0, "declare_mass", ">= 0", dm);
    }
}

impl InfotaxisParams {
    /// Cells of the belief over `area` (as a float: it can be huge for a tiny `cell_m`).
    pub fn cells(&self, area: &Area) -> f64 {
        let side = |extent: f64| (extent / self.cell_m).ceil().max(1.0);
        side(area.width()) * side(area.height())
    }

    /// Cell visits of a search of `seconds` (s) in control steps of `dt` (s): each decision
    /// passes over the belief once for the update, once to prepare and once per candidate;
    /// each step may renormalise it once (the cells around the robot ruled out).
    pub fn work(&self, area: &Area, seconds: f64, dt: f64) -> f64 {
        let decisions = (seconds / self.decide_every_s).ceil() + 1.0;
        let steps = (seconds / dt).ceil() + 1.0;
        self.cells(area) * (decisions * (self.headings as f64 + 2.0) + steps)
    }
}

/// The infotaxis navigator.
#[derive(Debug, Clone)]
pub struct Infotaxis {
    p: InfotaxisParams,
    ctx: NavContext,
    zigzag: Zigzag,
    belief: Belief,
    /// Measured wind of the latest control steps, newest last (m/s).
    wind: VecDeque<Vector2<f64>>,
    /// Searching by infotaxis: a detection has come, or `zigzag_max_s` has passed.
    searching: bool,
    /// Control steps so far.
    steps: usize,
    detected_in_window: bool,
    steps_in_window: usize,
    /// The heading chosen at the latest decision (rad).
    heading: Option<f64>,
    declared: Option<Point2<f64>>,
}

impl Infotaxis {
    /// A uniform belief over the area; zigzag until the first detection or `zigzag_max_s`.
    pub fn new(
        p: Checked<InfotaxisParams>,
        zigzag: Checked<ZigzagParams>,
        ctx: NavContext,
    ) -> Self {
        let p = p.into_inner();
        let searching = p.zigzag_max_s <= 0.0;
        Self {
            zigzag: Zigzag::new(zigzag, ctx.clone()),
            belief: Belief::uniform(&ctx.area, p.cell_m),
            p,
            ctx,
            wind: VecDeque::new(),
            searching,
            steps: 0,
            detected_in_window: false,
            steps_in_window: 0,
            heading: None,
            declared: None,
        }
    }

    /// The belief over source cells.
    pub fn belief(&self) -> &Belief {
        &self.belief
    }

    /// The likelihood of the current window: the plume along the mean measured wind, widened
    /// by the measured direction's spread.
    pub fn likelihood(&self) -> PlumeLikelihood {
        let n = self.wind.len().max(1) as f64;
        let mean: Vector2<f64> = self.wind.iter().sum::<Vector2<f64>>() / n;
        let units: Vector2<f64> = self
            .wind
            .iter()
            .filter(|w| w.norm() > 0.0)
            .map(|w| w / w.norm())
            .sum::<Vector2<f64>>()
            / n;
        let along = if mean.norm() > 0.0 {
            mean / mean.norm()
        } else {
            Vector2::new(1.0, 0.0)
        };
        let theta =
            (self.p.meander * circular_std(units.norm())).max(self.p.min_meander_deg.to_radians());
        // The speed enters through the puffs per metre; a calm is taken as 5 cm/s.
        let speed = mean.norm().max(0.05);
        PlumeLikelihood {
            along,
            hits_m: PlumeLikelihood::hits(
                self.p.rate_hz,
                speed,
                self.p.reach_m,
                self.p.decide_every_s,
            ),
            eps: self.p.eps,
            near_m: self.p.near_m,
            spread_m: self.p.spread_m,
            meander: theta,
            evidence: self.p.evidence,
        }
    }

    /// The candidate heading (rad) whose point ahead has the lowest expected objective; ties
    /// go to the smaller turn, the current heading first.
    fn choose(&mut self, r: &Readings, lik: &PlumeLikelihood) -> f64 {
        self.belief.prepare();
        let k = self.p.headings;
        let a = &self.ctx.area;
        // Offsets 0, +1, -1, +2, -2, ... steps of 2 pi / k from the current heading; the
        // candidates whose point ahead leaves the area are skipped.
        let (hs, qs): (Vec<f64>, Vec<Point2<f64>>) = (0..k)
            .map(|i| {
                let step = i.div_ceil(2) as f64 * if i % 2 == 1 { 1.0 } else { -1.0 };
                let h = r.psi + step * std::f64::consts::TAU / k as f64;
                (h, r.position + direction(h) * self.p.lookahead_m)
            })
            .filter(|(_, q)| a.contains(q))
            .unzip();
        let (b, cap) = (&self.belief, self.p.capture_radius_m);
        let es = match self.p.objective {
            Objective::Entropy => b.expected_entropies(&qs, lik, cap),
            Objective::SpaceAware => b
                .outcomes_of(&qs, lik, cap)
                .iter()
                .map(|o| o.space_aware(self.p.cell_m))
                .collect(),
        };
        let mut best: Option<(f64, f64)> = None;
        for (e, h) in es.into_iter().zip(hs) {
            if best.is_none_or(|(be, _)| e < be - 1e-12) {
                best = Some((e, h));
            }
        }
        // Every candidate leaves the area (a corner): head for its centre.
        best.map_or_else(
            || crate::sim::geom::bearing(&r.position, &a.centre()),
            |(_, h)| h,
        )
    }

    fn declare_check(&mut self, r: &Readings) {
        let (m, rad) = (self.p.declare_mass, self.p.declare_radius_m);
        if m <= 0.0 || m > 1.0 {
            return;
        }
        let at = self.belief.centre(self.belief.argmax());
        if distance(&at, &r.position) <= rad && self.belief.mass_near(&at, rad) >= m {
            self.declared = Some(at);
        }
    }
}

impl Navigator for Infotaxis {
    fn name(&self) -> &str {
        "infotaxis"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        if let Some(t) = self.declared {
            return Decision {
                psi_c: command_to_point(r, &t),
                phase: Phase::Declared,
            };
        }
        let cap = (self.p.wind_window_s / self.ctx.dt).round().max(1.0) as usize;
        self.wind.push_back(r.wind);
        while self.wind.len() > cap {
            self.wind.pop_front();
        }
        if self.steps == 0 && self.p.upwind_prior && r.wind.norm() > 0.0 {
            self.belief.keep_upwind_of(&r.position, &r.wind.normalize());
        }
        self.detected_in_window |= r.detected;
        self.steps_in_window += 1;
        // The search has not ended: the source is not within the capture radius of the robot.
        self.belief
            .rule_out_near(&r.position, self.p.capture_radius_m);
        let every = (self.p.decide_every_s / self.ctx.dt).round().max(1.0) as usize;
        self.steps += 1;
        let zigzag_over = self.steps as f64 * self.ctx.dt >= self.p.zigzag_max_s;
        let first = (r.detected || zigzag_over) && !self.searching;
        self.searching |= first;
        // A window ends after its steps, or when the search proper starts.
        if self.steps_in_window >= every || first {
            let lik = self.likelihood();
            self.belief
                .update(&r.position, &lik, self.detected_in_window, self.p.mix);
            self.detected_in_window = false;
            self.steps_in_window = 0;
            if self.searching {
                self.heading = Some(self.choose(r, &lik));
                self.declare_check(r);
                if let Some(t) = self.declared {
                    return Decision {
                        psi_c: command_to_point(r, &t),
                        phase: Phase::Declared,
                    };
                }
            }
        }
        match (self.searching, self.heading) {
            (true, Some(h)) => Decision {
                psi_c: command_toward(r.psi, h),
                phase: Phase::Infotaxis,
            },
            _ => self.zigzag.decide(r),
        }
    }

    fn map(&self) -> Option<MapView<'_>> {
        Some(MapView {
            grid: self.belief.cells.picture_grid(),
            values: &self.belief.p,
        })
    }

    fn estimate(&self) -> Option<Point2<f64>> {
        if let Some(d) = self.declared {
            return Some(d);
        }
        self.searching
            .then(|| self.belief.centre(self.belief.argmax()))
    }
}

#[cfg(test)]
mod tests;
