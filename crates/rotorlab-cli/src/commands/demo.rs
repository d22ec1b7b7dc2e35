//! `rotorlab demo`: a complete study on a built-in example: modes, Campbell diagram and
//! critical speeds, stability, critical speed map, static deflection and bearing loads, and
//! the unbalance response to the ISO 21940-11 G 2.5 permissible unbalance.

use crate::Failure;
use crate::output::{self, Context};
use anyhow::Context as _;
use rotorlab_lateral::analysis::campbell::ThresholdKind;
use rotorlab_lateral::analysis::campbell::{CampbellOptions, campbell};
use rotorlab_lateral::analysis::modal::{ModalOptions, modal};
use rotorlab_lateral::analysis::response::{Unbalance, UnbalanceOptions, unbalance_response};
use rotorlab_lateral::analysis::statics::{StaticOptions, static_analysis};
use rotorlab_lateral::analysis::ucs::{UcsOptions, ucs};
use rotorlab_lateral::parse_model;
use std::path::PathBuf;

/// The built-in examples (the files of examples/ compiled into the binary).
pub const EXAMPLES: [(&str, &str); 4] = [
    (
        "pedestal",
        include_str!("../../../../examples/pedestal_rotor.toml"),
    ),
    (
        "friswell",
        include_str!("../../../../examples/friswell_5_9_1.toml"),
    ),
    (
        "nelson",
        include_str!("../../../../examples/nelson_mcvaugh.toml"),
    ),
    (
        "three-mass",
        include_str!("../../../../examples/three_mass_rotor.toml"),
    ),
];

#[derive(clap::Args)]
pub struct Args {
    /// Folder for the results (created if needed)
    #[arg(long, default_value = "rotorlab-demo")]
    pub out: PathBuf,
    /// Built-in example: pedestal, friswell, nelson or three-mass
    #[arg(long, default_value = "pedestal")]
    pub example: String,
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let (name, text) = EXAMPLES
        .iter()
        .find(|(n, _)| *n == a.example)
        .ok_or_else(|| {
            anyhow::anyhow!(
                "unknown example '{}'; choose one of: {}",
                a.example,
                EXAMPLES.iter().map(|e| e.0).collect::<Vec<_>>().join(", ")
            )
        })?;
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let model_path = a.out.join(format!("{name}.toml"));
    std::fs::write(&model_path, text)
        .with_context(|| format!("writing {}", model_path.display()))?;
    let model = parse_model(text, &model_path.display().to_string())?;
    println!("{}\n", model.summary());
    let speed = model.analysis.speed.unwrap_or(0.0);
    let n_modes = model.analysis.modes.unwrap_or(8);
    let m = modal(
        &model,
        speed,
        &ModalOptions {
            n_modes,
            ..Default::default()
        },
    )?;
    ctx.warn(&m.warnings);
    super::modal::print_table(&m);
    std::fs::write(a.out.join("modal.json"), output::json_string("modal", &m)?)?;
    output::write_figure(
        &a.out.join("mode_shapes.svg"),
        &rotorlab_report::lateral::mode_shapes_figure(&model, &m, 8),
    )?;
    println!();
    let speeds = model
        .analysis
        .speeds
        .clone()
        .unwrap_or_else(|| (0..=50).map(|i| i as f64 * 20.0).collect());
    let c = campbell(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes,
            orders: model.analysis.orders.clone().unwrap_or_else(|| vec![1.0]),
            ..Default::default()
        },
    )?;
    ctx.warn(&c.warnings);
    super::campbell::print_table(&c);
    std::fs::write(
        a.out.join("campbell.json"),
        output::json_string("campbell", &c)?,
    )?;
    output::write_chart(
        &a.out.join("campbell.svg"),
        &rotorlab_report::lateral::campbell_chart(&c),
    )?;
    println!();
    let u = ucs(&model, &UcsOptions::default())?;
    ctx.warn(&u.warnings);
    super::ucs::print_table(&u);
    std::fs::write(a.out.join("ucs.json"), output::json_string("ucs", &u)?)?;
    output::write_chart(
        &a.out.join("ucs.svg"),
        &rotorlab_report::lateral::ucs_chart(&u),
    )?;
    // stability: the Campbell analysis's thresholds
    println!();
    match c.thresholds.iter().find(|t| t.kind == ThresholdKind::Onset) {
        Some(t) => println!(
            "stability: mode {} ({}) becomes unstable at {:.1} rpm, whirling at {:.3} Hz",
            t.mode,
            t.whirl.map(|w| w.as_str()).unwrap_or("-"),
            t.speed_rpm,
            t.frequency_hz
        ),
        None => println!("stability: no mode crosses log dec = 0 in the speed range"),
    }
    // static deflection and bearing loads
    println!();
    let st = static_analysis(&model, &StaticOptions::default())?;
    ctx.warn(&st.warnings);
    super::statics::print_table(&st);
    std::fs::write(
        a.out.join("static.json"),
        output::json_string("static", &st)?,
    )?;
    output::write_figure(
        &a.out.join("static.svg"),
        &rotorlab_report::forced::static_figure(&model, &st),
    )?;
    // unbalance response: the ISO 21940-11 G 2.5 permissible unbalance at the shaft node
    // nearest the centre of mass, over the Campbell speeds
    println!();
    let top = speeds.last().copied().unwrap_or(0.0).max(1.0);
    let u_g_mm = rotorlab_standards::iso21940::permissible_residual_unbalance_g_mm(
        2.5,
        model.rotor_mass(),
        rotorlab_core::units::rad_s_to_rpm(top),
    )
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    let zc = model.mass_center();
    let node = (0..model.n_shaft_nodes())
        .min_by(|x, y| {
            (model.nodes_z[*x] - zc)
                .abs()
                .total_cmp(&(model.nodes_z[*y] - zc).abs())
        })
        .unwrap_or(0);
    println!(
        "unbalance: ISO 21940-11 G 2.5 at {:.0} rpm = {u_g_mm:.1} g*mm at node {node} (centre of mass)",
        rotorlab_core::units::rad_s_to_rpm(top)
    );
    let mut probes = Vec::new();
    for b in model.bearings().filter(|b| {
        b.kind == rotorlab_lateral::model::ConnectionKind::Bearing && model.is_shaft_node(b.node)
    }) {
        for (d, ang) in [("x", 0.0), ("y", std::f64::consts::FRAC_PI_2)] {
            probes.push(rotorlab_lateral::analysis::response::Probe {
                label: format!("{}{d}", b.node),
                node: b.node,
                angle: ang,
            });
        }
    }
    let uo = UnbalanceOptions {
        unbalances: vec![Unbalance {
            node,
            magnitude: u_g_mm * 1e-6,
            angle: 0.0,
        }],
        probes,
        parallel: true,
        ..Default::default()
    };
    let fine: Vec<f64> = (0..=200).map(|i| top * i as f64 / 200.0).collect();
    let ur = unbalance_response(&model, &fine, &uo)?;
    ctx.warn(&ur.warnings);
    super::unbalance::print_table(&ur, &uo);
    std::fs::write(
        a.out.join("unbalance.json"),
        output::json_string("unbalance", &ur)?,
    )?;
    output::write_figure(
        &a.out.join("bode.svg"),
        &rotorlab_report::forced::bode_figure(&ur),
    )?;
    println!(
        "\nresults in {}: {name}.toml, modal.json, mode_shapes.svg, campbell.json, campbell.svg, ucs.json, ucs.svg, static.json, static.svg, unbalance.json, bode.svg",
        a.out.display()
    );
    Ok(())
}
