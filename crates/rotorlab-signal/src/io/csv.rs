//! CSV (or semicolon/tab separated) text: one column per channel, an optional header row and an
//! optional time column (s, or the unit its header states: `time (ms)`, `t [us]`). Lines
//! starting with `#` are comments. A header may carry the unit
//! in parentheses or brackets: `DE accel (g)`, `probe_x [um]`.
//!
//! The file is streamed twice: once to count the rows (and check the time column), once to
//! parse the chosen column into a vector of exactly that length.

use super::{ChannelInfo, ReadOptions, resolve_fs, select};
use crate::channel::{ChannelMeta, Signal};
use crate::error::{Result, SignalError};
use crate::units::EngUnit;
use std::io::{BufRead, BufReader};
use std::path::Path;

/// A sample rate from a time column below this gives the warning `low_sample_rate`: a
/// vibration record sampled this slowly is more likely a time column in ms read as seconds.
pub const LOW_RATE_HZ: f64 = 20.0;

struct Layout {
    delimiter: u8,
    headers: Vec<String>,
    has_header: bool,
    time_col: Option<usize>,
    /// seconds per unit of the time column (from its header's unit; 1 without one)
    time_scale: f64,
}

fn open(path: &Path) -> Result<std::fs::File> {
    std::fs::File::open(path).map_err(|e| SignalError::io(path, e))
}

fn layout(path: &Path, opts: &ReadOptions) -> Result<Layout> {
    let mut r = BufReader::new(open(path)?);
    let mut line = String::new();
    loop {
        line.clear();
        let n = r
            .read_line(&mut line)
            .map_err(|e| SignalError::format(path, format!("not UTF-8 text ({e})")))?;
        if n == 0 {
            return Err(SignalError::format(path, "no data rows"));
        }
        let t = line.trim();
        if !t.is_empty() && !t.starts_with('#') {
            break;
        }
    }
    let first = line.trim_end_matches(['\n', '\r']);
    let delimiter = [b',', b';', b'\t']
        .into_iter()
        .max_by_key(|d| first.bytes().filter(|b| b == d).count())
        .filter(|d| first.bytes().any(|b| b == *d))
        .unwrap_or(b',');
    let fields: Vec<String> = first
        .split(delimiter as char)
        .map(|s| s.trim().trim_matches('"').to_string())
        .collect();
    let has_header = fields.iter().any(|f| f.parse::<f64>().is_err());
    let headers: Vec<String> = if has_header {
        fields
    } else {
        (0..fields.len()).map(|i| format!("column {i}")).collect()
    };
    let time_col = match &opts.time_column {
        Some(t) => Some(select(path, Some(t), &headers)?),
        None if has_header => headers.iter().position(|h| {
            let l = h.to_ascii_lowercase();
            l == "t" || l.starts_with("time") || l.starts_with("t (") || l.starts_with("t [")
        }),
        None => None,
    };
    let time_scale = match time_col.map(|c| name_unit(&headers[c])) {
        Some((_, Some(u))) => time_unit(&u).ok_or_else(|| {
            SignalError::format(
                path,
                format!(
                    "time column '{}': '{u}' is not a time unit (s, ms, us, ns, min, h)",
                    headers[time_col.unwrap_or(0)]
                ),
            )
        })?,
        _ => 1.0,
    };
    Ok(Layout {
        delimiter,
        headers,
        has_header,
        time_col,
        time_scale,
    })
}

/// Seconds per unit of a time column's unit (QA: `time (ms)` was read as seconds, every
/// frequency 1000× low).
fn time_unit(u: &str) -> Option<f64> {
    Some(match u.trim() {
        "s" | "sec" | "secs" | "second" | "seconds" => 1.0,
        "ms" | "msec" => 1e-3,
        "us" | "µs" | "μs" | "usec" => 1e-6,
        "ns" => 1e-9,
        "min" => 60.0,
        "h" | "hr" => 3600.0,
        _ => return None,
    })
}

fn reader(path: &Path, l: &Layout) -> Result<::csv::Reader<std::fs::File>> {
    Ok(::csv::ReaderBuilder::new()
        .delimiter(l.delimiter)
        .has_headers(l.has_header)
        .comment(Some(b'#'))
        .trim(::csv::Trim::All)
        .flexible(false)
        .from_reader(open(path)?))
}

/// Split `name (unit)` / `name [unit]` into name and unit.
fn name_unit(h: &str) -> (String, Option<String>) {
    for (o, c) in [('(', ')'), ('[', ']')] {
        if let (Some(a), Some(b)) = (h.rfind(o), h.rfind(c))
            && a < b
            && b == h.len() - 1
        {
            return (
                h[..a].trim().to_string(),
                Some(h[a + 1..b].trim().to_string()),
            );
        }
    }
    (h.to_string(), None)
}

fn parse_num(path: &Path, s: &str, row: usize, col: &str) -> Result<f64> {
    match s.parse::<f64>() {
        Ok(v) => Ok(v),
        Err(_) if s.is_empty() || s.eq_ignore_ascii_case("nan") => Ok(f64::NAN),
        Err(_) => Err(SignalError::format(
            path,
            format!("row {row}, column '{col}': '{s}' is not a number"),
        )),
    }
}

struct Scan {
    rows: usize,
    fs_hz: Option<f64>,
    t0: f64,
}

fn csv_err(path: &Path, e: ::csv::Error) -> SignalError {
    match e.kind() {
        ::csv::ErrorKind::Io(_) => SignalError::format(path, format!("{e}")),
        _ => SignalError::format(path, format!("malformed CSV: {e}")),
    }
}

/// Pass 1: count rows; with a time column, check it is uniform and derive the sample rate.
fn scan(path: &Path, l: &Layout) -> Result<Scan> {
    let mut r = reader(path, l)?;
    let mut rec = ::csv::StringRecord::new();
    let mut rows = 0usize;
    let (mut t0, mut tprev, mut dmin, mut dmax) = (0.0, 0.0, f64::INFINITY, f64::NEG_INFINITY);
    let tname = l.time_col.map(|c| l.headers[c].clone()).unwrap_or_default();
    while r.read_record(&mut rec).map_err(|e| csv_err(path, e))? {
        if let Some(c) = l.time_col {
            let t = parse_num(path, rec.get(c).unwrap_or(""), rows + 1, &tname)? * l.time_scale;
            if !t.is_finite() {
                return Err(SignalError::format(
                    path,
                    format!("row {}: time '{tname}' is not a finite number", rows + 1),
                ));
            }
            if rows == 0 {
                t0 = t;
            } else {
                let d = t - tprev;
                dmin = dmin.min(d);
                dmax = dmax.max(d);
            }
            tprev = t;
        }
        rows += 1;
    }
    if rows == 0 {
        return Err(SignalError::format(
            path,
            "no data rows: the file holds a header only",
        ));
    }
    if rows == 1 && l.time_col.is_some() {
        return Err(SignalError::format(
            path,
            "one data row: at least 2 are needed (a signal, and a sample rate from the time column)",
        ));
    }
    let mut fs = None;
    if l.time_col.is_some() && rows >= 2 {
        let mean = (tprev - t0) / (rows - 1) as f64;
        if mean.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || dmin <= 0.0 {
            return Err(SignalError::format(
                path,
                format!("time column '{tname}' is not strictly increasing"),
            ));
        }
        // written times carry rounding; a spread of the steps above 1 % is not uniform sampling
        if (dmax - dmin) > 0.01 * mean {
            return Err(SignalError::format(
                path,
                format!(
                    "time column '{tname}' is not uniformly sampled: steps from {dmin:e} s to {dmax:e} s"
                ),
            ));
        }
        // 9 significant digits: far below the precision of written times, and a rate of
        // 10240 Hz does not print as 10239.9999999744 Hz (QA)
        fs = Some(rotorlab_core::units::round_significant(1.0 / mean, 9));
    }
    Ok(Scan {
        rows,
        fs_hz: fs,
        t0,
    })
}

fn data_columns(l: &Layout) -> Vec<usize> {
    (0..l.headers.len())
        .filter(|c| Some(*c) != l.time_col)
        .collect()
}

/// The channels of a CSV file.
pub fn info(path: &Path, opts: &ReadOptions) -> Result<Vec<ChannelInfo>> {
    let l = layout(path, opts)?;
    let s = scan(path, &l)?;
    let fs = opts.fs_hz.or(s.fs_hz);
    Ok(data_columns(&l)
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            let (name, unit) = name_unit(&l.headers[c]);
            ChannelInfo {
                index: i,
                name,
                n_samples: s.rows,
                fs_hz: fs,
                unit,
                note: l
                    .time_col
                    .map(|t| format!("time column '{}'", l.headers[t])),
            }
        })
        .collect())
}

/// Read one column of a CSV file.
pub fn read(path: &Path, channel: Option<&str>, opts: &ReadOptions) -> Result<Signal> {
    let l = layout(path, opts)?;
    let cols = data_columns(&l);
    let names: Vec<String> = cols.iter().map(|&c| name_unit(&l.headers[c]).0).collect();
    let full: Vec<String> = cols.iter().map(|&c| l.headers[c].clone()).collect();
    // a selector may be the bare name, the full header or an index among the data columns
    let k = match channel.and_then(|c| full.iter().position(|h| h == c)) {
        Some(k) => k,
        None => select(path, channel, &names)?,
    };
    let col = cols[k];
    let s = scan(path, &l)?;
    let mut warnings = Vec::new();
    let fs = resolve_fs(
        path,
        s.fs_hz,
        opts,
        &mut warnings,
        "give the sample rate (e.g. --fs 12kHz) or a time column",
    )?;
    if let Some(f) = s.fs_hz
        && opts.fs_hz.is_none()
        && f < LOW_RATE_HZ
    {
        warnings.push(rotorlab_core::Warning::new(
            "low_sample_rate",
            format!(
                "{}: the time column '{}' gives a sample rate of {} Hz, low for a vibration record: is the column in seconds? (a header such as 'time (ms)' states its unit; or give --fs)",
                path.display(),
                l.time_col.map(|c| l.headers[c].as_str()).unwrap_or(""),
                rotorlab_core::units::round_significant(f, 6)
            ),
        ));
    }
    let mut samples = Vec::with_capacity(s.rows);
    let mut r = reader(path, &l)?;
    let mut rec = ::csv::StringRecord::new();
    let (name, unit) = name_unit(&l.headers[col]);
    while r.read_record(&mut rec).map_err(|e| csv_err(path, e))? {
        let v = parse_num(path, rec.get(col).unwrap_or(""), samples.len() + 1, &name)?;
        samples.push(v);
    }
    if let Some(u) = unit.as_deref()
        && EngUnit::parse(u).is_err()
    {
        warnings.push(super::unknown_unit_warning(path, &name, u));
    }
    let mut meta = ChannelMeta::new(
        name,
        unit.as_deref()
            .map(EngUnit::parse_or_other)
            .unwrap_or_else(|| EngUnit::other("")),
    );
    meta.keyphasor = false;
    Ok(Signal {
        samples,
        fs_hz: fs,
        t0_s: if l.time_col.is_some() { s.t0 } else { 0.0 },
        meta,
        warnings,
    })
}
