//! Transient (time-domain) response against the frequency-domain response, an independent
//! high-accuracy integration (scipy), ROSS 3.1, energy conservation and the convergence order.

mod common;
use common::*;
use faer::c64;
use rotorlab_lateral::analysis::response::{
    Unbalance, UnbalanceOptions, phase_lag_deg, unbalance_response,
};
use rotorlab_lateral::analysis::transient::{
    Order, SpeedProfile, TransientOptions, transient, transient_observed,
};
use rotorlab_lateral::assembly::Assembly;
use rotorlab_lateral::native::parse;
use std::f64::consts::PI;

/// A damped flexible rotor: 8 Timoshenko elements, one disk, two damped bearings.
fn damped_rotor(gyro: bool, damped: bool) -> rotorlab_lateral::RotorModel {
    let c = if damped { "2 kN*s/m" } else { "0 N*s/m" };
    let text = format!(
        "name = \"damped rotor\"\n[elements]\ngyroscopic = {gyro}\n[[shaft]]\nlength = \"1.0 m\"\nod = \"40 mm\"\nmaterial = \"steel\"\nelements = 8\n\
         [[disks]]\nz = \"0.625 m\"\nod = \"250 mm\"\nbore = \"40 mm\"\nwidth = \"40 mm\"\nmaterial = \"steel\"\n\
         [[bearings]]\nz = \"0 m\"\nk = \"5 MN/m\"\nc = \"{c}\"\n[[bearings]]\nz = \"1.0 m\"\nk = \"8 MN/m\"\nkxy = \"0 N/m\"\nc = \"{c}\"\n"
    );
    parse(&text, "damped.toml").unwrap()
}

/// Test 1: Constant speed, damped rotor: after the start transient has decayed (about 15 time
/// constants of the least damped mode), the 1X content of the last revolution equals the
/// frequency-domain unbalance response (complex amplitude at the disk and a bearing node).
/// Tolerance: 200 steps per revolution (not a whole number, so that the revolution windows
/// of the 1X analysis fall between samples) give Newmark's frequency warping (Ωh)²/12 = 8e-5 of the
/// excitation frequency in the dynamic stiffness; near the speed used (between the first and
/// second critical) that changes the response by < 1e-3; accepted 1e-3 relative amplitude
/// and 0.1° phase. Measured 4.6e-4, and 1.14e-4 with half the step (the ratio 4.0 of the
/// (Ωh)² warping).
#[test]
fn constant_speed_steady_state_equals_unbalance_response() {
    let model = damped_rotor(true, true);
    let w = 3000.0 * PI / 30.0;
    let u = vec![Unbalance {
        node: 5,
        magnitude: 1e-4,
        angle: 0.7,
    }];
    let rev = 2.0 * PI / w;
    let opts = TransientOptions {
        profile: SpeedProfile::Constant { speed: w },
        duration: 600.0 * rev,
        // not a whole number of steps per revolution: the 1X analysis clips its windows
        time_step: Some(rev / 200.37),
        unbalances: u.clone(),
        nodes: vec![5, 8],
        ..Default::default()
    };
    let r = transient(&model, &opts).unwrap();
    let f = unbalance_response(
        &model,
        &[w],
        &UnbalanceOptions {
            unbalances: u,
            nodes: Some(vec![5, 8]),
            ..Default::default()
        },
    )
    .unwrap();
    for (tn, fr) in r.nodes.iter().zip(&f.nodes) {
        let s = &tn.summary;
        for (amp, lag, z) in [
            (
                s.final_x_1x_m.unwrap(),
                s.final_x_phase_lag_deg.unwrap(),
                fr.x[0],
            ),
            (
                s.final_y_1x_m.unwrap(),
                s.final_y_phase_lag_deg.unwrap(),
                fr.y[0],
            ),
        ] {
            let z = c64::new(z[0], z[1]);
            let rel = (amp - z.norm()).abs() / z.norm();
            let dl = (lag - phase_lag_deg(z) + 540.0).rem_euclid(360.0) - 180.0;
            eprintln!(
                "node {}: {amp:.6e} vs {:.6e} ({rel:.2e}), lag {lag:.4} vs {:.4}",
                tn.node,
                z.norm(),
                phase_lag_deg(z)
            );
            assert!(
                rel < 1e-3,
                "node {}: amplitude {amp} vs {}",
                tn.node,
                z.norm()
            );
            assert!(
                dl.abs() < 0.1,
                "node {}: lag {lag} vs {}",
                tn.node,
                phase_lag_deg(z)
            );
        }
    }
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

/// The Jeffcott rotor of testdata/transient/jeffcott_runup.json (massless shaft, point mass,
/// rotor Rayleigh damping C = αM): one DOF per plane.
fn jeffcott(alpha: f64) -> rotorlab_lateral::RotorModel {
    let text = format!(
        "name = \"jeffcott\"\n[elements]\nbeam = \"euler-bernoulli\"\nmass = \"lumped\"\nrotary_inertia = false\ngyroscopic = false\n\
         [[materials]]\nname = \"massless steel\"\nE = \"211 GPa\"\nnu = 0.3\ndensity = \"0 kg/m^3\"\n\
         [[shaft]]\nlength = \"1.0 m\"\nod = \"20 mm\"\nmaterial = \"massless steel\"\nelements = 2\n\
         [[point_masses]]\nz = \"0.5 m\"\nmass = \"10 kg\"\n\
         [[bearings]]\nz = \"0 m\"\nk = \"1e8 N/m\"\n[[bearings]]\nz = \"1.0 m\"\nk = \"1e8 N/m\"\n\
         [damping]\nrayleigh = {{ alpha = {alpha} }}\n"
    );
    parse(&text, "jeffcott.toml").unwrap()
}

fn jeffcott_run(
    order: Order,
    h: f64,
) -> (
    serde_json::Value,
    rotorlab_lateral::analysis::transient::TransientResult,
) {
    let r = json("testdata/transient/jeffcott_runup.json");
    let alpha = r["model"]["rayleigh_alpha_1_s"].as_f64().unwrap();
    let model = jeffcott(alpha);
    let ru = &r["run_up"];
    let opts = TransientOptions {
        profile: SpeedProfile::Ramp {
            from: ru["from_rad_s"].as_f64().unwrap(),
            to: ru["to_rad_s"].as_f64().unwrap(),
        },
        duration: ru["duration_s"].as_f64().unwrap(),
        time_step: Some(h),
        unbalances: vec![Unbalance {
            node: 1,
            magnitude: 1e-4,
            angle: 30f64.to_radians(),
        }],
        nodes: vec![1],
        order: Some(order),
        // every step stored, so the samples fall on the fixture's times
        max_samples: usize::MAX,
        ..Default::default()
    };
    (r, transient(&model, &opts).unwrap())
}

/// Largest deviation from the fixture at its 801 times, relative to the largest |x|.
fn fixture_error(
    r: &serde_json::Value,
    t: &rotorlab_lateral::analysis::transient::TransientResult,
) -> f64 {
    let ts = t.time_s.clone();
    let n = &t.nodes[0];
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for (k, tt) in r["time_s"].as_array().unwrap().iter().enumerate() {
        let tt = tt.as_f64().unwrap();
        let i = ts.partition_point(|x| *x < tt - 1e-12);
        assert!((ts[i] - tt).abs() < 1e-9, "sample times {} vs {tt}", ts[i]);
        for (v, w) in [(&n.x_m, "x_m"), (&n.y_m, "y_m")] {
            let want = r[w][k].as_f64().unwrap();
            worst = worst.max((v[i] - want).abs());
            scale = scale.max(want.abs());
        }
    }
    worst / scale
}

/// Test 2: Run-up of a Jeffcott rotor from 0 to 1800 rpm in 4 s through its critical (851 rpm)
/// against scipy's DOP853 (rtol 1e-10; testdata/transient/jeffcott_runup.json, script
/// tools/transient/jeffcott_runup.py): the whole x and y traces, full order and modal.
/// Tolerance: h = 1e-4 s is 330 steps per period at 1800 rpm; the phase drift of average
/// acceleration, (ωh)²/12 = 3e-5 per radian of the 1800-rpm motion, is the error; measured
/// 1.6e-4 of the largest |x|, accepted 1e-3 (the modal run, two modes plus the static shapes,
/// spans the condensed 2-DOF system exactly and agrees as well).
#[test]
fn jeffcott_run_up_against_scipy() {
    for order in [Order::Full, Order::Modal(2)] {
        let (r, t) = jeffcott_run(order, 1e-4);
        let e = fixture_error(&r, &t);
        eprintln!(
            "{order:?}: relative error {e:.2e}, warnings {:?}",
            t.warnings
        );
        assert!(e < 1e-3, "{order:?}: {e}");
    }
}

/// Test 5: Observed order of convergence in h of the run-up against the scipy reference: halving
/// h divides the error by 4 (second order; accepted ratios 3.6–4.4, both steps fine enough
/// to be in the asymptotic range).
#[test]
fn run_up_converges_with_order_two() {
    let (r, t1) = jeffcott_run(Order::Full, 1e-3);
    let (_, t2) = jeffcott_run(Order::Full, 5e-4);
    let (e1, e2) = (fixture_error(&r, &t1), fixture_error(&r, &t2));
    let ratio = e1 / e2;
    eprintln!(
        "errors {e1:.3e} {e2:.3e}: ratio {ratio:.3}, order {:.3}",
        ratio.log2()
    );
    assert!((3.6..4.4).contains(&ratio), "ratio {ratio}");
}

/// Test 4: Undamped free vibration from an initial displacement (the static shape of a lateral
/// force at the disk), with and without gyroscopics, at constant speed: average acceleration
/// conserves the quadratic energy ½ q'ᵀMq' + ½ qᵀKq to round-off (ΩG is skew-symmetric and
/// does no work: q'ᵀ G q' = 0). Accepted drift 1e-10 of the energy over 4000 steps.
#[test]
fn undamped_energy_is_conserved() {
    for gyro in [false, true] {
        let model = damped_rotor(gyro, false);
        let asm = Assembly::new(&model).unwrap();
        let sm = asm.at_speed(&model, 0.0).unwrap();
        let n = asm.ndof;
        // initial displacement: a smooth shape (static deflection under a disk force)
        let mut q0 = vec![0.0; n];
        {
            let mut lu = rotorlab_core::sparse::LuSolver::<f64>::new(asm.pattern.clone()).unwrap();
            lu.factor(&sm.k).unwrap();
            q0[model.dof(5)] = 100.0;
            q0[model.dof(5) + 1] = -40.0;
            lu.solve(&mut q0);
        }
        let energy = |q: &[f64], v: &[f64]| {
            let mut mv = vec![0.0; n];
            let mut kq = vec![0.0; n];
            asm.pattern.mul_add(&sm.m, 1.0, v, &mut mv);
            asm.pattern.mul_add(&sm.k, 1.0, q, &mut kq);
            0.5 * (v.iter().zip(&mv).map(|(a, b)| a * b).sum::<f64>()
                + q.iter().zip(&kq).map(|(a, b)| a * b).sum::<f64>())
        };
        let e0 = energy(&q0, &vec![0.0; n]);
        let mut worst = 0.0f64;
        let opts = TransientOptions {
            profile: SpeedProfile::Constant {
                speed: 5000.0 * PI / 30.0,
            },
            duration: 0.2,
            time_step: Some(5e-5),
            initial_displacement: Some(q0),
            nodes: vec![5],
            order: Some(Order::Full),
            ..Default::default()
        };
        let r = transient_observed(&model, &opts, |_, q, v| {
            worst = worst.max((energy(q, v) - e0).abs());
        })
        .unwrap();
        eprintln!(
            "gyroscopic {gyro}: drift {:.2e} of {e0:.3e} over {} steps",
            worst / e0,
            r.steps
        );
        assert!(worst < 1e-10 * e0, "gyro {gyro}: drift {worst} of {e0}");
        // the orbit did move
        assert!(r.nodes[0].summary.max_radius_m > 0.0);
    }
}

/// Largest deviation of a transient result's output nodes from a ROSS record (fields
/// `node{n}_x_m`, `node{n}_y_m` at `time_s`), relative to the largest reference |x|, |y|.
fn ross_error(
    rec: &serde_json::Value,
    t: &rotorlab_lateral::analysis::transient::TransientResult,
) -> f64 {
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for (k, tt) in rec["time_s"].as_array().unwrap().iter().enumerate() {
        let tt = tt.as_f64().unwrap();
        let i = t.time_s.partition_point(|x| *x < tt - 1e-9);
        assert!(
            (t.time_s[i] - tt).abs() < 1e-9,
            "sample times {} vs {tt}",
            t.time_s[i]
        );
        for n in &t.nodes {
            for (v, c) in [(&n.x_m, "x"), (&n.y_m, "y")] {
                let want = rec[format!("node{}_{c}_m", n.node)][k].as_f64().unwrap();
                worst = worst.max((v[i] - want).abs());
                scale = scale.max(want.abs());
            }
        }
    }
    worst / scale
}

/// Test 3: ROSS 3.1 on Friswell 5.9.1 (testdata/transient/ross_friswell.json, script
/// tools/transient/ross_friswell.py), unbalance 1e-4 kg·m at node 2, from rest, x and y of
/// nodes 2 and 4.
/// - Constant 2500 rpm, 0.3 s: ROSS integrates with scipy's lsim (the exact solution for the
///   piecewise-linear sampled force, an independent method). rotorlab with h = 1e-5 s (10 times
///   finer than the samples; Newmark's phase error (ωh)²/12 ≈ 6e-5 per radian at the highest
///   excited mode): measured 7e-5 of the peak, accepted 2e-3.
/// - Run-up 0 → 4000 rpm in 1 s, h = 1e-4 s as ROSS, against ROSS's Newmark on the same step
///   with its `Ksdt` replaced by G (`run_up_kst_g`: the same equation): full order and the
///   default modal basis; Newmark against Newmark on one step, accepted 2e-3 of the peak.
///   Against ROSS's own `Ksdt` (`run_up`: one-sided and of the opposite sign,
///   docs/transient.md) the difference is 2.2% of the peak; the test checks that it stays
///   between 1% and 4% (the Ω'-term's size here: ROSS with and without its Ksdt differ by 0.8%).
#[test]
fn friswell_against_ross() {
    let model = rotorlab_lateral::load_model(&repo("examples/friswell_5_9_1.toml")).unwrap();
    let r = json("testdata/transient/ross_friswell.json");
    let u = vec![Unbalance {
        node: 2,
        magnitude: 1e-4,
        angle: 0.0,
    }];
    let c = &r["constant"];
    let opts = TransientOptions {
        profile: SpeedProfile::Constant {
            speed: c["speed_rad_s"].as_f64().unwrap(),
        },
        duration: 0.3,
        time_step: Some(1e-5),
        unbalances: u.clone(),
        nodes: vec![2, 4],
        max_samples: usize::MAX,
        ..Default::default()
    };
    let e = ross_error(c, &transient(&model, &opts).unwrap());
    eprintln!("constant speed: {e:.2e}");
    assert!(e < 2e-3, "constant: {e}");
    let ru = &r["run_up_kst_g"];
    for order in [Order::Full, Order::ModalAuto] {
        let opts = TransientOptions {
            profile: SpeedProfile::Ramp {
                from: 0.0,
                to: ru["to_rad_s"].as_f64().unwrap(),
            },
            duration: 1.0,
            time_step: Some(1e-4),
            unbalances: u.clone(),
            nodes: vec![2, 4],
            order: Some(order),
            max_samples: usize::MAX,
            ..Default::default()
        };
        let t = transient(&model, &opts).unwrap();
        let e = ross_error(ru, &t);
        eprintln!(
            "run-up {order:?} ({:?} modes, {:?} vectors): {e:.2e}",
            t.modes, t.basis_vectors
        );
        assert!(e < 2e-3, "run-up {order:?}: {e}");
        if order == Order::Full {
            let e = ross_error(&r["run_up"], &t);
            eprintln!("run-up against ROSS's own Ksdt: {e:.2e}");
            assert!((0.01..0.04).contains(&e), "against ROSS's Ksdt: {e}");
        }
    }
}

/// Gravity: a run with gravity and no unbalance starts from the static deflection and stays
/// there (constant speed, full and modal order; a run-up in modal order). The deflection is
/// checked against the static analysis (`static_analysis`, its own assembly of the weight and
/// its own solve): accepted 1e-9 of the sag (round-off) at constant speed. In the run-up
/// (0 → 300 rad/s in 0.2 s) the speed changes only the gyroscopic terms, which a static
/// deflection does not excite (q' = 0), but the angular-acceleration term Ω' G q_static acts as
/// a force of relative size Ω' I_p / k_bending ≈ 1e-3; measured 2.9e-4, accepted 2e-3.
#[test]
fn gravity_starts_from_and_keeps_the_static_deflection() {
    use rotorlab_lateral::analysis::statics::{StaticOptions, static_analysis};
    let model = damped_rotor(true, true);
    let st = static_analysis(&model, &StaticOptions::default()).unwrap();
    let sag = st.nodes[5].y_m;
    assert!(sag < 0.0);
    for (profile, order, tol) in [
        (SpeedProfile::Constant { speed: 300.0 }, Order::Full, 1e-9),
        (
            SpeedProfile::Constant { speed: 300.0 },
            Order::Modal(6),
            1e-9,
        ),
        (
            SpeedProfile::Ramp {
                from: 0.0,
                to: 300.0,
            },
            Order::ModalAuto,
            2e-3,
        ),
    ] {
        let opts = TransientOptions {
            profile,
            duration: 0.2,
            gravity: true,
            nodes: vec![5],
            order: Some(order),
            ..Default::default()
        };
        let r = transient(&model, &opts).unwrap();
        let n = &r.nodes[0];
        let dev = n
            .y_m
            .iter()
            .zip(&n.x_m)
            .map(|(y, x)| (y - sag).abs().max((x - st.nodes[5].x_m).abs()))
            .fold(0.0f64, f64::max);
        eprintln!(
            "{profile:?} {order:?}: sag {sag:.4e} m, deviation {:.2e}",
            dev / sag.abs()
        );
        assert!(dev < tol * sag.abs(), "{order:?}: {dev}");
    }
}

/// Phase 2, rub: synchronous full annular rub of the Jeffcott rotor of test 2 (m = 10 kg,
/// k = 79.5 kN/m, here ζ = 0.1) at 0.9 ω_n with an unbalance giving a linear orbit of
/// 3.1e-5 m against a clearance of 2e-5 m (k_s = k; μ = 0.1 and 0). Below resonance the
/// contact stiffening moves the rotor away from it, and the damping force cΩr exceeds the
/// friction's destabilising cross-coupling μ k_s r, so the full rub is the attracting state
/// (with ζ = 0.02 and μ = 0.1 it is not: the run settles into a non-circular partial rub). The steady circular orbit of radius r
/// solves the complex balance `(k − mΩ² + iΩc) Z + k_s (1 − δ/r)(1 + iμ) Z = m e Ω² e^{iφ}`,
/// |Z| = r: here by bisection on `r |D(r)| = m e Ω²` (D the bracket), after checking on a
/// grid that it has exactly one root above δ. After 8 s from rest (the start transient has
/// decayed) the last revolution's 1X of x must equal Z: amplitude within 1e-3 (Newmark's
/// (Ωh)²/12 = 8e-5 at 200 steps per revolution, amplified near resonance) and phase lag within
/// 0.1°; y is −iZ; the Newton iterations converge in every step.
#[test]
fn jeffcott_full_annular_rub_closed_form() {
    use rotorlab_lateral::analysis::transient::Rub;
    let (e_mod, d, l, kb, m): (f64, f64, f64, f64, f64) = (211e9, 0.020, 1.0, 1e8, 10.0);
    let i_area = PI * d.powi(4) / 64.0;
    let k = 1.0 / (l.powi(3) / (48.0 * e_mod * i_area) + 1.0 / (2.0 * kb));
    let wn = (k / m).sqrt();
    let alpha = 2.0 * 0.1 * wn;
    let c = alpha * m;
    let model = jeffcott(alpha);
    let w = 0.9 * wn;
    let (me, phi) = (1e-4, 20f64.to_radians());
    let (delta, ks, mu) = (2e-5, k, 0.1);
    let rev = 2.0 * PI / w;
    let opts = TransientOptions {
        profile: SpeedProfile::Constant { speed: w },
        duration: 8.0,
        time_step: Some(rev / 200.3),
        unbalances: vec![Unbalance {
            node: 1,
            magnitude: me,
            angle: phi,
        }],
        nodes: vec![1],
        rub: Some(Rub {
            node: 1,
            clearance: delta,
            stiffness: ks,
            friction: mu,
        }),
        ..Default::default()
    };
    for (order, mu) in [(Order::Full, mu), (Order::Modal(2), mu), (Order::Full, 0.0)] {
        let dfun = |r: f64| {
            let g = ks * (1.0 - delta / r);
            c64::new(k - m * w * w + g, w * c + mu * g)
        };
        let res = |r: f64| r * dfun(r).norm() - me * w * w;
        let grid: Vec<f64> = (1..=4000)
            .map(|i| delta * (1.0 + i as f64 * 1e-3))
            .collect();
        let roots = grid
            .windows(2)
            .filter(|g| res(g[0]) * res(g[1]) < 0.0)
            .count();
        assert_eq!(
            roots, 1,
            "the closed form must have one root above the clearance"
        );
        let (mut lo, mut hi) = (delta, delta * 5.0);
        assert!(res(lo) < 0.0 && res(hi) > 0.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if res(mid) > 0.0 { hi = mid } else { lo = mid }
        }
        let r = 0.5 * (lo + hi);
        let z = c64::from_polar(me * w * w, phi) / dfun(r);
        let rub = Rub {
            node: 1,
            clearance: delta,
            stiffness: ks,
            friction: mu,
        };
        let t = transient(
            &model,
            &TransientOptions {
                order: Some(order),
                rub: Some(rub),
                ..opts.clone()
            },
        )
        .unwrap();
        let s = &t.nodes[0].summary;
        let rs = t.rub.as_ref().unwrap();
        let (ax, lx) = (s.final_x_1x_m.unwrap(), s.final_x_phase_lag_deg.unwrap());
        let (ay, ly) = (s.final_y_1x_m.unwrap(), s.final_y_phase_lag_deg.unwrap());
        eprintln!(
            "{order:?} mu {mu}: r = {r:.6e} (closed form), x {ax:.6e} lag {lx:.3} vs {:.3}; y {ay:.6e} lag {ly:.3} vs {:.3}; contact {:.3}, newton max {} unconverged {}",
            phase_lag_deg(z),
            phase_lag_deg(c64::new(0.0, -1.0) * z),
            rs.contact_fraction,
            rs.newton_max_iterations,
            rs.newton_unconverged_steps
        );
        assert!(
            (ax / r - 1.0).abs() < 1e-3 && (ay / r - 1.0).abs() < 1e-3,
            "{order:?}"
        );
        let dl = |a: f64, b: f64| ((a - b + 540.0).rem_euclid(360.0) - 180.0).abs();
        assert!(dl(lx, phase_lag_deg(z)) < 0.1, "{order:?}");
        assert!(
            dl(ly, phase_lag_deg(c64::new(0.0, -1.0) * z)) < 0.1,
            "{order:?}"
        );
        assert_eq!(rs.newton_unconverged_steps, 0);
        assert!(rs.contact_fraction > 0.5);
    }
}

/// Phase 2, rub: a clearance larger than the orbit never closes, and the run is the linear
/// run to the last bit (the nonlinear step with a zero contact force is the linear step).
#[test]
fn rub_without_contact_is_the_linear_run() {
    use rotorlab_lateral::analysis::transient::Rub;
    let model = damped_rotor(true, true);
    let base = TransientOptions {
        profile: SpeedProfile::Ramp {
            from: 0.0,
            to: 500.0,
        },
        duration: 0.5,
        unbalances: vec![Unbalance {
            node: 5,
            magnitude: 1e-4,
            angle: 0.3,
        }],
        nodes: vec![5, 8],
        order: Some(Order::Full),
        ..Default::default()
    };
    let lin = transient(&model, &base).unwrap();
    let rub = transient(
        &model,
        &TransientOptions {
            rub: Some(Rub {
                node: 5,
                clearance: 1.0,
                stiffness: 1e8,
                friction: 0.2,
            }),
            ..base.clone()
        },
    )
    .unwrap();
    assert_eq!(rub.rub.as_ref().unwrap().contact_steps, 0);
    let worst = lin
        .nodes
        .iter()
        .zip(&rub.nodes)
        .flat_map(|(a, b)| {
            a.x_m
                .iter()
                .zip(&b.x_m)
                .chain(a.y_m.iter().zip(&b.y_m))
                .map(|(p, q)| (p - q).abs())
        })
        .fold(0.0f64, f64::max);
    let scale = lin.nodes[0].summary.max_radius_m;
    eprintln!("no contact: largest difference {worst:.2e} of {scale:.3e}");
    assert!(worst <= 1e-12 * scale, "{worst}");
}
