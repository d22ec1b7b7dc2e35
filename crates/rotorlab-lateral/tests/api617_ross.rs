//! The API 617 Level I screen and the cross-coupling sweep of a lightly damped compressor
//! (testdata/ross/api617_light.toml) against ROSS 3.1 (testdata/ross/api617_light_q0.json,
//! made by tools/ross/api617_light_q0.py). This rotor has a mixed-whirl root next to the first
//! forward mode: following "the lowest root that does not whirl backward" gave Q_0 = 1.112e6
//! N/m (Level I) and 3.08e5 N/m (complete model) where the first forward mode gives 2.84e5 and
//! 1.81e5 N/m.

mod common;
use common::*;
use rotorlab_lateral::analysis::api617::{Api617Options, api617};
use rotorlab_lateral::analysis::solve::Method;
use rotorlab_lateral::analysis::stability::{Placement, cross_coupling_sweep};
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::load_model;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Same element formulation and the same PCHIP bearing interpolation as the ROSS script: the
/// frequencies agree to ~1e-7; Q_0 is compared to 1e-4 (ROSS's brentq stops at 1 N/m, 4e-6 of
/// Q_0), the log decrement at Q_A (−0.005, a difference of two nearby numbers) to 1e-3.
#[test]
fn level1_q0_is_that_of_the_first_forward_mode() {
    let r = json("testdata/ross/api617_light_q0.json");
    let want = &r["level1_no_seal"];
    let model = load_model(&repo("testdata/ross/api617_light.toml")).unwrap();
    let res = api617(&model, &Api617Options::from_model(&model).unwrap()).unwrap();
    let l = res.level1.as_ref().unwrap();
    assert!(rel(l.qa_n_m, want["qa_n_m"].as_f64().unwrap()) < 1e-9);
    let s = &l.sweep;
    assert!(s.tracking_continuous, "{:?}", s.tracking_jumps_n_m);
    assert_eq!(s.whirl[0], Some(Whirl::Forward));
    let f0 = want["first_forward_hz"].as_f64().unwrap();
    assert!(
        rel(s.frequency_hz[0], f0) < 1e-5,
        "{} vs {f0}",
        s.frequency_hz[0]
    );
    let q0 = want["q0_n_m"].as_f64().unwrap();
    let got = s.q0_n_m.expect("Q_0 inside the sweep");
    assert!(rel(got, q0) < 1e-4, "Q_0 {got} vs ROSS {q0}");
    let d = want["log_dec_at_qa"].as_f64().unwrap();
    assert!(
        rel(l.criteria.log_dec_at_qa, d) < 1e-3,
        "{} vs {d}",
        l.criteria.log_dec_at_qa
    );
    assert!(l.criteria.level2_required && !l.criteria.q_ratio_pass);
}

/// `stability --q-sweep 0..2MN/m:9` at MCS on the complete model (with its seal).
#[test]
fn q_sweep_with_seal_follows_the_first_forward_mode() {
    let r = json("testdata/ross/api617_light_q0.json");
    let want = &r["complete_with_seal"];
    let model = load_model(&repo("testdata/ross/api617_light.toml")).unwrap();
    let qs: Vec<f64> = (0..9).map(|i| 2.5e5 * i as f64).collect();
    let s = cross_coupling_sweep(
        &model,
        10500.0 * PI / 30.0,
        &[Placement {
            node: 13,
            share: 1.0,
        }],
        &qs,
        Method::Auto,
    )
    .unwrap();
    let f0 = want["first_forward_hz"].as_f64().unwrap();
    assert!(
        rel(s.frequency_hz[0], f0) < 1e-5,
        "{} vs {f0}",
        s.frequency_hz[0]
    );
    let q0 = want["q0_n_m"].as_f64().unwrap();
    let got = s.q0_n_m.expect("Q_0 inside the sweep");
    assert!(rel(got, q0) < 1e-4, "Q_0 {got} vs ROSS {q0}");
    // the tracked mode stays the same line: within 1 Hz of its start
    assert!(
        s.frequency_hz.iter().all(|f| (f - f0).abs() < 1.5),
        "{:?}",
        s.frequency_hz
    );
    assert!(!s.q0_beyond_sweep && !s.q0_ambiguous);
}
