//! Gas labyrinth seals (src/labyrinth.rs): ROSS 3.1 cross-check, closed forms, conservation,
//! symmetry, choking and bad input.

use rotorlab_bearings::labyrinth::{Gas, GasViscosity, LabyrinthSeal, TeethOn, WallFriction};
use serde_json::Value;

fn fixture() -> Value {
    let p = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../testdata/ross/labyrinth_seal.json"
    );
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// The seal of a fixture case.
fn seal_of(case: &Value) -> LabyrinthSeal {
    let i = &case["inputs"];
    let f = |k: &str| i[k].as_f64().unwrap();
    let t = f("inlet_temperature");
    let mu = i["reference_viscosities"][0].as_f64().unwrap();
    LabyrinthSeal {
        radius_m: f("shaft_diameter") / 2.0,
        clearance_m: f("radial_clearance"),
        teeth: i["n_teeth"].as_u64().unwrap() as usize,
        pitch_m: f("pitch"),
        tooth_height_m: f("tooth_height"),
        teeth_on: match i["seal_type"].as_str().unwrap() {
            "rotor" => TeethOn::Rotor,
            _ => TeethOn::Stator,
        },
        inlet_pressure_pa: f("inlet_pressure"),
        exit_pressure_pa: f("outlet_pressure"),
        inlet_temperature_k: t,
        inlet_swirl: f("preswirl"),
        gas: Gas {
            gas_constant_j_kg_k: f("gas_constant_J_per_kg_K"),
            gamma: f("gamma"),
            viscosity: GasViscosity::Sutherland {
                viscosity_pa_s: mu,
                temperature_k: t,
                constant_k: i["sutherland"]["S_K"].as_f64().unwrap(),
            },
        },
        rotor_friction: WallFriction::BLASIUS,
        stator_friction: WallFriction::BLASIUS,
        carry_over: None,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn omega(pt: &Value) -> f64 {
    num(&pt["speed_rpm"]) * std::f64::consts::PI / 30.0
}

/// ROSS 3.1's swirl and first-order solvers run on the isothermal Neumann (Childs &
/// Scharrer) zeroth-order state (`ross_first_order_on_neumann` in the fixture), 3 cases
/// (teeth on rotor with pre-swirl 0.98, on stator without pre-swirl, an 8-tooth stator seal
/// with pre-swirl 0.5), 8 speeds, synchronous and half-synchronous whirl.
///
/// - leakage, cavity pressures and swirl velocities: 1e-9 relative (both solve the same
///   equations to machine precision; measured ≤ 1e-13);
/// - K, k, C, c with ROSS's wall-shear density law τ̂/τ ⊃ ρ̂/ρ
///   ([`LabyrinthSeal::coefficients_ross_shear_density`]): 1e-9 relative (measured ≤ 2e-13):
///   the two first-order systems are the same equations;
/// - K, k, C, c with this crate's law (1 + m) ρ̂/ρ, which the friction law implies
///   (Re = u D_h ρ/μ): 1 % (measured ≤ 0.57 %, k of the stator seal at 15000 rpm): the only
///   difference between the two first-order models.
#[test]
fn ross_first_order_solver_on_the_neumann_state() {
    let d = fixture();
    let mut worst = 0.0f64;
    for case in d["cases"].as_array().unwrap() {
        let s = seal_of(case);
        for pt in case["points"].as_array().unwrap() {
            let om = omega(pt);
            let h = &pt["ross_first_order_on_neumann"];
            let f = s.flow(om).unwrap();
            assert!(!f.choked);
            assert!(rel(f.leakage_kg_s, num(&h["leakage_kg_s"])) < 1e-9);
            for (a, b) in f
                .pressures_pa
                .iter()
                .zip(h["pressures_Pa"].as_array().unwrap())
            {
                assert!(rel(*a, num(b)) < 1e-9, "{a} {b}");
            }
            // station 0 is the pre-swirl; ROSS's array also holds the exit station (unused)
            for (a, b) in f
                .swirl_m_s
                .iter()
                .zip(h["swirl_velocity_m_s"].as_array().unwrap())
                .skip(1)
            {
                assert!(rel(*a, num(b)) < 1e-9, "{a} {b}");
            }
            for (key, whirl) in [("synchronous", om), ("half_synchronous", 0.5 * om)] {
                let r = &h[key];
                let v = s.coefficients_ross_shear_density(om, whirl).unwrap();
                let o = s.coefficients_at(om, whirl).unwrap();
                for (name, a, ours) in [
                    ("K_N_per_m", v.k_direct, o.k_direct),
                    ("k_N_per_m", v.k_cross, o.k_cross),
                    ("C_N_s_per_m", v.c_direct, o.c_direct),
                    ("c_N_s_per_m", v.c_cross, o.c_cross),
                ] {
                    let b = num(&r[name]);
                    assert!(
                        rel(a, b) < 1e-9,
                        "{} {key} {name}: {a} vs ROSS {b}",
                        case["name"]
                    );
                    assert!(
                        rel(ours, b) < 0.01,
                        "{} {key} {name}: {ours} vs ROSS {b}",
                        case["name"]
                    );
                    worst = worst.max(rel(ours, b));
                }
            }
        }
    }
    assert!(
        worst > 1e-5,
        "the density exponent should make a difference"
    );
}

/// ROSS 3.1's own labyrinth model (IdealGas) differs from Childs & Scharrer's in the
/// zeroth-order flow: an isentropic orifice with Vermes' discharge coefficient α(w/c) per
/// tooth, the cavity temperature falling isentropically (283 → 202 K through the 16-tooth
/// seal), and the carry-over factor ν = 8.52/((L − w)/c + 7.23), i.e. a velocity ratio
/// 1/√(1 − ν) = 1.40, where Childs & Scharrer use Vermes' μ2 = 2.21 for the same seal.
/// Measured: our leakage is 1.41× ROSS's (16 teeth) and 1.19× (8 teeth), the coefficients
/// differ by 2 … 88 % (docs/seals.md). With μ2 set to ROSS's carry-over (`carry_over`) the
/// leakage is within 5 % of ROSS's (measured −3.4 % and −4.0 %: the isentropic orifice and
/// temperature) and the coefficients keep ROSS's signs and lie within 20 % of its values
/// (measured ≤ 15.9 %, k of the stator seal at 15000 rpm): what remains is the cooled, denser
/// gas of ROSS's cavities and its pressure distribution (cavity pressures within 3.4 %).
#[test]
fn ross_native_model_differs_by_its_carry_over() {
    let d = fixture();
    for case in d["cases"].as_array().unwrap() {
        let mut s = seal_of(case);
        let i = &case["inputs"];
        let (l, w, c) = (
            num(&i["pitch"]),
            num(&i["tooth_width"]),
            num(&i["radial_clearance"]),
        );
        let nu = 8.52 / ((l - w) / c + 7.23);
        for pt in case["points"].as_array().unwrap() {
            let om = omega(pt);
            let r = &pt["ross"];
            s.carry_over = None;
            let ratio = s.flow(om).unwrap().leakage_kg_s / num(&r["leakage_kg_s"]);
            assert!(ratio > 1.1 && ratio < 1.5, "{ratio}");
            s.carry_over = Some(1.0 / (1.0 - nu).sqrt());
            let co = s.coefficients(om).unwrap();
            assert!(rel(co.flow.leakage_kg_s, num(&r["leakage_kg_s"])) < 0.05);
            for (a, b) in co
                .flow
                .pressures_pa
                .iter()
                .zip(r["pressures_Pa"].as_array().unwrap())
            {
                assert!(rel(*a, num(b)) < 0.04, "{a} {b}");
            }
            for (name, ours) in [
                ("K_N_per_m", co.k_direct),
                ("k_N_per_m", co.k_cross),
                ("C_N_s_per_m", co.c_direct),
                ("c_N_s_per_m", co.c_cross),
            ] {
                let b = num(&r[name]);
                assert_eq!(ours.signum(), b.signum(), "{name}");
                assert!(
                    rel(ours, b) < 0.2,
                    "{} {name}: {ours} vs ROSS {b}",
                    case["name"]
                );
            }
        }
    }
}

fn one_tooth() -> LabyrinthSeal {
    LabyrinthSeal {
        radius_m: 0.05,
        clearance_m: 0.25e-3,
        teeth: 1,
        pitch_m: 3e-3,
        tooth_height_m: 3e-3,
        teeth_on: TeethOn::Stator,
        inlet_pressure_pa: 2.0e5,
        exit_pressure_pa: 1.5e5,
        inlet_temperature_k: 300.0,
        inlet_swirl: 0.0,
        gas: Gas {
            gas_constant_j_kg_k: 287.05,
            gamma: 1.4,
            viscosity: GasViscosity::Constant {
                viscosity_pa_s: 1.85e-5,
            },
        },
        rotor_friction: WallFriction::BLASIUS,
        stator_friction: WallFriction::BLASIUS,
        carry_over: None,
    }
}

/// One tooth, no rotation: Neumann's orifice equation by hand. P0 = 2 bar, P1 = 1.5 bar,
/// T = 300 K, R = 287.05 J/(kg K), γ = 1.4, c = 0.25 mm, R = 50 mm:
/// s = (2/1.5)^{0.4/1.4} − 1 = 0.085667, μ1 = π/(π + 2 − 5s + 2s²) = 0.664475,
/// ṁ = μ1 c √((P0² − P1²)/(RT)) = 0.0748856 kg/(s m), leakage 2π(R + c/2) ṁ = 0.0235848 kg/s
/// (1e-6: the hand values' digits). No cavity: no force.
#[test]
fn one_tooth_is_neumanns_orifice() {
    let s = one_tooth();
    let co = s.coefficients(0.0).unwrap();
    assert!(rel(co.flow.flow_coefficients[0], 0.664475) < 1e-6);
    assert!(rel(co.flow.mass_flux_kg_s_m, 0.0748856) < 1e-6);
    assert!(rel(co.flow.leakage_kg_s, 0.0235848) < 1e-6);
    assert!(!co.flow.choked);
    assert_eq!(co.k_direct, 0.0);
    // the chosen tolerance of Childs' constant: 0.510 for air
    assert!((s.fliegner_coefficient() - 0.510).abs() < 1e-3);
    assert!((s.critical_ratio() - 0.528282).abs() < 1e-6);
}

/// Choking: one tooth below the critical ratio passes Fliegner's 0.510 c P0/√(RT)
/// whatever the exit pressure; a 16-tooth seal's leakage grows as the exit pressure falls
/// until the last tooth chokes, and is then independent of it (1e-12). (At the onset it
/// steps down by about 1.5 %: Neumann's equation at the critical ratio passes more than
/// Fliegner's formula; docs/seals.md.)
#[test]
fn choked_leakage_stops_growing() {
    let mut s = one_tooth();
    let mut flux = vec![];
    for pe in [1.0e5, 0.8e5, 0.5e5, 0.2e5] {
        s.exit_pressure_pa = pe;
        let f = s.flow(0.0).unwrap();
        assert!(f.choked);
        flux.push(f.mass_flux_kg_s_m);
    }
    let fl = 0.5095582377 * 0.25e-3 * 2.0e5 / (287.05f64 * 300.0).sqrt();
    for f in &flux {
        assert!(rel(*f, fl) < 1e-9, "{f} {fl}");
    }
    let d = fixture();
    let mut s = seal_of(&d["cases"][0]);
    let mut prev = 0.0;
    let mut choked_leak = None;
    for k in 0..30 {
        s.exit_pressure_pa = 200e3 - 6.5e3 * k as f64;
        let f = s.flow(800.0).unwrap();
        for t in &f.tooth_flux_kg_s_m {
            assert!(rel(*t, f.mass_flux_kg_s_m) < 1e-10, "mass conservation");
        }
        if f.choked {
            let c = *choked_leak.get_or_insert(f.leakage_kg_s);
            assert!(rel(f.leakage_kg_s, c) < 1e-12);
            assert!(s.exit_pressure_pa / f.pressures_pa[15] < s.critical_ratio());
        } else {
            assert!(choked_leak.is_none());
            assert!(f.leakage_kg_s > prev);
            prev = f.leakage_kg_s;
        }
    }
    let c = choked_leak.expect("chokes below about 35 kPa");
    assert!(c < prev && c > 0.97 * prev, "{c} {prev}");
    assert!(s.flow(800.0).unwrap().subcritical_teeth.is_empty());
    // two teeth, a large carry-over on the second and a very low exit pressure: the first
    // tooth would be sonic too, which the model does not represent: it says so
    let mut s = one_tooth();
    s.teeth = 2;
    s.carry_over = Some(4.0);
    s.exit_pressure_pa = 0.02e5;
    let f = s.flow(0.0).unwrap();
    assert!(f.choked);
    assert_eq!(f.subcritical_teeth, vec![1], "{:?}", f.pressures_pa);
}

/// Mass conservation: every tooth passes the same mass flux (1e-10 relative), unchoked
/// and choked, teeth on rotor and stator.
#[test]
fn same_leakage_through_every_tooth() {
    let d = fixture();
    for case in d["cases"].as_array().unwrap() {
        let mut s = seal_of(case);
        for pe_frac in [0.9, 0.5, 0.3, 0.1] {
            s.exit_pressure_pa = pe_frac * s.inlet_pressure_pa;
            let f = s.flow(1000.0).unwrap();
            for t in &f.tooth_flux_kg_s_m {
                assert!(
                    rel(*t, f.mass_flux_kg_s_m) < 1e-10,
                    "{t} {}",
                    f.mass_flux_kg_s_m
                );
            }
        }
    }
}

/// No rotation and no pre-swirl: nothing distinguishes forward from backward whirl, so
/// H(−ω) = conj H(ω) and the cross-coupled k and c vanish (1e-12 of K, C; measured at
/// round-off); with the rotor turning they do not.
#[test]
fn no_rotation_no_preswirl_no_cross_coupling() {
    let d = fixture();
    for case in d["cases"].as_array().unwrap() {
        let mut s = seal_of(case);
        s.inlet_swirl = 0.0;
        // a static displacement without rotation or swirl changes every tooth's clearance
        // alike: no force in the one-control-volume model
        let h0 = s.impedance(0.0, 0.0).unwrap();
        let h1 = s.impedance(0.0, 100.0).unwrap();
        assert!(h0.direct_n_m.hypot(h0.quadrature_n_m) < 1e-12 * h1.direct_n_m.abs());
        for whirl in [100.0, 1000.0] {
            let co = s.coefficients_at(0.0, whirl).unwrap();
            assert!(co.k_direct < 0.0 && co.c_direct > 0.0);
            assert!(
                co.k_cross.abs() < 1e-12 * co.k_direct.abs(),
                "{}",
                co.k_cross
            );
            assert!(
                co.c_cross.abs() < 1e-12 * co.c_direct.abs(),
                "{}",
                co.c_cross
            );
            let hf = s.impedance(0.0, whirl).unwrap();
            let hb = s.impedance(0.0, -whirl).unwrap();
            assert!(
                (hf.direct_n_m - hb.direct_n_m).abs() < 1e-12 * hf.direct_n_m.abs(),
                "{hf:?} {hb:?}"
            );
            assert!((hf.quadrature_n_m + hb.quadrature_n_m).abs() < 1e-9 * hf.direct_n_m.abs());
        }
        // swirl from the rotor only: forward cross-coupling for teeth on the stator
        let co = s.coefficients(1000.0).unwrap();
        assert!(co.k_cross.abs() > 1e-3 * co.k_direct.abs());
    }
}

/// Sutherland's law at its reference and for air at 300 K: White's 1.846e-5 Pa s (4
/// digits as tabulated).
#[test]
fn sutherland_viscosity() {
    let v = Gas::AIR.viscosity;
    assert!(rel(v.at(273.15), 1.716e-5) < 1e-12);
    assert!(rel(v.at(300.0), 1.846e-5) < 5e-4);
}

fn lab_file(extra: &str, drop: &[&str]) -> String {
    let base = [
        ("type", "\"labyrinth\""),
        ("diameter", "\"145 mm\""),
        ("clearance", "\"0.3 mm\""),
        ("teeth", "16"),
        ("pitch", "\"3.175 mm\""),
        ("tooth_height", "\"3.175 mm\""),
        ("teeth_on", "\"rotor\""),
        ("inlet_pressure", "\"308 kPa\""),
        ("exit_pressure", "\"94.3 kPa\""),
        ("inlet_temperature", "\"283.15 K\""),
        ("gas", "\"air\""),
    ];
    let mut s = String::new();
    for (k, v) in base {
        if !drop.contains(&k) && !extra.contains(&format!("{k} =")) {
            s.push_str(&format!("{k} = {v}\n"));
        }
    }
    s + extra
}

/// Bad input: each error names the field (and the file).
#[test]
fn bad_input_names_the_field() {
    use rotorlab_bearings::file::parse;
    assert!(parse(&lab_file("", &[]), "lab.toml").is_ok());
    for (extra, field) in [
        ("teeth = 0\n", "teeth"),
        ("teeth = -2\n", "teeth"),
        ("teeth = 201\n", "teeth"),
        ("pitch = \"0 mm\"\n", "pitch"),
        ("pitch = \"-3 mm\"\n", "pitch"),
        ("tooth_height = \"0 mm\"\n", "tooth_height"),
        ("clearance = \"0 mm\"\n", "clearance"),
        ("clearance = \"-0.1 mm\"\n", "clearance"),
        ("exit_pressure = \"308 kPa\"\n", "inlet_pressure"),
        ("exit_pressure = \"400 kPa\"\n", "inlet_pressure"),
        ("exit_pressure = \"0 kPa\"\n", "exit_pressure"),
        ("inlet_temperature = \"-10 K\"\n", "inlet_temperature"),
        ("inlet_temperature = \"-300 degC\"\n", "inlet_temperature"),
        ("gas = \"xenon\"\n", "gas"),
        (
            "gas = { gamma = 1.4, viscosity = \"1.8e-5 Pa*s\" }\n",
            "gas.gas_constant",
        ),
        (
            "gas = { gas_constant = 287, gamma = 0.9, viscosity = \"1.8e-5 Pa*s\" }\n",
            "gas.gamma",
        ),
        (
            "gas = { gas_constant = -287, gamma = 1.4, viscosity = \"1.8e-5 Pa*s\" }\n",
            "gas.gas_constant",
        ),
        (
            "gas = { gas_constant = 287, gamma = 1.4 }\n",
            "gas.viscosity",
        ),
        (
            "gas = { gas_constant = 287, gamma = 1.4, viscosity = \"0 Pa*s\" }\n",
            "gas.viscosity",
        ),
        ("teeth_on = \"both\"\n", "teeth_on"),
        ("inlet_swirl = 3.0\n", "inlet_swirl"),
        ("friction = { n = 0.0 }\n", "friction.rotor.n"),
        ("carry_over = 0.5\n", "carry_over"),
    ] {
        let e = parse(&lab_file(extra, &[]), "lab.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains(&format!("lab.toml: {field}")), "{extra}: {e}");
    }
    // unknown gas parameters are refused by name
    let e = parse(
        &lab_file(
            "gas = { gas_constant = 287, gamma = 1.4, viscosity = \"1.8e-5 Pa*s\", cp = 1005 }\n",
            &[],
        ),
        "lab.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("lab.toml"), "{e}");
    let e = parse(&lab_file("", &["teeth"]), "lab.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("teeth"), "{e}");
}

/// The rotor model's table of a labyrinth file (`table_for_rotor_whirl`) reproduces the
/// impedances H(Ω, ±ω) at the tabulated points to 1e-9 of |H|, has no added mass, and at
/// ω = Ω equals the synchronous K and C of the operating point (1e-9).
#[test]
fn whirl_table_reproduces_the_impedance() {
    use num_complex::Complex64 as C;
    use rotorlab_bearings::file::{BearingDef, load};
    let path = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/bearings/labyrinth_ross_rotor_teeth.toml"
    ));
    let BearingDef::Labyrinth { seal, .. } = load(&path).unwrap() else {
        panic!("not a labyrinth")
    };
    let speeds = [600.0, 1200.0];
    let whirl = [0.0, 300.0, 600.0, 1200.0, 2400.0];
    let t =
        rotorlab_bearings::table_for_rotor_whirl(&path, 1.0, 0.0, &speeds, Some(&whirl)).unwrap();
    assert!(t.is_frequency_dependent() && !t.is_speed_independent());
    for om in speeds {
        for w in whirl {
            let (co, ex) = t.at_whirl(om, w).unwrap();
            assert!(!ex);
            assert!(co.m.iter().flatten().all(|v| *v == 0.0));
            let z = |i: usize, j: usize| C::new(co.k[i][j], w * co.c[i][j]);
            let hf = z(0, 0) - C::i() * z(0, 1);
            let hb = (z(0, 0) + C::i() * z(0, 1)).conj();
            for (h, wh) in [(hf, w), (hb, -w)] {
                let r = seal.impedance(om, wh).unwrap();
                let want = C::new(r.direct_n_m, r.quadrature_n_m);
                assert!(
                    (h - want).norm() <= 1e-9 * want.norm(),
                    "{om} {wh}: {h} {want}"
                );
            }
            if w == om {
                let op = seal.operating_point(om).unwrap();
                for i in 0..2 {
                    for j in 0..2 {
                        assert!((co.k[i][j] - op.k[i][j]).abs() <= 1e-9 * op.k[0][0].abs());
                        assert!((co.c[i][j] - op.c[i][j]).abs() <= 1e-9 * op.c[0][0].abs());
                    }
                }
            }
        }
    }
}

/// The synchronous constants describe the impedance only near ω = Ω: over 0 … 2Ω they miss
/// a large part of it (gas labyrinths are strongly frequency dependent; ROSS's own K at
/// half-synchronous whirl is 0.25 … 0.55 of the synchronous one for these seals), which the
/// operating point reports as `impedance_fit_residual` (above 5 %; it exceeds 1 for the
/// 16-tooth seal at 8000 rpm, whose forward impedance nearly vanishes at ω = Ω). At ω = Ω the constants give the
/// forward impedance's direct and quadrature parts up to the cross terms they share with
/// the backward one: checked against H(Ω) and H(−Ω) (1e-9).
#[test]
fn synchronous_constants_and_their_residual() {
    let d = fixture();
    for case in d["cases"].as_array().unwrap() {
        let s = seal_of(case);
        for pt in case["points"].as_array().unwrap() {
            let om = omega(pt);
            let half = &pt["ross_first_order_on_neumann"]["half_synchronous"];
            let sync = &pt["ross_first_order_on_neumann"]["synchronous"];
            assert!(num(&half["K_N_per_m"]).abs() < 0.8 * num(&sync["K_N_per_m"]).abs());
            let op = s.operating_point(om).unwrap();
            let r = op.impedance_fit_residual.unwrap();
            assert!(r.is_finite() && r > 0.05, "{r}");
            let hf = s.impedance(om, om).unwrap();
            let hb = s.impedance(om, -om).unwrap();
            let (k, kc, c, cc) = (op.k[0][0], op.k[0][1], op.c[0][0], op.c[0][1]);
            let scale = hf.direct_n_m.hypot(hf.quadrature_n_m);
            // H(Ω) = K + cΩ + i(−k + CΩ) and H(−Ω) = K − cΩ + i(−k − CΩ) for the synchronous
            // constants: their mean and half-difference give K, k, C, c exactly
            assert!(((hf.direct_n_m + hb.direct_n_m) / 2.0 - k).abs() < 1e-9 * scale);
            assert!(((hf.direct_n_m - hb.direct_n_m) / (2.0 * om) - cc).abs() < 1e-9 * scale / om);
            assert!(((hf.quadrature_n_m + hb.quadrature_n_m) / 2.0 + kc).abs() < 1e-9 * scale);
            assert!(
                ((hf.quadrature_n_m - hb.quadrature_n_m) / (2.0 * om) - c).abs()
                    < 1e-9 * scale / om
            );
        }
    }
}

/// QA (L7): a misspelt gas key was reported as "data did not match any variant of untagged
/// enum RawGas", and `inlet_temperature = "-300 degC"` as "-26.850000000000023 K". Now the
/// unknown key is named (and the keys expected), and the temperature is given in the user's
/// units with the kelvin value rounded.
#[test]
fn messages_name_the_key_and_the_users_units() {
    use rotorlab_bearings::file::parse;
    let e = parse(
        &lab_file(
            "gas = { gas_constant = 287, gama = 1.4, viscosity = \"1.8e-5 Pa*s\" }\n",
            &[],
        ),
        "lab.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("lab.toml: gas: unknown field `gama`") && e.contains("`gamma`"),
        "{e}"
    );
    let e = parse(
        &lab_file("inlet_temperature = \"-300 degC\"\n", &[]),
        "lab.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("inlet_temperature: -300 degC (-26.85 K) is at or below absolute zero"),
        "{e}"
    );
}
