//! Trending: overall and nX levels over a series of recordings, baselines and alarm limits.
//!
//! A trend takes one value per recording and quantity (band RMS velocity or acceleration,
//! peak, peak-to-peak, crest factor, kurtosis, or an nX vector), a **baseline** (the first N
//! records, a list of named records or a time range) and sets, per quantity:
//!
//! - the **statistical limit** mean + k·σ of the baseline values (σ the sample standard
//!   deviation, n − 1 in the denominator; k = [`DEFAULT_K`] = 3 unless the manifest says
//!   otherwise: a normally distributed baseline exceeds it on 0.135 % of the readings);
//! - fixed **alert** and **danger** limits where given (e.g. ISO 20816 zone boundaries);
//! - for nX vectors the **vector change** |X − X̄| from the baseline mean vector X̄, with the
//!   statistical limit k·σ_v (σ_v² = Σ|X_i − X̄|²/(n − 1)) and fixed vector alert/danger
//!   limits, and the statistical **acceptance region** (an annular sector of the polar plot:
//!   amplitude Ā ± k·σ_A, phase lag φ̄ ± k·σ_φ about the circular mean φ̄).
//!
//! The formulas, the manifest format and the JSON fields are in `docs/signals.md` (section
//! "Trending"). [`run_manifest`] reads a manifest and every recording it lists; [`analyse`]
//! does the statistics on values already measured; [`measure`] measures one recording.

use crate::channel::{MetaOverride, Signal};
use crate::convert::{self, Method};
use crate::error::{Result, SignalError};
use crate::filter::{self, Band, Family};
use crate::io::{self, ReadOptions};
use crate::order::{self, Edge, KeyphasorOptions, OrderTrackOptions, Tacho};
use crate::spectrum::{self, Averaging, Correction, SpectrumOptions};
use crate::units::{Amplitude, EngUnit, Kind};
use crate::window::Window;
use num_complex::Complex64;
use rotorlab_core::Warning;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Default multiplier k of the statistical limit mean + k·σ.
pub const DEFAULT_K: f64 = 3.0;
/// A baseline of fewer records than this gets the warning `few_baseline_records`.
pub const FEW_BASELINE_RECORDS: usize = 5;
/// Default baseline when the manifest names none: the first 5 records.
pub const DEFAULT_BASELINE_RECORDS: usize = 5;
/// A baseline value whose modified z-score 0.6745 (x − median)/MAD exceeds this is reported as
/// an outlier (Iglewicz and Hoaglin 1993); checked for baselines of [`FEW_BASELINE_RECORDS`]
/// records or more.
pub const OUTLIER_Z: f64 = 3.5;
/// A record whose nX speed differs from the baseline mean speed by more than this fraction
/// gets the warning `speed_differs_from_baseline`.
pub const SPEED_TOLERANCE: f64 = 0.05;

// ------------------------------------------------------------------------------------------
// quantities

/// What is trended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QuantityKind {
    /// RMS acceleration in a band, from the spectrum (default band 10 Hz .. 1 kHz, unit g)
    AccelerationRms,
    /// RMS velocity in a band, from the spectrum (default 10 Hz .. 1 kHz, mm/s; ISO 20816)
    VelocityRms,
    /// RMS displacement in a band, from the spectrum (default 10 Hz .. 1 kHz, µm)
    DisplacementRms,
    /// largest |x − mean| in the time domain (optionally band-passed)
    Peak,
    /// max − min in the time domain
    PeakToPeak,
    /// peak / RMS in the time domain (√2 for a sinusoid), dimensionless
    CrestFactor,
    /// m4 / m2² (Pearson, not excess: 3 for Gaussian noise, 1.5 for a sinusoid), dimensionless
    Kurtosis,
    /// nX vector: amplitude and phase lag from the keyphasor (order tracking), or the
    /// amplitude alone from a flat-top spectrum at n × the given speed
    Nx,
}

impl QuantityKind {
    /// Parse a manifest `kind`.
    pub fn parse(s: &str) -> Result<QuantityKind> {
        Ok(
            match s.trim().to_ascii_lowercase().replace('-', "_").as_str() {
                "acceleration_rms" | "acc_rms" => QuantityKind::AccelerationRms,
                "velocity_rms" | "vel_rms" => QuantityKind::VelocityRms,
                "displacement_rms" | "disp_rms" => QuantityKind::DisplacementRms,
                "peak" | "0_pk" => QuantityKind::Peak,
                "peak_to_peak" | "pk_pk" => QuantityKind::PeakToPeak,
                "crest_factor" | "crest" => QuantityKind::CrestFactor,
                "kurtosis" => QuantityKind::Kurtosis,
                "nx" | "order" => QuantityKind::Nx,
                _ => {
                    return Err(SignalError::invalid(
                        "kind",
                        format!(
                            "'{s}' is not a trend quantity; use acceleration_rms, velocity_rms, displacement_rms, peak, peak_to_peak, crest_factor, kurtosis or nx"
                        ),
                    ));
                }
            },
        )
    }

    fn label(self) -> &'static str {
        match self {
            QuantityKind::AccelerationRms => "acceleration RMS",
            QuantityKind::VelocityRms => "velocity RMS",
            QuantityKind::DisplacementRms => "displacement RMS",
            QuantityKind::Peak => "peak",
            QuantityKind::PeakToPeak => "peak-to-peak",
            QuantityKind::CrestFactor => "crest factor",
            QuantityKind::Kurtosis => "kurtosis",
            QuantityKind::Nx => "nX",
        }
    }

    fn dimensionless(self) -> bool {
        matches!(self, QuantityKind::CrestFactor | QuantityKind::Kurtosis)
    }

    fn band_rms_kind(self) -> Option<Kind> {
        match self {
            QuantityKind::AccelerationRms => Some(Kind::Acceleration),
            QuantityKind::VelocityRms => Some(Kind::Velocity),
            QuantityKind::DisplacementRms => Some(Kind::Displacement),
            _ => None,
        }
    }
}

/// A level with an optional unit (`"4.5 mm/s"`, or a bare number in the quantity's unit).
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    /// the number
    pub value: f64,
    /// its unit, if given
    pub unit: Option<EngUnit>,
}

impl Level {
    /// Parse `"4.5 mm/s"`, `"0.3g"`, `"7"`.
    pub fn parse(field: &str, text: &str) -> Result<Level> {
        let t = text.trim();
        let split = t
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-')))
            .unwrap_or(t.len());
        let (num, rest) = t.split_at(split);
        let value: f64 = num.trim().parse().map_err(|_| {
            SignalError::invalid(
                field,
                format!("'{text}' is not a number with an optional unit, e.g. \"4.5 mm/s\""),
            )
        })?;
        if !value.is_finite() {
            return Err(SignalError::invalid(
                field,
                format!("'{text}' is not finite"),
            ));
        }
        let rest = rest.trim();
        let unit = if rest.is_empty() {
            None
        } else {
            Some(EngUnit::parse(rest).map_err(|_| {
                SignalError::invalid(
                    field,
                    format!(
                        "'{text}': unknown unit '{rest}' (use g, m/s^2, mm/s, in/s, um, mil …)"
                    ),
                )
            })?)
        };
        Ok(Level { value, unit })
    }

    fn resolve(&self, field: &str, to: &EngUnit) -> Result<f64> {
        match &self.unit {
            None => Ok(self.value),
            Some(u) => {
                let f = u.factor_to(to).map_err(|_| {
                    SignalError::invalid(
                        field,
                        format!(
                            "{} {} cannot be compared with a quantity in {}",
                            self.value, u.symbol, to.symbol
                        ),
                    )
                })?;
                Ok(self.value * f)
            }
        }
    }
}

/// One trended quantity, parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct QuantitySpec {
    /// name in tables and JSON (default: the kind, with the band or order)
    pub name: String,
    /// what is measured
    pub kind: QuantityKind,
    /// band, Hz: the band of a band RMS (default 10 Hz .. 1 kHz), or the Butterworth band-pass
    /// (order 4, zero phase) applied before peak, peak-to-peak, crest factor and kurtosis
    pub band_hz: Option<(f64, f64)>,
    /// output unit; default: g / mm/s / µm for the band RMS kinds, the channel's unit
    /// otherwise; another motion kind than the channel's is reached by integration or
    /// differentiation (jω for band RMS and nX, [`convert::convert`] in the frequency
    /// domain with a high-pass at the band's lower edge, or 2 Hz, for the time-domain kinds)
    pub unit: Option<EngUnit>,
    /// order n of an nX quantity
    pub order: f64,
    /// amplitude convention of an nX quantity (0-pk, pk-pk, RMS)
    pub convention: Amplitude,
    /// frame length of the spectra (band RMS, nX without keyphasor); default min(8192, record)
    pub nfft: Option<usize>,
    /// multiplier of σ in the statistical limits
    pub k: f64,
    /// fixed alert limit on the value
    pub alert: Option<Level>,
    /// fixed danger limit on the value
    pub danger: Option<Level>,
    /// fixed alert limit on the nX vector change
    pub vector_alert: Option<Level>,
    /// fixed danger limit on the nX vector change
    pub vector_danger: Option<Level>,
}

impl QuantitySpec {
    /// A quantity of `kind` with the defaults (k = 3, no fixed limits, order 1, 0-pk).
    pub fn new(kind: QuantityKind) -> QuantitySpec {
        QuantitySpec {
            name: kind.label().to_string(),
            kind,
            band_hz: None,
            unit: None,
            order: 1.0,
            convention: Amplitude::ZeroPeak,
            nfft: None,
            k: DEFAULT_K,
            alert: None,
            danger: None,
            vector_alert: None,
            vector_danger: None,
        }
    }

    fn default_unit(&self) -> Option<EngUnit> {
        let s = match self.kind {
            QuantityKind::AccelerationRms => "g",
            QuantityKind::VelocityRms => "mm/s",
            QuantityKind::DisplacementRms => "um",
            _ => return None,
        };
        EngUnit::parse(s).ok()
    }

    fn band_or_default(&self) -> Option<(f64, f64)> {
        match (self.band_hz, self.kind.band_rms_kind()) {
            (Some(b), _) => Some(b),
            (None, Some(_)) => Some((10.0, 1000.0)),
            (None, None) => None,
        }
    }
}

// ------------------------------------------------------------------------------------------
// measuring one record

/// How the shaft speed of a record is known, for nX quantities.
#[derive(Debug, Clone, PartialEq)]
pub enum SpeedSource<'a> {
    /// no speed (nX quantities fail)
    None,
    /// a keyphasor channel and its detector options: amplitude and phase lag
    Keyphasor(&'a Signal, KeyphasorOptions),
    /// a known constant speed, rpm: amplitude only (no phase reference)
    Speed(f64),
}

/// The value of one quantity in one record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measured {
    /// the level, in `units` (for nX: the amplitude in the quantity's convention)
    pub value: f64,
    /// the nX vector A e^{−iφ} in `units` and the quantity's convention (None without a
    /// keyphasor)
    #[serde(skip)]
    pub vector: Option<Complex64>,
    /// unit of the value ("" for dimensionless quantities)
    pub units: String,
    /// shaft speed of the record, rpm (nX quantities)
    pub speed_rpm: Option<f64>,
    /// notes
    pub warnings: Vec<Warning>,
}

fn output_unit(q: &QuantitySpec, sig: &Signal) -> Option<EngUnit> {
    if q.kind.dimensionless() {
        return None;
    }
    q.unit
        .clone()
        .or_else(|| q.default_unit())
        .or_else(|| Some(sig.meta.unit.clone()))
}

fn integrations(q: &QuantitySpec, sig: &Signal, to: &EngUnit) -> Result<i32> {
    let from = &sig.meta.unit;
    if from.kind == to.kind {
        return Ok(0);
    }
    from.kind.integrations_to(to.kind).ok_or_else(|| {
        SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!(
                "channel '{}' is in '{}' ({:?}): it cannot give {} in {} ({:?}); give the channel's unit (units, sensitivity)",
                sig.meta.name, from.symbol, from.kind, q.kind.label(), to.symbol, to.kind
            ),
        )
    })
}

fn nfft_of(q: &QuantitySpec, sig: &Signal) -> usize {
    q.nfft.unwrap_or(8192).min(sig.len())
}

/// Band RMS from the averaged spectrum: Hann frames (50 % overlap, mean removed) with energy
/// correction, each line converted by (1/(2πf))^m for m integrations, √(Σ lines² in band).
fn band_rms(q: &QuantitySpec, sig: &Signal, to: &EngUnit) -> Result<(f64, Vec<Warning>)> {
    let m = integrations(q, sig, to)?;
    let (lo, hi) = q.band_or_default().expect("band RMS kinds have a band");
    let mut warnings = Vec::new();
    let nyq = sig.fs_hz / 2.0;
    if hi >= nyq {
        warnings.push(Warning::new(
            "band_above_nyquist",
            format!(
                "quantity '{}': the band ends at {hi} Hz, at or above fs/2 = {nyq} Hz of '{}'; lines up to fs/2 are used",
                q.name, sig.meta.name
            ),
        ));
    }
    let o = SpectrumOptions {
        window: Window::Hann,
        nfft: nfft_of(q, sig),
        overlap: 0.5,
        averaging: Averaging::Linear,
        correction: Correction::Energy,
        convention: Amplitude::Rms,
        remove_mean: true,
    };
    let s = spectrum::amplitude_spectrum(&sig.samples, sig.fs_hz, &sig.meta.unit.symbol, &o)?;
    if m > 0 && lo < 2.0 * s.resolution_hz {
        warnings.push(Warning::new(
            "band_below_resolution",
            format!(
                "quantity '{}': the band starts at {lo} Hz, below two lines ({:.4} Hz) of the {}-sample frames; integration amplifies the lowest lines",
                q.name,
                2.0 * s.resolution_hz,
                s.nfft
            ),
        ));
    }
    let unit = sig.meta.unit.si_factor / to.si_factor;
    let mut ms = 0.0;
    let mut lines = 0;
    for (f, a) in s.frequency_hz.iter().zip(&s.amplitude).skip(1) {
        if *f < lo || *f > hi || *f >= nyq {
            continue;
        }
        let c = unit * (2.0 * PI * f).powi(-m);
        ms += (a * c).powi(2);
        lines += 1;
    }
    if lines == 0 {
        // a band between two lines (or above fs/2) has no level: 0 would read as "quiet"
        return Err(SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!(
                "the band {lo} .. {hi} Hz holds no spectral line of '{}' (lines every {} Hz up to fs/2 = {nyq} Hz): check fs or widen the band",
                sig.meta.name, s.resolution_hz
            ),
        ));
    }
    Ok((ms.sqrt(), warnings))
}

/// Time-domain statistics of the (converted, band-passed) channel.
fn time_stats(q: &QuantitySpec, sig: &Signal, to: Option<&EngUnit>) -> Result<f64> {
    let mut x: Vec<f64>;
    match to {
        Some(u) if u.kind != sig.meta.unit.kind => {
            integrations(q, sig, u)?;
            let hp = q.band_hz.map(|b| b.0).unwrap_or(2.0);
            x = convert::convert(sig, u, Method::Frequency, hp)?.samples;
        }
        Some(u) => {
            let f = sig.meta.unit.factor_to(u)?;
            x = sig.samples.iter().map(|v| v * f).collect();
        }
        None => x = sig.samples.clone(),
    }
    if let Some((lo, hi)) = q.band_hz {
        let band = if lo <= 0.0 {
            Band::Lowpass(hi)
        } else {
            Band::Bandpass(lo, hi)
        };
        let sos = filter::design(Family::Butterworth, 4, band, sig.fs_hz)?;
        x = sos.filtfilt(&x)?;
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let (mut m2, mut m4) = (0.0, 0.0);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in &x {
        let d = v - mean;
        m2 += d * d;
        m4 += d * d * d * d;
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    m2 /= n;
    m4 /= n;
    let peak = (hi - mean).max(mean - lo);
    let zero = |what: &str| {
        SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!(
                "channel '{}' is constant: its {what} is undefined",
                sig.meta.name
            ),
        )
    };
    let value = match q.kind {
        QuantityKind::Peak => peak,
        QuantityKind::PeakToPeak => hi - lo,
        QuantityKind::CrestFactor => {
            if m2 == 0.0 {
                return Err(zero("crest factor"));
            }
            peak / m2.sqrt()
        }
        QuantityKind::Kurtosis => {
            if m2 == 0.0 {
                return Err(zero("kurtosis"));
            }
            m4 / (m2 * m2)
        }
        _ => unreachable!("time-domain kinds only"),
    };
    if !value.is_finite() {
        return Err(SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!(
                "the {} of channel '{}' is not a finite number (band {:?} Hz at fs = {} Hz): check fs and the band",
                q.kind.label(),
                sig.meta.name,
                q.band_hz,
                sig.fs_hz
            ),
        ));
    }
    Ok(value)
}

/// The nX vector (0-pk, channel unit) and the mean speed, rpm.
fn nx_vector(
    q: &QuantitySpec,
    sig: &Signal,
    speed: &SpeedSource,
    warnings: &mut Vec<Warning>,
) -> Result<(Option<Complex64>, f64, f64)> {
    let n = q.order;
    if !(n.is_finite() && n > 0.0) {
        return Err(SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!("order {n} must be a positive number"),
        ));
    }
    match speed {
        SpeedSource::None => Err(SignalError::invalid(
            format!("quantity '{}'", q.name),
            format!(
                "an nX quantity needs a speed reference for '{}': a keyphasor channel or a speed",
                sig.meta.name
            ),
        )),
        SpeedSource::Keyphasor(kp, o) => {
            let tacho = Tacho::from_signal(kp, o)?;
            warnings.extend(tacho.warnings.iter().cloned());
            let model = tacho.angle_model()?;
            let spr = (8.0 * n).ceil().max(64.0) as usize;
            let t = order::order_track(
                sig,
                &model,
                &OrderTrackOptions {
                    orders: vec![n],
                    samples_per_rev: spr,
                    revs_per_block: 1,
                    convention: Amplitude::ZeroPeak,
                },
            )?;
            warnings.extend(t.warnings.iter().cloned());
            if t.points.is_empty() {
                return Err(SignalError::invalid(
                    format!("quantity '{}'", q.name),
                    format!(
                        "'{}' covers no whole revolution between keyphasor marks",
                        sig.meta.name
                    ),
                ));
            }
            let k = t.points.len() as f64;
            let x: Complex64 = t
                .points
                .iter()
                .map(|p| Complex64::new(p.vectors[0].re, p.vectors[0].im))
                .sum::<Complex64>()
                / k;
            let sp: Vec<f64> = t.points.iter().map(|p| p.speed_rpm).collect();
            let mean = sp.iter().sum::<f64>() / k;
            let (lo, hi) = sp
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(*v), b.max(*v))
                });
            if (hi - lo) > 0.02 * mean {
                warnings.push(Warning::new(
                    "speed_not_steady",
                    format!(
                        "'{}': the speed varies from {lo:.1} to {hi:.1} rpm within the record; the {n}X vector is their mean",
                        sig.meta.name
                    ),
                ));
            }
            Ok((Some(x), x.norm(), mean))
        }
        SpeedSource::Speed(rpm) => {
            if !(rpm.is_finite() && *rpm > 0.0) {
                return Err(SignalError::invalid(
                    "speed",
                    format!("speed {rpm} rpm must be positive"),
                ));
            }
            let f = n * rpm / 60.0;
            let o = SpectrumOptions {
                window: Window::FlatTop,
                nfft: nfft_of(q, sig),
                overlap: 0.5,
                averaging: Averaging::Linear,
                correction: Correction::Amplitude,
                convention: Amplitude::ZeroPeak,
                remove_mean: true,
            };
            let s =
                spectrum::amplitude_spectrum(&sig.samples, sig.fs_hz, &sig.meta.unit.symbol, &o)?;
            let df = s.resolution_hz;
            if f < 6.0 * df || f > sig.fs_hz / 2.0 - 3.0 * df {
                return Err(SignalError::invalid(
                    format!("quantity '{}'", q.name),
                    format!(
                        "{n}X at {rpm} rpm is {f:.3} Hz, outside 6 lines ({:.3} Hz) .. fs/2 of '{}'; use a longer record or nfft",
                        6.0 * df,
                        sig.meta.name
                    ),
                ));
            }
            let k0 = (f / df).round() as usize;
            let a = (k0 - 3..=k0 + 3)
                .map(|k| s.amplitude[k])
                .fold(0.0, f64::max);
            Ok((None, a, *rpm))
        }
    }
}

/// Measure one quantity of one record: `sig` in its engineering unit (after calibration), the
/// speed reference for nX quantities.
pub fn measure(q: &QuantitySpec, sig: &Signal, speed: &SpeedSource) -> Result<Measured> {
    let to = output_unit(q, sig);
    let mut warnings = Vec::new();
    let units = to.as_ref().map(|u| u.symbol.clone()).unwrap_or_default();
    match q.kind {
        QuantityKind::AccelerationRms
        | QuantityKind::VelocityRms
        | QuantityKind::DisplacementRms => {
            let to = to.expect("band RMS kinds have a unit");
            let want = q.kind.band_rms_kind().expect("band RMS kind");
            if to.kind != want {
                return Err(SignalError::invalid(
                    format!("quantity '{}'", q.name),
                    format!("unit {} is not a {:?} unit", to.symbol, want),
                ));
            }
            let (v, w) = band_rms(q, sig, &to)?;
            warnings.extend(w);
            Ok(Measured {
                value: v,
                vector: None,
                units,
                speed_rpm: None,
                warnings,
            })
        }
        QuantityKind::Peak
        | QuantityKind::PeakToPeak
        | QuantityKind::CrestFactor
        | QuantityKind::Kurtosis => {
            let unit_for_stats = if q.kind.dimensionless() {
                q.unit.clone()
            } else {
                to.clone()
            };
            let v = time_stats(q, sig, unit_for_stats.as_ref())?;
            Ok(Measured {
                value: v,
                vector: None,
                units,
                speed_rpm: None,
                warnings,
            })
        }
        QuantityKind::Nx => {
            let to = to.expect("nX has a unit");
            let m = integrations(q, sig, &to)?;
            let (x, a, rpm) = nx_vector(q, sig, speed, &mut warnings)?;
            let w = 2.0 * PI * q.order * rpm / 60.0;
            let unit = sig.meta.unit.si_factor / to.si_factor;
            let conv = q.convention.from_zero_peak();
            let jw = Complex64::new(0.0, w).powi(-m);
            Ok(Measured {
                value: a * unit * w.powi(-m) * conv,
                vector: x.map(|x| x * jw * unit * conv),
                units,
                speed_rpm: Some(rpm),
                warnings,
            })
        }
    }
}

// ------------------------------------------------------------------------------------------
// statistics over the records

/// Which records form the baseline.
#[derive(Debug, Clone, PartialEq)]
pub enum BaselineSpec {
    /// the first N records in time order
    First(usize),
    /// the records with these labels
    Labels(Vec<String>),
    /// the records with from ≤ time ≤ until (Unix seconds, UTC)
    Range {
        /// start, s since 1970-01-01T00:00:00Z
        from_s: Option<f64>,
        /// end, s
        until_s: Option<f64>,
    },
}

/// One record as the statistics see it.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordValues {
    /// label (unique)
    pub label: String,
    /// file, as given
    pub file: String,
    /// channel name
    pub channel: String,
    /// time, s since 1970-01-01T00:00:00Z
    pub time_s: f64,
    /// where the time came from: `manifest` or `file_modified`
    pub time_source: &'static str,
    /// one measurement per quantity, in the order of the quantities
    pub values: Vec<Measured>,
}

/// Alarm state of a reading, in increasing severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AlarmLevel {
    /// within every limit
    Ok,
    /// above the statistical limit (value, vector change) or outside the acceptance region
    Statistical,
    /// at or above a fixed alert limit
    Alert,
    /// at or above a fixed danger limit
    Danger,
}

/// A record in the trend.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrendRecord {
    /// position in time order (0-based)
    pub index: usize,
    /// label
    pub label: String,
    /// file as written in the manifest
    pub file: String,
    /// channel name
    pub channel: String,
    /// time, ISO 8601 UTC
    pub time_utc: String,
    /// time, s since 1970-01-01T00:00:00Z
    pub time_unix_s: f64,
    /// days since the first record
    pub days_from_first: f64,
    /// `manifest` or `file_modified`
    pub time_source: &'static str,
    /// shaft speed (from the first nX quantity), rpm
    pub speed_rpm: Option<f64>,
    /// whether the record is in the baseline
    pub baseline: bool,
}

/// Baseline statistics of a quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BaselineStats {
    /// number of baseline records
    pub n: usize,
    /// mean value
    pub mean: f64,
    /// sample standard deviation (n − 1), None for n < 2
    pub std: Option<f64>,
    /// smallest and largest baseline value
    pub min: f64,
    /// largest
    pub max: f64,
    /// nX: mean vector X̄ [re, im] (quantity's unit and convention)
    pub mean_vector: Option<[f64; 2]>,
    /// nX: amplitude |X̄| and phase lag of the mean vector, deg
    pub mean_vector_amplitude: Option<f64>,
    /// phase lag of X̄, deg [0, 360)
    pub mean_vector_phase_lag_deg: Option<f64>,
    /// nX: σ_v = √(Σ|X_i − X̄|²/(n − 1))
    pub vector_std: Option<f64>,
    /// nX: circular mean of the phase lags, deg [0, 360)
    pub phase_lag_mean_deg: Option<f64>,
    /// nX: standard deviation of the phase lags about their circular mean, deg
    pub phase_lag_std_deg: Option<f64>,
    /// nX: mean speed of the baseline records, rpm
    pub speed_rpm: Option<f64>,
}

/// The statistical acceptance region of an nX vector: amplitude and phase-lag bands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Acceptance {
    /// Ā − kσ_A (at least 0)
    pub amplitude_min: f64,
    /// Ā + kσ_A
    pub amplitude_max: f64,
    /// φ̄, deg
    pub phase_lag_center_deg: f64,
    /// k σ_φ, deg (at most 180: every phase)
    pub phase_lag_half_width_deg: f64,
}

/// The limits of a quantity, in its unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Limits {
    /// k of mean + k·σ
    pub k: f64,
    /// mean + k·σ of the baseline (None for fewer than 2 baseline records)
    pub statistical: Option<f64>,
    /// fixed alert limit
    pub alert: Option<f64>,
    /// fixed danger limit
    pub danger: Option<f64>,
    /// k·σ_v on the vector change
    pub vector_statistical: Option<f64>,
    /// fixed alert limit on the vector change
    pub vector_alert: Option<f64>,
    /// fixed danger limit on the vector change
    pub vector_danger: Option<f64>,
    /// statistical acceptance region of the nX vector
    pub acceptance: Option<Acceptance>,
}

/// One reading of a quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrendPoint {
    /// record index (time order)
    pub record: usize,
    /// the value (nX: amplitude)
    pub value: f64,
    /// nX with a keyphasor: phase lag, deg [0, 360)
    pub phase_lag_deg: Option<f64>,
    /// nX vector, real part
    pub re: Option<f64>,
    /// nX vector, imaginary part
    pub im: Option<f64>,
    /// |X − X̄| from the baseline mean vector
    pub vector_change: Option<f64>,
    /// (value − mean)/σ of the baseline
    pub z_score: Option<f64>,
    /// the most severe limit reached
    pub alarm: AlarmLevel,
    /// every limit reached: statistical, alert, danger, vector_statistical, vector_alert,
    /// vector_danger, outside_acceptance
    pub exceeded: Vec<&'static str>,
}

/// The first record after (outside) the baseline that reaches a limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    /// limit code (as in `exceeded`)
    pub limit: &'static str,
    /// the limit, in the quantity's unit
    pub limit_value: Option<f64>,
    /// record index
    pub record: usize,
    /// record label
    pub label: String,
    /// record time, ISO 8601 UTC
    pub time_utc: String,
    /// days since the first record
    pub days_from_first: f64,
    /// the value compared (value or vector change)
    pub value: f64,
}

/// The trend of one quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QuantityTrend {
    /// name
    pub name: String,
    /// kind
    pub kind: QuantityKind,
    /// unit of values and limits ("" when dimensionless)
    pub units: String,
    /// nX: 0-pk, pk-pk or RMS; band RMS: RMS; time-domain: None
    pub amplitude_convention: Option<&'static str>,
    /// band, Hz [low, high]
    pub band_hz: Option<[f64; 2]>,
    /// nX: order
    pub order: Option<f64>,
    /// nX: whether phases are available (keyphasor)
    pub phase_referenced: Option<bool>,
    /// baseline statistics
    pub baseline: BaselineStats,
    /// limits
    pub limits: Limits,
    /// one point per record, time order
    pub points: Vec<TrendPoint>,
    /// first crossing of each limit outside the baseline
    pub first_crossings: Vec<Crossing>,
}

/// The baseline used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BaselineInfo {
    /// name (`default`, or the name of `[baselines.NAME]`)
    pub name: String,
    /// how it is chosen, e.g. "first 5 records"
    pub rule: String,
    /// record indices
    pub records: Vec<usize>,
}

/// A trend over a series of recordings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trend {
    /// manifest title
    pub title: Option<String>,
    /// the baseline
    pub baseline: BaselineInfo,
    /// the records, in time order
    pub records: Vec<TrendRecord>,
    /// one trend per quantity
    pub quantities: Vec<QuantityTrend>,
    /// notes: few baseline records, outliers, speeds that differ …
    pub warnings: Vec<Warning>,
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

fn sample_std(v: &[f64]) -> Option<f64> {
    if v.len() < 2 {
        return None;
    }
    let m = mean(v);
    Some((v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt())
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// Modified z-scores 0.6745 (x − median)/MAD (Iglewicz and Hoaglin); with MAD = 0 the mean
/// absolute deviation × 1.253314 replaces 1.4826 MAD; all zeros when every value is equal.
pub fn modified_z_scores(v: &[f64]) -> Vec<f64> {
    if v.is_empty() {
        return Vec::new();
    }
    let m = median(v);
    let dev: Vec<f64> = v.iter().map(|x| (x - m).abs()).collect();
    let mad = median(&dev);
    if mad > 0.0 {
        return v.iter().map(|x| 0.6745 * (x - m) / mad).collect();
    }
    let meanad = mean(&dev);
    if meanad > 0.0 {
        return v.iter().map(|x| (x - m) / (1.253314 * meanad)).collect();
    }
    vec![0.0; v.len()]
}

/// Wrap an angle in degrees to (−180, 180].
fn wrap180(d: f64) -> f64 {
    let r = d.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}

fn lag_of(x: Complex64) -> f64 {
    let l = (-x.arg()).to_degrees().rem_euclid(360.0);
    if l >= 360.0 { 0.0 } else { l }
}

/// Select the baseline records (indices into `records`, which are in time order).
pub fn select_baseline(records: &[RecordValues], spec: &BaselineSpec) -> Result<Vec<usize>> {
    let idx: Vec<usize> = match spec {
        BaselineSpec::First(n) => {
            if *n == 0 {
                return Err(SignalError::invalid(
                    "baseline.first",
                    "a baseline of 0 records: give at least 1 (better 5 or more)",
                ));
            }
            (0..(*n).min(records.len())).collect()
        }
        BaselineSpec::Labels(ls) => {
            let mut v = Vec::new();
            for l in ls {
                match records.iter().position(|r| &r.label == l) {
                    Some(i) => v.push(i),
                    None => {
                        return Err(SignalError::invalid(
                            "baseline.records",
                            format!(
                                "no record labelled '{l}'; the labels are: {}",
                                records
                                    .iter()
                                    .map(|r| r.label.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        ));
                    }
                }
            }
            v.sort_unstable();
            v.dedup();
            v
        }
        BaselineSpec::Range { from_s, until_s } => records
            .iter()
            .enumerate()
            .filter(|(_, r)| {
                from_s.is_none_or(|f| r.time_s >= f) && until_s.is_none_or(|u| r.time_s <= u)
            })
            .map(|(i, _)| i)
            .collect(),
    };
    if idx.is_empty() {
        return Err(SignalError::invalid(
            "baseline",
            "the baseline selects no record",
        ));
    }
    Ok(idx)
}

fn describe(spec: &BaselineSpec) -> String {
    match spec {
        BaselineSpec::First(n) => format!("first {n} records"),
        BaselineSpec::Labels(l) => format!("records {}", l.join(", ")),
        BaselineSpec::Range { from_s, until_s } => format!(
            "records from {} until {}",
            from_s.map(iso_utc).unwrap_or_else(|| "the start".into()),
            until_s.map(iso_utc).unwrap_or_else(|| "the end".into())
        ),
    }
}

/// Statistics, limits and alarms over measured records. `records` are sorted by time here.
/// `baseline_name` is only reported.
pub fn analyse(
    title: Option<String>,
    quantities: &[QuantitySpec],
    mut records: Vec<RecordValues>,
    baseline: &BaselineSpec,
    baseline_name: &str,
) -> Result<Trend> {
    if records.is_empty() {
        return Err(SignalError::invalid("records", "the trend has no records"));
    }
    if quantities.is_empty() {
        return Err(SignalError::invalid(
            "quantities",
            "the trend has no quantities: give at least one [[quantities]] entry",
        ));
    }
    for r in &records {
        if r.values.len() != quantities.len() {
            return Err(SignalError::invalid(
                "records",
                format!(
                    "record '{}' has {} values for {} quantities",
                    r.label,
                    r.values.len(),
                    quantities.len()
                ),
            ));
        }
    }
    records.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let mut warnings = Vec::new();
    for w in records.windows(2) {
        if w[0].time_s == w[1].time_s {
            warnings.push(Warning::new(
                "duplicate_time",
                format!(
                    "records '{}' and '{}' have the same time {}",
                    w[0].label,
                    w[1].label,
                    iso_utc(w[0].time_s)
                ),
            ));
        }
    }
    let base = select_baseline(&records, baseline)?;
    let nb = base.len();
    if let BaselineSpec::First(n) = baseline
        && *n > records.len()
    {
        warnings.push(Warning::new(
            "baseline_too_small",
            format!(
                "the baseline asks for the first {n} records but there are {}",
                records.len()
            ),
        ));
    }
    if nb < 2 {
        warnings.push(Warning::new(
            "baseline_too_small",
            format!(
                "the baseline has {nb} record: no standard deviation, so no statistical limits (give 5 or more)"
            ),
        ));
    } else if nb < FEW_BASELINE_RECORDS {
        warnings.push(Warning::new(
            "few_baseline_records",
            format!(
                "the baseline has only {nb} records: its standard deviation is uncertain by about {:.0} % (1/√(2(n − 1))); {FEW_BASELINE_RECORDS} or more are recommended",
                100.0 / (2.0 * (nb - 1) as f64).sqrt()
            ),
        ));
    }
    if nb == records.len() {
        warnings.push(Warning::new(
            "no_records_after_baseline",
            "every record is in the baseline: nothing is compared with the limits",
        ));
    }
    let is_base = |i: usize| base.contains(&i);
    let t0 = records[0].time_s;
    let mut qts = Vec::new();
    for (qi, q) in quantities.iter().enumerate() {
        let unit_text = records[0].values[qi].units.clone();
        let unit = if unit_text.is_empty() {
            None
        } else {
            Some(EngUnit::parse_or_other(&unit_text))
        };
        if let Some(r) = records.iter().find(|r| r.values[qi].units != unit_text) {
            return Err(SignalError::invalid(
                format!("quantity '{}'", q.name),
                format!(
                    "record '{}' gives it in '{}', the first record in '{unit_text}'",
                    r.label, r.values[qi].units
                ),
            ));
        }
        let resolve = |what: &str, l: &Option<Level>| -> Result<Option<f64>> {
            match (l, &unit) {
                (None, _) => Ok(None),
                (Some(l), Some(u)) => Ok(Some(l.resolve(what, u)?)),
                (Some(l), None) => {
                    if let Some(u) = &l.unit {
                        return Err(SignalError::invalid(
                            what,
                            format!(
                                "quantity '{}' is dimensionless: give the limit without a unit (not {})",
                                q.name, u.symbol
                            ),
                        ));
                    }
                    Ok(Some(l.value))
                }
            }
        };
        let field = |f: &str| format!("quantity '{}' {f}", q.name);
        let alert = resolve(&field("alert"), &q.alert)?;
        let danger = resolve(&field("danger"), &q.danger)?;
        let vector_alert = resolve(&field("vector_alert"), &q.vector_alert)?;
        let vector_danger = resolve(&field("vector_danger"), &q.vector_danger)?;
        if !(q.k.is_finite() && q.k > 0.0) {
            return Err(SignalError::invalid(
                field("k"),
                format!("k = {} must be a positive number", q.k),
            ));
        }
        let vals: Vec<f64> = records.iter().map(|r| r.values[qi].value).collect();
        let bv: Vec<f64> = base.iter().map(|&i| vals[i]).collect();
        let bmean = mean(&bv);
        let bstd = sample_std(&bv);
        let stat = bstd.map(|s| bmean + q.k * s);
        // outliers of the values (the median absolute deviation needs a few values)
        let check_outliers = nb >= FEW_BASELINE_RECORDS;
        for (j, z) in modified_z_scores(&bv)
            .iter()
            .enumerate()
            .filter(|_| check_outliers)
        {
            if z.abs() > OUTLIER_Z {
                let r = &records[base[j]];
                warnings.push(Warning::new(
                    "baseline_outlier",
                    format!(
                        "quantity '{}': baseline record '{}' reads {:.6} {unit_text} (modified z-score {z:.1} > {OUTLIER_Z}); check it or leave it out of the baseline",
                        q.name, r.label, bv[j]
                    ),
                ));
            }
        }
        // nX vectors
        let vectors: Vec<Option<Complex64>> = records.iter().map(|r| r.values[qi].vector).collect();
        let has_vectors = q.kind == QuantityKind::Nx && vectors.iter().all(|v| v.is_some());
        if q.kind == QuantityKind::Nx && !has_vectors && vectors.iter().any(|v| v.is_some()) {
            warnings.push(Warning::new(
                "nx_phase_missing",
                format!(
                    "quantity '{}': some records have no keyphasor; vector change and acceptance region are left out",
                    q.name
                ),
            ));
        }
        if q.kind == QuantityKind::Nx && vectors.iter().all(|v| v.is_none()) {
            warnings.push(Warning::new(
                "nx_no_phase",
                format!(
                    "quantity '{}': no keyphasor, amplitudes only (no phase, vector change or acceptance region)",
                    q.name
                ),
            ));
        }
        let (mut xbar, mut vstd, mut acc, mut plag_mean, mut plag_std) =
            (None, None, None, None, None);
        if has_vectors {
            let bx: Vec<Complex64> = base.iter().map(|&i| vectors[i].unwrap()).collect();
            let xm = bx.iter().sum::<Complex64>() / nb as f64;
            xbar = Some(xm);
            let d: Vec<f64> = bx.iter().map(|x| (x - xm).norm()).collect();
            if nb >= 2 {
                vstd = Some((d.iter().map(|v| v * v).sum::<f64>() / (nb - 1) as f64).sqrt());
            }
            let lags: Vec<f64> = bx.iter().map(|x| lag_of(*x)).collect();
            let u: Complex64 = lags
                .iter()
                .map(|l| Complex64::from_polar(1.0, l.to_radians()))
                .sum();
            let pm = u.arg().to_degrees().rem_euclid(360.0);
            plag_mean = Some(pm);
            let dev: Vec<f64> = lags.iter().map(|l| wrap180(l - pm)).collect();
            if nb >= 2 {
                let ps = (dev.iter().map(|v| v * v).sum::<f64>() / (nb - 1) as f64).sqrt();
                plag_std = Some(ps);
                let s = bstd.unwrap_or(0.0);
                acc = Some(Acceptance {
                    amplitude_min: (bmean - q.k * s).max(0.0),
                    amplitude_max: bmean + q.k * s,
                    phase_lag_center_deg: pm,
                    phase_lag_half_width_deg: (q.k * ps).min(180.0),
                });
            }
            for (j, z) in modified_z_scores(&d).iter().enumerate() {
                if check_outliers && *z > OUTLIER_Z {
                    let r = &records[base[j]];
                    warnings.push(Warning::new(
                        "baseline_outlier",
                        format!(
                            "quantity '{}': the vector of baseline record '{}' is {:.6} {unit_text} from the baseline mean (modified z-score {z:.1} > {OUTLIER_Z})",
                            q.name, r.label, d[j]
                        ),
                    ));
                }
            }
        }
        let vstat = vstd.map(|s| q.k * s);
        // speeds of nX records
        let bspeed = if q.kind == QuantityKind::Nx {
            let s: Vec<f64> = base
                .iter()
                .filter_map(|&i| records[i].values[qi].speed_rpm)
                .collect();
            if s.is_empty() { None } else { Some(mean(&s)) }
        } else {
            None
        };
        if let Some(bs) = bspeed {
            for r in &records {
                if let Some(s) = r.values[qi].speed_rpm
                    && (s - bs).abs() > SPEED_TOLERANCE * bs
                {
                    warnings.push(Warning::new(
                        "speed_differs_from_baseline",
                        format!(
                            "quantity '{}': record '{}' runs at {s:.1} rpm, the baseline at {bs:.1} rpm; nX vectors depend on speed",
                            q.name, r.label
                        ),
                    ));
                }
            }
        }
        let mut points = Vec::new();
        for (i, r) in records.iter().enumerate() {
            let m = &r.values[qi];
            let mut ex = Vec::new();
            if stat.is_some_and(|s| m.value > s) {
                ex.push("statistical");
            }
            if alert.is_some_and(|a| m.value >= a) {
                ex.push("alert");
            }
            if danger.is_some_and(|d| m.value >= d) {
                ex.push("danger");
            }
            let change = match (m.vector, xbar) {
                (Some(x), Some(xm)) if has_vectors => Some((x - xm).norm()),
                _ => None,
            };
            if let Some(c) = change {
                if vstat.is_some_and(|s| c > s) {
                    ex.push("vector_statistical");
                }
                if vector_alert.is_some_and(|a| c >= a) {
                    ex.push("vector_alert");
                }
                if vector_danger.is_some_and(|d| c >= d) {
                    ex.push("vector_danger");
                }
            }
            if let (Some(a), Some(x)) = (&acc, m.vector) {
                let lag = lag_of(x);
                if m.value < a.amplitude_min
                    || m.value > a.amplitude_max
                    || wrap180(lag - a.phase_lag_center_deg).abs() > a.phase_lag_half_width_deg
                {
                    ex.push("outside_acceptance");
                }
            }
            let alarm = ex
                .iter()
                .map(|e| match *e {
                    "danger" | "vector_danger" => AlarmLevel::Danger,
                    "alert" | "vector_alert" => AlarmLevel::Alert,
                    _ => AlarmLevel::Statistical,
                })
                .max()
                .unwrap_or(AlarmLevel::Ok);
            points.push(TrendPoint {
                record: i,
                value: m.value,
                phase_lag_deg: m.vector.map(lag_of),
                re: m.vector.map(|x| x.re),
                im: m.vector.map(|x| x.im),
                vector_change: change,
                z_score: bstd.filter(|s| *s > 0.0).map(|s| (m.value - bmean) / s),
                alarm,
                exceeded: ex,
            });
        }
        if bstd == Some(0.0) {
            warnings.push(Warning::new(
                "zero_baseline_scatter",
                format!(
                    "quantity '{}': every baseline value is {bmean}; the statistical limit equals the mean",
                    q.name
                ),
            ));
        }
        let mut first_crossings = Vec::new();
        for (code, lim) in [
            ("statistical", stat),
            ("alert", alert),
            ("danger", danger),
            ("vector_statistical", vstat),
            ("vector_alert", vector_alert),
            ("vector_danger", vector_danger),
            ("outside_acceptance", None),
        ] {
            if let Some(p) = points
                .iter()
                .find(|p| !is_base(p.record) && p.exceeded.contains(&code))
            {
                let r = &records[p.record];
                first_crossings.push(Crossing {
                    limit: code,
                    limit_value: lim,
                    record: p.record,
                    label: r.label.clone(),
                    time_utc: iso_utc(r.time_s),
                    days_from_first: (r.time_s - t0) / 86400.0,
                    value: if code.starts_with("vector") {
                        p.vector_change.unwrap_or(p.value)
                    } else {
                        p.value
                    },
                });
            }
        }
        let conv = match q.kind {
            QuantityKind::Nx => Some(q.convention.label()),
            k if k.band_rms_kind().is_some() => Some("RMS"),
            QuantityKind::Peak => Some("0-pk"),
            QuantityKind::PeakToPeak => Some("pk-pk"),
            _ => None,
        };
        qts.push(QuantityTrend {
            name: q.name.clone(),
            kind: q.kind,
            units: unit_text,
            amplitude_convention: conv,
            band_hz: q.band_or_default().map(|(a, b)| [a, b]),
            order: (q.kind == QuantityKind::Nx).then_some(q.order),
            phase_referenced: (q.kind == QuantityKind::Nx).then_some(has_vectors),
            baseline: BaselineStats {
                n: nb,
                mean: bmean,
                std: bstd,
                min: bv.iter().cloned().fold(f64::INFINITY, f64::min),
                max: bv.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
                mean_vector: xbar.map(|x| [x.re, x.im]),
                mean_vector_amplitude: xbar.map(|x| x.norm()),
                mean_vector_phase_lag_deg: xbar.map(lag_of),
                vector_std: vstd,
                phase_lag_mean_deg: plag_mean,
                phase_lag_std_deg: plag_std,
                speed_rpm: bspeed,
            },
            limits: Limits {
                k: q.k,
                statistical: stat,
                alert,
                danger,
                vector_statistical: vstat,
                vector_alert,
                vector_danger,
                acceptance: acc,
            },
            points,
            first_crossings,
        });
    }
    let speed_q = quantities.iter().position(|q| q.kind == QuantityKind::Nx);
    let trecs = records
        .iter()
        .enumerate()
        .map(|(i, r)| TrendRecord {
            index: i,
            label: r.label.clone(),
            file: r.file.clone(),
            channel: r.channel.clone(),
            time_utc: iso_utc(r.time_s),
            time_unix_s: r.time_s,
            days_from_first: (r.time_s - t0) / 86400.0,
            time_source: r.time_source,
            speed_rpm: speed_q.and_then(|q| r.values[q].speed_rpm),
            baseline: is_base(i),
        })
        .collect();
    Ok(Trend {
        title,
        baseline: BaselineInfo {
            name: baseline_name.to_string(),
            rule: describe(baseline),
            records: base,
        },
        records: trecs,
        quantities: qts,
        warnings,
    })
}

// ------------------------------------------------------------------------------------------
// time stamps

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's `days_from_civil`).
pub fn days_from_civil(y: i64, m: u32, d: u32) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = if y >= 0 { y } else { y - 399 } / 400;
    let yoe = y - era * 400;
    let mp = (m as i64 + 9) % 12;
    let doy = (153 * mp + 2) / 5 + d as i64 - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146097 + doe - 719468
}

fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719468;
    let era = if z >= 0 { z } else { z - 146096 } / 146097;
    let doe = z - era * 146097;
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let y = yoe + era * 400;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (if m <= 2 { y + 1 } else { y }, m, d)
}

/// ISO 8601 UTC text of a Unix time: `2024-03-01T08:00:00Z` (milliseconds when not whole).
pub fn iso_utc(t: f64) -> String {
    let whole = t.floor();
    let frac = t - whole;
    let secs = whole as i64;
    let days = secs.div_euclid(86400);
    let sod = secs.rem_euclid(86400);
    let (y, m, d) = civil_from_days(days);
    let (hh, mm, ss) = (sod / 3600, (sod % 3600) / 60, sod % 60);
    if frac.abs() < 5e-4 {
        format!("{y:04}-{m:02}-{d:02}T{hh:02}:{mm:02}:{ss:02}Z")
    } else {
        format!(
            "{y:04}-{m:02}-{d:02}T{hh:02}:{mm:02}:{:06.3}Z",
            ss as f64 + frac
        )
    }
}

/// Unix time of a TOML date-time: an offset date-time, a local date-time or a local date
/// (both taken as UTC). A bare time of day is refused.
pub fn datetime_to_unix(field: &str, dt: &toml::value::Datetime) -> Result<f64> {
    let Some(date) = dt.date else {
        return Err(SignalError::invalid(
            field,
            format!("'{dt}' has no date; give e.g. 2024-03-01T08:00:00Z"),
        ));
    };
    if !(1..=12).contains(&date.month) || !(1..=31).contains(&date.day) {
        return Err(SignalError::invalid(field, format!("'{dt}' is not a date")));
    }
    let days = days_from_civil(date.year as i64, date.month as u32, date.day as u32);
    let mut t = days as f64 * 86400.0;
    if let Some(tm) = dt.time {
        t += tm.hour as f64 * 3600.0
            + tm.minute as f64 * 60.0
            + tm.second.unwrap_or(0) as f64
            + tm.nanosecond.unwrap_or(0) as f64 * 1e-9;
    }
    if let Some(toml::value::Offset::Custom { minutes }) = dt.offset {
        t -= minutes as f64 * 60.0;
    }
    Ok(t)
}

/// Parse a time stamp text (`2024-03-01T08:00:00Z`, `2024-03-01 08:00:00+01:00`,
/// `2024-03-01`) to Unix time.
pub fn parse_time(field: &str, text: &str) -> Result<f64> {
    let dt: toml::value::Datetime = text.trim().parse().map_err(|_| {
        SignalError::invalid(
            field,
            format!("'{text}' is not an ISO 8601 date-time such as 2024-03-01T08:00:00Z"),
        )
    })?;
    datetime_to_unix(field, &dt)
}

// ------------------------------------------------------------------------------------------
// manifest

/// Per-record reading options; `[defaults]` of a manifest and every `[[records]]` entry.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RecordOptions {
    /// channel name or index (as `FILE:CHANNEL` of the CLI)
    pub channel: Option<String>,
    /// sample rate with unit, e.g. "5120 Hz"
    pub fs: Option<String>,
    /// CSV time column
    pub time_column: Option<String>,
    /// unit of the samples where the file gives none
    pub units: Option<String>,
    /// accelerometer, velocity, proximity
    pub sensor: Option<String>,
    /// e.g. "100 mV/g"
    pub sensitivity: Option<String>,
    /// e.g. "45 deg"
    pub orientation: Option<String>,
    /// keyphasor channel of the same file, or FILE:CHANNEL
    pub keyphasor: Option<String>,
    /// keyphasor trigger level (channel unit)
    pub threshold: Option<f64>,
    /// keyphasor hysteresis (channel unit)
    pub hysteresis: Option<f64>,
    /// rising or falling
    pub edge: Option<String>,
    /// pulses per revolution
    pub pulses_per_rev: Option<usize>,
    /// constant speed with unit, when there is no keyphasor (nX amplitude only)
    pub speed: Option<String>,
}

impl RecordOptions {
    fn or(&self, d: &RecordOptions) -> RecordOptions {
        RecordOptions {
            channel: self.channel.clone().or_else(|| d.channel.clone()),
            fs: self.fs.clone().or_else(|| d.fs.clone()),
            time_column: self.time_column.clone().or_else(|| d.time_column.clone()),
            units: self.units.clone().or_else(|| d.units.clone()),
            sensor: self.sensor.clone().or_else(|| d.sensor.clone()),
            sensitivity: self.sensitivity.clone().or_else(|| d.sensitivity.clone()),
            orientation: self.orientation.clone().or_else(|| d.orientation.clone()),
            keyphasor: self.keyphasor.clone().or_else(|| d.keyphasor.clone()),
            threshold: self.threshold.or(d.threshold),
            hysteresis: self.hysteresis.or(d.hysteresis),
            edge: self.edge.clone().or_else(|| d.edge.clone()),
            pulses_per_rev: self.pulses_per_rev.or(d.pulses_per_rev),
            speed: self.speed.clone().or_else(|| d.speed.clone()),
        }
    }
}

/// A `[[records]]` entry: the file, its label and time, and the reading options of
/// [`RecordOptions`] (which override `[defaults]`) as keys of the same table.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordEntry {
    /// recording, relative to the manifest's folder (`FILE` or `FILE:CHANNEL`)
    pub file: String,
    /// label (default: the file name)
    pub label: Option<String>,
    /// time stamp: a TOML date-time or an ISO 8601 string; default the file's modification
    /// time
    pub time: Option<toml::Value>,
    /// the entry's reading options (unknown keys are refused)
    pub options: RecordOptions,
}

impl<'de> Deserialize<'de> for RecordEntry {
    /// `file`, `label` and `time` are the entry's own keys; every other key must be one of
    /// [`RecordOptions`] (serde's `flatten` cannot be combined with `deny_unknown_fields`).
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use serde::de::Error;
        let mut t = toml::Table::deserialize(d)?;
        let text =
            |t: &mut toml::Table, k: &str| -> std::result::Result<Option<String>, D::Error> {
                match t.remove(k) {
                    None => Ok(None),
                    Some(toml::Value::String(s)) => Ok(Some(s)),
                    Some(v) => Err(D::Error::custom(format!("{k} = {v}: expected a string"))),
                }
            };
        let file = text(&mut t, "file")?.ok_or_else(|| D::Error::missing_field("file"))?;
        let label = text(&mut t, "label")?;
        let time = t.remove("time");
        let options = RecordOptions::deserialize(toml::Value::Table(t)).map_err(|e| {
            D::Error::custom(format!(
                "{} (a record takes file, label, time and the reading options)",
                e.message()
            ))
        })?;
        Ok(RecordEntry {
            file,
            label,
            time,
            options,
        })
    }
}

impl RecordEntry {
    /// The entry's reading options.
    pub fn options(&self) -> RecordOptions {
        self.options.clone()
    }
}

/// A `[[quantities]]` entry.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct QuantityEntry {
    /// name (default from the kind)
    pub name: Option<String>,
    /// acceleration_rms, velocity_rms, displacement_rms, peak, peak_to_peak, crest_factor,
    /// kurtosis, nx
    pub kind: String,
    /// "10Hz..1kHz"
    pub band: Option<String>,
    /// output unit
    pub unit: Option<String>,
    /// nX order (default 1)
    pub order: Option<f64>,
    /// nX amplitude convention (default 0-pk)
    pub amplitude: Option<String>,
    /// spectrum frame length
    pub nfft: Option<usize>,
    /// k of mean + k·σ (default: the manifest's `k`, else 3)
    pub k: Option<f64>,
    /// fixed alert limit: a number in the quantity's unit, or a text with a unit
    pub alert: Option<toml::Value>,
    /// fixed danger limit
    pub danger: Option<toml::Value>,
    /// fixed alert limit of the nX vector change
    pub vector_alert: Option<toml::Value>,
    /// fixed danger limit of the nX vector change
    pub vector_danger: Option<toml::Value>,
}

/// A `[baseline]` or `[baselines.NAME]` table: exactly one of `first`, `records`, or
/// `from`/`until`.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BaselineEntry {
    /// the first N records in time order
    pub first: Option<usize>,
    /// record labels
    pub records: Option<Vec<String>>,
    /// records at or after this time
    pub from: Option<toml::Value>,
    /// records at or before this time
    pub until: Option<toml::Value>,
}

/// A trend manifest (TOML). See `docs/signals.md`, section "Trending", and
/// `examples/signal/trend/trend.toml`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    /// title
    pub title: Option<String>,
    /// default k of every quantity
    pub k: Option<f64>,
    /// reading options of every record
    #[serde(default)]
    pub defaults: RecordOptions,
    /// the default baseline
    pub baseline: Option<BaselineEntry>,
    /// named baselines, chosen with `--baseline NAME`
    #[serde(default)]
    pub baselines: BTreeMap<String, BaselineEntry>,
    /// what to trend
    #[serde(default)]
    pub quantities: Vec<QuantityEntry>,
    /// the recordings
    #[serde(default)]
    pub records: Vec<RecordEntry>,
}

fn time_value(field: &str, v: &toml::Value) -> Result<f64> {
    match v {
        toml::Value::Datetime(d) => datetime_to_unix(field, d),
        toml::Value::String(s) => parse_time(field, s),
        other => Err(SignalError::invalid(
            field,
            format!("{other} is not a date-time; write e.g. time = 2024-03-01T08:00:00Z"),
        )),
    }
}

fn level_value(field: &str, v: &Option<toml::Value>) -> Result<Option<Level>> {
    match v {
        None => Ok(None),
        Some(toml::Value::Float(f)) => Ok(Some(Level {
            value: *f,
            unit: None,
        })),
        Some(toml::Value::Integer(i)) => Ok(Some(Level {
            value: *i as f64,
            unit: None,
        })),
        Some(toml::Value::String(s)) => Level::parse(field, s).map(Some),
        Some(other) => Err(SignalError::invalid(
            field,
            format!("{other} is not a level; write a number or a text such as \"4.5 mm/s\""),
        )),
    }
}

fn hz_value(field: &str, s: &str) -> Result<f64> {
    let w = rotorlab_core::units::parse(s, rotorlab_core::units::Quantity::Frequency)
        .map_err(|e| SignalError::invalid(field, e.to_string()))?;
    Ok(tidy(w / (2.0 * PI)))
}

/// Round to 12 significant digits: "1kHz" parses through rad/s to 999.9999999999999 Hz.
fn tidy(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let s = 10f64.powi(11 - v.abs().log10().floor() as i32);
    (v * s).round() / s
}

impl Manifest {
    /// Parse a manifest text; `path` names it in errors.
    pub fn parse(path: &Path, text: &str) -> Result<Manifest> {
        toml::from_str(text).map_err(|e| {
            SignalError::format(
                path,
                format!(
                    "not a valid trend manifest: {e}{}",
                    rotorlab_core::input_kind::hint(
                        text,
                        rotorlab_core::input_kind::InputKind::Trend
                    )
                ),
            )
        })
    }

    /// Read and parse a manifest file.
    pub fn read(path: &Path) -> Result<Manifest> {
        let text = std::fs::read_to_string(path).map_err(|e| SignalError::io(path, e))?;
        Manifest::parse(path, &text)
    }

    /// The quantities, parsed.
    pub fn quantity_specs(&self) -> Result<Vec<QuantitySpec>> {
        if self.quantities.is_empty() {
            return Err(SignalError::invalid(
                "quantities",
                "the manifest has no [[quantities]]; e.g. kind = \"velocity_rms\", band = \"10Hz..1kHz\"",
            ));
        }
        let mut out = Vec::new();
        for (i, e) in self.quantities.iter().enumerate() {
            let f = |n: &str| format!("quantities[{i}].{n}");
            let kind = QuantityKind::parse(&e.kind).map_err(|err| match err {
                SignalError::Invalid { message, .. } => SignalError::invalid(f("kind"), message),
                e => e,
            })?;
            let mut q = QuantitySpec::new(kind);
            q.band_hz = match &e.band {
                None => None,
                Some(b) => match filter::parse_band(&format!("bandpass:{b}")) {
                    Ok(Band::Bandpass(lo, hi)) if lo < hi => Some((tidy(lo), tidy(hi))),
                    _ => {
                        // "0Hz..1kHz" is refused by the band-pass parser: accept a zero start
                        let (a, z) = b.split_once("..").ok_or_else(|| {
                            SignalError::invalid(
                                f("band"),
                                format!("'{b}' is not a band LOW..HIGH, e.g. 10Hz..1kHz"),
                            )
                        })?;
                        let hi = hz_value(&f("band"), z)?;
                        let lo = if a.trim().parse::<f64>() == Ok(0.0) {
                            0.0
                        } else {
                            hz_value(&f("band"), a)?
                        };
                        if !(lo >= 0.0 && lo < hi) {
                            return Err(SignalError::invalid(
                                f("band"),
                                format!("'{b}': the low edge must be below the high edge"),
                            ));
                        }
                        Some((lo, hi))
                    }
                },
            };
            if kind == QuantityKind::Nx && q.band_hz.is_some() {
                return Err(SignalError::invalid(
                    f("band"),
                    "an nx quantity takes no band: the order and the speed reference select the line",
                ));
            }
            if let Some(u) = &e.unit {
                if kind.dimensionless() {
                    return Err(SignalError::invalid(
                        f("unit"),
                        format!("{} is dimensionless: no unit", kind.label()),
                    ));
                }
                q.unit = Some(
                    EngUnit::parse(u)
                        .map_err(|err| SignalError::invalid(f("unit"), err.to_string()))?,
                );
            }
            if let Some(o) = e.order {
                if kind != QuantityKind::Nx {
                    return Err(SignalError::invalid(
                        f("order"),
                        "only nx quantities have an order",
                    ));
                }
                q.order = o;
            }
            if let Some(a) = &e.amplitude {
                if kind != QuantityKind::Nx {
                    return Err(SignalError::invalid(
                        f("amplitude"),
                        "only nx quantities take an amplitude convention (band RMS is RMS, peak is 0-pk)",
                    ));
                }
                q.convention = Amplitude::parse(a)
                    .map_err(|err| SignalError::invalid(f("amplitude"), err.to_string()))?;
            }
            q.nfft = e.nfft;
            q.k = e.k.or(self.k).unwrap_or(DEFAULT_K);
            q.alert = level_value(&f("alert"), &e.alert)?;
            q.danger = level_value(&f("danger"), &e.danger)?;
            q.vector_alert = level_value(&f("vector_alert"), &e.vector_alert)?;
            q.vector_danger = level_value(&f("vector_danger"), &e.vector_danger)?;
            if kind != QuantityKind::Nx && (q.vector_alert.is_some() || q.vector_danger.is_some()) {
                return Err(SignalError::invalid(
                    f("vector_alert"),
                    "only nx quantities have vector limits",
                ));
            }
            q.name = match &e.name {
                Some(n) => n.clone(),
                None => match (kind, q.band_hz) {
                    (QuantityKind::Nx, _) => format!("{}X", q.order),
                    (_, Some((lo, hi))) => format!("{} {lo}..{hi} Hz", kind.label()),
                    (k, None) => match q.band_or_default() {
                        Some((lo, hi)) => format!("{} {lo}..{hi} Hz", k.label()),
                        None => k.label().to_string(),
                    },
                },
            };
            out.push(q);
        }
        let mut names: Vec<&str> = out.iter().map(|q| q.name.as_str()).collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(SignalError::invalid(
                "quantities",
                format!(
                    "two quantities are named '{}'; give them distinct names",
                    w[0]
                ),
            ));
        }
        Ok(out)
    }

    /// The baseline: `name` of `[baselines.NAME]`, else `[baseline]`, else the first
    /// [`DEFAULT_BASELINE_RECORDS`] records. Returns the spec and its reported name.
    pub fn baseline_spec(&self, name: Option<&str>) -> Result<(BaselineSpec, String)> {
        let (entry, label) = match name {
            Some(n) => match self.baselines.get(n) {
                Some(e) => (Some(e), n.to_string()),
                None => {
                    return Err(SignalError::invalid(
                        "baseline",
                        format!(
                            "no baseline named '{n}'; the manifest defines: {}",
                            if self.baselines.is_empty() {
                                "none ([baselines.NAME] tables)".to_string()
                            } else {
                                self.baselines
                                    .keys()
                                    .cloned()
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            }
                        ),
                    ));
                }
            },
            None => (self.baseline.as_ref(), "default".to_string()),
        };
        let Some(e) = entry else {
            return Ok((BaselineSpec::First(DEFAULT_BASELINE_RECORDS), label));
        };
        let field = if label == "default" {
            "baseline".to_string()
        } else {
            format!("baselines.{label}")
        };
        let given = e.first.is_some() as u8
            + e.records.is_some() as u8
            + (e.from.is_some() || e.until.is_some()) as u8;
        if given != 1 {
            return Err(SignalError::invalid(
                field,
                "give exactly one of first = N, records = [labels], or from/until times",
            ));
        }
        let spec = if let Some(n) = e.first {
            BaselineSpec::First(n)
        } else if let Some(r) = &e.records {
            BaselineSpec::Labels(r.clone())
        } else {
            BaselineSpec::Range {
                from_s: e
                    .from
                    .as_ref()
                    .map(|v| time_value(&format!("{field}.from"), v))
                    .transpose()?,
                until_s: e
                    .until
                    .as_ref()
                    .map(|v| time_value(&format!("{field}.until"), v))
                    .transpose()?,
            }
        };
        Ok((spec, label))
    }
}

fn file_mtime(path: &Path) -> Result<f64> {
    let m = std::fs::metadata(path)
        .and_then(|m| m.modified())
        .map_err(|e| SignalError::io(path, e))?;
    let d = m
        .duration_since(std::time::UNIX_EPOCH)
        .map_err(|_| SignalError::format(path, "the file's modification time is before 1970"))?;
    Ok(d.as_secs_f64())
}

fn split_file_channel(base: &Path, s: &str) -> (PathBuf, Option<String>) {
    let p = base.join(s);
    if p.exists() {
        return (p, None);
    }
    if let Some((f, c)) = s.rsplit_once(':')
        && !f.is_empty()
    {
        return (base.join(f), Some(c.to_string()));
    }
    (p, None)
}

/// Read one record of a manifest and measure every quantity.
fn read_record(
    base: &Path,
    i: usize,
    e: &RecordEntry,
    defaults: &RecordOptions,
    quantities: &[QuantitySpec],
    warnings: &mut Vec<Warning>,
) -> Result<RecordValues> {
    let o = e.options().or(defaults);
    let f = |n: &str| format!("records[{i}].{n}");
    let (path, inline_ch) = split_file_channel(base, &e.file);
    let channel = inline_ch.or_else(|| o.channel.clone());
    let ro = ReadOptions {
        fs_hz: o.fs.as_deref().map(|s| hz_value(&f("fs"), s)).transpose()?,
        time_column: o.time_column.clone(),
    };
    let meta = MetaOverride::parse(
        o.units.as_deref(),
        o.sensor.as_deref(),
        o.sensitivity.as_deref(),
        o.orientation.as_deref(),
    )
    .map_err(|err| match err {
        SignalError::Invalid { field, message } => SignalError::invalid(f(&field), message),
        e => e,
    })?;
    let mut sig = io::read(&path, channel.as_deref(), &ro)?;
    meta.apply(&mut sig).map_err(|err| match err {
        SignalError::Invalid { field, message } => SignalError::invalid(f(&field), message),
        e => e,
    })?;
    let label = e.label.clone().unwrap_or_else(|| e.file.clone());
    for w in sig.warnings.drain(..) {
        warnings.push(Warning::new(
            w.code,
            format!("record '{label}': {}", w.message),
        ));
    }
    let (time_s, time_source) = match &e.time {
        Some(v) => (time_value(&f("time"), v)?, "manifest"),
        None => (file_mtime(&path)?, "file_modified"),
    };
    let kp_sig = match &o.keyphasor {
        None => None,
        Some(k) => {
            let (kp_path, kp_ch) = match split_file_channel(base, k) {
                (p, c) if p.exists() && p.is_file() => (p, c),
                _ => (path.clone(), Some(k.clone())),
            };
            Some(io::read(&kp_path, kp_ch.as_deref(), &ro)?)
        }
    };
    let speed = match (&kp_sig, &o.speed) {
        (Some(_), Some(_)) => {
            return Err(SignalError::invalid(
                f("speed"),
                "give either a keyphasor or a speed, not both",
            ));
        }
        (Some(kp), None) => {
            let edge = match o.edge.as_deref().map(|s| s.to_ascii_lowercase()) {
                None => Edge::Rising,
                Some(s) if s == "rising" => Edge::Rising,
                Some(s) if s == "falling" => Edge::Falling,
                Some(s) => {
                    return Err(SignalError::invalid(
                        f("edge"),
                        format!("'{s}' is not rising or falling"),
                    ));
                }
            };
            SpeedSource::Keyphasor(
                kp,
                KeyphasorOptions {
                    threshold: o.threshold,
                    hysteresis: o.hysteresis,
                    edge,
                    pulses_per_rev: o.pulses_per_rev.unwrap_or(1).max(1),
                },
            )
        }
        (None, Some(s)) => {
            let w = rotorlab_core::units::parse(s, rotorlab_core::units::Quantity::AngularSpeed)
                .map_err(|e| SignalError::invalid(f("speed"), e.to_string()))?;
            SpeedSource::Speed(rotorlab_core::units::rad_s_to_rpm(w))
        }
        (None, None) => SpeedSource::None,
    };
    let mut values = Vec::new();
    for q in quantities {
        let mut m = measure(q, &sig, &speed).map_err(|err| match err {
            SignalError::Invalid { field, message } => {
                SignalError::invalid(format!("record '{label}' {field}"), message)
            }
            e => e,
        })?;
        for w in m.warnings.drain(..) {
            warnings.push(Warning::new(
                w.code,
                format!("record '{label}', {}: {}", q.name, w.message),
            ));
        }
        values.push(m);
    }
    Ok(RecordValues {
        label,
        file: e.file.clone(),
        channel: sig.meta.name.clone(),
        time_s,
        time_source,
        values,
    })
}

/// Read a manifest's recordings one at a time (relative paths from `base`, the manifest's
/// folder), measure them and build the trend with the baseline `baseline` (a name of
/// `[baselines.NAME]`, or None for `[baseline]` / the first 5 records).
pub fn run_manifest(m: &Manifest, base: &Path, baseline: Option<&str>) -> Result<Trend> {
    let quantities = m.quantity_specs()?;
    let (spec, name) = m.baseline_spec(baseline)?;
    if m.records.is_empty() {
        return Err(SignalError::invalid(
            "records",
            "the manifest has no [[records]]",
        ));
    }
    let mut warnings = Vec::new();
    let mut labels: Vec<String> = Vec::new();
    let mut records = Vec::new();
    for (i, e) in m.records.iter().enumerate() {
        let r = read_record(base, i, e, &m.defaults, &quantities, &mut warnings)?;
        if labels.contains(&r.label) {
            return Err(SignalError::invalid(
                format!("records[{i}].label"),
                format!("label '{}' is used twice; labels must be unique", r.label),
            ));
        }
        labels.push(r.label.clone());
        records.push(r);
    }
    let from_file: Vec<&str> = records
        .iter()
        .filter(|r| r.time_source == "file_modified")
        .map(|r| r.label.as_str())
        .collect();
    if !from_file.is_empty() {
        warnings.push(Warning::new(
            "time_from_file",
            format!(
                "no time in the manifest for {}: the file modification time is used (copies and checkouts change it)",
                from_file.join(", ")
            ),
        ));
    }
    let mut t = analyse(m.title.clone(), &quantities, records, &spec, &name)?;
    warnings.append(&mut t.warnings);
    t.warnings = warnings;
    Ok(t)
}
