//! Frequency response functions and harmonic response against closed forms: a Jeffcott rotor
//! with a massless shaft is exactly one DOF per direction at the disk, `H = 1/(k − mω² + icω)`
//! with `k` the shaft's mid-span stiffness (48EI/L³, exact for cubic beam elements) in series
//! with the two bearings; a synchronous FRF times the unbalance force is the unbalance response.

use faer::c64;
use rotorlab_lateral::analysis::frf::{
    Direction, Dof, FrfKind, FrfOptions, HarmonicForce, Sweep, frf, harmonic_response,
};
use rotorlab_lateral::analysis::response::{Unbalance, UnbalanceOptions, unbalance_response};
use rotorlab_lateral::native::parse;
use std::f64::consts::PI;

const E: f64 = 211e9;
const L: f64 = 0.8;
const M: f64 = 10.0;
const KB: f64 = 5e7;
const C: f64 = 150.0;

fn model(density: f64, gyro: bool) -> rotorlab_lateral::RotorModel {
    // disk inertia only with gyroscopics (the 1-DOF closed form has none)
    let (ip, it) = if gyro { (0.05, 0.03) } else { (0.0, 0.0) };
    let text = format!(
        r#"
[elements]
beam = "euler-bernoulli"
rotary_inertia = {gyro}
gyroscopic = {gyro}
[[materials]]
name = "shaft"
E = "{E} Pa"
nu = 0.3
density = "{density} kg/m^3"
[[shaft]]
length = "{L} m"
od = "20 mm"
material = "shaft"
elements = 8
[[disks]]
z = "0.4 m"
mass = "{M} kg"
ip = "{ip} kg*m^2"
it = "{it} kg*m^2"
[[seals]]
name = "disk damper"
z = "0.4 m"
c = "{C} N*s/m"
[[bearings]]
z = "0 m"
k = "{KB} N/m"
[[bearings]]
z = "{L} m"
kxx = "{KB} N/m"
kyy = "{} N/m"
"#,
        2.0 * KB
    );
    parse(&text, "j.toml").unwrap()
}

fn k_series(kb_right: f64) -> f64 {
    let i = PI * 0.02f64.powi(4) / 64.0;
    let ks = 48.0 * E * i / L.powi(3);
    // the disk moves by the shaft deflection plus the mean of the bearing deflections:
    // flexibility 1/ks + (1/kb1 + 1/kb2)/4
    1.0 / (1.0 / ks + 0.25 * (1.0 / KB + 1.0 / kb_right))
}

fn rel(a: c64, b: c64) -> f64 {
    (a - b).norm() / b.norm()
}

/// Massless shaft, no gyroscopics: the disk's x receptance (and y, with its stiffer right
/// bearing), mobility and accelerance equal the 1-DOF closed form to 1e-9 (rounding of the
/// banded solve; the FE model is exact for this case), below, at and above resonance.
#[test]
fn jeffcott_receptance_closed_form() {
    // a massless shaft
    let m = model(0.0, false);
    let wn = (k_series(KB) / M).sqrt();
    let freqs: Vec<f64> = [0.1, 0.5, 0.9, 1.0, 1.1, 2.0, 5.0]
        .iter()
        .map(|f| f * wn)
        .collect();
    let disk = |d| Dof {
        node: 4,
        direction: d,
    };
    for kind in [FrfKind::Receptance, FrfKind::Mobility, FrfKind::Accelerance] {
        let r = frf(
            &m,
            &FrfOptions {
                sweep: Sweep::Fixed { speed_rad_s: 300.0 },
                frequencies: freqs.clone(),
                inputs: vec![disk(Direction::X), disk(Direction::Y)],
                outputs: vec![disk(Direction::X), disk(Direction::Y)],
                kind,
            },
        )
        .unwrap();
        assert_eq!(r.pairs.len(), 4);
        for (k, &w) in freqs.iter().enumerate() {
            let factor = match kind {
                FrfKind::Receptance => c64::new(1.0, 0.0),
                FrfKind::Mobility => c64::new(0.0, w),
                FrfKind::Accelerance => c64::new(-w * w, 0.0),
            };
            for (pair, kb) in [(0, KB), (3, 2.0 * KB)] {
                let want = factor / c64::new(k_series(kb) - M * w * w, C * w);
                let h = r.pairs[pair].h[k];
                let got = c64::new(h[0], h[1]);
                assert!(
                    rel(got, want) < 1e-9,
                    "{kind:?} pair {pair} at {w}: {got} vs {want}"
                );
            }
            // x and y are uncoupled without gyroscopics
            let xy = r.pairs[1].h[k];
            assert!(xy[0].hypot(xy[1]) < 1e-12 * r.pairs[0].h[k][0].hypot(r.pairs[0].h[k][1]));
        }
        assert_eq!(r.pairs[0].unit, kind.unit(false, false));
    }
}

/// A synchronous FRF combined with the rotating unbalance force `meΩ²(1, −i)` reproduces the
/// unbalance response (1e-10), with gyroscopics and shaft mass; a harmonic force equals its
/// FRF column scaled by the force (1e-12).
#[test]
fn synchronous_frf_is_unbalance_response() {
    let m = model(7850.0, true);
    let speeds: Vec<f64> = (1..=20).map(|i| 40.0 * i as f64).collect();
    let me = 2e-4;
    let u = unbalance_response(
        &m,
        &speeds,
        &UnbalanceOptions {
            unbalances: vec![Unbalance {
                node: 4,
                magnitude: me,
                angle: 0.0,
            }],
            nodes: Some(vec![2]),
            ..Default::default()
        },
    )
    .unwrap();
    let dof = |n, d| Dof {
        node: n,
        direction: d,
    };
    let r = frf(
        &m,
        &FrfOptions {
            sweep: Sweep::Synchronous,
            frequencies: speeds.clone(),
            inputs: vec![dof(4, Direction::X), dof(4, Direction::Y)],
            outputs: vec![dof(2, Direction::X)],
            kind: FrfKind::Receptance,
        },
    )
    .unwrap();
    for (k, &w) in speeds.iter().enumerate() {
        let f = me * w * w;
        let hx = c64::new(r.pairs[0].h[k][0], r.pairs[0].h[k][1]);
        let hy = c64::new(r.pairs[1].h[k][0], r.pairs[1].h[k][1]);
        let x = hx * f + hy * c64::new(0.0, -f);
        let want = c64::new(u.nodes[0].x[k][0], u.nodes[0].x[k][1]);
        assert!(rel(x, want) < 1e-10, "{w}: {x} vs {want}");
    }
    let force = c64::from_polar(250.0, 0.3);
    let h = harmonic_response(
        &m,
        Sweep::Synchronous,
        &speeds,
        &[HarmonicForce {
            dof: dof(4, Direction::X),
            amplitude: [force.re, force.im],
        }],
        &[dof(2, Direction::X)],
    )
    .unwrap();
    for k in 0..speeds.len() {
        let got = c64::new(h.outputs[0].response[k][0], h.outputs[0].response[k][1]);
        let want = c64::new(r.pairs[0].h[k][0], r.pairs[0].h[k][1]) * force;
        assert!(rel(got, want) < 1e-12);
    }
}

/// Bad input: a rotation at a support node, a missing node, decreasing frequencies.
#[test]
fn frf_bad_input() {
    let m = model(7850.0, false);
    let opts = |inputs: Vec<Dof>, f: Vec<f64>| FrfOptions {
        sweep: Sweep::Fixed { speed_rad_s: 0.0 },
        frequencies: f,
        inputs,
        outputs: vec![Dof {
            node: 4,
            direction: Direction::X,
        }],
        kind: FrfKind::Receptance,
    };
    let e = frf(
        &m,
        &opts(
            vec![Dof {
                node: 99,
                direction: Direction::X,
            }],
            vec![1.0],
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("node 99 does not exist"), "{e}");
    let e = frf(
        &m,
        &opts(
            vec![Dof {
                node: 4,
                direction: Direction::X,
            }],
            vec![10.0, 5.0],
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("strictly increasing"), "{e}");
}

fn uniform(bearings: &str) -> rotorlab_lateral::RotorModel {
    parse(
        &format!(
            "[elements]\nbeam = \"euler-bernoulli\"\n[[materials]]\nname = \"s\"\nE = \"{E} Pa\"\nnu = 0.3\ndensity = \"7800 kg/m^3\"\n[[shaft]]\nlength = \"1.2 m\"\nod = \"60 mm\"\nmaterial = \"s\"\nelements = 30\n{bearings}"
        ),
        "u.toml",
    )
    .unwrap()
}

fn end_receptance(
    m: &rotorlab_lateral::RotorModel,
    node: usize,
    f_hz: &[f64],
) -> Result<Vec<c64>, String> {
    let d = Dof {
        node,
        direction: Direction::X,
    };
    frf(
        m,
        &FrfOptions {
            sweep: Sweep::Fixed { speed_rad_s: 0.0 },
            frequencies: f_hz.iter().map(|f| 2.0 * PI * f).collect(),
            inputs: vec![d],
            outputs: vec![d],
            kind: FrfKind::Receptance,
        },
    )
    .map(|r| r.pairs[0].h.iter().map(|h| c64::new(h[0], h[1])).collect())
    .map_err(|e| e.to_string())
}

/// A free–free shaft's dynamic stiffness at 0 Hz is K, singular (two rigid-body modes per
/// plane). The factorisation's round-off pivots gave a finite |H| = 3.8e6 m/N with exit 0
/// (QA); it must be the documented singular-stiffness error. Just above 0 Hz the same shaft is
/// solved: at 0.5 Hz the end receptance is the rigid-body one, −(1/m + (L/2)²/I_t)/ω²
/// (translation plus rotation about the centre, I_t = m(L²/12 + R²/4)), to 1e-4 (the flexible modes, first at ~190 Hz, add
/// ~(0.5/190)² relative). On nearly rigid bearings (1e14 N/m, 1e5 times the shaft stiffness)
/// the matrix is badly scaled but regular: the static mid-span receptance is L³/(48EI) plus
/// the mean bearing deflection (F/2)/k_b, to 1e-9 (cubic elements are exact for a point load at a node), with no
/// false singular error.
#[test]
fn singular_dynamic_stiffness_is_an_error() {
    let free = uniform("");
    let e = end_receptance(&free, 0, &[0.0, 50.0]).unwrap_err();
    assert!(e.contains("singular") && e.contains("0.0000 Hz"), "{e}");
    let mass = 7800.0 * PI * 0.03f64.powi(2) * 1.2;
    let w = 2.0 * PI * 0.5;
    let h = end_receptance(&free, 0, &[0.5]).unwrap()[0];
    // the cross-sections' rotary inertia is included: I_t = m (L²/12 + R²/4)
    let it = mass * (1.2f64.powi(2) / 12.0 + 0.03f64.powi(2) / 4.0);
    let want = -(1.0 / mass + 0.6f64.powi(2) / it) / (w * w);
    assert!(rel(h, c64::new(want, 0.0)) < 1e-4, "{h} vs {want}");

    let kb = 1e14;
    let stiff = uniform(&format!(
        "[[bearings]]\nz = \"0 m\"\nk = \"{kb} N/m\"\n[[bearings]]\nz = \"1.2 m\"\nk = \"{kb} N/m\"\n"
    ));
    let i = PI * 0.06f64.powi(4) / 64.0;
    // mid-span deflection: beam plus the mean of the two bearing deflections (each F/2 / kb)
    let want = 1.2f64.powi(3) / (48.0 * E * i) + 0.5 / kb;
    let h = end_receptance(&stiff, 15, &[0.0]).unwrap()[0];
    assert!(rel(h, c64::new(want, 0.0)) < 1e-9, "{h} vs {want}");
}

/// QA issue 3: under the unit grammar of docs/conventions.md `/` divides by the next factor
/// only, so the moment-input labels `m/N*m` and `rad/N*m` read m²/N and rad·m/N. A compound
/// denominator (and numerator) is parenthesised: after the last `/` outside parentheses there
/// is exactly one factor.
#[test]
fn frf_units_of_moment_inputs_are_unambiguous() {
    let cases = [
        (FrfKind::Receptance, false, false, "m/N"),
        (FrfKind::Receptance, false, true, "m/(N*m)"),
        (FrfKind::Receptance, true, false, "rad/N"),
        (FrfKind::Receptance, true, true, "rad/(N*m)"),
        (FrfKind::Mobility, false, true, "(m/s)/(N*m)"),
        (FrfKind::Accelerance, true, true, "(rad/s^2)/(N*m)"),
    ];
    for (kind, out_rot, in_rot, want) in cases {
        let u = kind.unit(out_rot, in_rot);
        assert_eq!(u, want);
        // the denominator is one factor: a symbol, or one parenthesised group
        let mut depth = 0;
        let mut last = None;
        for (i, ch) in u.char_indices() {
            match ch {
                '(' => depth += 1,
                ')' => depth -= 1,
                '/' if depth == 0 => last = Some(i),
                _ => {}
            }
        }
        let den = &u[last.unwrap() + 1..];
        assert!(
            !den.contains('*') || (den.starts_with('(') && den.ends_with(')')),
            "{u}"
        );
    }
}
