//! `rotorlab transient`: time-domain response of a lateral model (docs/transient.md).

use crate::Failure;
use crate::output::{self, Context};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_core::newmark::Scheme;
use rotorlab_core::units::{self, Quantity, rad_s_to_rpm};
use rotorlab_lateral::analysis::response::Unbalance;
use rotorlab_lateral::analysis::transient::{
    Order, Rub, SpeedProfile, TransientOptions, TransientResult, transient,
};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Constant rotor speed, e.g. 3000rpm (the start-up transient from rest)
    #[arg(long, conflicts_with = "run_up", required_unless_present = "run_up")]
    pub speed: Option<String>,
    /// Linear speed ramp FROM..TO over the duration, e.g. 0rpm..6000rpm (run-up) or
    /// 6000rpm..0rpm (coast-down)
    #[arg(long = "run-up", value_name = "FROM..TO")]
    pub run_up: Option<String>,
    /// Duration of the run, e.g. 10s or 500ms
    #[arg(long, allow_hyphen_values = true)]
    pub duration: String,
    /// Mass unbalance NODE:MAGNITUDE@ANGLE, e.g. 3:50g*mm@90deg (as `rotorlab unbalance`)
    #[arg(long = "unbalance", short = 'u', value_name = "NODE:MAG@ANGLE")]
    pub unbalances: Vec<String>,
    /// Time step (default: 40 steps per period of the highest speed or retained mode)
    #[arg(long, allow_hyphen_values = true)]
    pub dt: Option<String>,
    /// Add the static weight (standard gravity, -y); the run starts from the static deflection
    #[arg(long)]
    pub gravity: bool,
    /// Output nodes, comma list (default: the unbalance nodes)
    #[arg(long, value_name = "NODES")]
    pub output: Option<String>,
    /// Modal order: number of undamped modes kept (plus the static shapes of the forcing), or
    /// `full` (default: full at constant speed, modes up to 3x max(top speed, 1st mode) for
    /// a run-up)
    #[arg(long, value_name = "N|full")]
    pub modes: Option<String>,
    /// Integration scheme: `newmark` (average acceleration, no numerical damping) or
    /// `hht:ALPHA` with ALPHA in [-1/3, 0], e.g. hht:-0.05
    #[arg(long, default_value = "newmark")]
    pub method: String,
    /// Rotor-stator rub NODE:CLEARANCE:STIFFNESS[:FRICTION], e.g. 5:0.2mm:50MN/m:0.1: radial
    /// contact force k_s(r - clearance) beyond the clearance and Coulomb friction against the
    /// rotation (Newton iterations in every step)
    #[arg(long, value_name = "NODE:CLEARANCE:STIFFNESS[:FRICTION]")]
    pub rub: Option<String>,
    /// Refuse runs of more time steps than this
    #[arg(long, default_value_t = 5_000_000)]
    pub max_steps: usize,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the time traces (time, speed, x and y of every output node) as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write plots into this directory: time traces, orbits and the 1X envelope (SVG)
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

fn time(flag: &str, text: &str) -> Result<f64, Failure> {
    let v = units::parse(text.trim(), Quantity::Time).map_err(|e| anyhow!("{flag}: {e}"))?;
    if !(v.is_finite() && v > 0.0) {
        return Err(anyhow!("{flag}: '{text}' must be a finite time > 0 (e.g. 10s, 1e-4s)").into());
    }
    Ok(v)
}

fn rub(text: &str) -> Result<Rub, Failure> {
    let parts: Vec<&str> = text.split(':').collect();
    if !(3..=4).contains(&parts.len()) {
        return Err(anyhow!(
            "--rub: '{text}' is not NODE:CLEARANCE:STIFFNESS[:FRICTION] (e.g. 5:0.2mm:50MN/m:0.1)"
        )
        .into());
    }
    let node = specs::node("--rub", parts[0])?;
    let clearance = units::parse(parts[1].trim(), Quantity::Length)
        .map_err(|e| anyhow!("--rub: clearance '{}': {e}", parts[1]))?;
    let stiffness = units::parse(parts[2].trim(), Quantity::Stiffness)
        .map_err(|e| anyhow!("--rub: stiffness '{}': {e}", parts[2]))?;
    let friction = match parts.get(3) {
        Some(f) => f
            .trim()
            .parse::<f64>()
            .map_err(|_| anyhow!("--rub: friction coefficient '{f}' is not a number"))?,
        None => 0.0,
    };
    if !(clearance.is_finite() && clearance > 0.0) {
        return Err(anyhow!("--rub: clearance '{}' must be > 0", parts[1]).into());
    }
    if !(stiffness.is_finite() && stiffness > 0.0) {
        return Err(anyhow!("--rub: stiffness '{}' must be > 0", parts[2]).into());
    }
    if !(friction.is_finite() && friction >= 0.0) {
        return Err(anyhow!("--rub: friction coefficient {friction} must be >= 0").into());
    }
    Ok(Rub {
        node,
        clearance,
        stiffness,
        friction,
    })
}

fn options(a: &Args) -> Result<TransientOptions, Failure> {
    let profile = match (&a.speed, &a.run_up) {
        (Some(s), None) => SpeedProfile::Constant {
            speed: output::speed("--speed", s)?,
        },
        (None, Some(r)) => {
            let Some((lo, hi)) = r.split_once("..") else {
                return Err(anyhow!(
                    "--run-up: '{r}' is not FROM..TO (e.g. 0rpm..6000rpm, or 6000rpm..0rpm for a coast-down)"
                )
                .into());
            };
            let (from, to) = (
                output::speed("--run-up", lo)?,
                output::speed("--run-up", hi)?,
            );
            if from == to {
                return Err(anyhow!(
                    "--run-up: '{r}' starts and ends at the same speed; use --speed for a constant speed"
                )
                .into());
            }
            SpeedProfile::Ramp { from, to }
        }
        _ => return Err(anyhow!("give --speed SPEED or --run-up FROM..TO").into()),
    };
    let mut unbalances = Vec::new();
    for u in &a.unbalances {
        let (node, magnitude, angle) =
            specs::node_magnitude_angle("--unbalance", u, Quantity::Unbalance)?;
        unbalances.push(Unbalance {
            node,
            magnitude,
            angle,
        });
    }
    if unbalances.iter().all(|u| u.magnitude == 0.0) && !a.gravity {
        return Err(anyhow!(
            "no forcing: give at least one --unbalance NODE:MAGNITUDE@ANGLE (e.g. -u 3:50g*mm@0deg) or --gravity"
        )
        .into());
    }
    let nodes = match &a.output {
        None => Vec::new(),
        Some(list) => list
            .split(',')
            .map(|s| specs::node("--output", s))
            .collect::<anyhow::Result<Vec<_>>>()?,
    };
    let order = match a.modes.as_deref().map(str::trim) {
        None => None,
        Some("full") => Some(Order::Full),
        Some(n) => match n.parse::<usize>() {
            Ok(k) if k > 0 => Some(Order::Modal(k)),
            _ => {
                return Err(
                    anyhow!("--modes: '{n}' is not a number of modes >= 1 or `full`").into(),
                );
            }
        },
    };
    let scheme = match a.method.trim() {
        "newmark" => Scheme::average_acceleration(),
        m => match m.strip_prefix("hht:").map(|s| s.trim().parse::<f64>()) {
            Some(Ok(alpha)) => Scheme::hht(alpha).map_err(|e| anyhow!("--method: {e}"))?,
            _ => {
                return Err(anyhow!(
                    "--method: '{m}' is not `newmark` or `hht:ALPHA` (e.g. hht:-0.05)"
                )
                .into());
            }
        },
    };
    Ok(TransientOptions {
        profile,
        duration: time("--duration", &a.duration)?,
        time_step: a.dt.as_deref().map(|d| time("--dt", d)).transpose()?,
        unbalances,
        gravity: a.gravity,
        nodes,
        order,
        scheme,
        rub: a.rub.as_deref().map(rub).transpose()?,
        max_steps: a.max_steps,
        ..Default::default()
    })
}

fn print_table(r: &TransientResult) {
    let prof = match r.profile {
        SpeedProfile::Constant { speed } => format!("constant {:.1} rpm", rad_s_to_rpm(speed)),
        SpeedProfile::Ramp { from, to } => format!(
            "ramp {:.1} -> {:.1} rpm",
            rad_s_to_rpm(from),
            rad_s_to_rpm(to)
        ),
    };
    let method = if r.method == "hht" {
        format!("HHT-alpha {}", r.hht_alpha)
    } else {
        "Newmark average acceleration".to_string()
    };
    println!(
        "Transient response of {}: {prof}, {:.4} s",
        r.model,
        r.steps as f64 * r.time_step_s
    );
    println!(
        "  {method}, dt = {:.4e} s, {} steps, {} order{}, highest mode {:.1} Hz{}",
        r.time_step_s,
        r.steps,
        r.order,
        match (r.modes, r.basis_vectors) {
            (Some(m), Some(b)) => format!(" ({m} modes, {b} basis vectors)"),
            _ => String::new(),
        },
        r.highest_mode_hz,
        r.modal_truncation_error
            .map(|e| format!(", truncation error {:.2}%", 100.0 * e))
            .unwrap_or_default()
    );
    if r.gravity {
        println!("  gravity on: started from the static deflection");
    }
    if let Some(rs) = &r.rub
        && let Some(rb) = rs.rub
    {
        println!(
            "  rub at node {}: clearance {:.4} mm, k_s {:.4e} N/m, friction {}; in contact {:.1}% of the steps{}, largest normal force {:.4e} N, penetration {:.4} um; Newton: at most {} iterations, {} steps unconverged",
            rb.node,
            rb.clearance * 1e3,
            rb.stiffness,
            rb.friction,
            100.0 * rs.contact_fraction,
            rs.first_contact_s
                .map(|t| format!(" (first at {t:.4} s)"))
                .unwrap_or_default(),
            rs.max_normal_force_n,
            rs.max_penetration_m * 1e6,
            rs.newton_max_iterations,
            rs.newton_unconverged_steps
        );
    }
    println!("amplitudes 0-pk, um; phase lag deg from the reference mark, against rotation");
    println!(
        "{:>5}  {:>12}  {:>9}  {:>10}  {:>10}  {:>10}  {:>19}  {:>19}",
        "node",
        "max radius",
        "at s",
        "at rpm",
        "max |x|",
        "max |y|",
        "last rev 1X x / lag",
        "last rev 1X y / lag"
    );
    for n in &r.nodes {
        let s = &n.summary;
        let fin = |a: Option<f64>, l: Option<f64>| match (a, l) {
            (Some(a), Some(l)) => format!("{:.4} / {:.1}", a * 1e6, l),
            _ => "-".to_string(),
        };
        println!(
            "{:>5}  {:>12.4}  {:>9.4}  {:>10.1}  {:>10.4}  {:>10.4}  {:>19}  {:>19}",
            n.node,
            s.max_radius_m * 1e6,
            s.max_radius_time_s,
            s.max_radius_speed_rpm,
            s.max_abs_x_m * 1e6,
            s.max_abs_y_m * 1e6,
            fin(s.final_x_1x_m, s.final_x_phase_lag_deg),
            fin(s.final_y_1x_m, s.final_y_phase_lag_deg)
        );
    }
    if matches!(r.profile, SpeedProfile::Ramp { .. }) {
        println!("peak of the 1X envelope (per revolution) against the steady-state response:");
        for n in &r.nodes {
            let e = &n.envelope;
            for (label, amp, steady) in [
                ("x", &e.x_1x_m, &e.steady_x_m),
                ("y", &e.y_1x_m, &e.steady_y_m),
            ] {
                let Some((k, a)) = amp.iter().enumerate().max_by(|x, y| x.1.total_cmp(y.1)) else {
                    continue;
                };
                let st = steady
                    .as_ref()
                    .and_then(|s| {
                        s.iter()
                            .enumerate()
                            .max_by(|x, y| x.1.total_cmp(y.1))
                            .map(|(j, v)| {
                                format!(
                                    "steady-state peak {:.4} um at {:.1} rpm",
                                    v * 1e6,
                                    e.speed_rpm[j]
                                )
                            })
                    })
                    .unwrap_or_default();
                println!(
                    "  node {} {label}: {:.4} um at {:.1} rpm; {st}",
                    n.node,
                    a * 1e6,
                    e.speed_rpm[k]
                );
            }
        }
    }
}

fn write_csv(path: &PathBuf, r: &TransientResult) -> Result<(), Failure> {
    let mut s = String::from("time_s,speed_rpm");
    for n in &r.nodes {
        s.push_str(&format!(",node{0}_x_m,node{0}_y_m", n.node));
    }
    s.push('\n');
    for (k, t) in r.time_s.iter().enumerate() {
        s.push_str(&format!("{t},{}", r.speed_rpm[k]));
        for n in &r.nodes {
            s.push_str(&format!(",{},{}", n.x_m[k], n.y_m[k]));
        }
        s.push('\n');
    }
    std::fs::write(path, s).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let opts = options(&a)?;
    let r = transient(&model, &opts)?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("transient", &r)?;
    } else {
        print_table(&r);
    }
    if let Some(p) = &a.csv {
        write_csv(p, &r)?;
        if !a.json {
            println!("time traces written to {}", p.display());
        }
    }
    if let Some(dir) = &a.plot {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        output::write_figure(
            &dir.join("time_traces.svg"),
            &rotorlab_report::transient::traces_figure(&r),
        )?;
        output::write_chart(
            &dir.join("orbit.svg"),
            &rotorlab_report::transient::orbit_chart(&r),
        )?;
        output::write_chart(
            &dir.join("envelope.svg"),
            &rotorlab_report::transient::envelope_chart(&r),
        )?;
        if !a.json {
            println!(
                "plots written to {} (time_traces.svg, orbit.svg, envelope.svg)",
                dir.display()
            );
        }
    }
    Ok(())
}
