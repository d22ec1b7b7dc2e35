//! The long plain journal bearing (π film): Gümbel's closed-form forces, the coefficients
//! against central differences of the film force in the rotor frame, damping symmetry, the
//! equilibrium, bad input.

use rotorlab_bearings::long::LongBearing;
use rotorlab_bearings::{BearingError, LoadFrame};
use std::f64::consts::PI;

/// Gümbel's half-Sommerfeld forces `F_r = −2ε²/((2+ε²)(1−ε²))`,
/// `F_t = πε/((2+ε²)√(1−ε²))` (per unit ζ, scale 6μΩR⁴/c²) to 1e-10 (Simpson with 4000
/// intervals on a smooth integrand).
#[test]
fn guembel_closed_forms() {
    for e in [0.05, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95] {
        let f = LongBearing::wedge_force(e);
        let fr = -2.0 * e * e / ((2.0 + e * e) * (1.0 - e * e));
        let ft = PI * e / ((2.0 + e * e) * (1.0 - e * e).sqrt());
        assert!(
            (f[0] - fr).abs() < 1e-10 * fr.abs(),
            "e {e}: {} vs {fr}",
            f[0]
        );
        assert!(
            (f[1] - ft).abs() < 1e-10 * ft.abs(),
            "e {e}: {} vs {ft}",
            f[1]
        );
    }
}

/// The film force in the load frame for journal position (X, Y) and velocity (X′, Y′) (per τ),
/// built here from the π-film forces of the line of centres: an independent assembly of the
/// kinematics (polar coordinates, ψ′ on the wedge) that the coefficients must differentiate.
fn force(pos: [f64; 2], vel: [f64; 2]) -> [f64; 2] {
    let e = pos[0].hypot(pos[1]);
    let psi = pos[1].atan2(pos[0]);
    let (r, t) = ([psi.cos(), psi.sin()], [-psi.sin(), psi.cos()]);
    let ed = vel[0] * r[0] + vel[1] * r[1];
    let psid = (vel[0] * t[0] + vel[1] * t[1]) / e;
    let w = LongBearing::wedge_force(e);
    let s = LongBearing::squeeze_force(e);
    let fr = (1.0 - 2.0 * psid) * w[0] + ed * s[0];
    let ft = (1.0 - 2.0 * psid) * w[1] + ed * s[1];
    [fr * r[0] + ft * t[0], fr * r[1] + ft * t[1]]
}

/// The operating point's dimensionless coefficients (load frame) equal central differences
/// of `force` at the equilibrium (1e-6: step 1e-5 and the inner difference of the wedge
/// force); the fluid force balances the load (1e-9); C is symmetric (the squeeze operator is
/// self-adjoint on the fixed π region; 1e-9).
#[test]
fn coefficients_by_differences() {
    let (r, l, c, mu) = (0.05, 0.4, 1e-4, 0.02);
    let b = LongBearing {
        radius_m: r,
        length_m: l,
        clearance_m: c,
        viscosity_pa_s: mu,
        density_kg_m3: 870.0,
    };
    let omega = 300.0;
    let w = 40e3;
    let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let scale = 6.0 * mu * omega * r.powi(3) * l / (c * c);
    let wd = w / scale;
    let pos = p.journal_position_m.unwrap();
    let x = [pos[0] / c, pos[1] / c];
    let f0 = force(x, [0.0, 0.0]);
    assert!(
        f0[0].abs() < 1e-9 * wd && (f0[1] - wd).abs() < 1e-9 * wd,
        "{f0:?}"
    );
    let (k, cc) = (p.k_dimensionless.unwrap(), p.c_dimensionless.unwrap());
    let h = 1e-5;
    for j in 0..2 {
        let (mut a, mut bb) = (x, x);
        a[j] += h;
        bb[j] -= h;
        let (fa, fb) = (force(a, [0.0; 2]), force(bb, [0.0; 2]));
        let mut va = [0.0; 2];
        va[j] = h;
        let vb = [-va[0], -va[1]];
        let (ga, gb) = (force(x, va), force(x, vb));
        for i in 0..2 {
            let kd = -(fa[i] - fb[i]) / (2.0 * h) / wd;
            let cd = -(ga[i] - gb[i]) / (2.0 * h) / wd;
            assert!(
                (k[i][j] - kd).abs() < 1e-6 * k[1][1].abs(),
                "K[{i}][{j}] {} vs {kd}",
                k[i][j]
            );
            assert!(
                (cc[i][j] - cd).abs() < 1e-6 * cc[1][1].abs(),
                "C[{i}][{j}] {} vs {cd}",
                cc[i][j]
            );
        }
    }
    assert!((cc[0][1] - cc[1][0]).abs() < 1e-9 * cc[1][1].abs());
    println!(
        "long bearing: eps {:.4}, phi {:.2} deg, K {k:?}, C {cc:?}",
        p.eccentricity_ratio.unwrap(),
        p.attitude_angle_deg.unwrap()
    );
}

/// The static attitude angle is Gümbel's `tan φ = π√(1−ε²)/(2ε)`; a load beyond the film and
/// zero viscosity are refused.
#[test]
fn attitude_and_bad_input() {
    let b = LongBearing {
        radius_m: 0.05,
        length_m: 0.4,
        clearance_m: 1e-4,
        viscosity_pa_s: 0.02,
        density_kg_m3: 870.0,
    };
    let p = b
        .operating_point(40e3, 300.0, &LoadFrame::default())
        .unwrap();
    let e = p.eccentricity_ratio.unwrap();
    let want = (PI * (1.0 - e * e).sqrt() / (2.0 * e)).atan().to_degrees();
    assert!(
        (p.attitude_angle_deg.unwrap() - want).abs() < 1e-8,
        "{want}"
    );
    let e = b
        .operating_point(1e12, 300.0, &LoadFrame::default())
        .unwrap_err();
    assert!(matches!(e, BearingError::NoEquilibrium { .. }), "{e}");
    let z = LongBearing {
        viscosity_pa_s: 0.0,
        ..b
    };
    assert!(
        z.operating_point(1e3, 300.0, &LoadFrame::default())
            .is_err()
    );
}

/// The nearly centred journal by hand (H → 1): a radial squeeze ε′ gives
/// `P = 2cos α + 6 − 4α/π` on (π, 2π) (zero at both ends), so `C_rr = π − 8/π`; a tangential
/// velocity gives `P = 2 sin α`, `C_tt = π`; the wedge gives `K_rt = −K_tr = π/2` and
/// vanishing direct stiffness — the (r, t) coefficients at ε = 1e-4 within 1e-3.
#[test]
fn centred_journal_by_hand() {
    let (k, c) = LongBearing::coefficients_rt(1e-4);
    let near = |a: f64, b: f64| (a - b).abs() < 1e-3;
    assert!(near(c[0][0], PI - 8.0 / PI), "{c:?}");
    assert!(near(c[1][1], PI), "{c:?}");
    assert!(near(k[0][1], PI / 2.0) && near(k[1][0], -PI / 2.0), "{k:?}");
    assert!(near(k[0][0], 0.0) && near(k[1][1], 0.0), "{k:?}");
}

/// The long bearing stops at the same eccentricity as the short and finite-length ones
/// (QA: `--load 100MN` gave ε = 0.9994 and a 0.063 µm film): a load 1 % above Gümbel's
/// capacity at ε = 0.995, `W = (6μΩR³L/c²)·√(F_r² + F_t²)` from the closed forms, is refused
/// with "no equilibrium" and the eccentricity reached (0.995); 1 % below it is carried at an
/// eccentricity between 0.99 and 0.995.
#[test]
fn eccentricity_limit_as_short_bearing() {
    let (r, l, c, mu, om) = (0.05, 0.4, 1e-4, 0.02, 300.0);
    let b = LongBearing {
        radius_m: r,
        length_m: l,
        clearance_m: c,
        viscosity_pa_s: mu,
        density_kg_m3: 870.0,
    };
    let e = 0.995f64;
    let fr = -2.0 * e * e / ((2.0 + e * e) * (1.0 - e * e));
    let ft = PI * e / ((2.0 + e * e) * (1.0 - e * e).sqrt());
    let capacity = 6.0 * mu * om * r.powi(3) * l / (c * c) * fr.hypot(ft);
    let err = b
        .operating_point(1.01 * capacity, om, &LoadFrame::default())
        .unwrap_err();
    match &err {
        BearingError::NoEquilibrium { eccentricity, .. } => {
            assert_eq!(*eccentricity, rotorlab_bearings::short::MAX_ECCENTRICITY)
        }
        e => panic!("{e}"),
    }
    assert!(err.to_string().contains("0.995"), "{err}");
    let p = b
        .operating_point(0.99 * capacity, om, &LoadFrame::default())
        .unwrap();
    let eps = p.eccentricity_ratio.unwrap();
    assert!(eps > 0.99 && eps < 0.995, "{eps}");
}
