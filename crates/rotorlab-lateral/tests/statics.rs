//! Static analysis against beam theory.

mod common;
use common::*;
use rotorlab_lateral::analysis::statics::{
    Load, STANDARD_GRAVITY, StaticOptions, StaticResult, Supports, static_analysis,
};
use rotorlab_lateral::native::parse;
use std::f64::consts::PI;

const E: f64 = 200e9;
const RHO: f64 = 7800.0;
const D: f64 = 0.05;

/// Uniform 50 mm steel shaft, Euler–Bernoulli, consistent mass (its gravity load is then the
/// consistent load of a uniform w and the nodal deflections of the cubic elements are exact),
/// bearings at the given positions with stiffness k.
fn beam(
    length: f64,
    elements: usize,
    bearings: &[f64],
    k: &str,
    beam: &str,
    extra: &str,
) -> String {
    let mut s = format!(
        r#"
[elements]
beam = "{beam}"
mass = "consistent"
rotary_inertia = false
[[materials]]
name = "st"
E = "{E} Pa"
nu = 0.3
density = "{RHO} kg/m^3"
[[shaft]]
length = "{length} m"
od = "{D} m"
material = "st"
elements = {elements}
"#
    );
    for z in bearings {
        s.push_str(&format!("[[bearings]]\nz = \"{z} m\"\nk = \"{k}\"\n"));
    }
    s.push_str(extra);
    s
}

fn w_ei() -> (f64, f64) {
    let a = PI * D * D / 4.0;
    let i = PI * D.powi(4) / 64.0;
    (RHO * a * STANDARD_GRAVITY, E * i)
}

fn run(text: &str, supports: Supports) -> StaticResult {
    let model = parse(text, "beam.toml").unwrap();
    static_analysis(
        &model,
        &StaticOptions {
            supports,
            ..Default::default()
        },
    )
    .unwrap()
}

/// Moment at station nearest z (the right end of the element ending there, or the left end
/// of the first element).
fn moment_y_at(r: &StaticResult, z: f64) -> f64 {
    let i = r
        .forces
        .z_m
        .iter()
        .position(|s| (s - z).abs() < 1e-9)
        .expect("station");
    r.forces.moment_y_n_m[i][0]
}

/// Simply supported uniform beam under its own weight w (gravity −y), rigid supports:
/// deflection w z (L³ − 2 L z² + z³)/(24 EI) at every node (5wL⁴/384EI at mid-span),
/// reactions wL/2, bending moment w z (L − z)/2 (wL²/8 at mid-span), shear ±wL/2 at the ends.
/// Exact for cubic elements with consistent loads: checked to 1e-9.
#[test]
fn simply_supported_under_gravity() {
    let l = 1.0;
    let (w, ei) = w_ei();
    let r = run(
        &beam(l, 20, &[0.0, l], "1e9 N/m", "euler-bernoulli", ""),
        Supports::Rigid,
    );
    for n in &r.nodes {
        let z = n.z_m.unwrap();
        let want = -w * z * (l.powi(3) - 2.0 * l * z * z + z.powi(3)) / (24.0 * ei);
        assert!(
            (n.y_m - want).abs() < 1e-9 * 5.0 * w * l.powi(4) / (384.0 * ei),
            "z {z}: {} vs {want}",
            n.y_m
        );
        assert!(n.x_m.abs() < 1e-15);
    }
    assert!(rel(r.max_deflection_m, 5.0 * w * l.powi(4) / (384.0 * ei)) < 1e-9);
    for b in &r.bearings {
        assert!(rel(b.fy_n, w * l / 2.0) < 1e-9, "{}", b.fy_n);
        assert!(rel(b.load_n, w * l / 2.0) < 1e-9);
        assert!(
            (b.load_angle_deg + 90.0).abs() < 1e-9,
            "load points down: {}",
            b.load_angle_deg
        );
    }
    for (i, &z) in r.forces.z_m.iter().enumerate() {
        let want = w * z * (l - z) / 2.0;
        assert!(
            (r.forces.moment_y_n_m[i][0] - want).abs() < 1e-9 * w * l * l / 8.0,
            "z {z}"
        );
        // shear V = dM/dz = w (L/2 − z)
        assert!((r.forces.shear_y_n[i][0] - w * (l / 2.0 - z)).abs() < 1e-9 * w * l);
    }
    assert!(rel(r.max_moment_n_m, w * l * l / 8.0) < 1e-9);
    // equilibrium: the reactions carry the weight
    assert!(
        rel(r.ground_reaction_n[1], -r.applied_n[1]) < 1e-10,
        "{:?} {:?}",
        r.ground_reaction_n,
        r.applied_n
    );
    assert!(rel(-r.applied_n[1], w * l) < 1e-12);
}

/// The same beam on springs k: every node sinks by the bearing deflection (wL/2)/k more.
#[test]
fn simply_supported_on_springs() {
    let l = 1.0;
    let (w, ei) = w_ei();
    let k = 2e7;
    let r = run(
        &beam(l, 20, &[0.0, l], &format!("{k} N/m"), "euler-bernoulli", ""),
        Supports::Model,
    );
    for n in &r.nodes {
        let z = n.z_m.unwrap();
        let want =
            -w * z * (l.powi(3) - 2.0 * l * z * z + z.powi(3)) / (24.0 * ei) - w * l / 2.0 / k;
        assert!(
            (n.y_m - want).abs() < 1e-9 * want.abs(),
            "z {z}: {} vs {want}",
            n.y_m
        );
    }
    for b in &r.bearings {
        assert!(rel(b.fy_n, w * l / 2.0) < 1e-9);
    }
}

/// Two equal spans on three rigid supports (a continuous beam, statically indeterminate):
/// reactions 3wL/8, 10wL/8, 3wL/8, hogging moment −wL²/8 over the middle support, and the
/// propped-cantilever deflection w (L³z − 3Lz³ + 2z⁴)/(48 EI) in each span.
#[test]
fn three_bearing_continuous_beam() {
    let l = 0.8;
    let (w, ei) = w_ei();
    let r = run(
        &beam(
            2.0 * l,
            32,
            &[0.0, l, 2.0 * l],
            "1e9 N/m",
            "euler-bernoulli",
            "",
        ),
        Supports::Rigid,
    );
    let want = [3.0 / 8.0, 10.0 / 8.0, 3.0 / 8.0];
    for (b, f) in r.bearings.iter().zip(want) {
        assert!(
            rel(b.fy_n, f * w * l) < 1e-9,
            "{}: {} vs {}",
            b.name,
            b.fy_n,
            f * w * l
        );
    }
    assert!(rel(moment_y_at(&r, l), -w * l * l / 8.0) < 1e-9);
    let scale = w * l.powi(4) / (185.0 * ei);
    for n in &r.nodes {
        let z0 = n.z_m.unwrap();
        let z = if z0 <= l { z0 } else { 2.0 * l - z0 };
        let want = -w * (l.powi(3) * z - 3.0 * l * z.powi(3) + 2.0 * z.powi(4)) / (48.0 * ei);
        assert!(
            (n.y_m - want).abs() < 1e-9 * scale,
            "z {z0}: {} vs {want}",
            n.y_m
        );
    }
    // the largest span deflection, wL⁴/(185 EI) at 0.4215 L, is matched by the nearest node
    assert!(rel(r.max_deflection_m, scale) < 0.01);
}

/// A point load P at mid-span (no gravity) and a disk: PL³/48EI under the load; the disk's
/// weight adds its own mid-span load; gravity along −x deflects in x.
#[test]
fn point_loads_disks_and_gravity_direction() {
    let l = 1.0;
    let (w, ei) = w_ei();
    let model = parse(
        &beam(
            l,
            10,
            &[0.0, l],
            "1e9 N/m",
            "euler-bernoulli",
            "[[disks]]\nz = \"0.5 m\"\nmass = \"20 kg\"\n",
        ),
        "b.toml",
    )
    .unwrap();
    let p = 1000.0;
    let r = static_analysis(
        &model,
        &StaticOptions {
            gravity: [0.0, 0.0],
            loads: vec![Load {
                node: 5,
                fx: 0.0,
                fy: -p,
            }],
            supports: Supports::Rigid,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(rel(-r.nodes[5].y_m, p * l.powi(3) / (48.0 * ei)) < 1e-9);
    // shear jumps by P under the load: +P/2 left of it, −P/2 right of it
    let i = r
        .forces
        .z_m
        .iter()
        .position(|z| (z - 0.5).abs() < 1e-9)
        .unwrap();
    assert!(rel(r.forces.shear_y_n[i][0], p / 2.0) < 1e-9);
    assert!(rel(r.forces.shear_y_n[i + 1][0], -p / 2.0) < 1e-9);
    // gravity along −x: the disk weight and the shaft weight deflect the rotor in −x only
    let r = static_analysis(
        &model,
        &StaticOptions {
            gravity: [-STANDARD_GRAVITY, 0.0],
            supports: Supports::Rigid,
            ..Default::default()
        },
    )
    .unwrap();
    let wd = 20.0 * STANDARD_GRAVITY;
    let want = wd * l.powi(3) / (48.0 * ei) + 5.0 * w * l.powi(4) / (384.0 * ei);
    assert!(rel(-r.nodes[5].x_m, want) < 1e-9);
    assert!(r.nodes[5].y_m.abs() < 1e-15);
    for b in &r.bearings {
        assert!(rel(b.fx_n, (wd + w * l) / 2.0) < 1e-9);
        assert!((b.load_angle_deg.abs() - 180.0).abs() < 1e-9);
    }
}

/// Timoshenko: the mid-span deflection of the simply supported beam gains the shear term
/// wL²/(8κGA) (κ the model's shear coefficient, here fixed at 0.9).
#[test]
fn timoshenko_shear_deflection() {
    let l = 0.5;
    let (w, ei) = w_ei();
    let text = beam(l, 20, &[0.0, l], "1e9 N/m", "timoshenko", "").replace(
        "rotary_inertia = false",
        "rotary_inertia = false\nshear_coefficient = 0.9",
    );
    let r = run(&text, Supports::Rigid);
    let g = E / (2.0 * 1.3);
    let a = PI * D * D / 4.0;
    let want = 5.0 * w * l.powi(4) / (384.0 * ei) + w * l * l / (8.0 * 0.9 * g * a);
    assert!(
        rel(-r.nodes[10].y_m, want) < 1e-6,
        "{} vs {want}",
        -r.nodes[10].y_m
    );
}

/// Bad input: a rotor on a single bearing, a load on a missing node.
#[test]
fn static_bad_input() {
    let model = parse(
        &beam(1.0, 4, &[0.5], "1e8 N/m", "euler-bernoulli", ""),
        "b.toml",
    )
    .unwrap();
    let e = static_analysis(&model, &StaticOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("not statically supported in x"), "{e}");
    let e = static_analysis(
        &model,
        &StaticOptions {
            supports: Supports::Rigid,
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("two or more"), "{e}");
    let model = parse(
        &beam(1.0, 4, &[0.0, 1.0], "1e8 N/m", "euler-bernoulli", ""),
        "b.toml",
    )
    .unwrap();
    let e = static_analysis(
        &model,
        &StaticOptions {
            loads: vec![Load {
                node: 9,
                fx: 0.0,
                fy: 1.0,
            }],
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("load[0]") && e.contains("node 9"), "{e}");
}

/// ROSS 3.1.0 `Rotor.run_static()` on its `rotor_example` (saved as
/// testdata/reference/rotor_example.ross.toml), run here on 2026-12-14: ROSS pins the bearing
/// nodes (deformation there ~1e-18 m), so compare with rigid supports. ROSS uses g = 9.8065 m/s²,
/// rotorlab 9.80665: its numbers are scaled by the ratio. Tolerance 1e-7: both are exact
/// beam-element solutions of the same model (observed ~1e-10).
#[test]
fn ross_rotor_example_static() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../testdata/reference/rotor_example.ross.toml");
    let model = rotorlab_lateral::load_model(&path).unwrap();
    let r = static_analysis(
        &model,
        &StaticOptions {
            supports: Supports::Rigid,
            ..Default::default()
        },
    )
    .unwrap();
    let g = STANDARD_GRAVITY / 9.8065;
    let ross_bearing = 432.377_430_544_314_4 * g;
    let ross_defl = [
        0.0,
        -3.739_482_62e-4,
        -6.487_594_79e-4,
        -7.459_727_47e-4,
        -6.487_594_79e-4,
        -3.739_482_62e-4,
        0.0,
    ];
    let ross_moment_max = 202.090_431_98 * g;
    for b in &r.bearings {
        assert!(
            rel(b.fy_n, ross_bearing) < 1e-7,
            "{} vs {ross_bearing}",
            b.fy_n
        );
    }
    for (n, want) in r.nodes.iter().zip(ross_defl) {
        let want = want * g;
        assert!(
            (n.y_m - want).abs() < 1e-7 * 7.46e-4,
            "node {}: {} vs {want}",
            n.node,
            n.y_m
        );
    }
    // ROSS reports the sagging moment as negative; rotorlab's M = EI y'' is positive there
    assert!(
        rel(r.max_moment_n_m, ross_moment_max) < 1e-7,
        "{}",
        r.max_moment_n_m
    );
}
