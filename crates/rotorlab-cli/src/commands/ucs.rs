//! `rotorlab ucs`

use crate::Failure;
use crate::output::{self, Context};
use anyhow::anyhow;
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::ucs::{UcsOptions, UcsResult, UcsWhirl, ucs};
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum WhirlArg {
    /// forward synchronous whirl (standard critical speeds)
    Forward,
    /// backward synchronous whirl
    Backward,
    /// ignore gyroscopic effects
    None,
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Support stiffness values: START..STOP:COUNT (logarithmically spaced) or a comma list,
    /// in N/m unless a unit is given (e.g. 1e5..1e10:41, or 1MN/m,10MN/m)
    #[arg(long)]
    pub stiffness: Option<String>,
    /// Number of critical speeds (curves)
    #[arg(long, default_value_t = 4)]
    pub modes: usize,
    /// Gyroscopic treatment
    #[arg(long, value_enum, default_value = "forward")]
    pub whirl: WhirlArg,
    /// Speeds at which speed-dependent bearing stiffness is drawn (default: [analysis] speeds or the table speeds)
    #[arg(long)]
    pub speeds: Option<String>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the map as SVG to this file
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
}

/// Parse a stiffness list; ranges are geometric.
pub fn stiffness_list(text: &str) -> Result<Vec<f64>, Failure> {
    let parse =
        |s: &str| units::parse(s, Quantity::Stiffness).map_err(|e| anyhow!("--stiffness: {e}"));
    if let Some((a, rest)) = text.split_once("..") {
        let (b, n) = rest
            .rsplit_once(':')
            .ok_or_else(|| anyhow!("--stiffness: a range needs ':COUNT', e.g. 1e5..1e10:41"))?;
        let n: usize = n
            .trim()
            .parse()
            .map_err(|_| anyhow!("--stiffness: COUNT must be a whole number"))?;
        if n > units::MAX_LIST_POINTS {
            return Err(anyhow!(
                "--stiffness: '{text}' asks for {n} points; a list may have at most {} (use fewer points, or split the sweep)",
                units::MAX_LIST_POINTS
            )
            .into());
        }
        let (a, b) = (parse(a)?, parse(b)?);
        if !(a > 0.0 && b > a) || n < 2 {
            return Err(anyhow!("--stiffness: need 0 < START < STOP and COUNT >= 2").into());
        }
        Ok((0..n)
            .map(|i| a * (b / a).powf(i as f64 / (n - 1) as f64))
            .collect())
    } else {
        text.split(',')
            .map(|s| parse(s).map_err(Failure::from))
            .collect()
    }
}

pub fn print_table(r: &UcsResult) {
    println!(
        "Undamped critical speed map of {} ({})",
        r.model,
        match r.whirl {
            UcsWhirl::Forward => "forward synchronous whirl",
            UcsWhirl::Backward => "backward synchronous whirl",
            UcsWhirl::None => "no gyroscopic effect",
        }
    );
    print!("{:>14}", "k (N/m)");
    for m in &r.modes {
        print!("  {:>14}", format!("mode {} (rpm)", m.mode));
    }
    println!();
    for (i, k) in r.support_stiffness_n_m.iter().enumerate() {
        print!("{k:>14.4e}");
        for m in &r.modes {
            print!("  {:>14}", output::opt(m.critical_speeds_rpm[i], 1));
        }
        println!();
    }
    if !r.intersections.is_empty() {
        println!("bearing stiffness crossings (estimated critical speeds):");
        for x in &r.intersections {
            println!(
                "  mode {} x {} {}: k = {:.4e} N/m at {:.1} rpm",
                x.mode, x.bearing, x.direction, x.stiffness_n_m, x.speed_rpm
            );
        }
    }
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let stiffness = a.stiffness.as_deref().map(stiffness_list).transpose()?;
    let bearing_speeds = a
        .speeds
        .as_deref()
        .map(|s| output::speeds("--speeds", s))
        .transpose()?;
    let r = ucs(
        &model,
        &UcsOptions {
            stiffness,
            n_modes: Some(a.modes),
            whirl: match a.whirl {
                WhirlArg::Forward => UcsWhirl::Forward,
                WhirlArg::Backward => UcsWhirl::Backward,
                WhirlArg::None => UcsWhirl::None,
            },
            bearing_speeds,
        },
    )?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("ucs", &r)?;
    } else {
        print_table(&r);
    }
    if let Some(p) = &a.plot {
        output::write_chart(p, &rotorlab_report::lateral::ucs_chart(&r))?;
        if !a.json {
            println!("critical speed map written to {}", p.display());
        }
    }
    Ok(())
}
