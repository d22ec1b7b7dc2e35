//! Unbalance response against closed forms and the Friswell 5.9.1 reference.

mod common;
use common::*;
use faer::c64;
use rotorlab_lateral::analysis::response::{
    Amplitude, Probe, Unbalance, UnbalanceOptions, unbalance_response,
};
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::load_model;
use rotorlab_lateral::native::parse;
use std::f64::consts::PI;

/// testdata/reference/friswell_5_9_1.json: complex response at nodes 0, 2, 4, 6 and four speeds
/// to 1e-4 kg·m at node 2 (ROSS 3.1.0): acceptance 0.1 %, checked to 1e-7.
#[test]
fn friswell_unbalance_response() {
    let model = load_model(&repo("examples/friswell_5_9_1.toml")).unwrap();
    let r = json("testdata/reference/friswell_5_9_1.json");
    let ur = &r["unbalance_response"];
    let speeds: Vec<f64> = ur["speeds_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let res = unbalance_response(
        &model,
        &speeds,
        &UnbalanceOptions {
            unbalances: vec![Unbalance {
                node: 2,
                magnitude: 1e-4,
                angle: 0.0,
            }],
            nodes: Some(vec![0, 2, 4, 6]),
            ..Default::default()
        },
    )
    .unwrap();
    for nr in &res.nodes {
        let want = &ur["response"][nr.node.to_string()];
        for (dir, got) in [("x", &nr.x), ("y", &nr.y)] {
            for (s, w) in want[dir].as_array().unwrap().iter().enumerate() {
                let w = c64::new(w["re"].as_f64().unwrap(), w["im"].as_f64().unwrap());
                let g = c64::new(got[s][0], got[s][1]);
                assert!(
                    (g - w).norm() < 1e-7 * w.norm(),
                    "node {} {dir} at {} rad/s: {g} vs {w}",
                    nr.node,
                    speeds[s]
                );
            }
        }
    }
}

fn jeffcott(kb: &str, cdisk: &str, kx_y: Option<(&str, &str)>) -> String {
    let bearing = match kx_y {
        None => format!("k = \"{kb}\""),
        Some((kx, ky)) => format!("kxx = \"{kx}\"\nkyy = \"{ky}\""),
    };
    format!(
        r#"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
gyroscopic = false
[[materials]]
name = "massless"
E = "211 GPa"
nu = 0.3
density = "1e-9 kg/m^3"
[[shaft]]
length = "0.8 m"
od = "20 mm"
material = "massless"
elements = 2
[[disks]]
z = "0.4 m"
mass = "10 kg"
[[seals]]
name = "disk damper"
z = "0.4 m"
c = "{cdisk}"
[[bearings]]
z = "0 m"
{bearing}
[[bearings]]
z = "0.8 m"
{bearing}
"#
    )
}

/// Jeffcott rotor (massless shaft, central disk m, viscous damping c at the disk): the disk
/// moves as m x'' + c x' + k x = U Ω² e^{iΩt}: |X| = (U/m) r²/√((1−r²)² + (2ζr)²), phase lag
/// atan2(2ζr, 1−r²) — 90° at resonance and |X| → U/m at high speed.
#[test]
fn jeffcott_amplitude_and_phase() {
    let (m, u) = (10.0, 1e-4);
    let e = 211e9;
    let i = PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * e * i / 0.8f64.powi(3);
    let kb = 1e13;
    let k = 1.0 / (1.0 / ks + 1.0 / (2.0 * kb));
    let wn = (k / m).sqrt();
    let zeta = 0.05;
    let c = 2.0 * zeta * (k * m).sqrt();
    let model = parse(
        &jeffcott(&format!("{kb} N/m"), &format!("{c} N*s/m"), None),
        "jeffcott.toml",
    )
    .unwrap();
    let speeds: Vec<f64> = vec![0.2 * wn, 0.5 * wn, wn, 2.0 * wn, 30.0 * wn];
    let res = unbalance_response(
        &model,
        &speeds,
        &UnbalanceOptions {
            unbalances: vec![Unbalance {
                node: 1,
                magnitude: u,
                angle: 0.0,
            }],
            probes: vec![Probe {
                label: "x".into(),
                node: 1,
                angle: 0.0,
            }],
            amplitude: Amplitude::ZeroPeak,
            ..Default::default()
        },
    )
    .unwrap();
    let p = &res.probes[0];
    for (s, w) in speeds.iter().enumerate() {
        let r = w / wn;
        let amp = u / m * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        let lag = (2.0 * zeta * r).atan2(1.0 - r * r).to_degrees();
        assert!(
            rel(p.amplitude_m[s], amp) < 1e-7,
            "r = {r}: {} vs {amp}",
            p.amplitude_m[s]
        );
        assert!(
            (p.phase_lag_deg[s] - lag).abs() < 1e-5,
            "r = {r}: lag {} vs {lag}",
            p.phase_lag_deg[s]
        );
    }
    assert!((p.phase_lag_deg[2] - 90.0).abs() < 1e-5);
    assert!(
        rel(p.amplitude_m[4], u / m) < 2e-3,
        "high-speed limit e = U/m"
    );
    // the orbit is a forward circle
    let nr = &res.nodes[0];
    assert!(nr.whirl.iter().all(|w| *w == Some(Whirl::Forward)));
    assert!(rel(nr.major_m[2], nr.minor_m[2]) < 1e-9);
}

/// Anisotropic supports: x and y uncouple, X = UΩ²/(k_x − mΩ²), Y = −i UΩ²/(k_y − mΩ²): the
/// orbit axes are |X| and |Y| along x and y, and the precession is backward between the two
/// critical speeds (k_x/m)^½ and (k_y/m)^½, forward elsewhere.
#[test]
fn anisotropic_jeffcott_orbits() {
    let (m, u) = (10.0, 1e-4);
    let e = 211e9;
    let i = PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * e * i / 0.8f64.powi(3);
    let (kbx, kby) = (5e4, 2e5);
    let kx = 1.0 / (1.0 / ks + 1.0 / (2.0 * kbx));
    let ky = 1.0 / (1.0 / ks + 1.0 / (2.0 * kby));
    let (wx, wy) = ((kx / m).sqrt(), (ky / m).sqrt());
    let model = parse(
        &jeffcott(
            "0 N/m",
            "0 N*s/m",
            Some((&format!("{kbx} N/m"), &format!("{kby} N/m"))),
        ),
        "aniso.toml",
    )
    .unwrap();
    let speeds: Vec<f64> = vec![0.5 * wx, 0.5 * (wx + wy), 1.5 * wy, 3.0 * wy];
    let res = unbalance_response(
        &model,
        &speeds,
        &UnbalanceOptions {
            unbalances: vec![Unbalance {
                node: 1,
                magnitude: u,
                angle: 0.0,
            }],
            nodes: Some(vec![1]),
            ..Default::default()
        },
    )
    .unwrap();
    let nr = &res.nodes[0];
    for (s, w) in speeds.iter().enumerate() {
        let x = u * w * w / (kx - m * w * w);
        let y = u * w * w / (ky - m * w * w);
        assert!((nr.x[s][0] - x).abs() < 1e-8 * x.abs() && nr.x[s][1].abs() < 1e-9 * x.abs());
        assert!((nr.y[s][1] + y).abs() < 1e-8 * y.abs() && nr.y[s][0].abs() < 1e-9 * y.abs());
        let (a, b) = (x.abs().max(y.abs()), x.abs().min(y.abs()));
        assert!(rel(nr.major_m[s], a) < 1e-8 && rel(nr.minor_m[s], b) < 1e-8);
        let backward = *w > wx && *w < wy;
        let want = if backward {
            Whirl::Backward
        } else {
            Whirl::Forward
        };
        assert_eq!(nr.whirl[s], Some(want), "at Ω = {w} (criticals {wx}, {wy})");
        // the major axis lies along x where |X| > |Y|, along y otherwise
        let inc = nr.inclination_deg[s].abs();
        if x.abs() > y.abs() {
            assert!(inc < 1e-6, "{inc}");
        } else {
            assert!((inc - 90.0).abs() < 1e-6, "{inc}");
        }
    }
}

/// Moment (couple) unbalance on a disk at the middle of a massless, simply supported shaft:
/// by symmetry the tilt decouples from the translation, and the forward synchronous tilt is
/// the 1-DOF closed form `dx/dz = U_m Ω² e^{iθ} / (k_θ − (I_t − I_p) Ω²)` with the tilt
/// stiffness `1/k_θ = L/(12EI) + 2/(L² k_b)` (a midspan couple on the beam plus the couple's
/// reactions on the two bearings); `dy/dz` lags it by 90° (the moment rotates forward), and
/// the disk centre does not move. The gyroscopic term enters as `I_t − I_p`: a sign error in
/// the gyroscopic matrix or in the moment's direction of rotation would give `I_t + I_p`.
/// A skewed disk gives `U_m = (I_t − I_p) τ`. Undamped, away from the critical. Tolerance
/// 1e-8 (exact model, rounding).
#[test]
fn moment_unbalance_tilt_closed_form() {
    use rotorlab_lateral::analysis::response::MomentUnbalance;
    let (e, l, kb, it, ip) = (211e9, 0.8, 1e9, 0.05, 0.02);
    let text = format!(
        r#"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
[[materials]]
name = "light"
E = "{e} Pa"
nu = 0.3
density = "0 kg/m^3"
[[shaft]]
length = "{l} m"
od = "20 mm"
material = "light"
elements = 8
[[disks]]
z = "0.4 m"
mass = "10 kg"
ip = "{ip} kg*m^2"
it = "{it} kg*m^2"
[[bearings]]
z = "0 m"
k = "{kb} N/m"
[[bearings]]
z = "{l} m"
k = "{kb} N/m"
"#
    );
    let m = parse(&text, "tilt.toml").unwrap();
    let i = PI * 0.02f64.powi(4) / 64.0;
    let k_theta = 1.0 / (l / (12.0 * e * i) + 2.0 / (l * l * kb));
    let tau = 0.2f64.to_radians();
    let angle = 0.7;
    let u = MomentUnbalance::skewed_disk(4, ip, it, tau, angle);
    assert!(rel(u.magnitude, (it - ip) * tau) < 1e-15);
    // undamped: speeds below and above the forward tilt critical √(k_θ/(I_t − I_p))
    let wc = (k_theta / (it - ip)).sqrt();
    let speeds: Vec<f64> = [0.3, 0.7, 1.4, 3.0].iter().map(|f| f * wc).collect();
    let r = unbalance_response(
        &m,
        &speeds,
        &UnbalanceOptions {
            moments: vec![u],
            nodes: Some(vec![4]),
            ..Default::default()
        },
    )
    .unwrap();
    let n = &r.nodes[0];
    let (sx, sy) = (n.slope_x.as_ref().unwrap(), n.slope_y.as_ref().unwrap());
    for (k, &w) in speeds.iter().enumerate() {
        let want = c64::from_polar(u.magnitude * w * w, angle) / (k_theta - (it - ip) * w * w);
        let got = c64::new(sx[k][0], sx[k][1]);
        assert!(
            (got - want).norm() < 1e-8 * want.norm(),
            "{w}: {got} vs {want}"
        );
        let gy = c64::new(sy[k][0], sy[k][1]);
        assert!((gy - want * c64::new(0.0, -1.0)).norm() < 1e-8 * want.norm());
        let x = c64::new(n.x[k][0], n.x[k][1]);
        assert!(x.norm() < 1e-9 * want.norm() * l);
    }
}

/// ROSS 3.1.0 `run_unbalance_response` on its feature example (layers, PCHIP speed tables, a
/// seal, a pedestal) and its tapered example (taper, cross-coupled bearings, rotor Rayleigh
/// damping), imported from the ROSS files: the complex x and y response at every shaft node,
/// two unbalances, 12 speeds (testdata/ross/unbalance_response.json, tools/ross/
/// unbalance_response.py). Tolerance 1e-6 relative to the largest response of the case at
/// that speed: the same formulation through the importer (observed below 1e-10).
#[test]
fn ross_examples_unbalance_response() {
    let r = json("testdata/ross/unbalance_response.json");
    for case in r["cases"].as_array().unwrap() {
        let model = load_model(&repo(case["model_file"].as_str().unwrap())).unwrap();
        let speeds: Vec<f64> = case["speeds_rad_s"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let f = |k: &str| -> Vec<f64> {
            case[k]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        };
        let nodes: Vec<usize> = case["unbalance_nodes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        let (mags, phases) = (f("unbalance_magnitude_kg_m"), f("unbalance_phase_rad"));
        let opts = UnbalanceOptions {
            unbalances: nodes
                .iter()
                .zip(mags.iter().zip(&phases))
                .map(|(&node, (&magnitude, &angle))| Unbalance {
                    node,
                    magnitude,
                    angle,
                })
                .collect(),
            nodes: Some((0..model.n_shaft_nodes()).collect()),
            ..Default::default()
        };
        let ours = unbalance_response(&model, &speeds, &opts).unwrap();
        let resp = &case["response"];
        for k in 0..speeds.len() {
            let scale = ours
                .nodes
                .iter()
                .map(|n| {
                    c64::new(n.x[k][0], n.x[k][1])
                        .norm()
                        .max(c64::new(n.y[k][0], n.y[k][1]).norm())
                })
                .fold(0.0, f64::max);
            for n in &ours.nodes {
                for (dir, got) in [("x", &n.x), ("y", &n.y)] {
                    let w = &resp[n.node.to_string()][dir][k];
                    let want = c64::new(w[0].as_f64().unwrap(), w[1].as_f64().unwrap());
                    let g = c64::new(got[k][0], got[k][1]);
                    assert!(
                        (g - want).norm() <= 1e-6 * scale,
                        "{} node {} {dir} at {} rad/s: {g} vs ROSS {want}",
                        case["model_file"],
                        n.node,
                        speeds[k]
                    );
                }
            }
        }
    }
}
