//! WAV (RIFF WAVE) through `hound`: 8/16/24/32-bit integer and 32-bit float PCM, any number of
//! channels. Integer samples are scaled to fractions of full scale (`FS`: −1 … 1, dividing by
//! 2^(bits−1)); float samples are taken as they are. A WAV file carries no engineering unit:
//! give one with a scale factor (`Signal::scale`) or a sensitivity after scaling to volts.
//!
//! The samples are streamed; only the chosen channel is kept.

use super::{ChannelInfo, ReadOptions, resolve_fs, select};
use crate::channel::{ChannelMeta, Signal};
use crate::error::{Result, SignalError};
use crate::units::EngUnit;
use std::path::Path;

/// An I/O error of a file that ends too soon (hound reports it as ErrorKind::Other with
/// "Failed to read enough bytes.").
fn cut_short(io: &std::io::Error) -> bool {
    io.kind() == std::io::ErrorKind::UnexpectedEof || io.to_string().contains("read enough bytes")
}

fn open(path: &Path) -> Result<hound::WavReader<std::io::BufReader<std::fs::File>>> {
    hound::WavReader::open(path).map_err(|e| match e {
        // hound's "Failed to read enough bytes." of a file cut short
        hound::Error::IoError(io) if cut_short(&io) => SignalError::format(
            path,
            "not a readable WAV file: it ends before its header does (truncated or not a WAV file)",
        ),
        hound::Error::IoError(io) => SignalError::io(path, io),
        other => SignalError::format(path, format!("not a readable WAV file: {other}")),
    })
}

fn names(ch: u16) -> Vec<String> {
    (0..ch).map(|i| format!("channel {i}")).collect()
}

/// The channels of a WAV file.
pub fn info(path: &Path) -> Result<Vec<ChannelInfo>> {
    let r = open(path)?;
    let spec = r.spec();
    let frames = r.duration() as usize;
    let fmt = match spec.sample_format {
        hound::SampleFormat::Int => format!("{}-bit integer", spec.bits_per_sample),
        hound::SampleFormat::Float => format!("{}-bit float", spec.bits_per_sample),
    };
    Ok(names(spec.channels)
        .into_iter()
        .enumerate()
        .map(|(i, n)| ChannelInfo {
            index: i,
            name: n,
            n_samples: frames,
            fs_hz: Some(spec.sample_rate as f64),
            unit: Some("FS".into()),
            note: Some(fmt.clone()),
        })
        .collect())
}

/// Read one channel of a WAV file (selector: `0`, `1`, … or `channel 0`).
pub fn read(path: &Path, channel: Option<&str>, opts: &ReadOptions) -> Result<Signal> {
    let mut r = open(path)?;
    let spec = r.spec();
    let nch = spec.channels as usize;
    let k = select(path, channel, &names(spec.channels))?;
    let frames = r.duration() as usize;
    let mut warnings = Vec::new();
    let fs = resolve_fs(path, Some(spec.sample_rate as f64), opts, &mut warnings, "")?;
    let mut x = Vec::with_capacity(frames);
    let fmt_err = |e: hound::Error, i: usize| match e {
        hound::Error::IoError(io) if cut_short(&io) => SignalError::format(
            path,
            format!(
                "the WAV file ends at frame {} of the {frames} its header declares (truncated)",
                i / nch
            ),
        ),
        e => SignalError::format(path, format!("sample {}: {e}", i / nch)),
    };
    match spec.sample_format {
        hound::SampleFormat::Int => {
            let scale = 1.0 / (1u64 << (spec.bits_per_sample - 1)) as f64;
            for (i, s) in r.samples::<i32>().enumerate() {
                let s = s.map_err(|e| fmt_err(e, i))?;
                if i % nch == k {
                    x.push(s as f64 * scale);
                }
            }
        }
        hound::SampleFormat::Float => {
            for (i, s) in r.samples::<f32>().enumerate() {
                let s = s.map_err(|e| fmt_err(e, i))?;
                if i % nch == k {
                    x.push(s as f64);
                }
            }
        }
    }
    if x.len() != frames {
        return Err(SignalError::format(
            path,
            format!(
                "the header announces {frames} frames but {} were read (truncated file?)",
                x.len()
            ),
        ));
    }
    Ok(Signal {
        samples: x,
        fs_hz: fs,
        t0_s: 0.0,
        meta: ChannelMeta::new(format!("channel {k}"), EngUnit::other("FS")),
        warnings,
    })
}
