//! [`Belief::outcomes`] in batches. The sums over every cell that counts are taken for up to
//! eight points at once (`totals`: one pass over the belief for all the candidates of a
//! decision); per point, the cells of the plume's cone are then picked a block of a row at a
//! time (`select`, blocks the cone cannot reach skipped), gathered a chunk at a time, their
//! likelihoods and logarithms computed in tight loops (`vmath`, no accumulator living across
//! a call into libm), and the chunk summed in cell order. Every value is the one the
//! straightforward loop (`reference`) computes, by the same operations, and every sum adds
//! the same terms in the same order: the results are equal to the bit.

use nalgebra::Point2;

use super::select::{BLOCK, may_reach, select};
use super::totals::{LANES, Totals, totals};
use super::vmath::{exp_into, exp_m1_into, ln_into};
use super::{Belief, Outcomes, PlumeLikelihood};

/// Cone cells gathered before their likelihoods are computed.
const CHUNK: usize = 256;

/// The cone cells of one chunk: where each is, what the sums need of it, and the
/// likelihood's parts.
struct Cone {
    /// Cell index and centre (m).
    k: [usize; CHUNK],
    cx: [f64; CHUNK],
    cy: [f64; CHUNK],
    /// Probability, ln p, distance to the point (m).
    p: [f64; CHUNK],
    lp: [f64; CHUNK],
    d: [f64; CHUNK],
    /// Lambda = pre exp(arg) (`PlumeLikelihood::lambda`).
    pre: [f64; CHUNK],
    arg: [f64; CHUNK],
    /// Per outcome (a detection, none): f, ln f, f^b; `m` holds exp(arg), then 1 - exp(-Lambda).
    m: [f64; CHUNK],
    f: [[f64; CHUNK]; 2],
    lf: [[f64; CHUNK]; 2],
    fb: [[f64; CHUNK]; 2],
}

/// The cone's running sums of [`Belief::outcomes`] (see there).
#[derive(Default)]
struct Sums {
    mc: f64,
    sc: f64,
    dc: f64,
    acc: [[f64; 4]; 2],
}

impl Belief {
    /// What moving to `q` may lead to: the search ends there with the probability that the
    /// source lies within `capture_m` (m) of it; otherwise the robot detects or not, with the
    /// window's likelihood as the chance and the update's posterior (likelihood to the power
    /// `evidence`) as the belief after.
    pub fn outcomes(&self, q: &Point2<f64>, lik: &PlumeLikelihood, capture_m: f64) -> Outcomes {
        self.outcomes_with::<true>(std::slice::from_ref(q), lik, capture_m)[0]
    }

    /// [`Belief::outcomes`] of each point of `qs`, in one pass over the belief for the sums
    /// all points share the cells of (equal to the bit to one call per point).
    pub fn outcomes_of(
        &self,
        qs: &[Point2<f64>],
        lik: &PlumeLikelihood,
        capture_m: f64,
    ) -> Vec<Outcomes> {
        self.outcomes_with::<true>(qs, lik, capture_m)
    }

    /// The expected entropy (nats) after moving to `q` ([`Belief::outcomes`]; a search that
    /// ends has entropy 0): infotaxis's objective (Vergassola et al. 2007). The distances,
    /// which it does not need, are not computed.
    pub fn expected_entropy(&self, q: &Point2<f64>, lik: &PlumeLikelihood, capture_m: f64) -> f64 {
        self.expected_entropies(std::slice::from_ref(q), lik, capture_m)[0]
    }

    /// [`Belief::expected_entropy`] of each point of `qs`, batched as [`Belief::outcomes_of`].
    pub fn expected_entropies(
        &self,
        qs: &[Point2<f64>],
        lik: &PlumeLikelihood,
        capture_m: f64,
    ) -> Vec<f64> {
        self.outcomes_with::<false>(qs, lik, capture_m)
            .iter()
            .map(Outcomes::expected_entropy)
            .collect()
    }

    /// [`Belief::outcomes`] of each point; the distances 0 unless `DIST`.
    fn outcomes_with<const DIST: bool>(
        &self,
        qs: &[Point2<f64>],
        lik: &PlumeLikelihood,
        capture_m: f64,
    ) -> Vec<Outcomes> {
        let r2 = capture_m * capture_m;
        let mut cone = Box::new(Cone {
            k: [0; CHUNK],
            cx: [0.0; CHUNK],
            cy: [0.0; CHUNK],
            p: [0.0; CHUNK],
            lp: [0.0; CHUNK],
            d: [0.0; CHUNK],
            pre: [0.0; CHUNK],
            arg: [0.0; CHUNK],
            m: [0.0; CHUNK],
            f: [[0.0; CHUNK]; 2],
            lf: [[0.0; CHUNK]; 2],
            fb: [[0.0; CHUNK]; 2],
        });
        let mut out = Vec::with_capacity(qs.len());
        for group in qs.chunks(LANES) {
            let all = totals::<DIST>(self, group, r2);
            for (l, q) in group.iter().enumerate() {
                let s = self.cone_sums::<DIST>(&mut cone, q, lik, r2);
                out.push(self.finish(&all, l, s, lik));
            }
        }
        out
    }

    /// The sums over the cone of the cells that count (p > 0, outside the capture disk of
    /// squared radius `r2`), gathered a chunk at a time in cell order.
    fn cone_sums<const DIST: bool>(
        &self,
        cone: &mut Cone,
        q: &Point2<f64>,
        lik: &PlumeLikelihood,
        r2: f64,
    ) -> Sums {
        let mut s = Sums::default();
        let mut sel = [false; BLOCK];
        let g = self.cells;
        let xs: Vec<f64> = (0..g.nx)
            .map(|i| g.x_min + (i as f64 + 0.5) * g.cell_m)
            .collect();
        let mut n = 0;
        for j in 0..g.ny {
            let cy = g.y_min + (j as f64 + 0.5) * g.cell_m;
            for i0 in (0..g.nx).step_by(BLOCK) {
                let i1 = (i0 + BLOCK).min(g.nx);
                let k0 = j * g.nx + i0;
                let p = &self.p[k0..k0 + (i1 - i0)];
                let xs = &xs[i0..i1];
                if !may_reach(q, lik, xs[0], xs[xs.len() - 1], cy) {
                    continue;
                }
                if !select(&mut sel, p, xs, cy, q, lik, r2) {
                    continue;
                }
                // Without branches: every cell is written, only the selected ones kept.
                for (t, &x) in xs.iter().enumerate() {
                    cone.k[n] = k0 + t;
                    cone.cx[n] = x;
                    cone.cy[n] = cy;
                    n += usize::from(sel[t]);
                    if n == CHUNK {
                        add_cone::<DIST>(self, &mut s, cone, n, q, lik);
                        n = 0;
                    }
                }
            }
        }
        add_cone::<DIST>(self, &mut s, cone, n, q, lik);
        s
    }

    /// The outcomes of point `l` of a group from its totals and its cone's sums.
    fn finish(&self, all: &Totals, l: usize, s: Sums, lik: &PlumeLikelihood) -> Outcomes {
        let (eps, b) = (lik.eps, lik.evidence);
        let (m_all, s_all, d_all) = (all.m[l], all.s[l], all.d[l]);
        let Sums {
            mc,
            sc,
            dc,
            mut acc,
        } = s;
        // The cells outside the cone share one likelihood.
        let (mo, so, dout) = ((m_all - mc).max(0.0), s_all - sc, (d_all - dc).max(0.0));
        let mut out = Outcomes {
            found: (self.total - m_all).max(0.0),
            chance: [0.0; 2],
            entropy: [0.0; 2],
            distance_m: [0.0; 2],
        };
        for (o, (a, f)) in acc.iter_mut().zip([eps, 1.0 - eps]).enumerate() {
            let lf = f.ln();
            let fb = (b * lf).exp();
            a[0] += f * mo;
            a[1] += fb * mo;
            a[2] += fb * (so + b * mo * lf);
            a[3] += fb * dout;
            out.chance[o] = a[0];
            if a[1] > 0.0 {
                // The normalised posterior's entropy, ln w - t / w, and mean distance.
                out.entropy[o] = a[1].ln() - a[2] / a[1];
                out.distance_m[o] = a[3] / a[1];
            }
        }
        out
    }
}

/// Per cone cell gathered, p, ln p, the distance to `q` (if `DIST`) and Lambda = pre
/// exp(arg), as the reference and `PlumeLikelihood::lambda` compute them; AVX2 where the CPU
/// has it.
fn geometry<const DIST: bool>(
    b: &Belief,
    c: &mut Cone,
    n: usize,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { geometry_avx2::<DIST>(b, c, n, q, lik) };
    }
    geometry_any::<DIST>(b, c, n, q, lik)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn geometry_avx2<const DIST: bool>(
    b: &Belief,
    c: &mut Cone,
    n: usize,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
) {
    geometry_any::<DIST>(b, c, n, q, lik)
}

/// Each branch's value computed and the right one selected.
#[inline(always)]
fn geometry_any<const DIST: bool>(
    b: &Belief,
    c: &mut Cone,
    n: usize,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
) {
    let n2 = lik.near_m * lik.near_m;
    let a = lik.along;
    // The gather first, so that the arithmetic below is one loop without branches (which
    // the compiler vectorises).
    for t in 0..n {
        c.p[t] = b.p[c.k[t]];
        c.lp[t] = b.ln_p[c.k[t]];
    }
    for t in 0..n {
        let (dx, dy) = (q.x - c.cx[t], q.y - c.cy[t]);
        if DIST {
            c.d[t] = (dx * dx + dy * dy).sqrt();
        }
        // `PlumeLikelihood::offset`; upwind of the source its near field, downwind the plume.
        let (x, y) = (dx * a.x + dy * a.y, dy * a.x - dx * a.y);
        let up = x <= 0.0;
        let du = x * x + y * y;
        let mx = lik.meander * x;
        let w2 = n2 + lik.spread_m * x + mx * mx;
        // pre = h / near upwind, h / w downwind; arg = -0.5 du / near^2 or -0.5 y^2 / w^2:
        // one division each, of the operands of the lane's branch.
        c.pre[t] = lik.hits_m / if up { lik.near_m } else { w2.sqrt() };
        let (num, den) = if up {
            (-0.5 * du, n2)
        } else {
            (-0.5 * y * y, w2)
        };
        c.arg[t] = num / den;
    }
}

/// Adds the first `n` cone cells gathered to the sums, in their order.
fn add_cone<const DIST: bool>(
    belief: &Belief,
    s: &mut Sums,
    c: &mut Cone,
    n: usize,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
) {
    let (eps, b) = (lik.eps, lik.evidence);
    geometry::<DIST>(belief, c, n, q, lik);
    // Per cell: m = 1 - exp(-Lambda) (`PlumeLikelihood::plume`), the detection's likelihood
    // f and the non-detection's 1 - f, their logarithms and their powers b.
    exp_into(&c.arg[..n], &mut c.m);
    for t in 0..n {
        let lambda = c.pre[t] * c.m[t];
        c.arg[t] = -lambda;
    }
    exp_m1_into(&c.arg[..n], &mut c.m);
    for t in 0..n {
        c.m[t] = -c.m[t];
    }
    for t in 0..n {
        let v = eps + (1.0 - eps) * c.m[t];
        c.f[0][t] = v;
        c.f[1][t] = 1.0 - v;
    }
    for o in 0..2 {
        ln_into(&c.f[o][..n], &mut c.lf[o]);
        if b == 1.0 {
            c.fb[o][..n].copy_from_slice(&c.f[o][..n]);
        } else {
            // b ln f, then its exponential, in place.
            for t in 0..n {
                c.fb[o][t] = b * c.lf[o][t];
            }
            let blf = c.fb[o];
            exp_into(&blf[..n], &mut c.fb[o]);
        }
    }
    for t in 0..n {
        if c.m[t] <= 0.0 {
            continue;
        }
        let (p, lp, d) = (c.p[t], c.lp[t], c.d[t]);
        s.mc += p;
        s.sc += p * lp;
        if DIST {
            s.dc += p * d;
        }
        for (o, a) in s.acc.iter_mut().enumerate() {
            let (f, lf, fb) = (c.f[o][t], c.lf[o][t], c.fb[o][t]);
            a[0] += p * f;
            a[1] += p * fb;
            a[2] += p * fb * (lp + b * lf);
            if DIST {
                a[3] += p * fb * d;
            }
        }
    }
}
