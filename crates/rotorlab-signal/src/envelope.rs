//! Envelope analysis for rolling-element bearings: the analytic signal (Hilbert transform by
//! FFT, as `scipy.signal.hilbert`), band-pass + envelope + envelope spectrum, fault-frequency
//! markers, the spectral kurtosis of short-time spectra, and Antoni's fast kurtogram for
//! choosing the band.
//!
//! # Envelope spectrum (docs/signals-advanced.md)
//! The signal is band-passed (Butterworth, zero phase, [`crate::filter`]), its analytic signal
//! a = x + i H[x] is formed, and the envelope |a| (or the squared envelope |a|²) has its mean
//! removed and is analysed like any signal with [`crate::spectrum::amplitude_spectrum`]: the
//! lines are amplitudes of the envelope's modulation, in the unit of the signal (or its square),
//! in the requested amplitude convention.
//!
//! # Kurtogram
//! [`fast_kurtogram`] follows Antoni (2007, "Fast computation of the kurtogram for the detection
//! of transient faults", MSSP 21, 108–124) and his reference implementation: a 1/3-binary tree
//! of quasi-analytic FIR filters (17 and 25 taps, Hamming-windowed) with decimation gives
//! levels 0, 1, 1.6, 2, 2.6, … with bands of width fs/2^(level+1); each cell holds the kurtosis
//! of the complex envelope of its band, K = E|c|⁴ / (E|c|²)² − 2 (− 3 for the real signal at
//! level 0). The band with the largest kurtosis is the one where the signal is most impulsive.

use crate::channel::Signal;
use crate::error::{Result, SignalError};
use crate::filter::{Band, Family, design};
use crate::spectrum::{Marker, Peak, Spectrum, SpectrumOptions, amplitude_spectrum, frame_starts};
use crate::window::Window;
use num_complex::Complex64;
use rotorlab_core::Warning;
use serde::Serialize;
use std::f64::consts::PI;

/// The analytic signal x + i H[x] of a real signal, computed as `scipy.signal.hilbert`: the
/// FFT of x, with the positive-frequency bins doubled, the negative ones zeroed and DC (and the
/// Nyquist bin of even N) kept, transformed back. Its real part is x; its magnitude is the
/// envelope.
pub fn analytic_signal(x: &[f64]) -> Vec<Complex64> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    let half = crate::fft::rfft(x);
    let mut buf = vec![Complex64::new(0.0, 0.0); n];
    for (k, v) in half.iter().enumerate() {
        let h = if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
            1.0
        } else {
            2.0
        };
        buf[k] = v * h;
    }
    crate::fft::cfft(&mut buf, true);
    let s = 1.0 / n as f64;
    buf.iter_mut().for_each(|v| *v *= s);
    buf
}

/// Which envelope is analysed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum EnvelopeKind {
    /// |a|, in the signal's unit
    #[default]
    Magnitude,
    /// |a|², in the signal's unit squared (Randall & Antoni's squared envelope)
    Squared,
}

/// How the demodulation band is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Default)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum BandSelection {
    /// no band-pass: the envelope of the whole signal
    #[default]
    Full,
    /// the given band, Hz
    Band {
        /// lower corner, Hz
        low_hz: f64,
        /// upper corner, Hz
        high_hz: f64,
    },
    /// the band of largest kurtosis of the fast kurtogram
    Kurtogram {
        /// decomposition levels (default: min(8, log2 N − 7))
        levels: Option<usize>,
    },
}

/// Options of [`envelope_spectrum`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnvelopeOptions {
    /// demodulation band
    pub band: BandSelection,
    /// Butterworth prototype order of the band-pass (the band-pass has twice as many poles)
    pub filter_order: usize,
    /// envelope or squared envelope
    pub kind: EnvelopeKind,
    /// spectrum of the envelope (its mean is always removed first)
    pub spectrum: SpectrumOptions,
}

impl Default for EnvelopeOptions {
    fn default() -> Self {
        EnvelopeOptions {
            band: BandSelection::Full,
            filter_order: 4,
            kind: EnvelopeKind::Magnitude,
            spectrum: SpectrumOptions {
                nfft: 16384,
                ..SpectrumOptions::default()
            },
        }
    }
}

/// An envelope spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Envelope {
    /// the demodulation band used, Hz (`None`: the whole signal)
    pub band_hz: Option<(f64, f64)>,
    /// where the band came from: `full`, `given` or `kurtogram`
    pub band_source: &'static str,
    /// the kurtogram cell that chose the band
    pub kurtogram_band: Option<KurtogramBand>,
    /// envelope or squared envelope
    pub kind: EnvelopeKind,
    /// mean of the envelope (removed before the spectrum), in the spectrum's unit
    pub envelope_mean: f64,
    /// the envelope signal (mean not removed)
    pub envelope: Vec<f64>,
    /// the envelope spectrum: `units` is the signal's unit (or its square)
    pub spectrum: Spectrum,
    /// notes
    pub warnings: Vec<Warning>,
}

/// The band-pass filter of a band in (0, fs/2]: low- or high-pass when a corner is at an end,
/// `None` for the whole band.
fn band_filter(lo: f64, hi: f64, fs: f64, order: usize) -> Result<Option<crate::filter::Sos>> {
    let nyq = fs / 2.0;
    let low_end = lo <= 1e-3 * nyq;
    let high_end = hi >= 0.999 * nyq;
    let band = match (low_end, high_end) {
        (true, true) => return Ok(None),
        (true, false) => Band::Lowpass(hi),
        (false, true) => Band::Highpass(lo),
        (false, false) => Band::Bandpass(lo, hi),
    };
    design(Family::Butterworth, order, band, fs).map(Some)
}

/// Band-pass, demodulate and analyse: the envelope spectrum of a signal (see the module
/// documentation).
pub fn envelope_spectrum(sig: &Signal, o: &EnvelopeOptions) -> Result<Envelope> {
    let fs = sig.fs_hz;
    crate::channel::check_fs(&sig.meta.name, fs)?;
    crate::channel::check_finite(&sig.meta.name, &sig.samples, fs, sig.t0_s)?;
    let mut warnings = Vec::new();
    let nyq = fs / 2.0;
    let (band, source, kband) = match o.band {
        BandSelection::Full => (None, "full", None),
        BandSelection::Band { low_hz, high_hz } => {
            if !(low_hz.is_finite() && high_hz.is_finite() && 0.0 <= low_hz && low_hz < high_hz)
                || high_hz > nyq
            {
                return Err(SignalError::invalid(
                    "band",
                    format!(
                        "band {low_hz} Hz .. {high_hz} Hz must satisfy 0 ≤ low < high ≤ fs/2 = {nyq} Hz"
                    ),
                ));
            }
            (Some((low_hz, high_hz)), "given", None)
        }
        BandSelection::Kurtogram { levels } => {
            let k = fast_kurtogram(&sig.samples, fs, levels)?;
            let choice = impulsive_band(&k, &sig.samples, fs);
            // the choice's own warning replaces the kurtogram's "no positive kurtosis" one
            warnings.extend(
                k.warnings
                    .iter()
                    .filter(|w| w.code != "kurtogram_not_impulsive")
                    .cloned(),
            );
            match choice {
                Ok(b) => (Some((b.low_hz, b.high_hz)), "kurtogram", Some(b)),
                Err((full, w)) => {
                    warnings.push(w);
                    (Some((full.low_hz, full.high_hz)), "full", Some(full))
                }
            }
        }
    };
    let filtered = match band {
        Some((lo, hi)) => match band_filter(lo, hi, fs, o.filter_order)? {
            Some(sos) => sos.filtfilt(&sig.samples)?,
            None => sig.samples.clone(),
        },
        None => sig.samples.clone(),
    };
    let a = analytic_signal(&filtered);
    let env: Vec<f64> = match o.kind {
        EnvelopeKind::Magnitude => a.iter().map(|z| z.norm()).collect(),
        EnvelopeKind::Squared => a.iter().map(|z| z.norm_sqr()).collect(),
    };
    let mean = env.iter().sum::<f64>() / env.len() as f64;
    let centred: Vec<f64> = env.iter().map(|v| v - mean).collect();
    let units = match o.kind {
        EnvelopeKind::Magnitude => sig.meta.unit.symbol.clone(),
        EnvelopeKind::Squared => sig.meta.unit.squared_symbol(),
    };
    let mut so = o.spectrum;
    if so.nfft > centred.len() {
        warnings.push(Warning::new(
            "short_record",
            format!(
                "the record has {} samples, fewer than the frame of {}; one frame of the whole record is used",
                centred.len(),
                so.nfft
            ),
        ));
        so.nfft = centred.len();
    }
    let spectrum = amplitude_spectrum(&centred, fs, &units, &so)?;
    Ok(Envelope {
        band_hz: band,
        band_source: source,
        kurtogram_band: kband,
        kind: o.kind,
        envelope_mean: mean,
        envelope: env,
        spectrum,
        warnings,
    })
}

/// A fault frequency checked in an envelope spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultLine {
    /// name, e.g. `BPFI`
    pub name: String,
    /// multiple of the shaft speed (e.g. 5.4152)
    pub multiple: f64,
    /// kinematic frequency, Hz
    pub expected_hz: f64,
    /// the largest line within the tolerance of each harmonic 1 … count (labels `1X` …
    /// meaning harmonics of this fault frequency)
    pub harmonics: Vec<Marker>,
    /// position of the fundamental's line among the spectrum's peaks in the search range,
    /// largest first (1 = the strongest line); `None` when no peak lies within the tolerance
    pub rank: Option<usize>,
    /// amplitude of the fundamental's line relative to the strongest line in the range
    pub relative_amplitude: f64,
    /// relative deviation of the found fundamental from the kinematic frequency
    pub deviation: Option<f64>,
}

/// Fault lines against the peaks of an envelope spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaultReport {
    /// shaft speed used, Hz
    pub shaft_hz: f64,
    /// search range of the peaks, Hz
    pub range_hz: (f64, f64),
    /// relative tolerance of the frequency match (e.g. 0.01 for 1 %)
    pub tolerance: f64,
    /// the strongest line in the range
    pub strongest: Option<Peak>,
    /// the fault lines, in the order given
    pub lines: Vec<FaultLine>,
}

/// Check fault frequencies `multiple × shaft_hz` in a spectrum: for each, the line within
/// ±`tolerance` (relative) of each of its first `harmonics` multiples, and the rank of the
/// fundamental's line among the local maxima in `range_hz` (largest first).
pub fn fault_lines(
    s: &Spectrum,
    shaft_hz: f64,
    faults: &[(String, f64)],
    harmonics: usize,
    tolerance: f64,
    range_hz: (f64, f64),
) -> Result<FaultReport> {
    if !(shaft_hz.is_finite() && shaft_hz > 0.0) {
        return Err(SignalError::invalid(
            "speed",
            format!("shaft speed {shaft_hz} Hz must be positive"),
        ));
    }
    if !(tolerance.is_finite() && tolerance > 0.0 && tolerance < 0.5) {
        return Err(SignalError::invalid(
            "tolerance",
            format!("relative tolerance {tolerance} must be in (0, 0.5)"),
        ));
    }
    for (name, m) in faults {
        if !(m.is_finite() && *m > 0.0) {
            return Err(SignalError::invalid(
                "faults",
                format!("fault '{name}': multiple {m} of the shaft speed must be positive"),
            ));
        }
    }
    let (lo, hi) = range_hz;
    let peaks: Vec<Peak> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz >= lo && p.frequency_hz <= hi)
        .collect();
    let strongest = peaks.first().copied();
    let top = strongest.map(|p| p.amplitude).unwrap_or(0.0);
    let df = s.resolution_hz;
    let lines = faults
        .iter()
        .map(|(name, m)| {
            let f0 = m * shaft_hz;
            let marks: Vec<Marker> = (1..=harmonics.max(1))
                .filter_map(|n| {
                    let f = n as f64 * f0;
                    let tol = ((tolerance * f) / df).ceil().max(1.0) as usize;
                    s.harmonics(f, 1, tol).into_iter().next().map(|mut mk| {
                        mk.label = format!("{n}x{name}");
                        mk
                    })
                })
                .collect();
            let rank = peaks
                .iter()
                .position(|p| (p.frequency_hz - f0).abs() <= tolerance * f0)
                .map(|i| i + 1);
            let fund = rank.map(|r| peaks[r - 1]);
            FaultLine {
                name: name.clone(),
                multiple: *m,
                expected_hz: f0,
                harmonics: marks,
                rank,
                relative_amplitude: match (fund, top > 0.0) {
                    (Some(p), true) => p.amplitude / top,
                    _ => 0.0,
                },
                deviation: fund.map(|p| (p.frequency_hz - f0) / f0),
            }
        })
        .collect();
    Ok(FaultReport {
        shaft_hz,
        range_hz,
        tolerance,
        strongest,
        lines,
    })
}

/// Spectral kurtosis of short-time spectra.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectralKurtosis {
    /// line frequencies, Hz
    pub frequency_hz: Vec<f64>,
    /// SK(f) = ⟨|X|⁴⟩ / ⟨|X|²⟩² − 2 over the frames (dimensionless): 0 for stationary Gaussian
    /// noise, −1 for a steady tone, large for impulsive content; DC and the Nyquist line are
    /// real and read 1 for Gaussian noise
    pub kurtosis: Vec<f64>,
    /// frame length
    pub nfft: usize,
    /// frames
    pub n_frames: usize,
}

/// The spectral kurtosis (Antoni 2006) of `x` from frames of `nfft` samples with the given
/// window and overlap (a fraction in [0, 1)).
pub fn spectral_kurtosis(
    x: &[f64],
    fs_hz: f64,
    nfft: usize,
    overlap: f64,
    window: Window,
) -> Result<SpectralKurtosis> {
    crate::channel::check_fs("spectral kurtosis", fs_hz)?;
    crate::channel::check_finite("spectral kurtosis", x, fs_hz, 0.0)?;
    if nfft < 4 || x.len() < nfft {
        return Err(SignalError::invalid(
            "nfft",
            format!(
                "frame length {nfft} must be at least 4 and at most the record length {}",
                x.len()
            ),
        ));
    }
    if !(0.0..1.0).contains(&overlap) {
        return Err(SignalError::invalid(
            "overlap",
            format!("overlap {overlap} must be in [0, 1)"),
        ));
    }
    let step = ((1.0 - overlap) * nfft as f64).round().max(1.0) as usize;
    let w = window.samples(nfft);
    let m = nfft / 2 + 1;
    let (mut s2, mut s4) = (vec![0.0; m], vec![0.0; m]);
    let mut fft = crate::fft::Rfft::new(nfft);
    let mut frames = 0;
    for s in frame_starts(x.len(), nfft, step) {
        let frame = &x[s..s + nfft];
        let mean = frame.iter().sum::<f64>() / nfft as f64;
        for ((b, v), wi) in fft.input().iter_mut().zip(frame).zip(&w) {
            *b = (v - mean) * wi;
        }
        for (k, z) in fft.run().iter().enumerate() {
            let p = z.norm_sqr();
            s2[k] += p;
            s4[k] += p * p;
        }
        frames += 1;
    }
    if frames < 2 {
        return Err(SignalError::invalid(
            "nfft",
            format!("frames of {nfft} samples give only one frame: the kurtosis needs several"),
        ));
    }
    let nf = frames as f64;
    let kurtosis = s2
        .iter()
        .zip(&s4)
        .map(|(a, b)| {
            let (m2, m4) = (a / nf, b / nf);
            if m2 > 0.0 { m4 / (m2 * m2) - 2.0 } else { 0.0 }
        })
        .collect();
    Ok(SpectralKurtosis {
        frequency_hz: (0..m).map(|k| k as f64 * fs_hz / nfft as f64).collect(),
        kurtosis,
        nfft,
        n_frames: frames,
    })
}

/// One cell (band) of a kurtogram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KurtogramBand {
    /// level (0, 1, 1.585, 2, 2.585, …): the band is fs / 2^(level+1) wide
    pub level: f64,
    /// centre frequency, Hz
    pub center_hz: f64,
    /// bandwidth, Hz
    pub bandwidth_hz: f64,
    /// lower edge, Hz
    pub low_hz: f64,
    /// upper edge, Hz
    pub high_hz: f64,
    /// kurtosis of the band's complex envelope (dimensionless)
    pub kurtosis: f64,
}

/// A fast kurtogram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Kurtogram {
    /// decomposition levels asked for
    pub n_levels: usize,
    /// level of each row: 0, 1, log2(3), 2, 1 + log2(3), 3, …, n_levels (2 n_levels rows)
    pub levels: Vec<f64>,
    /// bandwidth of each row, Hz
    pub bandwidth_hz: Vec<f64>,
    /// centre frequencies of the 3·2^n_levels columns, Hz (the finest grid; a band of a row
    /// covers several columns)
    pub frequency_hz: Vec<f64>,
    /// kurtosis per row and column (dimensionless, not clipped; Antoni's plots clip at 0)
    pub kurtosis: Vec<Vec<f64>>,
    /// the bands of every row, in increasing frequency
    pub bands: Vec<Vec<KurtogramBand>>,
    /// the band of largest kurtosis (ties: the lower frequency, then the coarser level)
    pub best: KurtogramBand,
    /// notes
    pub warnings: Vec<Warning>,
}

/// Relative energy below which a kurtogram cell counts as empty: −60 dB of the record's
/// energy, the level of filter leakage and rounding, not of a signal component.
pub const MIN_BAND_ENERGY: f64 = 1e-6;

/// Family-wise false-alarm probability of [`kurtosis_threshold`]: the chance that a Gaussian
/// record has any cell above its threshold.
pub const KURTOSIS_FALSE_ALARM: f64 = 0.01;

/// Upper tail of the standard normal distribution, P(Z > z) = erfc(z/√2)/2 (Numerical
/// Recipes' erfc, fractional error < 1.2·10⁻⁷).
fn normal_tail(z: f64) -> f64 {
    let x = z / std::f64::consts::SQRT_2;
    let ax = x.abs();
    let t = 1.0 / (1.0 + 0.5 * ax);
    let r = t
        * (-ax * ax - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    0.5 * if x >= 0.0 { r } else { 2.0 - r }
}

/// The kurtosis that a cell of Gaussian noise exceeds with probability at most
/// [`KURTOSIS_FALSE_ALARM`] / `n_cells` (Bonferroni over the cells of the kurtogram): q σ, with
/// q = z + 2 (z² − 1) γ/6 the Gaussian quantile z corrected (Cornish–Fisher, skewness term
/// doubled to be conservative) for the skewness γ ≈ 10/√N of the estimate, and σ the standard
/// deviation of the kurtosis estimate of Gaussian noise — √(24/N) for the real
/// signal (level 0, N samples) and 2/√(B T) for a complex envelope of bandwidth B over the
/// record length T (B T independent complex samples; Antoni 2006 gives 2/√K for K averages of the
/// spectral kurtosis). A band touching DC or the Nyquist frequency (other than level 0) holds
/// its own mirror image, so its complex envelope is partly real and Gaussian noise reads up to
/// K = 1 there: its threshold is 1 + z √(24/(B T)).
pub fn kurtosis_threshold(
    band: &KurtogramBand,
    n_samples: usize,
    fs_hz: f64,
    n_cells: usize,
) -> f64 {
    let alpha = KURTOSIS_FALSE_ALARM / n_cells.max(1) as f64;
    // z with P(Z > z) = α, by bisection
    let (mut lo, mut hi) = (0.0, 40.0);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if normal_tail(m) > alpha {
            lo = m;
        } else {
            hi = m;
        }
    }
    let z = 0.5 * (lo + hi);
    let bt = (band.bandwidth_hz * n_samples as f64 / fs_hz).max(1.0);
    let nn = if band.level == 0.0 {
        n_samples.max(1) as f64
    } else {
        bt
    };
    // the kurtosis estimate of a short record is skewed to the right (skewness ≈ 10/√N by
    // simulation, tools/signal/kurtosis_null.py): Cornish–Fisher, with the skewness term
    // doubled to stay conservative in the far tail (the one-term expansion falls short there)
    let gamma = 10.0 / nn.sqrt();
    let q = z + 2.0 * (z * z - 1.0) * gamma / 6.0;
    let edge = band.low_hz <= 1e-9 * fs_hz || band.high_hz >= 0.5 * fs_hz * (1.0 - 1e-9);
    if band.level == 0.0 {
        q * (24.0 / nn).sqrt()
    } else if edge {
        // a band at DC or Nyquist holds its own mirror image: its envelope is (partly) real,
        // and a real Gaussian envelope has E|c|⁴/(E|c|²)² − 2 = 1, with the real estimate's σ
        1.0 + q * (24.0 / bt).sqrt()
    } else {
        q * 2.0 / bt.sqrt()
    }
}

/// The demodulation band of `--band auto`: the cell of largest kurtosis among those that
/// (a) hold at least [`MIN_BAND_ENERGY`] of the record's energy (a cell with only leakage or
/// rounding is never chosen) and (b) whose kurtosis exceeds the Gaussian-noise threshold
/// [`kurtosis_threshold`] (an impulsive band, not the largest of many noise estimates). Ties: the
/// lower frequency, then the coarser level (as [`Kurtogram::best`]). When no cell qualifies,
/// `Err` with the level-0 cell (the whole band, which holds the signal's energy) and the
/// warning `kurtogram_not_impulsive`.
pub fn impulsive_band(
    k: &Kurtogram,
    x: &[f64],
    fs_hz: f64,
) -> std::result::Result<KurtogramBand, (KurtogramBand, Warning)> {
    impulsive_band_min_width(k, x, fs_hz, 0.0)
}

/// As [`impulsive_band`], among the cells at least `min_bandwidth_hz` wide only: a
/// demodulation band must hold the carrier's sidebands at ± the fault frequency to show it in
/// the envelope (a band narrower than the fault frequency demodulates to nothing there). The
/// Gaussian thresholds still count every cell of the kurtogram. When no wide-enough cell
/// qualifies, `Err` with the level-0 cell and the warning `kurtogram_not_impulsive` (naming
/// the width).
pub fn impulsive_band_min_width(
    k: &Kurtogram,
    x: &[f64],
    fs_hz: f64,
    min_bandwidth_hz: f64,
) -> std::result::Result<KurtogramBand, (KurtogramBand, Warning)> {
    if let Some(b) = impulsive_bands(k, x, fs_hz, min_bandwidth_hz).first() {
        return Ok(*b);
    }
    let n = x.len();
    let n_cells: usize = k.bands.iter().map(|r| r.len()).sum();
    let full = k.bands[0][0];
    let kb = k
        .bands
        .iter()
        .flatten()
        .filter(|b| b.bandwidth_hz >= min_bandwidth_hz * (1.0 - 1e-9))
        .copied()
        .max_by(|a, b| a.kurtosis.total_cmp(&b.kurtosis))
        .unwrap_or(full);
    let wide = if min_bandwidth_hz > 0.0 {
        format!(" at least {min_bandwidth_hz:.0} Hz wide")
    } else {
        String::new()
    };
    Err((
        full,
        Warning::new(
            "kurtogram_not_impulsive",
            format!(
                "no kurtogram band{wide} is impulsive: the largest kurtosis, {:.3} in {:.0}–{:.0} Hz, is within what Gaussian noise gives there (threshold {:.3}) or the band is empty; the whole band 0–{:.0} Hz is demodulated instead (give --band for a resonance band)",
                kb.kurtosis,
                kb.low_hz,
                kb.high_hz,
                kurtosis_threshold(&kb, n, fs_hz, n_cells),
                full.high_hz
            ),
        ),
    ))
}

/// Every impulsive cell of a kurtogram at least `min_bandwidth_hz` wide — holding at least
/// [`MIN_BAND_ENERGY`] of the record's energy, with a kurtosis above its Gaussian-noise
/// threshold [`kurtosis_threshold`] — in decreasing kurtosis (ties: the lower frequency, then
/// the coarser level). The first is [`impulsive_band_min_width`]'s band; the others let a
/// caller look for fault lines in a second resonance band when the most impulsive one holds
/// something else (an intermittent burst).
pub fn impulsive_bands(
    k: &Kurtogram,
    x: &[f64],
    fs_hz: f64,
    min_bandwidth_hz: f64,
) -> Vec<KurtogramBand> {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n.max(1) as f64;
    let c: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let spec = crate::fft::rfft(&c);
    // cumulative energy per line, for the energy in [lo, hi]
    let mut cum = Vec::with_capacity(spec.len() + 1);
    cum.push(0.0);
    for z in &spec {
        cum.push(cum.last().copied().unwrap_or(0.0) + z.norm_sqr());
    }
    let total = *cum.last().unwrap_or(&0.0);
    let df = fs_hz / n.max(1) as f64;
    let energy = |b: &KurtogramBand| -> f64 {
        let i0 = ((b.low_hz / df).ceil() as usize).min(spec.len());
        let i1 = (((b.high_hz / df).floor() as usize) + 1).min(spec.len());
        if total > 0.0 && i1 > i0 {
            (cum[i1] - cum[i0]) / total
        } else {
            0.0
        }
    };
    let n_cells: usize = k.bands.iter().map(|r| r.len()).sum();
    let mut out: Vec<KurtogramBand> = k
        .bands
        .iter()
        .flatten()
        .filter(|b| {
            b.bandwidth_hz >= min_bandwidth_hz * (1.0 - 1e-9)
                && energy(b) >= MIN_BAND_ENERGY
                && b.kurtosis > kurtosis_threshold(b, n, fs_hz, n_cells)
        })
        .copied()
        .collect();
    out.sort_by(|a, b| {
        b.kurtosis
            .total_cmp(&a.kurtosis)
            .then(a.low_hz.total_cmp(&b.low_hz))
            .then(a.level.total_cmp(&b.level))
    });
    out
}

/// Coefficients of MATLAB's `fir1(order, wn)` low-pass (Hamming window, unit DC gain); `wn` is
/// the cut-off as a fraction of the Nyquist frequency.
pub fn fir1_lowpass(order: usize, wn: f64) -> Vec<f64> {
    let m = order as f64 / 2.0;
    let h: Vec<f64> = (0..=order)
        .map(|n| {
            let t = n as f64 - m;
            let ideal = if t == 0.0 {
                wn
            } else {
                (PI * wn * t).sin() / (PI * t)
            };
            let w = 0.54 - 0.46 * (2.0 * PI * n as f64 / order as f64).cos();
            ideal * w
        })
        .collect();
    let s: f64 = h.iter().sum();
    h.into_iter().map(|v| v / s).collect()
}

struct Bank {
    h: Vec<Complex64>,
    g: Vec<Complex64>,
    h1: Vec<Complex64>,
    h2: Vec<Complex64>,
    h3: Vec<Complex64>,
}

impl Bank {
    /// Antoni's analytic generating filters.
    fn new() -> Bank {
        let n = 16;
        let h: Vec<Complex64> = fir1_lowpass(n, 0.4)
            .iter()
            .enumerate()
            .map(|(k, v)| Complex64::from_polar(*v, 2.0 * PI * k as f64 * 0.125))
            .collect();
        // g(k) = h(mod(−k, N)) (−1)^k, k = 1 … N (a 16-tap high-pass mirror of h)
        let g: Vec<Complex64> = (1..=n)
            .map(|k| {
                let m = (n - k % n) % n;
                let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                h[m] * s
            })
            .collect();
        let n1 = 3 * n / 2;
        let h1: Vec<Complex64> = fir1_lowpass(n1, 2.0 / 3.0 * 0.4)
            .iter()
            .enumerate()
            .map(|(k, v)| Complex64::from_polar(*v, 2.0 * PI * k as f64 * 0.25 / 3.0))
            .collect();
        let h2 = h1
            .iter()
            .enumerate()
            .map(|(k, v)| v * Complex64::from_polar(1.0, 2.0 * PI * k as f64 / 6.0))
            .collect();
        let h3 = h1
            .iter()
            .enumerate()
            .map(|(k, v)| v * Complex64::from_polar(1.0, 2.0 * PI * k as f64 / 3.0))
            .collect();
        Bank { h, g, h1, h2, h3 }
    }
}

/// Causal FIR filtering from rest (MATLAB `filter(b, 1, x)`), keeping outputs
/// `first, first + step, …`.
fn fir_decimate(b: &[Complex64], x: &[Complex64], first: usize, step: usize) -> Vec<Complex64> {
    let mut out = Vec::with_capacity(x.len() / step + 1);
    let mut i = first;
    while i < x.len() {
        let mut acc = Complex64::new(0.0, 0.0);
        for (k, bk) in b.iter().enumerate().take(i + 1) {
            acc += bk * x[i - k];
        }
        out.push(acc);
        i += step;
    }
    out
}

/// Kurtosis of a (complex) signal, Antoni's `kurt2`: E|x − x̄|⁴ / (E|x − x̄|²)² − 2 (− 3 when
/// `real`); 0 for an empty or zero signal.
fn kurt(x: &[Complex64], real: bool) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<Complex64>() / n;
    let (mut e2, mut e4) = (0.0, 0.0);
    for v in x {
        let p = (v - mean).norm_sqr();
        e2 += p;
        e4 += p * p;
    }
    let (e2, e4) = (e2 / n, e4 / n);
    if e2 < f64::EPSILON {
        return 0.0;
    }
    e4 / (e2 * e2) - if real { 3.0 } else { 2.0 }
}

fn tail(x: &[Complex64], from: usize) -> &[Complex64] {
    &x[from.min(x.len())..]
}

type Rows = Vec<Vec<f64>>;

/// One analysis level of the tree (Antoni's `K_wpQ_local`).
fn kwpq_local(x: &[Complex64], real: bool, bk: &Bank, nlevel: usize, level: usize) -> (Rows, Rows) {
    let (lh, lg) = (bk.h.len(), bk.g.len());
    let a = fir_decimate(&bk.h, x, 1, 2);
    let mut d = fir_decimate(&bk.g, x, 1, 2);
    for (j, v) in d.iter_mut().enumerate() {
        if j % 2 == 0 {
            *v = -*v;
        }
    }
    let k1 = kurt(tail(&a, lh - 1), false);
    let k2 = kurt(tail(&d, lg - 1), false);
    let tern = |s: &[Complex64]| -> [f64; 3] {
        [&bk.h1, &bk.h2, &bk.h3].map(|f| kurt(tail(&fir_decimate(f, s, 2, 3), lh - 1), false))
    };
    let (ka, kd) = if level > 2 {
        (tern(&a), tern(&d))
    } else {
        ([0.0; 3], [0.0; 3])
    };
    let mut k: Rows;
    let mut kq: Rows;
    if level == 1 {
        k = vec![[vec![k1; 3], vec![k2; 3]].concat()];
        kq = vec![[ka.to_vec(), kd.to_vec()].concat()];
    } else {
        let (kra, kqa) = kwpq_local(&a, false, bk, nlevel, level - 1);
        let (krd, kqd) = kwpq_local(&d, false, bk, nlevel, level - 1);
        k = vec![[vec![k1; kra[0].len()], vec![k2; krd[0].len()]].concat()];
        for (ra, rd) in kra.iter().zip(&krd) {
            k.push([ra.clone(), rd.clone()].concat());
        }
        let long = kqa[0].len() / 3;
        let mut first = Vec::with_capacity(6 * long);
        for v in ka.iter().chain(kd.iter()) {
            first.extend(std::iter::repeat_n(*v, long));
        }
        kq = vec![first];
        for (ra, rd) in kqa.iter().zip(&kqd) {
            kq.push([ra.clone(), rd.clone()].concat());
        }
    }
    if level == nlevel {
        let k0 = kurt(x, real);
        k.insert(0, vec![k0; k[0].len()]);
        let t = tern(x);
        let long = kq[0].len() / 3;
        let mut first = Vec::with_capacity(3 * long);
        for v in t {
            first.extend(std::iter::repeat_n(v, long));
        }
        let keep = kq.len().saturating_sub(2);
        kq.truncate(keep);
        kq.insert(0, first);
    }
    (k, kq)
}

/// Antoni's fast kurtogram of `x` up to `levels` decomposition levels (default
/// min(8, ⌊log2 N⌋ − 7); at most log2 N − 7). The mean is removed first.
pub fn fast_kurtogram(x: &[f64], fs_hz: f64, levels: Option<usize>) -> Result<Kurtogram> {
    crate::channel::check_fs("kurtogram", fs_hz)?;
    crate::channel::check_finite("kurtogram", x, fs_hz, 0.0)?;
    let n = x.len();
    let max_levels = (n as f64).log2() - 7.0;
    if max_levels < 1.0 {
        return Err(SignalError::invalid(
            "kurtogram",
            format!("the record has {n} samples; the kurtogram needs at least 256"),
        ));
    }
    let nlevel = levels.unwrap_or((max_levels.floor() as usize).min(8));
    if nlevel == 0 || nlevel as f64 > max_levels {
        return Err(SignalError::invalid(
            "levels",
            format!(
                "{nlevel} levels: between 1 and log2(N) − 7 = {:.1} for this record of {n} samples",
                max_levels
            ),
        ));
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let xc: Vec<Complex64> = x.iter().map(|v| Complex64::new(v - mean, 0.0)).collect();
    let bank = Bank::new();
    let (kd, kq) = kwpq_local(&xc, true, &bank, nlevel, nlevel);
    // rows: level 0, then for i = 1 … nlevel−1: binary level i, ternary level i + log2(3) − 1,
    // then binary level nlevel
    let mut rows: Rows = vec![kd[0].clone()];
    let mut lv = vec![0.0];
    for i in 1..nlevel {
        rows.push(kd[i].clone());
        lv.push(i as f64);
        rows.push(kq[i - 1].clone());
        lv.push(i as f64 + 3f64.log2() - 1.0);
    }
    rows.push(kd[nlevel].clone());
    lv.push(nlevel as f64);
    let ncol = 3 << nlevel;
    let col_w = fs_hz / (3 << (nlevel + 1)) as f64;
    let freq: Vec<f64> = (0..ncol).map(|j| (j as f64 + 0.5) * col_w).collect();
    let mut bands = Vec::new();
    let mut best: Option<(KurtogramBand, usize, usize)> = None;
    for (r, (row, l)) in rows.iter().zip(&lv).enumerate() {
        let bw = fs_hz / 2f64.powf(l + 1.0);
        let nb = (fs_hz / 2.0 / bw).round() as usize;
        let per = ncol / nb;
        let mut rb = Vec::with_capacity(nb);
        for b in 0..nb {
            let c0 = b * per;
            let lo = c0 as f64 * col_w;
            let band = KurtogramBand {
                level: *l,
                center_hz: lo + bw / 2.0,
                bandwidth_hz: bw,
                low_hz: lo,
                high_hz: lo + bw,
                kurtosis: row[c0],
            };
            let better = match &best {
                None => true,
                Some((bb, bc, br)) => {
                    band.kurtosis > bb.kurtosis
                        || (band.kurtosis == bb.kurtosis && (c0, r) < (*bc, *br))
                }
            };
            if better {
                best = Some((band, c0, r));
            }
            rb.push(band);
        }
        bands.push(rb);
    }
    let best = best.expect("at least one band").0;
    let mut warnings = Vec::new();
    if best.kurtosis <= 0.0 {
        warnings.push(Warning::new(
            "kurtogram_not_impulsive",
            format!(
                "no band has a positive kurtosis (largest {:.3}): the signal shows no impulsive band; the envelope band is arbitrary",
                best.kurtosis
            ),
        ));
    }
    Ok(Kurtogram {
        n_levels: nlevel,
        bandwidth_hz: lv.iter().map(|l| fs_hz / 2f64.powf(l + 1.0)).collect(),
        levels: lv,
        frequency_hz: freq,
        kurtosis: rows,
        bands,
        best,
        warnings,
    })
}
