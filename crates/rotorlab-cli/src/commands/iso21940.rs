//! `rotorlab iso21940`

use crate::Failure;
use crate::output::{self, Context};
use crate::specs;
use anyhow::anyhow;
use rotorlab_core::units::{self, Quantity, rad_s_to_rpm};
use rotorlab_standards::iso21940::{
    self, EDITION, PlaneAllowance, allocate_two_planes, permissible_residual_unbalance_g_mm,
};
use serde::Serialize;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Balance quality grade G in mm/s, e.g. 6.3, G6.3 or "G 2.5"
    #[arg(long)]
    pub grade: String,
    /// Maximum service speed, with unit (e.g. 3000rpm)
    #[arg(long)]
    pub speed: String,
    /// Rotor mass (e.g. 100kg); or give --model
    #[arg(long, conflicts_with = "model")]
    pub mass: Option<String>,
    /// Rotor model: its mass (and centre of mass for --planes)
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Two correction planes as shaft nodes of --model (e.g. 2,5): U_per split by the lever rule
    #[arg(long, value_delimiter = ',')]
    pub planes: Option<Vec<String>>,
    /// Print one JSON object
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Plane {
    node: usize,
    z_m: f64,
    #[serde(flatten)]
    allowance: PlaneAllowance,
}

#[derive(Serialize)]
struct Output {
    edition: &'static str,
    grade_mm_s: f64,
    grade_examples: Option<&'static str>,
    mass_kg: f64,
    speed_rpm: f64,
    /// permissible residual unbalance, g·mm
    u_per_g_mm: f64,
    /// permissible specific unbalance e_per = U_per/m, µm (g·mm/kg)
    e_per_um: f64,
    mass_center_z_m: Option<f64>,
    planes: Vec<Plane>,
}

pub fn run(a: Args, ctx: &Context) -> Result<(), Failure> {
    let g_text = a.grade.trim().trim_start_matches(['G', 'g']).trim();
    let g: f64 = g_text
        .parse()
        .map_err(|_| anyhow!("--grade: '{}' is not a grade such as 6.3 or G2.5", a.grade))?;
    let speed = output::speed("--speed", &a.speed)?;
    let model = match &a.model {
        Some(p) => Some(output::load(ctx, p)?),
        None => None,
    };
    let mass = match (&a.mass, &model) {
        (Some(m), _) => units::parse(m, Quantity::Mass).map_err(|e| anyhow!("--mass: {e}"))?,
        (None, Some(m)) => m.rotor_mass(),
        (None, None) => return Err(anyhow!("give --mass (e.g. 100kg) or --model").into()),
    };
    let speed_rpm = rad_s_to_rpm(speed);
    let u = permissible_residual_unbalance_g_mm(g, mass, speed_rpm).map_err(|e| anyhow!("{e}"))?;
    let mut planes = Vec::new();
    let mut zc = None;
    if let Some(p) = &a.planes {
        let Some(m) = &model else {
            return Err(anyhow!("--planes needs --model (the planes are its shaft nodes)").into());
        };
        if p.len() != 2 {
            return Err(anyhow!("--planes takes two shaft nodes, e.g. --planes 2,5").into());
        }
        let mut nodes = Vec::new();
        for s in p {
            let n = specs::node("--planes", s)?;
            if n >= m.n_shaft_nodes() {
                return Err(anyhow!(
                    "--planes: node {n} does not exist; the shaft has nodes 0 to {}",
                    m.n_shaft_nodes() - 1
                )
                .into());
            }
            nodes.push(n);
        }
        if nodes[0] == nodes[1] {
            return Err(anyhow!(
                "--planes: the two correction planes coincide (both at node {}); give two different shaft nodes",
                nodes[0]
            )
            .into());
        }
        let z = m.mass_center();
        zc = Some(z);
        let (z1, z2) = (m.nodes_z[nodes[0]], m.nodes_z[nodes[1]]);
        if !((z1 <= z && z <= z2) || (z2 <= z && z <= z1)) || z1 == z2 {
            return Err(anyhow!(
                "--planes: the centre of mass (z = {z:.4} m) is not between the planes at z = {z1:.4} and {z2:.4} m; the allocation of ISO 21940-11 for outboard rotors is not implemented"
            )
            .into());
        }
        let al =
            allocate_two_planes(u, (z - z1).abs(), (z2 - z).abs()).map_err(|e| anyhow!("{e}"))?;
        for (i, n) in nodes.iter().enumerate() {
            planes.push(Plane {
                node: *n,
                z_m: m.nodes_z[*n],
                allowance: al[i],
            });
        }
    }
    let out = Output {
        edition: EDITION,
        grade_mm_s: g,
        grade_examples: iso21940::grade(g).map(|x| x.examples),
        mass_kg: mass,
        speed_rpm,
        u_per_g_mm: u,
        e_per_um: u / mass,
        mass_center_z_m: zc,
        planes,
    };
    if a.json {
        return output::print_json("iso21940", &out);
    }
    println!("{EDITION}: permissible residual unbalance U_per = 9549.3 G m / n (60000/2pi)");
    println!(
        "grade G {g} mm/s{}, rotor mass {mass:.3} kg, maximum service speed {speed_rpm:.1} rpm",
        out.grade_examples
            .map(|e| format!(" ({e})"))
            .unwrap_or_else(|| " (not a grade of Table 1)".into())
    );
    println!(
        "U_per = {:.2} g*mm  (e_per = {:.3} um, {:.4e} kg*m)",
        u,
        u / mass,
        u * 1e-6
    );
    if let Some(z) = zc {
        println!("centre of mass at z = {z:.4} m; allocation by the lever rule (30-70 % limits):");
        for p in &out.planes {
            println!(
                "  plane at node {} (z = {:.4} m): {:.2} g*mm ({:.1} %)",
                p.node,
                p.z_m,
                p.allowance.u_per_g_mm,
                p.allowance.share * 100.0
            );
        }
    }
    Ok(())
}
