//! `rotorlab api617`

use crate::Failure;
use crate::output::{self, Context, opt};
use anyhow::{Context as _, anyhow};
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::api617::{Api617Options, Api617Result, PeakCurve, api617};
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::model::Machine;
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MachineArg {
    /// centrifugal compressor (B = 3)
    Compressor,
    /// turbine (B = 1.5)
    Turbine,
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model with a [design] section (speeds, stages, clearances)
    pub model: PathBuf,
    /// Minimum operating speed (default: design.min_speed)
    #[arg(long)]
    pub min_speed: Option<String>,
    /// Maximum continuous speed (default: design.max_continuous_speed)
    #[arg(long)]
    pub mcs: Option<String>,
    /// Trip speed (default: design.trip_speed, else the MCS)
    #[arg(long)]
    pub trip: Option<String>,
    /// Average gas density for the CSR screen (default: design.gas_density)
    #[arg(long)]
    pub gas_density: Option<String>,
    /// Machine kind for the stage cross-coupling factor B (default: design.machine)
    #[arg(long, value_enum)]
    pub machine: Option<MachineArg>,
    /// Response speeds (default: 0 to 125 % of trip speed, 401 points)
    #[arg(long)]
    pub speeds: Option<String>,
    /// Number of forward critical speeds checked, lowest first (and as many excited backward ones)
    #[arg(long, default_value_t = 3)]
    pub modes: usize,
    /// Print one JSON object instead of the report tables
    #[arg(long)]
    pub json: bool,
    /// Write the report plots (one per unbalance case, Level I sweep, CSR chart) as SVG (or
    /// PNG with --png) into this directory
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Write PNG instead of SVG plots
    #[arg(long)]
    pub png: bool,
    /// Write the report into this directory: api617_report.md (tables and plots), the plots
    /// and api617.json
    #[arg(long, value_name = "DIR")]
    pub report: Option<PathBuf>,
    /// Eigen-solver
    #[arg(long, value_enum, default_value = "auto")]
    pub method: super::modal::MethodArg,
}

fn yes(b: bool) -> &'static str {
    if b { "pass" } else { "FAIL" }
}

fn print_report(r: &Api617Result) {
    println!("API 617 lateral analysis of {}", r.model);
    println!("criteria: {}", r.edition);
    println!(
        "operating range {:.0} to {:.0} rpm (MCS), trip {:.0} rpm; machine: {}",
        r.min_speed_rpm,
        r.mcs_rpm,
        r.trip_rpm,
        match r.machine {
            Machine::Compressor => "centrifugal compressor (B = 3)",
            Machine::Turbine => "turbine (B = 1.5)",
        }
    );
    println!("journal static loads (gravity -y, model supports):");
    for j in &r.journals {
        println!(
            "  {:<20} node {:>3}  {:>10.1} N  W = {:>8.2} kg",
            j.bearing, j.node, j.load_n, j.w_kg
        );
    }
    println!(
        "vibration limit A_vl = min(25.4, 25.4*sqrt(12000/N)) = {:.2} um pk-pk",
        r.avl_um
    );
    println!();
    println!("unbalance response (2 x U, U = 6350 W/N g*mm, at the mode's antinodes):");
    println!(
        "{:>4}  {:>10}  {:>5}  {:>11}  {:>10}  {:>9}  {:>7}  {:>8}  {:>9}  {:>6}  {:>8}  {:>6}  {:>6}",
        "case",
        "crit rpm",
        "whirl",
        "shape",
        "peak rpm",
        "peak um",
        "AF",
        "SM req %",
        "SM act %",
        "margin",
        "A1 um",
        "Scc",
        "A1<Avl"
    );
    for c in &r.cases {
        println!(
            "{:>4}  {:>10.0}  {:>5}  {:>11}  {:>10}  {:>9}  {:>7}  {:>8}  {:>9}  {:>6}  {:>8.3}  {:>6.2}  {:>6}",
            c.case,
            c.critical_speed_rpm,
            whirl_short(c.whirl),
            c.shape,
            opt(c.peak_speed_rpm, 0),
            opt(c.peak_um, 3),
            opt(c.amplification_factor, 2),
            opt(c.required_margin_pct, 2),
            opt(c.actual_margin_pct, 2),
            yes(c.margin_pass),
            c.a1_um,
            c.scale_factor,
            yes(c.vibration_pass)
        );
    }
    for c in &r.cases {
        let u: Vec<String> = c
            .unbalances
            .iter()
            .map(|u| {
                format!(
                    "node {} (z = {:.3} m): {:.1} g*mm @ {:.0} deg (W = {:.2} kg, {})",
                    u.node, u.z_m, u.magnitude_g_mm, u.angle_deg, u.w_kg, u.w_basis
                )
            })
            .collect();
        println!("case {}: {}", c.case, u.join("; "));
        if let (Some(curve), Some(node)) = (c.peak_curve, c.probe_node)
            && curve != PeakCurve::MajorAxis
        {
            println!(
                "  AF from the {} probe at node {node}: no bearing's orbit major axis peaks near this critical",
                curve.as_str()
            );
        }
        for x in &c.clearances {
            println!(
                "  clearance {:<24} z = {:.3} m: Scc x major {:>8.2} um at {:>6.0} rpm vs 75 % of {:.0} um = {:>7.1} um  {}",
                x.name,
                x.z_m,
                x.scaled_major_um,
                x.at_rpm,
                x.clearance_um,
                x.limit_um,
                yes(x.pass)
            );
        }
    }
    if !r.backward_not_excited_rpm.is_empty() {
        println!(
            "backward critical speeds without a response peak of their own (not excited by the unbalance, no case): {} rpm",
            r.backward_not_excited_text()
        );
    }
    if let Some(l) = &r.level1 {
        println!();
        println!("Level I stability screen (seals and cross-coupling removed, at MCS):");
        for s in &l.stages {
            println!(
                "  stage {:<20} node {:>3}  q = {:>12.1} N/m",
                s.name, s.node, s.q_n_m
            );
        }
        println!("  Q_A = {:.1} N/m applied {}", l.qa_n_m, l.placement_rule);
        println!(
            "  Q_0 {}, Q_0/Q_A = {} (>= 2: {}), log dec at Q_A = {:.4} (>= 0.1: {})",
            match l.sweep.q0_n_m {
                Some(_) => format!("= {}", l.sweep.q0_text(1)),
                None => l.sweep.q0_text(1),
            },
            opt(l.criteria.q_ratio, 3),
            yes(l.criteria.q_ratio_pass),
            l.criteria.log_dec_at_qa,
            yes(l.criteria.log_dec_pass)
        );
        println!(
            "  first critical on rigid supports {} rpm, CSR = {}, gas density {} kg/m^3, region {}",
            opt(l.rigid_critical_rpm, 0),
            opt(l.csr, 3),
            opt(l.gas_density_kg_m3, 2),
            match l.criteria.csr_region {
                Some(rotorlab_standards::api617::CsrRegion::A) => "A",
                Some(rotorlab_standards::api617::CsrRegion::B) => "B",
                None => "-",
            }
        );
        println!(
            "  Level II analysis required: {}",
            if l.criteria.level2_required {
                "YES"
            } else {
                "no"
            }
        );
    }
    if let Some(c) = &r.complete_model {
        println!();
        println!(
            "complete model at MCS (its own seals and cross-coupling): first forward mode {} at {:.3} Hz, log dec {} (>= 0.1: {})",
            c.mode,
            c.frequency_hz,
            opt(c.log_dec, 4),
            yes(c.pass)
        );
    }
    println!();
    println!(
        "overall: {}",
        match r.verdict {
            "pass" =>
                "PASS (all margins, limits and clearances met; no Level II required)".to_string(),
            "fail" => "FAIL (see the items marked FAIL or Level II required)".to_string(),
            _ => format!("NOT ASSESSED ({})", r.not_assessed.join("; ")),
        }
    );
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let mut opts = match (&a.min_speed, &a.mcs) {
        (Some(_), Some(_)) => Api617Options {
            min_speed: 1.0,
            mcs: 1.0,
            trip: 1.0,
            machine: model.design.machine,
            gas_density: model.design.gas_density,
            speeds: None,
            max_modes: 3,
            method: a.method.into(),
        },
        _ => Api617Options::from_model(&model)
            .map_err(|e| anyhow!("{e}; or give --min-speed and --mcs on the command line"))?,
    };
    if let Some(s) = &a.min_speed {
        opts.min_speed = output::speed("--min-speed", s)?;
    }
    if let Some(s) = &a.mcs {
        opts.mcs = output::speed("--mcs", s)?;
        opts.trip = model.design.trip_speed.unwrap_or(opts.mcs).max(opts.mcs);
    }
    if let Some(s) = &a.trip {
        opts.trip = output::speed("--trip", s)?;
    }
    if let Some(s) = &a.gas_density {
        opts.gas_density =
            Some(units::parse(s, Quantity::Density).map_err(|e| anyhow!("--gas-density: {e}"))?);
    }
    if let Some(m) = a.machine {
        opts.machine = match m {
            MachineArg::Compressor => Machine::Compressor,
            MachineArg::Turbine => Machine::Turbine,
        };
    }
    if let Some(s) = &a.speeds {
        opts.speeds = Some(output::speeds("--speeds", s)?);
    }
    if a.modes == 0 {
        return Err(anyhow!("--modes must be at least 1").into());
    }
    opts.max_modes = a.modes;
    opts.method = a.method.into();
    let r = api617(&model, &opts)?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("api617", &r)?;
    } else {
        print_report(&r);
    }
    for dir in [&a.plots, &a.report].into_iter().flatten() {
        let written = write_plots(dir, &r, if a.png { "png" } else { "svg" })?;
        if a.report.as_ref() == Some(dir) {
            let names: Vec<(String, String)> = written
                .iter()
                .map(|(cap, p)| {
                    let f = p
                        .file_name()
                        .map(|f| f.to_string_lossy().into_owned())
                        .unwrap_or_default();
                    (cap.clone(), f)
                })
                .collect();
            let md = dir.join("api617_report.md");
            std::fs::write(&md, rotorlab_report::api617::markdown(&r, &names))
                .with_context(|| format!("writing {}", md.display()))?;
            let js = dir.join("api617.json");
            std::fs::write(&js, output::json_string("api617", &r)?)
                .with_context(|| format!("writing {}", js.display()))?;
            if !a.json {
                println!("report written to {} (with {})", md.display(), js.display());
            }
        }
        if !a.json {
            for (_, p) in written {
                println!("plot written to {}", p.display());
            }
        }
    }
    Ok(())
}

/// Write the report plots into `dir`; returns (caption, path) of each.
fn write_plots(
    dir: &std::path::Path,
    r: &Api617Result,
    ext: &str,
) -> Result<Vec<(String, PathBuf)>, Failure> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut written = Vec::new();
    for c in &r.cases {
        let p = dir.join(format!("api617_case{}.{ext}", c.case));
        output::write_chart(&p, &rotorlab_report::api617::case_chart(r, c))?;
        written.push((format!("Unbalance response, case {}", c.case), p));
    }
    if let Some(l) = &r.level1 {
        let p = dir.join(format!("api617_level1.{ext}"));
        output::write_chart(&p, &rotorlab_report::api617::level1_chart(r, l))?;
        written.push(("Level I: log decrement against applied Q".to_string(), p));
        let p = dir.join(format!("api617_csr.{ext}"));
        output::write_chart(&p, &rotorlab_report::api617::csr_chart(r, l))?;
        written.push(("Level I: critical speed ratio".to_string(), p));
    }
    Ok(written)
}

/// Whirl of a case's critical in the table: fwd, bwd, mix or - (straight-line orbit).
fn whirl_short(w: Option<Whirl>) -> &'static str {
    match w {
        Some(Whirl::Forward) => "fwd",
        Some(Whirl::Backward) => "bwd",
        Some(Whirl::Mixed) => "mix",
        None => "-",
    }
}
