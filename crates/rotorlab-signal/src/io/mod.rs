//! Readers for measured signals: CSV, WAV, MATLAB v5 .mat and UFF type 58 (ASCII and binary).
//!
//! The format is detected from the **content** (magic bytes), and a file whose extension
//! claims another format is refused with an error that says what the content looks like.
//! Only the chosen channel is converted to `f64`:
//!
//! | format | how it is read | peak memory for one channel of n samples |
//! |---|---|---|
//! | CSV | streamed twice (count rows, then parse the one column) | 8 n bytes + a line buffer |
//! | WAV | streamed through `hound`, keeping one channel | 8 n bytes + hound's 8 KiB buffer |
//! | UFF 58 | memory-mapped; only the chosen record is parsed | 8 n bytes (+ mapped pages, reclaimable) |
//! | MAT v5 | parsed whole by `matfile` (compressed variables must be inflated) | all numeric arrays of the file |
//!
//! The test `large_wav_channel_peak_memory` measures the WAV and CSV figures.

pub mod csv;
pub mod mat;
pub mod uff;
pub mod wav;

use crate::channel::Signal;
use crate::error::{Result, SignalError};
use serde::Serialize;
use std::io::Read;
use std::path::{Path, PathBuf};

/// A file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// comma/semicolon/tab separated text with a time column or a given sample rate
    Csv,
    /// RIFF WAVE, 8/16/24/32-bit integer or 32-bit float PCM
    Wav,
    /// MATLAB v5 MAT-file (numeric arrays)
    Mat,
    /// universal file, dataset 58 (ASCII) or 58b (binary)
    Uff,
}

impl Format {
    /// The name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Csv => "CSV",
            Format::Wav => "WAV",
            Format::Mat => "MATLAB v5 MAT",
            Format::Uff => "UFF 58",
        }
    }

    fn from_extension(path: &Path) -> Option<Format> {
        let e = path.extension()?.to_str()?.to_ascii_lowercase();
        match e.as_str() {
            "csv" | "txt" | "tsv" | "dat" => Some(Format::Csv),
            "wav" | "wave" => Some(Format::Wav),
            "mat" => Some(Format::Mat),
            "uff" | "unv" | "uf" => Some(Format::Uff),
            _ => None,
        }
    }
}

/// Options for reading a channel.
#[derive(Debug, Clone, Default)]
pub struct ReadOptions {
    /// sample rate, Hz: required for CSV without a time column and for MAT files; for other
    /// formats it overrides the file's value (with a warning if they differ)
    pub fs_hz: Option<f64>,
    /// CSV: name or zero-based index of the time column (default: a column whose header starts
    /// with `time` or is `t`)
    pub time_column: Option<String>,
}

/// One channel as listed by [`info`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelInfo {
    /// zero-based index, usable as a channel selector
    pub index: usize,
    /// name, usable as a channel selector
    pub name: String,
    /// number of samples
    pub n_samples: usize,
    /// sample rate, Hz, where the file gives one
    pub fs_hz: Option<f64>,
    /// unit label where the file gives one
    pub unit: Option<String>,
    /// e.g. the UFF function type or "time column"
    pub note: Option<String>,
}

/// A scalar stored in the file (MAT 1×1 arrays such as the CWRU `X105RPM`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scalar {
    /// variable name
    pub name: String,
    /// value
    pub value: f64,
}

/// What a file holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FileInfo {
    /// the file
    pub path: PathBuf,
    /// detected format
    pub format: Format,
    /// data channels (a CSV time column is not a channel)
    pub channels: Vec<ChannelInfo>,
    /// scalars (MAT)
    pub scalars: Vec<Scalar>,
    /// shaft speed found in the file (a scalar whose name ends in `RPM`), rpm
    pub rpm: Option<f64>,
}

/// Detect the format of a file from its first bytes, and check it against the extension.
pub fn detect(path: &Path) -> Result<Format> {
    let mut head = [0u8; 128];
    let mut f = std::fs::File::open(path).map_err(|e| SignalError::io(path, e))?;
    let mut n = 0;
    while n < head.len() {
        let k = f
            .read(&mut head[n..])
            .map_err(|e| SignalError::io(path, e))?;
        if k == 0 {
            break;
        }
        n += k;
    }
    let head = &head[..n];
    if n == 0 {
        return Err(SignalError::format(path, "the file is empty"));
    }
    let content = sniff(head);
    match (Format::from_extension(path), content) {
        (Some(ext), Some(c)) if ext != c => Err(SignalError::format(
            path,
            format!(
                "the extension says {} but the content is {}",
                ext.name(),
                c.name()
            ),
        )),
        (Some(ext), None) => Err(SignalError::format(
            path,
            format!("not a {} file: {}", ext.name(), describe(head, ext)),
        )),
        (_, Some(c)) => Ok(c),
        (None, None) => Err(SignalError::format(
            path,
            "unknown format: not CSV text, WAV, MATLAB v5 MAT or UFF 58",
        )),
    }
}

fn sniff(head: &[u8]) -> Option<Format> {
    if head.len() >= 12 && &head[0..4] == b"RIFF" && &head[8..12] == b"WAVE" {
        return Some(Format::Wav);
    }
    if head.len() >= 10 && head.starts_with(b"MATLAB 5.0") {
        return Some(Format::Mat);
    }
    // UFF: the first non-blank line is "-1" (right-aligned in 6 columns)
    let text_like = head
        .iter()
        .all(|&b| b == b'\n' || b == b'\r' || b == b'\t' || (32..127).contains(&b) || b >= 128);
    let first_line = head
        .split(|&b| b == b'\n')
        .map(|l| String::from_utf8_lossy(l).trim().to_string())
        .find(|l| !l.is_empty());
    if first_line.as_deref() == Some("-1") {
        return Some(Format::Uff);
    }
    if text_like && std::str::from_utf8(head).is_ok() {
        return Some(Format::Csv);
    }
    // a UTF-8 sequence cut at byte 128 is still text
    if text_like {
        return Some(Format::Csv);
    }
    None
}

fn describe(head: &[u8], claimed: Format) -> String {
    let wanted = match claimed {
        Format::Wav => "no RIFF/WAVE header",
        Format::Mat => "no 'MATLAB 5.0 MAT-file' header (MAT v7.3/HDF5 files are not supported)",
        Format::Uff => "the first line is not -1",
        Format::Csv => "binary content",
    };
    let first: String = head
        .iter()
        .take(16)
        .map(|b| format!("{b:02x}"))
        .collect::<Vec<_>>()
        .join(" ");
    format!("{wanted} (first bytes: {first})")
}

/// A text file that failed as CSV but is another rotorlab input (a model, a case file, …):
/// say so and name the command that reads it (QA: a rotor model read "malformed CSV: record
/// 32 … found record with 2 fields").
fn not_a_recording(path: &Path, e: SignalError) -> SignalError {
    if !matches!(e, SignalError::Format { .. }) {
        return e;
    }
    match std::fs::read_to_string(path)
        .ok()
        .and_then(|t| rotorlab_core::input_kind::guess(&t))
    {
        Some(k) => SignalError::format(
            path,
            format!(
                "not a recording (CSV, WAV, MAT v5 or UFF 58): this file looks like {}",
                k.describe()
            ),
        ),
        None => e,
    }
}

/// A text file that is a rotorlab input (a TOML or JSON model, case file, …) is not read as a
/// CSV recording (QA: a rotor model read as a one-column CSV of 40 "samples"): a `.toml` or
/// `.json` file, or one whose first line is a TOML `[section]` or `key = value`, that parses as
/// such an input.
fn refuse_config(path: &Path) -> Result<()> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    let config_ext = ext == "toml" || ext == "json";
    let first = {
        use std::io::Read;
        let mut head = Vec::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(4096).read_to_end(&mut head))
            .map_err(|e| SignalError::io(path, e))?;
        String::from_utf8_lossy(&head)
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))
            .unwrap_or_default()
            .to_string()
    };
    let toml_like = first.starts_with('[')
        || first.split_once('=').is_some_and(|(k, _)| {
            let k = k.trim();
            !k.is_empty()
                && k.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_-.\"".contains(c))
        });
    if !(config_ext || toml_like) {
        return Ok(());
    }
    let kind = std::fs::read_to_string(path)
        .ok()
        .and_then(|t| rotorlab_core::input_kind::guess(&t));
    match (kind, config_ext) {
        (Some(k), _) => Err(SignalError::format(
            path,
            format!(
                "not a recording (CSV, WAV, MAT v5 or UFF 58): this file looks like {}",
                k.describe()
            ),
        )),
        (None, true) => Err(SignalError::format(
            path,
            format!("not a recording: a .{ext} file (recordings are CSV, WAV, MAT v5 or UFF 58)"),
        )),
        (None, false) => Ok(()),
    }
}

/// List the channels, sample rates, lengths, units and RPM variables of a file.
pub fn info(path: &Path, opts: &ReadOptions) -> Result<FileInfo> {
    let format = detect(path)?;
    if format == Format::Csv {
        refuse_config(path)?;
    }
    let (channels, scalars) = match format {
        Format::Csv => (
            csv::info(path, opts).map_err(|e| not_a_recording(path, e))?,
            Vec::new(),
        ),
        Format::Wav => (wav::info(path)?, Vec::new()),
        Format::Mat => mat::info(path)?,
        Format::Uff => (uff::info(path)?, Vec::new()),
    };
    let rpm = rpm_of(&scalars);
    Ok(FileInfo {
        path: path.to_path_buf(),
        format,
        channels,
        scalars,
        rpm,
    })
}

/// The speed variable of a file: the scalar whose name ends in `RPM` (case-insensitive).
pub(crate) fn rpm_of(scalars: &[Scalar]) -> Option<f64> {
    scalars
        .iter()
        .find(|s| s.name.to_ascii_lowercase().ends_with("rpm"))
        .map(|s| s.value)
}

/// Read one channel. `channel` is a name or a zero-based index (see [`info`]); `None` takes the
/// only channel of a single-channel file and is an error otherwise.
pub fn read(path: &Path, channel: Option<&str>, opts: &ReadOptions) -> Result<Signal> {
    if let Some(fs) = opts.fs_hz {
        crate::channel::check_fs(&format!("{}", path.display()), fs)?;
    }
    let format = detect(path)?;
    if format == Format::Csv {
        refuse_config(path)?;
    }
    let mut sig = match format {
        Format::Csv => csv::read(path, channel, opts).map_err(|e| not_a_recording(path, e))?,
        Format::Wav => wav::read(path, channel, opts)?,
        Format::Mat => mat::read(path, channel, opts)?,
        Format::Uff => uff::read(path, channel, opts)?,
    };
    crate::channel::check_finite(&sig.meta.name, &sig.samples, sig.fs_hz, sig.t0_s)?;
    if sig.samples.is_empty() {
        return Err(SignalError::format(
            path,
            format!("channel '{}' has no samples", sig.meta.name),
        ));
    }
    sig.warnings.shrink_to_fit();
    Ok(sig)
}

/// Pick a channel from a list by name or index; the error lists what exists.
pub(crate) fn select(path: &Path, channel: Option<&str>, names: &[String]) -> Result<usize> {
    let available = || {
        names
            .iter()
            .enumerate()
            .map(|(i, n)| format!("{i}: {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some(c) = channel else {
        if names.len() == 1 {
            return Ok(0);
        }
        return Err(SignalError::ChannelNeeded {
            path: path.to_path_buf(),
            count: names.len(),
            available: available(),
        });
    };
    if let Some(i) = names.iter().position(|n| n == c) {
        return Ok(i);
    }
    if let Ok(i) = c.parse::<usize>()
        && i < names.len()
    {
        return Ok(i);
    }
    // a unique case-insensitive match of a name part between underscores, e.g. `DE` for
    // `X105_DE_time`
    let lc = c.to_ascii_lowercase();
    let parts: Vec<usize> = names
        .iter()
        .enumerate()
        .filter(|(_, n)| n.to_ascii_lowercase().split(['_', ' ']).any(|p| p == lc))
        .map(|(i, _)| i)
        .collect();
    if parts.len() == 1 {
        return Ok(parts[0]);
    }
    Err(SignalError::NoChannel {
        path: path.to_path_buf(),
        channel: c.to_string(),
        available: available(),
    })
}

/// The warning `unknown_unit` for a unit label in a file that is not a known engineering unit:
/// the channel keeps it as a label (kind "other"), so no conversion, integration or severity
/// assessment can use it. `--units` is refused for such a symbol, so the file path says so too.
pub(crate) fn unknown_unit_warning(
    path: &Path,
    channel: &str,
    unit: &str,
) -> rotorlab_core::Warning {
    rotorlab_core::Warning::new(
        "unknown_unit",
        format!(
            "{}: channel '{channel}' has the unit '{unit}', which is not a known engineering unit ({}); it is kept as a label only: no unit conversion, integration or severity limit applies",
            path.display(),
            crate::units::known_symbols().join(", ")
        ),
    )
}

/// Apply the `fs` override of the options to a rate read from the file.
pub(crate) fn resolve_fs(
    path: &Path,
    file_fs: Option<f64>,
    opts: &ReadOptions,
    warnings: &mut Vec<rotorlab_core::Warning>,
    hint: &str,
) -> Result<f64> {
    match (file_fs, opts.fs_hz) {
        (_, Some(given)) => {
            if let Some(f) = file_fs
                && (f - given).abs() > 1e-6 * given
            {
                warnings.push(rotorlab_core::Warning::new(
                    "sample_rate_override",
                    format!(
                        "{}: the file gives a sample rate of {f} Hz; using the given {given} Hz",
                        path.display()
                    ),
                ));
            }
            Ok(given)
        }
        (Some(f), None) => {
            crate::channel::check_fs(&format!("{}", path.display()), f)?;
            Ok(f)
        }
        (None, None) => Err(SignalError::SampleRate {
            what: format!("{}", path.display()),
            detail: format!("the file gives no sample rate; {hint}"),
        }),
    }
}
