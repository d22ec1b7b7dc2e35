//! MATLAB v5 MAT-files through `matfile` (numeric arrays, compressed or not). Every vector
//! (n×1 or 1×n, n > 1) is a channel named after its variable; a matrix gives one channel per
//! column, `name[j]`. 1×1 arrays are scalars; a scalar whose name ends in `RPM` is the speed of
//! the record (as in the CWRU files). A MAT file has no sample rate: it must be given, unless a
//! scalar `fs`, `Fs`, `sample_rate` or `sampling_rate` exists. Complex arrays keep their real
//! part only, with a warning.
//!
//! `matfile` parses the whole file: peak memory is that of all its numeric arrays.

use super::{ChannelInfo, ReadOptions, Scalar, resolve_fs, rpm_of, select};
use crate::channel::{ChannelMeta, Signal};
use crate::error::{Result, SignalError};
use crate::units::EngUnit;
use matfile::NumericData;
use std::path::Path;

fn load(path: &Path) -> Result<matfile::MatFile> {
    let f = std::fs::File::open(path).map_err(|e| SignalError::io(path, e))?;
    matfile::MatFile::parse(std::io::BufReader::new(f)).map_err(|e| {
        SignalError::format(
            path,
            format!("not a readable MATLAB v5 file: {}", mat_error(&e)),
        )
    })
}

/// What a `matfile` error means for the user (its Debug form is parser internals).
fn mat_error(e: &matfile::Error) -> String {
    match e {
        matfile::Error::IOError(io) => format!("the file cannot be read ({io})"),
        // nom's `Err::Incomplete` (not matched by type: nom is not a dependency of ours)
        matfile::Error::ParseError(p) if format!("{p:?}").starts_with("Incomplete") => {
            "the file ends inside a data element (truncated?)".into()
        }
        matfile::Error::ParseError(_) => {
            "the data after the 128-byte header are not valid MAT v5 data elements (corrupt file, or not written by MATLAB's v5/v7 format: v7.3 HDF5 and v4 files are not supported)".into()
        }
        matfile::Error::ConversionError => {
            "a numeric array could not be converted to numbers".into()
        }
        matfile::Error::InternalError => "the MAT parser failed on this file".into(),
    }
}

fn real(d: &NumericData) -> (Vec<f64>, bool) {
    macro_rules! conv {
        ($r:expr, $i:expr) => {
            ($r.iter().map(|&v| v as f64).collect(), $i.is_some())
        };
    }
    match d {
        NumericData::Int8 { real, imag } => conv!(real, imag),
        NumericData::UInt8 { real, imag } => conv!(real, imag),
        NumericData::Int16 { real, imag } => conv!(real, imag),
        NumericData::UInt16 { real, imag } => conv!(real, imag),
        NumericData::Int32 { real, imag } => conv!(real, imag),
        NumericData::UInt32 { real, imag } => conv!(real, imag),
        NumericData::Int64 { real, imag } => conv!(real, imag),
        NumericData::UInt64 { real, imag } => conv!(real, imag),
        NumericData::Single { real, imag } => conv!(real, imag),
        NumericData::Double { real, imag } => (real.clone(), imag.is_some()),
    }
}

fn numel(size: &[usize]) -> usize {
    size.iter().product()
}

/// (channel name, array index, column or None for a vector, rows)
fn channels(m: &matfile::MatFile) -> Vec<(String, usize, Option<usize>, usize)> {
    let mut out = Vec::new();
    for (ai, a) in m.arrays().iter().enumerate() {
        let s = a.size();
        if s.len() != 2 || numel(s) <= 1 {
            continue;
        }
        if s[0] == 1 || s[1] == 1 {
            out.push((a.name().to_string(), ai, None, numel(s)));
        } else {
            for j in 0..s[1] {
                out.push((format!("{}[{j}]", a.name()), ai, Some(j), s[0]));
            }
        }
    }
    out
}

fn scalars(m: &matfile::MatFile) -> Vec<Scalar> {
    m.arrays()
        .iter()
        .filter(|a| numel(a.size()) == 1)
        .map(|a| Scalar {
            name: a.name().to_string(),
            value: real(a.data()).0[0],
        })
        .collect()
}

fn file_fs(sc: &[Scalar]) -> Option<f64> {
    sc.iter()
        .find(|s| {
            matches!(
                s.name.to_ascii_lowercase().as_str(),
                "fs" | "sample_rate" | "sampling_rate" | "samplerate"
            )
        })
        .map(|s| s.value)
}

/// The channels and scalars of a MAT file.
pub fn info(path: &Path) -> Result<(Vec<ChannelInfo>, Vec<Scalar>)> {
    let m = load(path)?;
    let sc = scalars(&m);
    let fs = file_fs(&sc);
    let ch = channels(&m)
        .into_iter()
        .enumerate()
        .map(|(i, (name, _, _, n))| ChannelInfo {
            index: i,
            name,
            n_samples: n,
            fs_hz: fs,
            unit: None,
            note: None,
        })
        .collect();
    Ok((ch, sc))
}

/// Read one channel of a MAT file. Selector: the variable name (`X105_DE_time`), a unique part of
/// it between underscores (`DE`), or the index from [`info`].
pub fn read(path: &Path, channel: Option<&str>, opts: &ReadOptions) -> Result<Signal> {
    let m = load(path)?;
    let list = channels(&m);
    if list.is_empty() {
        return Err(SignalError::format(
            path,
            "the file has no numeric vector or matrix to read as a channel",
        ));
    }
    let names: Vec<String> = list.iter().map(|c| c.0.clone()).collect();
    let k = select(path, channel, &names)?;
    let (name, ai, col, rows) = list[k].clone();
    let sc = scalars(&m);
    let mut warnings = Vec::new();
    let fs = resolve_fs(
        path,
        file_fs(&sc),
        opts,
        &mut warnings,
        "a MAT file stores none: give it, e.g. --fs 12kHz (CWRU drive-end records are 12 kHz or 48 kHz; record 97 is 48 kHz)",
    )?;
    let a = &m.arrays()[ai];
    let (data, complex) = real(a.data());
    if complex {
        warnings.push(rotorlab_core::Warning::new(
            "complex_data",
            format!("{name}: the array is complex; only its real part is used"),
        ));
    }
    // MATLAB stores column-major: column j is data[j*rows .. (j+1)*rows]
    let samples = match col {
        None => data,
        Some(j) => data[j * rows..(j + 1) * rows].to_vec(),
    };
    drop(m);
    let mut meta = ChannelMeta::new(name, EngUnit::other(""));
    meta.file_rpm = rpm_of(&sc);
    Ok(Signal {
        samples,
        fs_hz: fs,
        t0_s: 0.0,
        meta,
        warnings,
    })
}
