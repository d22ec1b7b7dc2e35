//! `rotorlab torsion`

use crate::Failure;
use crate::output::{self, Context};
use anyhow::Context as _;
use rotorlab_torsion::modes::DampedRoot;
use rotorlab_torsion::{Options, TorsionError, TorsionResult};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Drive-train file (TOML or JSON; docs/torsion.md)
    pub train: PathBuf,
    /// Refer mode shapes and speed ratios to this shaft (an inertia, shaft or coupling name);
    /// torques and stresses are always those in each shaft
    #[arg(long, value_name = "NAME")]
    pub reference_shaft: Option<String>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Number of mode shapes to report (default: the file's [modes] count, else 12)
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Write the plots into this directory: mode_shapes, interference, forced, transient (the
    /// ones the file asks for)
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write PNG instead of SVG plots
    #[arg(long)]
    pub png: bool,
}

/// Torsion errors: bad input exits with 2, a numerical failure with 1.
fn fail(e: TorsionError) -> Failure {
    Failure {
        code: if e.is_input_error() { 2 } else { 1 },
        error: e.into(),
    }
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    if a.modes == Some(0) {
        return Err(anyhow::anyhow!("--modes must be at least 1").into());
    }
    let train = rotorlab_torsion::load(&a.train).map_err(fail)?;
    let opts = Options {
        reference: a.reference_shaft.clone(),
        modes: a.modes,
    };
    let r = rotorlab_torsion::analyse(&train, &opts).map_err(fail)?;
    ctx.warn(&r.warnings);
    let mut written = Vec::new();
    if let Some(dir) = &a.plot {
        written = write_plots(dir, &r, if a.png { "png" } else { "svg" })?;
    }
    if a.json {
        return output::print_json("torsion", &r);
    }
    print_tables(&r);
    for p in written {
        println!("plot written to {}", p.display());
    }
    Ok(())
}

fn write_plots(
    dir: &std::path::Path,
    r: &TorsionResult,
    ext: &str,
) -> Result<Vec<PathBuf>, Failure> {
    use rotorlab_report::torsion as charts;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut out = Vec::new();
    let p = dir.join(format!("mode_shapes.{ext}"));
    output::write_figure(&p, &charts::mode_shapes_figure(&r.modes, &r.model, 8))?;
    out.push(p);
    if let Some(i) = &r.interference {
        let p = dir.join(format!("interference.{ext}"));
        output::write_chart(&p, &charts::interference_chart(i, &r.model))?;
        out.push(p);
    }
    if let Some(f) = &r.forced {
        let p = dir.join(format!("forced.{ext}"));
        output::write_chart(&p, &charts::forced_chart(f, &r.model))?;
        out.push(p);
    }
    if let Some(t) = &r.transient {
        let p = dir.join(format!("transient.{ext}"));
        output::write_chart(&p, &charts::transient_chart(t, &r.model))?;
        out.push(p);
    }
    Ok(out)
}

/// Natural frequencies printed in the table (at least; more when more mode shapes are asked for).
const TABLE_ROWS: usize = 20;

fn mpa(v: Option<f64>) -> String {
    v.map_or("-".into(), |s| format!("{:.3}", s / 1e6))
}

/// How many damped roots the table prints: all of them when every natural frequency is printed
/// (a train has more roots than DOFs when some are real: the rigid-body root and overdamped
/// ones); when the natural-frequency table stops after `rows` frequencies, the roots up to the
/// middle between the last frequency printed and the first left out (the roots are ascending
/// in |λ|).
fn damped_rows(roots: &[DampedRoot], natural_hz: &[f64], rows: usize) -> usize {
    if rows >= natural_hz.len() || rows == 0 {
        return roots.len();
    }
    let cut = 0.5 * (natural_hz[rows - 1] + natural_hz[rows]);
    roots
        .iter()
        .take_while(|x| x.undamped_frequency_hz <= cut)
        .count()
}

fn print_tables(r: &TorsionResult) {
    println!(
        "Torsional analysis of {}: {} inertias, {} DOFs, referred to '{}' (referred inertia {:.6e} kg*m^2)",
        r.model, r.inertias, r.dofs, r.reference_shaft, r.referred_inertia_kg_m2
    );
    if r.speed_ratios
        .iter()
        .any(|s| (s.speed_ratio - 1.0).abs() > 1e-12)
    {
        let list: Vec<String> = r
            .speed_ratios
            .iter()
            .map(|s| format!("{} {:.6}", s.inertia, s.speed_ratio))
            .collect();
        println!("speed ratios to the reference: {}", list.join(", "));
    }
    println!(
        "{:>4}  {:>12}  {:>12}  {:>10}  most strained element (share of strain energy)",
        "mode", "f (Hz)", "f (cpm)", ""
    );
    let rows = r
        .natural_frequencies_hz
        .len()
        .min(r.modes.len().max(TABLE_ROWS));
    for (j, f) in r.natural_frequencies_hz.iter().enumerate().take(rows) {
        let mode = r.modes.get(j);
        let note = if r.rigid_body[j] {
            "rigid body".to_string()
        } else {
            mode.and_then(|m| {
                m.strain_energy
                    .iter()
                    .max_by(|a, b| a.fraction.total_cmp(&b.fraction))
                    .map(|e| format!("{} {} ({:.1} %)", e.kind, e.element, 100.0 * e.fraction))
            })
            .unwrap_or_default()
        };
        println!(
            "{:>4}  {:>12.4}  {:>12.1}  {:>10}  {note}",
            j + 1,
            f,
            r.natural_frequencies_cpm[j],
            if r.rigid_body[j] { "rigid" } else { "" }
        );
    }
    if rows < r.natural_frequencies_hz.len() {
        println!(
            "… {} higher natural frequencies up to {:.4} Hz (all in --json)",
            r.natural_frequencies_hz.len() - rows,
            r.natural_frequencies_hz.last().copied().unwrap_or(0.0)
        );
    }
    if let Some(d) = &r.damped_roots {
        println!("damped roots:");
        println!(
            "{:>4}  {:>12}  {:>12}  {:>10}  {:>10}  category",
            "root", "damped (Hz)", "|λ| (Hz)", "zeta", "log dec"
        );
        let shown = damped_rows(d, &r.natural_frequencies_hz, rows);
        for (i, x) in d.iter().enumerate().take(shown) {
            println!(
                "{:>4}  {:>12.4}  {:>12.4}  {:>10}  {:>10}  {}",
                i + 1,
                x.damped_frequency_hz,
                x.undamped_frequency_hz,
                output::opt(x.damping_ratio, 5),
                output::opt(x.log_dec, 4),
                x.category
            );
        }
        if shown < d.len() {
            println!(
                "… {} higher damped roots up to {:.4} Hz (all in --json)",
                d.len() - shown,
                d.last().map_or(0.0, |x| x.undamped_frequency_hz)
            );
        }
    }
    if let Some(it) = &r.interference {
        println!(
            "Interference check: speed of '{}' {:.0}-{:.0} rpm, required separation margin {:.1} %: {}",
            it.speed_of,
            it.operating_speeds_rpm[0],
            it.operating_speeds_rpm[1],
            it.required_margin_percent,
            if it.pass { "PASS" } else { "FAIL" }
        );
        println!(
            "modes checked up to {:.2} Hz; {}",
            it.max_frequency_hz, it.margin_definition
        );
        if !it.crossings.is_empty() {
            println!(
                "{:>4}  {:>10}  {:<32}  {:>12}  {:>8}  {:>10}  result",
                "mode", "f_n (Hz)", "excitation", "speed (rpm)", "in range", "margin %"
            );
            for c in &it.crossings {
                println!(
                    "{:>4}  {:>10.3}  {:<32}  {:>12.1}  {:>8}  {:>10.2}  {}",
                    c.mode,
                    c.natural_frequency_hz,
                    c.excitation,
                    c.speed_rpm,
                    if c.in_operating_range { "yes" } else { "no" },
                    c.margin_percent,
                    if c.pass { "pass" } else { "FAIL" }
                );
            }
        }
        let failing: Vec<_> = it
            .checks
            .iter()
            .filter(|c| {
                !c.pass
                    && !it
                        .crossings
                        .iter()
                        .any(|x| x.mode == c.mode && x.excitation == c.excitation)
            })
            .collect();
        for c in failing {
            println!(
                "FAIL: mode {} at {:.3} Hz is {:.2} % from '{}' ({:.3} Hz, {})",
                c.mode,
                c.natural_frequency_hz,
                c.margin_percent,
                c.excitation,
                c.nearest_excitation_hz,
                c.side
            );
        }
    }
    if let Some(f) = &r.forced {
        let fa = f.frequencies_hz.first().copied().unwrap_or(0.0);
        let fb = f.frequencies_hz.last().copied().unwrap_or(0.0);
        println!(
            "Forced response, {} frequencies {:.3}-{:.3} Hz; torques 0-peak (N*m), shear stress 0-peak (MPa):",
            f.frequencies_hz.len(),
            fa,
            fb
        );
        println!(
            "{:<24}  {:>9}  {:>14}  {:>12}  {:>14}",
            "element", "kind", "max torque", "at (Hz)", "max stress"
        );
        for e in &f.elements {
            println!(
                "{:<24}  {:>9}  {:>14.4e}  {:>12.4}  {:>14}",
                e.element,
                e.kind,
                e.max_torque_n_m,
                e.max_torque_at_hz,
                mpa(e.max_shear_stress_pa)
            );
        }
        if !f.peaks.is_empty() {
            println!("resonance peaks (largest first):");
            println!(
                "{:<24}  {:>12}  {:>14}  {:>12}  {:>14}",
                "element", "f (Hz)", "torque", "stress", "nearest f_n"
            );
            for p in f.peaks.iter().take(12) {
                println!(
                    "{:<24}  {:>12.4}  {:>14.4e}  {:>12}  {:>14}",
                    p.element,
                    p.frequency_hz,
                    p.torque_n_m,
                    mpa(p.shear_stress_pa),
                    output::opt(p.nearest_natural_frequency_hz, 4)
                );
            }
        }
    }
    if let Some(t) = &r.transient {
        println!(
            "Transient: {} steps of {:.4e} s ({}{}), {:.4} s from {}; torques (N*m), shear stress (MPa):",
            t.steps,
            t.time_step_s,
            t.method,
            if t.method == "hht" {
                format!(" alpha {}", t.hht_alpha)
            } else {
                String::new()
            },
            t.duration_s,
            t.initial
        );
        println!(
            "{:<24}  {:>9}  {:>13}  {:>10}  {:>13}  {:>10}  {:>12}",
            "element", "kind", "max torque", "at (s)", "min torque", "at (s)", "peak stress"
        );
        for e in &t.elements {
            println!(
                "{:<24}  {:>9}  {:>13.4e}  {:>10.5}  {:>13.4e}  {:>10.5}  {:>12}",
                e.element,
                e.kind,
                e.max_torque_n_m,
                e.max_time_s,
                e.min_torque_n_m,
                e.min_time_s,
                mpa(e.peak_shear_stress_pa)
            );
        }
        if let Some(ru) = &t.run_up {
            match ru.synchronised_at_s {
                Some(ts) => println!(
                    "motor '{}' reaches synchronous speed at {ts:.4} s",
                    ru.motor
                ),
                None => println!("motor '{}' does not reach synchronous speed", ru.motor),
            }
        }
    }
}
