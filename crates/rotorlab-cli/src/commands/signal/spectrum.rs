//! `signal spectrum`, `signal psd`.

use super::{Input, amplitude, hz, hz_range, load, meta_line, overlap, rpm};
use crate::Failure;
use crate::output::{self, Context};
use anyhow::anyhow;
use rotorlab_signal::spectrum::{
    self, Averaging, Correction, Detrend, Marker, SpectrumOptions, WelchOptions,
};
use rotorlab_signal::units::{Overall, overall};
use rotorlab_signal::window::Window;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct SpectrumArgs {
    #[command(flatten)]
    pub input: Input,
    /// Window: hann, flat-top (HFT95), rectangular, hamming, blackman-harris, flat-top-scipy
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Number of lines from 0 to fs/2 (frame length 2 × lines); default 4096
    #[arg(long, conflicts_with = "nfft")]
    pub lines: Option<usize>,
    /// Frame length (FFT size), instead of --lines
    #[arg(long)]
    pub nfft: Option<usize>,
    /// Overlap of the averaged frames: 50% or 0.5
    #[arg(long, default_value = "50%")]
    pub overlap: String,
    /// Averaging: linear, exponential:N (N frames), peak-hold
    #[arg(long, default_value = "linear")]
    pub averaging: String,
    /// Window correction: amplitude (tones read their amplitude) or energy (broadband levels)
    #[arg(long, default_value = "amplitude")]
    pub correction: String,
    /// Amplitude convention of the lines: 0-pk, pk-pk or rms
    #[arg(long, default_value = "0-pk")]
    pub amplitude: String,
    /// Number of peaks to report (largest first)
    #[arg(long, default_value_t = 10)]
    pub peaks: usize,
    /// Harmonic markers at n × SPEED: SPEED[:COUNT], e.g. 1797rpm:5, 29.95Hz, or file (the RPM
    /// stored in the file)
    #[arg(long)]
    pub harmonics: Option<String>,
    /// Sideband markers FC:FM[:COUNT], e.g. 1kHz:29.95Hz:3
    #[arg(long)]
    pub sidebands: Option<String>,
    /// Overall RMS in a band LOW..HIGH, e.g. 10Hz..1kHz
    #[arg(long)]
    pub band: Option<String>,
    /// Highest frequency in the output arrays, table and plot (default fs/2)
    #[arg(long)]
    pub max_frequency: Option<String>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Print frequency_hz,amplitude as CSV
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// Write the spectrum plot (SVG, or PNG by extension)
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct PeakOut {
    frequency_hz: f64,
    frequency_cpm: f64,
    amplitude: f64,
}

#[derive(Serialize)]
struct BandOut {
    low_hz: f64,
    high_hz: f64,
    rms: f64,
}

#[derive(Serialize)]
struct SpectrumOut<'a> {
    file: String,
    channel: &'a str,
    channel_meta: &'a rotorlab_signal::ChannelMeta,
    fs_hz: f64,
    n_samples: usize,
    file_rpm: Option<f64>,
    units: &'a str,
    amplitude_convention: &'static str,
    window: &'static str,
    correction: Correction,
    averaging: Averaging,
    nfft: usize,
    lines: usize,
    resolution_hz: f64,
    enbw_hz: f64,
    n_averages: usize,
    overlap: f64,
    /// time-domain levels of the whole record
    overall: Overall,
    frequency_hz: &'a [f64],
    amplitude: &'a [f64],
    peaks: Vec<PeakOut>,
    harmonics: Vec<Marker>,
    sidebands: Vec<Marker>,
    band: Option<BandOut>,
    warnings: Vec<rotorlab_core::Warning>,
}

fn frames(sig_len: usize, lines: Option<usize>, nfft: Option<usize>) -> Result<usize, Failure> {
    let n = match (lines, nfft) {
        (Some(l), _) => 2 * l,
        (None, Some(n)) => n,
        (None, None) => 8192.min(sig_len),
    };
    if n < 4 {
        return Err(anyhow!("--lines/--nfft: a frame of {n} samples is too short").into());
    }
    Ok(n)
}

pub fn spectrum(a: SpectrumArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let nfft = frames(sig.len(), a.lines, a.nfft)?;
    let o = SpectrumOptions {
        window: Window::parse(&a.window).map_err(|e| anyhow!("--window: {e}"))?,
        nfft,
        overlap: overlap(&a.overlap)?,
        averaging: Averaging::parse(&a.averaging).map_err(|e| anyhow!("--averaging: {e}"))?,
        correction: Correction::parse(&a.correction).map_err(|e| anyhow!("--correction: {e}"))?,
        convention: amplitude(&a.amplitude)?,
        remove_mean: false,
    };
    let s = spectrum::amplitude_spectrum(&sig.samples, sig.fs_hz, &sig.meta.unit.symbol, &o)?;
    let fmax = match &a.max_frequency {
        Some(f) => hz("--max-frequency", f)?,
        None => sig.fs_hz / 2.0,
    };
    let m = s.frequency_hz.iter().take_while(|f| **f <= fmax).count();
    let peaks: Vec<_> = s
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz <= fmax)
        .take(a.peaks)
        .collect();
    let mut warnings = sig.warnings.clone();
    if a.lines.is_none() && a.nfft.is_none() && sig.len() < 8192 {
        // QA: the shorter frame was used without a word
        warnings.push(rotorlab_core::Warning::new(
            "single_frame",
            format!(
                "the record ({} samples) is shorter than the default frame of 8192: one frame of the whole record, {:.4} Hz lines, no averaging (give --nfft for shorter, averaged frames)",
                sig.len(),
                s.resolution_hz
            ),
        ));
    }
    let harmonics = match &a.harmonics {
        None => Vec::new(),
        Some(h) => {
            let (sp, count) = match h.rsplit_once(':') {
                Some((s, c)) if c.parse::<usize>().is_ok() => (s, c.parse::<usize>().unwrap_or(5)),
                _ => (h.as_str(), 5),
            };
            let f0 = if sp.eq_ignore_ascii_case("file") {
                sig.meta.file_rpm.ok_or_else(|| {
                    anyhow!(
                        "--harmonics file: the file stores no RPM; give the speed, e.g. 1797rpm"
                    )
                })? / 60.0
            } else {
                rpm("--harmonics", sp)? / 60.0
            };
            s.harmonics(f0, count, 3)
        }
    };
    let sidebands = match &a.sidebands {
        None => Vec::new(),
        Some(t) => {
            let p: Vec<&str> = t.split(':').collect();
            if p.len() < 2 || p.len() > 3 {
                return Err(anyhow!(
                    "--sidebands: '{t}' is not FC:FM[:COUNT], e.g. 1kHz:29.95Hz:3"
                )
                .into());
            }
            let count = match p.get(2) {
                Some(c) => c
                    .parse::<usize>()
                    .map_err(|_| anyhow!("--sidebands: count '{c}' is not a whole number"))?,
                None => 3,
            };
            let (fc, fm) = (hz("--sidebands", p[0])?, hz("--sidebands", p[1])?);
            if !(fc > 0.0 && fm > 0.0) {
                return Err(anyhow!(
                    "--sidebands: the carrier ({fc} Hz) and the spacing ({fm} Hz) in '{t}' must both be above 0 Hz"
                )
                .into());
            }
            let (m, w) = s.sidebands_checked(fc, fm, count, 3);
            warnings.extend(w);
            m
        }
    };
    let band = match &a.band {
        None => None,
        Some(b) => {
            let (lo, mut hi) = hz_range("--band", b)?;
            let nyquist = s.frequency_hz.last().copied().unwrap_or(0.0);
            if lo >= nyquist {
                return Err(anyhow!(
                    "--band: its low edge {lo} Hz is at or above the spectrum's highest frequency {nyquist} Hz (half the sample rate)"
                )
                .into());
            }
            if hi > nyquist {
                warnings.push(rotorlab_core::Warning::new(
                    "band_clipped",
                    format!(
                        "--band: its high edge {hi} Hz is above the spectrum's highest frequency {nyquist} Hz (half the sample rate); the band ends there"
                    ),
                ));
                hi = nyquist;
            }
            Some(BandOut {
                low_hz: lo,
                high_hz: hi,
                rms: s.band_rms(lo, hi)?,
            })
        }
    };
    if s.n_averages == 1 && o.averaging != Averaging::Linear {
        warnings.push(rotorlab_core::Warning::new(
            "single_frame",
            "only one frame fits in the record: averaging has no effect",
        ));
    }
    let out = SpectrumOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        fs_hz: sig.fs_hz,
        n_samples: sig.len(),
        file_rpm: sig.meta.file_rpm,
        units: &s.units,
        amplitude_convention: s.amplitude_convention.label(),
        window: s.window.name(),
        correction: s.correction,
        averaging: s.averaging,
        nfft: s.nfft,
        lines: s.nfft / 2,
        resolution_hz: s.resolution_hz,
        enbw_hz: s.enbw_hz,
        n_averages: s.n_averages,
        overlap: s.overlap,
        overall: overall(&sig.samples),
        frequency_hz: &s.frequency_hz[..m],
        amplitude: &s.amplitude[..m],
        peaks: peaks
            .iter()
            .map(|p| PeakOut {
                frequency_hz: p.frequency_hz,
                frequency_cpm: p.frequency_hz * 60.0,
                amplitude: p.amplitude,
            })
            .collect(),
        harmonics,
        sidebands,
        band,
        warnings,
    };
    if let Some(p) = &a.plot {
        let title = format!("Spectrum: {} ({})", sig.meta.name, path.display());
        output::write_chart(
            p,
            &rotorlab_report::signal::spectrum_chart(&title, &s, &peaks, fmax),
        )?;
    }
    ctx.warn(&out.warnings[sig.warnings.len()..]);
    if a.json {
        return output::print_json("signal spectrum", &out);
    }
    let unit = format!("{} {}", out.units, out.amplitude_convention);
    if a.csv {
        println!("frequency_hz,amplitude ({unit})");
        for (f, v) in out.frequency_hz.iter().zip(out.amplitude) {
            println!("{f},{v}");
        }
        return Ok(());
    }
    println!(
        "Spectrum of '{}' ({}): {} samples at {} Hz{}",
        out.channel,
        out.file,
        out.n_samples,
        out.fs_hz,
        out.file_rpm
            .map(|r| format!(", file speed {r} rpm"))
            .unwrap_or_default()
    );
    if let Some(m) = meta_line(&sig.meta) {
        println!("{m}");
    }
    println!(
        "{} window, {} correction, {} lines of {:.4} Hz (ENBW {:.4} Hz), {} averages ({:?}), {:.0} % overlap",
        out.window,
        match out.correction {
            Correction::Amplitude => "amplitude",
            Correction::Energy => "energy",
        },
        out.lines,
        out.resolution_hz,
        out.enbw_hz,
        out.n_averages,
        out.averaging,
        out.overlap * 100.0
    );
    println!(
        "overall (time domain): {:.6} RMS, {:.6} 0-pk, {:.6} pk-pk, mean {:.6} ({})",
        out.overall.rms, out.overall.zero_peak, out.overall.peak_peak, out.overall.mean, out.units
    );
    println!("peaks (interpolated, largest first):");
    println!(
        "{:>14} {:>12} {:>16}",
        "frequency (Hz)",
        "(cpm)",
        format!("amplitude ({unit})")
    );
    for p in &out.peaks {
        println!(
            "{:>14.4} {:>12.1} {:>16.6}",
            p.frequency_hz, p.frequency_cpm, p.amplitude
        );
    }
    for (name, ms) in [("harmonics", &out.harmonics), ("sidebands", &out.sidebands)] {
        if ms.is_empty() {
            continue;
        }
        println!("{name}:");
        println!(
            "{:>8} {:>14} {:>14} {:>16}",
            "marker",
            "expected (Hz)",
            "found (Hz)",
            format!("amplitude ({unit})")
        );
        for m in ms {
            println!(
                "{:>8} {:>14.4} {:>14.4} {:>16.6}",
                m.label, m.expected_hz, m.frequency_hz, m.amplitude
            );
        }
    }
    if let Some(b) = &out.band {
        println!(
            "band {:.3} .. {:.3} Hz: {:.6} {} RMS",
            b.low_hz, b.high_hz, b.rms, out.units
        );
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct PsdArgs {
    #[command(flatten)]
    pub input: Input,
    /// Window of the segments
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Segment length (default 4096, or the record length if shorter)
    #[arg(long)]
    pub nperseg: Option<usize>,
    /// Overlap of the segments: 50% or 0.5
    #[arg(long, default_value = "50%")]
    pub overlap: String,
    /// Number of peaks to report
    #[arg(long, default_value_t = 10)]
    pub peaks: usize,
    /// Highest frequency in the output (default fs/2)
    #[arg(long)]
    pub max_frequency: Option<String>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Print frequency_hz,psd as CSV
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// Write the PSD plot
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct PsdPeak {
    frequency_hz: f64,
    psd: f64,
}

#[derive(Serialize)]
struct PsdOut<'a> {
    file: String,
    channel: &'a str,
    channel_meta: &'a rotorlab_signal::ChannelMeta,
    fs_hz: f64,
    n_samples: usize,
    units: &'a str,
    amplitude_convention: &'static str,
    window: &'static str,
    nperseg: usize,
    noverlap: usize,
    n_segments: usize,
    resolution_hz: f64,
    enbw_hz: f64,
    frequency_hz: &'a [f64],
    psd: &'a [f64],
    peaks: Vec<PsdPeak>,
    /// RMS from the integral of the PSD over the output range
    rms: f64,
    warnings: &'a [rotorlab_core::Warning],
}

pub fn psd(a: PsdArgs, ctx: &Context) -> Result<(), Failure> {
    let (path, sig) = load(&a.input, ctx)?;
    let n = a.nperseg.unwrap_or_else(|| 4096.min(sig.len()));
    let ov = overlap(&a.overlap)?;
    let o = WelchOptions {
        window: Window::parse(&a.window).map_err(|e| anyhow!("--window: {e}"))?,
        nperseg: n,
        // floor, as scipy's default nperseg // 2 (QA: 1001 samples at 50 % gave 501, not 500);
        // the 1e-9 keeps 0.29 × 100 at 29
        noverlap: ((ov * n as f64 + 1e-9).floor() as usize).min(n.saturating_sub(1)),
        detrend: Detrend::Constant,
    };
    let p = spectrum::welch(&sig.samples, sig.fs_hz, &sig.meta.unit.symbol, &o)?;
    let fmax = match &a.max_frequency {
        Some(f) => hz("--max-frequency", f)?,
        None => sig.fs_hz / 2.0,
    };
    let m = p.frequency_hz.iter().take_while(|f| **f <= fmax).count();
    let mut idx: Vec<usize> = (1..m.saturating_sub(1))
        .filter(|&k| p.psd[k] > p.psd[k - 1] && p.psd[k] >= p.psd[k + 1])
        .collect();
    idx.sort_by(|&i, &j| p.psd[j].total_cmp(&p.psd[i]));
    let rms = (p.psd[..m].iter().sum::<f64>() * p.resolution_hz).sqrt();
    let out = PsdOut {
        file: path.display().to_string(),
        channel: &sig.meta.name,
        channel_meta: &sig.meta,
        fs_hz: sig.fs_hz,
        n_samples: sig.len(),
        units: &p.units,
        amplitude_convention: "RMS",
        window: o.window.name(),
        nperseg: n,
        noverlap: o.noverlap,
        n_segments: p.n_segments,
        resolution_hz: p.resolution_hz,
        enbw_hz: p.enbw_hz,
        frequency_hz: &p.frequency_hz[..m],
        psd: &p.psd[..m],
        peaks: idx
            .iter()
            .take(a.peaks)
            .map(|&k| PsdPeak {
                frequency_hz: p.frequency_hz[k],
                psd: p.psd[k],
            })
            .collect(),
        rms,
        warnings: &sig.warnings,
    };
    if let Some(f) = &a.plot {
        let title = format!("PSD: {} ({})", sig.meta.name, path.display());
        output::write_chart(f, &rotorlab_report::signal::psd_chart(&title, &p, fmax))?;
    }
    if a.json {
        return output::print_json("signal psd", &out);
    }
    if a.csv {
        println!("frequency_hz,psd ({})", out.units);
        for (f, v) in out.frequency_hz.iter().zip(out.psd) {
            println!("{f},{v}");
        }
        return Ok(());
    }
    println!(
        "PSD (Welch) of '{}' ({}): {} samples at {} Hz; {} window, {} segments of {} ({} overlap), resolution {:.4} Hz",
        out.channel,
        out.file,
        out.n_samples,
        out.fs_hz,
        out.window,
        out.n_segments,
        n,
        o.noverlap,
        out.resolution_hz
    );
    if let Some(m) = meta_line(&sig.meta) {
        println!("{m}");
    }
    println!(
        "RMS over 0 .. {fmax:.1} Hz from the PSD: {:.6} {}",
        rms, sig.meta.unit.symbol
    );
    println!(
        "{:>14} {:>18}",
        "frequency (Hz)",
        format!("PSD ({})", out.units)
    );
    for pk in &out.peaks {
        println!("{:>14.4} {:>18.6e}", pk.frequency_hz, pk.psd);
    }
    Ok(())
}
