//! `[[bearings]] bearing = { file = … }`: the model keeps the reference until a calculator
//! fills in the coefficients; the journal load defaults to the rigid-support reaction.

use rotorlab_core::coeff::SupportRole;
use rotorlab_core::coeff::{CoefficientTable, Coefficients};
use rotorlab_core::interp::{Extrapolation, Method};
use rotorlab_lateral::assembly::Assembly;
use rotorlab_lateral::bearing_files::{resolve, resolve_with_roles};
use rotorlab_lateral::model::ConnectionKind;
use rotorlab_lateral::native::parse;
use std::cell::RefCell;

fn model(extra: &str, bearing: &str) -> String {
    format!(
        r#"
[[shaft]]
length = "1 m"
od = "50 mm"
material = "steel"
elements = 4
[[disks]]
z = "0.25 m"
mass = "20 kg"
[[bearings]]
name = "A"
z = "0 m"
{bearing}
[[bearings]]
name = "B"
z = "1 m"
k = "1e8 N/m"
{extra}
"#
    )
}

/// Mock calculator: records its arguments and returns an isotropic table.
fn table(speeds: &[f64]) -> CoefficientTable {
    let rows: Vec<[f64; 12]> = speeds
        .iter()
        .map(|s| Coefficients::isotropic(1e7 + s * 1e4, 1e3).to_array())
        .collect();
    CoefficientTable::new(
        "mock",
        speeds.to_vec(),
        &rows,
        Method::Linear,
        Extrapolation::Hold,
    )
    .unwrap()
}

#[test]
fn bearing_file_resolution() {
    let text = model(
        "[analysis]\nspeeds = \"1000rpm..3000rpm:3\"",
        "bearing = { file = \"brg.toml\" }",
    );
    let mut m = parse(&text, "dir/rotor.toml").unwrap();
    assert_eq!(m.bearing_files.len(), 1);
    assert_eq!(
        m.bearing_files[0].file,
        std::path::Path::new("dir/brg.toml")
    );
    // analyses refuse the unresolved model
    let e = Assembly::new(&m).unwrap_err().to_string();
    assert!(
        e.contains("bearings[0].bearing") && e.contains("rotorlab::load_model"),
        "{e}"
    );
    let calls = RefCell::new(Vec::new());
    resolve(&mut m, &|p, w, a, s| {
        calls.borrow_mut().push((p.to_path_buf(), w, a, s.to_vec()));
        Ok(table(s))
    })
    .unwrap();
    let calls = calls.into_inner();
    assert_eq!(calls.len(), 1);
    let (_, w, a, s) = &calls[0];
    // rigid supports: bearing A carries the lever-rule share of the weight
    let rho = rotorlab_lateral::material::builtin("steel")
        .unwrap()
        .density;
    let shaft = rho * std::f64::consts::PI * 0.025f64.powi(2) * 1.0;
    let want = 9.80665 * (shaft * 0.5 + 20.0 * 0.75);
    assert!((w - want).abs() < 1e-6 * want, "{w} vs {want}");
    assert!((a + std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    assert_eq!(s.len(), 3);
    assert!(m.bearing_files.is_empty());
    assert!(Assembly::new(&m).is_ok());
    let (c, _) = m.connections[0].coefficients.at(s[1]).unwrap();
    assert!((c.k[0][0] - (1e7 + s[1] * 1e4)).abs() < 1e-6);
}

/// A seal (or a damper without centring spring) under `[[bearings]]` takes no share of the
/// weight: with a third file entry at 0.5 m that is a seal, the journal A still gets the
/// lever-rule reaction of the two real supports (A at 0, B at 1 m), the seal's calculator
/// gets load 0 and its connection becomes a seal. Before, the seal was a third rigid support
/// and A's load came out of a three-support split (QA: 334.9 N upwards instead of 1096.4 N
/// down on a rotor that hangs from two journals). A `load` on a seal entry is refused.
#[test]
fn seals_and_dampers_in_bearings_carry_no_static_load() {
    let rho = rotorlab_lateral::material::builtin("steel")
        .unwrap()
        .density;
    let shaft = rho * std::f64::consts::PI * 0.025f64.powi(2) * 1.0;
    let want = 9.80665 * (shaft * 0.5 + 20.0 * 0.75);
    for (role, kind) in [
        (SupportRole::Seal, ConnectionKind::Seal),
        (SupportRole::Damper, ConnectionKind::Bearing),
    ] {
        let text = model(
            "[[bearings]]\nname = \"S\"\nz = \"0.5 m\"\nbearing = { file = \"seal.toml\" }\n[analysis]\nspeeds = \"1000rpm..3000rpm:3\"",
            "bearing = { file = \"brg.toml\" }",
        );
        let mut m = parse(&text, "rotor.toml").unwrap();
        let calls = RefCell::new(Vec::new());
        resolve_with_roles::<String, String>(
            &mut m,
            &|p, w, _, s, _| {
                calls.borrow_mut().push((p.to_path_buf(), w));
                Ok(table(s))
            },
            &|p| {
                Ok(if p.ends_with("seal.toml") {
                    role
                } else {
                    SupportRole::Journal
                })
            },
        )
        .unwrap();
        let calls = calls.into_inner();
        let load = |f: &str| calls.iter().find(|(p, _)| p.ends_with(f)).unwrap().1;
        assert!(
            (load("brg.toml") - want).abs() < 1e-6 * want,
            "{role:?}: {} vs {want}",
            load("brg.toml")
        );
        assert_eq!(load("seal.toml"), 0.0);
        let seal = m.connections.iter().find(|c| c.name == "S").unwrap();
        assert_eq!(seal.kind, kind, "{role:?}");
        // a load on it is refused, naming the entry
        let text = model(
            "[[bearings]]\nname = \"S\"\nz = \"0.5 m\"\nbearing = { file = \"seal.toml\", load = \"1 kN\" }\n[analysis]\nspeeds = \"1000rpm\"",
            "bearing = { file = \"brg.toml\" }",
        );
        let mut m = parse(&text, "rotor.toml").unwrap();
        let e = resolve_with_roles::<String, String>(&mut m, &|_, _, _, s, _| Ok(table(s)), &|p| {
            Ok(if p.ends_with("seal.toml") {
                role
            } else {
                SupportRole::Journal
            })
        })
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("bearings[2].bearing") && e.contains("no static load"),
            "{e}"
        );
    }
}

#[test]
fn bearing_file_input_errors() {
    // given load and speeds are passed as they are
    let text = model(
        "",
        "bearing = { file = \"brg.toml\", load = \"2 kN\", speeds = \"500rpm,900rpm\" }",
    );
    let mut m = parse(&text, "rotor.toml").unwrap();
    let got = RefCell::new(0.0);
    resolve(&mut m, &|_, w, _, s| {
        *got.borrow_mut() = w;
        assert_eq!(s.len(), 2);
        Ok(table(s))
    })
    .unwrap();
    assert_eq!(*got.borrow(), 2000.0);
    // no speeds anywhere
    let mut m = parse(
        &model("", "bearing = { file = \"brg.toml\" }"),
        "rotor.toml",
    )
    .unwrap();
    let e = resolve(&mut m, &|_, _, _, s| Ok(table(s)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("speeds"), "{e}");
    // both coefficients and a file
    let e = parse(
        &model("", "k = \"1e8 N/m\"\nbearing = { file = \"brg.toml\" }"),
        "rotor.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("bearings[0].bearing"), "{e}");
    // the calculator's error names the file and the field
    let mut m = parse(
        &model(
            "[analysis]\nspeeds = \"1000rpm\"",
            "bearing = { file = \"brg.toml\" }",
        ),
        "rotor.toml",
    )
    .unwrap();
    let e = resolve(&mut m, &|_, _, _, _| Err("no such file".into()))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bearings[0].bearing") && e.contains("brg.toml") && e.contains("no such file"),
        "{e}"
    );
}

/// `convert` writes a model to another folder: a bearing file reference (relative to the
/// model file) must then name the same file relative to the new folder. Checked lexically on
/// folders that do not exist (so nothing is canonicalised): from /r/models to /r/out/deep the
/// file /r/models/bearings/b.toml is ../../models/bearings/b.toml; an absolute reference is
/// kept; the same folder leaves the reference unchanged.
#[test]
fn file_references_are_rebased_for_another_folder() {
    use rotorlab_lateral::native::RawModel;
    use std::path::Path;
    let text = model("", "bearing = { file = \"bearings/b.toml\" }");
    let abs = "/abs/elsewhere/c.toml";
    let text = text.replacen(
        "k = \"1e8 N/m\"",
        &format!("bearing = {{ file = \"{abs}\" }}"),
        1,
    );
    let mut raw: RawModel = toml::from_str(&text).unwrap();
    let root = Path::new("/nonexistent-rotorlab-test");
    let same = raw
        .clone()
        .rebase_file_references(&root.join("models"), &root.join("models/./"));
    assert!(same.is_empty(), "{same:?}");
    let changed = raw.rebase_file_references(&root.join("models"), &root.join("out/deep"));
    assert_eq!(
        changed,
        vec![(
            "bearings/b.toml".to_string(),
            "../../models/bearings/b.toml".to_string()
        )]
    );
    assert_eq!(
        raw.bearings[0].bearing.as_ref().unwrap().file,
        "../../models/bearings/b.toml"
    );
    assert_eq!(raw.bearings[1].bearing.as_ref().unwrap().file, abs);
}
