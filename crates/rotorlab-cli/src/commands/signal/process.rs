//! `signal info`, `signal filter`, `signal integrate`.

use super::{Input, hz, load, meta_line};
use crate::Failure;
use crate::output::{self, Context};
use anyhow::{Context as _, anyhow};
use rotorlab_signal::Signal;
use rotorlab_signal::convert::{self, Method};
use rotorlab_signal::filter::{self, Family};
use rotorlab_signal::io::{self, ReadOptions};
use rotorlab_signal::units::{EngUnit, Overall, overall};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct InfoArgs {
    /// Recording (CSV, WAV, MATLAB v5 .mat, UFF 58)
    pub file: PathBuf,
    /// Sample rate with unit, for files that give none (e.g. 12kHz)
    #[arg(long)]
    pub fs: Option<String>,
    /// CSV: the time column
    #[arg(long)]
    pub time_column: Option<String>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct InfoChannel {
    index: usize,
    name: String,
    n_samples: usize,
    fs_hz: Option<f64>,
    duration_s: Option<f64>,
    unit: Option<String>,
    note: Option<String>,
}

#[derive(Serialize)]
struct InfoOut {
    file: String,
    format: io::Format,
    channels: Vec<InfoChannel>,
    scalars: Vec<io::Scalar>,
    rpm: Option<f64>,
}

pub fn info(a: InfoArgs, _ctx: &Context) -> Result<(), Failure> {
    let opts = ReadOptions {
        fs_hz: match &a.fs {
            Some(s) => Some(hz("--fs", s)?),
            None => None,
        },
        time_column: a.time_column.clone(),
    };
    let fi = io::info(&a.file, &opts)?;
    let fs = opts.fs_hz;
    let out = InfoOut {
        file: fi.path.display().to_string(),
        format: fi.format,
        channels: fi
            .channels
            .iter()
            .map(|c| {
                let f = fs.or(c.fs_hz);
                InfoChannel {
                    index: c.index,
                    name: c.name.clone(),
                    n_samples: c.n_samples,
                    fs_hz: f,
                    duration_s: f.map(|f| c.n_samples as f64 / f),
                    unit: c.unit.clone(),
                    note: c.note.clone(),
                }
            })
            .collect(),
        scalars: fi.scalars.clone(),
        rpm: fi.rpm,
    };
    if a.json {
        return output::print_json("signal info", &out);
    }
    println!(
        "{} ({}): {} channel(s)",
        out.file,
        fi.format.name(),
        out.channels.len()
    );
    println!(
        "{:>5}  {:<24} {:>10} {:>12} {:>12} {:>8}  note",
        "index", "name", "samples", "fs (Hz)", "duration (s)", "unit"
    );
    for c in &out.channels {
        println!(
            "{:>5}  {:<24} {:>10} {:>12} {:>12} {:>8}  {}",
            c.index,
            c.name,
            c.n_samples,
            c.fs_hz
                .map(|f| format!("{f}"))
                .unwrap_or_else(|| "-".into()),
            c.duration_s
                .map(|d| format!("{d:.4}"))
                .unwrap_or_else(|| "-".into()),
            c.unit
                .clone()
                .filter(|u| !u.is_empty())
                .unwrap_or_else(|| "-".into()),
            c.note.clone().unwrap_or_default()
        );
    }
    for s in &out.scalars {
        println!("scalar {} = {}", s.name, s.value);
    }
    if let Some(r) = out.rpm {
        println!("shaft speed in the file: {r} rpm ({:.4} Hz)", r / 60.0);
    }
    if out.channels.iter().any(|c| c.fs_hz.is_none()) {
        println!("no sample rate in the file: give --fs (e.g. --fs 12kHz)");
    }
    Ok(())
}

/// Write a signal as CSV with a time column (readable back by `signal`).
fn write_csv(path: &std::path::Path, sig: &Signal) -> Result<(), Failure> {
    let f = std::fs::File::create(path).with_context(|| format!("writing {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let res: std::io::Result<()> = (|| {
        writeln!(w, "time (s),{} ({})", sig.meta.name, sig.meta.unit.symbol)?;
        for (i, v) in sig.samples.iter().enumerate() {
            writeln!(w, "{},{}", sig.time(i), v)?;
        }
        w.flush()
    })();
    res.with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

#[derive(Serialize)]
struct ProcessOut<'a> {
    file: String,
    channel: &'a str,
    channel_meta: &'a rotorlab_signal::ChannelMeta,
    operation: String,
    fs_hz: f64,
    n_samples: usize,
    input_units: String,
    units: &'a str,
    /// time-domain levels before and after
    input_overall: Overall,
    overall: Overall,
    output: Option<String>,
    /// integrate: the part of the record the output levels cover, s (the high-pass settling
    /// time is left out at both ends), and the levels over the whole record
    #[serde(skip_serializing_if = "Option::is_none")]
    overall_interval_s: Option<[f64; 2]>,
    /// the output is a derivative of the input (its ends ring)
    #[serde(skip)]
    differentiated: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    overall_whole_record: Option<Overall>,
    warnings: Vec<rotorlab_core::Warning>,
}

#[derive(clap::Args)]
pub struct FilterArgs {
    #[command(flatten)]
    pub input: Input,
    /// Band: lowpass:F, highpass:F, bandpass:F1..F2, bandstop:F1..F2 (e.g. bandpass:2kHz..5kHz)
    #[arg(long)]
    pub band: String,
    /// Family: butterworth, or chebyshev1:RIPPLE (e.g. chebyshev1:0.5dB)
    #[arg(long, default_value = "butterworth")]
    pub family: String,
    /// Prototype order (band filters have twice as many poles)
    #[arg(long, default_value_t = 4)]
    pub order: usize,
    /// Causal (single forward pass) instead of zero-phase forward-backward filtering
    #[arg(long)]
    pub causal: bool,
    /// Write the filtered signal as CSV (time, value)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

fn family(s: &str) -> Result<Family, Failure> {
    let t = s.trim().to_ascii_lowercase();
    if t == "butterworth" || t == "butter" {
        return Ok(Family::Butterworth);
    }
    if let Some(r) = t
        .strip_prefix("chebyshev1:")
        .or_else(|| t.strip_prefix("cheby1:"))
    {
        let v: f64 = r
            .trim()
            .trim_end_matches("db")
            .trim()
            .parse()
            .map_err(|_| anyhow!("--family: ripple '{r}' is not a number of dB"))?;
        return Ok(Family::Chebyshev1 { ripple_db: v });
    }
    Err(
        anyhow!("--family: '{s}' is not butterworth or chebyshev1:RIPPLE (e.g. chebyshev1:0.5dB)")
            .into(),
    )
}

fn report(a_json: bool, command: &str, out: ProcessOut, ctx: &Context) -> Result<(), Failure> {
    ctx.warn(&out.warnings);
    if a_json {
        return output::print_json(command, &out);
    }
    println!(
        "{} of '{}' ({}), {} samples at {} Hz",
        out.operation, out.channel, out.file, out.n_samples, out.fs_hz
    );
    if let Some(m) = meta_line(out.channel_meta) {
        println!("{m}");
    }
    for (what, u, o) in [
        ("input ", &out.input_units, &out.input_overall),
        ("output", &out.units.to_string(), &out.overall),
    ] {
        println!(
            "{what}: {:.6} RMS, {:.6} 0-pk, {:.6} pk-pk, mean {:.6} ({u})",
            o.rms, o.zero_peak, o.peak_peak, o.mean
        );
    }
    if let (Some([a, b]), Some(w)) = (out.overall_interval_s, &out.overall_whole_record) {
        println!(
            "output levels over t = {a:.3} .. {b:.3} s: {} left out at both ends (whole record, with the edge transients: {:.6} RMS, {:.6} 0-pk; {})",
            if out.differentiated {
                "the ringing of the differentiation is"
            } else {
                "the high-pass settling time is"
            },
            w.rms,
            w.zero_peak,
            out.units
        );
    }
    if let Some(p) = &out.output {
        println!("written to {p}");
    }
    Ok(())
}

pub fn filter(a: FilterArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let band = filter::parse_band(&a.band).map_err(|e| anyhow!("--band: {e}"))?;
    let sos = filter::design(family(&a.family)?, a.order, band, sig.fs_hz)?;
    let y = if a.causal {
        sos.filter(&sig.samples)
    } else {
        sos.filtfilt(&sig.samples)?
    };
    let mut out_sig = sig.clone();
    out_sig.samples = y;
    if let Some(p) = &a.out {
        write_csv(p, &out_sig)?;
    }
    let out = ProcessOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        operation: format!(
            "{} {:?} order {} ({})",
            if a.causal { "causal" } else { "zero-phase" },
            band,
            a.order,
            a.family
        ),
        fs_hz: sig.fs_hz,
        n_samples: sig.len(),
        input_units: sig.meta.unit.symbol.clone(),
        units: &sig.meta.unit.symbol,
        input_overall: overall(&sig.samples),
        overall: overall(&out_sig.samples),
        output: a.out.as_ref().map(|p| p.display().to_string()),
        overall_interval_s: None,
        differentiated: false,
        overall_whole_record: None,
        warnings: Vec::new(),
    };
    report(a.json, "signal filter", out, ctx)
}

#[derive(clap::Args)]
pub struct IntegrateArgs {
    #[command(flatten)]
    pub input: Input,
    /// Target unit: an acceleration (g, m/s^2, in/s^2), velocity (mm/s, m/s, in/s) or
    /// displacement (um, mm, mil); default: one integration in the same unit system
    #[arg(long)]
    pub to: Option<String>,
    /// frequency (division by iω) or time (trapezoidal rule between high-pass filters)
    #[arg(long, default_value = "frequency")]
    pub method: String,
    /// High-pass corner that suppresses drift (needed for integration)
    #[arg(long, default_value = "2Hz")]
    pub highpass: String,
    /// Write the result as CSV (time, value)
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

pub fn integrate(a: IntegrateArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let to = match &a.to {
        Some(u) => EngUnit::parse(u).map_err(|e| anyhow!("--to: {e}"))?,
        None => sig.meta.unit.integrated().ok_or_else(|| {
            anyhow!(
                "--to is needed: channel '{}' is in '{}', not an acceleration or velocity unit (give --units if the file does not say)",
                sig.meta.name,
                sig.meta.unit.symbol
            )
        })?,
    };
    let method = Method::parse(&a.method).map_err(|e| anyhow!("--method: {e}"))?;
    let hp = hz("--highpass", &a.highpass)?;
    let y = convert::convert(&sig, &to, method, hp)?;
    if let Some(p) = &a.out {
        write_csv(p, &y)?;
    }
    let m = sig.meta.unit.kind.integrations_to(to.kind).unwrap_or(0);
    let mut warnings = Vec::new();
    // the part of the output clear of edge effects: the ringing of a differentiation
    // (convert::DIFFERENTIATION_EDGE) or the settling of the integration high-pass; the
    // warning when the record is too short for one
    let (range, too_short) = match m.cmp(&0) {
        std::cmp::Ordering::Less => (
            convert::differentiated_range(y.len()),
            Some(rotorlab_core::Warning::new(
                "differentiation_edges",
                format!(
                    "the record ({} samples) is shorter than 4 × {} samples: the output levels include the ringing at its ends",
                    y.len(),
                    convert::DIFFERENTIATION_EDGE
                ),
            )),
        ),
        std::cmp::Ordering::Greater => (
            convert::settled_range(y.len(), y.fs_hz, hp),
            Some(rotorlab_core::Warning::new(
                "integration_settling",
                format!(
                    "the record ({:.3} s) is shorter than three settling times of the {hp} Hz high-pass (3 × {:.3} s): the output levels include the edge transients; raise --highpass or use a longer record",
                    y.len() as f64 / y.fs_hz,
                    convert::settling_time_s(hp)
                ),
            )),
        ),
        std::cmp::Ordering::Equal => (None, None),
    };
    let (out_overall, interval, whole) = match range {
        Some((i0, i1)) => (
            overall(&y.samples[i0..i1]),
            Some([y.time(i0), y.time(i1 - 1)]),
            Some(overall(&y.samples)),
        ),
        None => {
            warnings.extend(too_short);
            (overall(&y.samples), None, None)
        }
    };
    let out = ProcessOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        operation: format!(
            "{} -> {} ({:?} domain, high-pass {hp} Hz)",
            sig.meta.unit.symbol, to.symbol, method
        ),
        fs_hz: sig.fs_hz,
        n_samples: sig.len(),
        input_units: sig.meta.unit.symbol.clone(),
        units: &y.meta.unit.symbol,
        input_overall: overall(&sig.samples),
        overall: out_overall,
        output: a.out.as_ref().map(|p| p.display().to_string()),
        overall_interval_s: interval,
        differentiated: m < 0,
        overall_whole_record: whole,
        warnings,
    };
    report(a.json, "signal integrate", out, ctx)
}
