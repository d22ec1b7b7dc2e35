//! Stability: internal shaft damping and cross-coupled stiffness against closed forms.

mod common;
use common::*;
use rotorlab_lateral::analysis::campbell::{CampbellOptions, ThresholdKind};
use rotorlab_lateral::analysis::solve::Method;
use rotorlab_lateral::analysis::stability::{Placement, cross_coupling_sweep, stability};
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::native::parse;
use std::f64::consts::PI;

const E: f64 = 211e9;
const L: f64 = 0.8;
const M: f64 = 10.0;
const KB: f64 = 1e13;
const RHO: f64 = 7850.0;

/// Jeffcott rotor: a 10 kg disk at the middle of a 0.8 m × 20 mm steel shaft (1.97 kg) on
/// stiff bearings, Euler–Bernoulli without rotary inertia or gyroscopics, with external
/// damping `c` at the disk, optional internal shaft damping and extra model text.
fn jeffcott(c: f64, internal: Option<f64>, extra: &str) -> String {
    let internal = internal
        .map(|eta| format!("[damping]\ninternal = {{ viscous = \"{eta} s\" }}\n"))
        .unwrap_or_default();
    format!(
        r#"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
gyroscopic = false
[[materials]]
name = "shaft"
E = "{E} Pa"
nu = 0.3
density = "{RHO} kg/m^3"
[[shaft]]
length = "{L} m"
od = "20 mm"
material = "shaft"
elements = 8
[[disks]]
z = "0.4 m"
mass = "{M} kg"
[[seals]]
name = "disk damper"
z = "0.4 m"
c = "{c} N*s/m"
[[bearings]]
z = "0 m"
k = "{KB} N/m"
[[bearings]]
z = "{L} m"
k = "{KB} N/m"
{extra}
{internal}
"#
    )
}

/// Shaft stiffness at mid-span, bearings in series, the effective mass (disk plus Rayleigh's
/// 17/35 of the shaft) and the Jeffcott natural frequency √(k/m_eff).
fn jeffcott_closed_form() -> (f64, f64, f64, f64) {
    let i = PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * E * i / L.powi(3);
    let k = 1.0 / (1.0 / ks + 1.0 / (2.0 * KB));
    let ms = RHO * PI * 0.01f64.powi(2) * L;
    let m = M + 17.0 / 35.0 * ms;
    (ks, k, m, (k / m).sqrt())
}

/// The FE model's first undamped natural frequency, rad/s.
fn first_natural_frequency(text: &str) -> f64 {
    let model = parse(text, "j.toml").unwrap();
    let r = rotorlab_lateral::analysis::modal::modal(
        &model,
        0.0,
        &rotorlab_lateral::analysis::modal::ModalOptions {
            n_modes: 2,
            undamped: true,
            ..Default::default()
        },
    )
    .unwrap();
    r.undamped_natural_frequencies_hz.unwrap()[0] * 2.0 * PI
}

fn opts() -> CampbellOptions {
    CampbellOptions {
        n_modes: 2,
        parallel: false,
        ..Default::default()
    }
}

/// Internal viscous damping and no external damping: the forward mode loses stability exactly
/// where the speed reaches its natural frequency (the internal damping force vanishes when
/// the orbit turns with the shaft). Against the Jeffcott closed form √(k/m_eff): 1 %
/// (acceptance; Rayleigh's effective mass is itself good to ~0.1 % here); against the FE
/// model's own natural frequency and its forward critical speed: 1e-6.
#[test]
fn internal_damping_threshold_at_first_forward_critical() {
    let (ks, _, m, wj) = jeffcott_closed_form();
    let eta = 0.02 * 2.0 * (ks * m).sqrt() / ks; // c_i = 2 ζ_i √(k m), ζ_i = 0.02
    let wn = first_natural_frequency(&jeffcott(0.0, None, ""));
    assert!(rel(wn, wj) < 0.01, "FE {wn} vs Jeffcott {wj}");
    let model = parse(&jeffcott(0.0, Some(eta), ""), "j.toml").unwrap();
    let speeds: Vec<f64> = (0..=20).map(|i| 0.1 * wn * i as f64).collect();
    let r = stability(&model, &speeds, &opts()).unwrap();
    let onset = r.onset.as_ref().expect("an onset of instability");
    assert!(
        rel(onset.speed_rad_s, wj) < 0.01,
        "{} vs {wj}",
        onset.speed_rad_s
    );
    assert!(
        rel(onset.speed_rad_s, wn) < 1e-6,
        "{} vs {wn}",
        onset.speed_rad_s
    );
    assert!(rel(onset.frequency_hz * 2.0 * PI, wn) < 1e-6);
    assert_eq!(onset.whirl, Some(Whirl::Forward));
    assert_eq!(onset.kind, ThresholdKind::Onset);
    assert!(!r.stable);
    assert!(r.destabilizing.iter().any(|d| d.contains("internal")));
    // below ω_n both modes are damped, above it the forward one is unstable
    let fwd = r
        .modes
        .iter()
        .find(|m| m.mode == onset.mode)
        .expect("the unstable line");
    assert!(fwd.log_dec[5].unwrap() > 0.0 && fwd.log_dec[15].unwrap() < 0.0);
    // the same speed as the first forward critical speed
    let cb = rotorlab_lateral::analysis::campbell::campbell(&model, &speeds, &opts()).unwrap();
    let crit = cb
        .critical_speeds
        .iter()
        .find(|c| c.whirl == Some(Whirl::Forward))
        .expect("forward critical");
    assert!(rel(onset.speed_rad_s, crit.speed_rad_s) < 1e-6);
}

/// Internal damping c_i = η k_s and external damping c_e: the Jeffcott threshold is
/// Ω = ω_n (1 + c_e / c_i) (Adams ch. 4). With the shaft's own mass the FE model agrees with
/// the closed form (ω_n of the FE model) to 1 % (acceptance); the residual is the shaft mass
/// that moves but carries no external damping.
#[test]
fn internal_and_external_damping_threshold() {
    let (ks, k, m, _) = jeffcott_closed_form();
    let wn = first_natural_frequency(&jeffcott(0.0, None, ""));
    let ce = 2.0 * 0.02 * (k * m).sqrt();
    let ci = 2.0 * ce; // Ω_th = 1.5 ω_n
    let eta = ci / ks;
    let model = parse(&jeffcott(ce, Some(eta), ""), "j.toml").unwrap();
    let speeds: Vec<f64> = (0..=25).map(|i| 0.1 * wn * i as f64).collect();
    let r = stability(&model, &speeds, &opts()).unwrap();
    let onset = r.onset.expect("unstable above 1.5 ω_n");
    let want = wn * (1.0 + ce / ci);
    assert!(
        rel(onset.speed_rad_s, want) < 0.01,
        "{} vs {want}",
        onset.speed_rad_s
    );
    // the whirl frequency at the threshold is the natural frequency
    assert!(rel(onset.frequency_hz * 2.0 * PI, wn) < 0.01);
    // with no internal damping the rotor is stable everywhere
    let stable = parse(&jeffcott(ce, None, ""), "j.toml").unwrap();
    let r = stability(&stable, &speeds, &opts()).unwrap();
    assert!(r.stable && r.thresholds.is_empty() && r.onset.is_none());
}

/// 2-DOF model m z'' + c z' + (k − iQ) z = 0: zero log decrement at Q_0 = c ω_n. The FE
/// model obeys it exactly (at ω = ω_n the disk's damping and cross-coupling forces cancel and
/// the undamped problem remains): root-finding to 1e-6 of c ω_n with the FE ω_n; the
/// Jeffcott ω_n is 1 % away at most.
#[test]
fn cross_coupling_threshold_closed_form() {
    let (_, k, m, wj) = jeffcott_closed_form();
    let c = 2.0 * 0.05 * (k * m).sqrt();
    let model = parse(&jeffcott(c, None, ""), "j.toml").unwrap();
    let wn = first_natural_frequency(&jeffcott(0.0, None, ""));
    let q0 = c * wn;
    assert!(rel(q0, c * wj) < 0.01);
    let qs: Vec<f64> = (0..=10).map(|i| 0.3 * q0 * i as f64).collect();
    for method in [Method::Dense, Method::ShiftInvert] {
        let s = cross_coupling_sweep(
            &model,
            100.0,
            &[Placement {
                node: 4,
                share: 1.0,
            }],
            &qs,
            method,
        )
        .unwrap();
        let got = s.q0_n_m.expect("Q_0 inside the sweep");
        assert!(rel(got, q0) < 1e-6, "{method:?}: {got} vs {q0}");
        assert!(s.log_dec[0] > 0.0 && s.log_dec[10] < 0.0);
        // log decrement at Q = 0 is that of the damped Jeffcott, 2πζ/√(1−ζ²), to the 1 % of
        // the effective-mass approximation
        let zeta: f64 = 0.05;
        assert!(rel(s.log_dec[0], 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt()) < 0.01);
    }
    // the same Q as a model element: unstable at every speed when Q > Q_0, stable below
    let over = format!(
        "[[cross_coupling]]\nz = \"0.4 m\"\nq = \"{} N/m\"\n",
        1.2 * q0
    );
    let under = format!(
        "[[cross_coupling]]\nz = \"0.4 m\"\nq = \"{} N/m\"\n",
        0.8 * q0
    );
    let speeds = [0.0, 0.5 * wn, wn, 2.0 * wn];
    let r = stability(
        &parse(&jeffcott(c, None, &over), "j.toml").unwrap(),
        &speeds,
        &opts(),
    )
    .unwrap();
    assert!(!r.stable && r.thresholds.is_empty());
    assert!(r.destabilizing.iter().any(|d| d.contains("cross-coupling")));
    let r = stability(
        &parse(&jeffcott(c, None, &under), "j.toml").unwrap(),
        &speeds,
        &opts(),
    )
    .unwrap();
    assert!(r.stable);
}

/// `[[cross_coupling]]` by Alford's formula and by the API 617 stage formula.
#[test]
fn cross_coupling_formulas_in_model_files() {
    let alford = "[[cross_coupling]]\nz = \"0.4 m\"\nalford = { beta = 1.5, torque = \"200 N*m\", diameter = \"0.4 m\", height = \"25 mm\" }\n";
    let m = parse(&jeffcott(0.0, None, alford), "j.toml").unwrap();
    let c = m.connections.last().unwrap();
    let (co, _) = c.coefficients.at(0.0).unwrap();
    assert!(rel(co.k[0][1], 1.5 * 200.0 / (0.4 * 0.025)) < 1e-12);
    assert_eq!(co.k[1][0], -co.k[0][1]);
    let api = "[[cross_coupling]]\nz = \"0.4 m\"\napi = { power = \"10 kW\", speed = \"1000 rpm\", diameter = \"0.35 m\", height = \"0.08 m\", density_ratio = 1.11 }\n";
    let m = parse(&jeffcott(0.0, None, api), "j.toml").unwrap();
    let (co, _) = m.connections.last().unwrap().coefficients.at(0.0).unwrap();
    assert!(
        rel(
            co.k[0][1],
            10e3 * 3.0 * 9.55 / (0.35 * 0.08 * 1000.0) * 1.11
        ) < 1e-12
    );
    // bad input names the field
    let bad = "[[cross_coupling]]\nz = \"0.4 m\"\nq = \"1e5 N/m\"\nalford = { beta = 1.5, torque = \"1 N*m\", diameter = \"0.4 m\", height = \"25 mm\" }\n";
    let e = parse(&jeffcott(0.0, None, bad), "j.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("cross_coupling[0]") && e.contains("exactly one"),
        "{e}"
    );
    let bad = "[damping]\ninternal = { loss_factor = 0.01 }\n";
    let e = parse(&jeffcott(0.0, None, bad), "j.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("damping.internal") && e.contains("frequency"),
        "{e}"
    );
}

/// A real (massive, gyroscopic) rotor with internal damping and no external damping: each
/// forward mode becomes unstable exactly at its forward synchronous critical speed, a property
/// of the complex-coordinate equations (the internal damping force vanishes when ω = Ω).
#[test]
fn gyroscopic_rotor_internal_damping_onset_is_forward_critical() {
    let text = r#"
[[shaft]]
length = "1.2 m"
od = "50 mm"
material = "steel"
elements = 12
[[disks]]
z = "0.3 m"
od = "300 mm"
bore = "50 mm"
width = "40 mm"
material = "steel"
[[bearings]]
z = "0 m"
k = "5e7 N/m"
[[bearings]]
z = "1.2 m"
k = "5e7 N/m"
[damping]
internal = { viscous = "2e-4 s" }
"#;
    let model = parse(text, "rotor.toml").unwrap();
    let speeds: Vec<f64> = (0..=30).map(|i| 50.0 * i as f64).collect();
    let r = stability(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes: 4,
            parallel: false,
            ..Default::default()
        },
    )
    .unwrap();
    let onset = r.onset.expect("onset below 1500 rad/s");
    let cb = rotorlab_lateral::analysis::campbell::campbell(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes: 4,
            parallel: false,
            ..Default::default()
        },
    )
    .unwrap();
    let crit = cb
        .critical_speeds
        .iter()
        .find(|c| c.whirl == Some(Whirl::Forward))
        .expect("forward critical");
    assert!(
        rel(onset.speed_rad_s, crit.speed_rad_s) < 1e-6,
        "{} vs {}",
        onset.speed_rad_s,
        crit.speed_rad_s
    );
    assert_eq!(onset.whirl, Some(Whirl::Forward));
}

/// A rigid rotor on a massless shaft (density 0, as the model format allows) with damped
/// bearings: the bearing stations are massless DOFs with damping, so the pencil has one
/// infinite root per such DOF. Those came out of the dense solver as spurious roots of ~1e11
/// 1/s, which set the classification scale, made the real modes look non-oscillatory, and the
/// Q sweep tracked noise (log dec −3.66 at 1.4e11 Hz) or stopped with "no forward mode".
/// Closed form for the rigid symmetric rotor without gyroscopics: the forward mode loses
/// stability at Q₀ = c_total·ω_n, ω_n = √(2k/m) (the cylindrical mode; the 200 mm shaft of
/// E = 2e14 Pa adds 3e-6 of flexibility).
#[test]
fn q_sweep_on_a_massless_shaft() {
    let text = r#"
[[materials]]
name = "massless"
E = "2e14 Pa"
nu = 0.3
density = "0 kg/m^3"
[[shaft]]
length = "1 m"
od = "200 mm"
material = "massless"
elements = 4
[[disks]]
z = "0.5 m"
mass = "100 kg"
it = "5 kg*m^2"
ip = "0 kg*m^2"
[[bearings]]
z = "0 m"
k = "1 MN/m"
c = "1 kN*s/m"
[[bearings]]
z = "1 m"
k = "1 MN/m"
c = "1 kN*s/m"
"#;
    let model = parse(text, "massless.toml").unwrap();
    let wn = (2.0e6f64 / 100.0).sqrt();
    let q0_exact = 2.0e3 * wn;
    let qs: Vec<f64> = (0..=4).map(|i| 1e5 * i as f64).collect();
    let r = cross_coupling_sweep(
        &model,
        3000.0 * PI / 30.0,
        &[Placement {
            node: 2,
            share: 1.0,
        }],
        &qs,
        Method::Auto,
    )
    .unwrap();
    // every tracked point is the cylindrical mode near ω_n (damped: √(1 − ζ²)ω_n)
    for f in &r.frequency_hz {
        assert!(
            (f * 2.0 * PI / wn - 1.0).abs() < 0.01,
            "{f} Hz vs ω_n = {wn} rad/s"
        );
    }
    let q0 = r.q0_n_m.expect("Q_0 inside the sweep");
    assert!(rel(q0, q0_exact) < 1e-4, "{q0} vs {q0_exact}");
}
