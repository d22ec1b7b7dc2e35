//! Spectra: averaged, windowed amplitude spectra; Welch PSD; peaks with sub-bin interpolation;
//! harmonic and sideband markers; band levels; the real cepstrum.
//!
//! # Scaling (docs/signals.md)
//! A frame of N samples x_n is multiplied by the window w_n (S1 = Σ w, S2 = Σ w²) and
//! transformed, X_k = Σ x_n w_n e^{−i2πkn/N}. One-sided lines k = 1 … N/2−1:
//! - **amplitude correction**: a tone of 0-pk amplitude A on a bin centre reads A:
//!   line = 2|X_k| / S1;
//! - **energy correction**: the sum of the squared RMS lines equals the mean square of the frame
//!   (Parseval, exact for the rectangular window): RMS line = √2 |X_k| / √(N S2).
//!
//! The DC line (and the Nyquist line of even N) is not doubled and is not converted to a
//! convention: it is the magnitude of the mean (of the alternating ±a component at fs/2).
//! Lines are then stated in the requested [`Amplitude`] convention (0-pk, pk-pk or RMS), each as
//! the equivalent sinusoid. Averages are of |X_k|² (power), so the averaged amplitude of a
//! steady tone is its amplitude.

use crate::error::{Result, SignalError};
use crate::fft::Rfft;
use crate::units::Amplitude;
use crate::window::{Window, WindowSums};
use rotorlab_core::Warning;
use serde::Serialize;

/// Window correction of an amplitude spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Correction {
    /// a tone on a bin centre reads its amplitude
    #[default]
    Amplitude,
    /// squared RMS lines sum to the mean square (broadband levels)
    Energy,
}

impl Correction {
    /// Parse `amplitude` or `energy`.
    pub fn parse(s: &str) -> Result<Correction> {
        match s.trim().to_ascii_lowercase().as_str() {
            "amplitude" | "amp" => Ok(Correction::Amplitude),
            "energy" | "power" => Ok(Correction::Energy),
            _ => Err(SignalError::invalid(
                "correction",
                format!("'{s}' is not a window correction; use amplitude or energy"),
            )),
        }
    }
}

/// How frames are averaged (all on |X|²).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Averaging {
    /// equal weight for every frame
    #[default]
    Linear,
    /// P ← P + (|X|² − P)/k for the first `frames` frames, then with the fixed weight 1/`frames`
    /// (the exponential averaging of analysers)
    Exponential {
        /// time constant in frames (≥ 1)
        frames: usize,
    },
    /// the largest |X_k| of all frames, line by line
    PeakHold,
}

impl Averaging {
    /// Parse `linear`, `peak-hold`, `exponential` (8 frames) or `exponential:N`.
    pub fn parse(s: &str) -> Result<Averaging> {
        let t = s.trim().to_ascii_lowercase();
        let bad = || {
            SignalError::invalid(
                "averaging",
                format!("'{s}' is not an averaging mode; use linear, exponential:N or peak-hold"),
            )
        };
        match t.as_str() {
            "linear" | "lin" | "rms" => Ok(Averaging::Linear),
            "peak-hold" | "peak" | "peakhold" | "max" => Ok(Averaging::PeakHold),
            "exponential" | "exp" => Ok(Averaging::Exponential { frames: 8 }),
            _ => {
                let n = t
                    .strip_prefix("exponential:")
                    .or_else(|| t.strip_prefix("exp:"))
                    .ok_or_else(bad)?;
                let frames: usize = n.parse().map_err(|_| bad())?;
                if frames == 0 {
                    return Err(bad());
                }
                Ok(Averaging::Exponential { frames })
            }
        }
    }
}

/// Options of [`amplitude_spectrum`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectrumOptions {
    /// window
    pub window: Window,
    /// frame length N (FFT size); resolution fs/N; N/2 + 1 lines from 0 to fs/2
    pub nfft: usize,
    /// overlap of successive frames as a fraction in [0, 1)
    pub overlap: f64,
    /// averaging of the frames
    pub averaging: Averaging,
    /// window correction
    pub correction: Correction,
    /// amplitude convention of the lines
    pub convention: Amplitude,
    /// subtract each frame's mean before windowing
    pub remove_mean: bool,
}

impl Default for SpectrumOptions {
    fn default() -> Self {
        SpectrumOptions {
            window: Window::Hann,
            nfft: 8192,
            overlap: 0.5,
            averaging: Averaging::Linear,
            correction: Correction::Amplitude,
            convention: Amplitude::ZeroPeak,
            remove_mean: false,
        }
    }
}

/// An averaged one-sided amplitude spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spectrum {
    /// line frequencies, Hz (k fs / N)
    pub frequency_hz: Vec<f64>,
    /// line amplitudes in `units`, stated as `amplitude_convention`
    pub amplitude: Vec<f64>,
    /// unit of the amplitudes
    pub units: String,
    /// 0-pk, pk-pk or RMS
    pub amplitude_convention: Amplitude,
    /// window correction
    pub correction: Correction,
    /// window
    pub window: Window,
    /// frame length
    pub nfft: usize,
    /// line spacing fs/N, Hz
    pub resolution_hz: f64,
    /// equivalent noise bandwidth, Hz (ENBW bins × fs/N)
    pub enbw_hz: f64,
    /// number of frames averaged
    pub n_averages: usize,
    /// overlap fraction
    pub overlap: f64,
    /// averaging mode
    pub averaging: Averaging,
    /// sample rate, Hz
    pub fs_hz: f64,
    /// notes (e.g. a record shorter than asked)
    pub warnings: Vec<Warning>,
}

/// The shortest frame (samples) of an amplitude spectrum, PSD or cross spectrum.
pub const MIN_FRAME: usize = 4;

fn check_signal(x: &[f64], fs_hz: f64, n: usize, what: &str) -> Result<()> {
    crate::channel::check_fs(what, fs_hz)?;
    // fewer than 4 samples leave at most one line between DC and Nyquist (and a Hann frame of
    // 2 samples has one non-zero weight): not a spectrum; the same floor for every estimator
    if n < MIN_FRAME {
        return Err(SignalError::invalid(
            "nfft",
            format!(
                "a frame of {n} samples is too short: at least {MIN_FRAME} are needed (the record has {})",
                x.len()
            ),
        ));
    }
    if x.len() < n {
        return Err(SignalError::invalid(
            "nfft",
            format!(
                "the record has {} samples, fewer than one frame of {n}; use a shorter frame (at most {})",
                x.len(),
                x.len()
            ),
        ));
    }
    crate::channel::check_finite(what, x, fs_hz, 0.0)
}

/// Frame starts for length `n` and step `step` over `len` samples.
pub fn frame_starts(len: usize, n: usize, step: usize) -> impl Iterator<Item = usize> {
    let count = if len >= n { (len - n) / step + 1 } else { 0 };
    (0..count).map(move |i| i * step)
}

fn step_of(n: usize, overlap: f64) -> Result<usize> {
    if !(0.0..1.0).contains(&overlap) {
        return Err(SignalError::invalid(
            "overlap",
            format!("overlap {overlap} must be in [0, 1) (e.g. 0.5 for 50 %)"),
        ));
    }
    let ov = (overlap * n as f64).round() as usize;
    Ok((n - ov.min(n - 1)).max(1))
}

/// The averaged amplitude spectrum of `x` (samples in `units`) at sample rate `fs_hz`.
pub fn amplitude_spectrum(
    x: &[f64],
    fs_hz: f64,
    units: &str,
    o: &SpectrumOptions,
) -> Result<Spectrum> {
    let n = o.nfft;
    check_signal(x, fs_hz, n, "spectrum")?;
    let step = step_of(n, o.overlap)?;
    let w = o.window.samples(n);
    let sums = WindowSums::of(&w);
    let m = n / 2 + 1;
    let mut p = vec![0.0; m];
    let mut fft = Rfft::new(n);
    let mut frames = 0usize;
    for s in frame_starts(x.len(), n, step) {
        let frame = &x[s..s + n];
        let mean = if o.remove_mean {
            frame.iter().sum::<f64>() / n as f64
        } else {
            0.0
        };
        for ((b, v), wi) in fft.input().iter_mut().zip(frame).zip(&w) {
            *b = (v - mean) * wi;
        }
        let spec = fft.run();
        frames += 1;
        match o.averaging {
            Averaging::Linear => {
                for (pk, xk) in p.iter_mut().zip(spec) {
                    *pk += xk.norm_sqr();
                }
            }
            Averaging::Exponential { frames: tau } => {
                let a = 1.0 / (frames.min(tau.max(1))) as f64;
                for (pk, xk) in p.iter_mut().zip(spec) {
                    *pk += (xk.norm_sqr() - *pk) * a;
                }
            }
            Averaging::PeakHold => {
                for (pk, xk) in p.iter_mut().zip(spec) {
                    *pk = pk.max(xk.norm_sqr());
                }
            }
        }
    }
    if matches!(o.averaging, Averaging::Linear) {
        p.iter_mut().for_each(|v| *v /= frames as f64);
    }
    // scale |X| to the 0-pk (amplitude) or RMS (energy) line, then to the convention
    let (line, conv) = match o.correction {
        Correction::Amplitude => (2.0 / sums.s1, o.convention.from_zero_peak()),
        Correction::Energy => (
            (2.0 / (n as f64 * sums.s2)).sqrt(),
            o.convention.from_zero_peak() * std::f64::consts::SQRT_2,
        ),
    };
    let mut amp: Vec<f64> = p.iter().map(|v| v.sqrt() * line * conv).collect();
    // DC (and Nyquist for even N) are not doubled and are the mean value itself
    let dc = match o.correction {
        Correction::Amplitude => 1.0 / sums.s1,
        Correction::Energy => 1.0 / (n as f64 * sums.s2).sqrt(),
    };
    amp[0] = p[0].sqrt() * dc;
    if n.is_multiple_of(2) {
        amp[m - 1] = p[m - 1].sqrt() * dc;
    }
    let df = fs_hz / n as f64;
    Ok(Spectrum {
        frequency_hz: (0..m).map(|k| k as f64 * df).collect(),
        amplitude: amp,
        units: units.to_string(),
        amplitude_convention: o.convention,
        correction: o.correction,
        window: o.window,
        nfft: n,
        resolution_hz: df,
        enbw_hz: sums.enbw_bins() * df,
        n_averages: frames,
        overlap: o.overlap,
        averaging: o.averaging,
        fs_hz,
        warnings: Vec::new(),
    })
}

impl Spectrum {
    /// Factor from a line value to the amplitude of a tone on that bin centre
    /// (1 with amplitude correction, √ENBW with energy correction).
    pub fn tone_factor(&self) -> f64 {
        match self.correction {
            Correction::Amplitude => 1.0,
            Correction::Energy => (self.enbw_hz / self.resolution_hz).sqrt(),
        }
    }

    /// RMS of the lines with frequency in [lo, hi] Hz, from the power they carry: amplitude-
    /// corrected lines are divided by the window's ENBW. Equals the RMS of the band-limited
    /// signal when the band holds the whole leakage of its components.
    pub fn band_rms(&self, lo_hz: f64, hi_hz: f64) -> Result<f64> {
        if !(lo_hz.is_finite() && hi_hz.is_finite() && lo_hz <= hi_hz) {
            return Err(SignalError::invalid(
                "band",
                format!("band {lo_hz} Hz .. {hi_hz} Hz must be finite with low ≤ high"),
            ));
        }
        let conv = self.amplitude_convention.from_zero_peak();
        let last = self.amplitude.len() - 1;
        let mut ms = 0.0;
        for (k, (f, a)) in self.frequency_hz.iter().zip(&self.amplitude).enumerate() {
            if *f < lo_hz || *f > hi_hz {
                continue;
            }
            let rms = if k == 0 || (k == last && self.nfft.is_multiple_of(2)) {
                *a
            } else {
                a / conv * std::f64::consts::FRAC_1_SQRT_2
            };
            ms += rms * rms;
        }
        let enbw = self.enbw_hz / self.resolution_hz;
        if self.correction == Correction::Amplitude {
            ms /= enbw;
        }
        Ok(ms.sqrt())
    }

    /// Local maxima, interpolated ([`interpolate_peak`]), largest first, at most `max`, with
    /// amplitude ≥ `threshold` (same units and convention as the lines). DC is not a peak.
    pub fn peaks(&self, max: usize, threshold: f64) -> Vec<Peak> {
        let a = &self.amplitude;
        let mut idx: Vec<usize> = (1..a.len().saturating_sub(1))
            .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] > 0.0)
            .collect();
        idx.sort_by(|&i, &j| a[j].total_cmp(&a[i]));
        let mut out: Vec<Peak> = idx
            .into_iter()
            .map(|k| interpolate_peak(self, k))
            .filter(|p| p.amplitude >= threshold)
            .collect();
        out.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
        out.truncate(max);
        out
    }

    /// Markers at n × f0 for n = 1 … count: the largest line within ±`tolerance_bins` of each
    /// n f0, interpolated when it is a local maximum.
    pub fn harmonics(&self, f0_hz: f64, count: usize, tolerance_bins: usize) -> Vec<Marker> {
        (1..=count)
            .filter_map(|n| {
                let f = n as f64 * f0_hz;
                self.marker_near(f, tolerance_bins)
                    .map(|p| Marker::new(format!("{n}X"), f, p))
            })
            .collect()
    }

    /// Markers at fc + j fm, j = −count … count (sidebands of a carrier fc spaced by fm); see
    /// [`Spectrum::sidebands_checked`]. The warnings are dropped.
    pub fn sidebands(
        &self,
        fc_hz: f64,
        fm_hz: f64,
        count: usize,
        tolerance_bins: usize,
    ) -> Vec<Marker> {
        self.sidebands_checked(fc_hz, fm_hz, count, tolerance_bins)
            .0
    }

    /// Markers at fc + j fm, j = −count … count. The carrier (j = 0) is the largest line within
    /// ±`tolerance_bins` of fc. A sideband (j ≠ 0) is accepted only as a local maximum within
    /// ±`tolerance_bins` of fc + j fm, above [`SIDEBAND_FLOOR`] of the carrier's line, and
    /// outside the carrier's main lobe (bins closer to the
    /// carrier's line than the window's main-lobe half-width,
    /// [`Window::main_lobe_half_width_bins`], are the carrier's own leakage); a sideband without
    /// such a maximum is absent. When fm is less than two main-lobe half-widths the sidebands
    /// cannot be resolved from the carrier: none is reported, with the warning
    /// `sidebands_not_resolved`.
    pub fn sidebands_checked(
        &self,
        fc_hz: f64,
        fm_hz: f64,
        count: usize,
        tolerance_bins: usize,
    ) -> (Vec<Marker>, Vec<Warning>) {
        let c = count as i64;
        let half = self.window.main_lobe_half_width_bins();
        let need_hz = 2.0 * half as f64 * self.resolution_hz;
        let mut warnings = Vec::new();
        let resolved = fm_hz.abs() >= need_hz * (1.0 - 1e-9);
        if !resolved && count > 0 {
            warnings.push(Warning::new(
                "sidebands_not_resolved",
                format!(
                    "sideband spacing {fm_hz} Hz is below two main-lobe half-widths of the {} window ({need_hz} Hz at {} Hz lines): the sidebands cannot be told from the carrier's leakage; use more lines (at least {} for this spacing)",
                    self.window.name(),
                    self.resolution_hz,
                    (self.fs_hz / 2.0 / (fm_hz.abs() / (2.0 * half as f64))).ceil()
                ),
            ));
        }
        let carrier = self.marker_near(fc_hz, tolerance_bins);
        let kc = carrier
            .map(|p| p.bin as i64)
            .unwrap_or((fc_hz / self.resolution_hz).round() as i64);
        let markers = (-c..=c)
            .filter_map(|j| {
                let f = fc_hz + j as f64 * fm_hz;
                let label = match j {
                    0 => "fc".to_string(),
                    j if j > 0 => format!("fc+{j}fm"),
                    j => format!("fc-{}fm", -j),
                };
                if j == 0 {
                    return carrier.map(|p| Marker::new(label, f, p));
                }
                if !resolved {
                    return None;
                }
                self.local_max_near(f, tolerance_bins, kc, half)
                    .map(|p| Marker::new(label, f, p))
            })
            .collect();
        (markers, warnings)
    }

    /// The largest local maximum within ±`tol` bins of f and at least `half` bins from bin
    /// `kc`, above [`SIDEBAND_FLOOR`] times the line at `kc`, interpolated.
    fn local_max_near(&self, f: f64, tol: usize, kc: i64, half: usize) -> Option<Peak> {
        if f < 0.0 || f > self.fs_hz / 2.0 {
            return None;
        }
        let a = &self.amplitude;
        let k0 = (f / self.resolution_hz).round() as i64;
        let last = a.len() as i64 - 1;
        let lo = (k0 - tol as i64).max(1);
        let hi = (k0 + tol as i64).min(last - 1);
        // lines 140 dB below the carrier's line (or the largest line) are rounding and
        // quantisation (the dynamic range of a 24-bit acquisition, of 7-digit text), not
        // sidebands
        let reference = if kc >= 0 && (kc as usize) < a.len() {
            a[kc as usize]
        } else {
            a.iter().cloned().fold(0.0, f64::max)
        };
        let floor = SIDEBAND_FLOOR * reference;
        let k = (lo..=hi)
            .filter(|&k| (k - kc).abs() >= half as i64)
            .map(|k| k as usize)
            .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1] && a[k] > floor)
            .max_by(|&i, &j| a[i].total_cmp(&a[j]))?;
        Some(interpolate_peak(self, k))
    }

    fn marker_near(&self, f: f64, tol: usize) -> Option<Peak> {
        if f < 0.0 || f > self.fs_hz / 2.0 {
            return None;
        }
        let k0 = (f / self.resolution_hz).round() as i64;
        let last = self.amplitude.len() as i64 - 1;
        let lo = (k0 - tol as i64).max(1);
        let hi = (k0 + tol as i64).min(last - 1);
        if lo > hi {
            return None;
        }
        let k = (lo..=hi)
            .max_by(|&i, &j| self.amplitude[i as usize].total_cmp(&self.amplitude[j as usize]))?
            as usize;
        let a = &self.amplitude;
        if a[k] > a[k - 1] && a[k] >= a[k + 1] {
            Some(interpolate_peak(self, k))
        } else {
            Some(Peak {
                frequency_hz: self.frequency_hz[k],
                amplitude: a[k] * self.tone_factor(),
                bin: k,
                interpolated: false,
            })
        }
    }
}

/// A sideband line must exceed this fraction of the carrier's line (−140 dB): below it, lines
/// are rounding and quantisation, not modulation.
pub const SIDEBAND_FLOOR: f64 = 1e-7;

/// A spectral peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// interpolated frequency, Hz
    pub frequency_hz: f64,
    /// interpolated tone amplitude, in the spectrum's units and convention
    pub amplitude: f64,
    /// the bin of the local maximum
    pub bin: usize,
    /// whether the window-kernel interpolation was applied
    pub interpolated: bool,
}

/// A harmonic or sideband marker.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Marker {
    /// e.g. `2X`, `fc-1fm`
    pub label: String,
    /// where the marker was put, Hz
    pub expected_hz: f64,
    /// the peak found near it, Hz
    pub frequency_hz: f64,
    /// its amplitude, in the spectrum's units and convention
    pub amplitude: f64,
}

impl Marker {
    fn new(label: String, expected_hz: f64, p: Peak) -> Marker {
        Marker {
            label,
            expected_hz,
            frequency_hz: p.frequency_hz,
            amplitude: p.amplitude,
        }
    }
}

/// Interpolate the local maximum at bin k with the window's exact kernel: the ratio of the larger
/// neighbour to the peak line fixes the tone's offset δ ∈ [0, ½] bin (solved by bisection of
/// |W(1−δ)|/|W(δ)|), and the amplitude is the line divided by |W(δ)|/|W(0)|. Exact for an
/// isolated stationary tone (up to the leakage of other components, including the tone's own
/// negative-frequency image), for every window.
pub fn interpolate_peak(s: &Spectrum, k: usize) -> Peak {
    let a = &s.amplitude;
    let tf = s.tone_factor();
    let plain = Peak {
        frequency_hz: s.frequency_hz[k],
        amplitude: a[k] * tf,
        bin: k,
        interpolated: false,
    };
    if k == 0 || k + 1 >= a.len() || a[k] <= 0.0 {
        return plain;
    }
    let (side, r) = if a[k + 1] >= a[k - 1] {
        (1.0, a[k + 1] / a[k])
    } else {
        (-1.0, a[k - 1] / a[k])
    };
    let g = |nu: f64| s.window.relative_response(s.nfft, nu);
    let h = |d: f64| g(1.0 - d) / g(d);
    let d = if r <= h(0.0) {
        0.0
    } else if r >= 1.0 {
        0.5
    } else {
        let (mut lo, mut hi) = (0.0, 0.5);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if h(mid) < r {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    Peak {
        frequency_hz: (k as f64 + side * d) * s.resolution_hz,
        amplitude: a[k] * tf / g(d),
        bin: k,
        interpolated: true,
    }
}

/// Detrending of Welch segments.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Detrend {
    /// none
    None,
    /// subtract the segment mean (scipy's default `constant`)
    #[default]
    Constant,
}

/// Options of [`welch`] (scipy.signal.welch with `scaling='density'`, one-sided).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WelchOptions {
    /// window
    pub window: Window,
    /// segment length (= FFT length)
    pub nperseg: usize,
    /// overlapping samples between segments (< nperseg)
    pub noverlap: usize,
    /// detrending
    pub detrend: Detrend,
}

/// A one-sided power spectral density.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Psd {
    /// frequencies, Hz
    pub frequency_hz: Vec<f64>,
    /// PSD in units²/Hz
    pub psd: Vec<f64>,
    /// e.g. `g^2/Hz`
    pub units: String,
    /// segments averaged
    pub n_segments: usize,
    /// resolution, Hz
    pub resolution_hz: f64,
    /// equivalent noise bandwidth, Hz
    pub enbw_hz: f64,
}

/// Welch's averaged periodogram, as scipy.signal.welch (density scaling, one-sided, mean
/// average): P_k = c |X_k|² / (fs S2), c = 2 except for DC and the Nyquist line of even N.
pub fn welch(x: &[f64], fs_hz: f64, units: &str, o: &WelchOptions) -> Result<Psd> {
    let n = o.nperseg;
    check_signal(x, fs_hz, n, "psd")?;
    if o.noverlap >= n {
        return Err(SignalError::invalid(
            "noverlap",
            format!(
                "overlap of {} samples must be below the segment length {n}",
                o.noverlap
            ),
        ));
    }
    let w = o.window.samples(n);
    let sums = WindowSums::of(&w);
    let m = n / 2 + 1;
    let mut p = vec![0.0; m];
    let mut fft = Rfft::new(n);
    let mut count = 0;
    for s in frame_starts(x.len(), n, n - o.noverlap) {
        let seg = &x[s..s + n];
        let mean = match o.detrend {
            Detrend::Constant => seg.iter().sum::<f64>() / n as f64,
            Detrend::None => 0.0,
        };
        for ((b, v), wi) in fft.input().iter_mut().zip(seg).zip(&w) {
            *b = (v - mean) * wi;
        }
        for (pk, xk) in p.iter_mut().zip(fft.run()) {
            *pk += xk.norm_sqr();
        }
        count += 1;
    }
    let scale = 1.0 / (fs_hz * sums.s2 * count as f64);
    for (k, v) in p.iter_mut().enumerate() {
        let one_sided = if k == 0 || (n.is_multiple_of(2) && k == m - 1) {
            1.0
        } else {
            2.0
        };
        *v *= scale * one_sided;
    }
    let df = fs_hz / n as f64;
    Ok(Psd {
        frequency_hz: (0..m).map(|k| k as f64 * df).collect(),
        psd: p,
        units: if units.is_empty() {
            "1/Hz".into()
        } else {
            format!("{}/Hz", crate::units::squared(units))
        },
        n_segments: count,
        resolution_hz: df,
        enbw_hz: sums.enbw_bins() * df,
    })
}

/// A real cepstrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cepstrum {
    /// quefrency, s (n / fs)
    pub quefrency_s: Vec<f64>,
    /// real cepstrum c = IFFT(ln |FFT(w x)|), dimensionless
    pub cepstrum: Vec<f64>,
    /// window applied before the transform
    pub window: Window,
    /// notes (zero spectral lines floored)
    pub warnings: Vec<Warning>,
}

/// The real cepstrum of one record: c_n = IFFT(ln |X_k|) with X = FFT(w x) (numpy:
/// `irfft(log(abs(rfft(w*x))), n)`). Lines with |X_k| below 1e-15 of the largest are floored there
/// (with a warning) so that the logarithm stays finite. The first `n/2 + 1` quefrencies are
/// returned.
pub fn real_cepstrum(x: &[f64], fs_hz: f64, window: Window) -> Result<Cepstrum> {
    let n = x.len();
    check_signal(x, fs_hz, n.max(2), "cepstrum")?;
    let w = window.samples(n);
    let xw: Vec<f64> = x.iter().zip(&w).map(|(a, b)| a * b).collect();
    let spec = crate::fft::rfft(&xw);
    let max = spec.iter().map(|c| c.norm()).fold(0.0, f64::max);
    if max == 0.0 {
        return Err(SignalError::invalid(
            "cepstrum",
            "the record is all zeros: its cepstrum is undefined",
        ));
    }
    let floor = 1e-15 * max;
    let mut floored = 0;
    let logmag: Vec<num_complex::Complex64> = spec
        .iter()
        .map(|c| {
            let m = c.norm();
            if m < floor {
                floored += 1;
            }
            num_complex::Complex64::new(m.max(floor).ln(), 0.0)
        })
        .collect();
    let c = crate::fft::irfft(&logmag, n);
    let mut warnings = Vec::new();
    if floored > 0 {
        warnings.push(Warning::new(
            "cepstrum_floor",
            format!("{floored} spectral lines were below 1e-15 of the largest and were floored"),
        ));
    }
    let h = n / 2 + 1;
    Ok(Cepstrum {
        quefrency_s: (0..h).map(|i| i as f64 / fs_hz).collect(),
        cepstrum: c[..h].to_vec(),
        window,
        warnings,
    })
}
