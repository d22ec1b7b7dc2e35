//! `signal order-track`, `signal bode`, `signal cascade`.

use super::{Input, SpeedRef, amplitude, angle_model, hz, load, meta_line, overlap, rpm};
use crate::Failure;
use crate::output::{self, Context};
use anyhow::anyhow;
use rotorlab_signal::order::{self, OrderPoint, OrderTrack, OrderTrackOptions};
use rotorlab_signal::spectrum::{Correction, SpectrumOptions};
use rotorlab_signal::window::Window;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct OrderArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub speed: SpeedRef,
    /// Orders to track, e.g. 1,2 or 0.5,1,2
    #[arg(long, default_value = "1,2", value_delimiter = ',')]
    pub orders: Vec<f64>,
    /// Angle samples per revolution of the resampled signal
    #[arg(long, default_value_t = 64)]
    pub samples_per_rev: usize,
    /// Revolutions per vector
    #[arg(long, default_value_t = 1)]
    pub revs_per_block: usize,
    /// Amplitude convention: 0-pk, pk-pk or rms
    #[arg(long, default_value = "0-pk")]
    pub amplitude: String,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Print the points as CSV
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// Write amplitude and phase against speed (SVG/PNG)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(clap::Args)]
pub struct BodeArgs {
    #[command(flatten)]
    pub track: OrderArgs,
    /// Speed step of the Bode/polar points (vectors of the revolutions in a step are averaged)
    #[arg(long, default_value = "50rpm")]
    pub step: String,
    /// Write the polar plot (SVG/PNG)
    #[arg(long)]
    pub polar: Option<PathBuf>,
}

#[derive(Serialize)]
struct TrackOut<'a> {
    file: String,
    channel: &'a str,
    channel_meta: &'a rotorlab_signal::ChannelMeta,
    fs_hz: f64,
    units: &'a str,
    amplitude_convention: &'static str,
    phase_convention: &'static str,
    phase_referenced: bool,
    orders: &'a [f64],
    speed_step_rpm: Option<f64>,
    points: &'a [OrderPoint],
    warnings: &'a [rotorlab_core::Warning],
}

const PHASE: &str = "lag from the keyphasor to the next positive peak of the nX component, degrees of the nX cycle, 0-360";

fn track(
    a: &OrderArgs,
    ctx: &Context,
) -> Result<(PathBuf, rotorlab_signal::Signal, OrderTrack), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let (model, angle_warnings) = angle_model(&a.speed, &a.input, &path, &sig, ctx)?;
    let o = OrderTrackOptions {
        orders: a.orders.clone(),
        samples_per_rev: a.samples_per_rev,
        revs_per_block: a.revs_per_block,
        convention: amplitude(&a.amplitude)?,
    };
    let mut t = order::order_track(&sig, &model, &o)?;
    ctx.warn(&t.warnings);
    t.warnings.splice(0..0, angle_warnings);
    Ok((path, sig, t))
}

fn print(
    a: &OrderArgs,
    command: &str,
    path: &std::path::Path,
    sig: &rotorlab_signal::Signal,
    t: &OrderTrack,
    points: &[OrderPoint],
    step: Option<f64>,
) -> Result<(), Failure> {
    let out = TrackOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        fs_hz: sig.fs_hz,
        units: &t.units,
        amplitude_convention: t.amplitude_convention.label(),
        phase_convention: PHASE,
        phase_referenced: t.phase_referenced,
        orders: &t.orders,
        speed_step_rpm: step,
        points,
        warnings: &t.warnings,
    };
    if let Some(p) = &a.plot {
        let title = format!("nX vectors: {} ({})", sig.meta.name, path.display());
        output::write_figure(
            p,
            &rotorlab_report::signal::bode_figure(
                &title,
                points,
                &t.orders,
                &t.units,
                t.amplitude_convention,
            ),
        )?;
    }
    if a.json {
        return output::print_json(command, &out);
    }
    let unit = format!("{} {}", t.units, t.amplitude_convention.label());
    if a.csv {
        let mut h = vec![
            "time_s".to_string(),
            "speed_rpm".into(),
            "revolutions".into(),
        ];
        for o in &t.orders {
            h.push(format!("amplitude_{o}x ({unit})"));
            h.push(format!("phase_lag_{o}x_deg"));
        }
        println!("{}", h.join(","));
        for p in points {
            let mut r = vec![
                p.time_s.to_string(),
                p.speed_rpm.to_string(),
                p.revolutions.to_string(),
            ];
            for v in &p.vectors {
                r.push(v.amplitude.to_string());
                r.push(v.phase_lag_deg.to_string());
            }
            println!("{}", r.join(","));
        }
        return Ok(());
    }
    println!(
        "nX vectors of '{}' ({}), {} points{}; amplitude {unit}; phase lag (deg) {}",
        sig.meta.name,
        path.display(),
        points.len(),
        step.map(|s| format!(" per {s} rpm step"))
            .unwrap_or_else(|| " per block of revolutions".into()),
        if t.phase_referenced {
            "from the keyphasor"
        } else {
            "relative (no keyphasor)"
        }
    );
    if let Some(m) = meta_line(&sig.meta) {
        println!("{m}");
    }
    let mut h = format!("{:>10} {:>10} {:>5}", "time (s)", "speed (rpm)", "revs");
    for o in &t.orders {
        h += &format!(" {:>12} {:>9}", format!("{o}X amp"), format!("{o}X lag"));
    }
    println!("{h}");
    for p in points {
        let mut r = format!(
            "{:>10.4} {:>11.1} {:>5}",
            p.time_s, p.speed_rpm, p.revolutions
        );
        for v in &p.vectors {
            r += &format!(" {:>12.6} {:>9.2}", v.amplitude, v.phase_lag_deg);
        }
        println!("{r}");
    }
    Ok(())
}

pub fn order_track(a: OrderArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig, t) = track(&a, ctx)?;
    print(&a, "signal order-track", &path, &sig, &t, &t.points, None)
}

pub fn bode(a: BodeArgs, ctx: &Context) -> Result<(), Failure> {
    let step = rpm("--step", &a.step)?;
    let (path, sig, t) = track(&a.track, ctx)?;
    let pts = t.per_speed_step(step)?;
    if let Some(p) = &a.polar {
        let title = format!("Polar: {} ({})", sig.meta.name, path.display());
        output::write_chart(
            p,
            &rotorlab_report::signal::polar_chart(
                &title,
                &pts,
                &t.orders,
                &t.units,
                t.amplitude_convention,
            ),
        )?;
    }
    print(&a.track, "signal bode", &path, &sig, &t, &pts, Some(step))
}

#[derive(clap::Args)]
pub struct CascadeArgs {
    #[command(flatten)]
    pub input: Input,
    #[command(flatten)]
    pub speed: SpeedRef,
    /// Frame length of each spectrum
    #[arg(long, default_value_t = 4096)]
    pub nfft: usize,
    /// Overlap of the frames: 50% or 0.5
    #[arg(long, default_value = "50%")]
    pub overlap: String,
    /// Window
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Amplitude convention: 0-pk, pk-pk or rms
    #[arg(long, default_value = "0-pk")]
    pub amplitude: String,
    /// Highest frequency in the output (default fs/2)
    #[arg(long)]
    pub max_frequency: Option<String>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the cascade (with a speed reference) or spectrogram plot (a heat map)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct CascadeRowOut<'a> {
    time_s: f64,
    speed_rpm: Option<f64>,
    amplitude: &'a [f64],
}

#[derive(Serialize)]
struct CascadeOut<'a> {
    file: String,
    channel: &'a str,
    channel_meta: &'a rotorlab_signal::ChannelMeta,
    fs_hz: f64,
    kind: &'static str,
    units: &'a str,
    amplitude_convention: &'static str,
    window: &'static str,
    nfft: usize,
    resolution_hz: f64,
    frequency_hz: &'a [f64],
    rows: Vec<CascadeRowOut<'a>>,
    warnings: Vec<rotorlab_core::Warning>,
}

pub fn cascade(a: CascadeArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let (model, warnings) = if a.speed.given() {
        let (m, w) = angle_model(&a.speed, &a.input, &path, &sig, ctx)?;
        (Some(m), w)
    } else {
        (None, Vec::new())
    };
    let o = SpectrumOptions {
        window: Window::parse(&a.window).map_err(|e| anyhow!("--window: {e}"))?,
        nfft: a.nfft,
        overlap: overlap(&a.overlap)?,
        correction: Correction::Amplitude,
        convention: amplitude(&a.amplitude)?,
        ..Default::default()
    };
    let c = order::cascade(&sig, &o, model.as_ref())?;
    let fmax = match &a.max_frequency {
        Some(f) => hz("--max-frequency", f)?,
        None => sig.fs_hz / 2.0,
    };
    let m = c.frequency_hz.iter().take_while(|f| **f <= fmax).count();
    let kind = if model.is_some() {
        "cascade"
    } else {
        "spectrogram"
    };
    if let Some(p) = &a.plot {
        let title = format!(
            "{}: {} ({})",
            if model.is_some() {
                "Cascade"
            } else {
                "Spectrogram"
            },
            sig.meta.name,
            path.display()
        );
        output::write_chart(
            p,
            &rotorlab_report::signal::cascade_heatmap_chart(&title, &c, fmax),
        )?;
    }
    let out = CascadeOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        fs_hz: sig.fs_hz,
        kind,
        units: &c.units,
        amplitude_convention: c.amplitude_convention.label(),
        window: o.window.name(),
        nfft: c.nfft,
        resolution_hz: c.resolution_hz,
        frequency_hz: &c.frequency_hz[..m],
        rows: c
            .rows
            .iter()
            .map(|r| CascadeRowOut {
                time_s: r.time_s,
                speed_rpm: r.speed_rpm,
                amplitude: &r.amplitude[..m],
            })
            .collect(),
        warnings,
    };
    if a.json {
        return output::print_json("signal cascade", &out);
    }
    println!(
        "{} of '{}' ({}): {} spectra of {} lines ({:.4} Hz), {} window; largest line per row ({} {}):",
        kind,
        out.channel,
        out.file,
        out.rows.len(),
        m,
        out.resolution_hz,
        out.window,
        out.units,
        out.amplitude_convention
    );
    if let Some(m) = meta_line(&sig.meta) {
        println!("{m}");
    }
    println!(
        "{:>10} {:>11} {:>14} {:>14}",
        "time (s)", "speed (rpm)", "peak (Hz)", "amplitude"
    );
    for r in &out.rows {
        let k = (1..m)
            .max_by(|&i, &j| r.amplitude[i].total_cmp(&r.amplitude[j]))
            .unwrap_or(0);
        println!(
            "{:>10.4} {:>11} {:>14.4} {:>14.6}",
            r.time_s,
            r.speed_rpm
                .map(|s| format!("{s:.1}"))
                .unwrap_or_else(|| "-".into()),
            out.frequency_hz.get(k).copied().unwrap_or(0.0),
            r.amplitude.get(k).copied().unwrap_or(0.0)
        );
    }
    Ok(())
}
