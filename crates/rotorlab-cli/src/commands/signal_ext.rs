//! `rotorlab signal orbit | full-spectrum | centerline | envelope | kurtogram | cwt | poincare |
//! chaos`: the orbit, envelope, wavelet and nonlinear operations of `rotorlab signal`
//! (docs/signals-advanced.md). The operations are the [`ExtOp`] subcommands; the input flags
//! (`FILE[:CHANNEL]`, `--fs`, `--time-column`, `--units`, `--sensitivity`) and the speed
//! reference (`--keyphasor`, `--threshold`, `--hysteresis`, `--edge`, `--pulses-per-rev`,
//! `--tacholess`) are those of the other `rotorlab signal` operations. Operations on two probes
//! take `FILE:CHANNEL_A,CHANNEL_B`.

use crate::Failure;
use crate::commands::signal::{
    Input, SpeedRef, amplitude, angle_model, hz, load, load_pair, read_channel, rpm, split_input,
};
use crate::output::{self, Context};
use anyhow::anyhow;
use rotorlab_core::Warning;
use rotorlab_core::units::{self, Quantity};
use rotorlab_signal::cwt::{self, CwtOptions, Morlet, Normalisation};
use rotorlab_signal::envelope::{
    self, BandSelection, EnvelopeKind, EnvelopeOptions, FaultReport, KurtogramBand,
};
use rotorlab_signal::nonlinear::{
    self, CorrelationOptions, Embedding, FnnOptions, LyapunovOptions,
};
use rotorlab_signal::orbit::{
    self, CenterlineOptions, CenterlineReference, FullSpectrumOptions, GapPolarity, OrbitOptions,
    ProbePair, Rotation,
};
use rotorlab_signal::spectrum::SpectrumOptions;
use rotorlab_signal::units::{EngUnit, Kind, Sensitivity};
use rotorlab_signal::{Amplitude, Signal, Window};
use serde::Serialize;
use std::path::PathBuf;

/// The orbit, envelope, wavelet and nonlinear operations.
#[derive(clap::Subcommand)]
pub enum ExtOp {
    /// Orbits from two proximity probes: nX-filtered ellipses (axes, inclination, precession),
    /// raw orbit with keyphasor marks, slow-roll compensation, orbits per speed step
    Orbit(OrbitArgs),
    /// Full (directional) spectrum of two probes: forward (+) and backward (−) whirl lines
    FullSpectrum(FullSpectrumArgs),
    /// Shaft average centreline from the DC gap of two probes against speed
    #[command(alias = "centreline")]
    Centerline(CenterlineArgs),
    /// Envelope spectrum (band-pass, Hilbert envelope) with bearing fault lines; --band auto
    /// takes the band of the fast kurtogram
    Envelope(EnvelopeArgs),
    /// Fast kurtogram (Antoni 2007): kurtosis of the complex envelope per band and level
    Kurtogram(KurtogramArgs),
    /// Continuous wavelet transform (complex Morlet): scalogram and ridge
    Cwt(CwtArgs),
    /// Once-per-revolution Poincaré section (and phase plane) with period detection
    Poincare(PoincareArgs),
    /// Chaos diagnostics: embedding delay and dimension, correlation dimension, largest
    /// Lyapunov exponent
    Chaos(ChaosArgs),
}

/// Run one operation.
pub fn run(op: ExtOp, ctx: &Context) -> Result<(), Failure> {
    match op {
        ExtOp::Orbit(a) => orbit_cmd(a, ctx),
        ExtOp::FullSpectrum(a) => full_spectrum_cmd(a, ctx),
        ExtOp::Centerline(a) => centerline_cmd(a, ctx),
        ExtOp::Envelope(a) => envelope_cmd(a, ctx),
        ExtOp::Kurtogram(a) => kurtogram_cmd(a, ctx),
        ExtOp::Cwt(a) => cwt_cmd(a, ctx),
        ExtOp::Poincare(a) => poincare_cmd(a, ctx),
        ExtOp::Chaos(a) => chaos_cmd(a, ctx),
    }
}

// ---- input -----------------------------------------------------------------------------------

fn deg(flag: &str, s: &str) -> Result<f64, Failure> {
    let a = units::parse(s, Quantity::Angle).map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok(a.to_degrees())
}

/// `LO..HI` (a unit on HI alone also applies to LO), parsed by `parse`.
fn range(
    flag: &str,
    s: &str,
    example: &str,
    parse: impl Fn(&str, &str) -> Result<f64, Failure>,
) -> Result<(f64, f64), Failure> {
    let Some((a, b)) = s.split_once("..") else {
        return Err(anyhow!("{flag}: '{s}' is not a range LOW..HIGH, e.g. {example}").into());
    };
    let a = if a.trim().parse::<f64>().is_ok() {
        let unit: String = b
            .trim()
            .trim_start_matches(|c: char| c.is_ascii_digit() || ".eE+-".contains(c))
            .to_string();
        format!("{}{unit}", a.trim())
    } else {
        a.to_string()
    };
    let (lo, hi) = (parse(flag, &a)?, parse(flag, b)?);
    if lo >= hi || lo.is_nan() || hi.is_nan() {
        return Err(anyhow!("{flag}: '{s}': LOW must be below HIGH").into());
    }
    Ok((lo, hi))
}

/// Probe angles and the direction of rotation in the view they are read in.
#[derive(clap::Args, Clone)]
pub struct Probes {
    /// Mounting angles of probes A and B, counter-clockwise from the horizontal right as seen
    /// in the view of --rotation (default: 45° right and 45° left of the top)
    #[arg(long, default_value = "45deg,135deg")]
    pub probe_angles: String,
    /// Direction of rotation in that view: ccw (the angles are the frame's, x → y is the
    /// rotation) or cw (the frame is mirrored)
    #[arg(long, default_value = "ccw")]
    pub rotation: String,
}

fn probes(p: &Probes) -> Result<ProbePair, Failure> {
    let v: Vec<&str> = p.probe_angles.split(',').collect();
    if v.len() != 2 {
        return Err(anyhow!(
            "--probe-angles: '{}' is not two angles, e.g. 45deg,135deg",
            p.probe_angles
        )
        .into());
    }
    let (a, b) = (deg("--probe-angles", v[0])?, deg("--probe-angles", v[1])?);
    let rot = Rotation::parse(&p.rotation).map_err(|e| anyhow!("--rotation: {e}"))?;
    Ok(ProbePair::from_view(a, b, rot).map_err(|e| anyhow!("--probe-angles: {e}"))?)
}

fn parse_orders(s: &str) -> Result<Vec<f64>, Failure> {
    s.split(',')
        .map(|t| {
            let t = t.trim().trim_end_matches(['X', 'x']);
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v > 0.0)
                .ok_or_else(|| {
                    anyhow!("--orders: '{t}' is not an order such as 1, 2 or 0.5").into()
                })
        })
        .collect()
}

// ---- orbit ---------------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct OrbitArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub speed: SpeedRef,
    #[command(flatten)]
    pub probes: Probes,
    /// Orders of the filtered orbits, e.g. 1,2 or 0.5,1
    #[arg(long, default_value = "1,2")]
    pub orders: String,
    /// Amplitude convention of the axes: pk-pk (full axis lengths), 0-pk (semi-axes) or rms
    #[arg(long, default_value = "pk-pk")]
    pub amplitude: String,
    /// Slow-roll speed range, e.g. 300rpm..500rpm: its mean nX vectors (runout) are subtracted
    #[arg(long)]
    pub slow_roll: Option<String>,
    /// Report the ellipses per speed step (run-up/coast-down) instead of one average
    #[arg(long)]
    pub speed_step: Option<String>,
    /// Revolutions of the raw orbit in the plot and in the JSON marks
    #[arg(long, default_value_t = 5)]
    pub revs: usize,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the orbit plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct EllipseOut {
    order: f64,
    /// full axis lengths (pk-pk), semi-axes (0-pk) or semi-axes/√2 (RMS)
    major_axis: f64,
    minor_axis: f64,
    inclination_deg: f64,
    precession: Option<&'static str>,
    kappa: f64,
    /// forward and backward circle sizes in the same convention
    forward: f64,
    backward: f64,
    x_amplitude: f64,
    x_phase_lag_deg: f64,
    y_amplitude: f64,
    y_phase_lag_deg: f64,
    /// complex 0-pk vectors [re, im], x = Re(X e^{inθ})
    x: [f64; 2],
    y: [f64; 2],
}

fn lag(z: [f64; 2]) -> f64 {
    let l = (-z[1].atan2(z[0])).to_degrees().rem_euclid(360.0);
    if l >= 360.0 { 0.0 } else { l }
}

fn ellipse_out(e: &orbit::Ellipse, conv: Amplitude) -> EllipseOut {
    let c = conv.from_zero_peak();
    EllipseOut {
        order: e.order,
        major_axis: e.major * c,
        minor_axis: e.minor * c,
        inclination_deg: e.inclination_deg,
        precession: e.precession.map(|p| p.as_str()),
        kappa: e.kappa,
        forward: e.forward * c,
        backward: e.backward * c,
        x_amplitude: e.x[0].hypot(e.x[1]) * c,
        x_phase_lag_deg: lag(e.x),
        y_amplitude: e.y[0].hypot(e.y[1]) * c,
        y_phase_lag_deg: lag(e.y),
        x: e.x,
        y: e.y,
    }
}

#[derive(Serialize)]
struct SpeedStepOut {
    time_s: f64,
    speed_rpm: f64,
    revolutions: usize,
    orbits: Vec<EllipseOut>,
}

#[derive(Serialize)]
struct OrbitOut {
    file: String,
    channels: [String; 2],
    probe_angles_deg: [f64; 2],
    units: String,
    amplitude_convention: &'static str,
    speed_rpm: Option<f64>,
    speed_range_rpm: Option<(f64, f64)>,
    revolutions: Option<usize>,
    phase_referenced: bool,
    orbits: Vec<EllipseOut>,
    raw_precession: Option<&'static str>,
    /// signed area ½∮(x dy − y dx) per revolution, units²
    raw_area_per_rev: Option<f64>,
    keyphasor_marks: Vec<orbit::OrbitMark>,
    slow_roll: Option<orbit::SlowRoll>,
    speed_steps: Vec<SpeedStepOut>,
    warnings: Vec<Warning>,
}

fn orbit_cmd(a: OrbitArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sa, sb) = load_pair(&a.input, ctx)?;
    let pr = probes(&a.probes)?;
    let (model, angle_warnings) = angle_model(&a.speed, &a.input, &path, &sa, ctx)?;
    let conv = amplitude(&a.amplitude)?;
    let orders = parse_orders(&a.orders)?;
    let maxo = orders.iter().cloned().fold(0.0, f64::max);
    let o = OrbitOptions {
        orders,
        samples_per_rev: (64usize).max((4.0 * maxo).ceil() as usize * 2),
        ..OrbitOptions::default()
    };
    let sr = match &a.slow_roll {
        Some(s) => Some(range("--slow-roll", s, "300rpm..500rpm", rpm)?),
        None => None,
    };
    let mut out = OrbitOut {
        file: path.display().to_string(),
        channels: [sa.meta.name.clone(), sb.meta.name.clone()],
        probe_angles_deg: [pr.angle_a_deg, pr.angle_b_deg],
        units: sa.meta.unit.symbol.clone(),
        amplitude_convention: conv.label(),
        speed_rpm: None,
        speed_range_rpm: None,
        revolutions: None,
        phase_referenced: model.referenced,
        orbits: Vec::new(),
        raw_precession: None,
        raw_area_per_rev: None,
        keyphasor_marks: Vec::new(),
        slow_roll: None,
        speed_steps: Vec::new(),
        warnings: Vec::new(),
    };
    if let Some(step) = &a.speed_step {
        let step = rpm("--speed-step", step)?;
        let t = orbit::orbit_track(&sa, &sb, &pr, &model, &o, step, sr)?;
        out.speed_steps = t
            .points
            .iter()
            .map(|p| SpeedStepOut {
                time_s: p.time_s,
                speed_rpm: p.speed_rpm,
                revolutions: p.revolutions,
                orbits: p.ellipses.iter().map(|e| ellipse_out(e, conv)).collect(),
            })
            .collect();
        out.slow_roll = t.slow_roll;
        out.warnings = t.warnings;
        if a.plot.is_some() {
            out.warnings.push(Warning::new(
                "no_plot",
                "--plot draws the averaged orbit; it is not written with --speed-step",
            ));
        }
    } else {
        let mut o = o;
        if let Some((lo, hi)) = sr {
            // the runout vectors come from the slow-roll revolutions of the same record
            let t = orbit::orbit_track(&sa, &sb, &pr, &model, &o, 1e9, Some((lo, hi)))?;
            o.slow_roll = t.slow_roll;
        }
        let r = orbit::orbit(&sa, &sb, &pr, &model, &o)?;
        out.speed_rpm = Some(r.speed_rpm);
        out.speed_range_rpm = Some(r.speed_range_rpm);
        out.revolutions = Some(r.revolutions);
        out.orbits = r
            .filtered
            .iter()
            .map(|f| ellipse_out(&f.ellipse, conv))
            .collect();
        out.raw_precession = r.raw.precession.map(|p| p.as_str());
        out.raw_area_per_rev = Some(r.raw.area_per_rev);
        out.keyphasor_marks = r.raw.marks.iter().take(a.revs + 1).copied().collect();
        out.slow_roll = r.slow_roll.clone();
        out.warnings = r.warnings.clone();
        if let Some(p) = &a.plot {
            let title = format!(
                "Orbit {} / {} at {:.0} rpm ({})",
                sa.meta.name,
                sb.meta.name,
                r.speed_rpm,
                path.display()
            );
            output::write_chart(
                p,
                &rotorlab_report::signal_ext::orbit_chart(&r, &title, a.revs),
            )?;
        }
    }
    ctx.warn(&out.warnings);
    out.warnings.splice(0..0, angle_warnings);
    if a.json {
        return output::print_json("signal orbit", &out);
    }
    let u = format!("{} {}", out.units, out.amplitude_convention);
    println!(
        "Orbit of '{}' (probe A at {}°) and '{}' (probe B at {}°), {}",
        out.channels[0],
        out.probe_angles_deg[0],
        out.channels[1],
        out.probe_angles_deg[1],
        out.file
    );
    println!(
        "frame: x horizontal, y vertical, rotation from +x to +y; phase lag from the keyphasor"
    );
    if let Some(sr) = &out.slow_roll {
        println!(
            "slow-roll vectors subtracted ({:.0} .. {:.0} rpm, {} revolutions)",
            sr.speed_range_rpm.0, sr.speed_range_rpm.1, sr.revolutions
        );
    }
    let header = || {
        println!(
            "{:>6} {:>12} {:>12} {:>8} {:>10} {:>10} {:>10} {:>9} {:>10} {:>9}",
            "order",
            format!("major ({u})"),
            "minor",
            "incl.°",
            "precession",
            "forward",
            "backward",
            "x lag°",
            "x ampl.",
            "y lag°"
        );
    };
    let row = |e: &EllipseOut| {
        println!(
            "{:>5}X {:>12.4} {:>12.4} {:>8.2} {:>10} {:>10.4} {:>10.4} {:>9.1} {:>10.4} {:>9.1}",
            e.order,
            e.major_axis,
            e.minor_axis,
            e.inclination_deg,
            e.precession.unwrap_or("line"),
            e.forward,
            e.backward,
            e.x_phase_lag_deg,
            e.x_amplitude,
            e.y_phase_lag_deg
        );
    };
    if out.speed_steps.is_empty() {
        println!(
            "{:.1} rpm ({:.1} .. {:.1}), {} revolutions averaged; raw orbit precession: {}",
            out.speed_rpm.unwrap_or(0.0),
            out.speed_range_rpm.map(|r| r.0).unwrap_or(0.0),
            out.speed_range_rpm.map(|r| r.1).unwrap_or(0.0),
            out.revolutions.unwrap_or(0),
            out.raw_precession.unwrap_or("-")
        );
        header();
        for e in &out.orbits {
            row(e);
        }
    } else {
        for s in &out.speed_steps {
            println!("{:.1} rpm ({} revolutions):", s.speed_rpm, s.revolutions);
            header();
            for e in &s.orbits {
                row(e);
            }
        }
    }
    Ok(())
}

// ---- full spectrum ---------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct FullSpectrumArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub probes: Probes,
    /// Window: hann, flat-top, rectangular, hamming, blackman-harris
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Frame length (FFT size); default 4096 or the record length
    #[arg(long)]
    pub nfft: Option<usize>,
    /// Overlap of the averaged frames, fraction (0.5) or percentage (50%)
    #[arg(long, default_value = "50%")]
    pub overlap: String,
    /// Amplitude convention of the lines: 0-pk (circle radius), pk-pk (diameter) or rms
    #[arg(long, default_value = "0-pk")]
    pub amplitude: String,
    /// Number of peaks to report (largest first)
    #[arg(long, default_value_t = 10)]
    pub peaks: usize,
    /// Highest |frequency| in the arrays and the plot (default fs/2)
    #[arg(long)]
    pub max_frequency: Option<String>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn overlap(s: &str) -> Result<f64, Failure> {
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

#[derive(Serialize)]
struct FullPeakOut {
    frequency_hz: f64,
    frequency_cpm: f64,
    amplitude: f64,
    direction: &'static str,
}

#[derive(Serialize)]
struct FullSpectrumOut<'a> {
    file: String,
    channels: [String; 2],
    probe_angles_deg: [f64; 2],
    fs_hz: f64,
    units: &'a str,
    amplitude_convention: &'static str,
    window: &'static str,
    nfft: usize,
    resolution_hz: f64,
    n_averages: usize,
    /// signed: negative = backward (against rotation), positive = forward
    frequency_hz: Vec<f64>,
    amplitude: Vec<f64>,
    peaks: Vec<FullPeakOut>,
    warnings: Vec<Warning>,
}

fn full_spectrum_cmd(a: FullSpectrumArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sa, sb) = load_pair(&a.input, ctx)?;
    let pr = probes(&a.probes)?;
    let (x, y) = pr.to_xy(&sa, &sb)?;
    let conv = amplitude(&a.amplitude)?;
    let o = FullSpectrumOptions {
        window: Window::parse(&a.window).map_err(|e| anyhow!("--window: {e}"))?,
        nfft: a.nfft.unwrap_or_else(|| 4096.min(x.len())),
        overlap: overlap(&a.overlap)?,
        convention: conv,
        remove_mean: true,
    };
    let s = orbit::full_spectrum(&x, &y, sa.fs_hz, &sa.meta.unit.symbol, &o)?;
    let fmax = match &a.max_frequency {
        Some(f) => hz("--max-frequency", f)?,
        None => sa.fs_hz / 2.0,
    };
    let keep: Vec<usize> = (0..s.frequency_hz.len())
        .filter(|&k| s.frequency_hz[k].abs() <= fmax)
        .collect();
    let peaks: Vec<FullPeakOut> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz.abs() <= fmax)
        .take(a.peaks)
        .map(|p| FullPeakOut {
            frequency_hz: p.frequency_hz,
            frequency_cpm: p.frequency_hz * 60.0,
            amplitude: p.amplitude,
            direction: p.direction.as_str(),
        })
        .collect();
    let out = FullSpectrumOut {
        file: path.display().to_string(),
        channels: [sa.meta.name.clone(), sb.meta.name.clone()],
        probe_angles_deg: [pr.angle_a_deg, pr.angle_b_deg],
        fs_hz: sa.fs_hz,
        units: &s.units,
        amplitude_convention: conv.label(),
        window: o.window.name(),
        nfft: s.nfft,
        resolution_hz: s.resolution_hz,
        n_averages: s.n_averages,
        frequency_hz: keep.iter().map(|&k| s.frequency_hz[k]).collect(),
        amplitude: keep.iter().map(|&k| s.amplitude[k]).collect(),
        peaks,
        warnings: pr.warning().into_iter().collect(),
    };
    if let Some(p) = &a.plot {
        let title = format!(
            "Full spectrum {} / {} ({})",
            sa.meta.name,
            sb.meta.name,
            path.display()
        );
        output::write_chart(
            p,
            &rotorlab_report::signal_ext::full_spectrum_chart(&s, &title, fmax),
        )?;
    }
    ctx.warn(&out.warnings);
    if a.json {
        return output::print_json("signal full-spectrum", &out);
    }
    println!(
        "Full spectrum of '{}' / '{}' ({}): {} window, {} lines of {:.4} Hz, {} averages",
        out.channels[0],
        out.channels[1],
        out.file,
        out.window,
        out.nfft,
        out.resolution_hz,
        out.n_averages
    );
    println!("+f: forward (with rotation, +x to +y), -f: backward; lines are circle sizes");
    println!(
        "{:>14} {:>12} {:>10} {:>18}",
        "frequency (Hz)",
        "(cpm)",
        "whirl",
        format!("amplitude ({} {})", out.units, out.amplitude_convention)
    );
    for p in &out.peaks {
        println!(
            "{:>14.4} {:>12.1} {:>10} {:>18.6}",
            p.frequency_hz, p.frequency_cpm, p.direction, p.amplitude
        );
    }
    Ok(())
}

// ---- centreline ----------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct CenterlineArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub speed: SpeedRef,
    #[command(flatten)]
    pub probes: Probes,
    /// Probe system scale factor for gap voltages, e.g. 200mV/mil or 7.874V/mm (channels in V
    /// or mV; channels already in a length unit are gaps)
    #[arg(long)]
    pub gap_sensitivity: Option<String>,
    /// Gap voltage polarity: negative (API 670 probes: gap = −V/S) or positive
    #[arg(long, default_value = "negative")]
    pub polarity: String,
    /// Revolutions averaged per point
    #[arg(long, default_value_t = 10)]
    pub revs_per_point: usize,
    /// Gaps of probes A and B with the shaft at rest (the reference position), as gap voltages
    /// (e.g. -7.874V,-8.661V) or lengths (1mm,1.1mm); default: the first point
    #[arg(long, allow_hyphen_values = true)]
    pub rest_gaps: Option<String>,
    /// Radial bearing clearance, e.g. 100um: the reference position is the journal resting on
    /// the bearing in the load direction, and ε and the attitude angle are reported
    #[arg(long)]
    pub clearance: Option<String>,
    /// Direction of the static load, from +x towards +y in the frame (default −90°: gravity)
    #[arg(long, default_value = "-90deg", allow_hyphen_values = true)]
    pub load_angle: String,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the centreline plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct CenterlineOut {
    file: String,
    channels: [String; 2],
    probe_angles_deg: [f64; 2],
    sensitivity_v_per_m: Option<f64>,
    polarity: GapPolarity,
    radial_clearance_m: Option<f64>,
    load_angle_deg: f64,
    points: Vec<orbit::CenterlinePoint>,
    warnings: Vec<Warning>,
}

fn centerline_cmd(a: CenterlineArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sa, sb) = load_pair(&a.input, ctx)?;
    let pr = probes(&a.probes)?;
    let (model, angle_warnings) = angle_model(&a.speed, &a.input, &path, &sa, ctx)?;
    let volts_per_m = match &a.gap_sensitivity {
        Some(s) => {
            let s = Sensitivity::parse(s).map_err(|e| anyhow!("--gap-sensitivity: {e}"))?;
            if s.unit.kind != Kind::Displacement {
                return Err(anyhow!(
                    "--gap-sensitivity: a gap sensitivity is volts per length (e.g. 200mV/mil)"
                )
                .into());
            }
            Some(s.volts_per_unit / s.unit.si_factor)
        }
        None => None,
    };
    let polarity = match a.polarity.to_ascii_lowercase().as_str() {
        "negative" | "neg" | "-" => GapPolarity::Negative,
        "positive" | "pos" | "+" => GapPolarity::Positive,
        p => return Err(anyhow!("--polarity: '{p}' is not negative or positive").into()),
    };
    let clearance = match &a.clearance {
        Some(c) => {
            Some(units::parse(c, Quantity::Length).map_err(|e| anyhow!("--clearance: {e}"))?)
        }
        None => None,
    };
    let reference = match &a.rest_gaps {
        None => CenterlineReference::FirstPoint,
        Some(t) => {
            let v: Vec<&str> = t.split(',').collect();
            if v.len() != 2 {
                return Err(anyhow!(
                    "--rest-gaps: '{t}' is not two gaps, e.g. -7.874V,-8.661V or 1mm,1.1mm"
                )
                .into());
            }
            let gap =
                |s: &str| -> Result<f64, Failure> {
                    if let Ok(m) = units::parse(s, Quantity::Length) {
                        return Ok(m);
                    }
                    let u =
                        EngUnit::parse(s.trim().trim_start_matches(|c: char| {
                            c.is_ascii_digit() || ".eE+-".contains(c)
                        }))
                        .ok()
                        .filter(|u| u.kind == Kind::Voltage);
                    let num: String = s
                        .trim()
                        .chars()
                        .take_while(|c| c.is_ascii_digit() || ".eE+-".contains(*c))
                        .collect();
                    match (u, num.parse::<f64>(), volts_per_m) {
                    (Some(u), Ok(v), Some(sv)) => {
                        let sign = if polarity == GapPolarity::Negative { -1.0 } else { 1.0 };
                        Ok(sign * v * u.si_factor / sv)
                    }
                    (Some(_), Ok(_), None) => Err(anyhow!(
                        "--rest-gaps: gap voltages need --gap-sensitivity"
                    )
                    .into()),
                    _ => Err(anyhow!(
                        "--rest-gaps: '{s}' is not a gap voltage (V, mV) or a length (mm, um, mil)"
                    )
                    .into()),
                }
                };
            CenterlineReference::Gaps {
                a_m: gap(v[0])?,
                b_m: gap(v[1])?,
            }
        }
    };
    let o = CenterlineOptions {
        volts_per_m,
        polarity,
        revs_per_point: a.revs_per_point,
        reference,
        radial_clearance: clearance,
        load_angle_deg: deg("--load-angle", &a.load_angle)?,
    };
    let c = orbit::centerline(&sa, &sb, &pr, &model, &o)?;
    if let Some(p) = &a.plot {
        let title = format!(
            "Shaft centreline {} / {} ({})",
            sa.meta.name,
            sb.meta.name,
            path.display()
        );
        output::write_chart(
            p,
            &rotorlab_report::signal_ext::centerline_chart(&c, &title),
        )?;
    }
    let mut out = CenterlineOut {
        file: path.display().to_string(),
        channels: [sa.meta.name.clone(), sb.meta.name.clone()],
        probe_angles_deg: [pr.angle_a_deg, pr.angle_b_deg],
        sensitivity_v_per_m: volts_per_m,
        polarity,
        radial_clearance_m: clearance,
        load_angle_deg: o.load_angle_deg,
        points: c.points,
        warnings: c.warnings,
    };
    ctx.warn(&out.warnings);
    out.warnings.splice(0..0, angle_warnings);
    if a.json {
        return output::print_json("signal centerline", &out);
    }
    println!(
        "Shaft average centreline from '{}' (A at {}°) and '{}' (B at {}°), {}",
        out.channels[0],
        out.probe_angles_deg[0],
        out.channels[1],
        out.probe_angles_deg[1],
        out.file
    );
    println!(
        "positions relative to {}{}; x horizontal, y vertical (µm)",
        if a.rest_gaps.is_some() {
            "the rest gaps"
        } else {
            "the first point"
        },
        if clearance.is_some() {
            ", taken as the journal resting in the load direction (bearing-centred)"
        } else {
            ""
        }
    );
    println!(
        "{:>9} {:>10} {:>10} {:>10} {:>11} {:>11} {:>9} {:>9} {:>9} {:>14}",
        "time (s)",
        "speed rpm",
        "gap A V",
        "gap B V",
        "gap A (um)",
        "gap B (um)",
        "x (um)",
        "y (um)",
        "e/c",
        "attitude (deg)"
    );
    for p in &out.points {
        let gv = p.gap_v.unwrap_or([f64::NAN; 2]);
        println!(
            "{:>9.3} {:>10.1} {:>10} {:>10} {:>11.2} {:>11.2} {:>9.2} {:>9.2} {:>9} {:>14}",
            p.time_s,
            p.speed_rpm,
            output::opt(Some(gv[0]), 4),
            output::opt(Some(gv[1]), 4),
            p.gap_m[0] * 1e6,
            p.gap_m[1] * 1e6,
            p.x_m * 1e6,
            p.y_m * 1e6,
            output::opt(p.eccentricity_ratio, 3),
            output::opt(p.attitude_angle_deg, 2)
        );
    }
    Ok(())
}

// ---- envelope ------------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct EnvelopeArgs {
    #[command(flatten)]
    pub input: Input,
    /// Demodulation band LOW..HIGH (e.g. 2kHz..5kHz), auto (fast kurtogram) or full
    #[arg(long, default_value = "auto")]
    pub band: String,
    /// Butterworth prototype order of the band-pass (the band-pass has twice the poles)
    #[arg(long, default_value_t = 4)]
    pub filter_order: usize,
    /// Analyse the squared envelope |a|² instead of |a|
    #[arg(long)]
    pub squared: bool,
    /// Frame length of the envelope spectrum (FFT size); default 16384 or the record length
    #[arg(long)]
    pub nfft: Option<usize>,
    /// Window of the envelope spectrum
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Amplitude convention of the lines
    #[arg(long, default_value = "0-pk")]
    pub amplitude: String,
    /// Shaft speed for the fault lines, e.g. 1797rpm, or file (the RPM stored in the file)
    #[arg(long)]
    pub speed: Option<String>,
    /// Fault frequencies as multiples of the shaft speed, NAME=MULTIPLE,…, e.g.
    /// BPFI=5.4152,BPFO=3.5848,BSF2=4.7135,FTF=0.39828
    #[arg(long)]
    pub faults: Option<String>,
    /// Harmonics of each fault line to mark
    #[arg(long, default_value_t = 3)]
    pub harmonics: usize,
    /// Relative tolerance of the fault-line match (slip), e.g. 1%
    #[arg(long, default_value = "1%")]
    pub tolerance: String,
    /// Lowest frequency of the peak search (the near-DC part of an envelope spectrum is leakage
    /// of slow level changes)
    #[arg(long, default_value = "5Hz")]
    pub min_frequency: String,
    /// Highest frequency in the arrays, the peak search and the plot
    #[arg(long, default_value = "1kHz")]
    pub max_frequency: String,
    /// Number of peaks to report (largest first)
    #[arg(long, default_value_t = 10)]
    pub peaks: usize,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the envelope spectrum plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct PeakOut {
    frequency_hz: f64,
    frequency_cpm: f64,
    amplitude: f64,
    /// multiple of the shaft speed, when it is known
    order: Option<f64>,
}

#[derive(Serialize)]
struct FaultOut {
    name: String,
    multiple: f64,
    expected_hz: f64,
    found_hz: Option<f64>,
    amplitude: Option<f64>,
    rank: Option<usize>,
    relative_amplitude: f64,
    deviation_percent: Option<f64>,
    harmonics: Vec<rotorlab_signal::spectrum::Marker>,
    /// `strongest line`, `present (rank k, …)` (at least 25 % of the strongest line) or
    /// `not evident (…)`
    finding: String,
}

#[derive(Serialize)]
struct EnvelopeOut<'a> {
    file: String,
    channel: &'a str,
    fs_hz: f64,
    n_samples: usize,
    file_rpm: Option<f64>,
    band_hz: Option<(f64, f64)>,
    band_source: &'static str,
    kurtogram_band: Option<KurtogramBand>,
    envelope: &'static str,
    envelope_mean: f64,
    units: &'a str,
    amplitude_convention: &'static str,
    window: &'static str,
    nfft: usize,
    resolution_hz: f64,
    n_averages: usize,
    frequency_hz: &'a [f64],
    amplitude: &'a [f64],
    peaks: Vec<PeakOut>,
    shaft_speed_rpm: Option<f64>,
    faults: Vec<FaultOut>,
    warnings: Vec<Warning>,
}

/// A fault line below this fraction of the strongest line is reported as not evident.
const PRESENT_FRACTION: f64 = 0.25;

fn percent(flag: &str, s: &str) -> Result<f64, Failure> {
    let t = s.trim();
    let v = match t.strip_suffix('%') {
        Some(p) => p.trim().parse::<f64>().map(|v| v / 100.0),
        None => t.parse::<f64>(),
    }
    .map_err(|_| anyhow!("{flag}: '{s}' is not a fraction (0.01) or a percentage (1%)"))?;
    Ok(v)
}

fn shaft_rpm(flag: &str, s: &Option<String>, sig: &Signal) -> Result<Option<f64>, Failure> {
    match s {
        None => Ok(sig.meta.file_rpm),
        Some(t) if t.eq_ignore_ascii_case("file") => sig.meta.file_rpm.map(Some).ok_or_else(|| {
            anyhow!("{flag} file: the file stores no RPM; give the speed, e.g. 1797rpm").into()
        }),
        Some(t) => Ok(Some(rpm(flag, t)?)),
    }
}

fn parse_faults(s: &str) -> Result<Vec<(String, f64)>, Failure> {
    s.split(',')
        .map(|item| {
            let (n, v) = item.split_once('=').ok_or_else(|| {
                anyhow!("--faults: '{item}' is not NAME=MULTIPLE, e.g. BPFI=5.4152")
            })?;
            let m: f64 = v.trim().parse().map_err(|_| {
                anyhow!("--faults: '{v}' is not a number (multiple of the shaft speed)")
            })?;
            Ok((n.trim().to_string(), m))
        })
        .collect()
}

fn envelope_cmd(a: EnvelopeArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let band = match a.band.trim().to_ascii_lowercase().as_str() {
        "auto" | "kurtogram" => BandSelection::Kurtogram { levels: None },
        "full" | "none" => BandSelection::Full,
        _ => {
            let (lo, hi) = range("--band", &a.band, "2kHz..5kHz", hz)?;
            BandSelection::Band {
                low_hz: lo,
                high_hz: hi,
            }
        }
    };
    let conv = amplitude(&a.amplitude)?;
    let o = EnvelopeOptions {
        band,
        filter_order: a.filter_order,
        kind: if a.squared {
            EnvelopeKind::Squared
        } else {
            EnvelopeKind::Magnitude
        },
        spectrum: SpectrumOptions {
            window: Window::parse(&a.window).map_err(|e| anyhow!("--window: {e}"))?,
            nfft: a.nfft.unwrap_or_else(|| 16384.min(sig.len())),
            convention: conv,
            ..SpectrumOptions::default()
        },
    };
    let e = envelope::envelope_spectrum(&sig, &o)?;
    let s = &e.spectrum;
    let fmin = hz("--min-frequency", &a.min_frequency)?;
    let fmax = hz("--max-frequency", &a.max_frequency)?.min(sig.fs_hz / 2.0);
    let shaft = shaft_rpm("--speed", &a.speed, &sig)?;
    let faults = match &a.faults {
        Some(f) => parse_faults(f)?,
        None => Vec::new(),
    };
    let mut warnings = e.warnings.clone();
    let report: Option<FaultReport> = match (shaft, faults.is_empty()) {
        (Some(r), false) => Some(envelope::fault_lines(
            s,
            r / 60.0,
            &faults,
            a.harmonics,
            percent("--tolerance", &a.tolerance)?,
            (fmin, fmax),
        )?),
        (None, false) => {
            return Err(anyhow!(
                "--faults needs the shaft speed: the file stores none; give --speed, e.g. 1797rpm"
            )
            .into());
        }
        _ => None,
    };
    let m = s.frequency_hz.iter().take_while(|f| **f <= fmax).count();
    let peaks: Vec<PeakOut> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz >= fmin && p.frequency_hz <= fmax)
        .take(a.peaks)
        .map(|p| PeakOut {
            frequency_hz: p.frequency_hz,
            frequency_cpm: p.frequency_hz * 60.0,
            amplitude: p.amplitude,
            order: shaft.map(|r| p.frequency_hz / (r / 60.0)),
        })
        .collect();
    let fault_out: Vec<FaultOut> = report
        .as_ref()
        .map(|r| {
            r.lines
                .iter()
                .map(|l| {
                    let fund = l.harmonics.first();
                    let found = l.rank.map(|_| l.expected_hz * (1.0 + l.deviation.unwrap_or(0.0)));
                    FaultOut {
                        name: l.name.clone(),
                        multiple: l.multiple,
                        expected_hz: l.expected_hz,
                        found_hz: found,
                        amplitude: l
                            .rank
                            .and(fund.map(|h| h.amplitude)),
                        rank: l.rank,
                        relative_amplitude: l.relative_amplitude,
                        deviation_percent: l.deviation.map(|d| 100.0 * d),
                        harmonics: l.harmonics.clone(),
                        finding: match l.rank {
                            Some(1) => "strongest line".into(),
                            Some(k) if l.relative_amplitude >= PRESENT_FRACTION => format!(
                                "present (rank {k}, {:.0} % of the strongest)",
                                100.0 * l.relative_amplitude
                            ),
                            Some(k) => format!(
                                "not evident (the line within tolerance ranks {k}, {:.0} % of the strongest)",
                                100.0 * l.relative_amplitude
                            ),
                            None => "not evident (no peak within tolerance)".into(),
                        },
                    }
                })
                .collect()
        })
        .unwrap_or_default();
    if !fault_out.is_empty() && fault_out.iter().all(|f| f.rank != Some(1)) {
        warnings.push(Warning::new(
            "no_fault_dominant",
            format!(
                "none of the fault lines ({}) is the strongest line of the envelope spectrum: the record does not show these faults clearly",
                fault_out
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    }
    if let Some(p) = &a.plot {
        let title = format!("Envelope spectrum: {} ({})", sig.meta.name, path.display());
        output::write_chart(
            p,
            &rotorlab_report::signal_ext::envelope_chart(s, report.as_ref(), &title, fmax),
        )?;
    }
    let out = EnvelopeOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        fs_hz: sig.fs_hz,
        n_samples: sig.len(),
        file_rpm: sig.meta.file_rpm,
        band_hz: e.band_hz,
        band_source: e.band_source,
        kurtogram_band: e.kurtogram_band,
        envelope: match e.kind {
            EnvelopeKind::Magnitude => "magnitude",
            EnvelopeKind::Squared => "squared",
        },
        envelope_mean: e.envelope_mean,
        units: &s.units,
        amplitude_convention: conv.label(),
        window: s.window.name(),
        nfft: s.nfft,
        resolution_hz: s.resolution_hz,
        n_averages: s.n_averages,
        frequency_hz: &s.frequency_hz[..m],
        amplitude: &s.amplitude[..m],
        peaks,
        shaft_speed_rpm: shaft,
        faults: fault_out,
        warnings,
    };
    ctx.warn(&out.warnings);
    if a.json {
        return output::print_json("signal envelope", &out);
    }
    println!(
        "Envelope spectrum of '{}' ({}): {} samples at {} Hz{}",
        out.channel,
        out.file,
        out.n_samples,
        out.fs_hz,
        out.shaft_speed_rpm
            .map(|r| format!(", shaft speed {r} rpm ({:.4} Hz)", r / 60.0))
            .unwrap_or_default()
    );
    match (out.band_hz, &out.kurtogram_band) {
        (Some((lo, hi)), Some(k)) if out.band_source == "full" => println!(
            "band {lo:.1} .. {hi:.1} Hz: the whole band, as the kurtogram shows no impulsive band (kurtosis {:.3})",
            k.kurtosis
        ),
        (Some((lo, hi)), Some(k)) => println!(
            "band {lo:.1} .. {hi:.1} Hz from the kurtogram (level {:.1}, kurtosis {:.3})",
            k.level, k.kurtosis
        ),
        (Some((lo, hi)), None) => println!("band {lo:.1} .. {hi:.1} Hz (Butterworth, zero phase)"),
        _ => println!("whole signal (no band-pass)"),
    }
    println!(
        "{} envelope, {} window, {} lines of {:.4} Hz, {} averages",
        out.envelope,
        out.window,
        out.nfft / 2,
        out.resolution_hz,
        out.n_averages
    );
    let unit = format!("{} {}", out.units, out.amplitude_convention);
    println!("peaks {fmin:.1} .. {fmax:.1} Hz (largest first):");
    println!(
        "{:>14} {:>12} {:>10} {:>16}",
        "frequency (Hz)",
        "(cpm)",
        "x shaft",
        format!("amplitude ({unit})")
    );
    for p in &out.peaks {
        println!(
            "{:>14.4} {:>12.1} {:>10} {:>16.6}",
            p.frequency_hz,
            p.frequency_cpm,
            output::opt(p.order, 4),
            p.amplitude
        );
    }
    if !out.faults.is_empty() {
        println!("fault lines:");
        println!(
            "{:>8} {:>9} {:>13} {:>12} {:>10} {:>6}  finding",
            "fault", "multiple", "expected (Hz)", "found (Hz)", "dev. (%)", "rank"
        );
        for f in &out.faults {
            println!(
                "{:>8} {:>9.4} {:>13.3} {:>12} {:>10} {:>6}  {}",
                f.name,
                f.multiple,
                f.expected_hz,
                output::opt(f.found_hz, 3),
                output::opt(f.deviation_percent, 2),
                f.rank.map(|r| r.to_string()).unwrap_or_else(|| "-".into()),
                f.finding
            );
        }
    }
    Ok(())
}

// ---- kurtogram -----------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct KurtogramArgs {
    #[command(flatten)]
    pub input: Input,
    /// Decomposition levels (default min(8, log2(N) − 7))
    #[arg(long)]
    pub levels: Option<usize>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the kurtogram plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn kurtogram_cmd(a: KurtogramArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let mut k = envelope::fast_kurtogram(&sig.samples, sig.fs_hz, a.levels)?;
    if let Some(p) = &a.plot {
        let title = format!("Fast kurtogram: {} ({})", sig.meta.name, path.display());
        output::write_chart(p, &rotorlab_report::signal_ext::kurtogram_chart(&k, &title))?;
    }
    // the band `envelope --band auto` demodulates (significance and energy checked)
    let (auto_band, impulsive) = match envelope::impulsive_band(&k, &sig.samples, sig.fs_hz) {
        Ok(b) => (b, true),
        Err((b, w)) => {
            k.warnings.retain(|x| x.code != "kurtogram_not_impulsive");
            k.warnings.push(w);
            (b, false)
        }
    };
    ctx.warn(&k.warnings);
    if a.json {
        #[derive(Serialize)]
        struct Out<'a> {
            file: String,
            channel: &'a str,
            fs_hz: f64,
            #[serde(flatten)]
            k: &'a envelope::Kurtogram,
            envelope_band: envelope::KurtogramBand,
            envelope_band_impulsive: bool,
        }
        return output::print_json(
            "signal kurtogram",
            &Out {
                file: path.display().to_string(),
                channel: &sig.meta.name,
                fs_hz: sig.fs_hz,
                k: &k,
                envelope_band: auto_band,
                envelope_band_impulsive: impulsive,
            },
        );
    }
    println!(
        "Fast kurtogram (Antoni 2007) of '{}' ({}), {} levels; kurtosis of the complex envelope",
        sig.meta.name,
        path.display(),
        k.n_levels
    );
    println!(
        "{:>7} {:>15} {:>10} {:>15}",
        "level", "bandwidth (Hz)", "max K", "at (Hz)"
    );
    for (r, l) in k.levels.iter().enumerate() {
        let b = k.bands[r]
            .iter()
            .max_by(|p, q| p.kurtosis.total_cmp(&q.kurtosis))
            .expect("bands");
        println!(
            "{:>7.2} {:>15.2} {:>10.4} {:>15.1}",
            l, k.bandwidth_hz[r], b.kurtosis, b.center_hz
        );
    }
    let b = k.best;
    println!(
        "best band: {:.1} .. {:.1} Hz (centre {:.1} Hz, level {:.2}), kurtosis {:.4}",
        b.low_hz, b.high_hz, b.center_hz, b.level, b.kurtosis
    );
    println!(
        "envelope --band auto: {:.1} .. {:.1} Hz (level {:.2}, kurtosis {:.4}){}",
        auto_band.low_hz,
        auto_band.high_hz,
        auto_band.level,
        auto_band.kurtosis,
        if impulsive {
            ""
        } else {
            ", the whole band: no band is impulsive beyond the Gaussian-noise threshold"
        }
    );
    Ok(())
}

// ---- cwt -----------------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct CwtArgs {
    #[command(flatten)]
    pub input: Input,
    /// Frequency range LOW..HIGH (default fs/512 .. fs/4)
    #[arg(long)]
    pub frequencies: Option<String>,
    /// Frequencies per octave
    #[arg(long, default_value_t = 12)]
    pub voices: usize,
    /// Morlet bandwidth parameter B (cmorB-C)
    #[arg(long, default_value_t = 2.0)]
    pub bandwidth: f64,
    /// Morlet centre frequency C (cmorB-C)
    #[arg(long, default_value_t = 1.0)]
    pub center: f64,
    /// Normalisation: amplitude (a tone reads its 0-pk amplitude) or l2 (PyWavelets)
    #[arg(long, default_value = "amplitude")]
    pub normalisation: String,
    /// Time range to analyse, e.g. 0s..2s (default: the whole record)
    #[arg(long)]
    pub time: Option<String>,
    /// Columns of the output scalogram at most (the time axis is decimated to this)
    #[arg(long, default_value_t = 1000)]
    pub columns: usize,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the scalogram plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn seconds(flag: &str, s: &str) -> Result<f64, Failure> {
    units::parse(s, Quantity::Time).map_err(|e| anyhow!("{flag}: {e}").into())
}

fn cwt_cmd(a: CwtArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let (i0, i1) = match &a.time {
        Some(t) => {
            let (t0, t1) = range("--time", t, "0s..2s", seconds)?;
            let i0 = (((t0 - sig.t0_s) * sig.fs_hz).ceil().max(0.0) as usize).min(sig.len());
            let i1 = (((t1 - sig.t0_s) * sig.fs_hz).floor() as usize + 1).min(sig.len());
            if i1 <= i0 + 4 {
                return Err(
                    anyhow!("--time: '{t}' holds fewer than 4 samples of the record").into(),
                );
            }
            (i0, i1)
        }
        None => (0, sig.len()),
    };
    let (f0, f1) = match &a.frequencies {
        Some(f) => range("--frequencies", f, "10Hz..1kHz", hz)?,
        None => (sig.fs_hz / 512.0, sig.fs_hz / 4.0),
    };
    let freqs = cwt::log_frequencies(f0, f1, a.voices)?;
    let n = i1 - i0;
    let o = CwtOptions {
        wavelet: Morlet {
            bandwidth: a.bandwidth,
            center: a.center,
        },
        frequencies_hz: freqs,
        normalisation: Normalisation::parse(&a.normalisation)
            .map_err(|e| anyhow!("--normalisation: {e}"))?,
        time_step: n.div_ceil(a.columns.max(1)).max(1),
        complex: false,
        remove_mean: true,
    };
    let w = cwt::cwt(
        &sig.samples[i0..i1],
        sig.fs_hz,
        sig.time(i0),
        &sig.meta.unit.symbol,
        &o,
    )?;
    if let Some(p) = &a.plot {
        let title = format!("Scalogram (Morlet): {} ({})", sig.meta.name, path.display());
        output::write_chart(
            p,
            &rotorlab_report::signal_ext::scalogram_chart(&w, &title, true),
        )?;
    }
    ctx.warn(&w.warnings);
    let ridge = w.ridge();
    if a.json {
        #[derive(Serialize)]
        struct Out<'a> {
            file: String,
            channel: &'a str,
            fs_hz: f64,
            #[serde(flatten)]
            w: &'a cwt::Cwt,
            ridge: &'a [cwt::RidgePoint],
        }
        return output::print_json(
            "signal cwt",
            &Out {
                file: path.display().to_string(),
                channel: &sig.meta.name,
                fs_hz: sig.fs_hz,
                w: &w,
                ridge: &ridge,
            },
        );
    }
    println!(
        "CWT (complex Morlet B = {}, C = {}) of '{}' ({}): {} frequencies {:.3} .. {:.3} Hz, {} columns, {} normalisation",
        a.bandwidth,
        a.center,
        sig.meta.name,
        path.display(),
        w.frequency_hz.len(),
        f0,
        w.frequency_hz.last().copied().unwrap_or(f1),
        w.time_s.len(),
        a.normalisation
    );
    println!("ridge (largest |W| per time, outside the cone of influence), 10 samples:");
    println!(
        "{:>12} {:>14} {:>16}",
        "time (s)",
        "frequency (Hz)",
        format!("|W| ({})", w.units)
    );
    let inside: Vec<&cwt::RidgePoint> = ridge.iter().filter(|p| !p.in_coi).collect();
    let step = inside.len().div_ceil(10).max(1);
    for p in inside.iter().step_by(step) {
        println!(
            "{:>12.4} {:>14.4} {:>16.6}",
            p.time_s, p.frequency_hz, p.magnitude
        );
    }
    Ok(())
}

// ---- poincaré ------------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct PoincareArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub speed: SpeedRef,
    /// Shaft angle of the section after each keyphasor mark
    #[arg(long, default_value = "0deg")]
    pub phase: String,
    /// Longest period (revolutions) tested
    #[arg(long, default_value_t = 8)]
    pub max_period: usize,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the Poincaré section plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Write the phase plane (x against dx/dt) with the section points
    #[arg(long)]
    pub phase_plane: Option<PathBuf>,
}

fn poincare_cmd(a: PoincareArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, ch) = split_input(&a.input.input);
    let (x, y) = match ch.as_deref().and_then(|c| c.split_once(',')) {
        Some((ca, cb)) => {
            let x = read_channel(&a.input, &path, Some(ca.trim()), ctx)?;
            let y = read_channel(&a.input, &path, Some(cb.trim()), ctx)?;
            (x, Some(y))
        }
        None => (read_channel(&a.input, &path, ch.as_deref(), ctx)?, None),
    };
    let (model, angle_warnings) = angle_model(&a.speed, &a.input, &path, &x, ctx)?;
    let mut p = nonlinear::poincare(
        &x,
        y.as_ref(),
        &model,
        deg("--phase", &a.phase)?,
        a.max_period,
    )?;
    if let Some(f) = &a.plot {
        let title = format!("Poincaré section: {} ({})", x.meta.name, path.display());
        output::write_chart(f, &rotorlab_report::signal_ext::poincare_chart(&p, &title))?;
    }
    if let Some(f) = &a.phase_plane {
        let step = x.len().div_ceil(20_000).max(1);
        let pp = nonlinear::phase_plane(&x, step)?;
        let title = format!("Phase plane: {} ({})", x.meta.name, path.display());
        let section = if y.is_none() { Some(&p) } else { None };
        output::write_chart(
            f,
            &rotorlab_report::signal_ext::phase_plane_chart(&pp, section, &title),
        )?;
    }
    ctx.warn(&p.warnings);
    p.warnings.splice(0..0, angle_warnings);
    if a.json {
        return output::print_json("signal poincare", &p);
    }
    println!(
        "Poincaré section of '{}' ({}) at {}° after the keyphasor: {} points",
        x.meta.name,
        path.display(),
        p.phase_deg,
        p.points.len()
    );
    println!("coordinates: {} / {}", p.x_label, p.y_label);
    match p.period {
        Some(1) => println!("period 1: synchronous (1X and harmonics) motion"),
        Some(k) => {
            println!("period {k}: a 1/{k} subharmonic (the points return every {k} revolutions)")
        }
        None => println!(
            "no period up to {} revolutions: quasi-periodic, chaotic or noisy motion",
            a.max_period
        ),
    }
    println!(
        "median return distance per period (relative; tolerance {:.4} = {} + {:.4} for one sample of keyphasor timing):",
        p.period_tolerance,
        nonlinear::PERIOD_TOLERANCE,
        p.period_tolerance - nonlinear::PERIOD_TOLERANCE
    );
    for (k, d) in p.return_distance.iter().enumerate() {
        println!("  {:>2} rev: {:.4}", k + 1, d);
    }
    Ok(())
}

// ---- chaos ---------------------------------------------------------------------------------

#[derive(clap::Args)]
pub struct ChaosArgs {
    #[command(flatten)]
    pub input: Input,
    /// Embedding delay: auto (first minimum of the mutual information, else the 1/e time of
    /// the autocorrelation), a number of samples, or a time (e.g. 2ms)
    #[arg(long, default_value = "auto")]
    pub delay: String,
    /// Embedding dimension: auto (false nearest neighbours) or a number
    #[arg(long, default_value = "auto")]
    pub dimension: String,
    /// Theiler window: auto (the mean period) or samples
    #[arg(long, default_value = "auto")]
    pub theiler: String,
    /// Use at most this many samples (from the start)
    #[arg(long, default_value_t = 20_000)]
    pub max_samples: usize,
    /// Points of the correlation sum at most
    #[arg(long, default_value_t = 4000)]
    pub max_points: usize,
    /// Steps of the divergence curve (default max(40, 3 × the Theiler window))
    #[arg(long)]
    pub steps: Option<usize>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the correlation-sum and divergence plots: FILE gives FILE-correlation.svg and
    /// FILE-divergence.svg (or .png)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct ChaosOut<'a> {
    file: String,
    channel: &'a str,
    fs_hz: f64,
    n_samples: usize,
    delay_samples: usize,
    delay_s: f64,
    delay_method: &'static str,
    mutual_information: Vec<f64>,
    dimension: usize,
    dimension_method: &'static str,
    fnn: Option<nonlinear::Fnn>,
    theiler_samples: usize,
    correlation_dimension: Option<nonlinear::CorrelationDimension>,
    lyapunov_exponent_per_s: Option<f64>,
    lyapunov: Option<nonlinear::Lyapunov>,
    warnings: Vec<Warning>,
}

fn chaos_cmd(a: ChaosArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let x = &sig.samples[..sig.len().min(a.max_samples.max(100))];
    let mut warnings = Vec::new();
    if sig.len() > x.len() {
        warnings.push(Warning::new(
            "samples_limited",
            format!(
                "the first {} of {} samples are used (--max-samples)",
                x.len(),
                sig.len()
            ),
        ));
    }
    let mi = nonlinear::mutual_information(x, 200.min(x.len() / 10), 16);
    let (delay, delay_method) = match a.delay.trim() {
        "auto" => match nonlinear::first_minimum_smoothed(&mi, 2) {
            Some(k) => (
                k,
                "first minimum of the mutual information (5-lag moving average)",
            ),
            None => match nonlinear::delay_from_autocorrelation(x, x.len() / 10, (-1.0f64).exp()) {
                Some(k) => (k, "autocorrelation 1/e"),
                None => {
                    return Err(anyhow!(
                        "--delay auto: neither the mutual information nor the autocorrelation gives a delay; give --delay"
                    )
                    .into());
                }
            },
        },
        t => match t.parse::<usize>() {
            Ok(k) if k > 0 => (k, "given"),
            _ => {
                let s = seconds("--delay", t)?;
                (((s * sig.fs_hz).round() as usize).max(1), "given")
            }
        },
    };
    let theiler = match a.theiler.trim() {
        "auto" => nonlinear::mean_period(x),
        t => t
            .parse::<usize>()
            .map_err(|_| anyhow!("--theiler: '{t}' is not auto or a number of samples"))?,
    };
    let (dimension, dimension_method, fnn) = match a.dimension.trim() {
        "auto" => {
            let f = nonlinear::false_nearest_neighbours(
                x,
                delay,
                &FnnOptions {
                    theiler,
                    ..FnnOptions::default()
                },
            )?;
            match f.dimension {
                Some(m) => (m, "false nearest neighbours", Some(f)),
                None => {
                    warnings.push(Warning::new(
                        "fnn_no_dimension",
                        format!(
                            "false nearest neighbours stay above 1 % up to dimension {}: the series may be noise; dimension {} is used",
                            f.dimensions.last().copied().unwrap_or(0),
                            f.dimensions.last().copied().unwrap_or(1)
                        ),
                    ));
                    (
                        f.dimensions.last().copied().unwrap_or(1),
                        "false nearest neighbours (not converged)",
                        Some(f),
                    )
                }
            }
        }
        t => (
            t.parse::<usize>()
                .ok()
                .filter(|m| *m > 0)
                .ok_or_else(|| anyhow!("--dimension: '{t}' is not auto or a positive number"))?,
            "given",
            None,
        ),
    };
    let e = Embedding { dimension, delay };
    let cd = match nonlinear::correlation_dimension(
        x,
        &CorrelationOptions {
            theiler,
            max_points: a.max_points,
            ..CorrelationOptions::new(e)
        },
    ) {
        Ok(c) => {
            warnings.extend(c.warnings.iter().cloned());
            Some(c)
        }
        Err(err) => {
            warnings.push(Warning::new("no_correlation_dimension", err.to_string()));
            None
        }
    };
    let ly = match nonlinear::largest_lyapunov(
        x,
        &LyapunovOptions {
            theiler: Some(theiler),
            steps: a.steps,
            ..LyapunovOptions::new(e, 1.0 / sig.fs_hz)
        },
    ) {
        Ok(l) => {
            warnings.extend(l.warnings.iter().cloned());
            Some(l)
        }
        Err(err) => {
            warnings.push(Warning::new("no_lyapunov", err.to_string()));
            None
        }
    };
    if let Some(p) = &a.plot {
        let stem = p.with_extension("");
        let ext = p
            .extension()
            .map(|e| e.to_string_lossy().into_owned())
            .unwrap_or_else(|| "svg".into());
        if let Some(c) = &cd {
            let f = PathBuf::from(format!("{}-correlation.{ext}", stem.display()));
            let title = format!("Correlation sum: {} ({})", sig.meta.name, path.display());
            output::write_chart(
                &f,
                &rotorlab_report::signal_ext::correlation_chart(c, &title),
            )?;
        }
        if let Some(l) = &ly {
            let f = PathBuf::from(format!("{}-divergence.{ext}", stem.display()));
            let title = format!(
                "Divergence of neighbours: {} ({})",
                sig.meta.name,
                path.display()
            );
            output::write_chart(
                &f,
                &rotorlab_report::signal_ext::divergence_chart(l, "s", &title),
            )?;
        }
    }
    let out = ChaosOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        fs_hz: sig.fs_hz,
        n_samples: x.len(),
        delay_samples: delay,
        delay_s: delay as f64 / sig.fs_hz,
        delay_method,
        mutual_information: mi,
        dimension,
        dimension_method,
        fnn,
        theiler_samples: theiler,
        lyapunov_exponent_per_s: ly.as_ref().and_then(|l| l.exponent),
        correlation_dimension: cd,
        lyapunov: ly,
        warnings,
    };
    ctx.warn(&out.warnings);
    if a.json {
        return output::print_json("signal chaos", &out);
    }
    println!(
        "Chaos diagnostics of '{}' ({}): {} samples at {} Hz",
        out.channel, out.file, out.n_samples, out.fs_hz
    );
    println!(
        "delay {} samples ({:.6} s, {}), dimension {} ({}), Theiler window {} samples",
        out.delay_samples,
        out.delay_s,
        out.delay_method,
        out.dimension,
        out.dimension_method,
        out.theiler_samples
    );
    if let Some(f) = &out.fnn {
        let s: Vec<String> = f
            .dimensions
            .iter()
            .zip(&f.false_fraction)
            .map(|(m, v)| format!("m={m}: {:.1} %", 100.0 * v))
            .collect();
        println!("false nearest neighbours: {}", s.join(", "));
    }
    match &out.correlation_dimension {
        Some(c) => println!(
            "correlation dimension D2 = {:.3} (fit {:.4e} .. {:.4e}, local slope spread {:.3}, {} points)",
            c.dimension, c.fit_range.0, c.fit_range.1, c.slope_spread, c.n_points
        ),
        None => println!("correlation dimension: not determined (see the warnings)"),
    }
    match &out.lyapunov {
        Some(nonlinear::Lyapunov {
            exponent: Some(e),
            fit_steps,
            ..
        }) => println!(
            "largest Lyapunov exponent λ1 = {:.4} 1/s ({:.4} per sample; fit over steps {} .. {}){}",
            e,
            e / sig.fs_hz,
            fit_steps.0,
            fit_steps.1,
            if *e > 0.0 {
                ": positive, sensitive dependence (chaos) if the series is not noise"
            } else {
                ""
            }
        ),
        Some(l) => println!(
            "largest Lyapunov exponent: not estimated, no exponential divergence (regular motion, λ1 = 0; the curve's slope over steps {} .. {} is {:.4} 1/s)",
            l.fit_steps.0, l.fit_steps.1, l.fit_slope
        ),
        None => println!("largest Lyapunov exponent: not determined (see the warnings)"),
    }
    Ok(())
}
