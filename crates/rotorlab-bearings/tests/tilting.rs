//! Tilting-pad journal bearings: the symmetry of load between pads, the pad-assembly (Lund)
//! reduction done by hand, finite differences of the pad-equilibrium force, the kinematic
//! identity of tilt and tangential motion, bad input.

use num_complex::Complex64;
use rotorlab_bearings::tilting::{Pad, Pivot, TiltingPadBearing};
use rotorlab_bearings::{BearingError, LoadFrame};
use std::f64::consts::PI;

const R: f64 = 0.05;
const C: f64 = 1e-4;
const MU: f64 = 0.02;
const OMEGA: f64 = 2.0 * PI * 50.0;

/// `n` equal pads, the first pivot at `first_deg` from the load, evenly spaced.
fn tpjb(n: usize, arc_deg: f64, first_deg: f64, preload: f64, offset: f64) -> TiltingPadBearing {
    TiltingPadBearing {
        radius_m: R,
        length_m: 0.05,
        clearance_m: C,
        viscosity_pa_s: MU,
        density_kg_m3: 870.0,
        pads: (0..n)
            .map(|k| Pad {
                pivot_angle: (first_deg + 360.0 * k as f64 / n as f64).to_radians(),
                arc: arc_deg.to_radians(),
                offset,
                preload,
            })
            .collect(),
        pad_inertia_kg_m2: 0.0,
        pivot: Pivot::Rigid,
        pad_mass_kg: 0.0,
        n_theta: 180,
        n_z: 10,
        turbulence: Default::default(),
    }
}

fn norm(m: &[[f64; 2]; 2]) -> f64 {
    m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()))
}

/// Load between pads, four equal centrally pivoted pads (the issue's acceptance): the journal
/// sinks along the load line and the cross-coupled stiffness and damping vanish (observed
/// ~1e-14 of the direct terms; asserted 1e-9, the Newton and Brent tolerances); the
/// fluid force balances the load to 1e-9; with the pads and the load turned by 30° together
/// the load-frame coefficients are the same (1e-9; 30° is 15 cells of the grid).
#[test]
fn load_between_pads_has_no_cross_coupling() {
    let b = tpjb(4, 80.0, 45.0, 0.3, 0.5);
    let w = 5000.0;
    let p = b.operating_point(w, OMEGA, &LoadFrame::default()).unwrap();
    println!(
        "LBP: eps {:.4}, K {:?}, C {:?}",
        p.eccentricity_ratio.unwrap(),
        p.k,
        p.c
    );
    assert!(p.attitude_angle_deg.unwrap() < 1e-6);
    let (k, c) = (norm(&p.k), norm(&p.c));
    assert!(p.k[0][1].abs() < 1e-9 * k && p.k[1][0].abs() < 1e-9 * k);
    assert!(p.c[0][1].abs() < 1e-9 * c && p.c[1][0].abs() < 1e-9 * c);
    // the two loaded pads carry W/√2 each along their pivot lines
    let pads = p.pads.as_ref().unwrap();
    let carried: f64 = pads
        .iter()
        .map(|s| s.load_n * (s.pivot_angle_deg.to_radians() + PI / 2.0).cos())
        .sum();
    assert!((carried - w).abs() < 1e-9 * w, "{carried}");
    let q = b
        .operating_point(
            w,
            OMEGA,
            &LoadFrame::from_angle(-PI / 2.0 + 30f64.to_radians()),
        )
        .unwrap();
    let (a, bq) = (p.k_dimensionless.unwrap(), q.k_dimensionless.unwrap());
    for i in 0..2 {
        for j in 0..2 {
            assert!(
                (a[i][j] - bq[i][j]).abs() < 1e-9 * a[1][1],
                "{a:?} vs {bq:?}"
            );
        }
    }
}

/// The pad-assembly reduction done by hand from the reported full coefficients (journal and
/// pad tilt DOFs): `Z = K + iωC − ω²M`, `Z_red = Z_jj − Σ_p Z_jp Z_pj / Z_pp` at ω = Ω, for a
/// five-pad bearing, load on a pad, offset pivots (0.6) and pad inertia — equal to the
/// reported 8 coefficients to 1e-12 (the same arithmetic); and the sum of one-pad bearings
/// evaluated at the same journal position equals the bearing's coefficients and force
/// (1e-7: each pad's tilt is found to 1e-13 by Brent's method on its own).
#[test]
fn pad_assembly_by_hand() {
    let mut b = tpjb(5, 60.0, 0.0, 0.25, 0.6);
    b.pad_inertia_kg_m2 = 2e-3;
    let w = 4000.0;
    let p = b.operating_point(w, OMEGA, &LoadFrame::default()).unwrap();
    let full = p.pad_coefficients.as_ref().unwrap();
    assert_eq!(full.dofs.len(), 7);
    let z = |i: usize, j: usize| {
        Complex64::new(
            full.k[i][j] - OMEGA * OMEGA * full.m[i][j],
            OMEGA * full.c[i][j],
        )
    };
    for i in 0..2 {
        for j in 0..2 {
            let mut red = z(i, j);
            for q in 2..7 {
                red -= z(i, q) * z(q, j) / z(q, q);
            }
            assert!((red.re - p.k[i][j]).abs() < 1e-12 * norm(&p.k));
            assert!((red.im / OMEGA - p.c[i][j]).abs() < 1e-12 * norm(&p.c));
        }
    }
    // offset pivots: cross-coupling is present (unlike the centred LBP case)
    assert!(p.k[0][1].abs() > 1e-3 * norm(&p.k));
    // one pad at a time at the same journal position
    let pos = p.journal_position_m.unwrap();
    let (mut ks, mut cs, mut fs) = ([[0.0; 2]; 2], [[0.0; 2]; 2], [0.0; 2]);
    for pad in &b.pads {
        let one = TiltingPadBearing {
            pads: vec![pad.clone()],
            ..b.clone()
        };
        let (q, f) = one.at_position(pos, OMEGA, &LoadFrame::default()).unwrap();
        for i in 0..2 {
            fs[i] += f[i];
            for j in 0..2 {
                ks[i][j] += q.k[i][j];
                cs[i][j] += q.c[i][j];
            }
        }
    }
    assert!(
        fs[0].abs() < 1e-7 * w && (fs[1] - w).abs() < 1e-7 * w,
        "{fs:?}"
    );
    for i in 0..2 {
        for j in 0..2 {
            assert!((ks[i][j] - p.k[i][j]).abs() < 1e-7 * norm(&p.k));
            assert!((cs[i][j] - p.c[i][j]).abs() < 1e-7 * norm(&p.c));
        }
    }
}

/// A centrally pivoted massless pad: a tangential journal displacement and a tilt enter the
/// film alike (H depends on u_t + RΔδ/c), so (i) the tilt column of the full stiffness equals
/// R × the journal's tangential column, (ii) the pad's reduced stiffness and damping are
/// rank one along its pivot line, and (iii) its force lies on the pivot line (1e-8). Three
/// independent consequences of the kinematics, computed through different film derivatives.
#[test]
fn tilt_and_tangential_motion_are_equivalent() {
    let b = tpjb(1, 70.0, 20.0, 0.3, 0.5);
    let pivot = 20f64.to_radians() - PI / 2.0;
    let (n, t) = ([pivot.cos(), pivot.sin()], [-pivot.sin(), pivot.cos()]);
    let pos = [
        0.3 * C * n[0] + 0.1 * C * t[0],
        0.3 * C * n[1] + 0.1 * C * t[1],
    ];
    let (q, f) = b.at_position(pos, OMEGA, &LoadFrame::default()).unwrap();
    let full = q.pad_coefficients.as_ref().unwrap();
    for i in 0..2 {
        let tangential = full.k[i][0] * t[0] + full.k[i][1] * t[1];
        assert!(
            (full.k[i][2] - R * tangential).abs() < 1e-8 * R * norm(&q.k),
            "{} vs {}",
            full.k[i][2],
            R * tangential
        );
    }
    for m in [&q.k, &q.c] {
        // t·M = 0 and M·t = 0
        for v in [
            m[0][0] * t[0] + m[0][1] * t[1],
            m[1][0] * t[0] + m[1][1] * t[1],
            t[0] * m[0][0] + t[1] * m[1][0],
            t[0] * m[0][1] + t[1] * m[1][1],
        ] {
            assert!(v.abs() < 1e-8 * norm(m), "{m:?}");
        }
    }
    assert!((f[0] * t[0] + f[1] * t[1]).abs() < 1e-8 * f[0].hypot(f[1]));
}

/// Finite differences of the journal force with the pads re-solved for their equilibrium at
/// each position equal the statically reduced stiffness `K_jj − K_jp K_pp⁻¹ K_pj` from the
/// full coefficients (the reduction at ω → 0) within 1e-4 (central differences with a step
/// of 1e-4 c; the tilts are solved to 1e-13).
#[test]
fn reduced_stiffness_by_differences() {
    let b = tpjb(5, 60.0, 36.0, 0.2, 0.55);
    let p = b
        .operating_point(3000.0, OMEGA, &LoadFrame::default())
        .unwrap();
    let pos = p.journal_position_m.unwrap();
    let full = p.pad_coefficients.as_ref().unwrap();
    let mut ks = [[0.0; 2]; 2];
    for (i, row) in ks.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = full.k[i][j];
            for q in 2..full.dofs.len() {
                if full.k[q][q].abs() > 0.0 {
                    *v -= full.k[i][q] * full.k[q][j] / full.k[q][q];
                }
            }
        }
    }
    let h = 1e-4 * C;
    for j in 0..2 {
        let (mut a, mut bb) = (pos, pos);
        a[j] += h;
        bb[j] -= h;
        let fa = b.at_position(a, OMEGA, &LoadFrame::default()).unwrap().1;
        let fb = b.at_position(bb, OMEGA, &LoadFrame::default()).unwrap().1;
        for i in 0..2 {
            // F here is the fluid force on the journal: K = −∂F/∂q
            let fd = -(fa[i] - fb[i]) / (2.0 * h);
            assert!(
                (fd - ks[i][j]).abs() < 1e-4 * norm(&ks),
                "K[{i}][{j}]: {fd} vs {}",
                ks[i][j]
            );
        }
    }
}

/// Against ROSS 3.1's `TiltingPad` (isoviscous, rigid pivots, 60 × 60 film mesh per pad;
/// `testdata/ross/tilting_pad_4pad.json`, tools/ross/tilting_pad_bearing.py): four 80° pads,
/// preload 0.3, centred pivots, D 0.1 m, L 0.05 m, c 100 µm, μ 0.02 Pa·s, 3000 rpm, 5 kN,
/// load between pads and on a pad. On a 360 × 20 grid: eccentricity within 0.005 and the
/// direct K and C within 1.5 % (two finite-volume/finite-difference meshes; observed 0.1 %
/// for ε and ≤ 0.6 % for the coefficients).
#[test]
fn ross_tilting_pad_peer() {
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../testdata/ross/tilting_pad_4pad.json"
        ))
        .unwrap(),
    )
    .unwrap();
    for (case, first) in [("load_between_pads", 45.0), ("load_on_pad", 0.0)] {
        let r = &v[case];
        let mut b = tpjb(4, 80.0, first, 0.3, 0.5);
        b.n_theta = 360;
        b.n_z = 20;
        let p = b
            .operating_point(5000.0, OMEGA, &LoadFrame::default())
            .unwrap();
        let e = r["eccentricity_ratio"].as_f64().unwrap();
        println!(
            "{case}: eps {:.4} vs ROSS {e:.4}",
            p.eccentricity_ratio.unwrap()
        );
        assert!((p.eccentricity_ratio.unwrap() - e).abs() < 0.005);
        for (ours, name) in [(&p.k, "K_N_per_m"), (&p.c, "C_N_s_per_m")] {
            for i in 0..2 {
                let want = r[name][i][i].as_f64().unwrap();
                println!("  {name}[{i}][{i}] {:.5e} vs {want:.5e}", ours[i][i]);
                assert!((ours[i][i] - want).abs() < 0.015 * want, "{case} {name}");
            }
        }
    }
}

/// Bad input: overlapping pads, a preload of 1, no clearance, a load the pads cannot carry.
#[test]
fn tilting_pad_bad_input() {
    let e = tpjb(4, 100.0, 45.0, 0.3, 0.5)
        .operating_point(1000.0, OMEGA, &LoadFrame::default())
        .unwrap_err();
    assert!(e.to_string().contains("pads overlap"), "{e}");
    let e = tpjb(4, 80.0, 45.0, 1.0, 0.5)
        .operating_point(1000.0, OMEGA, &LoadFrame::default())
        .unwrap_err();
    assert!(e.to_string().contains("preload"), "{e}");
    let mut b = tpjb(4, 80.0, 45.0, 0.3, 0.5);
    b.clearance_m = 0.0;
    assert!(
        b.operating_point(1000.0, OMEGA, &LoadFrame::default())
            .is_err()
    );
    let e = tpjb(4, 80.0, 45.0, 0.3, 0.5)
        .operating_point(1e8, OMEGA, &LoadFrame::default())
        .unwrap_err();
    assert!(matches!(e, BearingError::NoEquilibrium { .. }), "{e}");
    println!("{e}");
}

/// Someya's four-pad bearing, L/D = 0.5, no preload, load between pads (transcribed table;
/// the pad arc is not given: 80° pads assumed). From S = 1.59 to 0.0576 (ε 0.3 … 1.1): ε
/// within 0.025, the direct stiffness within 8 % and damping within 6 % (observed 0.022,
/// 7.9 %, 3.4 % on the default 180 × 10 grid; 0.012, 6.0 %, 5.3 % on 360 × 12, the stiffness
/// moving towards the table) — a calculated table whose grid and pivot kinematics are not
/// stated; cross-coupling zero (1e-9). Outside that range the table
/// departs more and is printed only: at light load (S = 2.67, 5.76) ε 0.16/0.20 and
/// 0.05/0.10 with K within 8 % (the nearly unloaded upper pads), at the heaviest row (ε = 1.2)
/// B 20 % above the table.
#[test]
fn someya_tilting_pad_table() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/reference/bearings/someya_tilting_pad_4pad_LBP_LD0.5.csv"
    ))
    .unwrap();
    let b = tpjb(4, 80.0, 45.0, 0.0, 0.5);
    let n = 50.0;
    let (mut we, mut wk, mut wb): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for v in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('S'))
        .map(|l| {
            l.split(',')
                .map(|x| x.trim().parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
    {
        let w = MU * n * b.length_m * 2.0 * R / v[0] * (R / C).powi(2);
        let p = b
            .operating_point(w, 2.0 * PI * n, &LoadFrame::default())
            .unwrap();
        let (k, c) = (p.k_dimensionless.unwrap(), p.c_dimensionless.unwrap());
        println!(
            "S {}: eps {:.3}/{} K {:.3}/{} B {:.3}/{}",
            v[0],
            p.eccentricity_ratio.unwrap(),
            v[1],
            k[1][1],
            v[6],
            c[1][1],
            v[10]
        );
        assert!(k[0][1].abs() < 1e-9 * k[1][1] && c[0][1].abs() < 1e-9 * c[1][1]);
        if !(0.29..1.11).contains(&v[1]) {
            continue;
        }
        we = we.max((p.eccentricity_ratio.unwrap() - v[1]).abs());
        for (got, want) in [(k[1][1], v[6]), (k[0][0], v[9])] {
            wk = wk.max((got - want).abs() / want);
        }
        for (got, want) in [(c[1][1], v[10]), (c[0][0], v[13])] {
            wb = wb.max((got - want).abs() / want);
        }
    }
    println!("Someya TPJB LBP, eps 0.3..1.1: eps {we:.3}, K {wk:.3}, B {wb:.3}");
    assert!(we < 0.025 && wk < 0.08 && wb < 0.06, "{we} {wk} {wb}");
}

/// Relative difference of two 2×2 matrices (by the larger's biggest entry).
fn rel(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let mut d: f64 = 0.0;
    for i in 0..2 {
        for j in 0..2 {
            d = d.max((a[i][j] - b[i][j]).abs());
        }
    }
    d / norm(a).max(norm(b))
}

/// A pivot stiffness of 1e15 N/m is rigid for this bearing: the pivots give ~W/k ≈ 4e-12 m
/// = 4e-8 c and add a spring ~1e-7 of the film's in series, so the 8 coefficients and ε equal
/// the rigid-pivot results within 1e-6 (observed ~1e-7), for load between pads (4 pads) and
/// for offset pivots with pad inertia and mass (5 pads, load on a pad).
#[test]
fn stiff_pivots_reproduce_rigid_pivots() {
    let mut offset = tpjb(5, 60.0, 0.0, 0.25, 0.6);
    offset.pad_inertia_kg_m2 = 2e-3;
    offset.pad_mass_kg = 1.0;
    for (b, w) in [(tpjb(4, 80.0, 45.0, 0.3, 0.5), 5000.0), (offset, 4000.0)] {
        let rigid = b.operating_point(w, OMEGA, &LoadFrame::default()).unwrap();
        let stiff = TiltingPadBearing {
            pivot: Pivot::Stiffness(1e15),
            ..b.clone()
        }
        .operating_point(w, OMEGA, &LoadFrame::default())
        .unwrap();
        let (dk, dc) = (rel(&rigid.k, &stiff.k), rel(&rigid.c, &stiff.c));
        let de = (rigid.eccentricity_ratio.unwrap() - stiff.eccentricity_ratio.unwrap()).abs();
        println!("k_piv 1e15 vs rigid: K {dk:.1e}, C {dc:.1e}, eps {de:.1e}");
        assert!(dk < 1e-6 && dc < 1e-6 && de < 1e-6);
        let full = stiff.pad_coefficients.as_ref().unwrap();
        let np = b.pads.len();
        assert_eq!(full.dofs.len(), 2 + 2 * np);
        assert_eq!(full.dofs[2 + np], "pivot 0");
        assert_eq!(full.m[2 + np][2 + np], b.pad_mass_kg);
    }
}

/// The film of a pad moved out by r along its pivot line is the rigid pad's film with the
/// journal moved by −r along that line (ξ cos φ = −(−ξ n)·(cos θ, sin θ)). So the "same film
/// state" is: the flexible one-pad bearing at journal position q, its pivot deflected by r,
/// and the rigid one at q − r n. There (i) the forces are equal and the pivot spring carries
/// the pad load, k r = |F| (1e-9: the tilt and the deflection are solved to ~1e-12); (ii) the
/// reduced synchronous impedance `Z = K + iΩC` of the flexible pad is the rigid pad's in
/// series with the pivot: condensing r from `[[Z_R, −Z_R n], [−nᵀZ_R, nᵀZ_R n + k − Ω²m]]`,
/// `Z_flex = Z_R − Z_R n nᵀ Z_R / (nᵀZ_R n + k − Ω²m)` — along the pivot line
/// `z_flex = (1/z_R + 1/(k − Ω²m))⁻¹`. Checked to 1e-6 (the same arithmetic up to the two
/// independently solved tilts; observed ~1e-10) for a centrally pivoted massless pad (where
/// Z_R = z_R n nᵀ is rank one) and for an offset pivot with pad inertia and mass (the full
/// 2×2 form).
#[test]
#[allow(clippy::needless_range_loop)]
fn pivot_in_series_with_the_film() {
    for (offset, inertia, mass) in [(0.5, 0.0, 0.0), (0.6, 2e-3, 1.5)] {
        let mut rigid = tpjb(1, 70.0, 20.0, 0.3, offset);
        rigid.pad_inertia_kg_m2 = inertia;
        let kp = 2e8;
        let flex = TiltingPadBearing {
            pivot: Pivot::Stiffness(kp),
            pad_mass_kg: mass,
            ..rigid.clone()
        };
        let pivot = 20f64.to_radians() - PI / 2.0;
        let (n, t) = ([pivot.cos(), pivot.sin()], [-pivot.sin(), pivot.cos()]);
        let q = [
            0.5 * C * n[0] + 0.1 * C * t[0],
            0.5 * C * n[1] + 0.1 * C * t[1],
        ];
        let (pf, ff) = flex.at_position(q, OMEGA, &LoadFrame::default()).unwrap();
        let state = &pf.pads.as_ref().unwrap()[0];
        let r = state.pivot_deflection_m;
        assert!(r > 0.02 * C, "{r}");
        let (pr, fr) = rigid
            .at_position(
                [q[0] - r * n[0], q[1] - r * n[1]],
                OMEGA,
                &LoadFrame::default(),
            )
            .unwrap();
        let fm = fr[0].hypot(fr[1]);
        println!(
            "offset {offset}: r = {:.4} c, k r = {:.3} N, |F| = {fm:.3} N, flex {:?}",
            r / C,
            kp * r,
            ff
        );
        assert!((ff[0] - fr[0]).abs() < 1e-9 * fm && (ff[1] - fr[1]).abs() < 1e-9 * fm);
        assert!((kp * r - fm).abs() < 1e-9 * fm);
        assert!((state.load_n - fm).abs() < 1e-9 * fm);
        let zm = |p: &rotorlab_bearings::OperatingPoint| {
            let mut z = [[Complex64::new(0.0, 0.0); 2]; 2];
            for i in 0..2 {
                for j in 0..2 {
                    z[i][j] = Complex64::new(p.k[i][j], OMEGA * p.c[i][j]);
                }
            }
            z
        };
        let (zr, zf) = (zm(&pr), zm(&pf));
        let spring = Complex64::new(kp - OMEGA * OMEGA * mass, 0.0);
        let zn = |z: &[[Complex64; 2]; 2]| {
            let mut v = Complex64::new(0.0, 0.0);
            for i in 0..2 {
                for j in 0..2 {
                    v += n[i] * z[i][j] * n[j];
                }
            }
            v
        };
        let (zrn, zfn) = (zn(&zr), zn(&zf));
        let series = 1.0 / (1.0 / zrn + 1.0 / spring);
        println!(
            "  z_rigid {zrn:.6e}, z_flex {zfn:.6e}, series {series:.6e}: {:.1e}",
            (zfn - series).norm() / series.norm()
        );
        assert!((zfn - series).norm() < 1e-6 * series.norm());
        // the full 2×2 form
        let zrn_vec = [
            zr[0][0] * n[0] + zr[0][1] * n[1],
            zr[1][0] * n[0] + zr[1][1] * n[1],
        ];
        let nzr = [
            n[0] * zr[0][0] + n[1] * zr[1][0],
            n[0] * zr[0][1] + n[1] * zr[1][1],
        ];
        let scale = zf.iter().flatten().fold(0.0f64, |m, v| m.max(v.norm()));
        for i in 0..2 {
            for j in 0..2 {
                let want = zr[i][j] - zrn_vec[i] * nzr[j] / (zrn + spring);
                assert!(
                    (zf[i][j] - want).norm() < 1e-6 * scale,
                    "Z[{i}][{j}] {} vs {want}",
                    zf[i][j]
                );
            }
        }
        if offset == 0.5 {
            // rank one along the pivot line, as with rigid pivots
            for v in [
                zf[0][0] * t[0] + zf[0][1] * t[1],
                zf[1][0] * t[0] + zf[1][1] * t[1],
            ] {
                assert!(v.norm() < 1e-8 * scale);
            }
        }
    }
}

/// Finite differences of the journal force with every pad re-solved for its tilt and its
/// pivot deflection (5 pads, offset pivots 0.55, k_piv 3e8 N/m) equal the statically
/// reduced stiffness `K_jj − K_jp K_pp⁻¹ K_pj` over all 10 pad DOFs (tilts and pivots, the
/// pivot springs in K_pp; a dense Gauss elimination here, not the code's per-pad blocks)
/// within 1e-4 (central differences, step 1e-4 c: truncation ~1e-8; the pad equilibria are
/// solved to ~1e-11 of the pad loads).
#[test]
#[allow(clippy::needless_range_loop)]
fn flexible_reduced_stiffness_by_differences() {
    let b = TiltingPadBearing {
        pivot: Pivot::Stiffness(3e8),
        ..tpjb(5, 60.0, 36.0, 0.2, 0.55)
    };
    let p = b
        .operating_point(3000.0, OMEGA, &LoadFrame::default())
        .unwrap();
    let pos = p.journal_position_m.unwrap();
    let full = p.pad_coefficients.as_ref().unwrap();
    let n = full.dofs.len();
    assert_eq!(n, 12);
    // solve K_pp X = K_pj by Gauss elimination with partial pivoting
    let m = n - 2;
    let mut a: Vec<Vec<f64>> = (0..m)
        .map(|i| {
            let mut row: Vec<f64> = (0..m).map(|j| full.k[2 + i][2 + j]).collect();
            row.push(full.k[2 + i][0]);
            row.push(full.k[2 + i][1]);
            row
        })
        .collect();
    // unloaded pads have no film: keep their (decoupled) rows regular
    for (i, row) in a.iter_mut().enumerate() {
        if row[i] == 0.0 {
            row[i] = 1.0;
        }
    }
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, piv);
        for i in 0..m {
            if i != col {
                let f = a[i][col] / a[col][col];
                for j in col..m + 2 {
                    let v = a[col][j];
                    a[i][j] -= f * v;
                }
            }
        }
    }
    let mut ks = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            ks[i][j] = full.k[i][j];
            for q in 0..m {
                ks[i][j] -= full.k[i][2 + q] * a[q][m + j] / a[q][q];
            }
        }
    }
    let h = 1e-4 * C;
    for j in 0..2 {
        let (mut xa, mut xb) = (pos, pos);
        xa[j] += h;
        xb[j] -= h;
        let fa = b.at_position(xa, OMEGA, &LoadFrame::default()).unwrap().1;
        let fb = b.at_position(xb, OMEGA, &LoadFrame::default()).unwrap().1;
        for i in 0..2 {
            let fd = -(fa[i] - fb[i]) / (2.0 * h);
            println!("K[{i}][{j}]: FD {fd:.6e} vs reduced {:.6e}", ks[i][j]);
            assert!(
                (fd - ks[i][j]).abs() < 1e-4 * norm(&ks),
                "K[{i}][{j}]: {fd} vs {}",
                ks[i][j]
            );
        }
    }
    // the pivot springs carry the pad loads
    for s in p.pads.as_ref().unwrap() {
        assert!((3e8 * s.pivot_deflection_m - s.load_n).abs() < 1e-9 * 3000.0);
    }
}

/// Softer pivots (rigid, 1e9, 3e8, 1e8 N/m) lower the direct stiffness and damping of the
/// 4-pad load-between-pads bearing strictly and raise the journal's eccentricity (its
/// position in the housing); the symmetric bearing stays free of cross-coupling (1e-9).
/// A series spring can only lower the stiffness; the damping falls too because the pad
/// moves with the journal, squeezing the film less.
#[test]
fn softer_pivots_lower_stiffness_and_damping() {
    let mut last: Option<rotorlab_bearings::OperatingPoint> = None;
    for pivot in [
        Pivot::Rigid,
        Pivot::Stiffness(1e9),
        Pivot::Stiffness(3e8),
        Pivot::Stiffness(1e8),
    ] {
        let b = TiltingPadBearing {
            pivot,
            ..tpjb(4, 80.0, 45.0, 0.3, 0.5)
        };
        let p = b
            .operating_point(5000.0, OMEGA, &LoadFrame::default())
            .unwrap();
        println!(
            "{pivot:?}: eps {:.4}, kxx {:.4e} kyy {:.4e} cxx {:.4e} cyy {:.4e}",
            p.eccentricity_ratio.unwrap(),
            p.k[0][0],
            p.k[1][1],
            p.c[0][0],
            p.c[1][1]
        );
        assert!(p.k[0][1].abs() < 1e-9 * norm(&p.k) && p.c[0][1].abs() < 1e-9 * norm(&p.c));
        if let Some(q) = &last {
            for i in 0..2 {
                assert!(p.k[i][i] < q.k[i][i] && p.c[i][i] < q.c[i][i], "{pivot:?}");
            }
            assert!(p.eccentricity_ratio.unwrap() > q.eccentricity_ratio.unwrap());
        }
        last = Some(p);
    }
}

/// Bad input: a negative or zero pivot stiffness and a negative pad mass are refused naming
/// the field, in the struct and in a definition file; `pad_mass` without flexible pivots is
/// refused; the example definition parses and runs.
#[test]
fn flexible_pivot_bad_input() {
    for k in [-5e8, 0.0, f64::NAN] {
        let e = TiltingPadBearing {
            pivot: Pivot::Stiffness(k),
            ..tpjb(4, 80.0, 45.0, 0.3, 0.5)
        }
        .operating_point(1000.0, OMEGA, &LoadFrame::default())
        .unwrap_err();
        assert!(e.to_string().contains("pivot_stiffness"), "{e}");
    }
    let e = TiltingPadBearing {
        pivot: Pivot::Stiffness(1e8),
        pad_mass_kg: -1.0,
        ..tpjb(4, 80.0, 45.0, 0.3, 0.5)
    }
    .operating_point(1000.0, OMEGA, &LoadFrame::default())
    .unwrap_err();
    assert!(e.to_string().contains("pad_mass"), "{e}");
    let base = r#"type = "tilting-pad"
diameter = "100 mm"
length = "50 mm"
clearance = "100 um"
viscosity = "0.02 Pa*s"
pads = 4
arc = "80 deg"
preload = 0.3
"#;
    use rotorlab_bearings::file::parse;
    for (extra, field) in [
        ("pivot_stiffness = \"-5e8 N/m\"\n", "pivot_stiffness"),
        (
            "pivot_stiffness = \"5e8 N/m\"\npad_mass = \"-1.2 kg\"\n",
            "pad_mass",
        ),
        ("pad_mass = \"1.2 kg\"\n", "pad_mass"),
        ("pivot_stiffness = \"5e8 kg\"\n", "pivot_stiffness"),
    ] {
        let e = parse(&format!("{base}{extra}"), "t.toml").unwrap_err();
        println!("{e}");
        assert!(e.to_string().contains(field), "{e}");
    }
    let e = parse(
        "type = \"plain\"\ndiameter = \"100 mm\"\nlength = \"50 mm\"\nclearance = \"100 um\"\nviscosity = \"0.02 Pa*s\"\npivot_stiffness = \"5e8 N/m\"\n",
        "p.toml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("pivot_stiffness"), "{e}");
    let def = rotorlab_bearings::file::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/bearings/tilting_pad_flexible_pivots.toml"
    )))
    .unwrap();
    let rotorlab_bearings::file::BearingDef::TiltingPad { bearing, .. } = &def else {
        panic!("{def:?}")
    };
    assert_eq!(bearing.pivot, Pivot::Stiffness(5e8));
    assert_eq!(bearing.pad_mass_kg, 1.2);
    let pts = def
        .operating_points(&[OMEGA], Some(5000.0), &LoadFrame::default())
        .unwrap();
    assert!(pts[0].pads.as_ref().unwrap()[0].pivot_deflection_m > 0.0);
}

/// Against ROSS 3.1's `TiltingPad` with pivot flexibility (isoviscous, 60 × 60 mesh per pad,
/// `deform_type = "pad_pivot_mechanical"` with rigid pads, `pivot_type =
/// "user_specified_stiffness"`; `testdata/ross/tilting_pad_pivot.json`,
/// tools/ross/tilting_pad_pivot.py): the bearing of `ross_tilting_pad_peer`, load between
/// pads on 3e8 N/m pivots and load on a pad on 1e9 N/m pivots, with ROSS's pad mass and
/// inertia. On a 360 × 20 grid: the pivot deflections within 1 % (ROSS stops its pivot
/// iteration when the deflections change by less than 1 % of c_b between relaxed passes),
/// eccentricity within 0.005 and the direct K and C within 1.5 % (the tolerances of the
/// rigid-pivot comparison: two meshes, observed ≤ 0.6 % there).
#[test]
fn ross_tilting_pad_pivot_peer() {
    let v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../testdata/ross/tilting_pad_pivot.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let inputs = &v["inputs"];
    for (case, first) in [("load_between_pads", 45.0), ("load_on_pad", 0.0)] {
        let r = &v[case];
        let mut b = tpjb(4, 80.0, first, 0.3, 0.5);
        b.n_theta = 360;
        b.n_z = 20;
        b.pivot = Pivot::Stiffness(r["pivot_stiffness_N_per_m"].as_f64().unwrap());
        b.pad_mass_kg = inputs["pad_mass_kg"].as_f64().unwrap();
        b.pad_inertia_kg_m2 = inputs["pad_inertia_kg_m2"].as_f64().unwrap();
        let p = b
            .operating_point(5000.0, OMEGA, &LoadFrame::default())
            .unwrap();
        let e = r["eccentricity_ratio"].as_f64().unwrap();
        println!(
            "{case}: eps {:.4} vs ROSS {e:.4}",
            p.eccentricity_ratio.unwrap()
        );
        assert!((p.eccentricity_ratio.unwrap() - e).abs() < 0.005);
        // match ROSS's pads to ours by the pivot angle (deg from +x)
        let pads = p.pads.as_ref().unwrap();
        let dmax = pads.iter().fold(0.0f64, |m, s| m.max(s.pivot_deflection_m));
        let angles = r["pivot_angles_deg"].as_array().unwrap();
        for (k, want) in r["pivot_deflection_m"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let (a, want) = (angles[k].as_f64().unwrap(), want.as_f64().unwrap());
            let ours = pads
                .iter()
                .find(|s| ((s.pivot_angle_deg - a + 180.0).rem_euclid(360.0) - 180.0).abs() < 1e-6)
                .unwrap()
                .pivot_deflection_m;
            println!("  pivot at {a} deg: {ours:.5e} vs {want:.5e} m");
            assert!((ours - want).abs() < 0.01 * dmax, "{case} pivot at {a} deg");
        }
        for (ours, name) in [(&p.k, "K_N_per_m"), (&p.c, "C_N_s_per_m")] {
            for i in 0..2 {
                let want = r[name][i][i].as_f64().unwrap();
                println!("  {name}[{i}][{i}] {:.5e} vs {want:.5e}", ours[i][i]);
                assert!((ours[i][i] - want).abs() < 0.015 * want, "{case} {name}");
            }
        }
    }
}

/// The contact pivots' laws: the ball-in-socket approach equals the rolling module's exact
/// Hertz point contact (elliptic integrals at k = 1) for the relative radius
/// R_p R_s/(R_s − R_p) to 1e-9 and ROSS 3.1's `ball_in_socket` formula
/// `1.04 (F² c_e²/c_d2)^{1/3}` (c_e = 2(1−ν²)/E, c_d2 = D_p D_s/(D_s − D_p)) to 1e-4 (its
/// rounded 1.04); the rocker is Palmgren's line contact, ROSS's `rocker_back` within 0.2 %
/// (ROSS converts an imperial fit: 1.530451e-10 vs 1.5287e-10); force(deflection(F)) = F
/// (1e-12) and the tangent stiffness equals the derivative (1e-6).
#[test]
fn contact_pivot_laws() {
    let (rp, rs, e, nu) = (0.02, 0.0205, 2.08e11, 0.3);
    let ball = Pivot::BallInSocket {
        pivot_radius_m: rp,
        socket_radius_m: rs,
        youngs_modulus_pa: e,
        poisson: nu,
    };
    let rocker = Pivot::RockerBack { length_m: 0.04 };
    for f in [100.0, 2000.0, 3e4] {
        let d = ball.deflection(f);
        let reff = rp * rs / (rs - rp);
        let estar = e / (2.0 * (1.0 - nu * nu));
        let hz = rotorlab_bearings::rolling::hertz_point_contact(reff, reff, estar, f);
        assert!(
            (d / hz.deflection_m - 1.0).abs() < 1e-9,
            "{d} vs {}",
            hz.deflection_m
        );
        let ce = 2.0 * (1.0 - nu * nu) / e;
        let cd2 = (2.0 * rp) * (2.0 * rs) / (2.0 * rs - 2.0 * rp);
        let ross = 1.04 * (f * f * ce * ce / cd2).cbrt();
        assert!((d / ross - 1.0).abs() < 1e-4, "{d} vs ROSS {ross}");
        let dr = rocker.deflection(f);
        let ross_r = 1.530451e-10 * f.powf(0.9) / 0.04f64.powf(0.8);
        assert!((dr / ross_r - 1.0).abs() < 2e-3, "{dr} vs ROSS {ross_r}");
        for p in [ball, rocker] {
            let d = p.deflection(f);
            assert!((p.force(d) / f - 1.0).abs() < 1e-12);
            let h = 1e-6 * d;
            let num = (p.force(d + h) - p.force(d - h)) / (2.0 * h);
            assert!((p.tangent(f) / num - 1.0).abs() < 1e-6);
        }
    }
}

/// A one-pad bearing on a ball-in-socket pivot in the same film state as the rigid pad (the
/// journal shifted back by the deflection along the pivot line): forces equal and the
/// contact carries the pad load (1e-9), the deflection is Hertz's at that load, and the
/// reduced impedance along the pivot line is the rigid pad's in series with the contact's
/// tangent stiffness at the pad load (1e-6) — the load-dependent pivot enters the dynamics
/// through its tangent.
#[test]
fn hertz_pivot_in_series() {
    let rigid = tpjb(1, 70.0, 20.0, 0.3, 0.5);
    let ball = Pivot::BallInSocket {
        pivot_radius_m: 0.01,
        socket_radius_m: 0.0101,
        youngs_modulus_pa: 2.08e11,
        poisson: 0.3,
    };
    let flex = TiltingPadBearing {
        pivot: ball,
        ..rigid.clone()
    };
    let pivot = 20f64.to_radians() - PI / 2.0;
    let n = [pivot.cos(), pivot.sin()];
    let q = [0.5 * C * n[0], 0.5 * C * n[1]];
    let (pf, ff) = flex.at_position(q, OMEGA, &LoadFrame::default()).unwrap();
    let r = pf.pads.as_ref().unwrap()[0].pivot_deflection_m;
    let (pr, fr) = rigid
        .at_position(
            [q[0] - r * n[0], q[1] - r * n[1]],
            OMEGA,
            &LoadFrame::default(),
        )
        .unwrap();
    let fm = fr[0].hypot(fr[1]);
    println!(
        "Hertz pivot: r = {:.3} um under {fm:.1} N, k_t {:.3e} N/m",
        r * 1e6,
        ball.tangent(fm)
    );
    assert!((ff[0] - fr[0]).abs() < 1e-9 * fm && (ff[1] - fr[1]).abs() < 1e-9 * fm);
    assert!((ball.force(r) / fm - 1.0).abs() < 1e-9);
    let zn = |p: &rotorlab_bearings::OperatingPoint| {
        let mut v = Complex64::new(0.0, 0.0);
        for i in 0..2 {
            for j in 0..2 {
                v += n[i] * Complex64::new(p.k[i][j], OMEGA * p.c[i][j]) * n[j];
            }
        }
        v
    };
    let series = 1.0 / (1.0 / zn(&pr) + 1.0 / ball.tangent(fm));
    assert!(
        (zn(&pf) - series).norm() < 1e-6 * series.norm(),
        "{} vs {series}",
        zn(&pf)
    );
}

/// Load on a pad with zero preload, three 100° pads: the two upper pads carry no load, and the
/// loaded pad (its pivot on the load line) resists only along its pivot line, so the reduced
/// stiffness is rank one, K = k n nᵀ with n the load direction — the journal's sideways
/// position is not fixed by the film. The equilibrium must still be found (least-norm Newton
/// steps; it used to stop with "the journal reaches a pad"): the unloaded pads' loads and
/// every stiffness term but k_yy within 1e-9 of W and of k_yy.
#[test]
fn load_on_pad_without_preload_has_one_stiff_direction() {
    let b = tpjb(3, 100.0, 0.0, 0.0, 0.5);
    for load in [500.0, 20000.0] {
        let p = b
            .operating_point(load, OMEGA, &LoadFrame::default())
            .unwrap_or_else(|e| panic!("{load} N: {e}"));
        let pads = p.pads.as_ref().unwrap();
        let loads: Vec<f64> = pads.iter().map(|s| s.load_n).collect();
        println!(
            "{load} N: eps {:.4} pad loads {loads:?} K {:?}",
            p.eccentricity_ratio.unwrap(),
            p.k
        );
        assert!((loads[0] / load - 1.0).abs() < 1e-6, "{loads:?}");
        assert!(
            loads[1].abs() < 1e-9 * load && loads[2].abs() < 1e-9 * load,
            "{loads:?}"
        );
        let kyy = p.k[1][1];
        assert!(kyy > 0.0);
        for v in [p.k[0][0], p.k[0][1], p.k[1][0]] {
            assert!(v.abs() < 1e-9 * kyy, "{:?}", p.k);
        }
    }
}

/// QA: the 4-pad example with `offset = 0.0` ran for more than a minute. A pivot on the
/// leading edge of a pad shorter than 180° cannot hold any film pressure (sin φ > 0 over the
/// whole pad, so every pressure has a moment about the pivot): refused by the validation
/// with the field and the reason; the same at the trailing edge (offset 1). Pivots just off
/// the edge (0.01, 0.02) are not refused, but the pads carry almost nothing, and the
/// equilibrium gives up with "no equilibrium" (the stall test or the film-solve budget
/// `MAX_FILM_SOLVES` bounds the work) instead of running on.
#[test]
fn pivot_on_the_edge_fails_quickly() {
    for offset in [0.0, 1.0] {
        let b = tpjb(4, 80.0, 45.0, 0.3, offset);
        let e = b
            .operating_point(5000.0, OMEGA, &LoadFrame::default())
            .unwrap_err();
        let s = e.to_string();
        assert!(
            s.starts_with("pads[0].offset") && s.contains("carries no load"),
            "{s}"
        );
    }
    for offset in [0.01, 0.02] {
        let b = tpjb(4, 80.0, 45.0, 0.3, offset);
        let t = std::time::Instant::now();
        let e = b
            .operating_point(5000.0, 2.0 * PI * 50.0, &LoadFrame::default())
            .unwrap_err();
        println!("offset {offset}: {e} ({:.2} s)", t.elapsed().as_secs_f64());
        assert!(matches!(e, BearingError::NoEquilibrium { .. }), "{e}");
        assert!(e.to_string().contains("the pads carry"), "{e}");
    }
}

/// Oversized inputs are refused before anything is allocated (QA: `grid = [100000, 10000]`
/// was OOM-killed): the grid (at most `MAX_PAD_GRID_CELLS` cells) and the number of pads
/// (at most `MAX_PADS`), naming the field, the value and the limit.
#[test]
fn oversized_pad_inputs_are_refused() {
    use rotorlab_bearings::tilting::{MAX_PAD_GRID_CELLS, MAX_PADS};
    let mut b = tpjb(4, 80.0, 45.0, 0.3, 0.5);
    b.n_theta = 100_000;
    b.n_z = 10_000;
    let e = b.validate().unwrap_err().to_string();
    assert!(
        e.starts_with("grid") && e.contains("[100000, 10000]") && e.contains("1440"),
        "{e}"
    );
    b.n_theta = 720;
    b.n_z = 40;
    let e = b.validate().unwrap_err().to_string();
    assert!(
        e.contains("28800 cells") && e.contains(&MAX_PAD_GRID_CELLS.to_string()),
        "{e}"
    );
    let many = tpjb(MAX_PADS + 1, 5.0, 0.0, 0.3, 0.5);
    let e = many.validate().unwrap_err().to_string();
    assert!(e.starts_with("pads") && e.contains("at most 32"), "{e}");
    // in a file: `pads = 10^12` is refused before the pads are made
    let text = "type = \"tilting-pad\"\ndiameter = \"100 mm\"\nlength = \"50 mm\"\nclearance = \"100 um\"\nviscosity = \"0.02 Pa*s\"\npads = 1000000000000\narc = \"80 deg\"\n";
    let e = rotorlab_bearings::file::parse(text, "t.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("t.toml: pads") && e.contains("1000000000000 pads"),
        "{e}"
    );
}
