//! The finite-length Reynolds solver against its limits and references: the short-bearing
//! (Ocvirk) limit as L/D → 0, the long full-film (Sommerfeld) limit as L/D grows, mesh
//! convergence, force balance at equilibrium, the two coefficient methods, and the Someya
//! two-axial-groove table.

use rotorlab_bearings::reynolds::{Cavitation, FiniteBearing, Groove, Lobes, Turbulence};
use rotorlab_bearings::short::ShortBearing;
use rotorlab_bearings::{BearingError, LoadFrame};
use std::f64::consts::PI;

const R: f64 = 0.05;
const C: f64 = 1e-4;
const MU: f64 = 0.1;

fn bearing(l_over_d: f64, nt: usize, nz: usize, cav: Cavitation) -> FiniteBearing {
    FiniteBearing {
        radius_m: R,
        length_m: 2.0 * R * l_over_d,
        clearance_m: C,
        viscosity_pa_s: MU,
        grooves: vec![],
        n_theta: nt,
        n_z: nz,
        cavitation: cav,
        turbulence: Turbulence::Laminar,
        lobes: None,
        density_kg_m3: 870.0,
    }
}

fn no_grooves(b: &FiniteBearing) -> rotorlab_bearings::reynolds::Layout {
    b.layout(-PI / 2.0)
}

/// Dimensionless force of the film at journal position (ε, 0), no squeeze.
fn force(b: &FiniteBearing, e: f64) -> [f64; 2] {
    b.solve([e, 0.0], [0.0, 0.0], &no_grooves(b), None)
        .unwrap()
        .force
}

/// Short-bearing limit: with the load of Ocvirk's ε = 0.5 at each L/D, the finite solver's
/// eccentricity and attitude approach Ocvirk's as L/D → 0: the error falls with every
/// halving (O((L/D)²) until the grid's own error of ~0.1 % shows) and is below 0.5 % at
/// L/D = 1/16.
#[test]
fn short_bearing_limit() {
    let omega = 100.0;
    let mut errors = Vec::new();
    for ld in [0.25, 0.125, 0.0625] {
        let b = bearing(ld, 120, 8, Cavitation::Reynolds);
        let s = ShortBearing {
            radius_m: R,
            length_m: b.length_m,
            clearance_m: C,
            viscosity_pa_s: MU,
            density_kg_m3: 870.0,
        };
        // the load Ocvirk carries at ε = 0.5
        let w =
            ShortBearing::load_function(0.5) * MU * omega * R * b.length_m.powi(3) / (4.0 * C * C);
        let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
        let q = s.operating_point(w, omega, &LoadFrame::default()).unwrap();
        assert!((q.eccentricity_ratio.unwrap() - 0.5).abs() < 1e-12);
        let err = (p.eccentricity_ratio.unwrap() - 0.5).abs() / 0.5;
        let derr = (p.attitude_angle_deg.unwrap() - q.attitude_angle_deg.unwrap()).abs();
        errors.push(err);
        println!(
            "L/D {ld}: eps {:.5}, attitude {:.3} vs {:.3} deg",
            p.eccentricity_ratio.unwrap(),
            p.attitude_angle_deg.unwrap(),
            q.attitude_angle_deg.unwrap()
        );
        assert!(derr < 50.0 * err.max(1e-4) + 0.5);
    }
    assert!(errors[2] < 5e-3, "{errors:?}");
    assert!(
        errors[0] / errors[1] > 2.0 && errors[1] / errors[2] > 2.0,
        "{errors:?}"
    );
}

/// Long-bearing limit, full film: the force per unit length approaches Sommerfeld's
/// `F_t = 12πμΩR³Lε/(c²(2+ε²)√(1−ε²))`, perpendicular to the line of centres, as L/D grows
/// (error O(D/L): 45 %, 23 %, 12 % at L/D = 2, 4, 8; extrapolated to 0.3 %); and the short
/// full-film limit `πμΩRL³ε/(2c²(1−ε²)^{3/2})` as L/D → 0.
#[test]
fn long_and_short_full_film_limits() {
    let e: f64 = 0.4;
    let mut long_err = Vec::new();
    for ld in [2.0, 4.0, 8.0] {
        let b = bearing(ld, 120, 24, Cavitation::FullFilm);
        let f = force(&b, e);
        // dimensional F = 6μΩR⁴/c² · F̄; Sommerfeld F_t/(6μΩR⁴/c²) = 2π ε (L/R)/((2+ε²)√(1−ε²))
        let want = 2.0 * PI * e * (b.length_m / R) / ((2.0 + e * e) * (1.0 - e * e).sqrt());
        assert!(
            f[0].abs() < 1e-6 * f[1].abs(),
            "full film: no radial force, {f:?}"
        );
        long_err.push((f[1] - want).abs() / want);
    }
    println!("long-bearing limit errors {long_err:?}");
    // the end effect is first order in D/L: error × L/D nearly constant …
    let scaled: Vec<f64> = long_err
        .iter()
        .zip([2.0, 4.0, 8.0])
        .map(|(e, ld)| e * ld)
        .collect();
    assert!(scaled.iter().all(|v| (0.8..1.0).contains(v)), "{scaled:?}");
    // … so Richardson's extrapolation of the force per unit length from L/D = 4 and 8 gives
    // the infinitely long bearing within 1 %
    let extrapolated = 2.0 * (1.0 - long_err[2]) - (1.0 - long_err[1]);
    assert!((extrapolated - 1.0).abs() < 0.01, "{extrapolated}");
    let mut short_err = Vec::new();
    for ld in [0.2, 0.1, 0.05] {
        let b = bearing(ld, 120, 8, Cavitation::FullFilm);
        let f = force(&b, e);
        // πμΩRL³ε/(2c²(1−ε²)^{3/2}) / (6μΩR⁴/c²)
        let want = PI * (b.length_m / R).powi(3) * e / (12.0 * (1.0 - e * e).powf(1.5));
        short_err.push((f[1] - want).abs() / want);
    }
    println!("short-bearing limit errors {short_err:?}");
    assert!(
        short_err[2] < 0.01 && short_err[0] > short_err[1] && short_err[1] > short_err[2],
        "{short_err:?}"
    );
}

/// Mesh convergence at a fixed position (L/D = 0.5, ε = 0.6): the force changes by a factor
/// of about 4 per halving of the cells (second order) for the full film; with Reynolds
/// cavitation the order is observed between 1 and 2 (the rupture line cuts the cells).
#[test]
fn mesh_convergence() {
    for (cav, lo) in [(Cavitation::FullFilm, 3.5), (Cavitation::Reynolds, 1.8)] {
        let f: Vec<f64> = [(36, 4), (72, 8), (144, 16), (288, 32)]
            .iter()
            .map(|&(nt, nz)| {
                let b = bearing(0.5, nt, nz, cav);
                let v = force(&b, 0.6);
                v[0].hypot(v[1])
            })
            .collect();
        let r1 = (f[1] - f[0]).abs() / (f[2] - f[1]).abs();
        let r2 = (f[2] - f[1]).abs() / (f[3] - f[2]).abs();
        println!(
            "{cav:?}: forces {f:?}, ratios {r1:.2} {r2:.2} (order {:.2})",
            r2.log2()
        );
        assert!(r2 > lo, "{cav:?}: convergence ratio {r2}");
        assert!((f[3] - f[2]).abs() < 2e-3 * f[3]);
    }
}

/// Equilibrium balances the load to 1e-6 (Newton to 1e-9); the coefficients from the
/// perturbation equations and from small-step differences of the free-boundary solution agree
/// within 1 % (observed ~1e-6: Reynolds' condition makes the boundary motion second order);
/// the damping matrix of a plain bearing is symmetric; a load in another direction rotates
/// the results.
#[test]
fn equilibrium_and_coefficient_methods() {
    let b = bearing(0.5, 72, 10, Cavitation::Reynolds);
    let omega = 150.0;
    for frame in [
        LoadFrame::default(),
        LoadFrame::from_angle(30f64.to_radians()),
    ] {
        let w = 2000.0;
        let (p, diff) = b.operating_point_checked(w, omega, &frame).unwrap();
        assert!(diff < 0.01, "{diff}");
        let pos = p.journal_position_m.unwrap();
        let film = b
            .solve([pos[0] / C, pos[1] / C], [0.0, 0.0], &no_grooves(&b), None)
            .unwrap();
        let scale = 6.0 * MU * omega * R.powi(4) / (C * C);
        let f = [film.force[0] * scale, film.force[1] * scale];
        let want = [-w * frame.load_direction[0], -w * frame.load_direction[1]];
        assert!(
            (f[0] - want[0]).hypot(f[1] - want[1]) < 1e-6 * w,
            "{f:?} vs {want:?}"
        );
        assert!((p.c[0][1] - p.c[1][0]).abs() < 1e-6 * p.c[0][0]);
        // the load-frame (dimensionless) results do not depend on the load direction
        let k = p.k_dimensionless.unwrap();
        let (q, _) = b
            .operating_point_checked(w, omega, &LoadFrame::default())
            .unwrap();
        let kq = q.k_dimensionless.unwrap();
        for i in 0..2 {
            for j in 0..2 {
                assert!((k[i][j] - kq[i][j]).abs() < 1e-6 * kq[0][0].abs().max(kq[0][1].abs()));
            }
        }
    }
}

/// Rows of a reference CSV (comment lines start with `#`, one header line).
fn csv_rows(name: &str) -> Vec<Vec<f64>> {
    let path = format!("{}/../../testdata/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .collect()
}

/// A two-axial-groove bearing (zero-pressure grooves of `groove_deg` at ±90° from the load).
fn two_groove(l_over_d: f64, groove_deg: f64) -> FiniteBearing {
    let groove = |a: f64| Groove {
        angle: a,
        width: groove_deg.to_radians(),
        pressure_pa: 0.0,
    };
    FiniteBearing {
        grooves: vec![groove(PI / 2.0), groove(-PI / 2.0)],
        ..bearing(l_over_d, 144, 16, Cavitation::Reynolds)
    }
}

/// The operating point at Sommerfeld number `s` (S = μ N L D/W (R/c)², N = 25 rev/s) and its
/// results in the tables' load frame: `[ε, φ°, Kxx, Kxy, Kyx, Kyy, Bxx, Bxy, Byx, Byy]` with
/// x along the load and y perpendicular in the direction of rotation (x = −y′, y = x′).
fn table_point(b: &FiniteBearing, s: f64) -> [f64; 10] {
    let n = 25.0;
    let w = MU * n * b.length_m * 2.0 * R / s * (R / C).powi(2);
    let p = b
        .operating_point(w, 2.0 * PI * n, &LoadFrame::default())
        .unwrap();
    let k = p.k_dimensionless.unwrap();
    let c = p.c_dimensionless.unwrap();
    [
        p.eccentricity_ratio.unwrap(),
        p.attitude_angle_deg.unwrap(),
        k[1][1],
        -k[1][0],
        -k[0][1],
        k[0][0],
        c[1][1],
        -c[1][0],
        -c[0][1],
        c[0][0],
    ]
}

/// `|got − want| ≤ max(rel·|want|, abs)`.
fn near(got: f64, want: f64, rel: f64, abs: f64) -> bool {
    (got - want).abs() <= (rel * want.abs()).max(abs)
}

/// Lund & Thomsen (1978), two 20° axial grooves, L/D = 0.5 and 1 (rows as transcribed in
/// ROSS 3.1's literature tests): ε within 0.01, φ within 0.5°, all seven tabulated
/// coefficients within 6 % or 0.06 (the tolerance of such calculated tables; observed: ε
/// 0.003, φ 0.3°, coefficients ≤ 3.5 %).
#[test]
fn lund_thomsen_two_axial_groove_tables() {
    let mut worst: f64 = 0.0;
    for v in csv_rows("reference/bearings/lund_thomsen_1978_two_axial_groove.csv") {
        let got = table_point(&two_groove(v[0], 20.0), v[1]);
        assert!(
            (got[0] - v[2]).abs() < 0.01,
            "L/D {} S {}: eps {} vs {}",
            v[0],
            v[1],
            got[0],
            v[2]
        );
        assert!(
            (got[1] - v[3]).abs() < 0.5,
            "L/D {} S {}: phi {} vs {}",
            v[0],
            v[1],
            got[1],
            v[3]
        );
        // table columns Kxx Kxy Kyx Kyy Bxx Bxy Byy
        let ours = [got[2], got[3], got[4], got[5], got[6], got[7], got[9]];
        for (name, (g, w)) in ["Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byy"]
            .iter()
            .zip(ours.iter().zip(&v[4..11]))
        {
            assert!(
                near(*g, *w, 0.06, 0.06),
                "L/D {} S {}: {name} {g:.3} vs {w}",
                v[0],
                v[1]
            );
            worst = worst.max((g - w).abs() / w.abs().max(1.0));
        }
    }
    println!("Lund & Thomsen: largest coefficient difference {worst:.3}");
}

/// Someya's two-axial-groove table (L/D = 0.5, shared reference, transcribed) with two 10°
/// grooves (the transcription gives no width; Someya's bearings have 10°): ε within 0.02 and
/// φ within 2° on every row (observed 0.002, 0.8°) — the acceptance tolerance. The
/// coefficients are compared with ROSS 3.1's finite-length engine on the same bearing at the
/// same S (`testdata/ross/two_axial_groove_LD0.5.json`, tools/ross/two_axial_groove_bearing.py):
/// ε within 0.005, φ within 1°, the eight coefficients within 12 % or 0.06 up to ε = 0.7
/// (observed ≤ 4 % except at S = 0.798, where ROSS's K_yx and B_yy are 10 % below this
/// solver's, whose values change by < 1 % from 144 × 16 to 720 × 40: ROSS's default mesh of
/// 40 cells per pad is the coarser; above ε = 0.7 it gives K_yy 8 % and B_yy 10 % lower). The table's own coefficients are not asserted: they are inconsistent with
/// its ε(S), φ(S) columns (see `equilibrium_locus_identity`) and with both ROSS and Lund &
/// Thomsen — docs/bearings.md gives the numbers.
#[test]
fn someya_two_axial_groove_table() {
    let b = two_groove(0.5, 10.0);
    let ross: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../testdata/ross/two_axial_groove_LD0.5.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let ross = ross["someya_10deg_grooves"].as_array().unwrap();
    let rows = csv_rows("reference/bearings/someya_two_axial_groove_LD0.5.csv");
    assert_eq!(rows.len(), ross.len());
    for (v, r) in rows.iter().zip(ross) {
        let got = table_point(&b, v[0]);
        assert!(
            (got[0] - v[1]).abs() < 0.02,
            "S {}: eps {} vs {}",
            v[0],
            got[0],
            v[1]
        );
        assert!(
            (got[1] - v[2]).abs() < 2.0,
            "S {}: phi {} vs {}",
            v[0],
            got[1],
            v[2]
        );
        let f = |k: &str| r[k].as_f64().unwrap();
        assert_eq!(f("S"), v[0]);
        assert!((got[0] - f("eps")).abs() < 0.005, "S {}: eps vs ROSS", v[0]);
        assert!(
            (got[1] - f("phi_deg")).abs() < 1.0,
            "S {}: phi vs ROSS",
            v[0]
        );
        if got[0] > 0.71 {
            continue;
        }
        for (i, name) in ["Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byx", "Byy"]
            .iter()
            .enumerate()
        {
            assert!(
                near(got[2 + i], f(name), 0.12, 0.06),
                "S {}: {name} {:.3} vs ROSS {:.3}",
                v[0],
                got[2 + i],
                f(name)
            );
        }
    }
}

/// An identity every equilibrium table must obey, whatever the film model: along the
/// equilibrium locus the fluid force is −W x̂, so differentiating with respect to the load
/// gives `K̄ · dε⃗/d ln(1/S) = x̂` (ε⃗ = ε(cos φ, sin φ) in the load frame, K̄ = k c/W). The
/// solver's stiffness satisfies it to 3e-3 of the load (central differences in S, whose own
/// error reaches 2e-3 at ε = 0.9); Someya's
/// transcribed stiffness, applied to the same locus (which matches the table's to 0.002 and
/// 0.8°), misses the second component by up to 0.08 at small ε — the table's K columns do
/// not belong to its own ε, φ columns.
#[test]
fn equilibrium_locus_identity() {
    let b = two_groove(0.5, 10.0);
    let mut someya_worst: f64 = 0.0;
    for v in csv_rows("reference/bearings/someya_two_axial_groove_LD0.5.csv") {
        let loc = |s: f64| {
            let p = table_point(&b, s);
            let phi = p[1].to_radians();
            [p[0] * phi.cos(), p[0] * phi.sin()]
        };
        let h = 1e-3;
        let (a, c) = (loc(v[0] * (1.0 - h)), loc(v[0] * (1.0 + h)));
        // d ln(1/S) from S(1+h) to S(1−h)
        let dl = ((1.0 + h) / (1.0 - h)).ln();
        let d = [(a[0] - c[0]) / dl, (a[1] - c[1]) / dl];
        let k = table_point(&b, v[0]);
        let ours = [k[2] * d[0] + k[3] * d[1], k[4] * d[0] + k[5] * d[1]];
        assert!(
            (ours[0] - 1.0).abs() < 3e-3 && ours[1].abs() < 3e-3,
            "S {}: K·dε/dln(1/S) = {ours:?}",
            v[0]
        );
        someya_worst = someya_worst.max((v[8] * d[0] + v[9] * d[1]).abs());
    }
    println!("Someya's stiffness on the locus: second component up to {someya_worst:.3}");
    assert!(
        someya_worst > 0.05,
        "the transcribed table became consistent: revisit the docs"
    );
}

/// Full film (`cavitation = "full-film"`, negative pressures kept) in a plain bearing without
/// grooves: by symmetry the pressure is antisymmetric about the line of centres, so the force
/// is perpendicular to it (φ = 90°), and turning the journal about the centre turns the force
/// with it, so in the line-of-centres frame K_rr = K_tt = 0 and K_rt = F/e = 1/ε (k·c/W).
/// Checked at S = 2, 0.5, 0.1 (φ within 1e-6°, identities within 1e-9 of K_rt; observed
/// 1e-14: the grid starts at the load line and the film is symmetric on it) with the
/// perturbation equations against differences of the full solution (1e-6). (The perturbation used to keep only the positive-pressure
/// nodes, which made full-film equilibria fail.)
#[test]
fn full_film_equilibrium_and_symmetry() {
    let b = bearing(0.5, 144, 16, Cavitation::FullFilm);
    for s in [2.0, 0.5, 0.1] {
        let n = 25.0;
        let w = MU * n * b.length_m * 2.0 * R / s * (R / C).powi(2);
        let (p, diff) = b
            .operating_point_checked(w, 2.0 * PI * n, &LoadFrame::default())
            .unwrap();
        assert!(diff < 1e-6, "S {s}: perturbation vs differences {diff}");
        let e = p.eccentricity_ratio.unwrap();
        let phi = p.attitude_angle_deg.unwrap();
        assert!((phi - 90.0).abs() < 1e-6, "S {s}: phi {phi}");
        // load frame (x along the load, y perpendicular): K = [[k11, −k10], [−k01, k00]]
        let k = p.k_dimensionless.unwrap();
        let kl = [[k[1][1], -k[1][0]], [-k[0][1], k[0][0]]];
        let (c, sn) = (phi.to_radians().cos(), phi.to_radians().sin());
        // rows/columns r = (c, s), t = (−s, c)
        let rt = |a: [f64; 2], bb: [f64; 2]| {
            a[0] * (kl[0][0] * bb[0] + kl[0][1] * bb[1])
                + a[1] * (kl[1][0] * bb[0] + kl[1][1] * bb[1])
        };
        let (r, t) = ([c, sn], [-sn, c]);
        let (krr, krt, ktt) = (rt(r, r), rt(r, t), rt(t, t));
        println!(
            "S {s}: eps {e:.4} phi {phi:.4} K_rr {krr:.2e} K_tt {ktt:.2e} K_rt {krt:.5} 1/eps {:.5}",
            1.0 / e
        );
        assert!(
            krr.abs() < 2e-3 * krt.abs() && ktt.abs() < 2e-3 * krt.abs(),
            "S {s}"
        );
        assert!((krt * e - 1.0).abs() < 2e-3, "S {s}: K_rt ε = {}", krt * e);
    }
}

/// Every geometry option finds its equilibrium: three cavitation models × plain bore, two
/// axial grooves (ambient or 1 bar supply), a 160° partial arc × round, lemon (preload 0.5)
/// and three-lobe (preload 0.4, offset 0.6) bores, at a heavy load along −y (4 MPa specific
/// load, where a lobe's minimum film is small) and a light load at 37° from −y at 10 000 rpm;
/// two turbulent cases. The perturbation equations agree with differences of the full
/// solution to 2e-3 on this 72 × 12 grid (observed ≤ 1e-3; 1e-4 on 72 × 24: the rupture
/// line crossing cells). (The damped Newton iteration was added for these: lobed bores at high
/// load used to stop with "the journal touches the bearing", the mass-conserving film on a
/// three-lobe bore did not converge in 60 steps.)
#[test]
fn every_geometry_option_reaches_equilibrium() {
    let g = |a: f64, w: f64, p: f64| Groove {
        angle: a.to_radians(),
        width: w.to_radians(),
        pressure_pa: p,
    };
    let base = FiniteBearing {
        viscosity_pa_s: 0.02,
        ..bearing(0.5, 72, 12, Cavitation::Reynolds)
    };
    let grooves = [
        ("plain", vec![]),
        ("two grooves", vec![g(90.0, 20.0, 0.0), g(-90.0, 20.0, 0.0)]),
        ("supplied", vec![g(90.0, 20.0, 1e5), g(-90.0, 20.0, 1e5)]),
        ("partial", vec![g(180.0, 200.0, 0.0)]),
    ];
    let lobes = [
        None,
        Some(Lobes {
            count: 2,
            preload: 0.5,
            offset: 0.5,
            first: PI / 2.0,
        }),
        Some(Lobes {
            count: 3,
            preload: 0.4,
            offset: 0.6,
            first: 0.0,
        }),
    ];
    let mut cases = Vec::new();
    for cav in [Cavitation::Reynolds, Cavitation::Jfo, Cavitation::FullFilm] {
        for (gn, gr) in &grooves {
            if cav == Cavitation::Jfo && gr.is_empty() {
                continue; // refused: the mass-conserving film needs a supply groove
            }
            for lb in &lobes {
                cases.push((
                    format!("{cav:?} {gn} {lb:?}"),
                    FiniteBearing {
                        cavitation: cav,
                        grooves: gr.clone(),
                        lobes: *lb,
                        ..base.clone()
                    },
                ));
            }
        }
    }
    for cav in [Cavitation::Reynolds, Cavitation::Jfo] {
        cases.push((
            format!("{cav:?} turbulent"),
            FiniteBearing {
                cavitation: cav,
                grooves: grooves[1].1.clone(),
                turbulence: Turbulence::NgPan,
                ..base.clone()
            },
        ));
    }
    let mut worst: f64 = 0.0;
    for (name, b) in &cases {
        for (load, rpm, dir) in [
            (20000.0, 3000.0, [0.0, -1.0]),
            (5000.0, 10000.0, [0.6, -0.8]),
        ] {
            let (p, diff) = b
                .operating_point_checked(
                    load,
                    rpm * PI / 30.0,
                    &LoadFrame {
                        load_direction: dir,
                    },
                )
                .unwrap_or_else(|e| panic!("{name}, {load} N, {rpm} rpm, {dir:?}: {e}"));
            assert!(p.eccentricity_ratio.unwrap().is_finite());
            assert!(
                diff < 2e-3,
                "{name}, {load} N: perturbation vs differences {diff}"
            );
            worst = worst.max(diff);
        }
    }
    println!(
        "{} bearings × 2 loads; perturbation vs differences up to {worst:.2e}",
        cases.len()
    );
}

/// Bad input: overlapping grooves, a load beyond the film's capacity, no viscosity.
#[test]
fn finite_bearing_bad_input() {
    let g = |a: f64, w: f64| Groove {
        angle: a.to_radians(),
        width: w.to_radians(),
        pressure_pa: 0.0,
    };
    let b = FiniteBearing {
        grooves: vec![g(90.0, 40.0), g(110.0, 40.0)],
        ..bearing(0.5, 72, 8, Cavitation::Reynolds)
    };
    let e = b
        .operating_point(100.0, 100.0, &LoadFrame::default())
        .unwrap_err();
    assert!(e.to_string().contains("overlap"), "{e}");
    let b = bearing(0.5, 72, 8, Cavitation::Reynolds);
    let e = b
        .operating_point(1e9, 10.0, &LoadFrame::default())
        .unwrap_err();
    assert!(matches!(e, BearingError::NoEquilibrium { .. }), "{e}");
    assert!(e.to_string().contains("eccentricity ratio reached"), "{e}");
    let b = FiniteBearing {
        viscosity_pa_s: 0.0,
        ..bearing(0.5, 72, 8, Cavitation::Reynolds)
    };
    assert!(
        b.operating_point(100.0, 100.0, &LoadFrame::default())
            .is_err()
    );
}

/// Oversized grids are refused before anything is allocated (QA: `grid = [100000, 10000]`
/// was OOM-killed, `[4000, 400]` ran for more than a minute), naming the field, the value
/// and the limits; the largest allowed grid (576 × 96, the QA's reference) is accepted;
/// more lobes than the grid can resolve (4 cells each) are refused.
#[test]
fn oversized_grids_are_refused() {
    use rotorlab_bearings::reynolds::{MAX_GRID_CELLS, MAX_GRID_THETA, MAX_GRID_Z};
    for (nt, nz) in [
        (100_000, 10_000),
        (4000, 400),
        (1441, 2),
        (12, 241),
        (1000, 61),
    ] {
        let e = bearing(0.5, nt, nz, Cavitation::Reynolds)
            .validate()
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("grid")
                && e.contains(&format!("[{nt}, {nz}] ({} cells)", nt * nz))
                && e.contains(&MAX_GRID_THETA.to_string())
                && e.contains(&MAX_GRID_Z.to_string())
                && e.contains(&MAX_GRID_CELLS.to_string()),
            "{e}"
        );
    }
    assert!(
        bearing(0.5, 576, 96, Cavitation::Reynolds)
            .validate()
            .is_ok()
    );
    let b = FiniteBearing {
        lobes: Some(Lobes {
            count: 19,
            preload: 0.5,
            offset: 0.5,
            first: 0.0,
        }),
        ..bearing(0.5, 72, 8, Cavitation::Reynolds)
    };
    let e = b.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("lobes.count") && e.contains("at most 18"),
        "{e}"
    );
}

/// Friction and flow: with a negligible load the torque is Petroff's 2πμΩR³L/c (1e-3); at a
/// loaded point it equals the Couette integral 2πμΩR³L/(c√(1−ε²)) plus the pressure term
/// e·W·sin φ/2 (= ½ e × F, by parts) to 1e-3; the side flow tends to the short bearing's
/// ε c Ω R L as L/D → 0 (2 % allowed at L/D = 1/16, where Swift–Stieber and Gümbel films
/// still differ slightly; observed 0.24 %).
#[test]
fn friction_and_side_flow() {
    let omega = 200.0;
    let b = bearing(0.5, 144, 16, Cavitation::Reynolds);
    let petroff = 2.0 * PI * MU * omega * R.powi(3) * b.length_m / C;
    let p = b
        .operating_point(1e-3, omega, &LoadFrame::default())
        .unwrap();
    assert!((p.friction_torque_n_m.unwrap() - petroff).abs() < 1e-3 * petroff);
    assert!((p.friction_power_w.unwrap() - petroff * omega).abs() < 1e-3 * petroff * omega);
    let w = 3000.0;
    let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let e = p.eccentricity_ratio.unwrap();
    let phi = p.attitude_angle_deg.unwrap().to_radians();
    let want = petroff / (1.0 - e * e).sqrt() + 0.5 * C * e * w * phi.sin();
    let t = p.friction_torque_n_m.unwrap();
    assert!((t - want).abs() < 1e-3 * want, "{t} vs {want}");
    let sb = bearing(0.0625, 240, 8, Cavitation::Reynolds);
    let s = ShortBearing {
        radius_m: R,
        length_m: sb.length_m,
        clearance_m: C,
        viscosity_pa_s: MU,
        density_kg_m3: 870.0,
    };
    let w = ShortBearing::load_function(0.5) * MU * omega * R * sb.length_m.powi(3) / (4.0 * C * C);
    let p = sb.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let q = s.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let (qf, qs) = (p.flow_m3_s.unwrap(), q.flow_m3_s.unwrap());
    println!("side flow {qf:.4e} vs short {qs:.4e} m^3/s");
    assert!((qf - qs).abs() < 0.02 * qs, "{qf} vs {qs}");
}

/// Lobed bores: zero preload is the circular bore exactly (1e-12); an elliptical (lemon) bore
/// with preload 0.5, lobes centred on the load line, has its minimum film below the set-bore
/// clearance (1 − m)c, and its preloaded lobes make it far stiffer in the load direction than
/// the circular bore of the same machined clearance (here 32×) at a smaller eccentricity.
#[test]
fn lobed_bores() {
    let omega = 300.0;
    let w = 2000.0;
    let plain = bearing(0.5, 96, 10, Cavitation::Reynolds);
    let zero = FiniteBearing {
        lobes: Some(Lobes {
            count: 2,
            preload: 0.0,
            offset: 0.5,
            first: -PI / 2.0,
        }),
        ..plain.clone()
    };
    let a = plain
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    let b = zero
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    assert!((a.eccentricity_ratio.unwrap() - b.eccentricity_ratio.unwrap()).abs() < 1e-12);
    assert!((a.k[1][1] - b.k[1][1]).abs() < 1e-9 * a.k[1][1]);
    let lemon = FiniteBearing {
        lobes: Some(Lobes {
            count: 2,
            preload: 0.5,
            offset: 0.5,
            first: -PI / 2.0,
        }),
        ..plain.clone()
    };
    let l = lemon
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    println!(
        "plain: eps {:.4} phi {:.2} kyy {:.4e}; lemon: eps {:.4} phi {:.2} kyy {:.4e} hmin {:.3e}",
        a.eccentricity_ratio.unwrap(),
        a.attitude_angle_deg.unwrap(),
        a.k[1][1],
        l.eccentricity_ratio.unwrap(),
        l.attitude_angle_deg.unwrap(),
        l.k[1][1],
        l.min_film_m.unwrap()
    );
    assert!(l.min_film_m.unwrap() < 0.5 * C && l.min_film_m.unwrap() > 0.4 * C);
    assert!(l.k[1][1] > 10.0 * a.k[1][1]);
    assert!(l.eccentricity_ratio.unwrap() < a.eccentricity_ratio.unwrap());
    // a preload ≥ 1 or a single lobe is refused
    let bad = FiniteBearing {
        lobes: Some(Lobes {
            count: 1,
            preload: 0.5,
            offset: 0.5,
            first: 0.0,
        }),
        ..plain
    };
    assert!(
        bad.operating_point(w, omega, &LoadFrame::default())
            .is_err()
    );
}

/// A partial-arc bearing (a 150° arc centred on the load, the rest one wide groove) carries
/// the load, at a larger eccentricity than the full bore; turned away from the load it cannot,
/// and says so (no equilibrium) instead of failing on an empty film.
#[test]
fn partial_arc_bearing() {
    let omega = 300.0;
    let w = 2000.0;
    let full = bearing(0.5, 144, 10, Cavitation::Reynolds);
    let arc = |centre_deg: f64| FiniteBearing {
        // the missing 210° arc, centred opposite the film
        grooves: vec![Groove {
            angle: (centre_deg + 180.0).to_radians(),
            width: 210f64.to_radians(),
            pressure_pa: 0.0,
        }],
        ..full.clone()
    };
    let a = full
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    let p = arc(0.0)
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    assert!(p.eccentricity_ratio.unwrap() > a.eccentricity_ratio.unwrap());
    let e = arc(180.0)
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap_err();
    assert!(matches!(e, BearingError::NoEquilibrium { .. }), "{e}");
}

/// The mid-plane pressure carries the peak film pressure (the film is symmetric about the
/// mid-plane and falls towards the ends), is zero in the cavitated part and ≥ 0 everywhere.
#[test]
fn mid_plane_pressure_profile() {
    let b = bearing(0.5, 96, 10, Cavitation::Reynolds);
    let (w, omega) = (2000.0, 300.0);
    let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let prof = b
        .mid_plane_pressure(w, omega, &LoadFrame::default())
        .unwrap();
    assert_eq!(prof.len(), 96);
    let pmax = prof.iter().fold(0.0f64, |m, v| m.max(v.1));
    assert!((pmax - p.max_pressure_pa.unwrap()).abs() < 1e-9 * pmax);
    assert!(prof.iter().all(|v| v.1 >= 0.0));
    assert!(
        prof.iter().filter(|v| v.1 == 0.0).count() > 20,
        "a cavitated arc"
    );
}

/// The Ng–Pan turbulence correction: at a vanishing Reynolds number it is the laminar
/// solution (1e-5); at Re = ρΩRc/μ = 2000 the perturbation coefficients still agree with
/// small-step differences of the full solution (1e-4, observed 1e-10: this checks the
/// derivative of the flow factors); the bearing carries the load at a smaller eccentricity
/// and with more friction (Couette factor) than the laminar film.
#[test]
fn turbulence_correction() {
    let omega = 300.0;
    let lam = bearing(0.5, 72, 10, Cavitation::Reynolds);
    let turb = |rho: f64| FiniteBearing {
        turbulence: Turbulence::NgPan,
        density_kg_m3: rho,
        ..lam.clone()
    };
    let w = 5000.0;
    let p0 = lam
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    let p1 = turb(1e-9)
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    assert!((p1.eccentricity_ratio.unwrap() - p0.eccentricity_ratio.unwrap()).abs() < 1e-5);
    assert!((p1.k[1][1] / p0.k[1][1] - 1.0).abs() < 1e-5);
    // ρ for Re = 2000
    let rho = 2000.0 * MU / (omega * R * C);
    let (p2, diff) = turb(rho)
        .operating_point_checked(w, omega, &LoadFrame::default())
        .unwrap();
    println!(
        "Re {:.0}: eps {:.4} (laminar {:.4}), kyy {:.3e} ({:.3e}), friction {:.1} W ({:.1}); methods {diff:.1e}",
        p2.reynolds_number.unwrap(),
        p2.eccentricity_ratio.unwrap(),
        p0.eccentricity_ratio.unwrap(),
        p2.k[1][1],
        p0.k[1][1],
        p2.friction_power_w.unwrap(),
        p0.friction_power_w.unwrap()
    );
    assert!(diff < 1e-4, "{diff}");
    assert!(p2.eccentricity_ratio.unwrap() < p0.eccentricity_ratio.unwrap());
    assert!(p2.friction_power_w.unwrap() > 1.2 * p0.friction_power_w.unwrap());
}

/// The turbulent short-bearing limit: at L/D = 1/16 and ε = 0.5 the finite solver's force
/// with the Ng–Pan factors equals the short-bearing solution of the same equation,
/// `P = ∂H/∂θ (ζ² − ζ_h²) / (2H³·12/k_z(Re H))` on the converging half, integrated by a
/// fine quadrature in θ — within 1 % (the laminar short-bearing limit is 0.3 % here) and
/// 0.5° in direction.
#[test]
fn turbulent_short_bearing_limit() {
    let re = 3000.0;
    let omega = 200.0;
    let lam = bearing(0.0625, 240, 8, Cavitation::Reynolds);
    let b = FiniteBearing {
        turbulence: Turbulence::NgPan,
        density_kg_m3: re * MU / (omega * R * C),
        ..lam.clone()
    };
    let mut layout = b.layout_at(0.0, omega);
    assert_eq!(layout.turbulent_reynolds.map(|r| r.round()), Some(re));
    let film = b.solve([0.5, 0.0], [0.0, 0.0], &layout, None).unwrap();
    let zh = b.length_m / (2.0 * R);
    let n = 200_000;
    let (mut fx, mut fy) = (0.0, 0.0);
    for i in 0..n {
        let th = (i as f64 + 0.5) * 2.0 * PI / n as f64;
        let h = 1.0 - 0.5 * th.cos();
        let dh = 0.5 * th.sin();
        if dh < 0.0 {
            let gz = 12.0 / (12.0 + 0.0043 * (re * h).powf(0.96));
            // F = (2ζh³/3) ∫ (∂H/∂θ)/(H³ g_z) (cos θ, sin θ) dθ
            let v = 2.0 * zh.powi(3) / 3.0 * dh / (h * h * h * gz) * 2.0 * PI / n as f64;
            fx += v * th.cos();
            fy += v * th.sin();
        }
    }
    let (f, g) = (film.force, [fx, fy]);
    let err = (f[0] - g[0]).hypot(f[1] - g[1]) / g[0].hypot(g[1]);
    let ang = (f[1].atan2(f[0]) - g[1].atan2(g[0])).to_degrees();
    println!("turbulent short limit: {f:?} vs {g:?}: {err:.2e}, {ang:.3} deg");
    assert!(err < 0.01 && ang.abs() < 0.5);
    // turbulence lowers the axial flow factor (12/k_z ≈ 0.57 at Re_h = 3000): more pressure
    layout.turbulent_reynolds = None;
    let laminar = b.solve([0.5, 0.0], [0.0, 0.0], &layout, None).unwrap();
    let ratio = f[0].hypot(f[1]) / laminar.force[0].hypot(laminar.force[1]);
    assert!((1.3..2.5).contains(&ratio), "{ratio}");
}

/// Supply pressure at the grooves: a centred journal (no wedge) with two 20° grooves at the
/// supply pressure and ambient ends is Laplace's problem on each 160° land, whose series
/// solution `P = Σ_odd b_n cos(k_n ζ) cosh(k_n(θ − θ_m))/cosh(k_n Δ/2)`,
/// `b_n = 4P_s(−1)^((n−1)/2)/(nπ)`, `k_n = nπ/(2ζ_h)`, the finite-volume mid-plane pressure
/// matches within 0.3 % of P_s (second-order grid, the corner singularities where the groove
/// meets the ambient ends limit it); a loaded bearing with supply pressure still balances
/// its load, and the supply raises the side flow.
#[test]
fn groove_supply_pressure() {
    let omega = 200.0;
    let ps = 2e5;
    let groove = |a: f64, p: f64| Groove {
        angle: a,
        width: 20f64.to_radians(),
        pressure_pa: p,
    };
    let b = FiniteBearing {
        grooves: vec![groove(PI / 2.0, ps), groove(-PI / 2.0, ps)],
        ..bearing(0.5, 144, 16, Cavitation::FullFilm)
    };
    // load along −y: grooves at 0° and 180° from +x
    let layout = b.layout_at(-PI / 2.0, omega);
    let film = b.solve([0.0, 0.0], [0.0, 0.0], &layout, None).unwrap();
    let pbar = ps * C * C / (6.0 * MU * omega * R * R);
    let zh = b.length_m / (2.0 * R);
    let (t1, delta) = (10f64.to_radians(), 160f64.to_radians());
    let series = |th: f64| {
        let mut p = 0.0;
        for n in (1..400).step_by(2) {
            let k = n as f64 * PI / (2.0 * zh);
            let bn = 4.0 * pbar / (n as f64 * PI) * if (n / 2) % 2 == 0 { 1.0 } else { -1.0 };
            // cosh ratio written with exponentials to stay finite
            let x = k * (th - t1 - 0.5 * delta);
            let r = ((x.abs() - 0.5 * k * delta).exp()) * (1.0 + (-2.0 * x.abs()).exp())
                / (1.0 + (-k * delta).exp());
            p += bn * r;
        }
        p
    };
    let mut worst: f64 = 0.0;
    for i in 5..=67 {
        let th = i as f64 * 2.5f64.to_radians();
        worst = worst.max((film.p[i] - series(th)).abs() / pbar);
    }
    println!("supply-pressure Laplace land: largest error {worst:.2e} of P_s");
    assert!(worst < 3e-3, "{worst}");
    // a loaded bearing with the supply pressure (Reynolds cavitation)
    let fed = FiniteBearing {
        cavitation: Cavitation::Reynolds,
        ..b.clone()
    };
    let dry = FiniteBearing {
        grooves: vec![groove(PI / 2.0, 0.0), groove(-PI / 2.0, 0.0)],
        ..fed.clone()
    };
    let w = 3000.0;
    let (p1, diff) = fed
        .operating_point_checked(w, omega, &LoadFrame::default())
        .unwrap();
    let p0 = dry
        .operating_point(w, omega, &LoadFrame::default())
        .unwrap();
    assert!(diff < 1e-4, "{diff}");
    assert!(p1.flow_m3_s.unwrap() > p0.flow_m3_s.unwrap());
    let pos = p1.journal_position_m.unwrap();
    let lay = fed.layout_at(-PI / 2.0, omega);
    let f = fed
        .solve([pos[0] / C, pos[1] / C], [0.0, 0.0], &lay, None)
        .unwrap()
        .force;
    let scale = 6.0 * MU * omega * R.powi(4) / (C * C);
    assert!((f[0] * scale).abs() < 1e-6 * w && (f[1] * scale - w).abs() < 1e-6 * w);
}

/// Mass-conserving (JFO) cavitation: in a two-axial-groove bearing the flow the grooves give
/// the film equals the flow out of the ends to round-off (1e-10) at light, moderate and heavy
/// load — the finite-volume balance of the solver itself — while the Swift–Stieber film
/// misses it by more than 10 % (it creates mass where the film ruptures and reforms); for
/// this flooded bearing both give the same equilibrium (ε 0.002, φ 0.5°) and coefficients
/// within 6 % (observed 0.05 %, 0.3°, 5.3 %). A bore without grooves is refused.
#[test]
fn jfo_conserves_mass() {
    let omega = 2.0 * PI * 50.0;
    let groove = |a: f64| Groove {
        angle: a,
        width: 20f64.to_radians(),
        pressure_pa: 0.0,
    };
    let with = |cav| FiniteBearing {
        grooves: vec![groove(PI / 2.0), groove(-PI / 2.0)],
        ..bearing(0.5, 144, 16, cav)
    };
    let (jfo, rey) = (with(Cavitation::Jfo), with(Cavitation::Reynolds));
    // a bore without a supply groove is refused
    let e = bearing(0.5, 72, 8, Cavitation::Jfo)
        .operating_point(1000.0, omega, &LoadFrame::default())
        .unwrap_err();
    assert!(e.to_string().contains("supply groove"), "{e}");
    for s in [1.656, 0.379, 0.05] {
        let w = MU * 50.0 * jfo.length_m * 2.0 * R / s * (R / C).powi(2);
        let mut imbalance = [0.0; 2];
        let mut points = Vec::new();
        for (m, b) in [&jfo, &rey].into_iter().enumerate() {
            let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
            let pos = p.journal_position_m.unwrap();
            let pos = [pos[0] / C, pos[1] / C];
            let layout = b.layout_at(-PI / 2.0, omega);
            let film = b.solve(pos, [0.0, 0.0], &layout, None).unwrap();
            let (supply, leak) = b.flow_balance(pos, &layout, &film).unwrap();
            imbalance[m] = (supply - leak).abs() / leak;
            points.push(p);
        }
        println!(
            "S {s}: imbalance JFO {:.1e}, Swift-Stieber {:.2}",
            imbalance[0], imbalance[1]
        );
        assert!(imbalance[0] < 1e-10, "{imbalance:?}");
        assert!(imbalance[1] > 0.1, "{imbalance:?}");
        let (a, b) = (&points[0], &points[1]);
        assert!((a.eccentricity_ratio.unwrap() - b.eccentricity_ratio.unwrap()).abs() < 2e-3);
        assert!((a.attitude_angle_deg.unwrap() - b.attitude_angle_deg.unwrap()).abs() < 0.5);
        let (ka, kb) = (a.k_dimensionless.unwrap(), b.k_dimensionless.unwrap());
        let (ca, cb) = (a.c_dimensionless.unwrap(), b.c_dimensionless.unwrap());
        for i in 0..2 {
            for j in 0..2 {
                assert!(near(ka[i][j], kb[i][j], 0.06, 0.06), "K {ka:?} vs {kb:?}");
                assert!(near(ca[i][j], cb[i][j], 0.06, 0.06), "C {ca:?} vs {cb:?}");
            }
        }
    }
}
