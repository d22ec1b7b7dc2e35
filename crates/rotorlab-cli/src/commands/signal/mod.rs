//! `rotorlab signal <operation> FILE[:CHANNEL] ...`: measured signals (docs/signals.md,
//! docs/cli.md#signal). One module per group of operations; the shared input handling
//! (file and channel, sample rate, unit, sensitivity, speed reference) is here.

mod order;
mod process;
mod spectrum;
mod trend;

use crate::Failure;
use crate::output::Context;
use anyhow::anyhow;
use rotorlab_core::units::{self, Quantity};
use rotorlab_signal::SensorType;
use rotorlab_signal::channel::MetaOverride;
use rotorlab_signal::io::{self, ReadOptions};
use rotorlab_signal::order::{AngleModel, Edge, KeyphasorOptions, Tacho, TacholessOptions};
use rotorlab_signal::units::{EngUnit, Sensitivity};
use rotorlab_signal::{Amplitude, Signal};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub op: Op,
}

#[derive(clap::Subcommand)]
pub enum Op {
    /// Channels, sample rates, lengths, units and RPM variables of a recording
    Info(process::InfoArgs),
    /// Averaged, windowed amplitude spectrum with peaks, harmonic/sideband markers, band level
    Spectrum(spectrum::SpectrumArgs),
    /// Power spectral density (Welch)
    Psd(spectrum::PsdArgs),
    /// nX amplitude and phase lag per revolution (computed order tracking)
    OrderTrack(order::OrderArgs),
    /// Bode and polar data of nX vectors per speed step from a run-up or coast-down
    Bode(order::BodeArgs),
    /// Cascade (spectra against speed) or spectrogram (against time)
    Cascade(order::CascadeArgs),
    /// Butterworth / Chebyshev I filtering (zero phase by default)
    Filter(process::FilterArgs),
    /// Acceleration → velocity → displacement (or back), in the frequency or time domain
    Integrate(process::IntegrateArgs),
    /// Overall and nX levels over a series of recordings (TOML manifest), baseline, alarm limits
    Trend(trend::TrendArgs),
    /// Orbits, full spectrum, centreline, envelope, kurtogram, CWT, Poincaré, chaos
    #[command(flatten)]
    Ext(crate::commands::signal_ext::ExtOp),
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    match a.op {
        Op::Info(a) => process::info(a, ctx),
        Op::Spectrum(a) => spectrum::spectrum(a, ctx),
        Op::Psd(a) => spectrum::psd(a, ctx),
        Op::OrderTrack(a) => order::order_track(a, ctx),
        Op::Bode(a) => order::bode(a, ctx),
        Op::Cascade(a) => order::cascade(a, ctx),
        Op::Filter(a) => process::filter(a, ctx),
        Op::Integrate(a) => process::integrate(a, ctx),
        Op::Trend(a) => trend::trend(a, ctx),
        Op::Ext(e) => crate::commands::signal_ext::run(e, ctx),
    }
}

/// The recording, its channel and how to read it.
#[derive(clap::Args, Clone)]
pub struct Input {
    /// Recording: FILE or FILE:CHANNEL (CSV, WAV, MATLAB v5 .mat, UFF 58). CHANNEL is a name, a
    /// part of a name between underscores (DE for X105_DE_time) or an index from `signal info`;
    /// operations on two probes take FILE:CHANNEL_A,CHANNEL_B
    pub input: String,
    /// Sample rate with unit (e.g. 12kHz); needed for .mat files and CSV without a time column,
    /// overrides the file's rate otherwise
    #[arg(long)]
    pub fs: Option<String>,
    /// CSV: name or index of the time column (default: a header starting with "time", or "t")
    #[arg(long)]
    pub time_column: Option<String>,
    /// Unit of the samples when the file gives none (e.g. g for the CWRU files, V, um, mm/s)
    #[arg(long)]
    pub units: Option<String>,
    /// Transducer sensitivity to calibrate a V or mV channel, e.g. "100mV/g", "200mV/mil",
    /// "4mV/(mm/s)"
    #[arg(long)]
    pub sensitivity: Option<String>,
    /// Transducer type: accelerometer, velocity (pickup), proximity (probe) or tachometer;
    /// checked against the channel's unit after calibration
    #[arg(long)]
    pub sensor: Option<String>,
    /// Transducer mounting angle from +x towards +y, with unit (e.g. 45deg); overrides a UFF
    /// direction
    #[arg(long, allow_hyphen_values = true)]
    pub orientation: Option<String>,
}

impl Input {
    /// The channel metadata given on the command line.
    pub fn meta(&self) -> Result<MetaOverride, Failure> {
        let orientation_deg = match &self.orientation {
            None => None,
            Some(t) => {
                MetaOverride::parse(None, None, None, Some(t))
                    .map_err(|e| anyhow!("--orientation: {e}"))?
                    .orientation_deg
            }
        };
        Ok(MetaOverride {
            units: (self.units.as_deref().map(EngUnit::parse).transpose())
                .map_err(|e| anyhow!("--units: {e}"))?,
            sensor: (self.sensor.as_deref().map(SensorType::parse).transpose())
                .map_err(|e| anyhow!("--sensor: {e}"))?,
            sensitivity: (self
                .sensitivity
                .as_deref()
                .map(Sensitivity::parse)
                .transpose())
            .map_err(|e| anyhow!("--sensitivity: {e}"))?,
            orientation_deg,
        })
    }
}

/// `FILE[:CHANNEL]`: the whole text if it names a file, else split at the last ':'.
pub fn split_input(s: &str) -> (PathBuf, Option<String>) {
    if Path::new(s).exists() {
        return (PathBuf::from(s), None);
    }
    if let Some((f, c)) = s.rsplit_once(':')
        && !f.is_empty()
    {
        return (PathBuf::from(f), Some(c.to_string()));
    }
    (PathBuf::from(s), None)
}

/// Parse a frequency with unit to Hz.
pub fn hz(flag: &str, s: &str) -> Result<f64, Failure> {
    let w = units::parse(s, Quantity::Frequency).map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok(w / (2.0 * std::f64::consts::PI))
}

/// Parse a speed with unit to rpm.
pub fn rpm(flag: &str, s: &str) -> Result<f64, Failure> {
    let w = units::parse(s, Quantity::AngularSpeed).map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok(units::rad_s_to_rpm(w))
}

/// `LO..HI` with units (a unit on HI alone applies to LO), in Hz.
pub fn hz_range(flag: &str, s: &str) -> Result<(f64, f64), Failure> {
    match rotorlab_signal::filter::parse_band(&format!("bandpass:{s}")) {
        Ok(rotorlab_signal::filter::Band::Bandpass(a, b)) if a < b => Ok((a, b)),
        _ => Err(
            anyhow!("{flag}: '{s}' is not a range LOW..HIGH with units, e.g. 2kHz..5kHz").into(),
        ),
    }
}

/// Parse an overlap: `50%` or `0.5`.
pub fn overlap(s: &str) -> Result<f64, Failure> {
    let t = s.trim();
    let v = match t.strip_suffix('%') {
        Some(p) => p.trim().parse::<f64>().map(|v| v / 100.0),
        None => t.parse::<f64>(),
    }
    .map_err(|_| anyhow!("--overlap: '{s}' is not a fraction (0.5) or a percentage (50%)"))?;
    if !(0.0..1.0).contains(&v) {
        return Err(anyhow!("--overlap: {s} must be at least 0 and below 100 %").into());
    }
    Ok(v)
}

/// Parse `--amplitude`.
pub fn amplitude(s: &str) -> Result<Amplitude, Failure> {
    Amplitude::parse(s).map_err(|e| anyhow!("--amplitude: {e}").into())
}

fn read_options(i: &Input) -> Result<ReadOptions, Failure> {
    Ok(ReadOptions {
        fs_hz: match &i.fs {
            Some(s) => Some(hz("--fs", s)?),
            None => None,
        },
        time_column: i.time_column.clone(),
    })
}

/// Read one channel of `path`, apply `--units`, `--sensitivity`, `--sensor` and
/// `--orientation` ([`MetaOverride::apply`]), print reading warnings.
pub fn read_channel(
    i: &Input,
    path: &Path,
    ch: Option<&str>,
    ctx: &Context,
) -> Result<Signal, Failure> {
    let opts = read_options(i)?;
    let meta = i.meta()?;
    let mut sig = io::read(path, ch, &opts)?;
    meta.apply(&mut sig).map_err(|e| match e {
        rotorlab_signal::SignalError::Invalid { field, message } => {
            anyhow!("--{field}: {message}")
        }
        e => anyhow!("{e}"),
    })?;
    // an unknown unit label in the file that --units replaced is no longer a concern
    if sig.meta.unit.kind != rotorlab_signal::units::Kind::Other {
        sig.warnings.retain(|w| w.code != "unknown_unit");
    }
    if sig.meta.unit.symbol.trim().is_empty() {
        // QA: a header-less CSV or a MAT file printed "amplitude ( 0-pk)" without a word
        sig.warnings.push(rotorlab_core::Warning::new(
            "unit_missing",
            format!(
                "channel '{}' of {} has no unit: values are the file's numbers, and conversion, integration and severity need one (give --units, e.g. g, mm/s, um)",
                sig.meta.name,
                path.display()
            ),
        ));
    }
    ctx.warn(&sig.warnings);
    Ok(sig)
}

/// The channel of `FILE[:CHANNEL]`, calibrated and described by the metadata flags.
pub fn load(i: &Input, ctx: &Context) -> Result<(PathBuf, Signal), Failure> {
    let (path, ch) = split_input(&i.input);
    if ch.as_deref().is_some_and(|c| c.contains(',')) {
        return Err(anyhow!(
            "'{}': this operation takes one channel (FILE:CHANNEL), not a pair",
            i.input
        )
        .into());
    }
    let sig = read_channel(i, &path, ch.as_deref(), ctx)?;
    Ok((path, sig))
}

/// The two probe channels of `FILE:CHANNEL_A,CHANNEL_B`.
pub fn load_pair(i: &Input, ctx: &Context) -> Result<(PathBuf, Signal, Signal), Failure> {
    let (path, ch) = split_input(&i.input);
    let Some((ca, cb)) = ch.as_deref().and_then(|c| c.split_once(',')) else {
        return Err(anyhow!(
            "'{}': give the two probe channels as FILE:CHANNEL_A,CHANNEL_B (see `rotorlab signal info FILE`)",
            i.input
        )
        .into());
    };
    let a = read_channel(i, &path, Some(ca.trim()), ctx)?;
    let b = read_channel(i, &path, Some(cb.trim()), ctx)?;
    Ok((path, a, b))
}

/// One line describing the transducer metadata of a channel (for the text tables), if any.
pub fn meta_line(m: &rotorlab_signal::ChannelMeta) -> Option<String> {
    let mut parts = Vec::new();
    if let Some(s) = m.sensor {
        parts.push(s.label().to_string());
    }
    if let Some(s) = &m.sensitivity {
        parts.push(format!(
            "sensitivity {} mV/{}",
            s.volts_per_unit * 1e3,
            s.unit.symbol
        ));
    }
    if let Some(a) = m.orientation_deg {
        parts.push(format!("orientation {a} deg"));
    }
    if parts.is_empty() {
        None
    } else {
        Some(format!("channel '{}': {}", m.name, parts.join(", ")))
    }
}

/// How the shaft speed is known: a keyphasor channel or a tacholess estimate.
#[derive(clap::Args, Clone)]
pub struct SpeedRef {
    /// Keyphasor/tachometer channel: CHANNEL of the same file, or FILE:CHANNEL
    #[arg(long)]
    pub keyphasor: Option<String>,
    /// Keyphasor trigger level in the channel's unit (default: the middle of its range)
    #[arg(long, allow_hyphen_values = true)]
    pub threshold: Option<f64>,
    /// Keyphasor hysteresis in the channel's unit (default: 10 % of its range)
    #[arg(long)]
    pub hysteresis: Option<f64>,
    /// Keyphasor edge: rising or falling
    #[arg(long, default_value = "rising")]
    pub edge: String,
    /// Pulses per revolution of the keyphasor/tachometer
    #[arg(long, default_value_t = 1)]
    pub pulses_per_rev: usize,
    /// No keyphasor: follow the dominant order in this speed range, e.g. 1500rpm..2000rpm
    /// (phases are then relative, not referenced to a mark)
    #[arg(long)]
    pub tacholess: Option<String>,
    /// Order followed by --tacholess
    #[arg(long, default_value_t = 1.0)]
    pub tacho_order: f64,
}

impl SpeedRef {
    pub fn given(&self) -> bool {
        self.keyphasor.is_some() || self.tacholess.is_some()
    }
}

/// The shaft-angle model from the speed reference, with its warnings (printed here; the
/// caller adds them to its JSON `warnings`).
pub fn angle_model(
    r: &SpeedRef,
    input: &Input,
    path: &Path,
    sig: &Signal,
    ctx: &Context,
) -> Result<(AngleModel, Vec<rotorlab_core::Warning>), Failure> {
    match (&r.keyphasor, &r.tacholess) {
        (Some(_), Some(_)) => {
            Err(anyhow!("give either --keyphasor or --tacholess, not both").into())
        }
        (None, None) => Err(anyhow!(
            "a speed reference is needed: --keyphasor CHANNEL (or FILE:CHANNEL), or --tacholess MIN..MAX rpm"
        )
        .into()),
        (Some(k), None) => {
            let opts = read_options(input)?;
            let mut same_file = true;
            let kp = match split_input(k) {
                (p, c) if p.exists() => {
                    same_file = p == path;
                    io::read(&p, c.as_deref(), &opts)?
                }
                // FILE:CHANNEL whose file does not exist, unless the whole text names a
                // channel of the record
                (p, Some(c)) => io::read(path, Some(k), &opts).map_err(|_| {
                    anyhow!(
                        "--keyphasor {k}: the file '{}' does not exist (and '{k}' is not a channel of {}); channel '{c}' cannot be read",
                        p.display(),
                        path.display()
                    )
                })?,
                _ => io::read(path, Some(k), &opts)?,
            };
            let edge = match r.edge.to_ascii_lowercase().as_str() {
                "rising" | "rise" => Edge::Rising,
                "falling" | "fall" => Edge::Falling,
                e => return Err(anyhow!("--edge: '{e}' is not rising or falling").into()),
            };
            if r.pulses_per_rev == 0 {
                return Err(anyhow!("--pulses-per-rev must be at least 1").into());
            }
            let o = KeyphasorOptions {
                threshold: r.threshold,
                hysteresis: r.hysteresis,
                edge,
                pulses_per_rev: r.pulses_per_rev,
            };
            // QA: a keyphasor vector half the probe's length in one MAT file (recorded at half
            // the rate, read at the one --fs) read 3000 rpm and a 1X of 0.0002 µm for 1500 rpm
            // and 50 µm, without a word
            if same_file && kp.len() != sig.len() {
                return Err(anyhow!(
                    "--keyphasor {k}: the keyphasor has {} samples and '{}' has {} in the same file {}, read at one sample rate ({} Hz): channels of different lengths cannot share it (was one recorded at another rate?); export both channels at one rate",
                    kp.len(),
                    sig.meta.name,
                    sig.len(),
                    path.display(),
                    sig.fs_hz
                )
                .into());
            }
            let mut t = Tacho::from_signal(&kp, &o)?;
            let (a, b) = (sig.t0_s, sig.time(sig.len().saturating_sub(1)));
            let (ka, kb) = (kp.t0_s, kp.time(kp.len().saturating_sub(1)));
            let overlap = (b.min(kb) - a.max(ka)).max(0.0);
            if b > a && overlap < 0.9 * (b - a) {
                t.warnings.push(rotorlab_core::Warning::new(
                    "keyphasor_partial",
                    format!(
                        "the keyphasor covers t = {ka:.3} .. {kb:.3} s and '{}' t = {a:.3} .. {b:.3} s: only {:.0} % of the signal has a speed reference",
                        sig.meta.name,
                        100.0 * overlap / (b - a)
                    ),
                ));
            }
            ctx.warn(&t.warnings);
            Ok((t.angle_model()?, t.warnings))
        }
        (None, Some(range)) => {
            let (lo, hi) = match range.split_once("..") {
                Some((a, b)) => {
                    let a = if a.trim().parse::<f64>().is_ok() {
                        let unit: String = b
                            .trim()
                            .trim_start_matches(|c: char| c.is_ascii_digit() || ".eE+-".contains(c))
                            .to_string();
                        format!("{}{unit}", a.trim())
                    } else {
                        a.to_string()
                    };
                    (rpm("--tacholess", &a)?, rpm("--tacholess", b)?)
                }
                None => {
                    return Err(anyhow!(
                        "--tacholess: '{range}' is not a speed range MIN..MAX, e.g. 1500rpm..2000rpm"
                    )
                    .into());
                }
            };
            let nfft = {
                // about 1 s frames, a power of two
                let want = sig.fs_hz.max(64.0) as usize;
                want.next_power_of_two().min(sig.len().next_power_of_two() / 2).max(64)
            };
            let o = TacholessOptions {
                order: r.tacho_order,
                min_rpm: lo,
                max_rpm: hi,
                nfft,
                overlap: 0.5,
            };
            let (m, mut warnings) =
                rotorlab_signal::order::tacholess_checked(&sig.samples, sig.fs_hz, sig.t0_s, &o)?;
            warnings.insert(
                0,
                rotorlab_core::Warning::new(
                    "no_keyphasor",
                    "tacholess speed: phases are relative to an arbitrary start, not to a mark on the shaft",
                ),
            );
            ctx.warn(&warnings);
            Ok((m, warnings))
        }
    }
}
