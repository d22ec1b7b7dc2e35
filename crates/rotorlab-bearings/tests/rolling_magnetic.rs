//! Rolling-element and active magnetic bearings against outside numbers: closed forms (Hertz,
//! Legendre's K and E at m = 1/2, Stribeck's load-distribution factors, the PD and first-order
//! lag frequency responses), independent numerical methods (the Hertz potential integrals by
//! quadrature, AGM elliptic integrals, finite differences of the element forces and of the
//! nonlinear magnet force, polynomial roots vs Routh–Hurwitz) and ROSS 3.1 peer results
//! (testdata/ross/rolling_gargiulo.json, testdata/ross/magnetic_bearing.json).

use rotorlab_bearings::magnetic::{self, Controller, MagneticBearing};
use rotorlab_bearings::rolling::{
    self, ElementKind, RollingBearing, RollingModel, carlson_rd, ellip_e, ellip_k,
    exact_ellipticity, hamrock_brewe, hertz_point_contact,
};
use rotorlab_bearings::{BearingError, LoadFrame, coefficient_table};
use serde_json::Value;
use std::f64::consts::PI;

fn ross(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../testdata/ross")
        .join(name);
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

fn example(name: &str) -> toml::Table {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/bearings")
        .join(name);
    std::fs::read_to_string(&p).unwrap().parse().unwrap()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Γ(1/4) (OEIS A068466).
const GAMMA_QUARTER: f64 = 3.625_609_908_221_908;

/// The SKF 6205 dimensions as commonly quoted (CWRU bearing data centre: 9 balls of
/// 0.3126 in, pitch diameter 1.537 in); curvatures 0.52 representative.
fn ball_6205() -> RollingBearing {
    RollingBearing::ball(9, 0.3126 * 0.0254, 1.537 * 0.0254, [0.52, 0.52])
}

// ---------------------------------------------------------------------------------------------
// Hertz contact
// ---------------------------------------------------------------------------------------------

/// Legendre: K(1/2) = Γ(1/4)²/(4√π), E(1/2) = Γ(1/4)²/(8√π) + π^{3/2}/Γ(1/4)²; and the AGM
/// (an independent algorithm) over m ∈ [0, 0.999]. Tolerance 1e-14 / 1e-13: both are exact
/// methods, the tolerance is round-off.
#[test]
fn elliptic_integrals_closed_forms_and_agm() {
    let g2 = GAMMA_QUARTER * GAMMA_QUARTER;
    let k_half = g2 / (4.0 * PI.sqrt());
    let e_half = g2 / (8.0 * PI.sqrt()) + PI.powf(1.5) / g2;
    assert!(rel(ellip_k(0.5), k_half) < 1e-14, "{}", ellip_k(0.5));
    assert!(rel(ellip_e(0.5), e_half) < 1e-14, "{}", ellip_e(0.5));
    assert!(rel(ellip_k(0.0), PI / 2.0) < 1e-15);
    assert!(rel(ellip_e(0.0), PI / 2.0) < 1e-15);
    // AGM: K = π/(2 agm(1, √(1−m))), E = K (1 − Σ 2^{n−1} c_n²), c_0² = m
    for i in 0..=999 {
        let m = i as f64 / 1000.0;
        let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
        let mut sum = 0.5 * m;
        let mut pow = 0.5;
        for _ in 0..40 {
            let c = 0.5 * (a - b);
            let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
            a = an;
            b = bn;
            pow *= 2.0;
            sum += pow * c * c;
        }
        let k = PI / (2.0 * a);
        let e = k * (1.0 - sum);
        assert!(rel(ellip_k(m), k) < 1e-13, "K({m}) {} vs {k}", ellip_k(m));
        assert!(rel(ellip_e(m), e) < 1e-13, "E({m}) {} vs {e}", ellip_e(m));
    }
}

/// Circular limit: sphere on flat and sphere on sphere, δ = (9F²/(16E*²R))^{1/3},
/// a = (3FR/(4E*))^{1/3}, p₀ = 3F/(2πa²) (Hertz; Johnson, Contact Mechanics, §4.2) to 1e-12
/// (exact elliptic integrals: round-off only). Near-circular contacts approach it continuously.
#[test]
fn hertz_circular_contact_closed_form() {
    let es = rolling::effective_modulus(208e9, 0.3, 208e9, 0.3);
    assert!(rel(es, 208e9 / (2.0 * 0.91)) < 1e-15);
    for (r1, r2, f) in [
        (0.01, f64::INFINITY, 100.0),
        (0.004, 0.006, 2500.0),
        (0.5, 0.5, 1.0),
    ] {
        let r = if r2.is_infinite() {
            r1
        } else {
            r1 * r2 / (r1 + r2)
        };
        let c = hertz_point_contact(r, r, es, f);
        let delta = (9.0 * f * f / (16.0 * es * es * r)).cbrt();
        let a = (3.0 * f * r / (4.0 * es)).cbrt();
        assert!(
            rel(c.deflection_m, delta) < 1e-12,
            "{} {delta}",
            c.deflection_m
        );
        assert!(rel(c.semi_major_m, a) < 1e-12);
        assert!(rel(c.semi_minor_m, a) < 1e-12);
        assert!(rel(c.max_pressure_pa, 3.0 * f / (2.0 * PI * a * a)) < 1e-12);
        // R_y/R_x = 1 + 1e-6: the ellipticity k − 1 ≈ O(1e-6) and δ changes by O(1e-12)
        let c2 = hertz_point_contact(r, r * (1.0 + 1e-6), es, f);
        assert!(c2.ellipticity > 1.0 && c2.ellipticity < 1.0 + 1e-6);
        assert!(
            rel(
                c2.deflection_m,
                hertz_point_contact(r, r, es, f).deflection_m
            ) < 1e-6
        );
    }
}

/// The exact ellipticity against Hertz's potential integrals evaluated by quadrature, an
/// independent route: for semi-axes a = k, b = 1 the gap coefficients are in the ratio
/// `B/A = ∫ dw/(√(k²+w) (1+w)^{3/2} √w) / ∫ dw/((k²+w)^{3/2} √(1+w) √w)`. Tolerance 1e-9
/// (quadrature accuracy).
#[test]
fn hertz_ellipticity_against_potential_integrals() {
    // w = tan²θ: dw/√w = 2 tanθ sec²θ dθ / tanθ = 2 sec²θ dθ, θ ∈ (0, π/2), smooth integrand
    let integral = |k: f64, pa: f64, pb: f64| {
        let n = 20000;
        let h = (PI / 2.0) / n as f64;
        let f = |th: f64| {
            let w = th.tan().powi(2);
            let sec2 = 1.0 / th.cos().powi(2);
            2.0 * sec2 / ((k * k + w).powf(pa) * (1.0 + w).powf(pb))
        };
        // Simpson without the endpoint θ = π/2, where the integrand → 0 for these powers
        let mut s = f(0.0);
        for i in 1..n {
            s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    };
    for ratio in [1.5, 4.0, 10.0, 32.7, 100.0] {
        let (k, kk, ee) = exact_ellipticity(ratio);
        let q = integral(k, 0.5, 1.5) / integral(k, 1.5, 0.5);
        assert!(
            rel(q, ratio) < 1e-9,
            "ratio {ratio}: k = {k}, quadrature {q}"
        );
        // Carlson form of the same ratio: R_D(0, k², 1)/R_D(0, 1, k²)
        let rd = carlson_rd(0.0, k * k, 1.0) / carlson_rd(0.0, 1.0, k * k);
        assert!(rel(rd, ratio) < 1e-12, "{rd}");
        let m = 1.0 - 1.0 / (k * k);
        assert!(rel(kk, ellip_k(m)) < 1e-15 && rel(ee, ellip_e(m)) < 1e-15);
    }
}

/// Hamrock–Brewe (1983) approximations against the exact values for 1 ≤ R_y/R_x ≤ 100
/// (measured here: k within 6.3 %, E within 1.7 %, K within 2.7 %, the largest errors at the
/// ends of the range; at the 6205's inner contact, R_y/R_x ≈ 33: k 1.6 %, E 0.07 %, K 0.04 %).
/// The bearing uses the exact values; this documents what the approximations would change.
#[test]
fn hamrock_brewe_approximation_accuracy() {
    let mut worst = [0.0f64; 3];
    let mut r = 1.0f64;
    while r <= 100.0 + 1e-9 {
        let (k, kk, e) = exact_ellipticity(r);
        let (ka, ea, fa) = hamrock_brewe(r);
        worst[0] = worst[0].max(rel(ka, k));
        worst[1] = worst[1].max(rel(ea, e));
        worst[2] = worst[2].max(rel(fa, kk));
        r *= 1.05;
    }
    eprintln!(
        "Hamrock-Brewe worst relative error, 1 <= Ry/Rx <= 100: k {:.4}, E {:.4}, K {:.4}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 0.065 && worst[1] < 0.018 && worst[2] < 0.028,
        "{worst:?}"
    );
    // at the circle the fits are off by their constants: 1.0339, 1.5971 vs π/2, 1.5277 vs π/2
    let (ka, ea, fa) = hamrock_brewe(1.0);
    assert!((ka - 1.0339).abs() < 1e-15 && rel(ea, PI / 2.0) < 0.0168 && rel(fa, PI / 2.0) < 0.028);
    let [[rx, ry], _] = ball_6205().contact_radii();
    let (k, kk, e) = exact_ellipticity(ry / rx);
    let (ka, ea, fa) = hamrock_brewe(ry / rx);
    eprintln!(
        "6205 inner contact Ry/Rx = {:.2}: k {k:.4} (HB {ka:.4}), E {e:.5} (HB {ea:.5}), K {kk:.4} (HB {fa:.4})",
        ry / rx
    );
    assert!(rel(ka, k) < 0.02 && rel(ea, e) < 0.001 && rel(fa, kk) < 0.001);
}

// ---------------------------------------------------------------------------------------------
// Load distribution and stiffness
// ---------------------------------------------------------------------------------------------

/// The analytic tangent stiffness against central differences of the element forces, at the
/// solved equilibrium (whose element forces must equal the load), for balls and rollers, with
/// and without clearance, symmetric and unsymmetric cage positions. Tolerance 1e-6 of the
/// largest entry (differences with h = 1e-6·δ_r: truncation ~1e-12, round-off ~1e-10).
#[test]
fn stiffness_matches_finite_differences() {
    let mut cases = Vec::new();
    for (pd, cage) in [(0.0, 0.0), (10e-6, 0.0), (10e-6, 13.0), (25e-6, 20.0)] {
        let mut b = ball_6205();
        b.clearance_m = pd;
        b.cage_angle_rad = f64::to_radians(cage);
        cases.push((b, 1500.0));
        let mut r = RollingBearing::roller(14, 0.01, 0.07, 0.01);
        r.clearance_m = pd;
        r.cage_angle_rad = f64::to_radians(cage);
        cases.push((r, 8000.0));
    }
    let mut b = ball_6205();
    b.contact_angle_rad = f64::to_radians(25.0);
    cases.push((b, 1500.0));
    for (b, w) in cases {
        let s = b.solve(w, 300.0, &LoadFrame::default()).unwrap();
        let u = s.ring_displacement_m.unwrap();
        let f = b.ring_force(u).unwrap();
        assert!(f[0].abs() < 1e-10 * w && rel(-f[1], w) < 1e-10, "{f:?}");
        let h = 1e-6 * s.deflection_along_load_m.unwrap();
        let k = s.stiffness_load_frame;
        let scale = k[0][0].abs().max(k[1][1].abs());
        for j in 0..2 {
            let mut up = u;
            let mut dn = u;
            up[j] += h;
            dn[j] -= h;
            let (fp, fm) = (b.ring_force(up).unwrap(), b.ring_force(dn).unwrap());
            for i in 0..2 {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (fd - k[i][j]).abs() < 1e-6 * scale,
                    "{:?} Pd {} cage {}: K[{i}][{j}] {} vs FD {fd}",
                    b.kind,
                    b.clearance_m,
                    b.cage_angle_rad,
                    k[i][j]
                );
            }
        }
        // C = β K exactly (an estimate)
        assert_eq!(s.point.c[1][1], b.damping_ratio_s * s.point.k[1][1]);
        assert!(s.damping.contains("estimate"));
    }
}

/// Σ cos^p ψ over the elements facing the load, ψ_j = 2πj/Z.
fn stribeck_sum(z: usize, p: f64) -> f64 {
    (0..z)
        .map(|j| (2.0 * PI * j as f64 / z as f64).cos())
        .filter(|c| *c > 1e-12)
        .map(|c| c.powf(p))
        .sum()
}

/// ∫_{−π/2}^{π/2} cos^p ψ dψ by Simpson (the integrand's kink at ±π/2 is of order p > 2:
/// error ~h^{p+1} ≈ 1e-15 here).
fn cos_power_integral(p: f64) -> f64 {
    let n = 200_000;
    let h = PI / n as f64;
    let f = |x: f64| (x.cos().max(0.0)).powf(p);
    let mut s = f(-PI / 2.0) + f(PI / 2.0);
    for i in 1..n {
        s += f(-PI / 2.0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// Stribeck (zero clearance): Q_max = F_r / Σ cos^{n+1} ψ_j exactly (1e-12, the root
/// tolerance), i.e. Z Q_max/F_r = Z/Σ…, which tends to 2π/∫cos^{n+1} = 2π Γ(p/2 + 1)/(√π
/// Γ((p + 1)/2)), p = n + 1: 4.370096 (ball) and 4.084991 (roller; SciPy's gamma), Harris &
/// Kotzalas's 4.37 and 4.08 to their three figures (±0.005).
#[test]
fn stribeck_load_factor() {
    for (kind, n, harris, gamma) in [
        (ElementKind::Ball, 1.5, 4.37, 4.370_095_923_820_201),
        (ElementKind::Roller, 10.0 / 9.0, 4.08, 4.084_991_371_134_89),
    ] {
        let limit = 2.0 * PI / cos_power_integral(n + 1.0);
        eprintln!("{kind:?}: Z Q_max / F_r -> {limit:.6} (Harris {harris})");
        assert!(rel(limit, gamma) < 1e-9, "{limit} vs {gamma}");
        assert!((limit - harris).abs() < 0.005, "{limit}");
        for z in [8usize, 9, 12, 15, 20] {
            let mut b = match kind {
                ElementKind::Ball => RollingBearing::ball(z, 0.008, 0.06, [0.52, 0.52]),
                ElementKind::Roller => RollingBearing::roller(z, 0.008, 0.06, 0.008),
            };
            b.clearance_m = 0.0;
            let w = 3000.0;
            let s = b.solve(w, 0.0, &LoadFrame::default()).unwrap();
            let factor = z as f64 * s.max_element_load_n.unwrap() / w;
            let series = z as f64 / stribeck_sum(z, n + 1.0);
            assert!(rel(factor, series) < 1e-12, "Z = {z}: {factor} vs {series}");
            // element loads follow Q_max cos^n ψ
            let q = s.element_loads_n.unwrap();
            let qm = s.max_element_load_n.unwrap();
            for (j, qj) in q.iter().enumerate() {
                let c = (2.0 * PI * j as f64 / z as f64).cos();
                let want = if c > 1e-12 { qm * c.powf(n) } else { 0.0 };
                assert!((qj - want).abs() < 1e-12 * qm, "{j}: {qj} vs {want}");
            }
            if z == 20 {
                assert!(rel(factor, limit) < 0.01, "{factor}");
            }
        }
        // the series tends to the integral (trapezoid rule on a periodic integrand)
        assert!(rel(2000.0 / stribeck_sum(2000, n + 1.0), limit) < 1e-9);
    }
}

/// Zero clearance: δ_r ∝ F^{1/n}, so K ∝ F^{1 − 1/n}: F^{1/3} for balls (exact for n = 3/2),
/// F^{1/10} for rollers. K(8F)/K(F) = 2 (ball), K(1024F)/K(F) = 2 (roller), to 1e-12.
#[test]
fn zero_clearance_stiffness_power_law() {
    let frame = LoadFrame::default();
    let b = ball_6205();
    let k1 = b.solve(500.0, 0.0, &frame).unwrap().stiffness_load_frame;
    let k8 = b.solve(4000.0, 0.0, &frame).unwrap().stiffness_load_frame;
    assert!(
        rel(k8[1][1] / k1[1][1], 2.0) < 1e-12,
        "{}",
        k8[1][1] / k1[1][1]
    );
    assert!(rel(k8[0][0] / k1[0][0], 2.0) < 1e-12);
    let r = RollingBearing::roller(14, 0.01, 0.07, 0.01);
    let k1 = r.solve(100.0, 0.0, &frame).unwrap().stiffness_load_frame;
    let k2 = r
        .solve(102_400.0, 0.0, &frame)
        .unwrap()
        .stiffness_load_frame;
    assert!(rel(k2[1][1] / k1[1][1], 2.0) < 1e-12);
    // with clearance the law does not hold: the stiffness rises faster at light load
    let mut c = ball_6205();
    c.clearance_m = 10e-6;
    let k1 = c.solve(500.0, 0.0, &frame).unwrap().stiffness_load_frame;
    let k8 = c.solve(4000.0, 0.0, &frame).unwrap().stiffness_load_frame;
    assert!(k8[1][1] / k1[1][1] > 2.0);
}

/// Palmgren in SI: 3.84e-5 (mm, N) → 3.84e-8·10^{-2.4} (m, N); a roller pair under Q deflects
/// 2·3.84e-5 Q^0.9/l^0.8 mm (Harris & Kotzalas, line contact), to 1e-12.
#[test]
fn palmgren_units() {
    assert!(rel(rolling::PALMGREN_SI, 3.84e-8 * 10f64.powf(-2.4)) < 1e-15);
    let r = RollingBearing::roller(14, 0.01, 0.07, 0.012);
    let (kn, n) = r.load_deflection_constant().unwrap();
    let q = 1234.0f64;
    let delta_mm = 2.0 * 3.84e-5 * q.powf(0.9) / 12f64.powf(0.8);
    assert!(rel((q / kn).powf(1.0 / n), delta_mm * 1e-3) < 1e-12);
}

/// The load frame: the same bearing under a load along +x gives the −y result turned by 90°.
#[test]
fn load_frame_rotation() {
    let mut b = ball_6205();
    b.clearance_m = 10e-6;
    let down = b
        .operating_point(1000.0, 0.0, &LoadFrame::default())
        .unwrap();
    let side = b
        .operating_point(1000.0, 0.0, &LoadFrame::from_angle(0.0))
        .unwrap();
    assert!(rel(side.k[0][0], down.k[1][1]) < 1e-12);
    assert!(rel(side.k[1][1], down.k[0][0]) < 1e-12);
    let pos = side.journal_position_m.unwrap();
    assert!(pos[0] > 0.0 && pos[1].abs() < 1e-12 * pos[0]);
    assert!(rel(down.max_pressure_pa.unwrap(), side.max_pressure_pa.unwrap()) < 1e-12);
}

/// With clearance and a light load only the element on the load line is compressed (for Z = 9
/// the next ones at ±40° touch once δ_r cos 40° > P_d/2): the stiffness perpendicular to the
/// load is then zero in this model.
#[test]
fn single_loaded_element() {
    let mut b = ball_6205();
    b.clearance_m = 20e-6;
    let s = b.solve(1.0, 0.0, &LoadFrame::default()).unwrap();
    assert_eq!(s.loaded_elements, Some(1));
    assert_eq!(s.stiffness_load_frame[0][0], 0.0);
    assert!(s.stiffness_load_frame[1][1] > 0.0);
    assert!(s.deflection_along_load_m.unwrap() > 10e-6);
}

/// ROSS 3.1 BallBearingElement / RollerBearingElement (Gargiulo) for the stored cases, to 1e-12
/// (same formulas; ROSS interpolates the ratio with scipy's quadratic spline through three
/// points, which is the interpolating quadratic). Also the order-of-magnitude comparison
/// Hertz / Gargiulo for the same geometry (d_m, f = 0.52 chosen: Gargiulo does not use them).
#[test]
fn gargiulo_against_ross() {
    let r = ross("rolling_gargiulo.json");
    for case in r["cases"].as_array().unwrap() {
        let inp = &case["inputs"];
        let ball = case["class"] == "BallBearingElement";
        let (z, size) = if ball {
            (num(&inp["n_balls"]) as usize, num(&inp["d_balls_m"]))
        } else {
            (num(&inp["n_rollers"]) as usize, num(&inp["l_rollers_m"]))
        };
        let (f, alpha) = (num(&inp["fs_N"]), num(&inp["alpha_rad"]));
        let mut b = if ball {
            RollingBearing::ball(z, size, 0.12, [0.52, 0.52])
        } else {
            RollingBearing::roller(z, 0.01, 0.12, size)
        };
        b.contact_angle_rad = alpha;
        b.model = RollingModel::Gargiulo;
        let p = b.operating_point(f, 0.0, &LoadFrame::default()).unwrap();
        let k = &case["K_N_per_m"];
        let c = &case["C_N_s_per_m"];
        eprintln!(
            "ROSS {}: relative difference kxx {:.1e}, kyy {:.1e}",
            case["name"],
            rel(p.k[0][0], num(&k[0][0])),
            rel(p.k[1][1], num(&k[1][1]))
        );
        for (i, j) in [(0, 0), (1, 1)] {
            assert!(rel(p.k[i][j], num(&k[i][j])) < 1e-12, "{}", case["name"]);
            assert!(rel(p.c[i][j], num(&c[i][j])) < 1e-12, "{}", case["name"]);
        }
        assert_eq!(p.k[0][1], 0.0);
        assert_eq!(num(&k[0][1]), 0.0);
        // the Hertz model for the same geometry: within a factor 1.5 along the load
        b.model = RollingModel::Hertz;
        let h = b.operating_point(f, 0.0, &LoadFrame::default()).unwrap();
        let ratio = [h.k[0][0] / p.k[0][0], h.k[1][1] / p.k[1][1]];
        eprintln!(
            "{}: Hertz / Gargiulo kxx {:.3}, kyy {:.3}",
            case["name"], ratio[0], ratio[1]
        );
        assert!(ratio[1] > 0.67 && ratio[1] < 1.5, "{ratio:?}");
    }
}

/// Bad input is refused with the field named.
#[test]
fn rolling_bad_input() {
    let frame = LoadFrame::default();
    let field = |b: &RollingBearing, w: f64| match b.solve(w, 0.0, &frame) {
        Err(BearingError::Invalid { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    let mut b = ball_6205();
    b.element_count = 2;
    assert_eq!(field(&b, 100.0), "element_count");
    let mut b = ball_6205();
    b.element_diameter_m = 0.0;
    assert_eq!(field(&b, 100.0), "element_diameter");
    let mut b = ball_6205();
    b.pitch_diameter_m = b.element_diameter_m;
    assert_eq!(field(&b, 100.0), "pitch_diameter");
    let mut b = ball_6205();
    b.element_count = 40; // 40 balls of 7.9 mm do not fit on a 39 mm circle
    assert_eq!(field(&b, 100.0), "element_count");
    let mut b = ball_6205();
    b.clearance_m = -1e-6;
    assert_eq!(field(&b, 100.0), "clearance");
    // a clearance as large as the ball (fuzzing: 1e30 um gave a table of NaN) and a modulus
    // beyond any material (1e30 GPa, the same) are refused
    let mut b = ball_6205();
    b.clearance_m = b.element_diameter_m;
    assert_eq!(field(&b, 100.0), "clearance");
    b.clearance_m = 1e24;
    assert_eq!(field(&b, 100.0), "clearance");
    let mut b = ball_6205();
    b.youngs_modulus_pa = 1e39;
    assert_eq!(field(&b, 100.0), "youngs_modulus");
    b.youngs_modulus_pa = 1.2e12; // diamond: accepted
    assert!(b.solve(100.0, 0.0, &frame).is_ok());
    let mut b = ball_6205();
    b.curvature = Some([0.5, 0.52]);
    assert_eq!(field(&b, 100.0), "curvature");
    b.curvature = None;
    assert_eq!(field(&b, 100.0), "curvature");
    let mut b = ball_6205();
    b.element_diameter_m = f64::NAN;
    assert_eq!(field(&b, 100.0), "element_diameter");
    let b = ball_6205();
    assert_eq!(field(&b, 0.0), "load");
    assert_eq!(field(&b, -5.0), "load");
    assert_eq!(field(&b, f64::NAN), "load");
    let mut r = RollingBearing::roller(14, 0.01, 0.07, 0.01);
    r.roller_length_m = None;
    assert_eq!(field(&r, 100.0), "roller_length");
    let mut g = ball_6205();
    g.model = RollingModel::Gargiulo;
    g.clearance_m = 5e-6;
    assert_eq!(field(&g, 100.0), "clearance");
    let b = ball_6205();
    assert!(b.solve(100.0, -1.0, &frame).is_err());
}

/// The example file parses and gives a usable rotor table (stiffness rising with the load; the
/// speed only labels the points).
#[test]
fn rolling_example_file_and_table() {
    let t = example("ball_6205.toml");
    let def = rolling::parse(&t, "ball_6205.toml").unwrap();
    assert_eq!(def.bearing.element_count, 9);
    assert_eq!(def.bearing.kind, ElementKind::Ball);
    let speeds = [0.0, 100.0, 300.0];
    let pts: Vec<_> = speeds
        .iter()
        .map(|&s| {
            def.bearing
                .operating_point(1000.0, s, &LoadFrame::default())
                .unwrap()
        })
        .collect();
    assert_eq!(pts[0].k, pts[2].k);
    let table = coefficient_table(&def.name, &pts).unwrap();
    let _ = table;
    let s = def
        .bearing
        .solve(1000.0, 0.0, &LoadFrame::default())
        .unwrap();
    eprintln!(
        "6205 example at 1 kN: kyy {:.4e} N/m, kxx {:.4e} N/m, {} loaded, Q_max {:.1} N, p_max {:.3e} Pa",
        s.stiffness_load_frame[1][1],
        s.stiffness_load_frame[0][0],
        s.loaded_elements.unwrap(),
        s.max_element_load_n.unwrap(),
        s.max_contact_pressure_pa.unwrap()
    );
    // errors: unknown key, a key of the other element type, a bare angle
    let mut bad = t.clone();
    bad.insert("roller_lenght".into(), toml::Value::String("10 mm".into()));
    assert!(rolling::parse(&bad, "x.toml").is_err());
    let mut bad = t.clone();
    bad.insert("roller_length".into(), toml::Value::String("10 mm".into()));
    assert!(rolling::parse(&bad, "x.toml").is_err());
    let mut bad = t.clone();
    bad.insert("contact_angle".into(), toml::Value::Float(15.0));
    let e = rolling::parse(&bad, "x.toml").unwrap_err();
    assert!(e.to_string().contains("contact_angle"), "{e}");
    let mut g = t.clone();
    g.insert("model".into(), toml::Value::String("gargiulo".into()));
    assert!(rolling::parse(&g, "x.toml").is_err()); // curvature and clearance do not apply
}

// ---------------------------------------------------------------------------------------------
// Active magnetic bearings
// ---------------------------------------------------------------------------------------------

fn amb() -> MagneticBearing {
    MagneticBearing::pid(0.5e-3, 2.0, 150.0, 4e-4, 1.0, 0.0, 1e-3)
}

/// k_s and k_i against central differences of the nonlinear force, 1e-6 (h = 1e-5·g₀ and
/// 1e-5·I₀: truncation ~1e-10).
#[test]
fn amb_linearisation_against_finite_differences() {
    let b = amb();
    assert_eq!(b.force(0.0, 0.0), 0.0);
    let (hx, hi) = (1e-5 * b.air_gap_m, 1e-5 * b.bias_current_a);
    let ks = (b.force(hx, 0.0) - b.force(-hx, 0.0)) / (2.0 * hx);
    let ki = (b.force(0.0, hi) - b.force(0.0, -hi)) / (2.0 * hi);
    assert!(rel(ks, b.position_stiffness()) < 1e-6, "{ks}");
    assert!(rel(ki, b.current_gain()) < 1e-6, "{ki}");
    // the closed forms: k_s = μ₀N²A cosα I₀²/g₀³, k_i = μ₀N²A cosα I₀/g₀²
    let k = magnetic::MU0 * 150.0f64.powi(2) * 4e-4 * (PI / 8.0).cos();
    assert!(rel(b.position_stiffness(), k * 4.0 / 0.5e-3f64.powi(3)) < 1e-14);
    assert!(rel(b.current_gain(), k * 2.0 / 0.5e-3f64.powi(2)) < 1e-14);
}

/// Pure PD, no filters: K = k_i k_amp k_sensor k_p − k_s and C = k_i k_amp k_sensor k_d at every
/// frequency, to 1e-12.
#[test]
fn amb_pd_exact() {
    let mut b = amb();
    b.sensor_gain_v_m = 8000.0;
    b.amplifier_gain_a_v = 0.7;
    let g = 8000.0 * 0.7;
    let (ks, ki) = (b.position_stiffness(), b.current_gain());
    for w in [0.0, 1.0, 100.0, 3000.0, 1e5] {
        let c = b.coefficients_at(w).unwrap();
        assert!(rel(c.stiffness_n_m, ki * g * 1.0 - ks) < 1e-12, "{w}");
        assert!(rel(c.damping_n_s_m, ki * g * 1e-3) < 1e-12, "{w}");
    }
}

/// With the derivative filter: `k_d jω/(1 + jω/ω_d)` has Re = k_d ω²/ω_d/(1 + r²),
/// Im = k_d ω/(1 + r²), r = ω/ω_d (first-order lag); with the Butterworth low-pass the product
/// with `ω_c²/(ω_c² − ω² + j√2 ω_c ω)`. To 1e-12.
#[test]
fn amb_filters_closed_form() {
    let (kp, kd, wd) = (1.2, 8e-4, 4000.0);
    let mut b = amb();
    b.sensor_gain_v_m = 1e4;
    b.controller = Controller::Pid {
        kp,
        ki: 0.0,
        kd,
        derivative_cutoff_rad_s: Some(wd),
    };
    let (ks, ki) = (b.position_stiffness(), b.current_gain());
    for w in [1.0, 300.0, 4000.0, 20000.0] {
        let r = w / wd;
        let re = kp + kd * w * w / wd / (1.0 + r * r);
        let im = kd * w / (1.0 + r * r);
        let c = b.coefficients_at(w).unwrap();
        assert!(rel(c.stiffness_n_m, -ks + ki * 1e4 * re) < 1e-12);
        assert!(rel(c.damping_n_s_m, ki * 1e4 * im / w) < 1e-12);
    }
    // the ω → 0 limits K(0) = −k_s + k_i G(0) = −k_s + k_i g k_p, C(0) = k_i G′(0) = k_i g k_d
    let c0 = b.coefficients_at(0.0).unwrap();
    assert!(rel(c0.stiffness_n_m, -ks + ki * 1e4 * kp) < 1e-12);
    assert!(rel(c0.damping_n_s_m, ki * 1e4 * kd) < 1e-12);
    let wc = 2.0 * PI * 2000.0;
    b.lowpass_rad_s = Some(wc);
    for w in [10.0, 5000.0, 30000.0] {
        let s = rotorlab_core::c64::new(0.0, w);
        let pd = rotorlab_core::c64::new(kp, 0.0)
            + s * kd / (rotorlab_core::c64::new(1.0, 0.0) + s / wd);
        let lp = wc * wc / (s * s + s * (2.0f64.sqrt() * wc) + wc * wc);
        let g = pd * lp * 1e4;
        let c = b.coefficients_at(w).unwrap();
        assert!(rel(c.stiffness_n_m, -ks + ki * g.re) < 1e-12);
        assert!(rel(c.damping_n_s_m, ki * g.im / w) < 1e-12);
    }
}

/// ROSS 3.1 MagneticBearingElement: k_s (ROSS's sign is negative), k_i and the equivalent
/// K(ω), C(ω) for its documented example (kxx[0] = −4639.28…), a levitating PID with a sensor
/// gain and the documented transfer function. Same formulas: 1e-9 relative (off-diagonals ~1e-13
/// in ROSS from its axis rotation: compared absolutely against 1e-9·|kxx|).
#[test]
fn amb_against_ross() {
    let r = ross("magnetic_bearing.json");
    for case in r["cases"].as_array().unwrap() {
        let i = &case["inputs"];
        let controller = if case["name"] == "transfer_function" {
            Controller::Transfer {
                num: i["num"].as_array().unwrap().iter().map(num).collect(),
                den: i["den"].as_array().unwrap().iter().map(num).collect(),
            }
        } else {
            Controller::Pid {
                kp: num(&i["kp_pid"]),
                ki: num(&i["ki_pid"]),
                kd: num(&i["kd_pid"]),
                derivative_cutoff_rad_s: Some(num(&i["n_f"])),
            }
        };
        let b = MagneticBearing {
            air_gap_m: num(&i["g0"]),
            bias_current_a: num(&i["i0"]),
            turns: num(&i["nw"]),
            pole_area_m2: num(&i["ag"]),
            pole_angle_rad: num(&i["alpha"]),
            controller,
            sensor_gain_v_m: num(&i["k_sense"]),
            amplifier_gain_a_v: num(&i["k_amp"]),
            lowpass_rad_s: None,
        };
        assert!(rel(-b.position_stiffness(), num(&case["ks_N_per_m_ross_sign"])) < 1e-12);
        assert!(rel(b.current_gain(), num(&case["ki_N_per_A"])) < 1e-12);
        let freq = case["frequency_rad_s"].as_array().unwrap();
        let mut worst = 0.0f64;
        for (j, w) in freq.iter().enumerate() {
            let c = b.coefficients_at(num(w)).unwrap();
            let kxx = num(&case["kxx_N_per_m"][j]);
            let cxx = num(&case["cxx_N_s_per_m"][j]);
            worst = worst
                .max(rel(c.stiffness_n_m, kxx))
                .max(rel(c.damping_n_s_m, cxx));
            assert!(
                rel(c.stiffness_n_m, kxx) < 1e-9,
                "{} {w}: {} vs {kxx}",
                case["name"],
                c.stiffness_n_m
            );
            assert!(
                rel(c.damping_n_s_m, cxx) < 1e-9,
                "{} {w}: {} vs {cxx}",
                case["name"],
                c.damping_n_s_m
            );
            assert!(rel(c.stiffness_n_m, num(&case["kyy_N_per_m"][j])) < 1e-9);
            assert!(num(&case["kxy_N_per_m"][j]).abs() < 1e-9 * kxx.abs());
            assert!(num(&case["cyx_N_s_per_m"][j]).abs() < 1e-9 * cxx.abs());
        }
        eprintln!(
            "ROSS {}: {} frequencies, largest relative difference of K, C {worst:.1e}",
            case["name"],
            freq.len()
        );
    }
    // the documented example cannot levitate: K(0) = −4644 + 4.644 N/m
    let doc = &r["cases"][0];
    assert_eq!(doc["name"], "ross_doc_example");
    assert!((num(&doc["kxx_N_per_m"][0]) - (-4639.28)).abs() < 0.01);
}

/// Rigid mass m on one axis with a PD: the poles are the roots of m s² + C s + K with
/// K = k_i g k_p − k_s, C = k_i g k_d; with k_d = 0 they are ±j√(K/m) (1e-9); stable iff K > 0
/// and C > 0. With the derivative filter (a cubic) the signs of the real parts agree with the
/// Routh–Hurwitz conditions.
#[test]
fn amb_rigid_mass_closed_loop() {
    let m = 3.5;
    let mut b = amb();
    b.sensor_gain_v_m = 1e4;
    let (ks, ki) = (b.position_stiffness(), b.current_gain());
    b.controller = Controller::Pid {
        kp: 1.0,
        ki: 0.0,
        kd: 0.0,
        derivative_cutoff_rad_s: None,
    };
    let k = ki * 1e4 - ks;
    assert!(k > 0.0);
    let poles = b.rigid_mass_poles(m).unwrap();
    assert_eq!(poles.len(), 2);
    let wn = (k / m).sqrt();
    for p in &poles {
        assert!(p.re.abs() < 1e-9 * wn && rel(p.im.abs(), wn) < 1e-9, "{p}");
    }
    // also the synchronous coefficient at ω_n gives the same frequency
    let c = b.coefficients_at(wn).unwrap();
    assert!(rel((c.stiffness_n_m / m).sqrt(), wn) < 1e-12);
    for (kp, kd) in [(1.0, 1e-3), (1.0, -1e-3), (0.3, 1e-3), (5.0, 2e-2)] {
        b.controller = Controller::Pid {
            kp,
            ki: 0.0,
            kd,
            derivative_cutoff_rad_s: None,
        };
        let (kk, cc) = (ki * 1e4 * kp - ks, ki * 1e4 * kd);
        let poles = b.rigid_mass_poles(m).unwrap();
        let disc = rotorlab_core::c64::new(cc * cc - 4.0 * m * kk, 0.0).sqrt();
        let exact = [(-cc + disc.re) / (2.0 * m), (-cc - disc.re) / (2.0 * m)];
        let im = disc.im / (2.0 * m);
        for p in &poles {
            let close = exact.iter().any(|&e| {
                (p.re - e).abs() < 1e-9 * wn && (p.im.abs() - im.abs()).abs() < 1e-9 * wn
            });
            assert!(close, "kp {kp} kd {kd}: {p} vs {exact:?} ± {im}j");
        }
        let stable = poles.iter().all(|p| p.re < 0.0);
        assert_eq!(stable, kk > 0.0 && cc > 0.0, "kp {kp} kd {kd}");
        assert_eq!(b.check_levitation().is_ok(), kk > 0.0);
    }
    // derivative filter: m τ s³ + m s² + (k_i g (k_p τ + k_d) − k_s τ) s + (k_i g k_p − k_s)
    for (kp, kd, wd) in [(1.0, 1e-3, 5000.0), (1.0, 1e-3, 300.0), (1.0, 1e-3, 50.0)] {
        b.controller = Controller::Pid {
            kp,
            ki: 0.0,
            kd,
            derivative_cutoff_rad_s: Some(wd),
        };
        let poly = b.closed_loop_polynomial(m);
        let tau = 1.0 / wd;
        let want = [
            m * tau,
            m,
            ki * 1e4 * (kp * tau + kd) - ks * tau,
            ki * 1e4 * kp - ks,
        ];
        for (a, w) in poly.iter().zip(want) {
            assert!(rel(*a, w) < 1e-12);
        }
        let [a0, a1, a2, a3] = want;
        let routh = a0 > 0.0 && a1 > 0.0 && a2 > 0.0 && a3 > 0.0 && a1 * a2 > a0 * a3;
        let poles = b.rigid_mass_poles(m).unwrap();
        assert_eq!(poles.len(), 3);
        assert_eq!(
            poles.iter().all(|p| p.re < 0.0),
            routh,
            "ω_d {wd}: {poles:?}"
        );
    }
}

/// Bad input and the levitation check.
#[test]
fn amb_bad_input() {
    let field = |b: &MagneticBearing| match b.coefficients_at(100.0) {
        Err(BearingError::Invalid { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    let mut b = amb();
    b.air_gap_m = 0.0;
    assert_eq!(field(&b), "air_gap");
    let mut b = amb();
    b.bias_current_a = -1.0;
    assert_eq!(field(&b), "bias_current");
    let mut b = amb();
    b.controller = Controller::Pid {
        kp: 0.0,
        ki: 0.0,
        kd: 0.0,
        derivative_cutoff_rad_s: None,
    };
    assert_eq!(field(&b), "controller");
    let mut b = amb();
    b.controller = Controller::Transfer {
        num: vec![1.0],
        den: vec![0.0, 0.0],
    };
    assert_eq!(field(&b), "transfer.den");
    // a controller too weak for k_s: coefficients evaluate, the operating point is refused
    let mut b = amb();
    b.sensor_gain_v_m = 1.0;
    assert!(b.coefficients_at(100.0).unwrap().stiffness_n_m < 0.0);
    let e = b.operating_point(100.0).unwrap_err().to_string();
    assert!(
        e.contains("K(0) = ") && e.contains("< 0: the bearing cannot levitate the rotor"),
        "{e}"
    );
    // integral action: K(0) infinite, C unbounded at ω = 0
    let mut b = amb();
    b.sensor_gain_v_m = 1e4;
    b.controller = Controller::Pid {
        kp: 1.0,
        ki: 5.0,
        kd: 1e-3,
        derivative_cutoff_rad_s: Some(5000.0),
    };
    assert!(b.check_levitation().is_ok());
    assert_eq!(b.static_stiffness(), f64::INFINITY);
    assert!(b.coefficients_at(0.0).is_err());
    assert!(b.operating_point(0.0).is_err());
    let p = b.operating_point(300.0).unwrap();
    let c = b.coefficients_at(300.0).unwrap();
    assert_eq!(p.k[0][0], c.stiffness_n_m);
    assert_eq!(p.c[1][1], c.damping_n_s_m);
    assert_eq!(p.k[0][1], 0.0);
    // a negative integral gain cannot levitate even with a large k_p
    b.controller = Controller::Pid {
        kp: 10.0,
        ki: -5.0,
        kd: 1e-3,
        derivative_cutoff_rad_s: Some(5000.0),
    };
    assert!(b.check_levitation().is_err());
}

/// The example definition (ROSS's documented values) parses to ROSS's k_s, k_i; it does not
/// levitate (kp = 1 with unit gains), which operating_point reports. A transfer-function table,
/// units and key errors.
#[test]
fn amb_example_file() {
    let r = ross("magnetic_bearing.json");
    let doc = &r["cases"][0];
    let t = example("amb_ross_example.toml");
    let def = magnetic::parse(&t, "amb_ross_example.toml").unwrap();
    let b = &def.bearing;
    assert!(rel(-b.position_stiffness(), num(&doc["ks_N_per_m_ross_sign"])) < 1e-12);
    assert!(rel(b.current_gain(), num(&doc["ki_N_per_A"])) < 1e-12);
    let c = b.coefficients_at(1.0).unwrap();
    assert!(rel(c.stiffness_n_m, num(&doc["kxx_N_per_m"][0])) < 1e-9);
    let e = b.operating_point(100.0).unwrap_err().to_string();
    assert!(e.contains("cannot levitate"), "{e}");
    let tf: toml::Table = r#"
        type = "magnetic"
        air_gap = "0.5 mm"
        bias_current = "2000 mA"
        turns = 150
        pole_area = "400 mm^2"
        pole_angle = "22.5 deg"
        transfer = { num = [0.0012, 1.0], den = [0.0002, 1.0], sensor_gain = 1e4, lowpass_hz = 3000 }
    "#
    .parse()
    .unwrap();
    let d = magnetic::parse(&tf, "tf.toml").unwrap();
    assert_eq!(d.name, "tf");
    assert!(rel(d.bearing.bias_current_a, 2.0) < 1e-15);
    assert!(rel(d.bearing.pole_area_m2, 4e-4) < 1e-12);
    assert!(rel(d.bearing.lowpass_rad_s.unwrap(), 2.0 * PI * 3000.0) < 1e-15);
    assert!(rel(d.bearing.position_stiffness(), amb().position_stiffness()) < 1e-12);
    let pts: Vec<_> = [100.0, 500.0, 1000.0]
        .iter()
        .map(|&w| d.bearing.operating_point(w).unwrap())
        .collect();
    assert!(coefficient_table(&d.name, &pts).is_ok());
    let mut bad = tf.clone();
    bad.insert("controller".into(), toml::Value::Table(toml::Table::new()));
    assert!(magnetic::parse(&bad, "x.toml").is_err()); // both controller and transfer
    let mut bad = tf.clone();
    bad.insert("bias_current".into(), toml::Value::String("2 N".into()));
    assert!(magnetic::parse(&bad, "x.toml").is_err());
    let mut bad = tf.clone();
    bad.insert("gap".into(), toml::Value::String("1 mm".into()));
    assert!(magnetic::parse(&bad, "x.toml").is_err());
}
