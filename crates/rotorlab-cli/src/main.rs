//! `rotorlab`: rotating machinery vibration from the command line.
//!
//! The binary is thin: it parses arguments, calls the libraries, prints tables or JSON and
//! writes plots. Exit codes: 0 success, 1 analysis failure, 2 bad input (usage, files, values).

mod commands;
mod output;
mod specs;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Rotating machinery vibration: rotor models, modes, Campbell diagrams and critical speeds.
#[derive(Parser)]
#[command(name = "rotorlab", version, about, long_about = None, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Do not print warnings on stderr
    #[arg(long, short, global = true)]
    quiet: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Damped and undamped modes of a rotor at one speed
    Modal(commands::modal::Args),
    /// Campbell diagram over a speed range, with tracked modes and critical speeds
    Campbell(commands::campbell::Args),
    /// Undamped critical speed map against support stiffness
    Ucs(commands::ucs::Args),
    /// Unbalance response over speed: probes (amplitude, phase lag), orbits, Bode/polar plots
    Unbalance(commands::unbalance::Args),
    /// Frequency response functions (or response to harmonic forces) at a fixed speed or synchronous
    Frf(commands::frf::Args),
    /// Static deflection, bearing reactions, shear force and bending moment under gravity and loads
    Static(commands::statics::Args),
    /// Log decrement of every mode against speed, instability thresholds, cross-coupling sweep
    Stability(commands::stability::Args),
    /// API 617 / API 684 lateral analysis: unbalance cases, AF, separation margins, limits, Level I
    Api617(commands::api617::Args),
    /// Bearing and damper coefficients from geometry and operating conditions, against speed
    Bearing(commands::bearing::Args),
    /// ISO 21940-11 permissible residual unbalance for a balance grade, split over two planes
    Iso21940(commands::iso21940::Args),
    /// Balance a rotor from a job file: influence coefficients, corrections, residual, quality
    Balance(commands::balance::Args),
    /// Convert a ROSS-saved rotor (or a native model) to the native TOML/JSON format
    Convert(commands::convert::Args),
    /// Describe a model: nodes, elements, components, DOFs
    Info(commands::info::Args),
    /// Modes and harmonic response of a general linear model (M, C, K matrices from a file)
    Linear(commands::linear::Args),
    /// Run a complete modal + Campbell + critical speed study on a built-in example
    Demo(commands::demo::Args),
    /// Torsional vibration of a drive train: modes, interference check, forced and transient torques
    Torsion(commands::torsion::Args),
    /// Transient (time-domain) lateral response: start-up at constant speed, run-up/coast-down through criticals
    Transient(commands::transient::Args),
    /// Measured signals: spectra, PSD, order tracking, Bode, cascade, filters, integration, orbits,
    /// full spectrum, envelope, kurtogram, CWT, Poincaré, chaos, trends
    Signal(commands::signal::Args),
    /// Vibration severity (ISO/API) and fault diagnosis with evidence, for a case or one record
    Diagnose(commands::diagnose::Args),
}

/// An error with its exit code.
pub struct Failure {
    code: u8,
    error: anyhow::Error,
}

impl<E: Into<anyhow::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        let error: anyhow::Error = e.into();
        // input errors (files, fields, values) exit with 2, numerical failures with 1
        let input = |e: &rotorlab_core::CoreError| {
            matches!(
                e,
                rotorlab_core::CoreError::Invalid { .. }
                    | rotorlab_core::CoreError::Shape { .. }
                    | rotorlab_core::CoreError::Unit(_)
            )
        };
        let code = match error.downcast_ref::<rotorlab_lateral::LateralError>() {
            // an analysis that failed on an input value (e.g. a speed outside a table that may
            // not be extrapolated) is bad input too
            Some(rotorlab_lateral::LateralError::Analysis { error, .. }) if input(error) => 2,
            Some(rotorlab_lateral::LateralError::Analysis { .. }) => 1,
            Some(_) => 2,
            None => match error.downcast_ref::<rotorlab_core::CoreError>() {
                Some(e) if input(e) => 2,
                Some(_) => 1,
                None => 2,
            },
        };
        Failure { code, error }
    }
}

fn main() -> ExitCode {
    // Behave like other command-line tools when the output is piped into `head`: end quietly
    // on a closed pipe instead of failing to print.
    #[cfg(unix)]
    // SAFETY: restoring the default SIGPIPE disposition before any thread is started.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // rotorlab parallelises over speeds and stiffness values; faer runs sequentially inside
    faer::set_global_parallelism(faer::Par::Seq);
    let cli = Cli::parse();
    let ctx = output::Context { quiet: cli.quiet };
    let result = match cli.command {
        Command::Modal(a) => commands::modal::run(a, &ctx),
        Command::Campbell(a) => commands::campbell::run(a, &ctx),
        Command::Ucs(a) => commands::ucs::run(a, &ctx),
        Command::Unbalance(a) => commands::unbalance::run(a, &ctx),
        Command::Frf(a) => commands::frf::run(a, &ctx),
        Command::Static(a) => commands::statics::run(a, &ctx),
        Command::Stability(a) => commands::stability::run(a, &ctx),
        Command::Api617(a) => commands::api617::run(a, &ctx),
        Command::Bearing(a) => commands::bearing::run(a, &ctx),
        Command::Iso21940(a) => commands::iso21940::run(a, &ctx),
        Command::Balance(a) => commands::balance::run(a, &ctx),
        Command::Convert(a) => commands::convert::run(a, &ctx),
        Command::Info(a) => commands::info::run(a, &ctx),
        Command::Linear(a) => commands::linear::run(a, &ctx),
        Command::Demo(a) => commands::demo::run(a, &ctx),
        Command::Torsion(a) => commands::torsion::run(a, &ctx),
        Command::Transient(a) => commands::transient::run(a, &ctx),
        Command::Signal(a) => commands::signal::run(a, &ctx),
        Command::Diagnose(a) => commands::diagnose::run(a, &ctx),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {}", message(&f.error));
            ExitCode::from(f.code)
        }
    }
}

/// The error and its causes joined by ": ", leaving out a cause whose text the message already
/// holds (library errors often print their source themselves: "x.csv: No such file or
/// directory" was followed by the same words again).
fn message(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let c = cause.to_string();
        if text.contains(&c) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&c);
    }
    text
}
