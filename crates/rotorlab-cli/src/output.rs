//! Printing helpers: warnings, JSON envelopes, plot files, unit-bearing arguments.

use crate::Failure;
use anyhow::{Context as _, anyhow};
use rotorlab_core::Warning;
use rotorlab_core::units::{self, Quantity};
use std::path::Path;

/// Options shared by every command.
pub struct Context {
    /// suppress warnings
    pub quiet: bool,
}

impl Context {
    /// Print warnings on stderr.
    pub fn warn(&self, warnings: &[Warning]) {
        if self.quiet {
            return;
        }
        for w in warnings {
            eprintln!("warning: {}", w.message);
        }
    }
}

/// A result as one JSON object, with the tool version and the command added.
///
/// The warnings of the models read by [`load`] (e.g. `implausible_geometry`, `bearing_file`)
/// are added to the object's `warnings` (created when the result has none), after its own.
pub fn json_string<T: serde::Serialize>(command: &str, value: &T) -> Result<String, Failure> {
    let mut v = serde_json::to_value(value)?;
    if let serde_json::Value::Object(map) = &mut v {
        map.insert("rotorlab_version".into(), env!("CARGO_PKG_VERSION").into());
        map.insert("command".into(), command.into());
        let loaded = MODEL_WARNINGS.lock().map(|w| w.clone()).unwrap_or_default();
        if !loaded.is_empty() {
            let list = map
                .entry("warnings")
                .or_insert_with(|| serde_json::Value::Array(Vec::new()));
            if let serde_json::Value::Array(list) = list {
                for w in loaded {
                    let w = serde_json::to_value(&w)?;
                    if !list.contains(&w) {
                        list.push(w);
                    }
                }
            }
        }
    }
    Ok(serde_json::to_string_pretty(&v)?)
}

/// Print a result as one JSON object on stdout (see [`json_string`]).
pub fn print_json<T: serde::Serialize>(command: &str, value: &T) -> Result<(), Failure> {
    println!("{}", json_string(command, value)?);
    Ok(())
}

/// Write a chart: SVG, or PNG when the path ends in .png (feature `png`, on by default).
pub fn write_chart(path: &Path, chart: &rotorlab_plot::Chart) -> Result<(), Failure> {
    write_plot(
        path,
        || rotorlab_plot::render_svg(chart),
        || png_chart(chart),
    )
}

/// Write a multi-panel figure: SVG, or PNG when the path ends in .png.
pub fn write_figure(path: &Path, fig: &rotorlab_plot::Figure) -> Result<(), Failure> {
    write_plot(
        path,
        || rotorlab_plot::render_figure_svg(fig),
        || png_figure(fig),
    )
}

#[cfg(feature = "png")]
fn png_chart(c: &rotorlab_plot::Chart) -> anyhow::Result<Vec<u8>> {
    Ok(rotorlab_plot::render_png(c)?)
}

#[cfg(feature = "png")]
fn png_figure(f: &rotorlab_plot::Figure) -> anyhow::Result<Vec<u8>> {
    Ok(rotorlab_plot::render_figure_png(f)?)
}

#[cfg(not(feature = "png"))]
fn png_chart(_: &rotorlab_plot::Chart) -> anyhow::Result<Vec<u8>> {
    Err(anyhow!(
        "PNG output needs rotorlab built with the `png` feature; write an .svg file instead"
    ))
}

#[cfg(not(feature = "png"))]
fn png_figure(_: &rotorlab_plot::Figure) -> anyhow::Result<Vec<u8>> {
    png_chart(&rotorlab_plot::Chart::default())
}

/// A plot path must end in .svg or .png (any case) or have no extension (SVG): another
/// extension (.pdf, .jpg) is refused rather than written as SVG under a misleading name.
pub fn check_plot_path(flag: &str, p: &Path) -> Result<(), Failure> {
    let ext = p
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        None | Some("svg" | "png") => Ok(()),
        Some(e) => Err(anyhow!(
            "{flag}'{}' has the extension .{e}: plots are written as SVG (.svg) or PNG (.png)",
            p.display(),
        )
        .into()),
    }
}

fn write_plot(
    path: &Path,
    svg: impl FnOnce() -> Result<String, rotorlab_plot::PlotError>,
    png: impl FnOnce() -> anyhow::Result<Vec<u8>>,
) -> Result<(), Failure> {
    check_plot_path("", path)?;
    let bytes = if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        png()?
    } else {
        svg()?.into_bytes()
    };
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// Parse `--speed`.
pub fn speed(flag: &str, text: &str) -> Result<f64, Failure> {
    let v = units::parse(text, Quantity::AngularSpeed).map_err(|e| anyhow!("{flag}: {e}"))?;
    if v < 0.0 {
        return Err(anyhow!(
            "{flag}: speed {text} is negative; give the magnitude (spin is about +z)"
        )
        .into());
    }
    Ok(v)
}

/// Parse a `--speeds` list.
pub fn speeds(flag: &str, text: &str) -> Result<Vec<f64>, Failure> {
    let v = units::parse_list(text, Quantity::AngularSpeed).map_err(|e| anyhow!("{flag}: {e}"))?;
    // checked here, where the text is known, so that the message is in rpm, not rad/s
    if let Some(w) = v.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        let rpm = units::rad_s_to_rpm(*w);
        return Err(anyhow!(
            "{flag}: speed {} rpm in '{text}' is not a finite non-negative speed (spin is about +z; give magnitudes)",
            format_g(rpm)
        )
        .into());
    }
    Ok(v)
}

/// Parse a list of whirl frequencies (`--whirl`): like [`speeds`], but a negative or
/// non-finite value is reported as a whirl frequency in Hz.
pub fn frequencies(flag: &str, text: &str) -> Result<Vec<f64>, Failure> {
    let v = units::parse_list(text, Quantity::AngularSpeed).map_err(|e| anyhow!("{flag}: {e}"))?;
    if let Some(w) = v.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        return Err(anyhow!(
            "{flag}: whirl frequency {} Hz in '{text}' is not a finite frequency >= 0 (backward whirl is in the coefficients: give magnitudes)",
            format_g(units::rad_s_to_hz(*w))
        )
        .into());
    }
    Ok(v)
}

/// A number with at most 9 significant digits, trailing zeros dropped (-5.000000000000001 →
/// "-5").
pub fn format_g(x: f64) -> String {
    let s = format!("{:.*e}", 8, x);
    s.parse::<f64>().map_or(s, |v| v.to_string())
}

/// The speed list of a sweep: `--speeds` if given, else the model's `[analysis] speeds`, else
/// an error with an example range.
pub fn sweep_speeds(
    flag: &Option<String>,
    model: &rotorlab_lateral::RotorModel,
    example: &str,
) -> Result<Vec<f64>, Failure> {
    match (flag, &model.analysis.speeds) {
        (Some(s), _) => speeds("--speeds", s),
        (None, Some(s)) => Ok(s.clone()),
        (None, None) => Err(anyhow!(
            "--speeds is required (e.g. --speeds {example}), or set [analysis] speeds in the model"
        )
        .into()),
    }
}

/// Format an optional number.
pub fn opt(v: Option<f64>, prec: usize) -> String {
    match v {
        // print rounding-level negatives as 0 rather than "-0.0000"
        Some(x) if x.is_finite() => {
            let s = format!("{x:.prec$}");
            if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
                s[1..].to_string()
            } else {
                s
            }
        }
        _ => "-".into(),
    }
}

/// Model loading with the model's own warnings printed; bearings given by a calculator
/// definition file are computed here (`rotorlab-bearings`).
pub fn load(ctx: &Context, path: &Path) -> Result<rotorlab_lateral::RotorModel, Failure> {
    let mut m = rotorlab_lateral::load_model(path)?;
    rotorlab_lateral::bearing_files::resolve_with_roles(
        &mut m,
        &rotorlab_bearings::table_for_rotor_whirl,
        &rotorlab_bearings::rotor_role,
    )?;
    ctx.warn(&m.warnings);
    remember_model_warnings(&m.warnings);
    Ok(m)
}

/// Warnings of the models read in this run, added to the JSON output by [`json_string`].
static MODEL_WARNINGS: std::sync::Mutex<Vec<Warning>> = std::sync::Mutex::new(Vec::new());

/// Keep a model's warnings for the JSON output.
pub fn remember_model_warnings(warnings: &[Warning]) {
    if let Ok(mut w) = MODEL_WARNINGS.lock() {
        w.extend(warnings.iter().cloned());
    }
}
