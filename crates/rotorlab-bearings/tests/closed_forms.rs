//! The short-bearing and squeeze-film-damper calculators against outside numbers: the Friswell
//! p.181 example (shared reference), the ROSS SFD test point (shared reference), the stiffness
//! by differentiating the fluid force, and every damper formula against a numerical
//! integration of Reynolds' equation.

use rotorlab_bearings::file::{BearingDef, parse};
use rotorlab_bearings::sfd::{Film, SfdModel, SqueezeFilmDamper};
use rotorlab_bearings::short::ShortBearing;
use rotorlab_bearings::{BearingError, LoadFrame};
use serde_json::Value;
use std::f64::consts::PI;

fn reference(name: &str) -> Value {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../testdata/reference/bearings")
        .join(name);
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// `|a − b|` within half a unit of the 4th significant figure of `b`.
fn four_figures(a: f64, b: f64) -> bool {
    let unit = 10f64.powf(b.abs().log10().floor() - 3.0);
    (a - b).abs() <= 0.5 * unit * (1.0 + 1e-9)
}

fn friswell() -> (ShortBearing, f64, f64) {
    let r = reference("short_bearing_friswell_p181.json");
    let i = &r["inputs"];
    (
        ShortBearing {
            radius_m: num(&i["journal_radius_m"]),
            length_m: num(&i["length_m"]),
            clearance_m: num(&i["radial_clearance_m"]),
            viscosity_pa_s: num(&i["viscosity_Pa_s"]),
            density_kg_m3: 870.0,
        },
        num(&i["load_N"]),
        num(&i["speed_rpm"]) * PI / 30.0,
    )
}

/// Friswell et al. (2010) p.181: eccentricity and the 8 coefficients to the 4 significant
/// figures given (load along −y, the reference's frame).
#[test]
fn friswell_p181_short_bearing() {
    let r = reference("short_bearing_friswell_p181.json");
    let (b, w, omega) = friswell();
    let p = b.operating_point(w, omega, &LoadFrame::default()).unwrap();
    let res = &r["results"];
    assert!(
        four_figures(
            p.eccentricity_ratio.unwrap(),
            num(&res["eccentricity_ratio"])
        ),
        "{}",
        p.eccentricity_ratio.unwrap()
    );
    let k = &res["stiffness_MN_per_m"];
    let c = &res["damping_kN_s_per_m"];
    for (i, j, name) in [(0, 0, "xx"), (0, 1, "xy"), (1, 0, "yx"), (1, 1, "yy")] {
        let kw = num(&k[format!("k{name}")]);
        let cw = num(&c[format!("c{name}")]);
        assert!(
            four_figures(p.k[i][j] / 1e6, kw),
            "k{name} {} vs {kw}",
            p.k[i][j] / 1e6
        );
        assert!(
            four_figures(p.c[i][j] / 1e3, cw),
            "c{name} {} vs {cw}",
            p.c[i][j] / 1e3
        );
    }
    // the damping matrix of a plain bearing is symmetric
    assert_eq!(p.c[0][1], p.c[1][0]);
    // minimum film and Sommerfeld number S = μ N L D/W (R/c)²
    assert!((p.min_film_m.unwrap() - 1e-4 * (1.0 - p.eccentricity_ratio.unwrap())).abs() < 1e-18);
    let s = 0.1 * 25.0 * 0.03 * 0.1 / 525.0 * 500f64.powi(2);
    assert!((p.sommerfeld.unwrap() - s).abs() < 1e-12 * s);
}

/// Equilibrium: the fluid force at the computed journal position balances the load to 1e-9
/// (the bisection is converged to 1e-15 in ε); the stiffness equals −∂F/∂q by central
/// differences of the closed-form force to 1e-6 — for the default load and a load along
/// a skew direction (the coefficients rotate with the load).
#[test]
fn equilibrium_and_stiffness_by_differentiation() {
    let (b, w, omega) = friswell();
    for frame in [
        LoadFrame::default(),
        LoadFrame::from_angle(200f64.to_radians()),
    ] {
        let p = b.operating_point(w, omega, &frame).unwrap();
        let [x, y] = p.journal_position_m.unwrap();
        let f = b.static_force(x, y, omega);
        let want = [-w * frame.load_direction[0], -w * frame.load_direction[1]];
        assert!(
            (f[0] - want[0]).hypot(f[1] - want[1]) < 1e-9 * w,
            "{f:?} vs {want:?}"
        );
        let h = 1e-6 * b.clearance_m;
        let scale = p.k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        for j in 0..2 {
            let (mut qp, mut qm) = ([x, y], [x, y]);
            qp[j] += h;
            qm[j] -= h;
            let (fp, fm) = (
                b.static_force(qp[0], qp[1], omega),
                b.static_force(qm[0], qm[1], omega),
            );
            for i in 0..2 {
                let kij = -(fp[i] - fm[i]) / (2.0 * h);
                assert!(
                    (kij - p.k[i][j]).abs() < 1e-6 * scale,
                    "k[{i}][{j}] {kij} vs {}",
                    p.k[i][j]
                );
            }
        }
        // damping stays symmetric and positive definite in any frame
        assert!((p.c[0][1] - p.c[1][0]).abs() < 1e-9 * p.c[0][0]);
        assert!(p.c[0][0] > 0.0 && p.c[0][0] * p.c[1][1] - p.c[0][1] * p.c[1][0] > 0.0);
    }
}

/// Bad input: clearance and viscosity ≤ 0, no speed, and a load the film cannot carry (a
/// "no equilibrium" error naming the eccentricity reached).
#[test]
fn short_bearing_bad_input() {
    let (b, w, omega) = friswell();
    let f = LoadFrame::default();
    let bad = ShortBearing {
        clearance_m: 0.0,
        ..b
    };
    assert!(
        matches!(bad.operating_point(w, omega, &f), Err(BearingError::Invalid { field, .. }) if field == "clearance")
    );
    let bad = ShortBearing {
        viscosity_pa_s: -0.1,
        ..b
    };
    assert!(
        matches!(bad.operating_point(w, omega, &f), Err(BearingError::Invalid { field, .. }) if field == "viscosity")
    );
    assert!(b.operating_point(w, 0.0, &f).is_err());
    let e = b.operating_point(1e9, omega, &f).unwrap_err();
    let msg = e.to_string();
    assert!(
        matches!(e, BearingError::NoEquilibrium { .. }) && msg.contains("0.995"),
        "{msg}"
    );
    let err = parse("type = \"short\"\ndiameter = \"100 mm\"\nlength = \"30 mm\"\nclearance = \"-0.1 mm\"\nviscosity = \"0.1 Pa*s\"", "b.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("b.toml: clearance"), "{err}");
    let err = parse("type = \"tilting\"\ndiameter = \"100 mm\"\nlength = \"30 mm\"\nclearance = \"0.1 mm\"\nviscosity = \"0.1 Pa*s\"", "b.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("unknown bearing type 'tilting'"), "{err}");
}

/// The ROSS test point of a short cavitated damper (shared reference) to 1e-6.
#[test]
fn sfd_short_cavitated_reference() {
    let r = reference("sfd_short_cavitated.json");
    let i = &r["inputs"];
    let inch = 0.0254;
    let d = SqueezeFilmDamper {
        radius_m: num(&i["diameter_in"]) * inch / 2.0,
        length_m: num(&i["length_in"]) * inch,
        clearance_m: num(&i["radial_clearance_in"]) * inch,
        viscosity_pa_s: num(&i["viscosity_Pa_s"]),
        eccentricity_ratio: num(&i["eccentricity_ratio"]),
        model: SfdModel::Short,
        film: Film::Pi,
        centring_stiffness_n_m: 0.0,
    };
    let (c, k) = d
        .coefficients(num(&i["whirl_speed_rpm"]) * PI / 30.0)
        .unwrap();
    let (cw, kw) = (
        num(&r["results"]["damping_N_s_per_m"]),
        num(&r["results"]["stiffness_N_per_m"]),
    );
    assert!((c - cw).abs() < 1e-6 * cw, "{c} vs {cw}");
    assert!((k - kw).abs() < 1e-6 * kw, "{k} vs {kw}");
}

/// Composite Simpson rule.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

/// Each damper formula against a numerical solution of Reynolds' equation for the centred
/// circular orbit (film h = c(1 − ε cos θ), θ from the line of centres, squeeze
/// ∂h/∂t = −eω sin θ): the short form integrates p = 6μ ∂h/∂t (z² − L²/4)/h³ over the film;
/// the long form integrates h³ p′ = 12μR²eω cos θ + A with A from p = 0 at the film ends
/// (θ = 0 and π for the π film, periodic for the 2π film). K = −F_r/e, C = −F_t/(eω).
/// Simpson (20 000 panels for A, nested 400 for the long film pressure): 1e-6.
#[test]
fn sfd_formulas_against_reynolds_quadrature() {
    let (mu, r, l, c, e_ratio, omega): (f64, f64, f64, f64, f64, f64) =
        (0.02, 0.06, 0.02, 1.5e-4, 0.4, 900.0);
    let e = e_ratio * c;
    let h = |t: f64| c * (1.0 - e_ratio * t.cos());
    let n = 20_000;
    for model in [SfdModel::Short, SfdModel::Long] {
        for film in [Film::Pi, Film::TwoPi] {
            let end = if film == Film::Pi { PI } else { 2.0 * PI };
            // pressure integrated over the length, per unit angle, as a function of θ
            let p_int: Box<dyn Fn(f64) -> f64> = match model {
                SfdModel::Short => {
                    Box::new(move |t: f64| mu * e * omega * l.powi(3) * t.sin() / h(t).powi(3))
                }
                SfdModel::Long => {
                    let dp = move |t: f64, a: f64| {
                        (12.0 * mu * r * r * e * omega * t.cos() + a) / h(t).powi(3)
                    };
                    // A from ∮ p′ = 0 over the film (linear in A)
                    let i0 = simpson(|t| dp(t, 0.0), 0.0, end, n);
                    let i1 = simpson(|t| dp(t, 1.0) - dp(t, 0.0), 0.0, end, n);
                    let a = -i0 / i1;
                    Box::new(move |t: f64| l * simpson(|s| dp(s, a), 0.0, t, 400))
                }
            };
            let fr = -r * simpson(|t| p_int(t) * t.cos(), 0.0, end, 2000);
            let ft = -r * simpson(|t| p_int(t) * t.sin(), 0.0, end, 2000);
            let d = SqueezeFilmDamper {
                radius_m: r,
                length_m: l,
                clearance_m: c,
                viscosity_pa_s: mu,
                eccentricity_ratio: e_ratio,
                model,
                film,
                centring_stiffness_n_m: 0.0,
            };
            let (cc, kk) = d.coefficients(omega).unwrap();
            let (k_num, c_num) = (-fr / e, -ft / (e * omega));
            assert!(
                (cc - c_num).abs() < 1e-6 * cc,
                "{model:?} {film:?}: C {cc} vs {c_num}"
            );
            // K relative to the force scale C·ω (K = 0 for the 2π films)
            let kscale = kk.abs().max(cc * omega);
            assert!(
                (kk - k_num).abs() < 1e-6 * kscale,
                "{model:?} {film:?}: K {kk} vs {k_num}"
            );
        }
    }
}

/// A definition file with units; the damper uses the speeds as whirl frequencies and needs no
/// load; its coefficients feed the rotor model's table type.
#[test]
fn definition_files_and_tables() {
    let d = parse(
        "name = \"SFD\"\ntype = \"sfd\"\ndiameter = \"5.1 in\"\nlength = \"0.9 in\"\nclearance = \"3 mil\"\nviscosity = \"27.967893483325196 cP\"\neccentricity_ratio = 0.5\ncentring_stiffness = \"1 MN/m\"",
        "sfd.toml",
    )
    .unwrap();
    assert!(matches!(d, BearingDef::Sfd { .. }));
    let speeds = [1000.0, 1947.8, 2500.0];
    let pts = d
        .operating_points(&speeds, None, &LoadFrame::default())
        .unwrap();
    // 18600 rpm = 1947.79 rad/s: the reference damping is speed independent
    assert!((pts[1].c[0][0] - 118283.84).abs() < 1e-6 * 118283.84);
    assert!(pts[0].k[0][0] > 1e6 && pts[0].k[0][1] == 0.0);
    let t = rotorlab_bearings::coefficient_table("SFD", &pts).unwrap();
    let (co, extrapolated) = t.at(1947.8).unwrap();
    assert!(!extrapolated && (co.c[0][0] - pts[1].c[0][0]).abs() < 1e-9 * co.c[0][0]);
    let b = parse(
        "type = \"short\"\nradius = \"50 mm\"\nlength = \"30 mm\"\nclearance = \"0.1 mm\"\nviscosity = \"0.1 Pa*s\"",
        "short.toml",
    )
    .unwrap();
    assert!(
        b.operating_points(&speeds, None, &LoadFrame::default())
            .is_err()
    );
    assert_eq!(b.name(), "short");
}
