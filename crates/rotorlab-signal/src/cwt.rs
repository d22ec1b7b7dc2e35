//! Continuous wavelet transform with the complex Morlet wavelet, computed by FFT, with
//! scalogram data, ridge extraction and the cone of influence.
//!
//! # Wavelet and normalisation (docs/signals-advanced.md)
//! The complex Morlet wavelet of bandwidth B and centre frequency C (PyWavelets `cmorB-C`):
//!
//! ```text
//! ψ(t) = (π B)^(−1/2) exp(−t²/B) exp(i 2π C t),      ψ̂(ω) = exp(−B (ω − 2πC)² / 4)
//! ```
//!
//! (t in units of the scale; ψ̂ peaks at 1). At scale a (s) the wavelet is centred on the
//! frequency f = C / a (Hz). The transform of a record x(t) is
//!
//! ```text
//! W(a, b) = (1/a) ∫ x(t) ψ*((t − b)/a) dt = ∫ X(f) ψ̂*(2π a f) e^{i2πfb} df
//! ```
//!
//! computed for every scale by one inverse FFT of the zero-padded record's spectrum times
//! ψ̂*(a ω) (positive frequencies only: the wavelet is analytic to within ψ̂(0) = e^{−Bπ²C²},
//! 2.7·10⁻⁹ for B = 2, C = 1). Two normalisations are offered:
//! - **amplitude** (default): `2 W`, so that a tone A cos(2π f t) gives |W| = A at the scale
//!   a = C/f (the ridge) and A ψ̂(2π a f) off it — the scalogram reads 0-pk amplitudes in the
//!   signal's unit;
//! - **l2** (PyWavelets): `√(a fs) W`, which is `pywt.cwt(x, a·fs, 'cmorB-C')` (scales in samples):
//!   C[a, b] = a^(−1/2) Σ_n x[n] ψ*((n − b)/a).
//!
//! The record is zero-padded (as PyWavelets), so values within the cone of influence, an
//! e-folding time √B · a of either end, are biased low ([`Cwt::coi_s`]).

use crate::error::{Result, SignalError};
use num_complex::Complex64;
use rotorlab_core::Warning;
use serde::Serialize;
use std::f64::consts::PI;

/// The complex Morlet wavelet `cmorB-C`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Morlet {
    /// bandwidth parameter B (> 0): the Gaussian is exp(−t²/B)
    pub bandwidth: f64,
    /// centre frequency C (> 0), cycles per unit scale
    pub center: f64,
}

impl Default for Morlet {
    /// B = 2, C = 1: the classical Morlet wavelet with ω0 = 2π and a Gaussian envelope
    /// exp(−t²/2) of unit standard deviation (in units of the scale): relative half-power
    /// bandwidth ±9.4 %.
    fn default() -> Self {
        Morlet {
            bandwidth: 2.0,
            center: 1.0,
        }
    }
}

impl Morlet {
    fn check(&self) -> Result<()> {
        if !(self.bandwidth.is_finite() && self.bandwidth > 0.0) {
            return Err(SignalError::invalid(
                "bandwidth",
                format!("Morlet bandwidth B = {} must be positive", self.bandwidth),
            ));
        }
        if !(self.center.is_finite() && self.center > 0.0) {
            return Err(SignalError::invalid(
                "center",
                format!(
                    "Morlet centre frequency C = {} must be positive",
                    self.center
                ),
            ));
        }
        Ok(())
    }

    /// ψ̂(ω) for ω in rad per unit scale.
    pub fn fourier(&self, omega: f64) -> f64 {
        let d = omega - 2.0 * PI * self.center;
        (-self.bandwidth * d * d / 4.0).exp()
    }

    /// ψ(t) for t in units of the scale.
    pub fn psi(&self, t: f64) -> Complex64 {
        Complex64::from_polar(
            (-t * t / self.bandwidth).exp() / (PI * self.bandwidth).sqrt(),
            2.0 * PI * self.center * t,
        )
    }

    /// Relative half-power bandwidth of the wavelet's pass band: |ψ̂|² falls to ½ at
    /// f (1 ± Δ) with Δ = √(2 ln 2 / B) / (2π C).
    pub fn relative_half_power_bandwidth(&self) -> f64 {
        (2.0 * std::f64::consts::LN_2 / self.bandwidth).sqrt() / (2.0 * PI * self.center)
    }
}

/// Normalisation of the coefficients (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Normalisation {
    /// a tone of 0-pk amplitude A reads A on its ridge
    #[default]
    Amplitude,
    /// PyWavelets' a^(−1/2) Σ x ψ* with the scale in samples
    L2,
}

impl Normalisation {
    /// Parse `amplitude` or `l2` (`pywt`).
    pub fn parse(text: &str) -> Result<Normalisation> {
        match text.trim().to_ascii_lowercase().as_str() {
            "amplitude" | "amp" => Ok(Normalisation::Amplitude),
            "l2" | "energy" | "pywt" => Ok(Normalisation::L2),
            _ => Err(SignalError::invalid(
                "normalisation",
                format!("'{text}' is not a normalisation; use amplitude or l2"),
            )),
        }
    }
}

/// Log-spaced analysis frequencies from `f_min` to `f_max` Hz with `voices` per octave,
/// ascending. Both ends are always included: when the span is not a whole number of steps of
/// 1/`voices` octave, the last step (to `f_max`) is shorter.
pub fn log_frequencies(f_min: f64, f_max: f64, voices: usize) -> Result<Vec<f64>> {
    if !(f_min.is_finite() && f_max.is_finite() && f_min > 0.0 && f_max > f_min) {
        return Err(SignalError::invalid(
            "frequencies",
            format!("frequency range {f_min} .. {f_max} Hz must be positive with low < high"),
        ));
    }
    if voices == 0 {
        return Err(SignalError::invalid(
            "voices",
            "at least one voice per octave is needed",
        ));
    }
    let n = ((f_max / f_min).log2() * voices as f64 + 1e-9).floor() as usize;
    let mut f: Vec<f64> = (0..=n)
        .map(|k| f_min * 2f64.powf(k as f64 / voices as f64))
        .collect();
    let last = *f.last().expect("n ≥ 0");
    if last < f_max * (1.0 - 1e-9) {
        f.push(f_max);
    } else {
        // the stated end, not its rounded power of two
        *f.last_mut().expect("n ≥ 0") = f_max;
    }
    Ok(f)
}

/// Options of [`cwt`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CwtOptions {
    /// the wavelet
    pub wavelet: Morlet,
    /// analysis frequencies, Hz (each gives the scale a = C / f); below fs/2
    pub frequencies_hz: Vec<f64>,
    /// coefficient normalisation
    pub normalisation: Normalisation,
    /// keep every `time_step`-th time sample in the output (≥ 1); the transform itself is
    /// computed at the full rate
    pub time_step: usize,
    /// also keep the complex coefficients (otherwise only |W|)
    pub complex: bool,
    /// subtract the record's mean first (a DC offset otherwise shows as edge effects at the
    /// zero-padded ends of the low-frequency rows)
    pub remove_mean: bool,
}

/// A continuous wavelet transform.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cwt {
    /// the wavelet
    pub wavelet: Morlet,
    /// normalisation
    pub normalisation: Normalisation,
    /// analysis frequencies, Hz (rows)
    pub frequency_hz: Vec<f64>,
    /// scales a = C / f, s
    pub scale_s: Vec<f64>,
    /// cone of influence of each row: √B · a, s (values closer than this to either end of the
    /// record are affected by the zero padding)
    pub coi_s: Vec<f64>,
    /// output times, s (columns)
    pub time_s: Vec<f64>,
    /// time of the first and of the last sample of the record, s
    pub record_s: (f64, f64),
    /// |W| per row (frequency) and column (time), in the unit of the signal (amplitude
    /// normalisation) or unit·√samples (l2)
    pub magnitude: Vec<Vec<f64>>,
    /// the complex W per row and column when asked for (not serialised)
    #[serde(skip)]
    pub coefficients: Option<Vec<Vec<Complex64>>>,
    /// unit of the signal
    pub units: String,
    /// notes
    pub warnings: Vec<Warning>,
}

/// A smooth FFT length (factors 2, 3, 5) at least n.
fn fast_len(n: usize) -> usize {
    let mut m = n.max(1);
    loop {
        let mut k = m;
        for p in [2, 3, 5] {
            while k.is_multiple_of(p) {
                k /= p;
            }
        }
        if k == 1 {
            return m;
        }
        m += 1;
    }
}

/// The continuous wavelet transform of `x` (in `units`, sampled at `fs_hz`, first sample at
/// `t0_s`) at the analysis frequencies of `o` (see the module documentation).
pub fn cwt(x: &[f64], fs_hz: f64, t0_s: f64, units: &str, o: &CwtOptions) -> Result<Cwt> {
    crate::channel::check_fs("cwt", fs_hz)?;
    crate::channel::check_finite("cwt", x, fs_hz, t0_s)?;
    o.wavelet.check()?;
    let n = x.len();
    if n < 4 {
        return Err(SignalError::invalid(
            "cwt",
            format!("the record has {n} samples; at least 4 are needed"),
        ));
    }
    if o.frequencies_hz.is_empty() {
        return Err(SignalError::invalid(
            "frequencies",
            "no analysis frequencies given",
        ));
    }
    let nyq = fs_hz / 2.0;
    if let Some(f) = o
        .frequencies_hz
        .iter()
        .find(|f| !(f.is_finite() && **f > 0.0 && **f < nyq))
    {
        return Err(SignalError::invalid(
            "frequencies",
            format!("analysis frequency {f} Hz must be between 0 and fs/2 = {nyq} Hz"),
        ));
    }
    if o.time_step == 0 {
        return Err(SignalError::invalid(
            "time_step",
            "the output time step must be at least 1 sample",
        ));
    }
    let w = o.wavelet;
    let mut warnings = Vec::new();
    let rbw = w.relative_half_power_bandwidth();
    if let Some(f) = o
        .frequencies_hz
        .iter()
        .find(|f| **f * (1.0 + 2.0 * rbw) > nyq)
    {
        warnings.push(Warning::new(
            "cwt_near_nyquist",
            format!(
                "the wavelet at {f:.3} Hz extends past fs/2 = {nyq} Hz (relative half-power bandwidth ±{:.1} %): its coefficients are truncated",
                100.0 * rbw
            ),
        ));
    }
    let scales: Vec<f64> = o.frequencies_hz.iter().map(|f| w.center / f).collect();
    let a_max = scales.iter().cloned().fold(0.0, f64::max);
    let coi: Vec<f64> = scales.iter().map(|a| w.bandwidth.sqrt() * a).collect();
    if 2.0 * coi.iter().cloned().fold(0.0, f64::max) > n as f64 / fs_hz {
        warnings.push(Warning::new(
            "cwt_record_short",
            format!(
                "the record ({:.4} s) is shorter than twice the cone of influence of the lowest frequency ({:.4} s): those rows are edge-affected everywhere",
                n as f64 / fs_hz,
                2.0 * coi.iter().cloned().fold(0.0, f64::max)
            ),
        ));
    }
    // zero padding for a linear (not circular) correlation: the wavelet's support ±4√B·a
    let pad = ((4.0 * w.bandwidth.sqrt() * a_max * fs_hz).ceil() as usize).min(n);
    let l = fast_len(n + pad);
    let mut xp = vec![0.0; l];
    let mean = if o.remove_mean {
        x.iter().sum::<f64>() / n as f64
    } else {
        0.0
    };
    for (p, v) in xp.iter_mut().zip(x) {
        *p = v - mean;
    }
    let spec = crate::fft::rfft(&xp);
    let mut planner = rustfft::FftPlanner::<f64>::new();
    let ifft = planner.plan_fft_inverse(l);
    let mut scratch = vec![Complex64::new(0.0, 0.0); ifft.get_inplace_scratch_len()];
    let cols: Vec<usize> = (0..n).step_by(o.time_step).collect();
    let mut mags = Vec::with_capacity(scales.len());
    let mut coefs = o.complex.then(|| Vec::with_capacity(scales.len()));
    let mut buf = vec![Complex64::new(0.0, 0.0); l];
    let dw = 2.0 * PI * fs_hz / l as f64;
    for &a in &scales {
        let norm = match o.normalisation {
            Normalisation::Amplitude => 2.0,
            Normalisation::L2 => (a * fs_hz).sqrt(),
        } / l as f64;
        buf.iter_mut().for_each(|v| *v = Complex64::new(0.0, 0.0));
        // ψ̂ is real, so ψ̂* = ψ̂; the DC bin is not doubled under the amplitude normalisation
        for (k, s) in spec.iter().enumerate() {
            let g = w.fourier(a * dw * k as f64);
            if g < 1e-300 {
                continue;
            }
            let f = if k == 0 && o.normalisation == Normalisation::Amplitude {
                0.5
            } else {
                1.0
            };
            buf[k] = s * (g * norm * f);
        }
        ifft.process_with_scratch(&mut buf, &mut scratch);
        mags.push(cols.iter().map(|&j| buf[j].norm()).collect::<Vec<f64>>());
        if let Some(c) = coefs.as_mut() {
            c.push(cols.iter().map(|&j| buf[j]).collect::<Vec<Complex64>>());
        }
    }
    Ok(Cwt {
        wavelet: w,
        normalisation: o.normalisation,
        frequency_hz: o.frequencies_hz.clone(),
        scale_s: scales,
        coi_s: coi,
        time_s: cols.iter().map(|&j| t0_s + j as f64 / fs_hz).collect(),
        record_s: (t0_s, t0_s + (n - 1) as f64 / fs_hz),
        magnitude: mags,
        coefficients: coefs,
        units: units.to_string(),
        warnings,
    })
}

/// The ridge of a scalogram at one time: the frequency of largest |W|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RidgePoint {
    /// time, s
    pub time_s: f64,
    /// ridge frequency, Hz: the vertex of the parabola of ln|W| against the scale through the
    /// three rows around the maximum (exact for a tone: ln|W| is a parabola in the scale)
    pub frequency_hz: f64,
    /// |W| at the ridge (interpolated), in the scalogram's unit
    pub magnitude: f64,
    /// whether the point lies inside the cone of influence of its row (edge-affected)
    pub in_coi: bool,
}

impl Cwt {
    /// The ridge: the frequency of largest |W| in every column.
    pub fn ridge(&self) -> Vec<RidgePoint> {
        let nr = self.frequency_hz.len();
        let (t_first, t_last) = self.record_s;
        (0..self.time_s.len())
            .map(|j| {
                let col = |r: usize| self.magnitude[r][j];
                let r = (0..nr)
                    .max_by(|&p, &q| col(p).total_cmp(&col(q)))
                    .unwrap_or(0);
                let (mut f, mut m) = (self.frequency_hz[r], col(r));
                if r > 0 && r + 1 < nr && col(r - 1) > 0.0 && col(r + 1) > 0.0 {
                    // for a tone ln|W| = ln A − B (2π (a f0 − C))²/4 is a parabola in the scale a:
                    // the vertex of the parabola through the three rows is exact for a tone
                    let (u0, u1, u2) = (self.scale_s[r - 1], self.scale_s[r], self.scale_s[r + 1]);
                    let (y0, y1, y2) = (col(r - 1).ln(), col(r).ln(), col(r + 1).ln());
                    let d0 = (y1 - y0) / (u1 - u0);
                    let d1 = (y2 - y1) / (u2 - u1);
                    let c2 = (d1 - d0) / (u2 - u0);
                    if c2 < 0.0 {
                        let up = (0.5 * (u0 + u1) - d0 / (2.0 * c2)).clamp(u0.min(u2), u0.max(u2));
                        let yp = y0 + d0 * (up - u0) + c2 * (up - u0) * (up - u1);
                        f = self.wavelet.center / up;
                        m = yp.exp();
                    }
                }
                let t = self.time_s[j];
                let coi = self.coi_s[r];
                RidgePoint {
                    time_s: t,
                    frequency_hz: f,
                    magnitude: m,
                    in_coi: t - t_first < coi || t_last - t < coi,
                }
            })
            .collect()
    }
}
