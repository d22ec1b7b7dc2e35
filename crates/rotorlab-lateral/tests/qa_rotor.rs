//! Regressions from the independent QA review of the rotor analyses (models in testdata/qa/,
//! references in testdata/ross/qa_*.json made by tools/ross/qa_*.py).

mod common;
use common::*;
use rotorlab_lateral::analysis::campbell::{CampbellOptions, CampbellResult, campbell};
use rotorlab_lateral::analysis::modal::{ModalOptions, modal};
use rotorlab_lateral::analysis::response::{Unbalance, UnbalanceOptions, unbalance_response};
use rotorlab_lateral::analysis::unstable::sweep_stability;
use rotorlab_lateral::{RotorModel, load_model};
use std::f64::consts::PI;

fn rpm_grid(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (a + (b - a) * i as f64 / (n - 1) as f64) * PI / 30.0)
        .collect()
}

/// ROSS 3.1's 1× crossings of m3, rpm (every root, no tracking).
fn ross_m3_crossings() -> Vec<f64> {
    json("testdata/ross/qa_m3_critical_speeds.json")["critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["speed_rpm"].as_f64().unwrap())
        .collect()
}

fn run(model: &RotorModel, n: usize, modes: usize, orders: &[f64]) -> CampbellResult {
    campbell(
        model,
        &rpm_grid(0.0, 15000.0, n),
        &CampbellOptions {
            n_modes: modes,
            orders: orders.to_vec(),
            ..Default::default()
        },
    )
    .unwrap()
}

/// Every reported critical speed must be a real crossing: an independent `modal` solution at
/// that speed has a root with ω_d = order·Ω to 1e-6 (the campbell acceptance test is 1e-6 of
/// order·Ω; Brent's 1e-9·Ω speed tolerance leaves ~1e-9), damped below 1/√2.
fn assert_real_crossings(model: &RotorModel, r: &CampbellResult) {
    for c in &r.critical_speeds {
        let m = modal(
            model,
            c.speed_rad_s,
            &ModalOptions {
                n_modes: 40,
                undamped: false,
                ..Default::default()
            },
        )
        .unwrap();
        let target = c.order * c.speed_rad_s;
        let best = m
            .modes
            .iter()
            .filter(|x| x.category.is_oscillatory())
            .min_by(|a, b| {
                (a.damped_frequency_rad_s - target)
                    .abs()
                    .total_cmp(&(b.damped_frequency_rad_s - target).abs())
            })
            .unwrap();
        assert!(
            rel(best.damped_frequency_rad_s, target) < 1e-6,
            "critical speed {:.2} rpm (order {}, mode {}): nearest root {:.4} Hz, order x speed {:.4} Hz",
            c.speed_rpm,
            c.order,
            c.mode,
            best.damped_frequency_hz,
            target / (2.0 * PI)
        );
        assert!(best.damping_ratio.unwrap() < std::f64::consts::FRAC_1_SQRT_2);
    }
}

/// QA issue 1: with PCHIP bearing tables and 80 kN·s/m low-speed damping, a heavily damped
/// (ζ ≈ 0.99) pair turns oscillatory near 1400 rpm; it pushed the ~1030 Hz mode out of the
/// solver's roots, line 5 jumped 1024.8 → 13.6 → 1041 Hz and the crossing search reported
/// "critical speeds" at 1350.6 rpm (14.79 Hz) and 1602.5 rpm (1036 Hz), marked converged.
/// ROSS (every root, no tracking: testdata/ross/qa_m3_critical_speeds.json) has exactly two 1×
/// crossings below 15000 rpm. Tolerance 1e-7: same elements and PCHIP tables; rotorlab's
/// Brent tolerance is 1e-9·Ω and ROSS's brentq 1e-12 rad/s.
#[test]
fn m3_critical_speeds_are_the_ross_crossings() {
    let model = load_model(&repo("testdata/qa/m3_speed_tables.toml")).unwrap();
    let want = ross_m3_crossings();
    assert_eq!(want.len(), 2);
    for n in [61, 121] {
        let r = run(&model, n, 6, &[1.0]);
        let got: Vec<f64> = r.critical_speeds.iter().map(|c| c.speed_rpm).collect();
        assert_eq!(got.len(), want.len(), "{n} speeds: {got:?}");
        for (g, w) in got.iter().zip(&want) {
            assert!(
                rel(*g, *w) < 1e-7,
                "{n} speeds: {g} rpm against ROSS {w} rpm"
            );
        }
        assert!(r.critical_speeds.iter().all(|c| c.converged));
        assert_real_crossings(&model, &r);
        // the line of the ~1000 Hz mode no longer jumps to the heavily damped pair
        let line5 = &r.modes[4];
        assert!(
            line5.damped_frequency_hz.iter().all(|f| *f > 900.0),
            "{n} speeds: line 5 {:?}",
            line5.damped_frequency_hz
        );
    }
}

/// A bracket over a tracking jump is not searched: on a 7-speed grid (2500 rpm steps) line 2
/// passes 5×Ω between 2500 and 5000 rpm only by changing root (210 → 404 Hz, MAC 0.58). The
/// bracket gives the warning `critical_speed_rejected` naming the interval and the mode, and
/// every row that is reported is a real crossing (a line on the coarse grid can carry a root
/// that no line of the 61-speed grid carries, so the row sets differ, but not in kind).
/// (Before, this grid reported e.g. 2566.8 rpm at 580.34 Hz for order 8, which is 342 Hz.)
#[test]
fn a_bracket_over_a_tracking_jump_is_rejected_with_a_warning() {
    let model = load_model(&repo("testdata/qa/m3_speed_tables.toml")).unwrap();
    let orders = [1.0, 2.0, 3.0, 5.0, 8.0];
    let coarse = run(&model, 7, 4, &orders);
    let fine = run(&model, 61, 4, &orders);
    let w = coarse
        .warnings
        .iter()
        .find(|w| w.code == "critical_speed_rejected")
        .expect("a rejected bracket");
    assert!(
        w.message.contains("mode 2, order 5")
            && w.message.contains("between 2500.0 and 5000.0 rpm"),
        "{}",
        w.message
    );
    assert_real_crossings(&model, &coarse);
    assert_real_crossings(&model, &fine);
    // the backward 1× critical of ROSS (testdata/ross/qa_m3_critical_speeds.json) is found on
    // both grids
    let ross_b =
        json("testdata/ross/qa_m3_critical_speeds.json")["critical_speeds"][1]["speed_rpm"]
            .as_f64()
            .unwrap();
    for r in [&coarse, &fine] {
        assert!(
            r.critical_speeds
                .iter()
                .any(|c| c.order == 1.0 && rel(c.speed_rpm, ross_b) < 1e-7)
        );
    }
    assert!(!coarse.critical_speeds.is_empty());
}

/// QA issue 2: the overhung fan with a cross-coupled seal is unstable from 32.0 rpm (ROSS:
/// testdata/ross/qa_m2_log_dec.json). The unbalance response warns `unstable_at_speed` with the
/// range and the smallest log decrement, which equals ROSS's at that speed (1e-6: the same
/// element formulation gives frequencies to ~1e-8; the log decrement is a ratio of a small
/// real part). The amplitudes are unchanged (the formal solution).
#[test]
fn m2_unbalance_response_of_an_unstable_rotor_is_warned_about() {
    let model = load_model(&repo("testdata/qa/m2_unstable_fan.toml")).unwrap();
    let reference = json("testdata/ross/qa_m2_log_dec.json");
    let ross_ld = |rpm: f64| {
        reference["speeds"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["speed_rpm"].as_f64().unwrap() == rpm)
            .unwrap()["min_log_dec"]
            .as_f64()
            .unwrap()
    };
    let speeds = rpm_grid(5000.0, 7000.0, 5);
    let opts = UnbalanceOptions {
        unbalances: vec![Unbalance {
            node: 16,
            magnitude: 2e-4,
            angle: 0.0,
        }],
        parallel: true,
        ..Default::default()
    };
    let r = unbalance_response(&model, &speeds, &opts).unwrap();
    let w = r
        .warnings
        .iter()
        .find(|w| w.code == "unstable_at_speed")
        .expect("unstable_at_speed");
    assert!(w.message.contains("5000.0–7000.0 rpm"), "{}", w.message);
    let s = sweep_stability(&model, &speeds).unwrap();
    assert_eq!(s.unstable_ranges_rpm.len(), 1);
    assert!(rel(s.unstable_ranges_rpm[0][0], 5000.0) < 1e-12);
    assert!(rel(s.unstable_ranges_rpm[0][1], 7000.0) < 1e-12);
    assert_eq!(s.checked_speeds, 5);
    // the smallest log dec is at 5000 rpm (it rises with speed)
    assert_eq!(s.min_log_dec_speed_rpm.map(|v| v.round()), Some(5000.0));
    assert!(rel(s.min_log_dec.unwrap(), ross_ld(5000.0)) < 1e-6);
    // a long sweep is sampled and refined: the unstable range starts at the first grid speed
    // above ROSS's onset (32.0 rpm), 40 rpm on a 10 rpm grid, and the smallest log dec found
    // is no smaller than ROSS's at 1000 rpm (the minimum of the curve is near it)
    let long = rpm_grid(0.0, 7000.0, 701);
    let s = sweep_stability(&model, &long).unwrap();
    let onset = reference["onset_rpm"].as_f64().unwrap();
    assert!((30.0..40.0).contains(&onset));
    assert_eq!(s.unstable_ranges_rpm.len(), 1);
    assert!(rel(s.unstable_ranges_rpm[0][0], 40.0) < 1e-12, "{:?}", s);
    assert!(rel(s.unstable_ranges_rpm[0][1], 7000.0) < 1e-12);
    assert!(s.checked_speeds < 40, "{} solutions", s.checked_speeds);
    assert!(s.min_log_dec.unwrap() < ross_ld(3000.0));
    // a stable sweep (below the onset) has no warning
    let below = rpm_grid(0.0, 30.0, 4);
    let s = sweep_stability(&model, &below).unwrap();
    assert!(s.warning.is_none() && s.unstable_ranges_rpm.is_empty());
}

/// QA issue 5: a whirl-frequency table evaluated outside its range warns `extrapolation` with
/// the whirl frequency of a converged root, not of an intermediate iterate of the whirl
/// iteration (it named 215.4978 Hz, where the roots are at 35.76, 217.00 and 317.54 Hz). The
/// frequency in the message must be one of the roots that `modal` reports (4 decimals, as
/// printed).
#[test]
fn extrapolation_warning_names_a_converged_root() {
    let model = load_model(&repo("testdata/qa/jfreq_whirl_table.toml")).unwrap();
    let r = modal(
        &model,
        3000.0 * PI / 30.0,
        &ModalOptions {
            n_modes: 4,
            undamped: false,
            ..Default::default()
        },
    )
    .unwrap();
    let named: Vec<f64> = r
        .warnings
        .iter()
        .filter(|w| w.code == "extrapolation")
        .map(|w| {
            let m = &w.message;
            let i = m.find("whirl frequency ").expect(m) + "whirl frequency ".len();
            m[i..].split(' ').next().unwrap().parse::<f64>().unwrap()
        })
        .collect();
    assert!(!named.is_empty());
    for f in named {
        assert!(
            r.modes
                .iter()
                .any(|m| (m.damped_frequency_hz - f).abs() < 1e-4),
            "{f} Hz is not a root: {:?}",
            r.modes
                .iter()
                .map(|m| m.damped_frequency_hz)
                .collect::<Vec<_>>()
        );
    }
}

/// QA issue 4: a lumped-mass shaft without rotary inertia but with gyroscopics has nutation
/// roots of its massless rotations at 1.9–3.8 MHz. Their computed real parts (+0.1 … +7 1/s)
/// are round-off: the rotor is passive (M, K symmetric positive semi-definite, C ≥ 0,
/// gyroscopic matrix skew), so d/dt of its energy is −q̇ᵀCq̇ ≤ 0 and no root can grow. None
/// may be `negatively_damped`; their round-off bound (‖P(λ)u‖‖u‖/|uᴴP′(λ)u|, ×10) is
/// 6e4–1e9 1/s. The real instability of the QA fan m2 (σ = +3.06 1/s at 6000 rpm, bound
/// 2.5e-8 1/s; ROSS log dec −0.029413) stays `negatively_damped`.
#[test]
fn round_off_real_parts_are_not_negative_damping() {
    use rotorlab_core::eigen::Category;
    let model = load_model(&repo("testdata/qa/lump_gyro_no_rotary_inertia.toml")).unwrap();
    let r = modal(
        &model,
        8000.0 * PI / 30.0,
        &ModalOptions {
            n_modes: 60,
            undamped: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(r.modes.len(), 60);
    // the MHz roots are there, and their computed real parts are positive round-off
    assert!(r.modes[59].damped_frequency_hz > 3e6);
    assert!(r.modes.iter().any(|m| m.eigenvalue[0] > 0.0));
    for m in &r.modes {
        assert_ne!(
            m.category,
            Category::NegativelyDamped,
            "mode {} at {:.1} Hz, sigma {:.3e}",
            m.mode,
            m.damped_frequency_hz,
            m.eigenvalue[0]
        );
    }
    let fan = load_model(&repo("testdata/qa/m2_unstable_fan.toml")).unwrap();
    let r = modal(
        &fan,
        6000.0 * PI / 30.0,
        &ModalOptions {
            n_modes: 8,
            undamped: false,
            ..Default::default()
        },
    )
    .unwrap();
    let ross = json("testdata/ross/qa_m2_log_dec.json")["speeds"][7]["min_log_dec"]
        .as_f64()
        .unwrap();
    let unstable: Vec<_> = r
        .modes
        .iter()
        .filter(|m| m.category == Category::NegativelyDamped)
        .collect();
    assert_eq!(unstable.len(), 1);
    assert!(rel(unstable[0].log_dec.unwrap(), ross) < 1e-6);
}

/// QA (docs walk): with the default 12 lines, m3's Campbell stopped with "only 11 oscillating
/// modes found at 1320.0 rpm for 12 tracked lines": overdamped (real) roots took the solver's
/// 15 slots. The speed is now solved again with more roots, and the two crossings are ROSS's
/// (1e-7 as above) on 61 speeds from 0 to 9000 rpm.
#[test]
fn m3_with_twelve_lines_solves_again_past_overdamped_roots() {
    let model = load_model(&repo("testdata/qa/m3_speed_tables.toml")).unwrap();
    let want = ross_m3_crossings();
    let r = campbell(
        &model,
        &rpm_grid(0.0, 9000.0, 61),
        &CampbellOptions {
            n_modes: 12,
            orders: vec![1.0],
            ..Default::default()
        },
    )
    .unwrap();
    let got: Vec<f64> = r.critical_speeds.iter().map(|c| c.speed_rpm).collect();
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!(rel(*g, *w) < 1e-7, "{g} rpm against ROSS {w} rpm");
    }
    assert_eq!(r.modes.len(), 12);
}

/// QA (docs walk): 80 modes of an undamped, non-spinning free shaft (84 DOFs) by the default
/// solver came with one "overdamped" and five "underdamped" roots (log dec up to 0.0026).
/// With no damping every root is on the imaginary axis (theory): `auto` now solves densely
/// when a quarter of the roots or more are asked for, and every root has |σ| ≤ 1e-9·|λ|.
/// Asking for more modes than exist warns `fewer_modes`.
#[test]
fn many_modes_of_an_undamped_model_are_undamped() {
    let text = r#"
name = "free shaft"
[[materials]]
name = "steel"
E = "211 GPa"
nu = 0.3
density = "7810 kg/m^3"
[[shaft]]
length = "1 m"
od = "50 mm"
material = "steel"
elements = 20
"#;
    let model = rotorlab_lateral::native::parse(text, "free.toml").unwrap();
    let r = modal(
        &model,
        0.0,
        &ModalOptions {
            n_modes: 80,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(r.modes.len(), 80);
    // the 4 rigid-body roots are zeros to round-off (|λ| ~ 1e-4 of a spectrum to 1e6 rad/s)
    let flexible: Vec<_> = r
        .modes
        .iter()
        .filter(|m| m.category.is_oscillatory())
        .collect();
    assert_eq!(flexible.len(), 76);
    for m in flexible {
        let l = c64_of(m.eigenvalue);
        assert!(l.re.abs() <= 1e-9 * l.norm(), "mode {}: {l}", m.mode);
    }
    let r = modal(
        &model,
        0.0,
        &ModalOptions {
            n_modes: 1000,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        r.warnings.iter().any(|w| w.code == "fewer_modes"),
        "{:?}",
        r.warnings
    );
}

fn c64_of(v: [f64; 2]) -> faer::c64 {
    faer::c64::new(v[0], v[1])
}
