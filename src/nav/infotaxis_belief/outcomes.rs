//! [`Belief::outcomes`] in batches: a row's cells are first measured against the point in a
//! loop without branches (which the compiler vectorises: four lanes under AVX2), the cells
//! of the plume's cone then gathered a chunk at a time, their likelihoods and logarithms
//! computed in tight loops (`vmath`, no accumulator living across a call into libm), and
//! the chunk summed in cell order. Every value is the one the straightforward loop
//! (`reference`) computes, by the same operations, and every sum adds the same terms in the
//! same order: the results are equal to the bit.

use nalgebra::Point2;

use super::vmath::{exp_into, exp_m1_into, ln_into};
use super::{Belief, Outcomes, PlumeLikelihood};

/// Cone cells gathered before their likelihoods are computed.
const CHUNK: usize = 256;

/// Cells of a row measured at once.
const BLOCK: usize = 64;

/// The cone cells of one chunk: what the sums need of each, and the likelihood's parts.
struct Cone {
    /// Probability, ln p, distance to the point (m).
    p: [f64; CHUNK],
    lp: [f64; CHUNK],
    d: [f64; CHUNK],
    /// The cell upwind of the point's source (x <= 0), x^2 + y^2 then, and y^2 and w^2
    /// downwind (`PlumeLikelihood::lambda`).
    up: [bool; CHUNK],
    du: [f64; CHUNK],
    y: [f64; CHUNK],
    w2: [f64; CHUNK],
    /// Lambda = pre exp(arg).
    pre: [f64; CHUNK],
    arg: [f64; CHUNK],
    /// Per outcome (a detection, none): f, ln f, f^b; `m` holds exp(arg), then 1 - exp(-Lambda).
    m: [f64; CHUNK],
    f: [[f64; CHUNK]; 2],
    lf: [[f64; CHUNK]; 2],
    fb: [[f64; CHUNK]; 2],
}

/// A block of a row measured against the point: per cell, whether it counts (p > 0, outside
/// the capture disk), whether it lies in the cone, its distance (or squared distance) and
/// the cone's geometry (as in [`Cone`]).
struct Block {
    keep: [bool; BLOCK],
    cone: [bool; BLOCK],
    d: [f64; BLOCK],
    up: [bool; BLOCK],
    du: [f64; BLOCK],
    y: [f64; BLOCK],
    w2: [f64; BLOCK],
}

/// The running sums of [`Belief::outcomes`] (see there).
#[derive(Default)]
struct Sums {
    m_all: f64,
    s_all: f64,
    d_all: f64,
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
        self.outcomes_with::<true>(q, lik, capture_m)
    }

    /// The expected entropy (nats) after moving to `q` ([`Belief::outcomes`]; a search that
    /// ends has entropy 0): infotaxis's objective (Vergassola et al. 2007). The distances,
    /// which it does not need, are not computed.
    pub fn expected_entropy(&self, q: &Point2<f64>, lik: &PlumeLikelihood, capture_m: f64) -> f64 {
        self.outcomes_with::<false>(q, lik, capture_m)
            .expected_entropy()
    }

    /// [`Belief::outcomes`]; its distances 0 unless `DIST`.
    fn outcomes_with<const DIST: bool>(
        &self,
        q: &Point2<f64>,
        lik: &PlumeLikelihood,
        capture_m: f64,
    ) -> Outcomes {
        let (eps, b) = (lik.eps, lik.evidence);
        let r2 = capture_m * capture_m;
        // Cells not in the capture disk: mass, sum p ln p and sum p d (d: the distance to q)
        // of all and of the cone; per outcome o (a detection, none) over the cone: chance
        // sum p f, posterior mass w = sum p f^b, t = sum p f^b (ln p + b ln f), sum p f^b d.
        let mut s = Sums::default();
        let mut cone = Box::new(Cone {
            p: [0.0; CHUNK],
            lp: [0.0; CHUNK],
            d: [0.0; CHUNK],
            up: [false; CHUNK],
            du: [0.0; CHUNK],
            y: [0.0; CHUNK],
            w2: [0.0; CHUNK],
            pre: [0.0; CHUNK],
            arg: [0.0; CHUNK],
            m: [0.0; CHUNK],
            f: [[0.0; CHUNK]; 2],
            lf: [[0.0; CHUNK]; 2],
            fb: [[0.0; CHUNK]; 2],
        });
        let mut blk = Block {
            keep: [false; BLOCK],
            cone: [false; BLOCK],
            d: [0.0; BLOCK],
            up: [false; BLOCK],
            du: [0.0; BLOCK],
            y: [0.0; BLOCK],
            w2: [0.0; BLOCK],
        };
        let g = self.cells;
        // The centres of the columns, as `Cells::centre` computes them.
        let xs: Vec<f64> = (0..g.nx)
            .map(|i| g.x_min + (i as f64 + 0.5) * g.cell_m)
            .collect();
        // Cone cells gathered in `cone`.
        let mut n = 0;
        for j in 0..g.ny {
            let cy = g.y_min + (j as f64 + 0.5) * g.cell_m;
            for i0 in (0..g.nx).step_by(BLOCK) {
                let i1 = (i0 + BLOCK).min(g.nx);
                let k0 = j * g.nx + i0;
                let p = &self.p[k0..k0 + (i1 - i0)];
                let lp = &self.ln_p[k0..k0 + (i1 - i0)];
                measure::<DIST>(&mut blk, p, &xs[i0..i1], cy, q, lik, r2);
                // Without branches: a cell that does not count adds +0, which leaves every
                // sum as it is (none is ever -0: they start at +0).
                for t in 0..p.len() {
                    let (keep, p, lp, d) = (blk.keep[t], p[t], lp[t], blk.d[t]);
                    s.m_all += if keep { p } else { 0.0 };
                    s.s_all += if keep { p * lp } else { 0.0 };
                    if DIST {
                        s.d_all += if keep { p * d } else { 0.0 };
                    }
                    let c = n;
                    cone.p[c] = p;
                    cone.lp[c] = lp;
                    cone.d[c] = d;
                    cone.up[c] = blk.up[t];
                    cone.du[c] = blk.du[t];
                    cone.y[c] = blk.y[t];
                    cone.w2[c] = blk.w2[t];
                    n += usize::from(keep && blk.cone[t]);
                    if n == CHUNK {
                        add_cone::<DIST>(&mut s, &mut cone, n, lik, eps, b);
                        n = 0;
                    }
                }
            }
        }
        add_cone::<DIST>(&mut s, &mut cone, n, lik, eps, b);
        let Sums {
            m_all,
            s_all,
            d_all,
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

/// Lambda = pre exp(arg) of the first `n` cone cells, as `PlumeLikelihood::lambda` computes
/// it; AVX2 where the CPU has it.
fn lambda_parts(c: &mut Cone, n: usize, lik: &PlumeLikelihood) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { lambda_parts_avx2(c, n, lik) };
    }
    lambda_parts_any(c, n, lik)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn lambda_parts_avx2(c: &mut Cone, n: usize, lik: &PlumeLikelihood) {
    lambda_parts_any(c, n, lik)
}

#[inline(always)]
fn lambda_parts_any(c: &mut Cone, n: usize, lik: &PlumeLikelihood) {
    let n2 = lik.near_m * lik.near_m;
    let pre_up = lik.hits_m / lik.near_m;
    for t in 0..n {
        let (y, w2) = (c.y[t], c.w2[t]);
        c.pre[t] = if c.up[t] {
            pre_up
        } else {
            lik.hits_m / w2.sqrt()
        };
        c.arg[t] = if c.up[t] {
            -0.5 * c.du[t] / n2
        } else {
            -0.5 * y * y / w2
        };
    }
}

/// Measures a block of a row (probabilities `p`, column centres `xs`, row centre `cy`, m)
/// against the point `q`; AVX2 where the CPU has it (the same operations, four at a time).
#[inline]
fn measure<const DIST: bool>(
    blk: &mut Block,
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { measure_avx2::<DIST>(blk, p, xs, cy, q, lik, r2) };
    }
    measure_any::<DIST>(blk, p, xs, cy, q, lik, r2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn measure_avx2<const DIST: bool>(
    blk: &mut Block,
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) {
    measure_any::<DIST>(blk, p, xs, cy, q, lik, r2)
}

/// The cell tests and `PlumeLikelihood::lambda`'s geometry and cone test, as the reference
/// computes them, each branch's value computed and the right one selected. The tests are
/// the negations of the reference's `continue` conditions, so that a NaN goes where it goes
/// there.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn measure_any<const DIST: bool>(
    blk: &mut Block,
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) {
    let n2 = lik.near_m * lik.near_m;
    let a = lik.along;
    for t in 0..p.len() {
        let (dx, dy) = (q.x - xs[t], q.y - cy);
        let d2 = dx * dx + dy * dy;
        blk.keep[t] = !(p[t] <= 0.0) && !(d2 <= r2);
        blk.d[t] = if DIST { d2.sqrt() } else { d2 };
        // `PlumeLikelihood::offset`; upwind of the source its near field, downwind the plume.
        let (x, y) = (dx * a.x + dy * a.y, dy * a.x - dx * a.y);
        let up = x <= 0.0;
        let du = x * x + y * y;
        let mx = lik.meander * x;
        let w2 = n2 + lik.spread_m * x + mx * mx;
        blk.cone[t] = if up {
            !(du > 25.0 * n2)
        } else {
            !(y * y > 25.0 * w2)
        };
        blk.up[t] = up;
        blk.du[t] = du;
        blk.y[t] = y;
        blk.w2[t] = w2;
    }
}

/// Adds the first `n` cone cells gathered to the sums, in their order.
fn add_cone<const DIST: bool>(
    s: &mut Sums,
    c: &mut Cone,
    n: usize,
    lik: &PlumeLikelihood,
    eps: f64,
    b: f64,
) {
    lambda_parts(c, n, lik);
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
