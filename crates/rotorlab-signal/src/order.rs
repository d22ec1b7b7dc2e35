//! Keyphasor and order analysis: pulse detection, speed, shaft angle, computed order tracking
//! (resampling to the angle domain), nX vectors per revolution or per speed step (Bode and polar
//! data), tracking band-pass filters, tacholess speed, cascade and spectrogram.
//!
//! # Phase convention (docs/conventions.md, docs/signals.md)
//! The shaft angle θ is 0 at each once-per-revolution pulse and grows with rotation. A component
//! of order n is written x(θ) = A cos(nθ − φ): φ is the **phase lag** in degrees of the nX cycle,
//! in [0°, 360°), from the keyphasor pulse to the next positive peak of the nX component (the
//! instrument convention). The complex 0-pk vector is X = A e^{−iφ}, so φ = −arg X.
//!
//! # Shaft angle between pulses
//! θ(t) is a piecewise cubic Hermite curve through the pulse times (θ = 2πk at pulse k) with
//! slopes from the three-point formula on the uneven grid. It reproduces a constant speed and a
//! constant acceleration exactly (θ quadratic in t).

use crate::channel::Signal;
use crate::error::{Result, SignalError};
use crate::spectrum::{SpectrumOptions, amplitude_spectrum};
use crate::units::Amplitude;
use num_complex::Complex64;
use rotorlab_core::Warning;
use serde::Serialize;
use std::f64::consts::PI;

/// The pulse edge that marks a revolution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    /// upward crossing of the threshold (a notch read as a rise, or a projection)
    #[default]
    Rising,
    /// downward crossing (a notch seen by a proximity probe as a gap increase reads as a rise of
    /// the negative gap voltage; pick the edge that the installation gives)
    Falling,
}

/// Options of the keyphasor pulse detector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
pub struct KeyphasorOptions {
    /// trigger level in the channel's unit (default: the midpoint of the signal's range)
    pub threshold: Option<f64>,
    /// hysteresis: after a trigger, the signal must go back past threshold ∓ hysteresis before
    /// the next one (default: 10 % of the signal's range)
    pub hysteresis: Option<f64>,
    /// edge
    pub edge: Edge,
    /// pulses per revolution (1 for a keyphasor; more for a multi-tooth tachometer)
    pub pulses_per_rev: usize,
}

/// Times of the threshold crossings of a pulse channel, s, each linearly interpolated between
/// the two samples around it (exact for an edge that is linear over those two samples).
pub fn pulse_times(
    x: &[f64],
    fs_hz: f64,
    t0_s: f64,
    channel: &str,
    o: &KeyphasorOptions,
) -> Result<Vec<f64>> {
    crate::channel::check_fs(channel, fs_hz)?;
    crate::channel::check_finite(channel, x, fs_hz, t0_s)?;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let none = |why: String| SignalError::NoPulses {
        channel: channel.to_string(),
        detail: why,
    };
    if x.len() < 2 || !(hi > lo) {
        return Err(none(format!(
            "the signal is constant ({lo}); no pulses to detect"
        )));
    }
    let thr = o.threshold.unwrap_or(0.5 * (lo + hi));
    let hyst = o.hysteresis.unwrap_or(0.1 * (hi - lo)).abs();
    let s = match o.edge {
        Edge::Rising => 1.0,
        Edge::Falling => -1.0,
    };
    // work on s·x so that the edge is always a rise
    let mut armed = s * x[0] < s * thr;
    let mut out = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (s * x[i - 1], s * x[i]);
        if !armed {
            if b < s * thr - hyst {
                armed = true;
            }
            continue;
        }
        if a < s * thr && b >= s * thr {
            let frac = (s * thr - a) / (b - a);
            out.push(t0_s + (i as f64 - 1.0 + frac) / fs_hz);
            armed = false;
        }
    }
    if out.is_empty() {
        return Err(none(format!(
            "no {} crossing of the threshold {thr} (signal range {lo} .. {hi}, hysteresis {hyst}); give --threshold",
            if s > 0.0 { "rising" } else { "falling" }
        )));
    }
    Ok(out)
}

/// Shaft angle θ(t) as a monotone piecewise cubic Hermite curve through (t_k, θ_k).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AngleModel {
    /// knot times, s (strictly increasing)
    pub t: Vec<f64>,
    /// shaft angle at the knots, rad (strictly increasing)
    pub theta: Vec<f64>,
    /// dθ/dt at the knots, rad/s
    pub rate: Vec<f64>,
    /// whether θ = 0 is a keyphasor mark (false for a tacholess estimate: phases are then
    /// relative)
    pub referenced: bool,
}

impl AngleModel {
    /// A model through the knots; slopes by the three-point formula (exact for quadratics),
    /// one-sided at the ends.
    pub fn new(t: Vec<f64>, theta: Vec<f64>, referenced: bool) -> Result<AngleModel> {
        let n = t.len();
        if n < 2 || theta.len() != n {
            return Err(SignalError::invalid(
                "speed",
                format!("{n} reference times are too few: at least 2 revolutions are needed"),
            ));
        }
        for k in 1..n {
            if !(t[k] > t[k - 1]) || !(theta[k] > theta[k - 1]) {
                return Err(SignalError::invalid(
                    "speed",
                    format!(
                        "reference times must increase: {} s follows {} s",
                        t[k],
                        t[k - 1]
                    ),
                ));
            }
        }
        let mut rate = vec![0.0; n];
        if n == 2 {
            let r = (theta[1] - theta[0]) / (t[1] - t[0]);
            rate = vec![r, r];
        } else {
            // derivative of the parabola through three points, at each of them
            let d3 = |i: usize, at: usize| -> f64 {
                let (x0, x1, x2) = (t[i], t[i + 1], t[i + 2]);
                let (y0, y1, y2) = (theta[i], theta[i + 1], theta[i + 2]);
                let x = t[at];
                y0 * ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2))
                    + y1 * ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2))
                    + y2 * ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1))
            };
            rate[0] = d3(0, 0);
            for (k, r) in rate.iter_mut().enumerate().take(n - 1).skip(1) {
                *r = d3(k - 1, k);
            }
            rate[n - 1] = d3(n - 3, n - 1);
        }
        for (k, r) in rate.iter_mut().enumerate() {
            // keep the curve monotone: a slope must be positive
            if *r <= 0.0 {
                let seg = if k + 1 < n { k } else { k - 1 };
                *r = (theta[seg + 1] - theta[seg]) / (t[seg + 1] - t[seg]);
            }
        }
        Ok(AngleModel {
            t,
            theta,
            rate,
            referenced,
        })
    }

    /// From once-per-revolution times: θ_k = 2π k.
    pub fn from_revolutions(times_s: &[f64]) -> Result<AngleModel> {
        let th = (0..times_s.len()).map(|k| 2.0 * PI * k as f64).collect();
        AngleModel::new(times_s.to_vec(), th, true)
    }

    /// Time span covered, s.
    pub fn span(&self) -> (f64, f64) {
        (self.t[0], *self.t.last().expect("at least 2 knots"))
    }

    fn segment(&self, t: f64) -> Option<usize> {
        let (a, b) = self.span();
        if !(t >= a && t <= b) {
            return None;
        }
        let k = self.t.partition_point(|&v| v <= t);
        Some(k.saturating_sub(1).min(self.t.len() - 2))
    }

    fn hermite(&self, k: usize, t: f64) -> (f64, f64) {
        let h = self.t[k + 1] - self.t[k];
        let s = (t - self.t[k]) / h;
        let (p0, p1) = (self.theta[k], self.theta[k + 1]);
        let (m0, m1) = (self.rate[k] * h, self.rate[k + 1] * h);
        let s2 = s * s;
        let s3 = s2 * s;
        let v = (2.0 * s3 - 3.0 * s2 + 1.0) * p0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * p1
            + (s3 - s2) * m1;
        let d = ((6.0 * s2 - 6.0 * s) * p0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * p1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        (v, d)
    }

    /// θ(t), rad; `None` outside the span.
    pub fn angle(&self, t: f64) -> Option<f64> {
        self.segment(t).map(|k| self.hermite(k, t).0)
    }

    /// Shaft speed at t, rpm.
    pub fn speed_rpm(&self, t: f64) -> Option<f64> {
        self.segment(t)
            .map(|k| self.hermite(k, t).1 * 60.0 / (2.0 * PI))
    }

    /// The time at which θ(t) = θ (Newton in the segment, safeguarded by bisection).
    pub fn time_of_angle(&self, theta: f64) -> Option<f64> {
        let last = *self.theta.last()?;
        if !(theta >= self.theta[0] && theta <= last) {
            return None;
        }
        let k = self
            .theta
            .partition_point(|&v| v <= theta)
            .saturating_sub(1)
            .min(self.t.len() - 2);
        let (mut lo, mut hi) = (self.t[k], self.t[k + 1]);
        let frac = (theta - self.theta[k]) / (self.theta[k + 1] - self.theta[k]);
        let mut t = lo + frac * (hi - lo);
        for _ in 0..50 {
            let (v, d) = self.hermite(k, t);
            let f = v - theta;
            if f.abs() <= 1e-13 * theta.abs().max(1.0) {
                break;
            }
            if f > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let tn = t - f / d;
            t = if d > 0.0 && tn > lo && tn < hi {
                tn
            } else {
                0.5 * (lo + hi)
            };
        }
        Some(t)
    }
}

/// Speed of one revolution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RevSpeed {
    /// start of the revolution, s
    pub start_s: f64,
    /// its end, s
    pub end_s: f64,
    /// mean speed over the revolution, 60/(end − start), rpm
    pub speed_rpm: f64,
}

/// Once-per-revolution times from a keyphasor (or tachometer) channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tacho {
    /// times of the reference marks (one per revolution), s
    pub rev_times_s: Vec<f64>,
    /// options used
    pub options: KeyphasorOptions,
    /// notes
    pub warnings: Vec<Warning>,
}

impl Tacho {
    /// Detect the pulses of a keyphasor channel. With `pulses_per_rev` p > 1, every p-th pulse
    /// is a revolution mark (starting with the first).
    ///
    /// With one pulse per revolution, the pulse train is checked against its local period (a
    /// robust line through the 32 intervals around each one, [`repair_pulses`]): an interval shorter than 0.6× it is an extra pulse
    /// (a double trigger, a glitch), and the pulse whose removal leaves the interval nearer the
    /// period is removed; an interval of k = 2, 3, … periods (within ±0.25 period) is k − 1
    /// missed pulses, inserted at equal spacing. Both give the warning `keyphasor_repaired`
    /// with the count and the first times; an interval that is neither (1.5× or 0.6–0.75×, say)
    /// is left and warned `keyphasor_irregular`, with every such revolution counted. With
    /// p > 1 (a wheel whose teeth may be uneven) the pulses are kept and only the revolution
    /// marks are checked for irregular intervals. (QA: a
    /// missed pulse made a 750 rpm "revolution" with a 2X of 42 µm in a Bode table.)
    pub fn from_signal(kp: &Signal, o: &KeyphasorOptions) -> Result<Tacho> {
        let p = o.pulses_per_rev.max(1);
        let raw = pulse_times(&kp.samples, kp.fs_hz, kp.t0_s, &kp.meta.name, o)?;
        let mut warnings = Vec::new();
        // a multi-pulse wheel may have uneven teeth: its pulses are kept, and only its
        // revolution marks are checked
        let (pulses, repair) = if p == 1 {
            repair_pulses(&raw)
        } else {
            let marks: Vec<f64> = raw.iter().step_by(p).copied().collect();
            let irregular_s = repair_pulses(&marks).1.irregular_s;
            (
                raw,
                PulseRepair {
                    irregular_s,
                    ..PulseRepair::default()
                },
            )
        };
        let list = |v: &[f64]| {
            let mut s = v
                .iter()
                .take(5)
                .map(|t| format!("{t:.4} s"))
                .collect::<Vec<_>>()
                .join(", ");
            if v.len() > 5 {
                s.push_str(", …");
            }
            s
        };
        if !repair.inserted_s.is_empty() || !repair.removed_s.is_empty() {
            warnings.push(Warning::new(
                "keyphasor_repaired",
                format!(
                    "keyphasor '{}': {} missed pulse(s) inserted{}{} and {} extra pulse(s) removed{}{} against the local pulse period; check --threshold and the probe's target",
                    kp.meta.name,
                    repair.inserted_s.len(),
                    if repair.inserted_s.is_empty() { "" } else { " at " },
                    list(&repair.inserted_s),
                    repair.removed_s.len(),
                    if repair.removed_s.is_empty() { "" } else { " at " },
                    list(&repair.removed_s),
                ),
            ));
        }
        if !repair.irregular_s.is_empty() {
            warnings.push(Warning::new(
                "keyphasor_irregular",
                format!(
                    "keyphasor '{}': {} pulse interval(s) are neither one pulse period nor a whole number of them (starting at {}); the speed and the phases of those revolutions are doubtful (missed or extra pulse? check --threshold)",
                    kp.meta.name,
                    repair.irregular_s.len(),
                    list(&repair.irregular_s),
                ),
            ));
        }
        let revs: Vec<f64> = pulses.iter().step_by(p).copied().collect();
        if revs.len() < 2 {
            return Err(SignalError::NoPulses {
                channel: kp.meta.name.clone(),
                detail: format!(
                    "{} pulse(s) found: at least two revolutions are needed for a speed",
                    pulses.len()
                ),
            });
        }
        Ok(Tacho {
            rev_times_s: revs,
            options: *o,
            warnings,
        })
    }

    /// Speed of every revolution.
    pub fn speeds(&self) -> Vec<RevSpeed> {
        self.rev_times_s
            .windows(2)
            .map(|w| RevSpeed {
                start_s: w[0],
                end_s: w[1],
                speed_rpm: 60.0 / (w[1] - w[0]),
            })
            .collect()
    }

    /// The shaft-angle model through the marks.
    pub fn angle_model(&self) -> Result<AngleModel> {
        AngleModel::from_revolutions(&self.rev_times_s)
    }
}

/// What [`repair_pulses`] changed.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PulseRepair {
    /// times of the inserted (missed) pulses, s
    pub inserted_s: Vec<f64>,
    /// times of the removed (extra) pulses, s
    pub removed_s: Vec<f64>,
    /// start times of the intervals left irregular, s
    pub irregular_s: Vec<f64>,
}

/// Half-width of the window of intervals that gives a pulse interval its expected length.
const PERIOD_WINDOW: usize = 16;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// The expected length of interval `i` from its neighbours `d[j]`, |j − i| ≤ 16, `i` left out:
/// a Theil–Sen line through them (the median of the pairwise slopes, then the median
/// intercept) evaluated at `i`. Robust to a minority of missed or extra pulses in the window
/// and unbiased on a run-up or coast-down, at the record's ends too (a plain median of a
/// one-sided window lags a speed ramp).
fn local_period(d: &[f64], i: usize) -> f64 {
    let lo = i.saturating_sub(PERIOD_WINDOW);
    let hi = (i + PERIOD_WINDOW + 1).min(d.len());
    let js: Vec<usize> = (lo..hi).filter(|j| *j != i).collect();
    if js.is_empty() {
        return d[i];
    }
    let mut slopes = Vec::with_capacity(js.len() * js.len() / 2);
    for (k, &a) in js.iter().enumerate() {
        for &b in &js[k + 1..] {
            slopes.push((d[b] - d[a]) / (b as f64 - a as f64));
        }
    }
    let slope = if slopes.is_empty() {
        0.0
    } else {
        median(&mut slopes)
    };
    let mut icept: Vec<f64> = js
        .iter()
        .map(|&j| d[j] - slope * (j as f64 - i as f64))
        .collect();
    median(&mut icept)
}

/// Missed and extra pulses of a pulse train, against the local period (a robust line through
/// the 32 neighbouring intervals, `local_period`): extra pulses first (an interval below 0.6 period: the pulse whose
/// removal leaves the merged interval nearer the period goes), then missed ones (an interval of
/// k ≥ 2 periods within ±0.25: k − 1 pulses at equal spacing). Intervals that are neither are
/// reported as irregular. Fewer than 4 pulses are returned as they are.
pub fn repair_pulses(pulses: &[f64]) -> (Vec<f64>, PulseRepair) {
    let mut r = PulseRepair::default();
    let mut t = pulses.to_vec();
    if t.len() < 4 {
        return (t, r);
    }
    // extra pulses: remove one at a time (each removal changes the neighbours' intervals),
    // resuming the scan just before it
    let mut from = 0;
    loop {
        let d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let Some(i) = (from..d.len()).find(|&i| d[i] < 0.6 * local_period(&d, i)) else {
            break;
        };
        from = i.saturating_sub(1);
        if t.len() <= 3 {
            break;
        }
        let per = local_period(&d, i);
        // remove pulse i + 1 (merged interval d[i] + d[i+1]) or pulse i (d[i-1] + d[i])
        let after = (i + 1 < d.len()).then(|| (d[i] + d[i + 1] - per).abs());
        let before = (i > 0).then(|| (d[i - 1] + d[i] - per).abs());
        let k = match (before, after) {
            (Some(b), Some(a)) if b < a => i,
            (Some(_), None) => i,
            _ => i + 1,
        };
        r.removed_s.push(t.remove(k));
    }
    // missed pulses
    let d: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    let mut out = Vec::with_capacity(t.len());
    for i in 0..d.len() {
        out.push(t[i]);
        let per = local_period(&d, i);
        let ratio = d[i] / per;
        let k = ratio.round();
        if k >= 2.0 && (ratio - k).abs() <= 0.25 {
            for j in 1..k as usize {
                let tj = t[i] + d[i] * j as f64 / k;
                out.push(tj);
                r.inserted_s.push(tj);
            }
        } else if !(0.75..=1.25).contains(&ratio) {
            r.irregular_s.push(t[i]);
        }
    }
    out.push(t[t.len() - 1]);
    r.removed_s.sort_by(f64::total_cmp);
    (out, r)
}

/// Options of [`tacholess`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TacholessOptions {
    /// order of the dominant component that is followed (1 for 1X)
    pub order: f64,
    /// speed range to search, rpm
    pub min_rpm: f64,
    /// speed range to search, rpm
    pub max_rpm: f64,
    /// frame length of the short-time spectra
    pub nfft: usize,
    /// overlap of the frames, fraction
    pub overlap: f64,
}

/// Speed and angle without a keyphasor: the peak of the `order` component is followed frame by
/// frame (Hann, interpolated peak) inside the band order × [min, max] rpm, and the angle is the
/// integral of the speed. θ = 0 is not a mark on the shaft: phases relative to it are
/// arbitrary (the model is `referenced: false`).
pub fn tacholess(x: &[f64], fs_hz: f64, t0_s: f64, o: &TacholessOptions) -> Result<AngleModel> {
    tacholess_checked(x, fs_hz, t0_s, o).map(|(m, _)| m)
}

/// A frame whose followed peak stands less than this many times above the median line of its
/// search band is weak: the band then holds no clear component, and the peak is noise (a
/// noise-only band's largest line is about 3× its median: Rayleigh-distributed amplitudes,
/// a few hundred to a few thousand lines).
pub const TACHOLESS_WEAK_PEAK: f64 = 6.0;

/// [`tacholess`] with what is doubtful: `tacholess_weak_component` when the followed peak
/// stands less than [`TACHOLESS_WEAK_PEAK`] times above its band's median in some frames
/// (the speed there follows noise), and `tacholess_phase_not_refined` when a phase
/// refinement pass was not applied (the component's phase runs backwards where it vanishes,
/// or the record is shorter than 4 revolutions): the frame-speed angle is then kept, with
/// its drift.
pub fn tacholess_checked(
    x: &[f64],
    fs_hz: f64,
    t0_s: f64,
    o: &TacholessOptions,
) -> Result<(AngleModel, Vec<Warning>)> {
    if !(o.order > 0.0 && o.min_rpm > 0.0 && o.max_rpm > o.min_rpm) {
        return Err(SignalError::invalid(
            "tacholess",
            format!(
                "order {} and speed range {} .. {} rpm must be positive and increasing",
                o.order, o.min_rpm, o.max_rpm
            ),
        ));
    }
    let n = o.nfft;
    let so = SpectrumOptions {
        nfft: n,
        overlap: 0.0,
        ..Default::default()
    };
    let step = ((1.0 - o.overlap) * n as f64).round().max(1.0) as usize;
    let (flo, fhi) = (o.order * o.min_rpm / 60.0, o.order * o.max_rpm / 60.0);
    let mut tk = Vec::new();
    let mut fr = Vec::new();
    let mut weak = Vec::new();
    let mut band = Vec::new();
    for s in crate::spectrum::frame_starts(x.len(), n, step) {
        let sp = amplitude_spectrum(&x[s..s + n], fs_hz, "", &so)?;
        let k0 = ((flo / sp.resolution_hz).floor() as usize).max(1);
        let k1 = ((fhi / sp.resolution_hz).ceil() as usize).min(sp.amplitude.len() - 2);
        if k0 >= k1 {
            return Err(SignalError::invalid(
                "tacholess",
                format!("the band {flo} .. {fhi} Hz holds no line of a {n}-point spectrum"),
            ));
        }
        let k = (k0..=k1)
            .max_by(|&i, &j| sp.amplitude[i].total_cmp(&sp.amplitude[j]))
            .expect("non-empty band");
        let p = crate::spectrum::interpolate_peak(&sp, k);
        let t_mid = t0_s + (s as f64 + n as f64 / 2.0) / fs_hz;
        tk.push(t_mid);
        fr.push(p.frequency_hz / o.order);
        band.clear();
        band.extend_from_slice(&sp.amplitude[k0..=k1]);
        let mid = band.len() / 2;
        let median = *band.select_nth_unstable_by(mid, f64::total_cmp).1;
        if !(sp.amplitude[k] > TACHOLESS_WEAK_PEAK * median) {
            weak.push(t_mid);
        }
    }
    if tk.len() < 3 {
        return Err(SignalError::invalid(
            "tacholess",
            format!(
                "{} frames of {n} samples: the record is too short to follow a speed",
                tk.len()
            ),
        ));
    }
    // θ by the trapezoidal rule on the speed samples; the Hermite slopes then follow the speed
    let mut th = vec![0.0; tk.len()];
    for k in 1..tk.len() {
        th[k] = th[k - 1] + PI * (fr[k] + fr[k - 1]) * (tk[k] - tk[k - 1]);
    }
    let n_frames = tk.len();
    let mut m = AngleModel::new(tk, th, false)?;
    m.rate = fr.iter().map(|f| 2.0 * PI * f).collect();
    // the frame-by-frame speed carries errors of a fraction of a line that the integral turns
    // into a drifting angle; the phase of the followed component itself corrects it
    let mut warnings = Vec::new();
    if let (Some(a), Some(b)) = (weak.first(), weak.last()) {
        warnings.push(Warning::new(
            "tacholess_weak_component",
            format!(
                "the order-{} component stands less than {TACHOLESS_WEAK_PEAK}x above the median of its search band in {} of {} frames (between {a:.2} and {b:.2} s): the speed there follows noise; check the speed range and the order, or use a keyphasor",
                o.order,
                weak.len(),
                n_frames,
            ),
        ));
    }
    for pass in 0..TACHOLESS_PHASE_PASSES {
        let (refined, why) = refine_by_phase(x, fs_hz, t0_s, &m, o.order)?;
        match why {
            None => m = refined,
            Some(why) => {
                warnings.push(Warning::new(
                    "tacholess_phase_not_refined",
                    format!(
                        "phase refinement pass {} of the tacholess angle not applied ({why}): the frame-speed angle is kept, and its phases may drift over the record",
                        pass + 1
                    ),
                ));
                break;
            }
        }
    }
    Ok((m, warnings))
}

/// Phase-demodulation passes of [`tacholess`].
pub const TACHOLESS_PHASE_PASSES: usize = 2;

/// One phase-demodulation pass: the signal resampled on the model's angle θ_c (64 samples per
/// revolution) is multiplied by e^{−i n θ_c} and averaged over one revolution (which removes
/// the other whole orders, and the conjugate term); the phase of the average is
/// n (θ − θ_c) − φ for the component A cos(nθ − φ), so θ_c + (its change)/n follows the
/// component's own phase. Knots every revolution (the average spans one: closer knots would
/// only differentiate its noise into the speed).
fn refine_by_phase(
    x: &[f64],
    fs_hz: f64,
    t0_s: f64,
    m: &AngleModel,
    order: f64,
) -> Result<(AngleModel, Option<&'static str>)> {
    const SPR: usize = 64;
    let a = resample_angle(x, fs_hz, t0_s, m, SPR)?;
    let n = a.samples.len();
    if n < 4 * SPR {
        return Ok((m.clone(), Some("the record is shorter than 4 revolutions")));
    }
    let dth = 2.0 * PI / SPR as f64;
    let mut cs = Vec::with_capacity(n + 1);
    cs.push(Complex64::new(0.0, 0.0));
    for (j, v) in a.samples.iter().enumerate() {
        let th = a.theta_start + j as f64 * dth;
        let z = Complex64::from_polar(*v, -order * th);
        cs.push(cs[j] + z);
    }
    let half = SPR / 2;
    let mut t = Vec::new();
    let mut th = Vec::new();
    let mut prev: Option<f64> = None;
    let mut first = 0.0;
    for j in (half..n - half).step_by(SPR) {
        let avg = cs[j + half] - cs[j - half];
        if avg.norm() == 0.0 {
            continue;
        }
        let mut ph = avg.arg();
        if let Some(p) = prev {
            ph = p + (ph - p + PI).rem_euclid(2.0 * PI) - PI;
        } else {
            first = ph;
        }
        prev = Some(ph);
        let theta = a.theta_start + j as f64 * dth + (ph - first) / order;
        if th.last().is_some_and(|&l| theta <= l) {
            // a phase that runs backwards (the component vanishes there): keep the coarse model
            return Ok((
                m.clone(),
                Some("the component's phase runs backwards where it vanishes"),
            ));
        }
        t.push(a.times_s[j]);
        th.push(theta);
    }
    if t.len() < 3 {
        return Ok((m.clone(), Some("fewer than 3 revolutions with a component")));
    }
    Ok((AngleModel::new(t, th, false)?, None))
}

/// A signal resampled to uniform shaft-angle increments.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AngleSignal {
    /// samples at θ_j = θ_start + j Δθ, Δθ = 2π / samples_per_rev
    pub samples: Vec<f64>,
    /// samples per revolution
    pub samples_per_rev: usize,
    /// θ of the first sample, rad (0 for a keyphasor model: the first mark)
    pub theta_start: f64,
    /// time of each sample, s
    pub times_s: Vec<f64>,
}

/// 4-point cubic Lagrange interpolation of x at fractional sample position u.
pub(crate) fn lagrange4(x: &[f64], u: f64) -> f64 {
    let n = x.len();
    let i = u.floor() as isize;
    let f = u - i as f64;
    let at = |k: isize| x[k.clamp(0, n as isize - 1) as usize];
    let (xm1, x0, x1, x2) = (at(i - 1), at(i), at(i + 1), at(i + 2));
    -f * (f - 1.0) * (f - 2.0) / 6.0 * xm1 + (f + 1.0) * (f - 1.0) * (f - 2.0) / 2.0 * x0
        - (f + 1.0) * f * (f - 2.0) / 2.0 * x1
        + (f + 1.0) * f * (f - 1.0) / 6.0 * x2
}

/// Largest angle-domain signal [`resample_angle`] builds without a larger signal: 2^24
/// samples (or 64 × the signal's length); beyond it the call is refused.
pub const MAX_ANGLE_SAMPLES: usize = 1 << 24;

/// Computed order tracking: resample x to `samples_per_rev` points per revolution over the
/// whole revolutions covered by both the signal and the angle model, by 4-point cubic
/// interpolation in time (error ≈ (ωΔt)⁴/24 for a component at ω: 4·10⁻⁶ at fs/60). Components
/// above the Nyquist frequency of the angle sampling (samples_per_rev/2 orders) alias: low-pass
/// the signal first. A speed reference turning faster than fs/2 on average, or an angle signal
/// longer than [`MAX_ANGLE_SAMPLES`] (or 64 × the signal), is refused (`speed`,
/// `samples_per_rev`).
pub fn resample_angle(
    x: &[f64],
    fs_hz: f64,
    t0_s: f64,
    model: &AngleModel,
    samples_per_rev: usize,
) -> Result<AngleSignal> {
    if samples_per_rev < 4 {
        return Err(SignalError::invalid(
            "samples_per_rev",
            format!("{samples_per_rev} samples per revolution: at least 4 are needed"),
        ));
    }
    let t_end = t0_s + (x.len() as f64 - 1.0) / fs_hz;
    let (a, b) = model.span();
    let (ta, tb) = (a.max(t0_s), b.min(t_end));
    if !(tb > ta) {
        return Err(SignalError::invalid(
            "speed",
            format!(
                "the speed reference ({a} .. {b} s) does not overlap the signal ({t0_s} .. {t_end} s)"
            ),
        ));
    }
    let th_a = model.angle(ta).expect("inside the span");
    let th_b = model.angle(tb).expect("inside the span");
    // start on a whole revolution of the model's angle
    let rev0 = (th_a / (2.0 * PI)).ceil();
    let theta_start = rev0 * 2.0 * PI;
    let dth = 2.0 * PI / samples_per_rev as f64;
    let nrev = ((th_b - theta_start) / (2.0 * PI)).floor();
    if nrev < 1.0 {
        return Err(SignalError::invalid(
            "speed",
            "the signal and the speed reference share less than one whole revolution",
        ));
    }
    // a speed reference turning faster than fs/2 (more than a revolution per two samples)
    // aliases and would ask for more angle samples than memory holds
    let span_samples = (tb - ta) * fs_hz;
    if nrev > 0.5 * span_samples + 1.0 {
        return Err(SignalError::invalid(
            "speed",
            format!(
                "the speed reference turns {nrev:.3e} revolutions in {:.6} s ({:.3e} Hz on average), above fs/2 = {} Hz: the speed or the sample rate is wrong",
                tb - ta,
                nrev / (tb - ta),
                fs_hz / 2.0
            ),
        ));
    }
    let m_f = nrev * samples_per_rev as f64;
    if m_f > MAX_ANGLE_SAMPLES.max(64 * x.len()) as f64 {
        return Err(SignalError::invalid(
            "samples_per_rev",
            format!(
                "{nrev:.0} revolutions × {samples_per_rev} samples per revolution = {m_f:.3e} angle samples, over the limit of {} (64 × the {} samples of the signal, at least 2^24)",
                MAX_ANGLE_SAMPLES.max(64 * x.len()),
                x.len()
            ),
        ));
    }
    let m = m_f as usize;
    let mut samples = Vec::with_capacity(m);
    let mut times = Vec::with_capacity(m);
    for j in 0..m {
        let th = theta_start + j as f64 * dth;
        let t = model.time_of_angle(th).expect("inside the angle span");
        times.push(t);
        samples.push(lagrange4(x, (t - t0_s) * fs_hz));
    }
    Ok(AngleSignal {
        samples,
        samples_per_rev,
        theta_start,
        times_s: times,
    })
}

/// One nX vector.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OrderVector {
    /// order n (1 for 1X)
    pub order: f64,
    /// amplitude in the track's convention
    pub amplitude: f64,
    /// phase lag, degrees of the nX cycle, [0, 360)
    pub phase_lag_deg: f64,
    /// the complex 0-pk vector A e^{−iφ}: real part
    pub re: f64,
    /// imaginary part
    pub im: f64,
}

impl OrderVector {
    fn from_complex(order: f64, x: Complex64, conv: Amplitude) -> OrderVector {
        let lag = (-x.arg()).to_degrees().rem_euclid(360.0);
        OrderVector {
            order,
            amplitude: x.norm() * conv.from_zero_peak(),
            phase_lag_deg: if lag >= 360.0 { 0.0 } else { lag },
            re: x.re,
            im: x.im,
        }
    }
}

/// The nX vectors of one block of revolutions (or one speed step).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderPoint {
    /// mid-time of the block, s
    pub time_s: f64,
    /// mean speed over the block, rpm
    pub speed_rpm: f64,
    /// revolutions in the block
    pub revolutions: usize,
    /// one vector per requested order
    pub vectors: Vec<OrderVector>,
}

/// Options of [`order_track`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderTrackOptions {
    /// orders to extract (1 = 1X, 2 = 2X, 0.5 = ½X …)
    pub orders: Vec<f64>,
    /// angle samples per revolution (> 2 × the highest order)
    pub samples_per_rev: usize,
    /// revolutions per vector (1: one vector per revolution)
    pub revs_per_block: usize,
    /// amplitude convention of the output
    pub convention: Amplitude,
}

impl Default for OrderTrackOptions {
    fn default() -> Self {
        OrderTrackOptions {
            orders: vec![1.0, 2.0],
            samples_per_rev: 64,
            revs_per_block: 1,
            convention: Amplitude::ZeroPeak,
        }
    }
}

/// nX vectors against speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderTrack {
    /// orders tracked
    pub orders: Vec<f64>,
    /// unit of the amplitudes
    pub units: String,
    /// 0-pk, pk-pk or RMS
    pub amplitude_convention: Amplitude,
    /// whether phases are referenced to a keyphasor (false: tacholess, phases relative)
    pub phase_referenced: bool,
    /// one point per block of revolutions, in time order
    pub points: Vec<OrderPoint>,
    /// notes
    pub warnings: Vec<Warning>,
}

/// Order tracking by resampling to the angle domain and a DFT at each order over each block of
/// `revs_per_block` revolutions: X_n = (2/M) Σ_j x_j e^{−i n θ_j} (θ from the block's first mark).
/// Exact for orders with n × revs_per_block an integer; others leak (warning).
pub fn order_track(sig: &Signal, model: &AngleModel, o: &OrderTrackOptions) -> Result<OrderTrack> {
    if o.orders.is_empty() || o.orders.iter().any(|n| !(n.is_finite() && *n > 0.0)) {
        return Err(SignalError::invalid(
            "orders",
            format!("orders {:?} must be positive numbers", o.orders),
        ));
    }
    let maxo = o.orders.iter().cloned().fold(0.0, f64::max);
    if (o.samples_per_rev as f64) <= 2.0 * maxo {
        return Err(SignalError::invalid(
            "samples_per_rev",
            format!(
                "{} samples per revolution cannot resolve order {maxo}: more than {} are needed",
                o.samples_per_rev,
                2.0 * maxo
            ),
        ));
    }
    if o.revs_per_block == 0 {
        return Err(SignalError::invalid(
            "revs_per_block",
            "0 revolutions per block: at least 1 is needed",
        ));
    }
    let r = o.revs_per_block;
    let mut warnings = Vec::new();
    for n in &o.orders {
        let p = n * r as f64;
        if (p - p.round()).abs() > 1e-9 {
            warnings.push(Warning::new(
                "order_leakage",
                format!(
                    "order {n} over blocks of {r} revolution(s) is not a whole number of cycles: its vector leaks; use revs_per_block = {}",
                    (1.0 / n.fract()).round()
                ),
            ));
        }
    }
    let a = resample_angle(&sig.samples, sig.fs_hz, sig.t0_s, model, o.samples_per_rev)?;
    // aliasing check: the highest speed × highest order against fs/2
    if let Some(max_rpm) = a
        .times_s
        .iter()
        .step_by(o.samples_per_rev)
        .filter_map(|t| model.speed_rpm(*t))
        .reduce(f64::max)
        && maxo * max_rpm / 60.0 > 0.45 * sig.fs_hz
    {
        warnings.push(Warning::new(
            "order_above_nyquist",
            format!(
                "order {maxo} at {max_rpm:.0} rpm is {:.1} Hz, near or above fs/2 = {} Hz",
                maxo * max_rpm / 60.0,
                sig.fs_hz / 2.0
            ),
        ));
    }
    let m = o.samples_per_rev * r;
    let dth = 2.0 * PI / o.samples_per_rev as f64;
    // twiddles per order
    let tw: Vec<Vec<Complex64>> = o
        .orders
        .iter()
        .map(|n| {
            (0..m)
                .map(|j| Complex64::from_polar(2.0 / m as f64, -n * j as f64 * dth))
                .collect()
        })
        .collect();
    let mut points = Vec::new();
    for blk in a.samples.chunks_exact(m).enumerate() {
        let (b, xs) = blk;
        let t_first = a.times_s[b * m];
        let t_last_mark = model
            .time_of_angle(a.theta_start + ((b + 1) * r) as f64 * 2.0 * PI)
            .unwrap_or(a.times_s[b * m + m - 1]);
        let vectors = o
            .orders
            .iter()
            .zip(&tw)
            .map(|(n, w)| {
                let x: Complex64 = xs.iter().zip(w).map(|(v, e)| e * v).sum();
                OrderVector::from_complex(*n, x, o.convention)
            })
            .collect();
        points.push(OrderPoint {
            time_s: 0.5 * (t_first + t_last_mark),
            speed_rpm: 60.0 * r as f64 / (t_last_mark - t_first),
            revolutions: r,
            vectors,
        });
    }
    if points.is_empty() {
        return Err(SignalError::invalid(
            "revs_per_block",
            format!(
                "the record holds {:.1} revolutions of the speed reference, fewer than one block of {r}: use fewer revolutions per block",
                a.samples.len() as f64 / o.samples_per_rev as f64
            ),
        ));
    }
    Ok(OrderTrack {
        orders: o.orders.clone(),
        units: sig.meta.unit.symbol.clone(),
        amplitude_convention: o.convention,
        phase_referenced: model.referenced,
        points,
        warnings,
    })
}

impl OrderTrack {
    /// Average the complex vectors of the points whose speed falls in the same step of
    /// `step_rpm` (steps k·step … (k+1)·step; a speed within 0.1 % of a step below a boundary counts as on it, so that a constant speed at a round value with a little scatter falls in one step): Bode/polar data per speed step. A point's
    /// speed is the mean of the revolutions' speeds.
    pub fn per_speed_step(&self, step_rpm: f64) -> Result<Vec<OrderPoint>> {
        if !(step_rpm.is_finite() && step_rpm > 0.0) {
            return Err(SignalError::invalid(
                "speed step",
                format!("speed step {step_rpm} rpm must be positive"),
            ));
        }
        let mut out: Vec<(i64, Vec<&OrderPoint>)> = Vec::new();
        for p in &self.points {
            // a speed within 0.1 % of a step of a boundary k·step is on it: the scatter of a
            // constant round speed (2999.99, 3000.00 rpm) must not split it over two steps
            let k = ((p.speed_rpm / step_rpm * 1000.0).round() / 1000.0).floor() as i64;
            match out.iter_mut().find(|(kk, _)| *kk == k) {
                Some((_, v)) => v.push(p),
                None => out.push((k, vec![p])),
            }
        }
        out.sort_by_key(|(k, _)| *k);
        let conv = self.amplitude_convention;
        Ok(out
            .into_iter()
            .map(|(_, ps)| {
                let n = ps.len() as f64;
                let vectors = (0..self.orders.len())
                    .map(|i| {
                        let z: Complex64 = ps
                            .iter()
                            .map(|p| Complex64::new(p.vectors[i].re, p.vectors[i].im))
                            .sum::<Complex64>()
                            / n;
                        OrderVector::from_complex(self.orders[i], z, conv)
                    })
                    .collect();
                OrderPoint {
                    time_s: ps.iter().map(|p| p.time_s).sum::<f64>() / n,
                    speed_rpm: ps.iter().map(|p| p.speed_rpm).sum::<f64>() / n,
                    revolutions: ps.iter().map(|p| p.revolutions).sum(),
                    vectors,
                }
            })
            .collect())
    }
}

/// Output of [`tracking_filter`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tracked {
    /// the nX component, same length as the input (zero outside `valid`)
    pub filtered: Vec<f64>,
    /// instantaneous 0-pk amplitude of the nX component
    pub amplitude: Vec<f64>,
    /// instantaneous phase lag, degrees, [0, 360)
    pub phase_lag_deg: Vec<f64>,
    /// the sample range covered by the speed reference
    pub valid: (usize, usize),
}

/// Tracking band-pass at n × running speed: the signal is shifted by e^{−i n θ(t)}, low-passed
/// (Butterworth of order 4, zero phase, corner `half_bandwidth_hz`) and shifted back. The pass
/// band follows n × speed with a width of ±`half_bandwidth_hz`; the low-passed complex signal
/// gives the instantaneous nX vector.
pub fn tracking_filter(
    sig: &Signal,
    model: &AngleModel,
    order: f64,
    half_bandwidth_hz: f64,
) -> Result<Tracked> {
    let lp = crate::filter::design(
        crate::filter::Family::Butterworth,
        4,
        crate::filter::Band::Lowpass(half_bandwidth_hz),
        sig.fs_hz,
    )?;
    let n = sig.len();
    let (a, b) = model.span();
    let i0 = (((a - sig.t0_s) * sig.fs_hz).ceil().max(0.0)) as usize;
    let i1 = ((((b - sig.t0_s) * sig.fs_hz).floor() + 1.0).max(0.0) as usize).min(n);
    if i1 <= i0 + 1 {
        return Err(SignalError::invalid(
            "speed",
            "the speed reference does not overlap the signal",
        ));
    }
    let th: Vec<f64> = (i0..i1)
        .map(|i| model.angle(sig.time(i)).unwrap_or(0.0))
        .collect();
    let (mut re, mut im): (Vec<f64>, Vec<f64>) = th
        .iter()
        .zip(&sig.samples[i0..i1])
        .map(|(t, v)| {
            let (s, c) = (order * t).sin_cos();
            (v * c, -v * s)
        })
        .unzip();
    re = lp.filtfilt(&re)?;
    im = lp.filtfilt(&im)?;
    let mut filtered = vec![0.0; n];
    let mut amplitude = vec![0.0; n];
    let mut lag = vec![0.0; n];
    for (k, i) in (i0..i1).enumerate() {
        let z = Complex64::new(re[k], im[k]) * 2.0;
        let rot = Complex64::from_polar(1.0, order * th[k]);
        filtered[i] = (z * rot).re;
        amplitude[i] = z.norm();
        lag[i] = (-z.arg()).to_degrees().rem_euclid(360.0);
    }
    Ok(Tracked {
        filtered,
        amplitude,
        phase_lag_deg: lag,
        valid: (i0, i1),
    })
}

/// Spectra against time (spectrogram) or speed (cascade / waterfall).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cascade {
    /// line frequencies, Hz
    pub frequency_hz: Vec<f64>,
    /// one spectrum per frame
    pub rows: Vec<CascadeRow>,
    /// unit of the amplitudes
    pub units: String,
    /// amplitude convention
    pub amplitude_convention: Amplitude,
    /// frame length
    pub nfft: usize,
    /// resolution, Hz
    pub resolution_hz: f64,
}

/// One row of a [`Cascade`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CascadeRow {
    /// frame centre, s
    pub time_s: f64,
    /// mean speed over the frame, rpm (with a speed reference; over the part of the frame the
    /// reference covers when that is at least half of it, else `None`)
    pub speed_rpm: Option<f64>,
    /// line amplitudes
    pub amplitude: Vec<f64>,
}

/// Short-time amplitude spectra of frames of `o.nfft` samples stepped by (1 − overlap) nfft
/// (each frame a single-frame spectrum with the options' window, correction and convention).
/// With a speed model each row carries the mean speed over its frame (the revolutions counted
/// in it divided by its duration), so the rows form a cascade against speed.
pub fn cascade(sig: &Signal, o: &SpectrumOptions, model: Option<&AngleModel>) -> Result<Cascade> {
    let n = o.nfft;
    let step = ((1.0 - o.overlap) * n as f64).round().max(1.0) as usize;
    let single = SpectrumOptions { overlap: 0.0, ..*o };
    let mut rows = Vec::new();
    let mut freq = Vec::new();
    let mut df = 0.0;
    for s in crate::spectrum::frame_starts(sig.len(), n, step) {
        let sp = amplitude_spectrum(&sig.samples[s..s + n], sig.fs_hz, "", &single)?;
        if freq.is_empty() {
            freq = sp.frequency_hz.clone();
            df = sp.resolution_hz;
        }
        let (ta, tb) = (sig.time(s), sig.time(s + n - 1));
        // over the part of the frame the speed reference covers, if at least half (QA: the
        // first frame, which starts before the first keyphasor mark, had no speed)
        let speed = model.and_then(|m| {
            let (s0, s1) = m.span();
            let (ca, cb) = (ta.max(s0), tb.min(s1));
            if !(cb - ca >= 0.5 * (tb - ta) && cb > ca) {
                return None;
            }
            let (a, b) = (m.angle(ca)?, m.angle(cb)?);
            Some((b - a) / (2.0 * PI) * 60.0 / (cb - ca))
        });
        rows.push(CascadeRow {
            time_s: 0.5 * (ta + tb),
            speed_rpm: speed,
            amplitude: sp.amplitude,
        });
    }
    if rows.is_empty() {
        return Err(SignalError::invalid(
            "nfft",
            format!(
                "the record has {} samples, fewer than one frame of {n}",
                sig.len()
            ),
        ));
    }
    Ok(Cascade {
        frequency_hz: freq,
        rows,
        units: sig.meta.unit.symbol.clone(),
        amplitude_convention: o.convention,
        nfft: n,
        resolution_hz: df,
    })
}
