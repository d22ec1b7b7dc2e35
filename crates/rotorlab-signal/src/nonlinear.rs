//! Nonlinear tools for chaos diagnostics: phase-plane data, once-per-revolution Poincaré
//! sections from the keyphasor, time-delay embedding (delay from the first minimum of the
//! mutual information or from the autocorrelation, dimension from false nearest neighbours),
//! the correlation dimension (Grassberger–Procaccia) and the largest Lyapunov exponent
//! (Rosenstein).
//!
//! # Embedding (docs/signals-advanced.md)
//! A scalar series x_n becomes the points y_i = (x_i, x_{i+τ}, …, x_{i+(m−1)τ}),
//! i = 0 … N − (m−1)τ − 1, with the delay τ in samples and the dimension m. Distances are
//! Euclidean. Pairs of points closer in time than the Theiler window w (|i − j| ≤ w samples)
//! are not used as neighbours or in the correlation sum: they are close because the trajectory
//! is continuous, not because it returns.
//!
//! # References
//! - Grassberger & Procaccia (1983), Physica D 9, 189–208: C(r) = #{pairs with |y_i − y_j| < r}
//!   / #pairs; D2 = d ln C / d ln r in the scaling region (Hénon 1.21 ± 0.01, Lorenz 2.05 ±
//!   0.01).
//! - Rosenstein, Collins & De Luca (1993), Physica D 65, 117–134: each point's nearest neighbour
//!   (outside the Theiler window) is followed; ⟨ln d_j(k)⟩ against k Δt has the slope λ₁.
//! - Kennel, Brown & Abarbanel (1992), Phys. Rev. A 45, 3403: false nearest neighbours with
//!   R_tol = 15 and A_tol = 2.
//! - Fraser & Swinney (1986), Phys. Rev. A 33, 1134: the delay at the first minimum of the
//!   mutual information.

use crate::channel::Signal;
use crate::error::{Result, SignalError};
use crate::order::AngleModel;
use rotorlab_core::Warning;
use serde::Serialize;
use std::f64::consts::PI;

/// Phase-plane data: displacement against velocity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhasePlane {
    /// times, s
    pub time_s: Vec<f64>,
    /// the samples, in `units`
    pub x: Vec<f64>,
    /// dx/dt, in `velocity_units`
    pub velocity: Vec<f64>,
    /// unit of x
    pub units: String,
    /// unit of the velocity (`units/s`)
    pub velocity_units: String,
}

/// The derivative of uniformly sampled data: central differences inside (error (ωΔt)²/6
/// relative for a tone at ω), second-order one-sided differences at the ends.
pub fn derivative(x: &[f64], fs_hz: f64) -> Vec<f64> {
    let n = x.len();
    if n < 3 {
        return vec![0.0; n];
    }
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        d[i] = 0.5 * (x[i + 1] - x[i - 1]) * fs_hz;
    }
    d[0] = (-1.5 * x[0] + 2.0 * x[1] - 0.5 * x[2]) * fs_hz;
    d[n - 1] = (1.5 * x[n - 1] - 2.0 * x[n - 2] + 0.5 * x[n - 3]) * fs_hz;
    d
}

/// Phase-plane data (x, dx/dt) of a signal, every `step`-th sample.
pub fn phase_plane(sig: &Signal, step: usize) -> Result<PhasePlane> {
    if sig.len() < 3 {
        return Err(SignalError::invalid(
            "phase plane",
            format!(
                "channel '{}' has {} samples; at least 3 are needed",
                sig.meta.name,
                sig.len()
            ),
        ));
    }
    let step = step.max(1);
    let v = derivative(&sig.samples, sig.fs_hz);
    Ok(PhasePlane {
        time_s: (0..sig.len()).step_by(step).map(|i| sig.time(i)).collect(),
        x: sig.samples.iter().step_by(step).copied().collect(),
        velocity: v.into_iter().step_by(step).collect(),
        units: sig.meta.unit.symbol.clone(),
        velocity_units: format!("{}/s", sig.meta.unit.symbol),
    })
}

/// One point of a Poincaré section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoincarePoint {
    /// time of the section crossing, s
    pub time_s: f64,
    /// revolution number (k of θ = 2πk + phase)
    pub revolution: i64,
    /// first coordinate (x)
    pub x: f64,
    /// second coordinate (the second probe, or dx/dt)
    pub y: f64,
}

/// A once-per-revolution Poincaré section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Poincare {
    /// shaft angle of the section after each keyphasor mark, degrees
    pub phase_deg: f64,
    /// name and unit of the first coordinate
    pub x_label: String,
    /// name and unit of the second coordinate
    pub y_label: String,
    /// the points, one per revolution
    pub points: Vec<PoincarePoint>,
    /// the period in revolutions (1: synchronous motion, 2: a ½X subharmonic, …), decided from
    /// the median return distances d_p and the tolerance τ = `period_tolerance`: p = 1 when
    /// d_1 < τ; otherwise the smallest p ≤ `max_period` with d_p < τ, provided the one-revolution
    /// return is clearly not a return (d_1 ≥ 2τ) and d_p < d_1/2; `None`: not periodic up to
    /// `max_period` revolutions (quasi-periodic, chaotic, noisy), or undecided because d_1 is
    /// between τ and 2τ (warning `poincare_marginal`)
    pub period: Option<usize>,
    /// for p = 1 … max_period, the median return distance |P_{k+p} − P_k| relative to the
    /// RMS distance of the points from their centroid plus the RMS of the signal
    pub return_distance: Vec<f64>,
    /// τ = [`PERIOD_TOLERANCE`] + the timing allowance: the median relative distance by which a
    /// section point moves when its instant moves by one sample (a keyphasor edge sampled as a
    /// step is located only to within a sample, so the marks, and the points, scatter by that
    /// much from revolution to revolution)
    pub period_tolerance: f64,
    /// notes
    pub warnings: Vec<Warning>,
}

/// Relative return distance under which a Poincaré section counts as periodic.
pub const PERIOD_TOLERANCE: f64 = 0.05;

/// Poincaré section of x (and y, or dx/dt without y) sampled once per revolution at the shaft
/// angle `phase_deg` after each keyphasor mark (4-point cubic interpolation between samples).
pub fn poincare(
    x: &Signal,
    y: Option<&Signal>,
    model: &AngleModel,
    phase_deg: f64,
    max_period: usize,
) -> Result<Poincare> {
    if let Some(y) = y {
        crate::orbit::check_pair(x, y)?;
    }
    if !phase_deg.is_finite() {
        return Err(SignalError::invalid(
            "phase",
            format!("section phase {phase_deg}° must be finite"),
        ));
    }
    let vel;
    let (second, y_label) = match y {
        Some(s) => (s, format!("{} ({})", s.meta.name, s.meta.unit.symbol)),
        None => {
            let mut v = x.clone();
            v.samples = derivative(&x.samples, x.fs_hz);
            vel = v;
            (
                &vel,
                format!("d{}/dt ({}/s)", x.meta.name, x.meta.unit.symbol),
            )
        }
    };
    let (a, b) = model.span();
    let t_end = x.time(x.len().saturating_sub(1));
    let (ta, tb) = (a.max(x.t0_s), b.min(t_end));
    let ph = phase_deg.to_radians();
    let mut points = Vec::new();
    if tb > ta {
        let tha = model.angle(ta).unwrap_or(0.0);
        let thb = model.angle(tb).unwrap_or(0.0);
        let k0 = ((tha - ph) / (2.0 * PI)).ceil() as i64;
        let k1 = ((thb - ph) / (2.0 * PI)).floor() as i64;
        for k in k0..=k1 {
            let Some(t) = model.time_of_angle(2.0 * PI * k as f64 + ph) else {
                continue;
            };
            if let (Some(px), Some(py)) = (
                crate::orbit::sample_at(x, t),
                crate::orbit::sample_at(second, t),
            ) {
                points.push(PoincarePoint {
                    time_s: t,
                    revolution: k,
                    x: px,
                    y: py,
                });
            }
        }
    }
    if points.len() < 2 {
        return Err(SignalError::invalid(
            "keyphasor",
            format!(
                "the record holds {} section point(s): at least two revolutions are needed",
                points.len()
            ),
        ));
    }
    // scale: RMS spread of the points plus the RMS of each coordinate's signal, so that a
    // section that collapses to one point still has a scale
    let rms = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (v.iter().map(|a| (a - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
    };
    let (sx, sy) = (rms(&x.samples), rms(&second.samples));
    let n = points.len() as f64;
    let (cx, cy) = (
        points.iter().map(|p| p.x).sum::<f64>() / n,
        points.iter().map(|p| p.y).sum::<f64>() / n,
    );
    let spread = (points
        .iter()
        .map(|p| {
            ((p.x - cx) / sx.max(f64::MIN_POSITIVE)).powi(2)
                + ((p.y - cy) / sy.max(f64::MIN_POSITIVE)).powi(2)
        })
        .sum::<f64>()
        / n)
        .sqrt();
    // timing allowance: the relative move of a point for a one-sample shift of its instant
    let dt = 0.5 / x.fs_hz;
    let mut moves: Vec<f64> = points
        .iter()
        .filter_map(|p| {
            let (x0, x1) = (
                crate::orbit::sample_at(x, p.time_s - dt)?,
                crate::orbit::sample_at(x, p.time_s + dt)?,
            );
            let (y0, y1) = (
                crate::orbit::sample_at(second, p.time_s - dt)?,
                crate::orbit::sample_at(second, p.time_s + dt)?,
            );
            Some(
                (((x1 - x0) / sx.max(f64::MIN_POSITIVE)).powi(2)
                    + ((y1 - y0) / sy.max(f64::MIN_POSITIVE)).powi(2))
                .sqrt(),
            )
        })
        .collect();
    moves.sort_by(f64::total_cmp);
    let allowance = moves.get(moves.len() / 2).copied().unwrap_or(0.0) / (spread + 1.0);
    let tol = PERIOD_TOLERANCE + allowance;
    let mut ret = Vec::new();
    let mut warnings = Vec::new();
    for p in 1..=max_period.max(1) {
        if points.len() <= p + 1 {
            break;
        }
        let mut d: Vec<f64> = points
            .windows(p + 1)
            .map(|w| {
                let (u, v) = (&w[0], &w[p]);
                (((v.x - u.x) / sx.max(f64::MIN_POSITIVE)).powi(2)
                    + ((v.y - u.y) / sy.max(f64::MIN_POSITIVE)).powi(2))
                .sqrt()
            })
            .collect();
        d.sort_by(f64::total_cmp);
        let med = d[d.len() / 2] / (spread + 1.0);
        ret.push(med);
    }
    let period = match ret.first() {
        Some(&d1) if d1 < tol => Some(1),
        Some(&d1) if d1 >= 2.0 * tol => ret
            .iter()
            .enumerate()
            .skip(1)
            .find(|(_, d)| **d < tol && **d < 0.5 * d1)
            .map(|(i, _)| i + 1),
        Some(&d1) => {
            warnings.push(Warning::new(
                "poincare_marginal",
                format!(
                    "the one-revolution return distance {d1:.4} is just above the tolerance {tol:.4}: nearly synchronous motion with scatter (noise, keyphasor timing); the period is not decided"
                ),
            ));
            None
        }
        None => None,
    };
    if points.len() < 4 * max_period.max(1) {
        warnings.push(Warning::new(
            "poincare_few_points",
            format!(
                "{} section points: the period test up to {max_period} revolutions has few returns",
                points.len()
            ),
        ));
    }
    Ok(Poincare {
        phase_deg,
        x_label: format!("{} ({})", x.meta.name, x.meta.unit.symbol),
        y_label,
        points,
        period,
        return_distance: ret,
        period_tolerance: tol,
        warnings,
    })
}

/// A time-delay embedding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Embedding {
    /// embedding dimension m (≥ 1)
    pub dimension: usize,
    /// delay τ, samples (≥ 1)
    pub delay: usize,
}

impl Embedding {
    /// Number of embedded points of a series of `len` samples.
    pub fn n_points(&self, len: usize) -> usize {
        len.saturating_sub((self.dimension - 1) * self.delay)
    }

    /// The embedded points, row-major (`n_points × dimension`).
    pub fn points(&self, x: &[f64]) -> Result<Vec<f64>> {
        self.check(x.len())?;
        let m = self.n_points(x.len());
        let mut out = Vec::with_capacity(m * self.dimension);
        for i in 0..m {
            for k in 0..self.dimension {
                out.push(x[i + k * self.delay]);
            }
        }
        Ok(out)
    }

    fn check(&self, len: usize) -> Result<()> {
        if self.dimension == 0 || self.delay == 0 {
            return Err(SignalError::invalid(
                "embedding",
                format!(
                    "dimension {} and delay {} must both be at least 1",
                    self.dimension, self.delay
                ),
            ));
        }
        if self.n_points(len) < 10 {
            return Err(SignalError::invalid(
                "embedding",
                format!(
                    "a series of {len} samples gives {} points in dimension {} with delay {}: too few",
                    self.n_points(len),
                    self.dimension,
                    self.delay
                ),
            ));
        }
        Ok(())
    }
}

/// Normalised autocorrelation ρ(k) = Σ (x_i − x̄)(x_{i+k} − x̄) / Σ (x_i − x̄)², k = 0 … max_lag.
pub fn autocorrelation(x: &[f64], max_lag: usize) -> Vec<f64> {
    let n = x.len();
    let m = x.iter().sum::<f64>() / n.max(1) as f64;
    let c: Vec<f64> = x.iter().map(|v| v - m).collect();
    let c0: f64 = c.iter().map(|v| v * v).sum();
    (0..=max_lag.min(n.saturating_sub(1)))
        .map(|k| {
            if c0 == 0.0 {
                return 0.0;
            }
            c[..n - k]
                .iter()
                .zip(&c[k..])
                .map(|(a, b)| a * b)
                .sum::<f64>()
                / c0
        })
        .collect()
}

/// The first lag at which the autocorrelation falls to `level` or below (0 for the first zero
/// crossing, 1/e for the e-folding lag), linearly interpolated and rounded to a whole sample.
pub fn delay_from_autocorrelation(x: &[f64], max_lag: usize, level: f64) -> Option<usize> {
    let r = autocorrelation(x, max_lag);
    (1..r.len()).find(|&k| r[k] <= level).map(|k| {
        let f = (r[k - 1] - level) / (r[k - 1] - r[k]);
        ((k - 1) as f64 + f).round().max(1.0) as usize
    })
}

/// Average mutual information I(k) between x_i and x_{i+k}, nats, for k = 0 … max_lag, from a
/// 2-D histogram with `bins` equal-width bins per axis over the range of x.
pub fn mutual_information(x: &[f64], max_lag: usize, bins: usize) -> Vec<f64> {
    let n = x.len();
    let bins = bins.max(2);
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    if !(hi > lo) {
        return vec![0.0; max_lag + 1];
    }
    let idx: Vec<usize> = x
        .iter()
        .map(|v| (((v - lo) / (hi - lo) * bins as f64) as usize).min(bins - 1))
        .collect();
    (0..=max_lag.min(n.saturating_sub(2)))
        .map(|k| {
            let m = n - k;
            let mut joint = vec![0usize; bins * bins];
            let (mut pa, mut pb) = (vec![0usize; bins], vec![0usize; bins]);
            for i in 0..m {
                let (a, b) = (idx[i], idx[i + k]);
                joint[a * bins + b] += 1;
                pa[a] += 1;
                pb[b] += 1;
            }
            let mf = m as f64;
            let mut s = 0.0;
            for a in 0..bins {
                for b in 0..bins {
                    let c = joint[a * bins + b];
                    if c > 0 {
                        let p = c as f64 / mf;
                        s += p * (p / (pa[a] as f64 / mf * pb[b] as f64 / mf)).ln();
                    }
                }
            }
            s
        })
        .collect()
}

/// The index of the first local minimum of `v` (v[k] < v[k−1] and v[k] ≤ v[k+1]), k ≥ 1.
pub fn first_minimum(v: &[f64]) -> Option<usize> {
    (1..v.len().saturating_sub(1)).find(|&k| v[k] < v[k - 1] && v[k] <= v[k + 1])
}

/// The first local minimum of `v` after a centred moving average over 2 `half_width` + 1
/// points (shrinking at the ends; `v[0]` is left out of the average of its neighbours, since the
/// mutual information at lag 0 is the entropy, far above the rest). The histogram estimate of
/// the mutual information of a periodic or noisy record is jagged at the scale of a few lags;
/// the smoothing keeps those wiggles from being taken for the first minimum.
pub fn first_minimum_smoothed(v: &[f64], half_width: usize) -> Option<usize> {
    if v.len() < 3 {
        return None;
    }
    let n = v.len();
    let mut s = vec![v[0]; n];
    for (k, sk) in s.iter_mut().enumerate().skip(1) {
        let lo = k.saturating_sub(half_width).max(1);
        let hi = (k + half_width).min(n - 1);
        *sk = v[lo..=hi].iter().sum::<f64>() / (hi + 1 - lo) as f64;
    }
    first_minimum(&s)
}

/// Nearest-neighbour search over embedded points: indices sorted by the first coordinate,
/// scanned outwards until the first-coordinate gap exceeds the best distance.
struct Neighbours<'a> {
    pts: &'a [f64],
    dim: usize,
    order: Vec<usize>,
    rank: Vec<usize>,
    /// squared distance below which two points count as the same point
    dup2: f64,
}

/// Squared distance under which two embedded points are the same point (a repeated state, e.g.
/// a sampled sine whose period is a whole number of samples): (1e-9 × the RMS size)².
fn duplicate_d2(pts: &[f64], dim: usize) -> f64 {
    let n = (pts.len() / dim).max(1) as f64;
    let mut s = 0.0;
    for k in 0..dim {
        let m = pts.iter().skip(k).step_by(dim).sum::<f64>() / n;
        s += pts
            .iter()
            .skip(k)
            .step_by(dim)
            .map(|v| (v - m).powi(2))
            .sum::<f64>()
            / n;
    }
    (1e-9 * s.sqrt()).powi(2)
}

impl<'a> Neighbours<'a> {
    fn new(pts: &'a [f64], dim: usize, count: usize) -> Neighbours<'a> {
        let mut order: Vec<usize> = (0..count).collect();
        order.sort_by(|&a, &b| pts[a * dim].total_cmp(&pts[b * dim]));
        let mut rank = vec![0; count];
        for (r, &i) in order.iter().enumerate() {
            rank[i] = r;
        }
        Neighbours {
            pts,
            dim,
            order,
            rank,
            dup2: duplicate_d2(pts, dim),
        }
    }

    fn d2(&self, i: usize, j: usize) -> f64 {
        let (a, b) = (&self.pts[i * self.dim..], &self.pts[j * self.dim..]);
        (0..self.dim).map(|k| (a[k] - b[k]).powi(2)).sum()
    }

    /// The nearest point j ≠ i with |i − j| > theiler that is not a duplicate of i, with its
    /// squared distance.
    fn nearest(&self, i: usize, theiler: usize) -> Option<(usize, f64)> {
        let r = self.rank[i];
        let x0 = self.pts[i * self.dim];
        let mut best: Option<(usize, f64)> = None;
        let n = self.order.len();
        let consider = |j: usize, best: &mut Option<(usize, f64)>| {
            if i.abs_diff(j) <= theiler {
                return;
            }
            let d = self.d2(i, j);
            if d > self.dup2 && best.is_none_or(|(_, b)| d < b) {
                *best = Some((j, d));
            }
        };
        let (mut up, mut down) = (r + 1, r as isize - 1);
        loop {
            let bd = best.map(|b| b.1).unwrap_or(f64::INFINITY);
            let gu = (up < n).then(|| (self.pts[self.order[up] * self.dim] - x0).powi(2));
            let gd =
                (down >= 0).then(|| (self.pts[self.order[down as usize] * self.dim] - x0).powi(2));
            let go_up = gu.is_some_and(|g| g < bd);
            let go_down = gd.is_some_and(|g| g < bd);
            if !go_up && !go_down {
                break;
            }
            if go_up {
                consider(self.order[up], &mut best);
                up += 1;
            }
            if go_down {
                consider(self.order[down as usize], &mut best);
                down -= 1;
            }
        }
        best
    }
}

/// Options of [`false_nearest_neighbours`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FnnOptions {
    /// largest dimension tested
    pub max_dimension: usize,
    /// Kennel's R_tol: a neighbour is false if the added coordinate separates it by more than
    /// R_tol × its distance
    pub rtol: f64,
    /// Kennel's A_tol: or if its distance in m + 1 dimensions exceeds A_tol × the standard
    /// deviation of the series
    pub atol: f64,
    /// the chosen dimension is the first with a false fraction below this
    pub threshold: f64,
    /// Theiler window, samples
    pub theiler: usize,
}

impl Default for FnnOptions {
    fn default() -> Self {
        FnnOptions {
            max_dimension: 10,
            rtol: 15.0,
            atol: 2.0,
            threshold: 0.01,
            theiler: 0,
        }
    }
}

/// False nearest neighbours against the embedding dimension.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fnn {
    /// dimensions m tested
    pub dimensions: Vec<usize>,
    /// fraction of nearest neighbours in m dimensions that are false in m + 1
    pub false_fraction: Vec<f64>,
    /// the first m with a fraction below the threshold
    pub dimension: Option<usize>,
}

/// Kennel's false-nearest-neighbour test for dimensions 1 … max_dimension with the delay τ.
pub fn false_nearest_neighbours(x: &[f64], delay: usize, o: &FnnOptions) -> Result<Fnn> {
    if delay == 0 || o.max_dimension == 0 {
        return Err(SignalError::invalid(
            "fnn",
            "the delay and the largest dimension must be at least 1",
        ));
    }
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let ra = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    let mut dims = Vec::new();
    let mut frac = Vec::new();
    let mut chosen = None;
    for m in 1..=o.max_dimension {
        // points that also have the (m+1)-th coordinate
        let count = n.saturating_sub(m * delay);
        if count < 20 {
            break;
        }
        let e = Embedding {
            dimension: m,
            delay,
        };
        let pts = e.points(&x[..count + (m - 1) * delay])?;
        let nb = Neighbours::new(&pts, m, count);
        let (mut fals, mut total) = (0usize, 0usize);
        for i in 0..count {
            let Some((j, d2)) = nb.nearest(i, o.theiler) else {
                continue;
            };
            let extra = (x[i + m * delay] - x[j + m * delay]).abs();
            let r = d2.sqrt();
            total += 1;
            if extra / r > o.rtol || (d2 + extra * extra).sqrt() / ra > o.atol {
                fals += 1;
            }
        }
        let f = if total > 0 {
            fals as f64 / total as f64
        } else {
            0.0
        };
        dims.push(m);
        frac.push(f);
        if chosen.is_none() && f < o.threshold {
            chosen = Some(m);
            // one more dimension is shown to confirm, then stop
            if m + 1 > o.max_dimension {
                break;
            }
        } else if chosen.is_some() {
            break;
        }
    }
    Ok(Fnn {
        dimensions: dims,
        false_fraction: frac,
        dimension: chosen,
    })
}

/// Options of [`correlation_dimension`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CorrelationOptions {
    /// the embedding
    pub embedding: Embedding,
    /// Theiler window, samples
    pub theiler: usize,
    /// at most this many points are used (every k-th point of the embedded series)
    pub max_points: usize,
    /// radii per decade of the correlation sum
    pub radii_per_decade: usize,
    /// fit range of r (same unit as the series); default: the automatic scaling region
    pub fit_range: Option<(f64, f64)>,
    /// length of the automatic scaling region, decades of r
    pub fit_decades: f64,
}

impl CorrelationOptions {
    /// Defaults for an embedding: Theiler window 0, 4000 points, 10 radii per decade, automatic
    /// fit over 1 decade.
    pub fn new(embedding: Embedding) -> CorrelationOptions {
        CorrelationOptions {
            embedding,
            theiler: 0,
            max_points: 4000,
            radii_per_decade: 10,
            fit_range: None,
            fit_decades: 1.0,
        }
    }
}

/// A correlation-dimension estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CorrelationDimension {
    /// the embedding
    pub embedding: Embedding,
    /// radii r (unit of the series)
    pub radius: Vec<f64>,
    /// correlation sums C(r), fraction of pairs closer than r
    pub correlation_sum: Vec<f64>,
    /// local slopes d ln C / d ln r (central differences; NaN where undefined)
    pub local_slope: Vec<f64>,
    /// the r range of the fit
    pub fit_range: (f64, f64),
    /// D2: least-squares slope of ln C against ln r over the fit range
    pub dimension: f64,
    /// largest minus smallest local slope inside the fit range (a flatness measure)
    pub slope_spread: f64,
    /// points used and pairs counted
    pub n_points: usize,
    /// pairs counted
    pub n_pairs: usize,
    /// notes
    pub warnings: Vec<Warning>,
}

/// Least-squares slope of y against x.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

/// Thin the embedded points to at most `max` (every k-th).
fn thinned(pts: Vec<f64>, dim: usize, max: usize) -> (Vec<f64>, usize, usize) {
    let count = pts.len() / dim;
    let k = count.div_ceil(max.max(2)).max(1);
    if k == 1 {
        return (pts, count, 1);
    }
    let out: Vec<f64> = (0..count)
        .step_by(k)
        .flat_map(|i| pts[i * dim..(i + 1) * dim].to_vec())
        .collect();
    let c = out.len() / dim;
    (out, c, k)
}

/// Grassberger–Procaccia correlation dimension of a scalar series. The automatic scaling
/// region is the window of `fit_decades` of r, among radii with at least 200 pairs and
/// C(r) ≤ 0.2, over which the local slope varies least.
pub fn correlation_dimension(x: &[f64], o: &CorrelationOptions) -> Result<CorrelationDimension> {
    let e = o.embedding;
    let pts = e.points(x)?;
    let dim = e.dimension;
    let (pts, count, step) = thinned(pts, dim, o.max_points);
    let theiler = o.theiler.div_ceil(step);
    let rpd = o.radii_per_decade.max(2);
    // pair distances into log bins between r_min and r_max; repeated states (duplicates) are
    // not pairs
    let dup2 = duplicate_d2(&pts, dim);
    let d2_of = |i: usize, j: usize| -> f64 {
        (0..dim)
            .map(|k| (pts[i * dim + k] - pts[j * dim + k]).powi(2))
            .sum()
    };
    let mut r_max2: f64 = 0.0;
    let mut r_min2 = f64::INFINITY;
    let mut duplicates = 0usize;
    for i in 0..count {
        for j in (i + theiler + 1)..count {
            let d = d2_of(i, j);
            if d > dup2 {
                r_min2 = r_min2.min(d);
                r_max2 = r_max2.max(d);
            } else {
                duplicates += 1;
            }
        }
    }
    if !(r_max2 > 0.0) || !r_min2.is_finite() {
        return Err(SignalError::invalid(
            "correlation dimension",
            "all embedded points coincide: the series is constant or periodic with a whole number of samples per period",
        ));
    }
    let (lmin, lmax) = (0.5 * r_min2.log10(), 0.5 * r_max2.log10());
    let nb = (((lmax - lmin) * rpd as f64).ceil() as usize).max(2);
    let mut hist = vec![0usize; nb + 1];
    let mut pairs = 0usize;
    for i in 0..count {
        for j in (i + theiler + 1)..count {
            let d = d2_of(i, j);
            if d > dup2 {
                pairs += 1;
                let b = ((0.5 * d.log10() - lmin) * rpd as f64).floor();
                hist[(b.max(0.0) as usize).min(nb)] += 1;
            }
        }
    }
    // C(r_k) with r_k = 10^(lmin + (k+1)/rpd): pairs in bins 0 … k
    let mut radius = Vec::with_capacity(nb);
    let mut csum = Vec::with_capacity(nb);
    let mut cum = 0usize;
    let mut counts = Vec::with_capacity(nb);
    for (k, h) in hist.iter().enumerate().take(nb) {
        cum += h;
        radius.push(10f64.powf(lmin + (k + 1) as f64 / rpd as f64));
        csum.push(cum as f64 / pairs as f64);
        counts.push(cum);
    }
    let lr: Vec<f64> = radius.iter().map(|r| r.ln()).collect();
    let lc: Vec<f64> = csum
        .iter()
        .map(|c| if *c > 0.0 { c.ln() } else { f64::NAN })
        .collect();
    let m = radius.len();
    let mut ls = vec![f64::NAN; m];
    for k in 1..m.saturating_sub(1) {
        if lc[k - 1].is_finite() && lc[k + 1].is_finite() {
            ls[k] = (lc[k + 1] - lc[k - 1]) / (lr[k + 1] - lr[k - 1]);
        }
    }
    let mut warnings = Vec::new();
    if duplicates > 0 {
        warnings.push(Warning::new(
            "repeated_states",
            format!(
                "{duplicates} pairs of embedded points coincide (a state repeats exactly, e.g. a period of a whole number of samples): they are left out of the correlation sum"
            ),
        ));
    }
    let (ka, kb) = match o.fit_range {
        Some((a, b)) => {
            if !(a.is_finite() && b.is_finite() && 0.0 < a && a < b) {
                return Err(SignalError::invalid(
                    "fit range",
                    format!("fit range {a} .. {b} must be positive with low < high"),
                ));
            }
            let ka = radius.iter().position(|r| *r >= a).unwrap_or(m - 1);
            let kb = radius.iter().rposition(|r| *r <= b).unwrap_or(0);
            if kb < ka + 1 {
                return Err(SignalError::invalid(
                    "fit range",
                    format!(
                        "fit range {a} .. {b} holds fewer than two radii of {} .. {}",
                        radius[0],
                        radius[m - 1]
                    ),
                ));
            }
            (ka, kb)
        }
        None => {
            let w = ((o.fit_decades * rpd as f64).round() as usize).max(2);
            let ok: Vec<bool> = (0..m)
                .map(|k| counts[k] >= 200 && csum[k] <= 0.2 && ls[k].is_finite())
                .collect();
            let mut best: Option<(usize, f64)> = None;
            for s in 0..m.saturating_sub(w) {
                if !(s..=s + w).all(|k| ok[k]) {
                    continue;
                }
                let win = &ls[s..=s + w];
                let spread = win.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
                    - win.iter().cloned().fold(f64::INFINITY, f64::min);
                if best.is_none_or(|(_, b)| spread < b) {
                    best = Some((s, spread));
                }
            }
            match best {
                Some((s, _)) => (s, s + w),
                None => {
                    let why = if duplicates > 0 {
                        format!(
                            "; {duplicates} pairs of points coincide: the states repeat exactly (periodic motion sampled with a whole number of samples per period?)"
                        )
                    } else {
                        String::new()
                    };
                    return Err(SignalError::invalid(
                        "correlation dimension",
                        format!(
                            "no scaling region of {} decade(s) with at least 200 pairs and C(r) ≤ 0.2: use more points ({count} used) or give the fit range{why}",
                            o.fit_decades
                        ),
                    ));
                }
            }
        }
    };
    let d2 = slope(&lr[ka..=kb], &lc[ka..=kb]);
    let win: Vec<f64> = ls[ka..=kb]
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let spread = if win.is_empty() {
        f64::NAN
    } else {
        win.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - win.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    if spread > 0.2 * d2.abs().max(0.5) {
        warnings.push(Warning::new(
            "no_clear_scaling",
            format!(
                "the local slope varies by {spread:.2} over the fit range: no clear scaling region, D2 = {d2:.2} is doubtful"
            ),
        ));
    }
    if d2 > dim as f64 - 0.5 {
        warnings.push(Warning::new(
            "dimension_saturates_embedding",
            format!(
                "D2 = {d2:.2} is close to the embedding dimension {dim}: the series may be noise or need a larger dimension"
            ),
        ));
    }
    Ok(CorrelationDimension {
        embedding: e,
        radius,
        correlation_sum: csum,
        local_slope: ls,
        fit_range: (
            10f64.powf(lmin + (ka + 1) as f64 / rpd as f64),
            10f64.powf(lmin + (kb + 1) as f64 / rpd as f64),
        ),
        dimension: d2,
        slope_spread: spread,
        n_points: count,
        n_pairs: pairs,
        warnings,
    })
}

/// Options of [`largest_lyapunov`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LyapunovOptions {
    /// the embedding
    pub embedding: Embedding,
    /// sample interval, s (1 for a map: λ per iteration)
    pub dt: f64,
    /// Theiler window, samples (Rosenstein: the mean period); `None`: 1/mean frequency of the
    /// power spectrum
    pub theiler: Option<usize>,
    /// steps the neighbours are followed (default: the larger of 40 and 3 × the Theiler
    /// window)
    pub steps: Option<usize>,
    /// fit range of the divergence curve, steps (inclusive); default: automatic
    pub fit_steps: Option<(usize, usize)>,
    /// at most this many reference points (evenly spread)
    pub max_points: usize,
}

impl LyapunovOptions {
    /// Defaults: mean-period Theiler window, max(40, 3 × window) steps, automatic fit, 5000
    /// points.
    pub fn new(embedding: Embedding, dt: f64) -> LyapunovOptions {
        LyapunovOptions {
            embedding,
            dt,
            theiler: None,
            steps: None,
            fit_steps: None,
            max_points: 5000,
        }
    }
}

/// A largest-Lyapunov-exponent estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lyapunov {
    /// the embedding
    pub embedding: Embedding,
    /// Theiler window used, samples
    pub theiler: usize,
    /// k Δt for k = 0 … steps, in the unit of dt
    pub time: Vec<f64>,
    /// ⟨ln d_j(k)⟩ over the reference points (d in the unit of the series)
    pub mean_log_divergence: Vec<f64>,
    /// fit range, steps (inclusive)
    pub fit_steps: (usize, usize),
    /// λ₁: slope of the divergence curve over the fit range, per unit of dt (1/s, or per
    /// iteration for dt = 1), natural logarithm; `None` when the neighbours do not diverge
    /// (warning `no_divergence`: the curve rises by less than 1 nat over the steps followed, so
    /// its slope is the oscillation of the separations along a regular orbit, not a growth rate;
    /// regular motion has λ₁ = 0)
    pub exponent: Option<f64>,
    /// the least-squares slope of the divergence curve over the fit range, in the unit of
    /// `exponent` (equal to it when it is given)
    pub fit_slope: f64,
    /// reference points used
    pub n_points: usize,
    /// notes
    pub warnings: Vec<Warning>,
}

/// Mean period of a series from the centroid of its power spectrum, samples.
pub fn mean_period(x: &[f64]) -> usize {
    let n = x.len();
    let m = x.iter().sum::<f64>() / n.max(1) as f64;
    let c: Vec<f64> = x.iter().map(|v| v - m).collect();
    let spec = crate::fft::rfft(&c);
    let (mut sp, mut sfp) = (0.0, 0.0);
    for (k, z) in spec.iter().enumerate().skip(1) {
        let p = z.norm_sqr();
        sp += p;
        sfp += p * k as f64 / n as f64;
    }
    if sp == 0.0 || sfp == 0.0 {
        return 1;
    }
    ((sp / sfp).round() as usize).max(1)
}

/// Rosenstein's largest Lyapunov exponent. The automatic fit range covers the part of the
/// divergence curve between 30 % and 70 % of its total rise: past the initial transient (the
/// neighbour's separation turning into the most unstable direction) and before saturation at
/// the size of the attractor; it is at least 3 steps long.
pub fn largest_lyapunov(x: &[f64], o: &LyapunovOptions) -> Result<Lyapunov> {
    if !(o.dt.is_finite() && o.dt > 0.0) {
        return Err(SignalError::invalid(
            "dt",
            format!("sample interval {} must be positive", o.dt),
        ));
    }
    let theiler = o.theiler.unwrap_or_else(|| mean_period(x));
    let steps = o.steps.unwrap_or((3 * theiler).max(40));
    if steps < 4 {
        return Err(SignalError::invalid(
            "steps",
            format!("{steps} steps: at least 4 are needed to fit a slope"),
        ));
    }
    let e = o.embedding;
    let pts = e.points(x)?;
    let dim = e.dimension;
    let count = pts.len() / dim;
    let usable = count.saturating_sub(steps);
    if usable < 20 {
        return Err(SignalError::invalid(
            "lyapunov",
            format!(
                "{count} embedded points leave {usable} reference points for {steps} steps: use a longer series"
            ),
        ));
    }
    // neighbours among the points that can be followed for `steps`
    let nb = Neighbours::new(&pts, dim, usable);
    let stride = usable.div_ceil(o.max_points.max(1)).max(1);
    let mut sum = vec![0.0; steps + 1];
    let mut cnt = vec![0usize; steps + 1];
    let mut used = 0;
    for i in (0..usable).step_by(stride) {
        let Some((j, _)) = nb.nearest(i, theiler) else {
            continue;
        };
        used += 1;
        for k in 0..=steps {
            let d = nb.d2(i + k, j + k);
            if d > 0.0 {
                sum[k] += 0.5 * d.ln();
                cnt[k] += 1;
            }
        }
    }
    if used == 0 {
        return Err(SignalError::invalid(
            "lyapunov",
            format!("no point has a neighbour outside the Theiler window of {theiler} samples"),
        ));
    }
    let y: Vec<f64> = sum
        .iter()
        .zip(&cnt)
        .map(|(s, c)| if *c > 0 { s / *c as f64 } else { f64::NAN })
        .collect();
    let time: Vec<f64> = (0..=steps).map(|k| k as f64 * o.dt).collect();
    let mut warnings = Vec::new();
    let y0 = y[0];
    let ymax = y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let rise = ymax - y0;
    let (ka, kb) = match o.fit_steps {
        Some((a, b)) => {
            if !(a < b && b <= steps) {
                return Err(SignalError::invalid(
                    "fit steps",
                    format!("fit steps {a} .. {b} must satisfy low < high ≤ {steps}"),
                ));
            }
            (a, b)
        }
        None => {
            let at = |f: f64| {
                (0..=steps)
                    .find(|&k| y[k] >= y0 + f * rise)
                    .unwrap_or(steps)
            };
            let ka = at(0.3);
            let kb = at(0.7).max(ka + 3).min(steps);
            (ka.min(kb - 3), kb)
        }
    };
    let lam = slope(&time[ka..=kb], &y[ka..=kb]);
    let diverges = rise >= 1.0;
    if !diverges {
        warnings.push(Warning::new(
            "no_divergence",
            format!(
                "the neighbours separate by a factor of only {:.2} over {steps} steps: no exponential divergence (regular motion, λ₁ = 0); λ₁ is not estimated (the slope {lam:.4} of the curve over steps {ka} .. {kb} is the oscillation of the separations, not a growth rate)",
                rise.exp()
            ),
        ));
    } else if o.fit_steps.is_none() {
        // saturation: the last tenth of the curve should be flatter than the fitted part
        let k9 = steps - steps / 10;
        let tail = (y[steps] - y[k9]) / (time[steps] - time[k9]);
        if tail > 0.5 * lam {
            warnings.push(Warning::new(
                "divergence_not_saturated",
                format!(
                    "the divergence curve still rises at the end of the {steps} steps followed (slope {tail:.3} against λ = {lam:.3}): follow more steps"
                ),
            ));
        }
    }
    Ok(Lyapunov {
        embedding: e,
        theiler,
        time,
        mean_log_divergence: y,
        fit_steps: (ka, kb),
        exponent: diverges.then_some(lam),
        fit_slope: lam,
        n_points: used,
        warnings,
    })
}
