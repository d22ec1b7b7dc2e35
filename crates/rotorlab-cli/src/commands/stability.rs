//! `rotorlab stability`

use crate::Failure;
use crate::output::{self, Context, opt};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::campbell::{CampbellOptions, ThresholdKind};
use rotorlab_lateral::analysis::stability::{
    CrossCouplingSweep, Placement, StabilityResult, cross_coupling_sweep, stability,
};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Speeds: START..STOP:COUNT (inclusive) or a comma list, with units (default: [analysis] speeds)
    #[arg(long)]
    pub speeds: Option<String>,
    /// Number of tracked modes (default: [analysis] modes or 12)
    #[arg(long)]
    pub modes: Option<usize>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write speed, then frequency and log dec of each mode, as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the log decrement against speed to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Write the mode shape at the onset of instability (the lowest) to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub shape: Option<PathBuf>,
    /// Also sweep an applied cross-coupled stiffness Q (total, e.g. 0..20MN/m:41) at --q-speed
    /// and find Q_0, where the first forward mode's log decrement is zero
    #[arg(long, value_name = "RANGE")]
    pub q_sweep: Option<String>,
    /// Nodes carrying the swept Q, shared equally (comma list; default: the shaft node nearest
    /// mid-span between the outermost bearings)
    #[arg(long, value_delimiter = ',', requires = "q_sweep")]
    pub q_nodes: Option<Vec<String>>,
    /// Rotor speed of the Q sweep (default: the last speed)
    #[arg(long, requires = "q_sweep")]
    pub q_speed: Option<String>,
    /// Write the Q sweep plot to this SVG/PNG file
    #[arg(long, value_name = "FILE", requires = "q_sweep")]
    pub q_plot: Option<PathBuf>,
    /// Eigen-solver
    #[arg(long, value_enum, default_value = "auto")]
    pub method: super::modal::MethodArg,
}

#[derive(Serialize)]
struct Output<'a> {
    #[serde(flatten)]
    result: &'a StabilityResult,
    #[serde(skip_serializing_if = "Option::is_none")]
    q_sweep: Option<&'a CrossCouplingSweep>,
}

fn print_table(r: &StabilityResult) {
    println!(
        "Stability of {}: {} speeds from {:.1} to {:.1} rpm, {} tracked modes",
        r.model,
        r.speeds_rpm.len(),
        r.speeds_rpm.first().copied().unwrap_or(0.0),
        r.speeds_rpm.last().copied().unwrap_or(0.0),
        r.modes.len()
    );
    if r.destabilizing.is_empty() {
        println!("destabilising elements: none in the model");
    } else {
        println!("destabilising elements:");
        for d in &r.destabilizing {
            println!("  {d}");
        }
    }
    println!(
        "{:>4}  {:>8}  {:>14}  {:>14}  {:>12}  {:>14}",
        "mode", "whirl", "f first (Hz)", "f last (Hz)", "min log dec", "at (rpm)"
    );
    for m in &r.modes {
        println!(
            "{:>4}  {:>8}  {:>14.4}  {:>14.4}  {:>12}  {:>14}",
            m.mode,
            m.whirl.map(|w| w.as_str()).unwrap_or("-"),
            m.damped_frequency_hz.first().copied().unwrap_or(f64::NAN),
            m.damped_frequency_hz.last().copied().unwrap_or(f64::NAN),
            opt(m.min_log_dec, 4),
            opt(m.min_log_dec_speed_rpm, 1)
        );
    }
    let min = r
        .modes
        .iter()
        .filter_map(|m| m.min_log_dec)
        .fold(f64::INFINITY, f64::min);
    if r.thresholds.is_empty() {
        println!(
            "no tracked mode crosses log dec = 0 in the speed range ({})",
            if r.stable {
                "stable"
            } else if min > -1e-6 {
                "undamped: log dec 0 to rounding, neutrally stable"
            } else {
                "unstable over the whole range"
            }
        );
    } else {
        println!("instability thresholds (log dec = 0):");
        println!(
            "{:>9}  {:>12}  {:>12}  {:>5}  {:>8}  {:>9}",
            "kind", "speed (rpm)", "freq (Hz)", "mode", "whirl", "converged"
        );
        for t in &r.thresholds {
            println!(
                "{:>9}  {:>12.1}  {:>12.4}  {:>5}  {:>8}  {:>9}",
                match t.kind {
                    ThresholdKind::Onset => "onset",
                    ThresholdKind::Recovery => "recovery",
                },
                t.speed_rpm,
                t.frequency_hz,
                t.mode,
                t.whirl.map(|w| w.as_str()).unwrap_or("-"),
                t.converged
            );
        }
    }
    match &r.onset {
        Some(t) => println!(
            "onset of instability: mode {} ({}) at {:.1} rpm, whirling at {:.4} Hz",
            t.mode,
            t.whirl.map(|w| w.as_str()).unwrap_or("-"),
            t.speed_rpm,
            t.frequency_hz
        ),
        None if r.stable && !r.thresholds.is_empty() => {
            println!("stable at the end of the speed range")
        }
        None => {}
    }
}

fn print_sweep(s: &CrossCouplingSweep) {
    println!(
        "cross-coupling sweep at {:.1} rpm, Q at {}:",
        s.speed_rpm,
        s.placement
            .iter()
            .map(|p| format!("node {} ({:.0} %)", p.node, p.share * 100.0))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!("{:>14}  {:>12}  {:>12}", "Q (N/m)", "log dec", "freq (Hz)");
    for ((q, d), f) in s.q_n_m.iter().zip(&s.log_dec).zip(&s.frequency_hz) {
        println!("{q:>14.4e}  {d:>12.5}  {f:>12.4}");
    }
    match s.q0_n_m {
        Some(q0) => println!("Q_0 = {q0:.5e} N/m (log dec = 0)"),
        None => println!("Q_0 {}", s.q0_text(1)),
    }
}

/// The shaft node nearest mid-span between the outermost bearings (or the rotor middle).
pub fn mid_span_node(model: &rotorlab_lateral::RotorModel) -> usize {
    let zs: Vec<f64> = model
        .bearings()
        .filter(|b| model.is_shaft_node(b.node))
        .map(|b| model.nodes_z[b.node])
        .collect();
    let mid = if zs.len() >= 2 {
        0.5 * (zs.iter().copied().fold(f64::INFINITY, f64::min)
            + zs.iter().copied().fold(f64::NEG_INFINITY, f64::max))
    } else {
        0.5 * (model.nodes_z[0] + model.nodes_z[model.nodes_z.len() - 1])
    };
    (0..model.n_shaft_nodes())
        .min_by(|a, b| {
            (model.nodes_z[*a] - mid)
                .abs()
                .total_cmp(&(model.nodes_z[*b] - mid).abs())
        })
        .unwrap_or(0)
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let speeds = output::sweep_speeds(&a.speeds, &model, "0rpm..20000rpm:41")?;
    let r = stability(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes: a.modes.or(model.analysis.modes).unwrap_or(12),
            orders: vec![1.0],
            method: a.method.into(),
            parallel: true,
            progress: None,
        },
    )?;
    ctx.warn(&r.warnings);
    let sweep = match &a.q_sweep {
        None => None,
        Some(text) => {
            let qs = units::parse_list(text, Quantity::Stiffness)
                .map_err(|e| anyhow!("--q-sweep: {e}"))?;
            let nodes: Vec<usize> = match &a.q_nodes {
                Some(v) => v
                    .iter()
                    .map(|s| specs::node("--q-nodes", s))
                    .collect::<anyhow::Result<_>>()?,
                None => vec![mid_span_node(&model)],
            };
            let placement: Vec<Placement> = nodes
                .iter()
                .map(|&node| Placement {
                    node,
                    share: 1.0 / nodes.len() as f64,
                })
                .collect();
            let at = match &a.q_speed {
                Some(s) => output::speed("--q-speed", s)?,
                None => speeds[speeds.len() - 1],
            };
            let s = cross_coupling_sweep(&model, at, &placement, &qs, a.method.into())?;
            ctx.warn(&s.warnings);
            Some(s)
        }
    };
    if a.json {
        output::print_json(
            "stability",
            &Output {
                result: &r,
                q_sweep: sweep.as_ref(),
            },
        )?;
    } else {
        print_table(&r);
        if let Some(s) = &sweep {
            print_sweep(s);
        }
    }
    if let Some(p) = &a.csv {
        let mut s = String::from("speed_rpm");
        for m in &r.modes {
            s.push_str(&format!(",mode{0}_frequency_hz,mode{0}_log_dec", m.mode));
        }
        s.push('\n');
        for (i, sp) in r.speeds_rpm.iter().enumerate() {
            s.push_str(&sp.to_string());
            for m in &r.modes {
                s.push_str(&format!(
                    ",{},{}",
                    m.damped_frequency_hz[i],
                    m.log_dec[i].map(|v| v.to_string()).unwrap_or_default()
                ));
            }
            s.push('\n');
        }
        std::fs::write(p, s).with_context(|| format!("writing {}", p.display()))?;
    }
    if let Some(p) = &a.plot {
        output::write_chart(p, &rotorlab_report::stability::log_dec_chart(&r))?;
        if !a.json {
            println!("log decrement plot written to {}", p.display());
        }
    }
    if let Some(p) = &a.shape {
        let Some(t) = r.thresholds.first() else {
            return Err(anyhow!(
                "--shape: no mode crosses log dec = 0 in the speed range, so there is no threshold shape to plot"
            )
            .into());
        };
        let t = r.onset.as_ref().unwrap_or(t);
        output::write_chart(
            p,
            &rotorlab_report::lateral::threshold_shape_chart(&model, t),
        )?;
        if !a.json {
            println!("threshold mode shape written to {}", p.display());
        }
    }
    if let Some(p) = &a.q_plot {
        let Some(s) = &sweep else {
            return Err(anyhow!("--q-plot needs --q-sweep").into());
        };
        let title = format!("Cross-coupling sweep: {}", model.name);
        output::write_chart(
            p,
            &rotorlab_report::stability::q_sweep_chart(s, None, &title),
        )?;
        if !a.json {
            println!("Q sweep plot written to {}", p.display());
        }
    }
    Ok(())
}
