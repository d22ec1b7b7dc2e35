//! The API 617 lateral analysis on a Jeffcott rotor whose shaft is massless (density 0: the
//! eigen-solver condenses the massless DOFs exactly), so that the FE model is exactly one DOF
//! per direction at the disk: the amplification factor, the applied
//! unbalance, the clearance check, `Q_0`, `δ(Q_A)` and the critical speed ratio are compared
//! with the closed forms of that system.

use faer::c64;
use rotorlab_lateral::analysis::api617::{Api617Options, PeakCurve, api617};
use rotorlab_lateral::native::parse;
use rotorlab_standards::api617 as api;
use std::f64::consts::PI;

const E: f64 = 211e9;
const L: f64 = 0.8;
const M: f64 = 10.0;
const KB: f64 = 1e9;
const ZETA: f64 = 0.05;

fn stiffness() -> (f64, f64) {
    let i = PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * E * i / L.powi(3);
    // disk flexibility: shaft plus the mean of the two bearings' deflections
    (ks, 1.0 / (1.0 / ks + 0.5 / KB))
}

fn model(extra: &str) -> rotorlab_lateral::RotorModel {
    model_z(extra, ZETA)
}

fn model_z(extra: &str, zeta: f64) -> rotorlab_lateral::RotorModel {
    let (_, k) = stiffness();
    let c = 2.0 * zeta * (k * M).sqrt();
    let text = format!(
        r#"
name = "api jeffcott"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
gyroscopic = false
[[materials]]
name = "light"
E = "{E} Pa"
nu = 0.3
density = "0 kg/m^3"
[[shaft]]
length = "{L} m"
od = "20 mm"
material = "light"
elements = 8
[[disks]]
name = "impeller"
z = "0.4 m"
mass = "{M} kg"
[[bearings]]
name = "left"
z = "0 m"
k = "{KB} N/m"
[[bearings]]
name = "right"
z = "{L} m"
k = "{KB} N/m"
[[bearings]]
name = "damper"
z = "0.4 m"
c = "{c} N*s/m"
[design]
min_speed = "2000 rpm"
max_continuous_speed = "3000 rpm"
[[design.stages]]
name = "impeller"
z = "0.4 m"
power = "2 kW"
diameter = "0.3 m"
height = "0.02 m"
density_ratio = 1.2
[[design.clearances]]
name = "eye seal"
z = "0.4 m"
clearance = "0.3 mm"
{extra}
"#
    );
    parse(&text, "api.toml").unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The journal loads behind the API unbalance are the rotor's weight on its bearings: a stiff
/// seal at the disk (10 × a bearing's stiffness) takes none of it (QA: in ROSS's compressor
/// example the seals took 55 % of the weight, and the unbalance came out that much low). The
/// journals carry the disk's weight to 1e-12 with and without the seal.
#[test]
fn seals_take_no_share_of_the_journal_loads() {
    for extra in [
        "",
        "[[seals]]\nname = \"eye\"\nz = \"0.4 m\"\nk = \"1e8 N/m\"\n",
    ] {
        let m = model(extra);
        let opts = Api617Options::from_model(&m).unwrap();
        let r = api617(&m, &opts).unwrap();
        let w: f64 = r.journals.iter().map(|j| j.w_kg).sum();
        assert!(rel(w, M) < 1e-12, "{extra}: {w}");
        assert_eq!(r.journals.len(), 2, "{:?}", r.journals);
    }
}

#[test]
fn jeffcott_api_analysis_matches_closed_forms() {
    let m = model("");
    let opts = Api617Options::from_model(&m).unwrap();
    let r = api617(&m, &opts).unwrap();
    let (ks, k) = stiffness();
    let c = 2.0 * ZETA * (k * M).sqrt();
    let wn = (k / M).sqrt();
    assert_eq!(r.cases.len(), 1, "{:?}", r.warnings);
    let case = &r.cases[0];
    // critical speed = √(k/m) (undamped; the damped 1× crossing of the Campbell diagram)
    assert!(
        rel(case.critical_speed_rpm, wn * 30.0 / PI) < 0.01,
        "{}",
        case.critical_speed_rpm
    );
    // journal loads carry the disk weight; U = 2 × 6350 W/N at the disk (the antinode)
    let w: f64 = r.journals.iter().map(|j| j.w_kg).sum();
    assert!(rel(w, M) < 1e-12, "{w}");
    assert_eq!(case.unbalances.len(), 1);
    assert_eq!(case.unbalances[0].node, 4);
    let u_g_mm = 2.0 * 6350.0 * w / 3000.0;
    assert!(rel(case.unbalances[0].magnitude_g_mm, u_g_mm) < 1e-12);
    assert!(rel(u_g_mm, 2.0 * 6350.0 * M / 3000.0) < 1e-12);
    // the 1-DOF unbalance response on the same speed grid: |X| = meΩ²/|k − mΩ² + icΩ|
    let me = u_g_mm * 1e-6;
    let x = |w: f64| me * w * w / c64::new(k - M * w * w, c * w).norm();
    // bearing probes read the bearing deflection k X / (2 KB)
    let bearing_at = |n: f64| 2e6 * x(n * PI / 30.0) * k / (2.0 * KB);
    let af = case.amplification_factor.unwrap();
    let h = closed_form_half_power(ZETA, wn);
    // the peak and the half-power points are refined on the response (golden section and
    // Brent to 1e-9), so the AF is that of the continuous closed form, not of the grid
    assert!(rel(af, h.af) < 1e-6, "AF {af} vs closed form {}", h.af);
    // ≈ 1/(2ζ) (half-power on the unbalance response: O(ζ), 3 %)
    assert!(rel(af, 1.0 / (2.0 * ZETA)) < 0.03, "{af}");
    assert!(rel(case.peak_speed_rpm.unwrap(), h.peak_speed) < 1e-6);
    assert!(rel(case.peak_um.unwrap(), bearing_at(h.peak_speed)) < 1e-6);
    // below the minimum speed 2000 rpm: actual margin (2000 − Nc)/2000, required from AF
    let req = api::required_separation_margin(af).unwrap().unwrap();
    assert!(rel(case.required_margin_pct.unwrap(), req.below_min_speed_pct) < 1e-12);
    let actual = 100.0 * (2000.0 - h.peak_speed) / 2000.0;
    assert!(rel(case.actual_margin_pct.unwrap(), actual) < 1e-6);
    assert_eq!(case.margin_pass, actual >= req.below_min_speed_pct);
    // A1 inside 2000–3000 rpm at the bearings (N_min and MCS included exactly): the
    // closed form's maximum over the range on a 20001-point grid
    let dense = |a: f64, b: f64, f: &dyn Fn(f64) -> f64| {
        (0..=20000)
            .map(|i| f(a + (b - a) * i as f64 / 20000.0))
            .fold(0.0, f64::max)
    };
    let a1 = dense(2000.0, 3000.0, &bearing_at);
    assert!(rel(case.a1_um, a1) < 1e-6, "{} vs {a1}", case.a1_um);
    assert_eq!(r.avl_um, 25.4);
    let scc = api::scale_factor(25.4, a1).unwrap();
    assert!(rel(case.scale_factor, scc) < 1e-6);
    // clearance at the disk: Scc × the largest orbit (pk-pk) up to trip (= MCS)
    let big = dense(0.0, 3000.0, &|n| 2e6 * x(n * PI / 30.0));
    let cl = &case.clearances[0];
    assert!(
        rel(cl.scaled_major_um, scc * big) < 1e-6,
        "{} vs {}",
        cl.scaled_major_um,
        scc * big
    );
    assert_eq!(cl.limit_um, 0.75 * 300.0);
    assert_eq!(cl.pass, scc * big < 225.0);

    // Level I: Q_A from the stage formula, Q_0 = c ω_n, δ(Q_A) from m λ² + cλ + k − iQ = 0
    let l = r.level1.as_ref().unwrap();
    let qa = api::stage_cross_coupling(2000.0, 3.0, 0.3, 0.02, 3000.0, 1.2).unwrap();
    assert!(rel(l.qa_n_m, qa) < 1e-12);
    assert_eq!(l.placement[0].node, 4);
    let q0 = c * wn;
    assert!(
        rel(l.sweep.q0_n_m.unwrap(), q0) < 1e-6,
        "{:?} vs {q0}",
        l.sweep.q0_n_m
    );
    assert!(rel(l.criteria.q_ratio.unwrap(), q0 / qa) < 1e-6);
    let disc = (c64::new(c * c - 4.0 * M * k, 4.0 * M * qa)).sqrt();
    let lam = [(-c + disc) / (2.0 * M), (-c - disc) / (2.0 * M)]
        .into_iter()
        .find(|l| l.im > 0.0)
        .unwrap();
    let delta = -2.0 * PI * lam.re / lam.im;
    assert!(
        rel(l.criteria.log_dec_at_qa, delta) < 1e-6,
        "{} vs {delta}",
        l.criteria.log_dec_at_qa
    );
    // CSR: the damper is no support; on rigid bearings the critical is √(ks/m)
    // (bearings at 1e11 N/m stand for rigid: 3e-7 relative softening, kept in the formula)
    let rigid = 1.0 / (1.0 / ks + 0.5 / 1e11) / M;
    let rigid_rpm = rigid.sqrt() * 30.0 / PI;
    assert!(
        rel(l.rigid_critical_rpm.unwrap(), rigid_rpm) < 1e-3,
        "{:?} vs {rigid_rpm}",
        l.rigid_critical_rpm
    );
    assert!(rel(l.csr.unwrap(), 3000.0 / rigid_rpm) < 1e-3);
    assert!(l.criteria.csr_region.is_none(), "no gas density given");
    assert!(r.edition.contains("API 617"));
}

/// Speed (rpm), amplification factor of the closed-form unbalance response of a 1-DOF rotor
/// `|X| ∝ r²/√((1 − r²)² + (2ζr)²)`: peak at r_p² = 1/(1 − 2ζ²), |X|² = peak²/2 at the roots
/// u = r² of (1 − A)u² − (2 − 4ζ²)u + 1 = 0 with A = 8ζ²(1 − ζ²).
fn closed_form_half_power(zeta: f64, wn: f64) -> api::HalfPower {
    let rp = 1.0 / (1.0 - 2.0 * zeta * zeta).sqrt();
    let a = 8.0 * zeta * zeta * (1.0 - zeta * zeta);
    let b = 2.0 - 4.0 * zeta * zeta;
    let disc = (b * b - 4.0 * (1.0 - a)).sqrt();
    let (u1, u2) = (
        (b - disc) / (2.0 * (1.0 - a)),
        (b + disc) / (2.0 * (1.0 - a)),
    );
    let to_rpm = |r: f64| r * wn * 30.0 / PI;
    let (n1, n2) = (to_rpm(u1.sqrt()), to_rpm(u2.sqrt()));
    api::HalfPower {
        peak_speed: to_rpm(rp),
        peak_amplitude: f64::NAN,
        n1,
        n2,
        af: to_rpm(rp) / (n2 - n1),
    }
}

/// A lightly damped rotor (ζ = 0.002, AF ≈ 250, half-power band 0.4 % of the critical, about
/// one step of the default 401-point grid): the refined AF, peak and clearance maximum equal
/// the closed form (1e-6), whatever the grid (default and a 3-point grid); before the
/// refinement the default grid gave an AF and a peak tens of percent off.
#[test]
fn lightly_damped_peak_is_refined() {
    let zeta = 0.002;
    let (_, k) = stiffness();
    let wn = (k / M).sqrt();
    let h = closed_form_half_power(zeta, wn);
    let c = 2.0 * zeta * (k * M).sqrt();
    let m = model_z("", zeta);
    for speeds in [None, Some(vec![0.0, 0.5 * wn, 1.6 * wn])] {
        let mut opts = Api617Options::from_model(&m).unwrap();
        opts.speeds = speeds.clone();
        let r = api617(&m, &opts).unwrap();
        let case = &r.cases[0];
        let af = case.amplification_factor.unwrap();
        assert!(rel(af, h.af) < 1e-6, "{speeds:?}: AF {af} vs {}", h.af);
        assert!(rel(case.peak_speed_rpm.unwrap(), h.peak_speed) < 1e-6);
        let me = case.unbalances[0].magnitude_g_mm * 1e-6;
        let w = h.peak_speed * PI / 30.0;
        let disk_pk = 2e6 * me * w * w / c64::new(k - M * w * w, c * w).norm();
        assert!(
            rel(case.peak_um.unwrap(), disk_pk * k / (2.0 * KB)) < 1e-6,
            "{speeds:?}: peak {:?}",
            case.peak_um
        );
        // the clearance at the disk: its largest orbit up to trip is the resonance peak
        let cl = &case.clearances[0];
        assert!(
            rel(cl.scaled_major_um, case.scale_factor * disk_pk) < 1e-6,
            "{} vs {}",
            cl.scaled_major_um,
            case.scale_factor * disk_pk
        );
    }
}

#[test]
fn api_bad_input() {
    let text = |extra: &str| {
        format!(
            r#"
[[shaft]]
length = "1 m"
od = "50 mm"
material = "steel"
elements = 4
[[bearings]]
z = "0 m"
k = "1e8 N/m"
[[bearings]]
z = "1 m"
k = "1e8 N/m"
{extra}
"#
        )
    };
    // a clearance location outside the rotor
    let err = parse(
        &text("[design]\nmin_speed = \"1000 rpm\"\nmax_continuous_speed = \"2000 rpm\"\n[[design.clearances]]\nz = \"1.5 m\"\nclearance = \"0.3 mm\""),
        "x.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("design.clearances[0].z") && err.contains("outside"),
        "{err}"
    );
    let err = parse(
        &text("[design]\nmin_speed = \"3000 rpm\"\nmax_continuous_speed = \"2000 rpm\""),
        "x.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("below the minimum operating speed"), "{err}");
    let err = parse(&text("[design]\nmachine = \"pump\""), "x.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("design.machine"), "{err}");
    // no [design]: the analysis says what is missing
    let m = parse(&text(""), "x.toml").unwrap();
    let err = Api617Options::from_model(&m).unwrap_err().to_string();
    assert!(err.contains("design.min_speed"), "{err}");
}

/// A massless shaft with more DOFs than the dense limit: `auto` falls back to the dense
/// solver (which condenses the massless DOFs) and finds √(k/m) to 1e-9; an explicit
/// shift-invert request is refused with the reason instead of returning spurious roots.
#[test]
fn massless_shaft_solvers() {
    use rotorlab_lateral::analysis::modal::{ModalOptions, modal};
    use rotorlab_lateral::analysis::solve::Method;
    let text = format!(
        r#"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
gyroscopic = false
[[materials]]
name = "light"
E = "{E} Pa"
nu = 0.3
density = "0 kg/m^3"
[[shaft]]
length = "{L} m"
od = "20 mm"
material = "light"
elements = 20
[[disks]]
z = "0.4 m"
mass = "{M} kg"
[[bearings]]
z = "0 m"
k = "{KB} N/m"
[[bearings]]
z = "{L} m"
k = "{KB} N/m"
"#
    );
    let m = parse(&text, "m.toml").unwrap();
    assert!(m.ndof() > rotorlab_lateral::analysis::solve::DENSE_MAX_DOF);
    let (_, k) = stiffness();
    let r = modal(
        &m,
        100.0,
        &ModalOptions {
            n_modes: 2,
            ..Default::default()
        },
    )
    .unwrap();
    let f = (k / M).sqrt() / (2.0 * PI);
    assert!(
        rel(r.modes[0].damped_frequency_hz, f) < 1e-9,
        "{} vs {f}",
        r.modes[0].damped_frequency_hz
    );
    let e = modal(
        &m,
        100.0,
        &ModalOptions {
            n_modes: 2,
            method: Method::ShiftInvert,
            ..Default::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("without mass") && e.contains("dense"), "{e}");
}

/// The massless-shaft Jeffcott rotor on anisotropic bearings (`kxx`, `kyy` N/m each), an
/// isotropic damper `c` at the disk, and optionally a disk with polar and transverse inertia
/// at `z_disk` with gyroscopics (then the split criticals whirl backward and forward).
fn anisotropic(
    kxx: f64,
    kyy: f64,
    c: f64,
    gyro: Option<(f64, f64, f64)>,
) -> rotorlab_lateral::RotorModel {
    let (flags, disk) = match gyro {
        None => (
            "rotary_inertia = false\ngyroscopic = false",
            "z = \"0.4 m\"".to_string(),
        ),
        Some((z, ip, it)) => (
            "rotary_inertia = true\ngyroscopic = true",
            format!("z = \"{z} m\"\nip = \"{ip} kg*m^2\"\nit = \"{it} kg*m^2\""),
        ),
    };
    let text = format!(
        r#"
name = "anisotropic jeffcott"
[elements]
beam = "euler-bernoulli"
{flags}
[[materials]]
name = "light"
E = "{E} Pa"
nu = 0.3
density = "0 kg/m^3"
[[shaft]]
length = "{L} m"
od = "20 mm"
material = "light"
elements = 8
[[disks]]
name = "impeller"
{disk}
mass = "{M} kg"
[[bearings]]
name = "left"
z = "0 m"
kxx = "{kxx} N/m"
kyy = "{kyy} N/m"
[[bearings]]
name = "right"
z = "{L} m"
kxx = "{kxx} N/m"
kyy = "{kyy} N/m"
[[bearings]]
name = "damper"
z = "0.4 m"
c = "{c} N*s/m"
[design]
min_speed = "600 rpm"
max_continuous_speed = "1000 rpm"
"#
    );
    parse(&text, "aniso.toml").unwrap()
}

/// A split critical whose direction is stiff at the bearings (kyy = 1e4 × kxx): at the
/// bearings the y orbit is 1e-4 of the x one, so the orbit major axis never peaks near the y
/// critical and the case used to read "peak not resolved". Its AF now comes from the y probe
/// (`peak_curve` = y) and equals the closed-form half-power AF of the y 1-DOF system
/// (k_y = 1/(1/k_s + 0.5/k_yy), same m and c) to 1e-6 (the refinement's tolerance); the x case
/// keeps the major axis and equals the x closed form to 1e-6 (the y part of its major axis is
/// (1e-4)² relative).
#[test]
fn split_critical_hidden_in_the_major_axis_uses_its_probe() {
    let (ks, _) = stiffness();
    let (kxx, kyy, c) = (1e5, 1e9, 20.0);
    let keff = |kb: f64| 1.0 / (1.0 / ks + 0.5 / kb);
    let m = anisotropic(kxx, kyy, c, None);
    let r = api617(&m, &Api617Options::from_model(&m).unwrap()).unwrap();
    assert_eq!(r.cases.len(), 2, "{:?}", r.warnings);
    assert!(r.cases.iter().all(|c| c.peak_resolved), "{:?}", r.warnings);
    assert!(r.backward_not_excited_rpm.is_empty());
    for (case, kb, curve) in [
        (&r.cases[0], kxx, PeakCurve::MajorAxis),
        (&r.cases[1], kyy, PeakCurve::Y),
    ] {
        let k = keff(kb);
        let zeta = c / (2.0 * (k * M).sqrt());
        let h = closed_form_half_power(zeta, (k / M).sqrt());
        let af = case.amplification_factor.unwrap();
        println!(
            "case {}: {:?}, AF {af:.6} vs closed form {:.6}",
            case.case, case.peak_curve, h.af
        );
        assert_eq!(case.peak_curve, Some(curve));
        assert!(rel(af, h.af) < 1e-6, "AF {af} vs {}", h.af);
        assert!(rel(case.peak_speed_rpm.unwrap(), h.peak_speed) < 1e-6);
    }
}

/// Backward criticals: with gyroscopics the split criticals of anisotropic bearings whirl
/// backward (lower) and forward (upper), and the unbalance excites both (the orbits are
/// elliptical). The backward one used to be left out of the cases. Each case's AF is compared
/// with 1/(2ζ) of its mode at the critical (ζ from the Campbell log decrement): for an isolated
/// lightly damped mode the half-power AF equals it to O(ζ) plus the other mode's background,
/// 3 % here (ζ ≈ 0.009, the modes 12 % apart). On isotropic bearings a backward mode takes no
/// work from a forward-synchronous force (theory: its response is zero), so the backward
/// critical makes no case and is listed in `backward_not_excited_rpm`.
#[test]
fn excited_backward_critical_is_a_case() {
    let gyro = Some((0.3, 0.3, 0.15));
    let m = anisotropic(2e5, 6e5, 20.0, gyro);
    let opts = Api617Options::from_model(&m).unwrap();
    let r = api617(&m, &opts).unwrap();
    let cb = rotorlab_lateral::analysis::campbell::campbell(
        &m,
        &(0..=60).map(|i| i as f64 * 5.0).collect::<Vec<_>>(),
        &rotorlab_lateral::analysis::campbell::CampbellOptions {
            n_modes: 8,
            orders: vec![1.0],
            method: opts.method,
            parallel: false,
            progress: None,
        },
    )
    .unwrap();
    use rotorlab_lateral::analysis::whirl::Whirl;
    let whirls: Vec<Option<Whirl>> = r.cases.iter().map(|c| c.whirl).collect();
    assert!(
        whirls.contains(&Some(Whirl::Backward)),
        "{whirls:?} {:?}",
        r.warnings
    );
    assert!(whirls.contains(&Some(Whirl::Forward)), "{whirls:?}");
    for case in r.cases.iter().filter(|c| c.critical_speed_rpm < 1500.0) {
        let crit = cb
            .critical_speeds
            .iter()
            .find(|x| rel(x.speed_rpm, case.critical_speed_rpm) < 1e-9)
            .expect("the case's critical is a Campbell critical");
        let d = crit.log_dec.unwrap();
        let zeta = d / (4.0 * PI * PI + d * d).sqrt();
        let af = case.amplification_factor.unwrap();
        println!(
            "{:?} critical {:.1} rpm: AF {af:.3} vs 1/(2 zeta) {:.3}",
            case.whirl,
            case.critical_speed_rpm,
            0.5 / zeta
        );
        assert!(rel(af, 0.5 / zeta) < 0.03, "{af} vs {}", 0.5 / zeta);
    }
    // isotropic bearings: the backward critical is not excited
    let m = anisotropic(4e5, 4e5, 20.0, gyro);
    let r = api617(&m, &Api617Options::from_model(&m).unwrap()).unwrap();
    assert!(
        r.cases.iter().all(|c| c.whirl != Some(Whirl::Backward)),
        "{:?}",
        r.cases.iter().map(|c| c.whirl).collect::<Vec<_>>()
    );
    assert!(!r.backward_not_excited_rpm.is_empty(), "{:?}", r.warnings);
}
