//! Values and parameter derivatives of the piecewise and sigmoidal families, per MATLAB's
//! documented formulas and its branch conventions at the breakpoints (the derivative at a
//! breakpoint is the one of the branch MATLAB evaluates there). Each writes
//! d mu / d p_k into `d[k]` (MATLAB parameter order) and returns mu.

/// trimf [a b c]: 0 outside (a, c), rising (x - a)/(b - a), falling (c - x)/(c - b), 1 at b.
pub(super) fn tri(x: f64, [a, b, c]: [f64; 3], d: &mut [f64]) -> f64 {
    if x == b {
        return 1.0;
    }
    if x <= a || x >= c {
        return 0.0;
    }
    if x < b {
        let w = b - a;
        d[0] = (x - b) / (w * w);
        d[1] = -(x - a) / (w * w);
        (x - a) / w
    } else {
        let w = c - b;
        d[1] = (c - x) / (w * w);
        d[2] = (x - b) / (w * w);
        (c - x) / w
    }
}

/// trapmf [a b c d]: min of the rising edge (1 from b on) and the falling edge (1 up to c).
pub(super) fn trap(x: f64, [a, b, c, e]: [f64; 4], d: &mut [f64]) -> f64 {
    let mut g1 = [0.0; 2];
    let y1 = if x >= b {
        1.0
    } else if x < a {
        0.0
    } else {
        let w = b - a;
        g1 = [(x - b) / (w * w), -(x - a) / (w * w)];
        (x - a) / w
    };
    let mut g2 = [0.0; 2];
    let y2 = if x <= c {
        1.0
    } else if x > e {
        0.0
    } else {
        let w = e - c;
        g2 = [(e - x) / (w * w), (x - c) / (w * w)];
        (e - x) / w
    };
    if y1 <= y2 {
        d[..2].copy_from_slice(&g1);
        y1
    } else {
        d[2..4].copy_from_slice(&g2);
        y2
    }
}

/// A Gaussian's value and derivatives [d/dsigma, d/dc].
#[inline]
fn gauss(x: f64, sigma: f64, c: f64) -> (f64, [f64; 2]) {
    let dx = x - c;
    let s2 = sigma * sigma;
    let mu = (-(dx * dx) / (2.0 * s2)).exp();
    (mu, [mu * dx * dx / (s2 * sigma), mu * dx / s2])
}

/// gauss2mf [sigma1 c1 sigma2 c2]: the left Gaussian for x <= c1 (else 1) times the right
/// one for x >= c2 (else 1).
pub(super) fn gauss2(x: f64, [s1, c1, s2, c2]: [f64; 4], d: &mut [f64]) -> f64 {
    let (y1, g1) = if x <= c1 {
        gauss(x, s1, c1)
    } else {
        (1.0, [0.0; 2])
    };
    let (y2, g2) = if x >= c2 {
        gauss(x, s2, c2)
    } else {
        (1.0, [0.0; 2])
    };
    d[0] = g1[0] * y2;
    d[1] = g1[1] * y2;
    d[2] = g2[0] * y1;
    d[3] = g2[1] * y1;
    y1 * y2
}

/// sigmf [a c]: value and derivatives [d/da, d/dc].
#[inline]
pub(super) fn sig(x: f64, a: f64, c: f64) -> (f64, [f64; 2]) {
    let s = 1.0 / (1.0 + (-a * (x - c)).exp());
    let slope = s * (1.0 - s);
    (s, [slope * (x - c), -a * slope])
}

/// sigmf [a c] into `d`.
pub(super) fn sigmf(x: f64, [a, c]: [f64; 2], d: &mut [f64]) -> f64 {
    let (s, g) = sig(x, a, c);
    d[..2].copy_from_slice(&g);
    s
}

/// dsigmf [a1 c1 a2 c2]: |sigmf [a1 c1] - sigmf [a2 c2]| (MATLAB's definition).
pub(super) fn dsig(x: f64, [a1, c1, a2, c2]: [f64; 4], d: &mut [f64]) -> f64 {
    let (s1, g1) = sig(x, a1, c1);
    let (s2, g2) = sig(x, a2, c2);
    let diff = s1 - s2;
    let sign = if diff < 0.0 { -1.0 } else { 1.0 };
    d[0] = sign * g1[0];
    d[1] = sign * g1[1];
    d[2] = -sign * g2[0];
    d[3] = -sign * g2[1];
    diff.abs()
}

/// psigmf [a1 c1 a2 c2]: sigmf [a1 c1] times sigmf [a2 c2].
pub(super) fn psig(x: f64, [a1, c1, a2, c2]: [f64; 4], d: &mut [f64]) -> f64 {
    let (s1, g1) = sig(x, a1, c1);
    let (s2, g2) = sig(x, a2, c2);
    d[0] = g1[0] * s2;
    d[1] = g1[1] * s2;
    d[2] = g2[0] * s1;
    d[3] = g2[1] * s1;
    s1 * s2
}

/// smf [a b]: 0 up to a, 2((x-a)/(b-a))^2 up to the midpoint, 1 - 2((x-b)/(b-a))^2 up to b,
/// then 1; with a >= b MATLAB's step at (a + b)/2.
pub(super) fn smf(x: f64, [a, b]: [f64; 2], d: &mut [f64]) -> f64 {
    if a >= b {
        return if x >= 0.5 * (a + b) { 1.0 } else { 0.0 };
    }
    if x <= a {
        return 0.0;
    }
    if x >= b {
        return 1.0;
    }
    let w = b - a;
    let w2 = w * w;
    if x <= 0.5 * (a + b) {
        let u = (x - a) / w;
        d[0] = 4.0 * u * (x - b) / w2;
        d[1] = -4.0 * u * (x - a) / w2;
        2.0 * u * u
    } else {
        let v = (x - b) / w;
        d[0] = -4.0 * v * (x - b) / w2;
        d[1] = 4.0 * v * (x - a) / w2;
        1.0 - 2.0 * v * v
    }
}

/// zmf [a b]: the mirror of smf, 1 up to a and 0 from b on; with a >= b MATLAB's step
/// down at (a + b)/2.
pub(super) fn zmf(x: f64, [a, b]: [f64; 2], d: &mut [f64]) -> f64 {
    if a >= b {
        return if x <= 0.5 * (a + b) { 1.0 } else { 0.0 };
    }
    if x <= a {
        return 1.0;
    }
    if x >= b {
        return 0.0;
    }
    let w = b - a;
    let w2 = w * w;
    if x <= 0.5 * (a + b) {
        let u = (x - a) / w;
        d[0] = -4.0 * u * (x - b) / w2;
        d[1] = 4.0 * u * (x - a) / w2;
        1.0 - 2.0 * u * u
    } else {
        let v = (x - b) / w;
        d[0] = 4.0 * v * (x - b) / w2;
        d[1] = -4.0 * v * (x - a) / w2;
        2.0 * v * v
    }
}

/// pimf [a b c d]: smf [a b] times zmf [c d] (MATLAB's definition).
pub(super) fn pi(x: f64, [a, b, c, e]: [f64; 4], d: &mut [f64]) -> f64 {
    let mut gs = [0.0; 2];
    let mut gz = [0.0; 2];
    let s = smf(x, [a, b], &mut gs);
    let z = zmf(x, [c, e], &mut gz);
    d[0] = gs[0] * z;
    d[1] = gs[1] * z;
    d[2] = gz[0] * s;
    d[3] = gz[1] * s;
    s * z
}
