//! `rotorlab unbalance`

use crate::Failure;
use crate::output::{self, Context};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_core::units::{Quantity, rad_s_to_rpm as rpm_of, rpm_to_rad_s};
use rotorlab_lateral::RotorModel;
use rotorlab_lateral::analysis::response::{
    Amplitude, MomentUnbalance, Probe, Unbalance, UnbalanceOptions, UnbalanceResult,
    unbalance_response, unbalance_shape,
};
use rotorlab_lateral::model::ConnectionKind;
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum AmplitudeArg {
    /// peak to peak (shaft displacement usage)
    #[value(name = "pk-pk")]
    PeakPeak,
    /// zero to peak
    #[value(name = "0-pk")]
    ZeroPeak,
    /// root mean square
    Rms,
}

impl From<AmplitudeArg> for Amplitude {
    fn from(a: AmplitudeArg) -> Self {
        match a {
            AmplitudeArg::PeakPeak => Amplitude::PeakPeak,
            AmplitudeArg::ZeroPeak => Amplitude::ZeroPeak,
            AmplitudeArg::Rms => Amplitude::Rms,
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Mass unbalance NODE:MAGNITUDE@ANGLE, e.g. 3:50g*mm@90deg or 2:1e-4kg*m@0 (kg*m, g*mm,
    /// oz*in; angle from the reference mark in the direction of rotation, degrees when bare)
    #[arg(long = "unbalance", short = 'u', value_name = "NODE:MAG@ANGLE")]
    pub unbalances: Vec<String>,
    /// Moment (couple) unbalance NODE:MAGNITUDE@ANGLE in kg*m^2 (moment = magnitude x speed^2)
    #[arg(long = "moment", value_name = "NODE:MAG@ANGLE")]
    pub moments: Vec<String>,
    /// Skewed disk NODE:TILT@ANGLE: the disks at NODE tilted by TILT (e.g. 0.1deg), giving the
    /// moment unbalance (I_t - I_p)·tilt
    #[arg(long = "skew", value_name = "NODE:TILT@ANGLE")]
    pub skews: Vec<String>,
    /// Speeds: START..STOP:COUNT (inclusive) or a comma list, with units (default: [analysis] speeds)
    #[arg(long)]
    pub speeds: Option<String>,
    /// Probe [LABEL=]NODE[:ANGLE] (angle from +x towards +y, degrees when bare); without an
    /// angle, an x and a y probe. Default: x and y at the unbalance and bearing nodes
    #[arg(long = "probe", short = 'p', value_name = "[LABEL=]NODE[:ANGLE]")]
    pub probes: Vec<String>,
    /// Nodes whose x/y response goes into the JSON (comma list or `all`; default: probed nodes)
    #[arg(long)]
    pub nodes: Option<String>,
    /// Amplitude convention of the probe tables
    #[arg(long, value_enum, default_value = "pk-pk")]
    pub amplitude: AmplitudeArg,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write the probe readings (speed, amplitude and phase lag per probe) as CSV
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Write the Bode plot (amplitude and phase lag against speed) to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub bode: Option<PathBuf>,
    /// Write the polar plot to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub polar: Option<PathBuf>,
    /// Write the orbits at --at (nearest computed speed) to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub orbit: Option<PathBuf>,
    /// Write the deflected shape, bending moment and shear at --at to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub shape: Option<PathBuf>,
    /// Speed for --orbit and --shape (default: the speed of the largest probe reading)
    #[arg(long, value_name = "SPEED")]
    pub at: Option<String>,
}

/// Parse the unbalance flags into options.
fn unbalance_options(a: &Args, model: &RotorModel) -> Result<UnbalanceOptions, Failure> {
    let mut opts = UnbalanceOptions {
        amplitude: a.amplitude.into(),
        parallel: true,
        ..Default::default()
    };
    for u in &a.unbalances {
        let (node, magnitude, angle) =
            specs::node_magnitude_angle("--unbalance", u, Quantity::Unbalance)?;
        opts.unbalances.push(Unbalance {
            node,
            magnitude,
            angle,
        });
    }
    for u in &a.moments {
        let (node, magnitude, angle) =
            specs::node_magnitude_angle("--moment", u, Quantity::Inertia)?;
        opts.moments.push(MomentUnbalance {
            node,
            magnitude,
            angle,
        });
    }
    for s in &a.skews {
        let Some((n, rest)) = s.split_once(':') else {
            return Err(anyhow!("--skew: '{s}' is not NODE:TILT@ANGLE (e.g. 4:0.1deg@0)").into());
        };
        let node = specs::node("--skew", n)?;
        let (tilt, angle) = match rest.split_once('@') {
            Some((t, g)) => (specs::angle("--skew", t)?, specs::angle("--skew", g)?),
            None => (specs::angle("--skew", rest)?, 0.0),
        };
        let disks: Vec<_> = model.disks.iter().filter(|d| d.node == node).collect();
        if disks.is_empty() {
            return Err(anyhow!(
                "--skew: there is no disk at node {node}; disks are at nodes {:?}",
                model.disks.iter().map(|d| d.node).collect::<Vec<_>>()
            )
            .into());
        }
        let (ip, it) = disks
            .iter()
            .fold((0.0, 0.0), |(p, t), d| (p + d.ip, t + d.it));
        opts.moments
            .push(MomentUnbalance::skewed_disk(node, ip, it, tilt, angle));
    }
    if opts.unbalances.is_empty() && opts.moments.is_empty() {
        return Err(anyhow!(
            "give at least one --unbalance NODE:MAGNITUDE@ANGLE (e.g. --unbalance 3:50g*mm@0deg), --moment or --skew"
        )
        .into());
    }
    for p in &a.probes {
        for (label, node, angle) in specs::probes(p)? {
            opts.probes.push(Probe { label, node, angle });
        }
    }
    if a.probes.is_empty() {
        let mut nodes: Vec<usize> = opts
            .unbalances
            .iter()
            .map(|u| u.node)
            .chain(opts.moments.iter().map(|u| u.node))
            .chain(
                model
                    .bearings()
                    .filter(|b| b.kind == ConnectionKind::Bearing)
                    .map(|b| b.node)
                    .filter(|n| model.is_shaft_node(*n)),
            )
            .collect();
        nodes.sort_unstable();
        nodes.dedup();
        for n in nodes.into_iter().filter(|n| *n < model.n_nodes()) {
            opts.probes.push(Probe {
                label: format!("{n}x"),
                node: n,
                angle: 0.0,
            });
            opts.probes.push(Probe {
                label: format!("{n}y"),
                node: n,
                angle: std::f64::consts::FRAC_PI_2,
            });
        }
    }
    opts.nodes = match a.nodes.as_deref().map(str::trim) {
        None => None,
        Some("all") => Some((0..model.n_nodes()).collect()),
        Some(list) => {
            let mut v = list
                .split(',')
                .map(|s| specs::node("--nodes", s))
                .collect::<anyhow::Result<Vec<_>>>()?;
            // probes need their nodes reported
            v.extend(opts.probes.iter().map(|p| p.node));
            v.sort_unstable();
            v.dedup();
            Some(v)
        }
    };
    Ok(opts)
}

pub fn print_table(r: &UnbalanceResult, opts: &UnbalanceOptions) {
    let conv = opts.amplitude.as_str();
    let n = r.speeds_rpm.len();
    println!(
        "Unbalance response of {}: {n} speed{} from {:.1} to {:.1} rpm",
        r.model,
        if n == 1 { "" } else { "s" },
        r.speeds_rpm.first().copied().unwrap_or(0.0),
        r.speeds_rpm.last().copied().unwrap_or(0.0)
    );
    for u in &r.unbalances {
        println!(
            "  unbalance {:.4e} kg*m ({:.2} g*mm) at node {}, {:.1} deg",
            u.magnitude,
            u.magnitude * 1e6,
            u.node,
            u.angle.to_degrees()
        );
    }
    for u in &r.moments {
        println!(
            "  moment unbalance {:.4e} kg*m^2 at node {}, {:.1} deg",
            u.magnitude,
            u.node,
            u.angle.to_degrees()
        );
    }
    println!("peaks (amplitude {conv}, phase lag from the reference mark, against rotation):");
    println!(
        "{:>12}  {:>5}  {:>9}  {:>14}  {:>12}  {:>14}",
        "probe", "node", "angle deg", "peak um", "at rpm", "lag at peak deg"
    );
    for p in &r.probes {
        let (amp, rpm, lag) = match &p.peak {
            Some(pk) => {
                let k = r
                    .speeds_rpm
                    .iter()
                    .position(|s| *s == pk.speed_rpm)
                    .unwrap_or(0);
                (pk.amplitude_m * 1e6, pk.speed_rpm, p.phase_lag_deg[k])
            }
            None => (f64::NAN, f64::NAN, f64::NAN),
        };
        println!(
            "{:>12}  {:>5}  {:>9.1}  {:>14.4}  {:>12.1}  {:>14.1}",
            p.label, p.node, p.angle_deg, amp, rpm, lag
        );
    }
    let n = r.speeds_rpm.len();
    let step = if n > 41 { n.div_ceil(20) } else { 1 };
    println!();
    print!("{:>10}", "rpm");
    for p in &r.probes {
        print!("  {:>22}", format!("{} um {conv} / lag deg", p.label));
    }
    println!();
    for k in (0..n)
        .step_by(step)
        .chain((step > 1 && !(n - 1).is_multiple_of(step)).then_some(n - 1))
    {
        print!("{:>10.1}", r.speeds_rpm[k]);
        for p in &r.probes {
            print!(
                "  {:>22}",
                format!("{:.4} / {:.1}", p.amplitude_m[k] * 1e6, p.phase_lag_deg[k])
            );
        }
        println!();
    }
    if step > 1 {
        println!("(every {step}th speed shown; --csv or --json for all)");
    }
}

fn write_csv(path: &PathBuf, r: &UnbalanceResult) -> Result<(), Failure> {
    let mut s = String::from("speed_rpm");
    for p in &r.probes {
        let conv = p.amplitude_convention.as_str().replace('-', "");
        s.push_str(&format!(
            ",{0}_amplitude_m_{conv},{0}_phase_lag_deg",
            p.label
        ));
    }
    s.push('\n');
    for (k, sp) in r.speeds_rpm.iter().enumerate() {
        s.push_str(&sp.to_string());
        for p in &r.probes {
            s.push_str(&format!(",{},{}", p.amplitude_m[k], p.phase_lag_deg[k]));
        }
        s.push('\n');
    }
    std::fs::write(path, s).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let speeds = output::sweep_speeds(&a.speeds, &model, "0rpm..10000rpm:201")?;
    let opts = unbalance_options(&a, &model)?;
    // --at is checked before the analysis: a speed outside the sweep has no orbit or shape
    let at_checked = match &a.at {
        Some(s) => {
            let at = output::speed("--at", s)?;
            let (lo, hi) = speeds
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), w| (l.min(*w), h.max(*w)));
            let tol = 1e-9 * hi.max(1.0);
            if at < lo - tol || at > hi + tol {
                return Err(anyhow!(
                    "--at: {s} is outside the computed speeds ({:.1} to {:.1} rpm); give a speed within --speeds",
                    rpm_of(lo),
                    rpm_of(hi)
                )
                .into());
            }
            Some(at)
        }
        None => None,
    };
    let r = unbalance_response(&model, &speeds, &opts)?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("unbalance", &r)?;
    } else {
        print_table(&r, &opts);
    }
    let say = |what: &str, p: &PathBuf| {
        if !a.json {
            println!("{what} written to {}", p.display());
        }
    };
    if let Some(p) = &a.csv {
        write_csv(p, &r)?;
        say("probe table", p);
    }
    if let Some(p) = &a.bode {
        output::write_figure(p, &rotorlab_report::forced::bode_figure(&r))?;
        say("Bode plot", p);
    }
    if let Some(p) = &a.polar {
        output::write_chart(p, &rotorlab_report::forced::polar_chart(&r))?;
        say("polar plot", p);
    }
    if a.orbit.is_some() || a.shape.is_some() {
        let at = match &a.at {
            Some(_) => at_checked.expect("checked before the analysis"),
            None => r
                .probes
                .iter()
                .filter_map(|p| p.peak.as_ref())
                .max_by(|x, y| x.amplitude_m.total_cmp(&y.amplitude_m))
                .map(|p| rpm_to_rad_s(p.speed_rpm))
                .unwrap_or(speeds[speeds.len() - 1]),
        };
        if let Some(p) = &a.orbit {
            let k = r
                .speeds_rad_s
                .iter()
                .enumerate()
                .min_by(|x, y| (x.1 - at).abs().total_cmp(&(y.1 - at).abs()))
                .map(|(k, _)| k)
                .unwrap_or(0);
            output::write_chart(p, &rotorlab_report::forced::orbit_chart(&r, k))?;
            say("orbit plot", p);
        }
        if let Some(p) = &a.shape {
            let (shape, w) = unbalance_shape(&model, at, &opts)?;
            ctx.warn(&w);
            output::write_figure(p, &rotorlab_report::forced::shape_figure(&model, &shape))?;
            say("deflected shape", p);
        }
    }
    Ok(())
}
