//! The expected-entropy pass as first written: one loop over the cells, every value computed
//! where it is used. [`Belief::outcomes`] computes the same values in the same order in
//! batches; this one stays as the reference it is tested against (the two are equal to the
//! bit) and benchmarked beside (`cargo bench --bench nav -- "infotaxis decision"`).

use nalgebra::Point2;

use super::{Belief, Outcomes, PlumeLikelihood};

impl Belief {
    /// [`Belief::outcomes`] in one straightforward loop over the cells.
    pub fn outcomes_reference(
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
        let (mut m_all, mut s_all, mut d_all) = (0.0, 0.0, 0.0);
        let (mut mc, mut sc, mut dc) = (0.0, 0.0, 0.0);
        let mut acc = [[0.0f64; 4]; 2];
        for k in 0..self.p.len() {
            let p = self.p[k];
            if p <= 0.0 {
                continue;
            }
            let c = self.centre(k);
            let (dx, dy) = (q.x - c.x, q.y - c.y);
            let d2 = dx * dx + dy * dy;
            if d2 <= r2 {
                continue;
            }
            let lp = self.ln_p[k];
            let d = d2.sqrt();
            m_all += p;
            s_all += p * lp;
            d_all += p * d;
            let (x, y) = lik.offset(q, c.x, c.y);
            let m = lik.plume(x, y);
            if m <= 0.0 {
                continue;
            }
            mc += p;
            sc += p * lp;
            dc += p * d;
            let f = eps + (1.0 - eps) * m;
            for (a, f) in acc.iter_mut().zip([f, 1.0 - f]) {
                let lf = f.ln();
                let fb = if b == 1.0 { f } else { (b * lf).exp() };
                a[0] += p * f;
                a[1] += p * fb;
                a[2] += p * fb * (lp + b * lf);
                a[3] += p * fb * d;
            }
        }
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
