//! Definition files: every example parses; the lubricant from an ISO grade and temperature;
//! tilting pads given evenly or one by one; errors that name the key.

use rotorlab_bearings::file::{BearingDef, parse};
use rotorlab_bearings::oil::Oil;

const BASE: &str = r#"
type = "plain"
diameter = "100 mm"
length = "50 mm"
clearance = "100 um"
"#;

fn viscosity(def: &BearingDef) -> f64 {
    match def {
        BearingDef::Plain { bearing, .. } => bearing.viscosity_pa_s,
        _ => panic!("not a plain bearing"),
    }
}

#[test]
fn every_example_parses() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/bearings");
    let mut n = 0;
    for e in std::fs::read_dir(dir).unwrap() {
        let path = e.unwrap().path();
        if path.extension().is_some_and(|x| x == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            // other definition types (seals, rolling, magnetic) have their own parsers
            if text.contains("type = \"plain\"")
                || text.contains("type = \"short\"")
                || text.contains("type = \"sfd\"")
                || text.contains("type = \"tilting-pad\"")
            {
                parse(&text, &path.display().to_string()).unwrap();
                n += 1;
            }
        }
    }
    assert!(n >= 4);
}

/// `oil = "ISO VG 32"` at 40 °C is 32 mm²/s × ρ exactly; at 100 °C the VI-100 value
/// (5.3619 mm²/s); ROSS 3.1's ISO VG 32 data (4.0564e-6 and 6.76911e-7 reyn at 40 and
/// 100 °C, 874 kg/m³: 32.00 and 5.340 mm²/s) is the same oil within 0.5 % at 100 °C; a
/// data-sheet oil reproduces its own two points; 60 °C lies between.
#[test]
fn oil_and_temperature_give_the_viscosity() {
    let at = |extra: &str| viscosity(&parse(&format!("{BASE}{extra}"), "t.toml").unwrap());
    let m40 = at("oil = \"ISO VG 32\"\ntemperature = \"40 degC\"\ndensity = \"870 kg/m^3\"\n");
    assert!((m40 / (870.0 * 32e-6) - 1.0).abs() < 1e-12, "{m40}");
    let m100 = at("oil = \"ISO VG 32\"\ntemperature = \"100 degC\"\n");
    assert!((m100 / (870.0 * 5.3619e-6) - 1.0).abs() < 1e-12);
    let reyn: f64 = 6894.757;
    let ross_nu100 = 6.76911e-7 * reyn / 874.0;
    assert!((ross_nu100 / 5.3619e-6 - 1.0).abs() < 5e-3, "{ross_nu100}");
    let ross_nu40 = 4.0564e-6 * reyn / 874.0;
    assert!((ross_nu40 / 32e-6 - 1.0).abs() < 1e-3, "{ross_nu40}");
    let m60 = at(
        "oil = { viscosity_40C = \"46 cSt\", viscosity_100C = \"6.8 cSt\" }\ntemperature = \"60 degC\"\n",
    );
    let oil = Oil::new("x", 46e-6, 6.8e-6, 870.0).unwrap();
    assert!((oil.viscosity(313.15).unwrap() / (870.0 * 46e-6) - 1.0).abs() < 1e-12);
    assert!(m60 < 870.0 * 46e-6 && m60 > 870.0 * 6.8e-6);
    for (extra, key) in [
        (
            "viscosity = \"0.02 Pa*s\"\noil = \"ISO VG 32\"\ntemperature = \"50 degC\"\n",
            "not both",
        ),
        ("oil = \"ISO VG 32\"\n", "temperature"),
        (
            "oil = \"ISO VG 33\"\ntemperature = \"50 degC\"\n",
            "not a built-in grade",
        ),
        (
            "oil = \"SAE 30\"\ntemperature = \"50 degC\"\n",
            "ISO viscosity grade",
        ),
        ("", "viscosity"),
        (
            "viscosity = \"0.02 Pa*s\"\ntemperature = \"50 degC\"\n",
            "temperature",
        ),
    ] {
        let e = parse(&format!("{BASE}{extra}"), "t.toml").unwrap_err();
        assert!(e.to_string().contains(key), "{extra}: {e}");
    }
}

/// Pads given as `pads = N` with `load_on` and one by one as `[[pad]]` are the same bearing.
#[test]
fn tilting_pads_evenly_or_one_by_one() {
    let head = "type = \"tilting-pad\"\ndiameter = \"100 mm\"\nlength = \"50 mm\"\nclearance = \"100 um\"\nviscosity = \"0.02 Pa*s\"\n";
    let even = parse(
        &format!("{head}pads = 4\narc = \"80 deg\"\npreload = 0.3\nload_on = \"between-pads\"\n"),
        "t.toml",
    )
    .unwrap();
    let mut listed = head.to_string();
    for a in [45, 135, 225, 315] {
        listed.push_str(&format!(
            "[[pad]]\npivot = \"{a} deg\"\narc = \"80 deg\"\npreload = 0.3\n"
        ));
    }
    let listed = parse(&listed, "t.toml").unwrap();
    let pads = |d: &BearingDef| match d {
        BearingDef::TiltingPad { bearing, .. } => bearing.pads.clone(),
        _ => panic!(),
    };
    for (a, b) in pads(&even).iter().zip(pads(&listed)) {
        assert!((a.pivot_angle - b.pivot_angle).abs() < 1e-12);
        assert_eq!((a.arc, a.offset, a.preload), (b.arc, b.offset, b.preload));
    }
    let e = parse(&format!("{head}pads = 4\n"), "t.toml").unwrap_err();
    assert!(e.to_string().contains("arc"), "{e}");
    let e = parse(
        &format!("{head}pads = 4\narc = \"80 deg\"\nload_on = \"top\"\n"),
        "t.toml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("load_on"), "{e}");
    let e = parse(
        &format!("{head}pads = 4\narc = \"80 deg\"\ngrooves = []\n"),
        "t.toml",
    )
    .unwrap_err();
    assert!(e.to_string().contains("grooves"), "{e}");
}

/// Contact pivots from a file: a ball-in-socket with default steel, a rocker; a missing
/// radius and a pivot given twice are refused with the key named.
#[test]
fn contact_pivots_from_files() {
    use rotorlab_bearings::tilting::Pivot;
    let head = "type = \"tilting-pad\"\ndiameter = \"100 mm\"\nlength = \"50 mm\"\nclearance = \"100 um\"\nviscosity = \"0.02 Pa*s\"\npads = 4\narc = \"80 deg\"\n";
    let pivot = |extra: &str| match parse(&format!("{head}{extra}"), "t.toml") {
        Ok(BearingDef::TiltingPad { bearing, .. }) => Ok(bearing.pivot),
        Ok(_) => panic!(),
        Err(e) => Err(e.to_string()),
    };
    assert_eq!(
        pivot(
            "pivot = { type = \"ball-in-socket\", pivot_radius = \"10 mm\", socket_radius = \"10.1 mm\" }\n"
        ),
        Ok(Pivot::BallInSocket {
            pivot_radius_m: 0.01,
            socket_radius_m: 0.0101,
            youngs_modulus_pa: 2.08e11,
            poisson: 0.3
        })
    );
    assert_eq!(
        pivot("pivot = { type = \"rocker\", length = \"40 mm\" }\n"),
        Ok(Pivot::RockerBack { length_m: 0.04 })
    );
    let e =
        pivot("pivot = { type = \"ball-in-socket\", socket_radius = \"10.1 mm\" }\n").unwrap_err();
    assert!(e.contains("pivot.pivot_radius"), "{e}");
    let e =
        pivot("pivot_stiffness = \"1e9 N/m\"\npivot = { type = \"rocker\", length = \"40 mm\" }\n")
            .unwrap_err();
    assert!(e.contains("not both"), "{e}");
    let e = pivot("pivot = { type = \"ball-in-socket\", pivot_radius = \"10 mm\", socket_radius = \"9 mm\" }\n")
        .unwrap_err();
    assert!(e.contains("socket_radius"), "{e}");
}

/// QA (L7): an unknown key inside `oil = { … }` is named (it was an untagged enum's "did
/// not match any variant"); `viscosity_pa_s()` reports the viscosity computed from the oil
/// and its temperature (ISO VG 32 at 40 °C: 32 mm²/s × 870 kg/m³); the unknown-type message
/// lists every type, the labyrinth included; a negative ball-bearing clearance is printed
/// with sensible digits (was -0.000009999999999999999 m).
#[test]
fn messages_name_the_key() {
    let e = parse(
        &format!(
            "{BASE}oil = {{ viscosity_40C = \"46 cSt\", viscosity_100 = \"6.8 cSt\" }}\ntemperature = \"60 degC\"\n"
        ),
        "t.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("t.toml: oil: unknown field `viscosity_100`") && e.contains("viscosity_100C"),
        "{e}"
    );
    let d = parse(
        &format!("{BASE}oil = \"ISO VG 32\"\ntemperature = \"40 degC\"\n"),
        "t.toml",
    )
    .unwrap();
    assert!((d.viscosity_pa_s().unwrap() / (870.0 * 32e-6) - 1.0).abs() < 1e-12);
    let e = parse(
        &format!(
            "{}viscosity = \"0.02 Pa*s\"\n",
            BASE.replace("plain", "lab")
        ),
        "t.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("\"labyrinth\" (gas labyrinth seal)"), "{e}");
    let ball = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/bearings/ball_6205.toml"
    ))
    .unwrap();
    let text: String = ball
        .lines()
        .filter(|l| !l.trim_start().starts_with("clearance"))
        .chain(["clearance = \"-10 um\""])
        .collect::<Vec<_>>()
        .join("\n");
    let e = parse(&text, "b.toml").unwrap_err().to_string();
    assert!(
        e.contains("clearance: -1e-5 m: the diametral clearance"),
        "{e}"
    );
}
