//! Frequency-dependent tables for rotor models (`table_for_rotor_whirl`), checked against the
//! calculators' own frequency-dependent outputs: the AMB's `coefficients_at(ω)`, the seal's
//! impedance `H(Ω, ±ω)` and the tilting-pad bearing's synchronous reduction of its full pad
//! matrices (at ω = Ω).

use num_complex::Complex64 as C;
use rotorlab_bearings::file::{BearingDef, load};
use rotorlab_bearings::{LoadFrame, table_for_rotor, table_for_rotor_whirl};
use std::path::PathBuf;

fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/bearings")
        .join(name)
}

/// The AMB table has no speed axis; at its frequencies it holds `coefficients_at(ω)` exactly;
/// at a grid frequency equal to the speed the synchronous `at` equals the synchronous
/// operating point of `rotorlab bearing` (the old speed table).
#[test]
fn magnetic_bearing_table_is_k_and_c_of_the_controller() {
    let path = example("amb_pid.toml");
    let BearingDef::Magnetic { bearing, .. } = load(&path).unwrap() else {
        panic!("not an AMB")
    };
    let speeds = [100.0, 500.0, 1000.0];
    let t = table_for_rotor(&path, 1.0, -std::f64::consts::FRAC_PI_2, &speeds).unwrap();
    assert!(t.is_frequency_dependent() && t.is_speed_independent());
    let f = t.frequencies().unwrap().to_vec();
    assert_eq!(f.len(), rotorlab_bearings::WHIRL_POINTS);
    assert!((f[f.len() - 1] - 2000.0).abs() < 1e-9);
    for w in &f {
        let a = bearing.coefficients_at(*w).unwrap();
        for s in [0.0, 300.0, 5000.0] {
            let (c, _) = t.at_whirl(s, *w).unwrap();
            assert_eq!(c.k[0][0], a.stiffness_n_m);
            assert_eq!(c.k[1][1], a.stiffness_n_m);
            assert_eq!(c.c[0][0], a.damping_n_s_m);
            assert_eq!(c.k[0][1], 0.0);
        }
    }
    // synchronous evaluation at a grid frequency = the synchronous operating point
    let (c, _) = t.at(f[6]).unwrap();
    let op = bearing.operating_point(f[6]).unwrap();
    assert_eq!(c.k, op.k);
    assert_eq!(c.c, op.c);
    // between grid points, PCHIP of a smooth K(ω): within 1e-4 on this 25-point grid
    // (observed 1.2e-5)
    let w = 0.5 * (f[3] + f[4]);
    let (c, _) = t.at_whirl(0.0, w).unwrap();
    let a = bearing.coefficients_at(w).unwrap();
    let e = (c.k[0][0] - a.stiffness_n_m).abs() / a.stiffness_n_m.abs();
    println!(
        "AMB K between grid points: PCHIP {:.6e} vs exact {:.6e} (rel {e:.2e})",
        c.k[0][0], a.stiffness_n_m
    );
    assert!(e < 1e-4);
}

/// The seal table reproduces the finite-length seal's impedance at the tabulated (Ω, ω), for
/// forward and backward whirl: `H(±ω)` from the table's `Z(ω) = K + iωC − ω²M` equals
/// `impedance(Ω, ±ω)` to 1e-9 of |H|.
#[test]
fn seal_table_reproduces_the_impedance() {
    let path = example("seal_kanki_kawakami.toml");
    let BearingDef::Seal { seal, .. } = load(&path).unwrap() else {
        panic!("not a seal")
    };
    let speeds = [200.0, 400.0];
    let whirl: Vec<f64> = (0..9).map(|k| 100.0 * k as f64).collect();
    let t = table_for_rotor_whirl(&path, 1.0, 0.0, &speeds, Some(&whirl)).unwrap();
    assert!(t.is_frequency_dependent() && !t.is_speed_independent());
    let mut worst: f64 = 0.0;
    for om in speeds {
        for w in &whirl {
            let (co, ex) = t.at_whirl(om, *w).unwrap();
            assert!(!ex);
            let z = |i: usize, j: usize| C::new(co.k[i][j] - w * w * co.m[i][j], w * co.c[i][j]);
            // forward orbit (1, −i): H_f = Z_xx − i Z_xy; backward (1, i): conj H(−ω) = Z_xx + i Z_xy
            let hf = z(0, 0) - C::i() * z(0, 1);
            let hb = (z(0, 0) + C::i() * z(0, 1)).conj();
            for (h, wh) in [(hf, *w), (hb, -*w)] {
                let r = seal.impedance(om, wh).unwrap();
                let want = C::new(r.direct_n_m, r.quadrature_n_m);
                let e = (h - want).norm() / want.norm();
                worst = worst.max(e);
                assert!(e <= 1e-9, "Ω {om}, ω {wh}: {h} vs {want}");
            }
            // skew-symmetric (centred seal)
            assert!((co.k[0][0] - co.k[1][1]).abs() <= 1e-9 * co.k[0][0].abs());
            assert!((co.k[0][1] + co.k[1][0]).abs() <= 1e-9 * co.k[0][0].abs());
        }
    }
    println!("seal: largest relative impedance difference {worst:.2e}");
}

/// The tilting-pad table, reduced at ω = Ω, equals the synchronously reduced K and C of the
/// operating point (1e-9), and differs from them elsewhere (the pad DOFs make the reduced
/// coefficients frequency dependent).
#[test]
fn tilting_pad_table_reduces_at_each_frequency() {
    let path = example("tilting_pad_4_lbp.toml");
    let BearingDef::TiltingPad { bearing, .. } = load(&path).unwrap() else {
        panic!("not a tilting-pad bearing")
    };
    let om = 300.0;
    let load_n = 2000.0;
    let whirl = [0.0, 150.0, 300.0, 600.0];
    let t = table_for_rotor_whirl(
        &path,
        load_n,
        -std::f64::consts::FRAC_PI_2,
        &[om],
        Some(&whirl),
    )
    .unwrap();
    let op = bearing
        .operating_point(load_n, om, &LoadFrame::default())
        .unwrap();
    let (co, _) = t.at_whirl(om, om).unwrap();
    let scale = op.k.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    let cscale = op.c.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    for i in 0..2 {
        for j in 0..2 {
            assert!((co.k[i][j] - op.k[i][j]).abs() <= 1e-9 * scale, "k{i}{j}");
            assert!((co.c[i][j] - op.c[i][j]).abs() <= 1e-9 * cscale, "c{i}{j}");
        }
    }
    let (c0, _) = t.at_whirl(om, 0.0).unwrap();
    let (c2, _) = t.at_whirl(om, 600.0).unwrap();
    println!(
        "TPJB kyy at 0, Ω, 2Ω: {:.5e} {:.5e} {:.5e} N/m",
        c0.k[1][1], co.k[1][1], c2.k[1][1]
    );
    assert!((c2.k[1][1] - co.k[1][1]).abs() > 1e-6 * scale);
}

/// Bad whirl frequencies and types without frequency dependence.
#[test]
fn whirl_bad_input() {
    let amb = example("amb_pid.toml");
    let e = table_for_rotor_whirl(&amb, 1.0, 0.0, &[100.0], Some(&[0.0, 50.0, 20.0]))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("frequencies") && e.contains("strictly increasing"),
        "{e}"
    );
    let e = table_for_rotor_whirl(&amb, 1.0, 0.0, &[100.0], Some(&[-1.0, 50.0]))
        .unwrap_err()
        .to_string();
    assert!(e.contains("whirl") && e.contains("-1"), "{e}");
    // a plain journal bearing keeps its speed table
    let plain = example("short_friswell_p181.toml");
    let t = table_for_rotor_whirl(
        &plain,
        500.0,
        -std::f64::consts::FRAC_PI_2,
        &[100.0, 200.0],
        Some(&[0.0, 10.0]),
    )
    .unwrap();
    assert!(!t.is_frequency_dependent());
}

/// The role of each example definition in a rotor model's statics: journal and rolling
/// bearings need their share of the load, a magnetic bearing shares it, the damper without a
/// centring spring and the seals carry none (a damper with a spring shares it).
#[test]
fn rotor_roles_of_the_examples() {
    use rotorlab_bearings::rotor_role;
    use rotorlab_core::coeff::SupportRole::*;
    for (file, want) in [
        ("plain_two_axial_groove.toml", Journal),
        ("short_friswell_p181.toml", Journal),
        ("long_plain.toml", Journal),
        ("tilting_pad_4_lbp.toml", Journal),
        ("ball_6205.toml", Journal),
        ("amb_pid.toml", Support),
        ("sfd_short_cavitated.toml", Damper),
        ("seal_kanki_kawakami.toml", Seal),
        ("labyrinth_ross_rotor_teeth.toml", Seal),
    ] {
        assert_eq!(rotor_role(&example(file)).unwrap(), want, "{file}");
    }
    let text = std::fs::read_to_string(example("sfd_short_cavitated.toml")).unwrap();
    let dir = std::env::temp_dir().join(format!("rotorlab-role-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sprung = dir.join("sfd_sprung.toml");
    // (the example has no tables, so a key appended at the end is a top-level key)
    assert!(!text.contains("\n["));
    let body = format!("{text}\ncentring_stiffness = \"5 MN/m\"\n");
    std::fs::write(&sprung, body).unwrap();
    let got = rotor_role(&sprung);
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(got.unwrap(), Support);
}
