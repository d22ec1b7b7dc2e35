//! `rotorlab static`

use crate::Failure;
use crate::output::{self, Context};
use crate::specs;
use anyhow::{Context as _, anyhow};
use rotorlab_core::units::{self, Quantity};
use rotorlab_lateral::analysis::statics::{
    Load, StaticOptions, StaticResult, Supports, static_analysis,
};
use rotorlab_lateral::model::ConnectionKind;
use std::path::PathBuf;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum SupportsArg {
    /// the model's bearing and support stiffness (at --speed)
    Model,
    /// x and y pinned at every bearing's shaft node
    Rigid,
}

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Supports: the model's bearings or rigid pins at the bearing nodes
    #[arg(long, value_enum, default_value = "model")]
    pub supports: SupportsArg,
    /// Gravitational acceleration magnitude (0 for none)
    #[arg(long, default_value = "9.80665 m/s^2")]
    pub gravity: String,
    /// Direction of gravity: -y (default, y up), +y, -x, +x, or an angle from +x towards +y
    /// (e.g. 225deg)
    #[arg(long, default_value = "-y", allow_hyphen_values = true)]
    pub gravity_direction: String,
    /// Static force NODE:FX,FY (e.g. 3:0,-2kN); repeat for more
    #[arg(long = "load", value_name = "NODE:FX,FY", allow_hyphen_values = true)]
    pub loads: Vec<String>,
    /// Speed for speed-dependent bearing coefficients (default 0 rpm)
    #[arg(long)]
    pub speed: Option<String>,
    /// Print one JSON object instead of tables
    #[arg(long)]
    pub json: bool,
    /// Write deflection, shear and bending moment diagrams to this SVG/PNG file
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Write the bearing loads as TOML (one [[bearing]] per bearing) for bearing calculations
    #[arg(long, value_name = "FILE")]
    pub bearing_loads: Option<PathBuf>,
}

fn gravity(a: &Args) -> Result<[f64; 2], Failure> {
    let g =
        units::parse(&a.gravity, Quantity::Acceleration).map_err(|e| anyhow!("--gravity: {e}"))?;
    if g < 0.0 {
        return Err(anyhow!(
            "--gravity: {} is negative; give the magnitude and set --gravity-direction",
            a.gravity
        )
        .into());
    }
    let ang = match a.gravity_direction.trim() {
        "-y" => -std::f64::consts::FRAC_PI_2,
        "+y" | "y" => std::f64::consts::FRAC_PI_2,
        "-x" => std::f64::consts::PI,
        "+x" | "x" => 0.0,
        other => specs::angle("--gravity-direction", other).map_err(|_| {
            anyhow!(
                "--gravity-direction: '{other}' is not a direction; give -y (default), +y, -x, +x or an angle from +x towards +y (e.g. -90deg)"
            )
        })?,
    };
    // exact zeros for the axis directions
    let (s, c) = ang.sin_cos();
    let clean = |v: f64| if v.abs() < 1e-15 { 0.0 } else { v };
    Ok([clean(g * c), clean(g * s)])
}

pub fn print_table(r: &StaticResult) {
    println!(
        "Static analysis of {} ({} supports, bearing coefficients at {:.0} rpm)",
        r.model,
        r.supports.as_str(),
        r.speed_rpm
    );
    println!(
        "gravity ({:.5}, {:.5}) m/s^2; applied load ({:.3}, {:.3}) N",
        r.gravity_m_s2[0], r.gravity_m_s2[1], r.applied_n[0], r.applied_n[1]
    );
    println!(
        "reactions (force of each bearing, seal or cross-coupling on the shaft) and journal loads:"
    );
    println!(
        "{:>16}  {:>5}  {:>9}  {:>12}  {:>12}  {:>12}  {:>9}",
        "bearing", "node", "z (m)", "Fx (N)", "Fy (N)", "load (N)", "load deg"
    );
    for b in &r.bearings {
        println!(
            "{:>16}  {:>5}  {:>9.4}  {:>12}  {:>12}  {:>12.3}  {:>9.1}",
            b.name,
            b.node,
            b.z_m,
            output::opt(Some(b.fx_n), 3),
            output::opt(Some(b.fy_n), 3),
            b.load_n,
            b.load_angle_deg
        );
    }
    println!(
        "{:>5}  {:>9}  {:>12}  {:>12}  {:>12}  {:>12}",
        "node", "z (m)", "x (um)", "y (um)", "dx/dz (mrad)", "dy/dz (mrad)"
    );
    for n in &r.nodes {
        println!(
            "{:>5}  {:>9}  {:>12}  {:>12}  {:>12}  {:>12}",
            n.node,
            output::opt(n.z_m, 4),
            output::opt(Some(n.x_m * 1e6), 4),
            output::opt(Some(n.y_m * 1e6), 4),
            output::opt(n.slope_x_rad.map(|v| v * 1e3), 5),
            output::opt(n.slope_y_rad.map(|v| v * 1e3), 5),
        );
    }
    println!(
        "largest shaft deflection {:.4} um, largest bending moment {:.4} N*m",
        r.max_deflection_m * 1e6,
        r.max_moment_n_m
    );
}

fn bearing_loads_toml(r: &StaticResult) -> String {
    let mut s = format!(
        "# static journal loads from `rotorlab static` on {} ({} supports, {:.0} rpm)\n\
         # load = force of the journal on the bearing; load_angle from +x towards +y\n",
        r.model,
        r.supports.as_str(),
        r.speed_rpm
    );
    // the journal loads a bearing calculator needs: seals and cross-couplings are not bearings
    for b in r
        .bearings
        .iter()
        .filter(|b| b.kind != ConnectionKind::Bearing)
    {
        s.push_str(&format!(
            "# '{}' (node {}) is not a bearing: its static force ({:.4} N) is left out\n",
            b.name, b.node, b.load_n
        ));
    }
    for b in r
        .bearings
        .iter()
        .filter(|b| b.kind == ConnectionKind::Bearing)
    {
        s.push_str(&format!(
            "\n[[bearing]]\nname = \"{}\"\nnode = {}\nload = \"{:.4} N\"\nload_angle = \"{:.3} deg\"\nload_x = \"{:.4} N\"\nload_y = \"{:.4} N\"\n",
            b.name, b.node, b.load_n, b.load_angle_deg, -b.fx_n, -b.fy_n
        ));
    }
    s
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let model = output::load(ctx, &a.model)?;
    let mut opts = StaticOptions {
        gravity: gravity(&a)?,
        supports: match a.supports {
            SupportsArg::Model => Supports::Model,
            SupportsArg::Rigid => Supports::Rigid,
        },
        ..Default::default()
    };
    if let Some(s) = &a.speed {
        opts.speed = output::speed("--speed", s)?;
    }
    for l in &a.loads {
        let (node, fx, fy) = specs::load(l)?;
        opts.loads.push(Load { node, fx, fy });
    }
    let r = static_analysis(&model, &opts)?;
    ctx.warn(&r.warnings);
    if a.json {
        output::print_json("static", &r)?;
    } else {
        print_table(&r);
    }
    if let Some(p) = &a.plot {
        output::write_figure(p, &rotorlab_report::forced::static_figure(&model, &r))?;
        if !a.json {
            println!("static diagrams written to {}", p.display());
        }
    }
    if let Some(p) = &a.bearing_loads {
        std::fs::write(p, bearing_loads_toml(&r))
            .with_context(|| format!("writing {}", p.display()))?;
        if !a.json {
            println!("bearing loads written to {}", p.display());
        }
    }
    Ok(())
}
