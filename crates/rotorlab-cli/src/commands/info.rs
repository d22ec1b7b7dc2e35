//! `rotorlab info`

use crate::Failure;
use crate::output::{self, Context};
use rotorlab_core::coeff::CoefficientModel;
use rotorlab_lateral::RotorModel;
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Rotor model: native .toml/.json or a ROSS-saved file
    pub model: PathBuf,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
    /// Write the assembled M, C + ΩG and K (SI, DOF order of docs/conventions.md) as a linear
    /// model file for `rotorlab linear`
    #[arg(long, value_name = "FILE")]
    pub export: Option<std::path::PathBuf>,
    /// Rotor speed for --export (default 0 rpm); only with --export
    #[arg(long, requires = "export")]
    pub speed: Option<String>,
}

#[derive(Serialize)]
struct NodeInfo {
    node: usize,
    z_m: Option<f64>,
    kind: &'static str,
    name: Option<String>,
    components: Vec<String>,
}

#[derive(Serialize)]
struct Info {
    model: String,
    summary: String,
    ndof: usize,
    rotor_mass_kg: f64,
    length_m: f64,
    nodes: Vec<NodeInfo>,
    elements: usize,
    /// half-bandwidth of the shaft block of the assembled matrices (7 for nodes numbered along
    /// the shaft), and of the whole matrices (extra nodes add off-band entries)
    half_bandwidth_shaft: usize,
    half_bandwidth: usize,
    nonzeros: usize,
}

fn components(m: &RotorModel, n: usize) -> Vec<String> {
    let mut out = vec![];
    for d in m.disks.iter().filter(|d| d.node == n) {
        out.push(format!("disk '{}' ({:.3} kg)", d.name, d.mass));
    }
    for p in m.point_masses.iter().filter(|p| p.node == n) {
        out.push(format!(
            "mass '{}' ({:.3}/{:.3} kg)",
            p.name, p.mass.0, p.mass.1
        ));
    }
    for c in m.connections.iter().filter(|c| c.node == n) {
        let to = match c.to {
            Some(t) => format!("to node {t}"),
            None => "to ground".into(),
        };
        let kind = match &c.coefficients {
            CoefficientModel::Constant(_) => "constant",
            CoefficientModel::Table(t) if t.is_frequency_dependent() => {
                if t.is_speed_independent() {
                    "frequency table"
                } else {
                    "speed x frequency table"
                }
            }
            CoefficientModel::Table(_) => "speed table",
        };
        // the kind in lower case, the name as written
        out.push(format!(
            "{} '{}' {to}, {kind}",
            format!("{:?}", c.kind).to_lowercase(),
            c.name
        ));
    }
    out
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let m = output::load(ctx, &a.model)?;
    let nodes: Vec<NodeInfo> = (0..m.n_nodes())
        .map(|n| NodeInfo {
            node: n,
            z_m: m.is_shaft_node(n).then(|| m.nodes_z[n]),
            kind: if m.is_shaft_node(n) {
                "shaft"
            } else {
                "support"
            },
            name: (!m.is_shaft_node(n)).then(|| m.extra_nodes[n - m.n_shaft_nodes()].name.clone()),
            components: components(&m, n),
        })
        .collect();
    let asm = rotorlab_lateral::assembly::Assembly::new(&m)?;
    if let Some(path) = &a.export {
        let speed = a
            .speed
            .as_deref()
            .map(|s| output::speed("--speed", s))
            .transpose()?
            .unwrap_or(0.0);
        let sm = asm.at_speed(&m, speed)?;
        ctx.warn(&sm.warnings);
        let lm = asm.linear_model(&sm)?;
        let rows = |x: &rotorlab_core::faer::Mat<f64>| -> Vec<Vec<f64>> {
            (0..x.nrows())
                .map(|i| (0..x.ncols()).map(|j| x[(i, j)]).collect())
                .collect()
        };
        let names: Vec<String> = (0..m.n_nodes())
            .flat_map(|n| {
                let labels: &[&str] = if m.is_shaft_node(n) {
                    &["x", "y", "alpha", "beta"]
                } else {
                    &["x", "y"]
                };
                labels
                    .iter()
                    .map(move |l| format!("{l}{n}"))
                    .collect::<Vec<_>>()
            })
            .collect();
        let file = serde_json::json!({
            "title": format!("{} at {:.1} rpm (C includes the gyroscopic term)", m.name, rotorlab_core::units::rad_s_to_rpm(speed)),
            "dof_names": names,
            "m": rows(&lm.m),
            "c": rows(&lm.c),
            "k": rows(&lm.k),
        });
        let text = if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            serde_json::to_string_pretty(&file)?
        } else {
            toml::to_string(&file).map_err(|e| anyhow::anyhow!("writing TOML: {e}"))?
        };
        std::fs::write(path, text)
            .map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))?;
    }
    let info = Info {
        half_bandwidth_shaft: asm.pattern.leading_half_bandwidth(asm.n_shaft_dofs),
        half_bandwidth: asm.pattern.half_bandwidth(),
        nonzeros: asm.pattern.nnz(),
        model: m.name.clone(),
        summary: m.summary(),
        ndof: m.ndof(),
        rotor_mass_kg: m.rotor_mass(),
        length_m: m.length(),
        nodes,
        elements: m.elements.len(),
    };
    if a.json {
        return output::print_json("info", &info);
    }
    println!("{}", info.summary);
    println!(
        "assembled matrices: {} x {}, {} stored entries, half-bandwidth {} (shaft block {})",
        info.ndof, info.ndof, info.nonzeros, info.half_bandwidth, info.half_bandwidth_shaft
    );
    println!("{:>5}  {:>10}  {:>8}  components", "node", "z (m)", "kind");
    for n in &info.nodes {
        println!(
            "{:>5}  {:>10}  {:>8}  {}",
            n.node,
            output::opt(n.z_m, 4),
            n.kind,
            n.name
                .iter()
                .cloned()
                .chain(n.components.iter().cloned())
                .collect::<Vec<_>>()
                .join("; ")
        );
    }
    Ok(())
}
