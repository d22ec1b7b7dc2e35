//! `rotorlab modal`

use crate::Failure;
use crate::output::{self, Context, opt};
use anyhow::anyhow;
use rotorlab_lateral::analysis::modal::{ModalOptions, ModalResult, modal};
use rotorlab_lateral::analysis::solve::Method;
use std::path::PathBuf;

/// Eigen-solver choice on the command line.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum MethodArg {
    /// dense for small models, sparse shift-invert otherwise
    Auto,
    /// dense state-space solution (all roots)
    Dense,
    /// sparse shift-invert Arnoldi (requested roots only)
    ShiftInvert,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::Auto => Method::Auto,
            MethodArg::Dense => Method::Dense,
            MethodArg::ShiftInvert => Method::ShiftInvert,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Rotor speed with unit, e.g. 4000rpm, 400rad/s, 60Hz (default: the model's [analysis] speed)
    #[arg(long)]
    pub speed: Option<String>,
    /// Number of modes (roots) to compute, lowest first (default: [analysis] modes or 12)
    #[arg(long)]
    pub modes: Option<usize>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the mode shapes as an SVG figure to this file
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Eigen-solver
    #[arg(long, value_enum, default_value = "auto")]
    pub method: MethodArg,
}

/// Print a modal result as tables.
pub fn print_table(r: &ModalResult) {
    println!(
        "Modal analysis of {} at {:.1} rpm ({:.3} rad/s): {} DOFs, {} solver",
        r.model,
        r.speed_rpm,
        r.speed_rad_s,
        r.ndof,
        match r.method {
            Method::Dense => "dense",
            _ => "shift-invert",
        }
    );
    println!(
        "{:>4}  {:>14}  {:>12}  {:>14}  {:>9}  {:>9}  {:>8}  category",
        "mode", "damped f (Hz)", "(cpm)", "undamped f (Hz)", "log dec", "zeta", "whirl"
    );
    for m in &r.modes {
        println!(
            "{:>4}  {:>14.4}  {:>12.1}  {:>14.4}  {:>9}  {:>9}  {:>8}  {}",
            m.mode,
            m.damped_frequency_hz,
            m.damped_frequency_cpm,
            m.undamped_frequency_hz,
            opt(m.log_dec, 4),
            opt(m.damping_ratio, 5),
            m.whirl.map(|w| w.as_str()).unwrap_or("-"),
            m.category.as_str()
        );
    }
    if let Some(u) = &r.undamped_natural_frequencies_hz {
        let list: Vec<String> = u.iter().map(|f| format!("{f:.4}")).collect();
        println!(
            "undamped natural frequencies (K, M only; Hz): {}",
            list.join(", ")
        );
    }
    if let Some(d) = r
        .undamped_divergence_rates_1_s
        .as_ref()
        .filter(|d| !d.is_empty())
    {
        let list: Vec<String> = d.iter().map(|f| format!("{f:.4}")).collect();
        println!(
            "static divergence (K, M only; omega^2 < 0, growth rate sqrt(-omega^2) in 1/s): {}",
            list.join(", ")
        );
    }
    if let Some(w) = &r.whirl_iteration {
        println!(
            "frequency-dependent supports: every root iterated to its own whirl frequency ({} eigen-solutions at most per root, tolerance {:.0e}{})",
            w.iterations,
            w.tolerance,
            if w.converged {
                ""
            } else {
                "; NOT all converged"
            }
        );
    }
    println!(
        "log dec = -2*pi*Re(lambda)/Im(lambda) (positive = stable); whirl relative to the spin (+z)"
    );
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let speed = match (&a.speed, model.analysis.speed) {
        (Some(s), _) => output::speed("--speed", s)?,
        (None, Some(s)) => s,
        (None, None) => {
            return Err(anyhow!(
                "--speed is required (e.g. --speed 3000rpm), or set [analysis] speed in the model"
            )
            .into());
        }
    };
    let n_modes = a.modes.or(model.analysis.modes).unwrap_or(12);
    let r = modal(
        &model,
        speed,
        &ModalOptions {
            n_modes,
            method: a.method.into(),
            undamped: true,
        },
    )?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("modal", &r)?;
    } else {
        print_table(&r);
    }
    if let Some(p) = &a.plot {
        let fig = rotorlab_report::lateral::mode_shapes_figure(&model, &r, 8);
        output::write_figure(p, &fig)?;
        if !a.json {
            println!("mode shapes written to {}", p.display());
        }
    }
    Ok(())
}
