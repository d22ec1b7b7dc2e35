//! Rotor-level checks against closed forms: the Jeffcott rotor, modal damping of the free–free
//! rotor, mode tracking through a crossing and a veering pair, and the errors bad input gives.

mod common;
use common::*;
use rotorlab_core::eigen::Category;
use rotorlab_lateral::analysis::campbell::{CampbellOptions, campbell};
use rotorlab_lateral::analysis::modal::{ModalOptions, modal};
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::native::parse;

fn jeffcott(k_bearing: &str) -> String {
    format!(
        r#"
name = "Jeffcott"
[elements]
beam = "euler-bernoulli"
rotary_inertia = false
[[materials]]
name = "massless"
E = "211 GPa"
nu = 0.3
density = "1e-9 kg/m^3"
[[shaft]]
length = "0.8 m"
od = "20 mm"
material = "massless"
elements = 2
[[disks]]
z = "0.4 m"
mass = "10 kg"
[[bearings]]
z = "0 m"
k = "{k_bearing}"
[[bearings]]
z = "0.8 m"
k = "{k_bearing}"
"#
    )
}

/// Jeffcott rotor: massless shaft, central disk of mass m. On rigid supports ω = √(k_s/m) with
/// k_s = 48EI/L³; on flexible supports k_b each, 1/k = 1/k_s + 1/(2k_b).
#[test]
fn jeffcott_rigid_and_flexible_supports() {
    let e = 211e9;
    let i = std::f64::consts::PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * e * i / 0.8f64.powi(3);
    for (kb, keq) in [
        (1e13, 1.0 / (1.0 / ks + 1.0 / 2e13)),
        (1e5, 1.0 / (1.0 / ks + 1.0 / 2e5)),
    ] {
        let model = parse(&jeffcott(&format!("{kb} N/m")), "jeffcott.toml").unwrap();
        let r = modal(
            &model,
            0.0,
            &ModalOptions {
                n_modes: 2,
                ..Default::default()
            },
        )
        .unwrap();
        let want = (keq / 10.0).sqrt();
        assert!(
            rel(r.modes[0].damped_frequency_rad_s, want) < 1e-8,
            "{} vs {want}",
            r.modes[0].damped_frequency_rad_s
        );
        assert!(rel(r.modes[1].damped_frequency_rad_s, want) < 1e-8);
        assert_eq!(r.modes[0].category, Category::ZeroDamped);
    }
}

/// Modal damping of the free–free rotor: every elastic mode of the (bearing-less, non-rotating)
/// rotor gets exactly the ratio asked for; the rigid-body modes stay undamped.
#[test]
fn rotor_modal_damping_recovers_the_ratio() {
    let text = r#"
[[shaft]]
length = "1.2 m"
od = "60 mm"
material = "steel"
elements = 12
[[disks]]
z = "0.4 m"
mass = "15 kg"
ip = "0.1 kg*m^2"
it = "0.05 kg*m^2"
[damping]
modal = 0.02
"#;
    let model = parse(text, "free.toml").unwrap();
    let r = modal(
        &model,
        0.0,
        &ModalOptions {
            n_modes: 16,
            method: Default::default(),
            undamped: false,
        },
    )
    .unwrap();
    let elastic: Vec<_> = r
        .modes
        .iter()
        .filter(|m| m.category != Category::RigidBody)
        .collect();
    assert!(elastic.len() >= 8);
    for m in &elastic {
        assert!(
            (m.damping_ratio.unwrap() - 0.02).abs() < 1e-8,
            "mode {}: ζ = {:?}",
            m.mode,
            m.damping_ratio
        );
    }
    assert!(r.modes.iter().any(|m| m.category == Category::RigidBody));
    // a list applies per elastic mode pair (both bending planes), in ascending frequency
    let listed = text.replace("modal = 0.02", "modal = [0.01, 0.03, 0.05]");
    let model = parse(&listed, "free.toml").unwrap();
    let r = modal(
        &model,
        0.0,
        &ModalOptions {
            n_modes: 16,
            method: Default::default(),
            undamped: false,
        },
    )
    .unwrap();
    let z: Vec<f64> = r
        .modes
        .iter()
        .filter(|m| m.category != Category::RigidBody)
        .map(|m| m.damping_ratio.unwrap())
        .collect();
    for (i, want) in [0.01, 0.01, 0.03, 0.03, 0.05, 0.05, 0.05, 0.05]
        .iter()
        .enumerate()
    {
        assert!(
            (z[i] - want).abs() < 1e-8,
            "elastic mode {}: ζ = {} (want {want})",
            i + 1,
            z[i]
        );
    }
}

const OVERHUNG: &str = r#"
name = "overhung"
[[shaft]]
length = "1.0 m"
od = "50 mm"
material = "steel"
elements = 20
[[disks]]
z = "1.0 m"
mass = "20 kg"
ip = "0.8 kg*m^2"
it = "0.4 kg*m^2"
[[bearings]]
z = "0 m"
k = "50 MN/m"
[[bearings]]
z = "0.6 m"
k = "50 MN/m"
"#;

/// Overhung rotor between 3000 and 9000 rpm: its second forward mode rises through a backward
/// mode (uncoupled in an axisymmetric rotor: a true crossing) and through a forward mode
/// (coupled: a veering pair). Tracking by MAC keeps each line on its mode: the crossing lines
/// swap order with MAC ≈ 1 at every step, the veering lines never cross.
#[test]
fn tracking_through_a_crossing_and_a_veering_pair() {
    let model = parse(OVERHUNG, "overhung.toml").unwrap();
    let rpm = std::f64::consts::PI / 30.0;
    let speeds: Vec<f64> = (0..=300)
        .map(|i| (3000.0 + 20.0 * i as f64) * rpm)
        .collect();
    let c = campbell(
        &model,
        &speeds,
        &CampbellOptions {
            n_modes: 6,
            orders: vec![],
            ..Default::default()
        },
    )
    .unwrap();
    let near = |f: f64, w: Whirl| {
        c.modes
            .iter()
            .find(|l| (l.damped_frequency_hz[0] - f).abs() < 5.0 && l.whirl == Some(w))
            .unwrap_or_else(|| panic!("no {w:?} line near {f} Hz"))
    };
    let f2 = near(225.2, Whirl::Forward);
    let b3 = near(283.9, Whirl::Backward);
    let f3 = near(284.1, Whirl::Forward);
    let min_mac = |l: &rotorlab_lateral::analysis::campbell::Line| {
        l.mac.iter().flatten().copied().fold(1.0, f64::min)
    };
    // crossing: order swaps, shapes unchanged
    let d0 = f2.damped_frequency_hz[0] - b3.damped_frequency_hz[0];
    let d1 = f2.damped_frequency_hz[300] - b3.damped_frequency_hz[300];
    assert!(
        d0 < 0.0 && d1 > 0.0,
        "the forward mode must cross the backward one: {d0} → {d1}"
    );
    assert!(min_mac(b3) > 0.999 && min_mac(f2) > 0.99);
    // at the crossing a frequency-sorted tracker would jump to the other mode: their shapes
    // are orthogonal there
    let s = (0..300)
        .find(|&s| {
            (f2.damped_frequency_hz[s] - b3.damped_frequency_hz[s]).signum()
                != (f2.damped_frequency_hz[s + 1] - b3.damped_frequency_hz[s + 1]).signum()
        })
        .unwrap();
    assert!(s > 0);
    // veering: the two forward lines never cross and stay apart
    let gaps: Vec<f64> = (0..=300)
        .map(|s| f3.damped_frequency_hz[s] - f2.damped_frequency_hz[s])
        .collect();
    assert!(
        gaps.iter().all(|g| *g > 0.0),
        "veering lines must not cross"
    );
    let min_gap = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(min_gap > 0.1, "veering gap {min_gap} Hz");
    assert!(
        min_mac(f3) > 0.95,
        "continuity through the veering: {}",
        min_mac(f3)
    );
    // the veering exchanges the shapes: the upper line ends with the rising (disk-dominated)
    // mode, the lower one levels off near 284 Hz
    assert!(
        f3.damped_frequency_hz[300] > 330.0 && (f2.damped_frequency_hz[300] - 284.3).abs() < 1.0
    );
}

fn err(text: &str) -> String {
    parse(text, "bad.toml").unwrap_err().to_string()
}

const GOOD_SHAFT: &str = "[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\n";

#[test]
fn bad_input_gives_clear_errors() {
    // negative and zero length
    let e = err("[[shaft]]\nlength = \"-1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\n");
    assert!(
        e.contains("bad.toml: shaft[0].length") && e.contains("> 0") && e.contains("-1"),
        "{e}"
    );
    let e = err("[[shaft]]\nlength = 0\nod = \"50 mm\"\nmaterial = \"steel\"\n");
    assert!(e.contains("shaft[0].length"), "{e}");
    // outer diameter not above inner
    let e =
        err("[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nid = \"50 mm\"\nmaterial = \"steel\"\n");
    assert!(
        e.contains("shaft[0].od") && e.contains("larger than the inner"),
        "{e}"
    );
    // unknown material
    let e = err("[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"unobtainium\"\n");
    assert!(
        e.contains("unknown material 'unobtainium'") && e.contains("steel"),
        "{e}"
    );
    // a JSON array is not a model (QA: it was parsed as TOML, "unclosed table")
    let e = parse("[1, 2, 3]", "m.json").unwrap_err().to_string();
    assert!(e.contains("JSON but not an object"), "{e}");
    // a disk beyond any machine (a unit slip; fuzzing: 1e30 kg took minutes and gave 0 Hz)
    let e = err(&format!(
        "{GOOD_SHAFT}[[disks]]\nz = \"0.5 m\"\nmass = \"1e30 kg\"\n"
    ));
    assert!(
        e.contains("disks[0].mass") && e.contains("above 1e7"),
        "{e}"
    );
    let e = err(&format!(
        "{GOOD_SHAFT}[[disks]]\nz = \"0.5 m\"\nmass = \"8 kg\"\nit = \"1e30 kg*m^2\"\n"
    ));
    assert!(e.contains("disks[0].it"), "{e}");
    let e = err(&format!(
        "{GOOD_SHAFT}[[disks]]\nz = \"0.5 m\"\nod = \"380 mm\"\nwidth = \"1e30 mm\"\nmaterial = \"steel\"\n"
    ));
    assert!(e.contains("disks[0].width"), "{e}");
    // a material beyond any (fuzzing: E = 1e30 GPa ran for 20 s and gave mode jumps)
    let e = err(
        "[[materials]]\nname = \"x\"\nE = \"1e30 GPa\"\nnu = 0.3\ndensity = \"7800 kg/m^3\"\n[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"x\"\n",
    );
    assert!(
        e.contains("materials[0].E") && e.contains("above 1e18 Pa"),
        "{e}"
    );
    let e = err(
        "[[materials]]\nname = \"x\"\nE = \"200 GPa\"\nnu = 0.3\ndensity = \"7800 t/m^3\"\n[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"x\"\n",
    );
    assert!(e.contains("materials[0].density"), "{e}");
    // a 300 t generator rotor's worth on one disk is accepted
    assert!(
        parse(
            &format!("{GOOD_SHAFT}[[disks]]\nz = \"0.5 m\"\nmass = \"300 t\"\n"),
            "ok.toml"
        )
        .is_ok()
    );
    // bearing on a node that does not exist
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nnode = 70\nk = \"1 MN/m\"\n"
    ));
    assert!(
        e.contains("bearings[0].node")
            && e.contains("node 70 does not exist")
            && e.contains("0 to 20"),
        "{e}"
    );
    // bearing outside the shaft by position
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"1.5 m\"\nk = \"1 MN/m\"\n"
    ));
    assert!(
        e.contains("bearings[0].z") && e.contains("outside the shaft"),
        "{e}"
    );
    // non-increasing speed table
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\n[bearings.table]\nspeeds = [\"0 rpm\", \"2000 rpm\", \"1000 rpm\"]\nk = [1e6, 2e6, 3e6]\n"
    ));
    assert!(
        e.contains("bearings[0].table") && e.contains("strictly increasing"),
        "{e}"
    );
    // a speed without unit is ambiguous
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\n[bearings.table]\nspeeds = [0, 1000]\nk = [1e6, 2e6]\n"
    ));
    assert!(
        e.contains("speeds[0]") && e.contains("no unit") && e.contains("rpm"),
        "{e}"
    );
    let e = err(&format!("{GOOD_SHAFT}[analysis]\nspeed = 3000\n"));
    assert!(e.contains("analysis.speed") && e.contains("no unit"), "{e}");
    // wrong dimension
    let e = err("[[shaft]]\nlength = \"1 rpm\"\nod = \"50 mm\"\nmaterial = \"steel\"\n");
    assert!(
        e.contains("shaft[0].length") && e.contains("not a length"),
        "{e}"
    );
    // NaN
    let e = err("[[shaft]]\nlength = nan\nod = \"50 mm\"\nmaterial = \"steel\"\n");
    assert!(
        e.contains("shaft[0].length") && e.contains("not a finite number"),
        "{e}"
    );
    let e = err(&format!("{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\nk = nan\n"));
    assert!(e.contains("bearings[0].k"), "{e}");
    // column length mismatch
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\n[bearings.table]\nspeeds = [\"0 rpm\", \"1000 rpm\"]\nk = [1e6]\n"
    ));
    assert!(
        e.contains("table.k") && e.contains("1 values for 2 speeds"),
        "{e}"
    );
    // unknown field (typo)
    let e = err("[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterail = \"steel\"\n");
    assert!(e.contains("materail"), "{e}");
    // not a model at all
    let e = err("this is not toml [");
    assert!(
        e.contains("bad.toml") && e.contains("not a valid model file"),
        "{e}"
    );
    // another rotorlab input given as a rotor model: the error names the command that reads it
    for (example, says) in [
        ("examples/linear_2dof.toml", "rotorlab linear"),
        (
            "examples/bearings/plain_two_axial_groove.toml",
            "rotorlab bearing",
        ),
        ("examples/torsion/wind_tunnel_fan.toml", "rotorlab torsion"),
        ("examples/balancing/goodman.toml", "rotorlab balance"),
        ("examples/diagnose/pump_train.toml", "rotorlab diagnose"),
        ("examples/signal/trend/trend.toml", "rotorlab signal trend"),
    ] {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../..")
                .join(example),
        )
        .unwrap();
        let e = parse(&text, example).unwrap_err().to_string();
        assert!(
            e.contains("not a valid model file") && e.contains(says),
            "{example}: {e}"
        );
    }
    // a support that nothing sits on
    let e = err(&format!(
        "{GOOD_SHAFT}[[supports]]\nname = \"ped\"\nmass = \"10 kg\"\nk = \"1 MN/m\"\n"
    ));
    assert!(
        e.contains("supports[0]") && e.contains("carries no bearing"),
        "{e}"
    );
    // a bearing on an unknown support
    let e = err(&format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\nk = \"1 MN/m\"\nsupport = \"nowhere\"\n"
    ));
    assert!(
        e.contains("bearings[0].support") && e.contains("'nowhere' does not exist"),
        "{e}"
    );
}

/// A free–free rotor (no bearings): four rigid-body modes (two translations, two rotations),
/// whatever the number of modes asked for and whichever solver, then the elastic pairs, with
/// accurate roots and vectors.
#[test]
fn free_free_rotor_rigid_body_modes() {
    use rotorlab_lateral::analysis::solve::Method;
    let text =
        "[[shaft]]\nlength = \"1.2 m\"\nod = \"60 mm\"\nmaterial = \"steel\"\nelements = 30\n";
    let model = parse(text, "free.toml").unwrap();
    let mut first_elastic = vec![];
    for method in [Method::Dense, Method::ShiftInvert] {
        for n in [6, 12] {
            let r = modal(
                &model,
                0.0,
                &ModalOptions {
                    n_modes: n,
                    method,
                    undamped: false,
                },
            )
            .unwrap();
            assert_eq!(r.modes.len(), n);
            let cats: Vec<Category> = r.modes.iter().map(|m| m.category).collect();
            assert!(
                cats[..4].iter().all(|c| *c == Category::RigidBody),
                "{method:?} {n}: {cats:?}"
            );
            assert!(
                cats[4..].iter().all(|c| *c == Category::ZeroDamped),
                "{method:?} {n}: {cats:?}"
            );
            if let Some(be) = r.backward_error {
                assert!(be < 1e-10, "backward error {be}");
            }
            assert!(r.warnings.iter().all(|w| w.code != "inaccurate_roots"));
            first_elastic.push(r.modes[4].damped_frequency_hz);
        }
    }
    for f in &first_elastic {
        assert!(rel(*f, first_elastic[0]) < 1e-9);
    }
    // free–free Euler beam (β₁L)² = 22.373: 192.8 Hz; shear and rotary inertia lower the
    // Timoshenko shaft (L/D = 20) by 0.7 %
    let e = 211e9;
    let d: f64 = 0.06;
    let i = std::f64::consts::PI * d.powi(4) / 64.0;
    let a = std::f64::consts::PI * d * d / 4.0;
    let eb = 22.373 / (1.2f64 * 1.2) * (e * i / (7810.0 * a)).sqrt() / (2.0 * std::f64::consts::PI);
    assert!(
        first_elastic[0] < eb && rel(first_elastic[0], eb) < 1e-2,
        "{} vs Euler–Bernoulli {eb}",
        first_elastic[0]
    );
}

/// Values that could make the mesher loop or the analyses meaningless are refused up front.
#[test]
fn invalid_settings_are_refused() {
    let e = err(&format!(
        "[mesh]\nmax_element_length = \"0 m\"\n{GOOD_SHAFT}"
    ));
    assert!(
        e.contains("mesh.max_element_length") && e.contains("> 0"),
        "{e}"
    );
    let e = err(&format!("{GOOD_SHAFT}[analysis]\nmodes = 0\n"));
    assert!(e.contains("analysis.modes"), "{e}");
    let e = err(&format!("{GOOD_SHAFT}[analysis]\norders = [1, -2]\n"));
    assert!(e.contains("analysis.orders") && e.contains("-2"), "{e}");
    let e = err(&format!(
        "{GOOD_SHAFT}[damping]\nrayleigh = {{ zeta = -0.01, f1 = \"10 Hz\", f2 = \"100 Hz\" }}\n"
    ));
    assert!(e.contains("damping.rayleigh.zeta"), "{e}");
}

/// Speed lists for sweeps must increase; negative speeds are refused.
#[test]
fn bad_speed_lists() {
    let model = parse(&jeffcott("1e7 N/m"), "j.toml").unwrap();
    let e = campbell(&model, &[0.0, 100.0, 50.0], &CampbellOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("strictly increasing"), "{e}");
    let e = campbell(&model, &[-10.0, 100.0], &CampbellOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("-10"), "{e}");
}

/// Degenerate pairs with the sparse solver. An isotropic rotor without gyroscopic coupling has
/// every mode as an x/y pair of equal eigenvalues, and a free–free shaft has them at rest. A
/// single-vector Krylov space holds only one member of each pair, so the shift-invert solver
/// used to return one member and fill the set with the next mode; the Campbell lines then
/// jumped between modes and invented critical speeds (5200 rpm at 437 Hz). With the band
/// Arnoldi and eigenspace tracking, shift-invert must reproduce the dense QZ solution at every
/// speed, the two members of a pair must be equal (x/y symmetry), the one 1X critical speed of
/// the pair must be found twice and have no defined whirl.
#[test]
fn degenerate_pairs_with_the_shift_invert_solver() {
    use rotorlab_lateral::analysis::solve::Method;
    let sym = "[elements]\ngyroscopic = false\n[[shaft]]\nlength = \"1 m\"\nod = \"80 mm\"\nmaterial = \"steel\"\n\
               [[disks]]\nz = \"0.5 m\"\nmass = \"80 kg\"\nip = \"0 kg*m^2\"\nit = \"0 kg*m^2\"\n\
               [[bearings]]\nz = \"0.1 m\"\nk = \"50 MN/m\"\nc = \"5 kN*s/m\"\n[[bearings]]\nz = \"0.9 m\"\nk = \"50 MN/m\"\nc = \"5 kN*s/m\"\n";
    let free =
        "[[shaft]]\nlength = \"1.2 m\"\nod = \"60 mm\"\nmaterial = \"steel\"\nelements = 30\n";
    let rpm = std::f64::consts::PI / 30.0;
    for (text, top, degenerate_everywhere) in [(sym, 8000.0, true), (free, 10000.0, false)] {
        let model = parse(text, "pair.toml").unwrap();
        let speeds: Vec<f64> = (0..=40).map(|i| i as f64 * top / 40.0 * rpm).collect();
        let run = |method| {
            campbell(
                &model,
                &speeds,
                &CampbellOptions {
                    n_modes: 4,
                    method,
                    ..Default::default()
                },
            )
            .unwrap()
        };
        let (si, de) = (run(Method::ShiftInvert), run(Method::Dense));
        assert_eq!(si.method, Method::ShiftInvert);
        for (a, b) in si.modes.iter().zip(&de.modes) {
            for s in 0..speeds.len() {
                let (fa, fb) = (a.damped_frequency_hz[s], b.damped_frequency_hz[s]);
                assert!(
                    rel(fa, fb) < 1e-8,
                    "mode {} at {s}: {fa} vs {fb} Hz",
                    a.mode
                );
            }
        }
        // the members of each pair are equal (to the solver tolerance) at rest, and for the
        // isotropic rotor without gyroscopics at every speed
        for l in [0, 2] {
            let (a, b) = (&si.modes[l], &si.modes[l + 1]);
            let n = if degenerate_everywhere {
                speeds.len()
            } else {
                1
            };
            for s in 0..n {
                assert!(rel(a.damped_frequency_hz[s], b.damped_frequency_hz[s]) < 1e-9);
            }
        }
        if degenerate_everywhere {
            assert_eq!(si.critical_speeds.len(), 2, "{:?}", si.critical_speeds);
            for c in &si.critical_speeds {
                assert!(rel(c.speed_rpm, de.critical_speeds[0].speed_rpm) < 1e-7);
                assert!(rel(c.frequency_hz * 60.0, c.speed_rpm) < 1e-7);
                assert_eq!(c.whirl, None, "a degenerate pair has no defined whirl");
            }
        } else {
            // free–free shaft: gyroscopics split each pair into backward and forward whirl
            assert_eq!(si.modes[0].whirl, Some(Whirl::Backward));
            assert_eq!(si.modes[1].whirl, Some(Whirl::Forward));
        }
    }
}

/// An absurd mesh is an input error, found before anything is allocated (QA: "1 nm" on a 1 m
/// shaft asked for 40 GB and aborted). The count is ceil(L / L_max) (docs/model-format.md): 1 m
/// at 10 µm is exactly the limit of 100 000 elements and builds; one element more over two
/// sections is refused, and so are 1e9 elements from "1 nm" and `elements = usize::MAX`.
#[test]
fn absurd_meshes_are_refused_before_allocating() {
    use rotorlab_lateral::native::MAX_SHAFT_ELEMENTS;
    assert_eq!(MAX_SHAFT_ELEMENTS, 100_000);
    let m = parse(
        "[mesh]\nmax_element_length = \"10 um\"\n[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\n",
        "fine.toml",
    )
    .unwrap();
    assert_eq!(m.elements.len(), 100_000);
    let e = err(
        "[mesh]\nmax_element_length = \"1 nm\"\n[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\n",
    );
    assert!(
        e.contains("bad.toml: mesh.max_element_length")
            && e.contains("1.000e9 elements")
            && e.contains("at most 100000"),
        "{e}"
    );
    let e = err(&format!(
        "{GOOD_SHAFT}[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nelements = {}\n",
        usize::MAX
    ));
    assert!(
        e.contains("shaft[1].elements") && e.contains(&usize::MAX.to_string()),
        "{e}"
    );
    // 50 000 + 50 001: the second section is named, with the count before it
    let e = err(
        "[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nelements = 50000\n[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nelements = 50001\n",
    );
    assert!(
        e.contains("shaft[1].elements") && e.contains("with 50000 in the sections before"),
        "{e}"
    );
    let e = err(
        "[[shaft]]\nlength = \"1 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nmax_element_length = \"1e-300 m\"\n",
    );
    assert!(e.contains("shaft[0].max_element_length"), "{e}");
}

/// A rigid rotor on negative springs (static divergence). A disk of mass m, I_t, I_p at the
/// middle of a massless, nearly rigid shaft on two bearings k < 0 at ±l: in each plane the
/// translation has λ = ±√(−2k/m) and the tilt λ = ±√(−2kl²/I_t), real (closed form); spinning
/// at Ω the tilt roots become λ = ±√(−2kl²/I_t − (I_pΩ/2I_t)²) ± i I_pΩ/(2I_t) (a diverging
/// motion that precesses slowly, hence `negatively_damped` with ζ near −1), the translation
/// stays real. Checked to 1e-5 relative (the shaft, 1e6 times stiffer than
/// |2k| in bending, changes the rates by ~4e-7; the density 1e-9 kg/m³ by nothing
/// measurable). The undamped problem must list the ω² < 0 modes as growth rates, not as
/// natural frequencies (QA: they were printed as 372 Hz "natural frequencies").
#[test]
fn rigid_rotor_on_negative_springs_diverges() {
    let (m, it, ip, k, l): (f64, f64, f64, f64, f64) = (100.0, 5.0, 8.0, -1e5, 0.5);
    let text = format!(
        r#"
[elements]
beam = "euler-bernoulli"
[[materials]]
name = "rigid"
E = "1e15 Pa"
nu = 0.3
density = "1e-9 kg/m^3"
[[shaft]]
length = "1 m"
od = "100 mm"
material = "rigid"
elements = 2
[[disks]]
z = "0.5 m"
mass = "{m} kg"
ip = "{ip} kg*m^2"
it = "{it} kg*m^2"
[[bearings]]
z = "0 m"
k = "{k} N/m"
[[bearings]]
z = "1 m"
k = "{k} N/m"
"#
    );
    let model = parse(&text, "neg.toml").unwrap();
    let a_t = (-2.0 * k / m).sqrt(); // 44.72 1/s
    let a_c = (-2.0 * k * l * l / it).sqrt(); // 100 1/s
    let close = |x: f64, want: f64| (x - want).abs() <= 1e-5 * want.abs().max(1.0);
    // the near-massless shaft DOFs have roots ~5e9 1/s: a case for the dense solver, which
    // gives all roots; the shift-invert solver is checked on a real shaft below
    for method in [rotorlab_lateral::analysis::solve::Method::Dense] {
        let opts = ModalOptions {
            n_modes: 8,
            method,
            undamped: true,
        };
        let r = modal(&model, 0.0, &opts).unwrap();
        // 8 real roots ±a_t, ±a_c in two planes: 4 diverging, 4 decaying
        let mut up: Vec<f64> = r
            .modes
            .iter()
            .filter(|x| x.category == Category::NonOscillatoryUnstable)
            .map(|x| x.eigenvalue[0])
            .collect();
        up.sort_by(f64::total_cmp);
        assert_eq!(
            up.len(),
            4,
            "{method:?}: {:?}",
            r.modes.iter().map(|x| x.eigenvalue).collect::<Vec<_>>()
        );
        for (x, want) in up.iter().zip([a_t, a_t, a_c, a_c]) {
            assert!(close(*x, want), "{method:?}: {x} vs {want}");
        }
        let n_down = r
            .modes
            .iter()
            .filter(|x| {
                x.category == Category::Overdamped
                    && (close(-x.eigenvalue[0], a_t) || close(-x.eigenvalue[0], a_c))
            })
            .count();
        assert_eq!(n_down, 4, "{method:?}");
        let div = r.undamped_divergence_rates_1_s.clone().unwrap();
        assert_eq!(div.len(), 4, "{method:?}: {div:?}");
        for (x, want) in div.iter().zip([a_t, a_t, a_c, a_c]) {
            assert!(close(*x, want), "{method:?}: {x} vs {want}");
        }
        let und = r.undamped_natural_frequencies_hz.clone().unwrap();
        assert!(
            und.iter().all(|f| *f > 1e3),
            "{method:?}: no ω² < 0 mode among the natural frequencies: {und:?}"
        );
        assert!(r.warnings.iter().any(|w| w.code == "static_divergence"));
    }
    // spinning: the tilt roots precess at I_p Ω / (2 I_t)
    let w = 100.0;
    let r = modal(
        &model,
        w,
        &ModalOptions {
            n_modes: 24,
            method: rotorlab_lateral::analysis::solve::Method::Dense,
            undamped: false,
        },
    )
    .unwrap();
    let (re, im) = (
        (a_c * a_c - (ip * w / (2.0 * it)).powi(2)).sqrt(),
        ip * w / (2.0 * it),
    );
    let growing: Vec<[f64; 2]> = r
        .modes
        .iter()
        // (the near-massless shaft DOFs add roots of ~1e9 1/s)
        .filter(|x| x.eigenvalue[0] > 0.0 && x.eigenvalue[0].hypot(x.eigenvalue[1]) < 1e4)
        .map(|x| x.eigenvalue)
        .collect();
    // the translation twice (real roots, one per plane) and the tilt once: its conjugate
    // (the other plane's combination) is the lower member of the pair
    assert_eq!(growing.len(), 3, "{growing:?}");
    let tilt: Vec<&[f64; 2]> = growing.iter().filter(|e| e[1] > 1.0).collect();
    assert_eq!(tilt.len(), 1, "{growing:?}");
    for e in tilt {
        assert!(close(e[0], re) && close(e[1], im), "{e:?} vs {re} + {im}i");
    }
    assert_eq!(
        growing
            .iter()
            .filter(|e| e[1] == 0.0 && close(e[0], a_t))
            .count(),
        2,
        "{growing:?}"
    );
}

/// Without damping and gyroscopics the roots of M λ² + K are symmetric, λ and −λ: a static
/// divergence gives the real pair ±a, and two identical planes give each pair twice. The QA
/// model (a 1 m, 50 mm steel shaft on two −10 MN/m bearings) lost one member of a double real
/// root (a conjugate pair split by rounding, whose lower member was dropped), so it listed
/// one +372 Hz root too few and a 378 Hz one instead. Both solvers must now give, among the
/// 12 lowest roots, the 8 real ones as ±a pairs, twice each, and agree to 1e-8.
#[test]
fn divergence_roots_come_in_plus_minus_pairs() {
    use rotorlab_lateral::analysis::solve::Method;
    let text = format!(
        "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\nk = \"-10 MN/m\"\n[[bearings]]\nz = \"1 m\"\nk = \"-10 MN/m\"\n"
    );
    let model = parse(&text, "negk.toml").unwrap();
    let mut sets = Vec::new();
    for method in [Method::Dense, Method::ShiftInvert] {
        let r = modal(
            &model,
            0.0,
            &ModalOptions {
                n_modes: 12,
                method,
                undamped: true,
            },
        )
        .unwrap();
        let mut real: Vec<f64> = r
            .modes
            .iter()
            .filter(|x| x.eigenvalue[1] == 0.0)
            .map(|x| x.eigenvalue[0])
            .collect();
        real.sort_by(f64::total_cmp);
        assert_eq!(real.len(), 8, "{method:?}: {real:?}");
        let n = real.len();
        for i in 0..n {
            // sorted: the i-th from below mirrors the i-th from above
            assert!(
                (real[i] + real[n - 1 - i]).abs() <= 1e-8 * real[i].abs(),
                "{method:?}: {real:?}"
            );
        }
        for i in (0..n).step_by(2) {
            assert!(
                (real[i] - real[i + 1]).abs() <= 1e-8 * real[i].abs(),
                "{method:?}: {real:?}"
            );
        }
        assert_eq!(
            r.modes
                .iter()
                .filter(|x| x.category == Category::NonOscillatoryUnstable)
                .count(),
            4
        );
        // two modes per plane diverge: each listed once, twice over
        let div = r.undamped_divergence_rates_1_s.clone().unwrap();
        assert_eq!(div.len(), 4, "{method:?}: {div:?}");
        for (d, x) in div.iter().zip(&real[4..]) {
            assert!((d - x).abs() <= 1e-8 * x, "{div:?} vs {real:?}");
        }
        sets.push(real);
    }
    for (a, b) in sets[0].iter().zip(&sets[1]) {
        assert!((a - b).abs() <= 1e-8 * a.abs(), "{sets:?}");
    }
}

/// Plausibility warnings (never errors): `od = "50"` is a 50 m shaft (a bare number is
/// metres): above 10 m and 50 times the 1 m length. Elements shorter than 1/20 of their
/// diameter: a 50 mm shaft meshed at 2 mm (d/L = 25) is warned about, at 2.5 mm (d/L = 20,
/// the limit) it is not. A normal shaft gives no warning.
#[test]
fn implausible_geometry_is_warned_about() {
    let codes = |text: &str| -> Vec<String> {
        parse(text, "p.toml")
            .unwrap()
            .warnings
            .iter()
            .map(|w| {
                assert_eq!(w.code, "implausible_geometry");
                w.message.clone()
            })
            .collect()
    };
    assert!(codes(GOOD_SHAFT).is_empty());
    let w = codes("[[shaft]]\nlength = \"1 m\"\nod = \"50\"\nmaterial = \"steel\"\n");
    assert_eq!(w.len(), 3, "{w:?}");
    assert!(w[0].contains("shaft[0]") && w[0].contains("50 m") && w[0].contains("10 m"));
    assert!(w[1].contains("more than 2 times the rotor length 1 m"));
    let mesh = |l: &str| {
        codes(&format!(
            "[mesh]\nmax_element_length = \"{l}\"\n{GOOD_SHAFT}"
        ))
    };
    let w = mesh("2 mm");
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("500 of 500 elements"), "{w:?}");
    assert!(mesh("2.5 mm").is_empty());
}

/// Bearings carry forces only, so bearings at one axial position leave the rotor free to
/// pivot about it: `single_support_plane` (fuzzing: the magnetic-bearing example with both
/// bearings moved to z = 0 gave a 2.6 Hz "mode" and a Campbell run of a minute without a word
/// on the cause). The pivot is a zero-frequency mode of K: the undamped first frequency of two
/// 10 MN/m bearings at z = 0 is 0 Hz (to 1e-3 Hz; against 1 Hz-scale elastic modes), and
/// bearings at both ends give no warning.
#[test]
fn bearings_in_one_plane_are_warned_about() {
    let model = |z2: &str| {
        parse(
            &format!(
                "{GOOD_SHAFT}[[bearings]]\nz = \"0 m\"\nk = \"10 MN/m\"\n[[bearings]]\nz = \"{z2}\"\nk = \"10 MN/m\"\n"
            ),
            "p.toml",
        )
        .unwrap()
    };
    let codes = |m: &rotorlab_lateral::model::RotorModel| -> Vec<String> {
        m.warnings.iter().map(|w| w.code.clone()).collect()
    };
    assert!(codes(&model("1 m")).is_empty());
    let one = model("0 m");
    assert_eq!(codes(&one), ["single_support_plane"]);
    assert!(
        one.warnings[0]
            .message
            .contains("all 2 bearings and seals sit at z = 0 m"),
        "{}",
        one.warnings[0].message
    );
    let r = modal(
        &one,
        0.0,
        &ModalOptions {
            n_modes: 4,
            undamped: true,
            ..Default::default()
        },
    )
    .unwrap();
    let und = r.undamped_natural_frequencies_hz.unwrap();
    assert!(und[0].abs() < 1e-3, "{und:?}");
    let single = parse(
        &format!("{GOOD_SHAFT}[[bearings]]\nz = \"0.5 m\"\nk = \"10 MN/m\"\n"),
        "p.toml",
    )
    .unwrap();
    assert_eq!(codes(&single), ["single_support_plane"]);
    assert!(
        single.warnings[0]
            .message
            .contains("the only bearing sits at z = 0.5 m")
    );
}

/// The centre of mass of a tapered shaft is the centroid of a frustum, not its mid-length:
/// radii r1 (left) and r2 (right) over L put it at z = L (r1² + 2 r1 r2 + 3 r2²) /
/// (4 (r1² + r1 r2 + r2²)) from the left end (QA: the element mid-points gave 0.5728767 m where ROSS and the
/// exact centroid give 0.5728578 m). One element and eight give the exact value to 1e-12
/// (Gauss quadrature integrates the quadratic area exactly), and a uniform shaft its middle.
#[test]
fn mass_center_of_a_tapered_shaft_is_the_frustum_centroid() {
    let (r1, r2, l) = (0.05, 0.025, 1.0);
    let want =
        l * (r1 * r1 + 2.0 * r1 * r2 + 3.0 * r2 * r2) / (4.0 * (r1 * r1 + r1 * r2 + r2 * r2));
    for n in [1, 8] {
        let m = parse(
            &format!(
                "[[shaft]]\nlength = \"1 m\"\nod_left = \"100 mm\"\nod_right = \"50 mm\"\nmaterial = \"steel\"\nelements = {n}\n"
            ),
            "t.toml",
        )
        .unwrap();
        let z = m.mass_center();
        assert!((z - want).abs() < 1e-12, "{n} elements: {z} vs {want}");
    }
    let u = parse(GOOD_SHAFT, "u.toml").unwrap();
    assert!((u.mass_center() - 0.5).abs() < 1e-12);
}

/// A sweep keeps one `extrapolation` warning per bearing, not one for the first bearing only
/// (QA: api617 and campbell named bearing 1 where modal named both): two bearings whose tables
/// end at 1000 rpm, swept to 2000 rpm, give two warnings, with the bearings as subjects.
#[test]
fn sweeps_warn_about_each_extrapolated_bearing() {
    let table = "[bearings.table]\nspeeds = [\"0 rpm\", \"1000 rpm\"]\nkxx = [1e7, 2e7]\nkyy = [1e7, 2e7]\n";
    let m = parse(
        &format!(
            "{GOOD_SHAFT}[[bearings]]\nname = \"A\"\nz = \"0 m\"\n{table}[[bearings]]\nname = \"B\"\nz = \"1 m\"\n{table}"
        ),
        "x.toml",
    )
    .unwrap();
    let speeds: Vec<f64> = (0..5)
        .map(|i| i as f64 * 500.0 * std::f64::consts::PI / 30.0)
        .collect();
    let c = campbell(
        &m,
        &speeds,
        &CampbellOptions {
            n_modes: 4,
            orders: vec![],
            ..Default::default()
        },
    )
    .unwrap();
    let subjects: Vec<Option<String>> = c
        .warnings
        .iter()
        .filter(|w| w.code == "extrapolation")
        .map(|w| w.subject.clone())
        .collect();
    assert_eq!(
        subjects,
        [Some("A".to_string()), Some("B".to_string())],
        "{:?}",
        c.warnings
    );
}
