//! `rotorlab frf`

use crate::Failure;
use crate::output::{self, Context};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::frf::{
    Dof, FrfKind, FrfOptions, HarmonicForce, Sweep, frf, harmonic_response,
};
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum KindArg {
    /// displacement / force
    Receptance,
    /// velocity / force
    Mobility,
    /// acceleration / force
    Accelerance,
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Input (excitation) DOFs, e.g. 3x,3y or 5beta (one solve per input per frequency)
    #[arg(long, value_delimiter = ',')]
    pub input: Vec<String>,
    /// Output (response) DOFs, e.g. 3x,7y
    #[arg(long, value_delimiter = ',', required = true)]
    pub output: Vec<String>,
    /// Excitation frequencies: START..STOP:COUNT or a comma list, with units (e.g. 1Hz..200Hz:400);
    /// with --synchronous these are the rotor speeds
    #[arg(long)]
    pub frequencies: String,
    /// Rotor speed (default 0 rpm); not with --synchronous
    #[arg(long, conflicts_with = "synchronous")]
    pub speed: Option<String>,
    /// Excitation synchronous with the rotor: frequency = speed at every point
    #[arg(long)]
    pub synchronous: bool,
    /// FRF kind
    #[arg(long, value_enum, default_value = "receptance")]
    pub kind: KindArg,
    /// Instead of FRFs, the response to harmonic forces DOF:AMPLITUDE@PHASE (e.g. 3x:100N@0,
    /// 5beta:10N*m@90deg; phase lead in degrees, all at the excitation frequency)
    #[arg(long = "force", value_name = "DOF:AMP@PHASE")]
    pub forces: Vec<String>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write frequency and the complex values (re, im, magnitude, phase) as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write magnitude and phase against frequency to this SVG/PNG file (FRFs)
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

fn dofs(flag: &str, v: &[String]) -> Result<Vec<Dof>, Failure> {
    Ok(v.iter()
        .map(|s| specs::dof(flag, s))
        .collect::<anyhow::Result<Vec<_>>>()?)
}

fn force(text: &str) -> Result<HarmonicForce, Failure> {
    let flag = "--force";
    let Some((d, rest)) = text.split_once(':') else {
        return Err(anyhow!("{flag}: '{text}' is not DOF:AMPLITUDE@PHASE (e.g. 3x:100N@0)").into());
    };
    let dof = specs::dof(flag, d)?;
    let (amp, phase) = match rest.split_once('@') {
        Some((a, p)) => (a, specs::angle(flag, p)?),
        None => (rest, 0.0),
    };
    let q = if dof.direction.is_rotation() {
        Quantity::Moment
    } else {
        Quantity::Force
    };
    let a = units::parse(amp.trim(), q).map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok(HarmonicForce {
        dof,
        amplitude: [a * phase.cos(), a * phase.sin()],
    })
}

/// Phase in degrees in (−180, 180].
fn phase_deg(v: [f64; 2]) -> f64 {
    // an imaginary part at rounding level (an undamped model) is 0: real values are at 0 or 180
    let im = if v[1].abs() <= 1e-12 * v[0].abs() {
        0.0
    } else {
        v[1]
    };
    let a = im.atan2(v[0]).to_degrees();
    if a == 0.0 { 0.0 } else { a }
}

fn csv_cols(name: &str, unit: &str, h: &[[f64; 2]]) -> (String, Vec<String>) {
    let head = format!(",{name}_re_{unit},{name}_im_{unit},{name}_mag_{unit},{name}_phase_deg");
    let rows = h
        .iter()
        .map(|v| format!(",{},{},{},{}", v[0], v[1], v[0].hypot(v[1]), phase_deg(*v)))
        .collect();
    (head, rows)
}

fn write_csv(
    path: &PathBuf,
    f_hz: &[f64],
    cols: Vec<(String, Vec<String>)>,
) -> Result<(), Failure> {
    let mut s = String::from("frequency_hz");
    for (h, _) in &cols {
        s.push_str(h);
    }
    s.push('\n');
    for (k, f) in f_hz.iter().enumerate() {
        s.push_str(&f.to_string());
        for (_, r) in &cols {
            s.push_str(&r[k]);
        }
        s.push('\n');
    }
    std::fs::write(path, s).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

fn print_rows(f_hz: &[f64], names: &[(String, String)], vals: &[&[[f64; 2]]]) {
    let n = f_hz.len();
    let step = if n > 41 { n.div_ceil(20) } else { 1 };
    print!("{:>12}", "f (Hz)");
    for (name, unit) in names {
        print!("  {:>30}", format!("|{name}| {unit} / deg"));
    }
    println!();
    for k in (0..n).step_by(step) {
        print!("{:>12.4}", f_hz[k]);
        for v in vals {
            let h = v[k];
            print!(
                "  {:>30}",
                format!("{:.5e} / {:.1}", h[0].hypot(h[1]), phase_deg(h))
            );
        }
        println!();
    }
    if step > 1 {
        println!("(every {step}th frequency shown; --csv or --json for all)");
    }
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let freqs = units::parse_list(&a.frequencies, Quantity::Frequency)
        .map_err(|e| anyhow!("--frequencies: {e}"))?;
    let sweep = if a.synchronous {
        Sweep::Synchronous
    } else {
        Sweep::Fixed {
            speed_rad_s: match &a.speed {
                Some(s) => output::speed("--speed", s)?,
                None => 0.0,
            },
        }
    };
    let outputs = dofs("--output", &a.output)?;
    let speed_text = match sweep {
        Sweep::Fixed { speed_rad_s } => {
            format!("{:.1} rpm", units::rad_s_to_rpm(speed_rad_s))
        }
        Sweep::Synchronous => "synchronous".into(),
    };
    if !a.forces.is_empty() {
        if !a.input.is_empty() {
            return Err(
                anyhow!("give either --input (FRFs) or --force (response), not both").into(),
            );
        }
        let forces = a
            .forces
            .iter()
            .map(|s| force(s))
            .collect::<Result<Vec<_>, _>>()?;
        let r = harmonic_response(&model, sweep, &freqs, &forces, &outputs)?;
        ctx.warn(&r.warnings);
        if a.json {
            output::print_json("frf", &r)?;
        } else {
            println!(
                "Harmonic response of {} ({speed_text}), complex 0-pk amplitudes, phase lead:",
                r.model
            );
            let names: Vec<(String, String)> = r
                .outputs
                .iter()
                .map(|o| {
                    let unit = if o.dof.direction.is_rotation() {
                        "rad"
                    } else {
                        "m"
                    };
                    (o.dof.label(), unit.to_string())
                })
                .collect();
            let vals: Vec<&[[f64; 2]]> = r.outputs.iter().map(|o| o.response.as_slice()).collect();
            print_rows(&r.frequencies_hz, &names, &vals);
        }
        if let Some(p) = &a.csv {
            let cols = r
                .outputs
                .iter()
                .map(|o| {
                    let unit = if o.dof.direction.is_rotation() {
                        "rad"
                    } else {
                        "m"
                    };
                    csv_cols(&o.dof.label(), unit, &o.response)
                })
                .collect();
            write_csv(p, &r.frequencies_hz, cols)?;
        }
        if a.plot.is_some() {
            return Err(anyhow!("--plot draws FRFs; use --input instead of --force").into());
        }
        return Ok(());
    }
    if a.input.is_empty() {
        return Err(anyhow!("give --input DOFs (e.g. --input 3x) or --force").into());
    }
    let r = frf(
        &model,
        &FrfOptions {
            sweep,
            frequencies: freqs,
            inputs: dofs("--input", &a.input)?,
            outputs,
            kind: match a.kind {
                KindArg::Receptance => FrfKind::Receptance,
                KindArg::Mobility => FrfKind::Mobility,
                KindArg::Accelerance => FrfKind::Accelerance,
            },
        },
    )?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("frf", &r)?;
    } else {
        println!("{} of {} ({speed_text}):", r.kind.as_str(), r.model);
        let names: Vec<(String, String)> = r
            .pairs
            .iter()
            .map(|p| (p.label(), p.unit.clone()))
            .collect();
        let vals: Vec<&[[f64; 2]]> = r.pairs.iter().map(|p| p.h.as_slice()).collect();
        print_rows(&r.frequencies_hz, &names, &vals);
    }
    if let Some(p) = &a.csv {
        let cols = r
            .pairs
            .iter()
            .map(|p| {
                let name = format!("H_{}_{}", p.output.label(), p.input.label());
                let unit = p
                    .unit
                    .replace(['(', ')'], "")
                    .replace('/', "_per_")
                    .replace('*', "_");
                csv_cols(&name, &unit, &p.h)
            })
            .collect();
        write_csv(p, &r.frequencies_hz, cols)?;
    }
    if let Some(p) = &a.plot {
        output::write_figure(p, &rotorlab_report::forced::frf_figure(&r))?;
        if !a.json {
            println!("FRF plot written to {}", p.display());
        }
    }
    Ok(())
}
