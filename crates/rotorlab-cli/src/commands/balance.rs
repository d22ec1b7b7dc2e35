//! `rotorlab balance`

use crate::Failure;
use crate::output::{self, Context};
use anyhow::Context as _;
use rotorlab_balance::job::Method;
use rotorlab_balance::{BalanceError, BalanceOptions, BalanceResult, balance, load_job, plot};
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MethodArg {
    /// least squares of the residual readings (Goodman)
    LeastSquares,
    /// least squares with the sensors' weights/scales and solve.speed_weights
    Weighted,
    /// minimise the largest residual (second-order cone program)
    MinMax,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Self {
        match m {
            MethodArg::LeastSquares => Method::LeastSquares,
            MethodArg::Weighted => Method::Weighted,
            MethodArg::MinMax => Method::MinMax,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// Balance job file (job.toml): machine, planes, sensors, runs (docs/balancing.md)
    pub job: PathBuf,
    /// Solution method (default: the job's [solve] method, else least-squares)
    #[arg(long, value_enum)]
    pub method: Option<MethodArg>,
    /// Print one JSON object instead of the tables
    #[arg(long)]
    pub json: bool,
    /// Write polar plots (SVG) into this folder: the construction of each sensor and speed
    /// and the corrections
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

fn fail(e: BalanceError) -> Failure {
    Failure {
        code: if e.is_input() { 2 } else { 1 },
        error: e.into(),
    }
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let job = load_job(&a.job).map_err(fail)?;
    let model = match &job.model {
        Some(m) => Some(output::load(ctx, &m.path)?),
        None => None,
    };
    let opts = BalanceOptions {
        method: a.method.map(Into::into),
        model,
    };
    let r = balance(&job, &opts).map_err(fail)?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("balance", &r)?;
    } else {
        print_tables(&r);
    }
    if let Some(dir) = &a.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let mut n = 0;
        for (i, row) in r.readings.iter().enumerate() {
            if row.runs.iter().all(|x| x.2.is_none()) {
                continue;
            }
            let name: String = format!("polar_{}_{:.0}rpm.svg", row.sensor, row.speed_rpm)
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '.' || c == '_' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            output::write_chart(&dir.join(name), &plot::construction_chart(&r, i))?;
            n += 1;
        }
        output::write_chart(&dir.join("corrections.svg"), &plot::corrections_chart(&r))?;
        if !a.json {
            println!("{} polar plots written to {}", n + 1, dir.display());
        }
    }
    Ok(())
}

fn print_tables(r: &BalanceResult) {
    println!("Balancing: {} ({} method)", r.title, r.method.as_str());
    println!("conventions: {}", r.conventions.description);
    let speeds: Vec<String> = r.speeds_rpm.iter().map(|s| format!("{s:.0}")).collect();
    println!("balancing speeds (rpm): {}", speeds.join(", "));
    println!();
    println!("influence coefficients (reading per unit weight at 0 deg):");
    println!(
        "{:>12}  {:>9}  {:>8}  {:>12}  {:>8}  {:<22}  source",
        "sensor", "rpm", "plane", "amplitude", "phase deg", "units"
    );
    for c in &r.influence_coefficients {
        println!(
            "{:>12}  {:>9.0}  {:>8}  {:>12.5}  {:>8}  {:<22}  {}",
            c.sensor,
            c.speed_rpm,
            c.plane,
            c.amplitude,
            output::opt(c.angle_deg, 1),
            c.units,
            serde_json::to_value(c.source)
                .ok()
                .and_then(|v| v.as_str().map(String::from))
                .unwrap_or_default()
        );
    }
    println!();
    println!("corrections (weight to add to the as-found rotor, trial weights removed):");
    for c in &r.corrections {
        let dropped = r.planes.iter().any(|p| p.name == c.plane && p.dropped);
        if dropped {
            println!("  {:>8}: dropped", c.plane);
            continue;
        }
        println!(
            "  {:>8}: {:.4} {} @ {:.1} deg  ({:.2} g*mm){}",
            c.plane,
            c.mass,
            c.units,
            c.angle_deg,
            c.unbalance_g_mm,
            if c.at_limit { "  [at max_weight]" } else { "" }
        );
        if let Some(parts) = &c.split {
            let s: Vec<String> = parts
                .iter()
                .map(|p| match p.installed_mass {
                    Some(m) => format!(
                        "{m:.4} {} at {:.1} deg (exact {:.4})",
                        c.units, p.position_deg, p.mass
                    ),
                    None => format!("{:.4} {} at {:.1} deg", p.mass, c.units, p.position_deg),
                })
                .collect();
            println!("            split onto positions: {}", s.join(" + "));
        }
        if let Some(i) = &c.installed {
            println!(
                "            as installed: {:.4} {} @ {:.1} deg",
                i.mass, i.units, i.angle_deg
            );
        }
        if let Some(k) = &c.if_current_weights_kept {
            println!(
                "            or, leaving the weights added during the job on: add {:.4} {} @ {:.1} deg",
                k.mass, k.units, k.angle_deg
            );
        }
        if let Some(k) = &c.combined_with_existing {
            println!(
                "            or, replacing the existing weights: {:.4} {} @ {:.1} deg",
                k.mass, k.units, k.angle_deg
            );
        }
    }
    if !r.predicted_residual.is_empty() {
        println!();
        println!("predicted residual vibration:");
        println!(
            "{:>12}  {:>9}  {:>12}  {:>12}  {:>9}  {:>12}  units",
            "sensor", "rpm", "as found", "predicted", "phase deg", "reduction %"
        );
        for p in &r.predicted_residual {
            // the phase of a residual that is zero to round-off is noise
            let phase = if p.phase_is_defined() {
                format!("{:.1}", p.angle_deg)
            } else {
                "-".to_string()
            };
            println!(
                "{:>12}  {:>9.0}  {:>12.4}  {:>12.4}  {:>9}  {:>12.1}  {}{}",
                p.sensor,
                p.speed_rpm,
                p.as_found_amplitude,
                p.amplitude,
                phase,
                p.reduction_percent,
                p.units,
                if p.in_objective {
                    ""
                } else {
                    "  (not in the objective)"
                }
            );
        }
    }
    println!();
    println!(
        "condition number: {}",
        r.condition_number
            .map(|c| format!("{c:.2}"))
            .unwrap_or_else(|| "- (rank deficient or fewer readings than planes)".into())
    );
    if !r.plane_independence.is_empty() {
        let s: Vec<String> = r
            .plane_independence
            .iter()
            .map(|p| {
                format!(
                    "{} {:.3}{}",
                    p.plane,
                    p.significance,
                    if p.dependent { " (dependent)" } else { "" }
                )
            })
            .collect();
        println!("plane independence (Darlow significance): {}", s.join(", "));
    }
    if let Some(m) = &r.modal {
        println!();
        println!("modal balancing ({:?} method):", m.method);
        for md in &m.modes {
            println!(
                "  mode {}: {:.2} Hz, balanced at {:.0} rpm, modal amount {:.3} g*mm",
                md.mode,
                md.frequency_hz,
                md.speed_rpm,
                md.modal_amount_kg_m * 1e6
            );
        }
    }
    if let Some(f) = &r.four_run {
        println!();
        println!(
            "four-run method: as found {:.4}; trial runs (read / fitted): {}; inconsistency {:.1} %",
            f.as_found,
            f.trial_amplitudes
                .iter()
                .map(|(a, b)| format!("{a:.3}/{b:.3}"))
                .collect::<Vec<_>>()
                .join(", "),
            100.0 * f.inconsistency
        );
    }
    if let Some(sc) = &r.static_couple {
        println!();
        println!(
            "static/couple: static {:.2} g*mm @ {:.1} deg; couple {:.2} g*mm per plane @ {:.1} deg (plane 1){}",
            sc.static_g_mm,
            sc.static_angle_deg,
            sc.couple_per_plane_g_mm,
            sc.couple_angle_deg,
            sc.couple_moment_g_mm2
                .map(|m| format!(", moment {:.4e} g*mm^2", m))
                .unwrap_or_default()
        );
    }
    let q = &r.balance_quality;
    if let Some(iso) = &q.iso {
        println!();
        println!(
            "{}: G {} mm/s, {:.2} kg, {:.0} rpm: U_per = {:.2} g*mm ({:.4} oz*in); {}",
            iso.edition,
            iso.grade_mm_s,
            iso.mass_kg,
            iso.service_speed_rpm,
            iso.u_per_g_mm,
            iso.u_per_oz_in,
            iso.allocation
        );
        print_planes(&iso.planes);
    }
    if let Some(api) = &q.api {
        println!();
        println!(
            "API 617 U_max = 4W/N (6350 W/N g*mm) at {:.0} rpm:",
            api.speed_rpm
        );
        print_planes(&api.planes);
    }
    for c in &r.residual_checks {
        println!();
        println!(
            "API residual unbalance check, plane {}: trial {:.2} g*mm; residual {:.2} g*mm @ {:.1} deg (worksheet {:.2}); fit error {:.1} %{}",
            c.plane,
            c.trial_g_mm,
            c.residual_g_mm,
            c.residual_angle_deg,
            c.worksheet_residual_g_mm,
            100.0 * c.fit_error,
            match (c.limit_g_mm, c.pass) {
                (Some(l), Some(p)) =>
                    format!("; limit {l:.2} g*mm: {}", if p { "PASS" } else { "FAIL" }),
                _ => String::new(),
            }
        );
    }
    if !r.trial_weight_suggestions.is_empty() {
        println!();
        println!("trial weight suggestions:");
        for t in &r.trial_weight_suggestions {
            println!(
                "  {:>8}: {:.3} {} ({:.1} g*mm): {}",
                t.plane, t.mass, t.units, t.unbalance_g_mm, t.rule
            );
        }
    }
}

fn print_planes(p: &[rotorlab_balance::quality::PlaneTolerance]) {
    for t in p {
        println!(
            "  {:>8}: permissible {:.2} g*mm ({:.0} %); now {:.2} g*mm; after the correction as installed {:.3} g*mm: {}",
            t.plane,
            t.permissible_g_mm,
            100.0 * t.share,
            t.current_g_mm,
            t.after_correction_g_mm,
            if t.within_after_correction {
                "within"
            } else {
                "NOT within"
            }
        );
    }
}
