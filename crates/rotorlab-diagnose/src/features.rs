//! Features of a measurement set: what the fault rules look at.
//!
//! Per record ([`RecordFeatures`]): broadband levels, the nX lines (1/3X … 10X) with amplitude
//! and prominence above the local noise floor, subsynchronous components (fraction of running
//! speed), the harmonic series, 1X/2X vectors (amplitude, phase lag, scatter over the record),
//! lines at the machine's component frequencies (gear mesh with sidebands, blade pass, belt,
//! motor electrical), and for accelerometers the envelope-spectrum lines at the bearing defect
//! frequencies ([`EnvelopeFeatures`], `rotorlab_signal::envelope`).
//!
//! Across points and records ([`crate::rules::Relations`], built by [`crate::diagnose`]): horizontal/vertical amplitude ratio and phase,
//! axial/radial ratio, phase across couplings, orbit shape from proximity-probe pairs
//! (`rotorlab_signal::orbit`), changes against a baseline record, and whether subsynchronous
//! components track the speed or stay at a fixed frequency over a speed set.
//!
//! Analysis spectra (docs/diagnosis.md#features): casing transducers are analysed as **velocity,
//! mm/s RMS**; proximity probes as **displacement, µm pk-pk**. A channel whose unit is unknown is
//! taken as acceleration in unknown units: ratios are still valid, levels are not reported.

use crate::error::{DiagnoseError, Result};
use crate::frequencies::BearingMultiples;
use crate::severity::Levels;
use num_complex::Complex64;
use rotorlab_core::Warning;
use rotorlab_signal::envelope::{
    BandSelection, EnvelopeOptions, KurtogramBand, envelope_spectrum, fast_kurtogram,
    impulsive_bands,
};
use rotorlab_signal::order::{AngleModel, OrderTrackOptions, order_track};
use rotorlab_signal::spectrum::{Spectrum, SpectrumOptions, amplitude_spectrum};
use rotorlab_signal::units::{Amplitude, Kind, overall};
use rotorlab_signal::{Signal, Window};
use serde::Serialize;
use std::f64::consts::PI;

/// A line is taken as present when it stands this many times above the local noise floor
/// (≈ 12 dB).
pub const PRESENT: f64 = 4.0;

/// The 1X line is looked for within ±3 % of the given speed (`measured_1x_hz`); none there
/// gives the warning `speed_not_confirmed`.
pub const SPEED_SEARCH: f64 = 0.03;

/// A measured 1X more than 1 % from the given speed gives the warning `speed_mismatch`, and the
/// diagnosis analyses the record again at the measured 1X (`speed_source` = `measured_1x`).
pub const SPEED_MISMATCH: f64 = 0.01;

/// The orders examined: 1/3X, 1/2X, 1X, 1.5X, 2X, 2.5X, 3X, 3.5X, 4X … 10X.
pub const ORDERS: [f64; 15] = [
    1.0 / 3.0,
    0.5,
    1.0,
    1.5,
    2.0,
    2.5,
    3.0,
    3.5,
    4.0,
    5.0,
    6.0,
    7.0,
    8.0,
    9.0,
    10.0,
];

/// A spectral line looked for at an expected frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Line {
    /// e.g. `1X`, `GMF stage 1`, `BPFO DE`
    pub label: String,
    /// where it was looked for, Hz
    pub expected_hz: f64,
    /// the largest line within the tolerance, Hz (interpolated)
    pub frequency_hz: f64,
    /// its amplitude, in the spectrum's units and convention
    pub amplitude: f64,
    /// the local noise floor (median of the lines around it)
    pub floor: f64,
    /// amplitude / floor (0 when there is no local maximum near the expected frequency)
    pub prominence: f64,
    /// whether a local maximum of the spectrum was found near the expected frequency (`false`:
    /// no line there; `amplitude` is then the level of the spectrum at the expected frequency)
    pub peak: bool,
}

impl Line {
    /// Whether the line stands [`PRESENT`] times above the floor.
    pub fn present(&self) -> bool {
        self.peak && self.prominence >= PRESENT
    }
}

/// The local noise floor of a spectrum at `f_hz`: the median of the lines within
/// ±max(30 lines, 15 % of f) (the median ignores the few peaks in the window), and at least
/// [`FLOOR_RELATIVE`] times the largest line of the spectrum (a noise-free synthetic signal has a
/// floor of rounding error, which would make every line look prominent).
pub fn noise_floor(s: &Spectrum, f_hz: f64) -> f64 {
    let top = s.amplitude.iter().skip(1).cloned().fold(0.0, f64::max);
    local_median(s, f_hz).max(FLOOR_RELATIVE * top)
}

/// Lowest noise floor relative to the largest line of a spectrum: 1e-4 (−80 dB, about the
/// dynamic range of a field acquisition); lines below it are not told from noise.
pub const FLOOR_RELATIVE: f64 = 1e-4;

fn local_median(s: &Spectrum, f_hz: f64) -> f64 {
    let df = s.resolution_hz;
    let w = (30.0 * df).max(0.15 * f_hz);
    let lo = (((f_hz - w) / df).floor().max(1.0)) as usize;
    let hi = (((f_hz + w) / df).ceil() as usize).min(s.amplitude.len() - 1);
    if hi <= lo {
        return 0.0;
    }
    let mut v: Vec<f64> = s.amplitude[lo..=hi].to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The line at `f_hz`: the largest local maximum of the spectrum whose interpolated frequency
/// lies within max(`tol_rel`·f, ¾ line) of `f_hz`, with its prominence. When there is none,
/// there is no line there: the result is the bin at `f_hz` with `peak = false` and prominence
/// 0 (its amplitude, the level of the spectrum there, is an upper bound of a line at `f_hz`; it
/// is often the skirt of a line nearby and is never taken as a line). `None` outside the
/// spectrum.
pub fn line_at(s: &Spectrum, label: &str, f_hz: f64, tol_rel: f64) -> Option<Line> {
    line_near(s, label, f_hz, f_hz, tol_rel)
}

/// As [`line_at`], looked for around `center_hz` (e.g. a multiple of the measured 1X) and
/// labelled with the expected frequency `expected_hz`.
pub fn line_near(
    s: &Spectrum,
    label: &str,
    expected_hz: f64,
    center_hz: f64,
    tol_rel: f64,
) -> Option<Line> {
    let f_hz = center_hz;
    if !(f_hz > 0.0 && f_hz < 0.98 * s.fs_hz / 2.0 && s.amplitude.len() >= 3) {
        return None;
    }
    let df = s.resolution_hz;
    let reach = (tol_rel * f_hz).max(0.75 * df);
    let a = &s.amplitude;
    let last = a.len() - 1;
    let k0 = ((f_hz / df).round() as usize).min(last);
    let span = (reach / df).ceil() as usize + 1;
    let lo = k0.saturating_sub(span).max(1);
    let hi = (k0 + span).min(last - 1);
    let best = (lo..=hi)
        .filter(|&k| a[k] > a[k - 1] && a[k] >= a[k + 1])
        .map(|k| rotorlab_signal::spectrum::interpolate_peak(s, k))
        .filter(|p| (p.frequency_hz - f_hz).abs() <= reach)
        .max_by(|p, q| p.amplitude.total_cmp(&q.amplitude));
    let floor = noise_floor(s, f_hz);
    Some(match best {
        Some(p) => Line {
            label: label.to_string(),
            expected_hz,
            frequency_hz: p.frequency_hz,
            amplitude: p.amplitude,
            floor,
            prominence: if floor > 0.0 {
                p.amplitude / floor
            } else {
                f64::INFINITY
            },
            peak: true,
        },
        None => Line {
            label: label.to_string(),
            expected_hz,
            frequency_hz: s.frequency_hz[k0],
            amplitude: a[k0] * s.tone_factor(),
            floor,
            prominence: 0.0,
            peak: false,
        },
    })
}

/// A subsynchronous spectral component.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Subsync {
    /// frequency, Hz
    pub frequency_hz: f64,
    /// frequency / running speed
    pub ratio: f64,
    /// amplitude, in the analysis units and convention
    pub amplitude: f64,
    /// amplitude / 1X amplitude
    pub relative_to_1x: f64,
    /// amplitude / local floor
    pub prominence: f64,
}

/// An nX vector from order tracking.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhaseVector {
    /// order
    pub order: f64,
    /// amplitude, in the analysis units and convention (displacement for shaft probes,
    /// velocity for casing transducers)
    pub amplitude: f64,
    /// phase lag of that same quantity, deg [0, 360) (an accelerometer's is its velocity's:
    /// the acceleration's lag + 90°): from the keyphasor mark if `referenced`, else from the
    /// start of the record (comparable between channels of one file)
    pub phase_lag_deg: f64,
    /// scatter of the phase over blocks of the record after removing a linear drift, deg
    /// (a steady vector: a few degrees)
    pub scatter_deg: f64,
    /// phase referenced to a keyphasor
    pub referenced: bool,
}

/// One bearing defect line in the envelope spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DefectLine {
    /// bearing name
    pub bearing: String,
    /// `FTF`, `BPFO`, `BPFI`, `BSF`, `2xBSF`
    pub name: String,
    /// kinematic frequency, Hz
    pub expected_hz: f64,
    /// fundamental line (tolerance 1 % for slip)
    pub fundamental: Line,
    /// prominences of harmonics 2, 3, 4 (0 where outside the spectrum)
    pub harmonics: Vec<f64>,
    /// prominences of the sidebands expected for this defect: ±1X around BPFI (the defect turns
    /// with the shaft), ±FTF around 2×BSF (the ball turns with the cage); empty otherwise
    pub sidebands: Vec<f64>,
    /// rank of the fundamental among the envelope peaks from 0.3X to 12X (1 = strongest)
    pub rank: Option<usize>,
}

impl DefectLine {
    /// Number of harmonics 2–4 present.
    pub fn harmonics_present(&self) -> usize {
        self.harmonics.iter().filter(|p| **p >= PRESENT).count()
    }

    /// Number of sidebands present.
    pub fn sidebands_present(&self) -> usize {
        self.sidebands.iter().filter(|p| **p >= PRESENT).count()
    }
}

/// Envelope analysis of an accelerometer record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvelopeFeatures {
    /// demodulation band, Hz (from the fast kurtogram)
    pub band_hz: (f64, f64),
    /// kurtosis of the chosen band (impulsiveness; 0 for Gaussian noise in the kurtogram's
    /// excess convention)
    pub band_kurtosis: f64,
    /// how the band was chosen: `kurtogram` (the most impulsive wide-enough cell),
    /// `defect_lines` (another impulsive cell, or the whole band, where the defect lines stand
    /// out more), `whole_band` (no impulsive cell)
    pub band_selection: String,
    /// lines at the defect frequencies of each bearing
    pub lines: Vec<DefectLine>,
    /// the strongest envelope line from 0.3X to 12X: (Hz, multiple of the running speed,
    /// prominence)
    pub strongest: Option<(f64, f64, f64)>,
    /// the envelope spectrum (for plots)
    #[serde(skip)]
    pub spectrum: Spectrum,
}

/// A labelled component frequency to look for in a record (computed from the machine).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Component {
    /// e.g. `GMF stage 1`, `GMF stage 1 -1X`, `BPF impeller`, `2xLF`
    pub label: String,
    /// group: `gear`, `blade`, `belt`, `electrical`, `bearing`
    pub group: String,
    /// name of the machine element (gear pair, bladed row …)
    pub element: String,
    /// frequency, Hz
    pub frequency_hz: f64,
}

/// Bearing defect frequencies to look for in a record.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingLines {
    /// bearing name
    pub name: String,
    /// defect multiples
    pub multiples: BearingMultiples,
    /// its shaft speed / the running speed
    pub ratio: f64,
}

/// Features of one record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordFeatures {
    /// record label
    pub label: String,
    /// running speed used, rpm
    pub speed_rpm: f64,
    /// `given`, `file` (the RPM stored with the record), `nominal` (machine.speed), or
    /// `measured_1x` (the 1X line lay more than [`SPEED_MISMATCH`] from the speed from one of
    /// those, which the warning `speed_mismatch` names; the record is analysed at the 1X)
    pub speed_source: String,
    /// the 1X line found near the running speed, Hz (`None`: none stands out)
    pub measured_1x_hz: Option<f64>,
    /// operating condition label
    pub load: Option<String>,
    /// baseline record
    pub baseline: bool,
    /// unit of the analysis spectrum and the amplitudes below (`mm/s`, `um`, or `rel.` for
    /// unknown units)
    pub units: String,
    /// amplitude convention of the analysis spectrum (`rms` or `pk-pk`)
    pub amplitude_convention: String,
    /// line spacing of the analysis spectrum, Hz
    pub resolution_hz: f64,
    /// length of the record, s (`None` for a given spectrum)
    pub duration_s: Option<f64>,
    /// broadband levels
    pub levels: Levels,
    /// nX lines (see [`ORDERS`])
    pub orders: Vec<Line>,
    /// fraction of the broadband mean square at 1X
    pub one_x_energy_fraction: Option<f64>,
    /// number of integer harmonics 2X–10X present (≥ 2 % of 1X)
    pub harmonics_present: usize,
    /// subsynchronous components from 0.08X (casing transducers: from the low end of the
    /// broadband band) to 0.93X, largest first
    pub subsynchronous: Vec<Subsync>,
    /// 1X and 2X vectors (time signals only)
    pub vectors: Vec<PhaseVector>,
    /// lines at the component frequencies (those within 2.5 lines of a stronger nX line, which
    /// the spectrum cannot resolve, are left out)
    pub components: Vec<Line>,
    /// the component lines left out because they lie within 2.5 lines of a stronger nX line
    /// (not resolved at this resolution)
    pub components_not_resolved: Vec<Line>,
    /// envelope analysis (accelerometers, with bearings)
    pub envelope: Option<EnvelopeFeatures>,
    /// notes
    pub warnings: Vec<Warning>,
    /// the analysis spectrum (for plots)
    #[serde(skip)]
    pub spectrum: Spectrum,
}

impl RecordFeatures {
    /// The line of an order (one of [`ORDERS`]).
    pub fn order(&self, n: f64) -> Option<&Line> {
        self.orders
            .iter()
            .find(|l| (l.expected_hz / (self.speed_rpm / 60.0) - n).abs() < 1e-6)
    }

    /// Amplitude of an order if present, else 0.
    pub fn order_amplitude(&self, n: f64) -> f64 {
        self.order(n)
            .filter(|l| l.present())
            .map(|l| l.amplitude)
            .unwrap_or(0.0)
    }

    /// 1X amplitude (present or not).
    pub fn one_x(&self) -> f64 {
        self.order(1.0).map(|l| l.amplitude).unwrap_or(0.0)
    }

    /// A phase vector.
    pub fn vector(&self, order: f64) -> Option<&PhaseVector> {
        self.vectors.iter().find(|v| v.order == order)
    }

    /// A component line by label.
    pub fn component(&self, label: &str) -> Option<&Line> {
        self.components.iter().find(|l| l.label == label)
    }
}

/// What kind of transducer a record comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Transducer {
    /// casing (accelerometer or velocity pickup): velocity analysis
    Casing,
    /// proximity probe: displacement analysis
    Shaft,
}

/// Inputs of the feature extraction of one record.
pub struct RecordSetup<'a> {
    /// label
    pub label: String,
    /// running speed, Hz
    pub speed_hz: f64,
    /// where it came from
    pub speed_source: String,
    /// transducer class
    pub transducer: Transducer,
    /// the physical kind expected from the transducer (used when the unit is unknown)
    pub sensor_kind: Kind,
    /// component frequencies for this point at this speed
    pub components: &'a [Component],
    /// bearing lines for the envelope analysis
    pub bearings: &'a [BearingLines],
    /// keyphasor angle model, if any
    pub keyphasor: Option<&'a AngleModel>,
    /// band of the broadband level, Hz
    pub band_hz: (f64, f64),
    /// operating condition
    pub load: Option<String>,
    /// baseline record
    pub baseline: bool,
}

/// Frame length of the analysis spectra: about 60 lines per order (resolution ≈ speed/60,
/// enough to separate 0.42X from 0.5X and 1X sidebands), or finer where a component needs it
/// (`need_resolution_hz`, see [`resolution_needed`]: 2×LF next to 2X, pole-pass sidebands next
/// to 1X), at most half the record (≥ 3 averages with 50 % overlap), a power of two between 256
/// and 2^18 (2^20 for a needed resolution).
pub fn nfft_for(fs_hz: f64, speed_hz: f64, len: usize, need_resolution_hz: Option<f64>) -> usize {
    let want = (60.0 * fs_hz / speed_hz)
        .max(256.0)
        .min((1u64 << 40) as f64) as usize;
    let mut n = want.next_power_of_two().min(1 << 18);
    if let Some(r) = need_resolution_hz.filter(|r| *r > 0.0) {
        let need = (fs_hz / r).min((1u64 << 40) as f64) as usize;
        n = n.max(need.next_power_of_two().min(1 << 20));
    }
    while n > 256 && n > len / 2 {
        n /= 2;
    }
    n.min(len)
}

/// The lines a component needs resolved from a shaft harmonic: components of the `electrical`
/// group (2×LF, 1X ± PPF, RBPF ± 2×LF) at `gap` Hz from the nearest harmonic 1X … 10X need a
/// resolution of gap / [`RESOLVE_LINES`] (the rules call lines closer than 3 resolutions
/// unresolved); the finest over the components, Hz. Gaps below 0.05 Hz (frames over 60 s)
/// are not asked for.
pub fn resolution_needed(components: &[Component], speed_hz: f64) -> Option<f64> {
    components
        .iter()
        .filter(|c| c.group == "electrical")
        .filter_map(|c| {
            let gap = (1..=10)
                .map(|n| (c.frequency_hz - n as f64 * speed_hz).abs())
                .filter(|g| *g > 1e-9)
                .fold(f64::INFINITY, f64::min);
            (gap.is_finite() && gap >= 0.05).then_some(gap / RESOLVE_LINES)
        })
        .reduce(f64::min)
}

/// Lines two components must be apart to be told apart (Hann main lobe ±2 lines, plus one).
pub const RESOLVE_LINES: f64 = 3.0;

/// The shortest record whose analysis frame (a power of two of samples, at most half the
/// record) gives a line spacing of `resolution_hz` or finer at `fs_hz`, s.
pub fn record_needed_s(fs_hz: f64, resolution_hz: f64) -> f64 {
    let n = ((fs_hz / resolution_hz).ceil().min((1u64 << 40) as f64) as usize).next_power_of_two();
    2.0 * n as f64 / fs_hz
}

fn convert_lines(raw: &Spectrum, f: impl Fn(f64, f64) -> f64, units: &str) -> Spectrum {
    let mut s = raw.clone();
    for (k, (fr, a)) in raw.frequency_hz.iter().zip(&raw.amplitude).enumerate() {
        s.amplitude[k] = if k == 0 { 0.0 } else { f(*fr, *a) };
    }
    s.units = units.to_string();
    s
}

/// Velocity (mm/s), displacement (µm) and acceleration (m/s²) spectra from a raw spectrum of
/// kind `kind` whose unit has SI factor `si`.
fn motion_spectra(raw: &Spectrum, kind: Kind, si: f64) -> (Spectrum, Spectrum) {
    let w = |f: f64| 2.0 * PI * f;
    let vel = match kind {
        Kind::Acceleration | Kind::Other => convert_lines(raw, |f, a| a * si / w(f) * 1e3, "mm/s"),
        Kind::Velocity => convert_lines(raw, |_, a| a * si * 1e3, "mm/s"),
        _ => convert_lines(raw, |f, a| a * si * w(f) * 1e3, "mm/s"),
    };
    let disp = convert_lines(&vel, |f, a| a / w(f) * 1e3, "um");
    (vel, disp)
}

/// The fewest shaft revolutions a record must hold to be diagnosed (a Hann frame of r
/// revolutions has lines r per order apart; 0.5X, 1X and 1.5X need about 2 lines each).
pub const MIN_REVOLUTIONS: f64 = 4.0;

/// How far the running speed may drift over a record before it is reported
/// (`speed_varies`), relative.
pub const SPEED_DRIFT: f64 = 0.02;

/// The running speed at the start and at the end of a record: the largest line within ±25 %
/// of the given speed in the first and in the last quarter. When both stand out (8× their
/// floor), are of a size (within 3×) and differ by more than [`SPEED_DRIFT`], the warning `speed_varies` names them (a
/// run-up or coast-down smears every order line of a fixed-frequency spectrum; QA: a 1500 →
/// 1800 rpm record gave a 1X of a tenth of its size and 115° phase scatter without a word).
fn speed_drift(sig: &Signal, setup: &RecordSetup, o: &SpectrumOptions) -> Result<Option<Warning>> {
    let q = sig.len() / 4;
    let fr = setup.speed_hz;
    // a quarter must resolve the search: 16 revolutions at least
    if (q as f64) / sig.fs_hz * fr < 16.0 {
        return Ok(None);
    }
    let mut at = Vec::new();
    for part in [&sig.samples[..q], &sig.samples[sig.len() - q..]] {
        let oq = SpectrumOptions {
            nfft: o.nfft.min(q),
            ..*o
        };
        let sp = amplitude_spectrum(part, sig.fs_hz, &sig.meta.unit.symbol, &oq)?;
        match line_at(&sp, "1X", fr, 0.25) {
            Some(l) if l.peak && l.prominence >= 8.0 => at.push((l.frequency_hz, l.amplitude)),
            _ => return Ok(None),
        }
    }
    let ((a, amp_a), (b, amp_b)) = (at[0], at[1]);
    // the same component at both ends (a run-up changes the 1X by far less than 3×): two
    // different lines of a record with a weak 1X are not a drift
    if ((b - a) / fr).abs() <= SPEED_DRIFT || !(amp_a / amp_b > 1.0 / 3.0 && amp_a / amp_b < 3.0) {
        return Ok(None);
    }
    Ok(Some(Warning::new(
        "speed_varies",
        format!(
            "{}: the running speed drifts over the record, from about {:.1} rpm in its first quarter to {:.1} rpm in its last: the order lines are smeared and their levels low; analyse a steady part, or order-track with a keyphasor",
            setup.label,
            a * 60.0,
            b * 60.0
        ),
    )))
}

/// Features of a time signal.
pub fn from_signal(sig: &Signal, setup: &RecordSetup) -> Result<RecordFeatures> {
    let mut warnings = sig.warnings.clone();
    let known = !matches!(sig.meta.unit.kind, Kind::Other | Kind::Voltage);
    let kind = if known {
        sig.meta.unit.kind
    } else {
        warnings.push(Warning::new(
            "unit_unknown",
            format!(
                "{}: the channel's unit is unknown ('{}'); it is analysed as {} in unknown units: ratios and frequencies are valid, levels and severity are not assessed (give the unit, e.g. units = \"g\" or --units g)",
                setup.label,
                sig.meta.unit.symbol,
                match setup.sensor_kind {
                    Kind::Displacement => "displacement",
                    Kind::Velocity => "velocity",
                    _ => "acceleration",
                }
            ),
        ));
        setup.sensor_kind
    };
    let si = if known { sig.meta.unit.si_factor } else { 1.0 };
    check_samples(sig, &setup.label, si, known, &mut warnings)?;
    // a Hann frame separates lines about 2 bins apart: 0.5X, 1X and 1.5X need at least
    // MIN_REVOLUTIONS revolutions (QA: 1.25 revolutions read 0.5X, 1X and 1.5X from one bin
    // and used "half-order lines" as evidence)
    let revolutions = sig.len() as f64 / sig.fs_hz * setup.speed_hz;
    if revolutions < MIN_REVOLUTIONS {
        return Err(DiagnoseError::invalid(
            format!("{}: signal", setup.label),
            format!(
                "the record holds {revolutions:.2} shaft revolutions ({:.3} s at {:.1} rpm); at least {MIN_REVOLUTIONS} are needed to separate 0.5X, 1X and 1.5X (a few tens give a usable spectrum)",
                sig.len() as f64 / sig.fs_hz,
                setup.speed_hz * 60.0
            ),
        ));
    }
    let n = nfft_for(
        sig.fs_hz,
        setup.speed_hz,
        sig.len(),
        resolution_needed(setup.components, setup.speed_hz),
    );
    if sig.len() < 4 * n.min(sig.len()) / 2 {
        warnings.push(Warning::new(
            "short_record",
            format!(
                "{}: {} samples give fewer than 3 averaged frames of {n}; the noise floor and the prominences are rough",
                setup.label,
                sig.len()
            ),
        ));
    }
    let shaft = setup.transducer == Transducer::Shaft;
    let o = SpectrumOptions {
        window: Window::Hann,
        nfft: n,
        overlap: 0.5,
        convention: if shaft {
            Amplitude::PeakPeak
        } else {
            Amplitude::Rms
        },
        remove_mean: true,
        ..SpectrumOptions::default()
    };
    let raw = amplitude_spectrum(&sig.samples, sig.fs_hz, &sig.meta.unit.symbol, &o)?;
    let mut levels = Levels::default();
    let analysis = if shaft {
        let f = match kind {
            Kind::Displacement => si * 1e6,
            _ => 1.0,
        };
        let s = convert_lines(&raw, |_, a| a * f, if known { "um" } else { "rel." });
        if known && kind == Kind::Displacement {
            levels.displacement_pk_pk_um = Some(overall(&sig.samples).peak_peak * si * 1e6);
        }
        s
    } else {
        let (vel, disp) = motion_spectra(&raw, kind, si);
        if known {
            let (lo, hi) = band(setup.band_hz, sig.fs_hz, &setup.label, &mut warnings);
            levels.velocity_rms_mm_s = Some(vel.band_rms(lo, hi)?);
            levels.velocity_band_hz = Some((lo, hi));
            levels.displacement_rms_um = Some(disp.band_rms(lo, hi)?);
            levels.max_discrete_mm_s = vel
                .peaks(usize::MAX, 0.0)
                .into_iter()
                .find(|p| p.frequency_hz >= lo && p.frequency_hz <= hi)
                .map(|p| (p.frequency_hz, p.amplitude));
            if kind == Kind::Acceleration {
                levels.acceleration_rms_m_s2 = Some(overall(&sig.samples).rms * si);
            }
        }
        let mut v = vel;
        if !known {
            v.units = "rel.".into();
        }
        v
    };
    let mut f = spectral_features(analysis, setup, levels, warnings)?;
    f.duration_s = Some(sig.len() as f64 / sig.fs_hz);
    if let Some(w) = speed_drift(sig, setup, &o)? {
        f.warnings.push(w);
    }
    // phase vectors
    let revs = sig.duration_s() * setup.speed_hz;
    if revs >= 16.0 {
        match phase_vectors(sig, setup, f.measured_1x_hz, &f.spectrum) {
            Ok(mut v) => {
                // the phase of the quantity the amplitude is in (velocity for casing
                // transducers, as `motion_spectra` converts): integrating adds 90° of lag,
                // differentiating removes it (QA: an accelerometer's 1X read mm/s RMS with the
                // acceleration's phase, 90° off in a balance job)
                let shift = if shaft {
                    0.0
                } else {
                    match kind {
                        Kind::Acceleration | Kind::Other => 90.0,
                        Kind::Velocity => 0.0,
                        _ => -90.0,
                    }
                };
                for p in &mut v {
                    p.phase_lag_deg = (p.phase_lag_deg + shift).rem_euclid(360.0);
                }
                f.vectors = v
            }
            Err(e) => f.warnings.push(Warning::new(
                "no_phase",
                format!("{}: no 1X/2X vectors: {e}", setup.label),
            )),
        }
    }
    // envelope analysis of accelerometers for the bearing defect lines
    if !shaft && kind == Kind::Acceleration && !setup.bearings.is_empty() {
        match envelope_features(sig, setup) {
            Ok(e) => f.envelope = Some(e),
            Err(e) => f.warnings.push(Warning::new(
                "no_envelope",
                format!("{}: no envelope analysis: {e}", setup.label),
            )),
        }
    } else if !shaft && !setup.bearings.is_empty() && kind != Kind::Acceleration {
        f.warnings.push(Warning::new(
            "no_envelope",
            format!(
                "{}: the envelope analysis for rolling-element bearing defects needs an acceleration signal",
                setup.label
            ),
        ));
    }
    Ok(f)
}

/// Fraction of the samples at the record's extreme values above which the record is taken as
/// clipped (`clipped_signal`): 1 % (a vibration signal reaches its extremes a few times; a
/// clipped one sits on them).
pub const CLIPPED_FRACTION: f64 = 0.01;

/// Standard deviation, in SI units (m/s², m/s, m), below which a channel is dead: 1e-12.
pub const DEAD_SI: f64 = 1e-12;

/// Refuse a record whose samples overflow (values beyond 1e150, whose squares overflow) or whose channel
/// is dead (constant, all zero, or a standard deviation below [`DEAD_SI`] in SI units, or below
/// 1e-12 of its mean for unknown units): there is nothing to diagnose. Warn `clipped_signal`
/// when more than [`CLIPPED_FRACTION`] of the samples sit at the record's extreme values.
fn check_samples(
    sig: &Signal,
    label: &str,
    si: f64,
    known: bool,
    warnings: &mut Vec<Warning>,
) -> Result<()> {
    let x = &sig.samples;
    let n = x.len().max(1) as f64;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let scale = lo.abs().max(hi.abs());
    if !(scale <= 1e150) {
        return Err(DiagnoseError::invalid(
            "signal",
            format!(
                "{label}: the samples overflow (values up to {scale:.3e} {}; beyond 1e150 their squares, and so the spectra, overflow): check the unit and the scaling of the file",
                sig.meta.unit.symbol
            ),
        ));
    }
    // mean and standard deviation scaled by the largest value (no underflow at 1e-300)
    let s = if scale > 0.0 { scale } else { 1.0 };
    let mean = x.iter().map(|v| v / s).sum::<f64>() / n;
    let ms = x.iter().map(|v| (v / s - mean).powi(2)).sum::<f64>() / n;
    let (mean, ms) = (mean * s, ms.sqrt() * s);
    let sd = ms;
    let dead = if known {
        sd * si < DEAD_SI
    } else {
        sd <= 1e-12 * mean.abs() || sd < 1e-200
    };
    if dead || hi == lo {
        return Err(DiagnoseError::DeadChannel {
            label: label.to_string(),
            message: format!(
                "the channel carries no vibration (standard deviation {sd:.3e} {} about a mean of {mean:.4e} {}): check the transducer, its cable and the channel's scaling",
                sig.meta.unit.symbol, sig.meta.unit.symbol
            ),
        });
    }
    let tol = 1e-9 * (hi - lo);
    let at_lo = x.iter().filter(|v| **v <= lo + tol).count() as f64 / n;
    let at_hi = x.iter().filter(|v| **v >= hi - tol).count() as f64 / n;
    if at_lo.max(at_hi) > CLIPPED_FRACTION {
        warnings.push(Warning::new(
            "clipped_signal",
            format!(
                "{label}: {:.1} % of the samples sit at the record's extreme values ({lo} / {hi} {}): the signal looks clipped (transducer or acquisition range); levels and severity are lower bounds and clipping adds harmonics",
                (at_lo + at_hi) * 100.0,
                sig.meta.unit.symbol
            ),
        ));
    }
    Ok(())
}

fn band(want: (f64, f64), fs: f64, label: &str, warnings: &mut Vec<Warning>) -> (f64, f64) {
    let (lo, mut hi) = want;
    if hi > 0.45 * fs {
        // 6 significant digits: a sample rate from a CSV time column carries round-off
        hi = crate::severity::round_significant(0.45 * fs, 6);
        warnings.push(Warning::new(
            "band_truncated",
            format!(
                "{label}: the sample rate {} Hz cannot cover the {}–{} Hz band; the level is taken up to {hi} Hz",
                crate::severity::round_significant(fs, 6),
                want.0,
                want.1
            ),
        ));
    }
    (lo, hi)
}

/// Features of a given spectrum (amplitudes in `spec.units`, convention and window as given).
pub fn from_spectrum(
    spec: Spectrum,
    phase_1x_deg: Option<f64>,
    setup: &RecordSetup,
) -> Result<RecordFeatures> {
    let mut warnings = Vec::new();
    let u = rotorlab_signal::EngUnit::parse(&spec.units)
        .map_err(|e| DiagnoseError::invalid("spectrum_units", e.to_string()))?;
    let shaft = setup.transducer == Transducer::Shaft;
    let mut levels = Levels::default();
    let conv = spec.amplitude_convention;
    // state lines as RMS (casing) or pk-pk (shaft)
    let to = if shaft {
        Amplitude::PeakPeak
    } else {
        Amplitude::Rms
    };
    let mut s = convert_lines(&spec, |_, a| conv.convert(a, to), &spec.units);
    s.amplitude_convention = to;
    let analysis = if shaft {
        if u.kind != Kind::Displacement {
            return Err(DiagnoseError::invalid(
                "spectrum_units",
                format!(
                    "a proximity-probe spectrum must be in a displacement unit, not '{}'",
                    spec.units
                ),
            ));
        }
        convert_lines(&s, |_, a| a * u.si_factor * 1e6, "um")
    } else {
        let (vel, disp) = motion_spectra(&s, u.kind, u.si_factor);
        let (lo, hi) = band(setup.band_hz, spec.fs_hz, &setup.label, &mut warnings);
        levels.velocity_rms_mm_s = Some(vel.band_rms(lo, hi)?);
        levels.velocity_band_hz = Some((lo, hi));
        levels.displacement_rms_um = Some(disp.band_rms(lo, hi)?);
        levels.max_discrete_mm_s = vel
            .peaks(usize::MAX, 0.0)
            .into_iter()
            .find(|p| p.frequency_hz >= lo && p.frequency_hz <= hi)
            .map(|p| (p.frequency_hz, p.amplitude));
        vel
    };
    let mut f = spectral_features(analysis, setup, levels, warnings)?;
    if let Some(ph) = phase_1x_deg {
        f.vectors.push(PhaseVector {
            order: 1.0,
            amplitude: f.one_x(),
            phase_lag_deg: ph.rem_euclid(360.0),
            scatter_deg: 0.0,
            referenced: true,
        });
    }
    if !setup.bearings.is_empty() && !shaft {
        f.warnings.push(Warning::new(
            "no_envelope",
            format!(
                "{}: a spectrum gives no envelope analysis; bearing defects are looked for in the spectrum lines only",
                setup.label
            ),
        ));
    }
    Ok(f)
}

fn spectral_features(
    s: Spectrum,
    setup: &RecordSetup,
    levels: Levels,
    mut warnings: Vec<Warning>,
) -> Result<RecordFeatures> {
    let fr = setup.speed_hz;
    if !(fr.is_finite() && fr > 0.0) {
        return Err(DiagnoseError::invalid(
            "speed",
            format!("{}: running speed {fr} Hz must be positive", setup.label),
        ));
    }
    if fr >= s.fs_hz / 2.0 {
        return Err(DiagnoseError::invalid(
            "speed",
            format!(
                "{}: running speed {} rpm ({} Hz) puts 1X at or above fs/2 = {} Hz (sample rate {} Hz): the record cannot show it; check the speed and the sample rate",
                setup.label,
                short(fr * 60.0),
                short(fr),
                s.fs_hz / 2.0,
                s.fs_hz
            ),
        ));
    }
    if fr < 3.0 * s.resolution_hz {
        warnings.push(Warning::new(
            "coarse_spectrum",
            format!(
                "{}: the line spacing {:.3} Hz is coarse against the running speed {fr:.3} Hz; subsynchronous components cannot be separated",
                setup.label, s.resolution_hz
            ),
        ));
    }
    // the 1X: the largest local maximum within ±SPEED_SEARCH of the given speed (a nominal
    // speed, a slip, a rounded tachometer reading); the other orders are looked for at
    // multiples of the measured 1X
    let one = line_at(&s, "1X", fr, SPEED_SEARCH);
    let measured_1x_hz = one.as_ref().filter(|l| l.present()).map(|l| l.frequency_hz);
    let f1 = measured_1x_hz.unwrap_or(fr);
    let orders: Vec<Line> = ORDERS
        .iter()
        .filter_map(|n| {
            if *n == 1.0 {
                one.clone()
            } else {
                line_near(&s, &order_label(*n), n * fr, n * f1, 0.01)
            }
        })
        .collect();
    let a1 = one.as_ref().map(|l| l.amplitude).unwrap_or(0.0);
    match measured_1x_hz {
        None => warnings.push(Warning::new(
            "speed_not_confirmed",
            format!(
                "{}: no 1X line stands out within ±{:.0} % of {fr:.3} Hz ({:.1} rpm); check the speed and the sample rate",
                setup.label,
                SPEED_SEARCH * 100.0,
                fr * 60.0
            ),
        )),
        Some(m) if ((m - fr) / fr).abs() > SPEED_MISMATCH => warnings.push(Warning::new(
            "speed_mismatch",
            format!(
                "{}: the 1X line is at {m:.3} Hz ({:.1} rpm), {:+.2} % from the given {fr:.3} Hz ({:.1} rpm); the record is analysed at the measured 1X (nX lines, component and bearing defect frequencies): check the speed (give {:.1} rpm if the 1X line is the shaft's)",
                setup.label,
                m * 60.0,
                (m / fr - 1.0) * 100.0,
                fr * 60.0,
                m * 60.0
            ),
        )),
        _ => {}
    }
    let harmonics_present = orders
        .iter()
        .filter(|l| {
            let n = l.expected_hz / fr;
            (n - n.round()).abs() < 1e-9 && n >= 2.0 && l.present() && l.amplitude >= 0.02 * a1
        })
        .count();
    let (lo, hi) = levels.velocity_band_hz.unwrap_or((
        2.0f64.max(2.0 * s.resolution_hz),
        (0.45 * s.fs_hz).min(1000.0),
    ));
    let total = s.band_rms(lo, hi).unwrap_or(0.0);
    let a1_rms = s.amplitude_convention.convert(a1, Amplitude::Rms);
    let one_x_energy_fraction = (total > 0.0).then(|| (a1_rms / total).powi(2).min(1.0));
    // casing transducers: nothing below the low end of the broadband band (integrated
    // acceleration is dominated by low-frequency noise there)
    let low = match setup.transducer {
        Transducer::Casing => setup.band_hz.0,
        Transducer::Shaft => 0.0,
    };
    let mut subsynchronous: Vec<Subsync> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| {
            p.frequency_hz >= (0.08 * fr).max(3.0 * s.resolution_hz).max(low)
                && p.frequency_hz <= 0.93 * fr
                && p.frequency_hz >= 1.0
        })
        .filter_map(|p| {
            let floor = noise_floor(&s, p.frequency_hz);
            let prom = if floor > 0.0 {
                p.amplitude / floor
            } else {
                f64::INFINITY
            };
            (prom >= PRESENT).then_some(Subsync {
                frequency_hz: p.frequency_hz,
                ratio: p.frequency_hz / fr,
                amplitude: p.amplitude,
                relative_to_1x: if a1 > 0.0 { p.amplitude / a1 } else { 0.0 },
                prominence: prom,
            })
        })
        .collect();
    subsynchronous.truncate(6);
    // a component within 2.5 lines of a stronger nX line cannot be resolved from it
    let (components, unresolved): (Vec<Line>, Vec<Line>) = setup
        .components
        .iter()
        .filter_map(|c| line_at(&s, &c.label, c.frequency_hz, 0.01))
        .partition(|l| {
            !orders.iter().any(|o| {
                o.present()
                    && o.amplitude > l.amplitude
                    && (o.frequency_hz - l.expected_hz).abs() < 2.5 * s.resolution_hz
                    && (o.expected_hz - l.expected_hz).abs() > 1e-9
            })
        });
    let components_not_resolved = unresolved;
    Ok(RecordFeatures {
        label: setup.label.clone(),
        speed_rpm: fr * 60.0,
        speed_source: setup.speed_source.clone(),
        measured_1x_hz,
        load: setup.load.clone(),
        baseline: setup.baseline,
        units: s.units.clone(),
        amplitude_convention: s.amplitude_convention.label().to_string(),
        resolution_hz: s.resolution_hz,
        duration_s: None,
        levels,
        orders,
        one_x_energy_fraction,
        harmonics_present,
        subsynchronous,
        vectors: Vec::new(),
        components,
        components_not_resolved,
        envelope: None,
        warnings,
        spectrum: s,
    })
}

/// A number for a message: 4 decimals below 10^7, else 4 significant digits in e-notation.
fn short(v: f64) -> String {
    if v.abs() < 1e7 {
        format!("{}", (v * 1e4).round() / 1e4)
    } else {
        format!("{v:.3e}")
    }
}

/// `1X`, `0.5X`, `1/3X`.
pub fn order_label(n: f64) -> String {
    if (n - 1.0 / 3.0).abs() < 1e-9 {
        "1/3X".into()
    } else if (n - n.round()).abs() < 1e-9 {
        format!("{}X", n.round())
    } else {
        format!("{n}X")
    }
}

/// 1X and 2X vectors by order tracking (rotorlab_signal::order) against the keyphasor, or,
/// without one, against a constant-speed angle model at the measured 1X frequency (phases then
/// count from the start of the record and compare between channels of one file). The record
/// is split into about 16 blocks; the scatter is the RMS deviation of the block phases from a
/// straight line (a constant small speed error turns into a drift, not scatter).
fn phase_vectors(
    sig: &Signal,
    setup: &RecordSetup,
    measured_1x_hz: Option<f64>,
    analysis: &Spectrum,
) -> Result<Vec<PhaseVector>> {
    let t0 = sig.t0_s;
    let t1 = sig.time(sig.len() - 1);
    let f1 = measured_1x_hz.unwrap_or(setup.speed_hz);
    let constant;
    let model = match setup.keyphasor {
        Some(m) => m,
        None => {
            constant = AngleModel::new(vec![t0, t1], vec![0.0, 2.0 * PI * f1 * (t1 - t0)], false)?;
            &constant
        }
    };
    let spr = ((sig.fs_hz / f1).floor() as usize).clamp(16, 1024);
    let spr = spr - spr % 2;
    let revs = ((t1 - t0) * f1).floor() as usize;
    let per = (revs / 16).max(1);
    let o = OrderTrackOptions {
        orders: vec![1.0, 2.0],
        samples_per_rev: spr,
        revs_per_block: per,
        convention: analysis.amplitude_convention,
    };
    let mut s = sig.clone();
    if (spr as f64) < 0.9 * sig.fs_hz / f1 {
        // keep content above spr/2 orders from folding into the low orders
        let sos = rotorlab_signal::filter::design(
            rotorlab_signal::filter::Family::Butterworth,
            8,
            rotorlab_signal::filter::Band::Lowpass(0.4 * spr as f64 * f1),
            sig.fs_hz,
        )?;
        s.samples = sos.filtfilt(&sig.samples)?;
    }
    let tr = order_track(&s, model, &o)?;
    if tr.points.len() < 4 {
        return Err(DiagnoseError::invalid(
            "record",
            "fewer than 4 blocks of revolutions",
        ));
    }
    // analysis-unit factor: amplitude of the analysis spectrum's 1X over the tracked raw 1X
    let mut out = Vec::new();
    for (k, ord) in [1.0, 2.0].iter().enumerate() {
        let z: Vec<Complex64> = tr
            .points
            .iter()
            .map(|p| Complex64::new(p.vectors[k].re, p.vectors[k].im))
            .collect();
        let t: Vec<f64> = tr.points.iter().map(|p| p.time_s).collect();
        // unwrap the phases and fit a line
        let mut ph: Vec<f64> = z.iter().map(|v| v.arg()).collect();
        for i in 1..ph.len() {
            while ph[i] - ph[i - 1] > PI {
                ph[i] -= 2.0 * PI;
            }
            while ph[i] - ph[i - 1] < -PI {
                ph[i] += 2.0 * PI;
            }
        }
        let n = ph.len() as f64;
        let (mt, mp) = (t.iter().sum::<f64>() / n, ph.iter().sum::<f64>() / n);
        let sxx: f64 = t.iter().map(|x| (x - mt).powi(2)).sum();
        let sxy: f64 = t.iter().zip(&ph).map(|(x, y)| (x - mt) * (y - mp)).sum();
        let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
        let scatter = (ph
            .iter()
            .zip(&t)
            .map(|(p, x)| (p - (mp + slope * (x - mt))).powi(2))
            .sum::<f64>()
            / n)
            .sqrt()
            .to_degrees();
        // vector at the start of the record: rotate each block back along the drift
        let mean: Complex64 = z
            .iter()
            .zip(&t)
            .map(|(v, x)| v * Complex64::from_polar(1.0, -slope * (x - t0)))
            .sum::<Complex64>()
            / n;
        let amp = analysis_amplitude(analysis, *ord * f1);
        out.push(PhaseVector {
            order: *ord,
            amplitude: amp,
            phase_lag_deg: (-mean.arg()).to_degrees().rem_euclid(360.0),
            scatter_deg: scatter,
            referenced: model.referenced,
        });
    }
    Ok(out)
}

fn analysis_amplitude(s: &Spectrum, f: f64) -> f64 {
    line_at(s, "", f, 0.01).map(|l| l.amplitude).unwrap_or(0.0)
}

/// The narrowest demodulation band for the bearings' defect lines, Hz: 3 × the highest
/// fundamental defect frequency (FTF, BPFO, BPFI, BSF, 2×BSF), and at least 2 × (BPFI + 2 × the
/// bearing's shaft speed), so that the band holds the carrier's sidebands at ± the defect
/// frequency and the ±1X/±2X sidebands of BPFI. A narrower kurtogram cell demodulates to
/// nothing at the defect frequency.
pub fn min_band_width(bearings: &[BearingLines], speed_hz: f64) -> f64 {
    bearings
        .iter()
        .map(|b| {
            let fb = speed_hz * b.ratio;
            let m = b.multiples;
            let top = [m.ftf, m.bpfo, m.bpfi, m.bsf, m.bsf2]
                .iter()
                .fold(0.0f64, |a, v| a.max(*v))
                * fb;
            (3.0 * top).max(2.0 * (m.bpfi * fb + 2.0 * fb))
        })
        .fold(0.0, f64::max)
}

/// At most this many impulsive kurtogram bands (the most impulsive one and the next ones at
/// other frequencies) are demodulated in the search for bearing defect lines.
pub const ENVELOPE_BANDS: usize = 4;

/// Envelope features: the demodulation band, the magnitude envelope, and the defect lines of
/// every bearing (rotorlab_signal::envelope). The band: the fast kurtogram's most impulsive
/// cell among those wide enough for the defect lines and their sidebands
/// ([`min_band_width`]). The most impulsive band may hold something else (an intermittent
/// burst, a valve, an electrical transient), so the next impulsive cells at other frequencies
/// (up to [`ENVELOPE_BANDS`], none overlapping a chosen one by more than half the narrower
/// one's width) and the whole band are demodulated too, and the band whose defect lines stand
/// out most ([`defect_score`]) is kept; when none shows a defect line present, the most
/// impulsive cell is kept (`band_selection` says which). When the most impulsive band already
/// shows a defect line with harmonics 2–4 present, the others are not demodulated.
fn envelope_features(sig: &Signal, setup: &RecordSetup) -> Result<EnvelopeFeatures> {
    let fr = setup.speed_hz;
    let min_bw = min_band_width(setup.bearings, fr);
    let k = fast_kurtogram(&sig.samples, sig.fs_hz, None)?;
    let full = k.bands[0][0];
    let impulsive = impulsive_bands(&k, &sig.samples, sig.fs_hz, min_bw);
    let mut candidates: Vec<KurtogramBand> = Vec::new();
    for b in &impulsive {
        let overlaps = |c: &KurtogramBand| {
            let w = (b.high_hz.min(c.high_hz) - b.low_hz.max(c.low_hz)).max(0.0);
            w > 0.5 * b.bandwidth_hz.min(c.bandwidth_hz)
        };
        if candidates.len() < ENVELOPE_BANDS && !candidates.iter().any(overlaps) {
            candidates.push(*b);
        }
    }
    // no impulsive cell: the whole band (its kurtosis is reported; the bearing rules weigh it)
    let first = candidates.first().copied().unwrap_or(full);
    if !candidates.contains(&full) {
        candidates.push(full);
    }
    let mut best = envelope_in_band(sig, setup, first)?;
    best.band_selection = if impulsive.is_empty() {
        "whole_band".into()
    } else {
        "kurtogram".into()
    };
    let mut best_score = defect_score(&best);
    // a defect line with all its harmonics in the most impulsive band: nothing to look for
    // elsewhere (saves the other demodulations, ~40 % of a CWRU case's time)
    if best_score.0 == 4 {
        return Ok(best);
    }
    for c in candidates.into_iter().filter(|c| *c != first) {
        let e = envelope_in_band(sig, setup, c)?;
        let sc = defect_score(&e);
        if sc > best_score {
            best_score = sc;
            best = EnvelopeFeatures {
                band_selection: "defect_lines".into(),
                ..e
            };
        }
    }
    Ok(best)
}

/// How clearly an envelope spectrum shows a defect: for its best defect line, the number of
/// lines present among the fundamental and harmonics 2–4 (0 when the fundamental is not
/// present), then the fundamental's prominence.
pub fn defect_score(e: &EnvelopeFeatures) -> (usize, f64) {
    e.lines
        .iter()
        .filter(|l| l.fundamental.present())
        .map(|l| (1 + l.harmonics_present(), l.fundamental.prominence))
        .max_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)))
        .unwrap_or((0, 0.0))
}

/// The envelope spectrum of one demodulation band and the defect lines in it.
fn envelope_in_band(
    sig: &Signal,
    setup: &RecordSetup,
    cell: KurtogramBand,
) -> Result<EnvelopeFeatures> {
    let fr = setup.speed_hz;
    let nfft = {
        let want = (120.0 * sig.fs_hz / fr) as usize;
        let mut n = want.next_power_of_two().min(1 << 18);
        while n > 1024 && n > sig.len() / 2 {
            n /= 2;
        }
        n
    };
    let o = EnvelopeOptions {
        band: BandSelection::Band {
            low_hz: cell.low_hz.max(0.0),
            high_hz: cell.high_hz.min(sig.fs_hz / 2.0),
        },
        spectrum: SpectrumOptions {
            nfft,
            ..SpectrumOptions::default()
        },
        ..EnvelopeOptions::default()
    };
    let env = envelope_spectrum(sig, &o)?;
    let s = env.spectrum;
    let (band_hz, band_kurtosis) = ((cell.low_hz, cell.high_hz), cell.kurtosis);
    let lo = 0.3 * fr;
    let hi = 12.0 * fr;
    let peaks: Vec<_> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz >= lo && p.frequency_hz <= hi)
        .collect();
    let strongest = peaks.first().map(|p| {
        let fl = noise_floor(&s, p.frequency_hz);
        (
            p.frequency_hz,
            p.frequency_hz / fr,
            p.amplitude / fl.max(1e-300),
        )
    });
    let mut lines = Vec::new();
    for b in setup.bearings {
        let fb = fr * b.ratio;
        let m = b.multiples;
        for (name, mult) in [
            ("FTF", m.ftf),
            ("BPFO", m.bpfo),
            ("BPFI", m.bpfi),
            ("BSF", m.bsf),
            ("2xBSF", m.bsf2),
        ] {
            let f0 = mult * fb;
            let Some(fund) = line_at(&s, &format!("{name} {}", b.name), f0, 0.01) else {
                continue;
            };
            // harmonics around h × the found line if it stands out, else h × the kinematic one
            let base = if fund.present() {
                fund.frequency_hz
            } else {
                f0
            };
            let harmonics = (2..=4)
                .map(|h| {
                    line_at(&s, "", h as f64 * base, 0.01)
                        .map(|l| l.prominence)
                        .unwrap_or(0.0)
                })
                .collect();
            let spacing = match name {
                "BPFI" => Some(fb),
                "2xBSF" => Some(m.ftf * fb),
                _ => None,
            };
            let sidebands = spacing
                .map(|d| {
                    [-1.0, 1.0]
                        .iter()
                        .map(|sgn| {
                            line_at(&s, "", fund.frequency_hz + sgn * d, 0.01)
                                .map(|l| l.prominence)
                                .unwrap_or(0.0)
                        })
                        .collect()
                })
                .unwrap_or_default();
            let rank = peaks
                .iter()
                .position(|p| (p.frequency_hz - fund.frequency_hz).abs() <= 1.5 * s.resolution_hz)
                .map(|i| i + 1);
            lines.push(DefectLine {
                bearing: b.name.clone(),
                name: name.to_string(),
                expected_hz: f0,
                fundamental: fund,
                harmonics,
                sidebands,
                rank,
            });
        }
    }
    Ok(EnvelopeFeatures {
        band_hz,
        band_kurtosis,
        band_selection: String::new(),
        lines,
        strongest,
        spectrum: s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorlab_signal::EngUnit;

    fn setup<'a>(speed_hz: f64) -> RecordSetup<'a> {
        RecordSetup {
            label: "t".into(),
            speed_hz,
            speed_source: "given".into(),
            transducer: Transducer::Casing,
            sensor_kind: Kind::Acceleration,
            components: &[],
            bearings: &[],
            keyphasor: None,
            band_hz: (10.0, 1000.0),
            load: None,
            baseline: false,
        }
    }

    /// Velocity level from an acceleration record: a = A sin(2π f t) with A = 2π·50·5e-3 m/s²
    /// is a velocity of 5 mm/s 0-pk at 50 Hz → 3.5355 mm/s RMS (closed form); with a second
    /// tone of 2 mm/s 0-pk at 1500 Hz outside the 10–1000 Hz band the level is unchanged. The
    /// spectral band level is within 0.5 % (Hann leakage summed by the ENBW rule). 1X amplitude
    /// (tone interpolation) to 0.5 %, and the 1X holds the whole in-band energy.
    #[test]
    fn velocity_level_from_acceleration() {
        let fs = 10_000.0;
        let n = 200_000;
        let w1 = 2.0 * PI * 50.0;
        let w2 = 2.0 * PI * 1500.0;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 / fs;
                w1 * 5e-3 * (w1 * t).sin() + w2 * 2e-3 * (w2 * t).sin()
            })
            .collect();
        let sig = Signal::new("a", x, fs, EngUnit::parse("m/s^2").unwrap()).unwrap();
        let f = from_signal(&sig, &setup(50.0)).unwrap();
        let v = f.levels.velocity_rms_mm_s.unwrap();
        assert!((v / (5.0 / 2f64.sqrt()) - 1.0).abs() < 5e-3, "{v}");
        assert!((f.one_x() / (5.0 / 2f64.sqrt()) - 1.0).abs() < 5e-3);
        assert!(f.one_x_energy_fraction.unwrap() > 0.99);
        assert_eq!(f.units, "mm/s");
        assert_eq!(
            f.measured_1x_hz.map(|h| (h - 50.0).abs() < 0.01),
            Some(true)
        );
        // displacement: 5 mm/s / (2π 50) = 15.915 µm 0-pk → 11.254 µm RMS
        let d = f.levels.displacement_rms_um.unwrap();
        assert!((d / (5e3 / w1 / 2f64.sqrt()) - 1.0).abs() < 5e-3, "{d}");
    }

    /// The 1X and 2X vectors from order tracking: x = cos(Ωt − 40°) + 0.5 cos(2Ωt − 100°) gives
    /// lags 40° and 100° with a scatter below 0.1°, also when the speed given is 0.5 % off (the
    /// measured 1X line is used).
    #[test]
    fn phase_vectors_from_order_tracking() {
        let fs = 5000.0;
        let fr = 25.0;
        let x: Vec<f64> = (0..100_000)
            .map(|i| {
                let t = i as f64 / fs;
                let th = 2.0 * PI * fr * t;
                (th - 40f64.to_radians()).cos() + 0.5 * (2.0 * th - 100f64.to_radians()).cos()
            })
            .collect();
        let sig = Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        let f = from_signal(&sig, &setup(fr * 1.005)).unwrap();
        let v1 = f.vector(1.0).unwrap();
        let v2 = f.vector(2.0).unwrap();
        assert!((v1.phase_lag_deg - 40.0).abs() < 0.5, "{v1:?}");
        assert!((v2.phase_lag_deg - 100.0).abs() < 1.0, "{v2:?}");
        assert!(v1.scatter_deg < 0.1 && v2.scatter_deg < 0.1);
        assert!(!v1.referenced);
    }

    /// The vectors of an accelerometer are its velocity's, like its amplitudes (QA: the phase
    /// was the acceleration's, 90° off): the acceleration of x = D cos(Ωt − 40°) +
    /// 0.5 D cos(2Ωt − 100°) gives velocity lags 40° − 90° = 310° and 100° − 90° = 10°
    /// (differentiation leads by 90° at every order), and the 1X amplitude ΩD/√2 mm/s RMS.
    #[test]
    fn accelerometer_vectors_are_velocity_vectors() {
        let fs = 5000.0;
        let fr = 25.0;
        let w = 2.0 * PI * fr;
        let d = 1e-4; // m
        let x: Vec<f64> = (0..100_000)
            .map(|i| {
                let t = i as f64 / fs;
                let th = w * t;
                -w * w * d * (th - 40f64.to_radians()).cos()
                    - 4.0 * w * w * 0.5 * d * (2.0 * th - 100f64.to_radians()).cos()
            })
            .collect();
        let sig = Signal::new("a", x, fs, EngUnit::parse("m/s^2").unwrap()).unwrap();
        let f = from_signal(&sig, &setup(fr)).unwrap();
        let (v1, v2) = (f.vector(1.0).unwrap(), f.vector(2.0).unwrap());
        assert!((v1.phase_lag_deg - 310.0).abs() < 0.5, "{v1:?}");
        assert!((v2.phase_lag_deg - 10.0).abs() < 1.0, "{v2:?}");
        let want = w * d * 1e3 / 2f64.sqrt();
        assert!(
            (v1.amplitude / want - 1.0).abs() < 5e-3,
            "{} vs {want}",
            v1.amplitude
        );
    }

    /// Subsynchronous component: a 0.45X line of 0.3 × 1X is found with ratio 0.450 ± 0.002
    /// and relative amplitude 0.30 ± 0.01 (tone interpolation).
    #[test]
    fn subsynchronous_component() {
        let fs = 5000.0;
        let fr = 30.0;
        let x: Vec<f64> = (0..150_000)
            .map(|i| {
                let t = i as f64 / fs;
                (2.0 * PI * fr * t).sin() + 0.3 * (2.0 * PI * 0.45 * fr * t).sin()
            })
            .collect();
        let sig = Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        let f = from_signal(&sig, &setup(fr)).unwrap();
        let s = &f.subsynchronous[0];
        assert!((s.ratio - 0.45).abs() < 2e-3, "{s:?}");
        assert!((s.relative_to_1x - 0.3).abs() < 0.01, "{s:?}");
    }

    fn noisy(fs: f64, n: usize, tones: &[(f64, f64)], noise: f64, seed: u64) -> Vec<f64> {
        // deterministic white noise (xorshift + Box–Muller) plus RMS tones (Hz, RMS)
        let mut st = seed.max(1);
        let mut u = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64 + 1e-12
        };
        (0..n)
            .map(|i| {
                let t = i as f64 / fs;
                let g = (-2.0 * u().ln()).sqrt() * (2.0 * PI * u()).cos();
                noise * g
                    + tones
                        .iter()
                        .map(|(f, a)| a * 2f64.sqrt() * (2.0 * PI * f * t + 0.3).cos())
                        .sum::<f64>()
            })
            .collect()
    }

    /// QA A1: a 1X of 4.000 mm/s RMS at 25.000 Hz with the speed given 1 % and 2.7 % low
    /// (1485 and 1460.4 rpm) is found at 25.000 Hz with its amplitude (the interpolated tone,
    /// 0.5 %), with the warning `speed_mismatch` stating the offset (+1.01 %, +2.71 %, to
    /// 0.01 %); it was 1.999 (the skirt of the line at 24.75 Hz) before. 5 % low, outside the
    /// ±3 % search, there is no 1X line: `speed_not_confirmed`, and the 1X is not present (no
    /// skirt value is taken as a line).
    #[test]
    fn one_x_found_with_the_speed_off() {
        let fs = 2560.0;
        let x = noisy(fs, 51_200, &[(25.0, 4.0)], 0.05, 7);
        let sig = Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        for (given, pct) in [(24.75, 1.0101), (24.34, 2.7116)] {
            let f = from_signal(&sig, &setup(given)).unwrap();
            assert!(
                (f.one_x() / 4.0 - 1.0).abs() < 5e-3,
                "{given}: {}",
                f.one_x()
            );
            let m = f.measured_1x_hz.unwrap();
            assert!((m - 25.0).abs() < 0.01, "{m}");
            let w = f
                .warnings
                .iter()
                .find(|w| w.code == "speed_mismatch")
                .unwrap_or_else(|| panic!("{:?}", f.warnings));
            assert!(w.message.contains(&format!("+{pct:.2} %")), "{}", w.message);
            assert!(!f.warnings.iter().any(|w| w.code == "speed_not_confirmed"));
        }
        // 0.5 % off: no mismatch warning
        let f = from_signal(&sig, &setup(25.0 / 1.005)).unwrap();
        assert!(!f.warnings.iter().any(|w| w.code == "speed_mismatch"));
        // 5 % off: outside the search
        let f = from_signal(&sig, &setup(25.0 / 1.05)).unwrap();
        assert!(f.measured_1x_hz.is_none());
        assert!(f.warnings.iter().any(|w| w.code == "speed_not_confirmed"));
        assert!(!f.order(1.0).unwrap().present(), "{:?}", f.order(1.0));
    }

    /// The line at a frequency with no local maximum near it is not a line (QA A1): a pure tone
    /// at 25 Hz, asked for at 24.6 Hz with 1 % tolerance (±0.246 Hz, the tone is 0.4 Hz away
    /// and the bins between are its skirt): `peak = false`, prominence 0, not present.
    #[test]
    fn skirt_is_not_a_line() {
        let fs = 2560.0;
        let x = noisy(fs, 51_200, &[(25.0, 4.0)], 0.05, 3);
        let s = amplitude_spectrum(
            &x,
            fs,
            "mm/s",
            &SpectrumOptions {
                nfft: 8192,
                ..SpectrumOptions::default()
            },
        )
        .unwrap();
        let l = line_at(&s, "x", 24.6, 0.01).unwrap();
        assert!(!l.peak && l.prominence == 0.0 && !l.present(), "{l:?}");
        let l = line_at(&s, "x", 25.1, 0.01).unwrap();
        assert!(l.peak && (l.frequency_hz - 25.0).abs() < 0.01, "{l:?}");
    }

    /// QA A2: a 2-pole motor at 2970 rpm (2X = 99.0 Hz, 0.3 mm/s RMS) with 2×LF = 100 Hz
    /// (2.0 mm/s RMS): 1.0 Hz apart. A 60 s record at 2560 Hz now gets a frame for 3 lines in
    /// 1 Hz (2560 / (1/3) = 7680 → 8192 … the target is the needed resolution, so 8192 samples,
    /// 0.3125 Hz, or finer) and the 2X line reads 0.300 (±5 %: the 2×LF line's leakage 3 lines
    /// away) instead of 2.0 (2×LF taken for 2X at 0.625 Hz lines), 2×LF 2.000 (±2 %).
    #[test]
    fn two_x_resolved_from_twice_line_frequency() {
        let fs = 2560.0;
        let fr = 2970.0 / 60.0;
        let x = noisy(
            fs,
            153_600,
            &[(fr, 1.0), (2.0 * fr, 0.3), (100.0, 2.0)],
            0.05,
            5,
        );
        let sig = Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        let comps = [Component {
            label: "2xLF".into(),
            group: "electrical".into(),
            element: "motor".into(),
            frequency_hz: 100.0,
        }];
        let mut su = setup(fr);
        su.components = &comps;
        let f = from_signal(&sig, &su).unwrap();
        assert!(f.resolution_hz <= 1.0 / 3.0, "{}", f.resolution_hz);
        let a2 = f.order(2.0).unwrap().amplitude;
        assert!((a2 / 0.3 - 1.0).abs() < 0.05, "2X {a2}");
        let lf = f.component("2xLF").unwrap().amplitude;
        assert!((lf / 2.0 - 1.0).abs() < 0.02, "2xLF {lf}");
        // closed form of the record length for a resolution
        assert_eq!(record_needed_s(2560.0, 1.0 / 3.0), 2.0 * 8192.0 / 2560.0);
        assert_eq!(
            record_needed_s(2000.0, 0.6667 / 3.0),
            2.0 * 16384.0 / 2000.0
        );
    }

    /// QA A3: the narrowest demodulation band for a 6205 at 30 Hz: 3 × BPFI = 3 × 5.4152 × 30
    /// = 487.37 Hz (> 2 × (BPFI + 2·1X) = 444.9 Hz), to the figures' rounding.
    #[test]
    fn minimum_demodulation_band() {
        let m = crate::frequencies::BearingGeometry::new(9, 0.3126 * 0.0254, 1.537 * 0.0254, 0.0)
            .unwrap()
            .multiples();
        let b = [BearingLines {
            name: "6205".into(),
            multiples: m,
            ratio: 1.0,
        }];
        let w = min_band_width(&b, 30.0);
        assert!((w - 3.0 * 5.4152 * 30.0).abs() < 0.01, "{w}");
    }

    /// QA B1: a speed whose 1X is at or above fs/2 is refused (field `speed`, naming fs), at
    /// once: 1e8 rpm took 9.5 s and 3.8 GB, 1e30 rpm panicked in the order tracking.
    #[test]
    fn speed_above_half_the_sample_rate_is_refused() {
        let fs = 2560.0;
        let x = noisy(fs, 25_600, &[(25.0, 1.0)], 0.05, 9);
        let sig = Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        for hz in [1e30 / 60.0, 1e8 / 60.0, 1280.0] {
            match from_signal(&sig, &setup(hz)) {
                Err(DiagnoseError::Invalid { field, message }) => {
                    assert_eq!(field, "speed");
                    assert!(message.contains("fs/2 = 1280 Hz"), "{message}");
                }
                other => panic!("{hz}: {:?}", other.map(|f| f.speed_rpm)),
            }
        }
        assert!(from_signal(&sig, &setup(1270.0)).is_ok());
    }

    /// QA A4–A6: a sine clipped at 70 % of its peak spends 1 − (2/π) asin(0.7) = 50.64 % of the
    /// time at ±0.7 A (closed form): `clipped_signal` states it (±0.5 %), and an unclipped sine
    /// plus noise has no such warning. All-zero, constant, 1e-300-scaled channels are refused as
    /// `dead_channel` (`DiagnoseError::DeadChannel`); values × 1e300 as overflowing (field `signal`) (they read "healthy").
    #[test]
    fn clipped_dead_and_overflowing_channels() {
        let fs = 2560.0;
        let pure: Vec<f64> = (0..51_200)
            .map(|i| 4.0 * (2.0 * PI * 25.0 * i as f64 / fs).sin())
            .collect();
        let clipped: Vec<f64> = pure.iter().map(|v| v.clamp(-2.8, 2.8)).collect();
        let mk = |x: Vec<f64>| Signal::new("v", x, fs, EngUnit::parse("mm/s").unwrap()).unwrap();
        let f = from_signal(&mk(clipped), &setup(25.0)).unwrap();
        let w = f
            .warnings
            .iter()
            .find(|w| w.code == "clipped_signal")
            .unwrap_or_else(|| panic!("{:?}", f.warnings));
        let want = (1.0 - 2.0 / PI * 0.7f64.asin()) * 100.0;
        let got: f64 = w
            .message
            .split(" % ")
            .next()
            .unwrap()
            .rsplit(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!((got - want).abs() < 0.5, "{got} vs {want}: {}", w.message);
        let f = from_signal(
            &mk(noisy(fs, 51_200, &[(25.0, 2.0)], 0.05, 1)),
            &setup(25.0),
        )
        .unwrap();
        assert!(!f.warnings.iter().any(|w| w.code == "clipped_signal"));
        for (x, what) in [
            (vec![0.0; 25_600], "dead_channel"),
            (vec![3.5; 25_600], "dead_channel"),
            (pure.iter().map(|v| v * 1e-300).collect(), "dead_channel"),
            (pure.iter().map(|v| v * 1e300).collect(), "overflow"),
        ] {
            match from_signal(&mk(x), &setup(25.0)) {
                Err(DiagnoseError::Invalid { field, message }) if what == "overflow" => {
                    assert_eq!(field, "signal");
                    assert!(message.contains(what), "{message}");
                }
                Err(e @ DiagnoseError::DeadChannel { .. }) if what == "dead_channel" => {
                    assert!(e.to_string().contains("dead_channel"), "{e}");
                }
                other => panic!("{what}: {:?}", other.map(|f| f.speed_rpm)),
            }
        }
    }
}
