//! The command-line contract of `torsion` (docs/cli.md, docs/torsion.md):
//! `rotorlab torsion TRAIN.toml [--reference-shaft NAME] [--json]` with `natural_frequencies_hz`
//! (ascending, `rigid_body` flags), `modes` (shape per inertia, energy per element) and, when the
//! file asks for them, `interference` (crossings with margin and pass/fail), `forced` and
//! `transient`; tables with units; plots; exit codes. Every example in examples/torsion runs here.

mod common;
use common::*;

use serde_json::Value;

fn example(name: &str) -> String {
    repo(&format!("examples/torsion/{name}"))
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The steam turbine-generator example is the IEEE First Benchmark Model: its published
/// torsional frequencies 15.71, 20.21, 25.55, 32.28, 47.46 Hz (2 decimals: ±0.005 Hz) come out.
/// The JSON has every field of the contract.
#[test]
fn json_contract_turbogenerator() {
    let v = json(&["torsion", &example("steam_turbogenerator.toml"), "--json"]);
    assert_eq!(v["command"], "torsion");
    assert_eq!(v["reference_shaft"], "generator");
    let f = nums(&v["natural_frequencies_hz"]);
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "ascending");
    let rb: Vec<bool> = v["rigid_body"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!(rb, [true, false, false, false, false, false]);
    for (g, w) in f[1..].iter().zip([15.71, 20.21, 25.55, 32.28, 47.46]) {
        assert!((g - w).abs() <= 0.005, "{g} vs {w}");
    }
    let cpm = nums(&v["natural_frequencies_cpm"]);
    assert!((cpm[1] - 60.0 * f[1]).abs() < 1e-9);
    // modes: shape per inertia, energy per element
    let m = &v["modes"][1];
    assert_eq!(m["mode"], 2);
    assert_eq!(m["rigid_body"], false);
    let names: Vec<&str> = m["shape"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["HP", "IP", "LPA", "LPB", "generator", "exciter"]);
    for e in m["shape"].as_array().unwrap() {
        assert!(e["referred_angle"].is_f64() && e["angle"].is_f64() && e["kind"] == "inertia");
    }
    let se: f64 = m["strain_energy"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["fraction"].as_f64().unwrap())
        .sum();
    assert!((se - 1.0).abs() < 1e-12);
    assert_eq!(m["strain_energy"].as_array().unwrap().len(), 5);
    assert!(v["modes"][0]["rigid_body"].as_bool().unwrap());
    // interference: crossings with margin and pass/fail
    let it = &v["interference"];
    assert_eq!(it["pass"], true);
    assert!((it["required_margin_percent"].as_f64().unwrap() - 10.0).abs() < 1e-12);
    let c = &it["crossings"][0];
    for k in [
        "mode",
        "natural_frequency_hz",
        "excitation",
        "speed_rpm",
        "in_operating_range",
        "margin_percent",
        "pass",
    ] {
        assert!(!c[k].is_null(), "crossing field {k}");
    }
    assert!(
        it["checks"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["excitation"].as_str().unwrap().starts_with("2x line"))
    );
    // transient: peak shaft torques and their times
    let tr = &v["transient"];
    assert_eq!(tr["initial"], "static");
    let e = tr["elements"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["element"] == "LPB-GEN")
        .unwrap();
    assert!(e["peak_torque_n_m"].as_f64().unwrap() > 2.13045e6);
    assert!(
        e["peak_time_s"].as_f64().unwrap() >= 0.05,
        "after the fault"
    );
    assert!(e["peak_shear_stress_pa"].as_f64().unwrap() > 0.0);
    // before the fault the shafts carry the static torque: LPB-GEN carries the generator's
    let t0 = nums(&e["torque_n_m"])[0];
    assert!((t0 - 2.13045e6).abs() < 1e-6 * 2.13045e6, "{t0}");
    assert!(v["warnings"].is_array());
    assert!(v["forced"].is_null());
}

/// --reference-shaft refers shapes and speed ratios to another shaft; frequencies do not change.
#[test]
fn reference_shaft_flag() {
    let a = json(&["torsion", &example("friswell_9_6_3_geared.toml"), "--json"]);
    let b = json(&[
        "torsion",
        &example("friswell_9_6_3_geared.toml"),
        "--reference-shaft",
        "branch 2",
        "--json",
    ]);
    assert_eq!(a["reference_shaft"], "motor");
    assert_eq!(b["reference_shaft"], "branch 2");
    let (fa, fb) = (
        nums(&a["natural_frequencies_hz"]),
        nums(&b["natural_frequencies_hz"]),
    );
    for (x, y) in fa.iter().zip(&fb).skip(1) {
        assert!((x - y).abs() < 1e-10 * x);
    }
    for (x, w) in fa.iter().zip([0.0, 10.304, 20.479, 24.423]) {
        assert!((x - w).abs() <= 0.0005, "{x} vs {w}");
    }
    let ratio = |v: &Value, name: &str| {
        v["speed_ratios"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["inertia"] == name)
            .unwrap()["speed_ratio"]
            .as_f64()
            .unwrap()
    };
    assert!((ratio(&b, "motor") - 1.6).abs() < 1e-12);
    assert!((ratio(&b, "load 2") - 1.0).abs() < 1e-12);
    let (code, _, err) = run(&[
        "torsion",
        &example("friswell_9_6_3_geared.toml"),
        "--reference-shaft",
        "gear 1 - gear 3",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--reference-shaft: 'gear 1 - gear 3' is a gear pair"),
        "{err}"
    );
}

/// Friswell ch. 9 examples through the CLI: chain to 4 significant figures, drill string with
/// 50 elements to the listed 4 decimals.
#[test]
fn friswell_examples() {
    let v = json(&["torsion", &example("friswell_9_7_1_chain.toml"), "--json"]);
    let f = nums(&v["natural_frequencies_hz"]);
    for (g, w) in f[1..].iter().zip([81.21, 141.21, 378.95, 536.36]) {
        assert!((g - w).abs() <= 0.005, "{g} vs {w}");
    }
    let v = json(&[
        "torsion",
        &example("friswell_9_9_drill_string.toml"),
        "--json",
    ]);
    let f = nums(&v["natural_frequencies_hz"]);
    assert_eq!(v["dofs"], 51);
    for (g, w) in f[1..5].iter().zip([1.9106, 3.8232, 5.7394, 7.6613]) {
        assert!((g - w).abs() <= 0.00005 + 1e-12, "{g} vs {w}");
    }
    // [modes] count = 6 shapes, each with the 49 interior nodes of the string
    assert_eq!(v["modes"].as_array().unwrap().len(), 6);
    let shape = v["modes"][1]["shape"].as_array().unwrap();
    assert_eq!(shape.len(), 51);
    assert_eq!(
        shape.iter().filter(|e| e["kind"] == "shaft_node").count(),
        49
    );
    assert_eq!(shape[1]["name"], "string.1");
}

/// Every example runs, prints its tables with units and writes its plots.
#[test]
fn examples_run_with_tables_and_plots() {
    for (name, plots) in [
        (
            "wind_tunnel_fan.toml",
            &["mode_shapes", "interference", "forced", "transient"][..],
        ),
        (
            "four_square_gear_tester.toml",
            &["mode_shapes", "interference", "forced"][..],
        ),
        (
            "steam_turbogenerator.toml",
            &["mode_shapes", "interference", "transient"][..],
        ),
        ("friswell_9_7_1_chain.toml", &["mode_shapes"][..]),
        ("friswell_9_9_drill_string.toml", &["mode_shapes"][..]),
        ("friswell_9_6_3_geared.toml", &["mode_shapes"][..]),
    ] {
        let dir = tmp(&format!("torsion-{name}"));
        let (code, out, err) = run(&["torsion", &example(name), "--plot", dir.to_str().unwrap()]);
        assert_eq!(code, 0, "{name}: {err}");
        assert!(
            out.contains("f (Hz)") && out.contains("f (cpm)"),
            "{name}: {out}"
        );
        assert!(
            out.contains("rigid body") || !out.contains("rigid"),
            "{name}"
        );
        for p in plots {
            let f = dir.join(format!("{p}.svg"));
            let text = std::fs::read_to_string(&f).unwrap_or_else(|_| panic!("{name}: no {p}.svg"));
            assert!(
                text.contains("<svg") && text.len() > 1000,
                "{name}: {p}.svg"
            );
            assert!(
                out.contains(&format!("{p}.svg")),
                "{name}: {p} not reported"
            );
        }
    }
}

/// The wind tunnel fan: interference FAIL is reported with its crossing, the forced response
/// names units and peaks, the motor start reaches synchronism and the largest torque occurs
/// as twice the slip frequency passes the first mode.
#[test]
fn wind_tunnel_fan_study() {
    let v = json(&["torsion", &example("wind_tunnel_fan.toml"), "--json", "-q"]);
    let f1 = nums(&v["natural_frequencies_hz"])[1];
    let it = &v["interference"];
    assert_eq!(it["speed_of"], "fan");
    assert_eq!(it["pass"], false);
    let fails: Vec<&Value> = it["checks"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["pass"] == false)
        .collect();
    assert!(!fails.is_empty());
    for c in fails {
        assert!(c["margin_percent"].as_f64().unwrap() < 10.0);
    }
    let fr = &v["forced"];
    assert_eq!(nums(&fr["frequencies_hz"]).len(), 600);
    let p = &fr["peaks"][0];
    assert!((p["nearest_natural_frequency_hz"].as_f64().unwrap() - f1).abs() < 1e-9);
    let tr = &v["transient"];
    let ru = &tr["run_up"];
    let ts = ru["synchronised_at_s"].as_f64().unwrap();
    assert!(ts > 1.0 && ts < 20.0);
    let rpm = nums(&ru["motor_speed_rpm"]);
    assert!((rpm.last().unwrap() - 900.0).abs() < 1e-9);
    // the largest fan shaft torque comes as twice the slip frequency sweeps down through the
    // first mode (2 s f_line = f1 at the speed fraction 1 − f1/120): after the excitation has
    // come within 10 % of f1, before the motor pulls in (a swept resonance peaks late)
    let e = tr["elements"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["element"] == "fan shaft")
        .unwrap();
    let tpk = e["peak_time_s"].as_f64().unwrap();
    let times = nums(&tr["time_s"]);
    let k = times.iter().position(|t| *t >= tpk).unwrap();
    let x = rpm[k] / 900.0;
    assert!(
        x >= 1.0 - 1.1 * f1 / 120.0 && tpk <= ts,
        "speed fraction {x} at the peak, {tpk} s"
    );
}

/// The rows of the damped-root table: (damped Hz, |λ| Hz, ζ or None, category).
fn damped_table(out: &str) -> Vec<(f64, f64, Option<f64>, String)> {
    let mut lines = out.lines().skip_while(|l| *l != "damped roots:").skip(2);
    let mut rows = Vec::new();
    for l in lines.by_ref() {
        let t: Vec<&str> = l.split_whitespace().collect();
        if t.len() != 6 || t[0].parse::<usize>().is_err() {
            break;
        }
        rows.push((
            t[1].parse().unwrap(),
            t[2].parse().unwrap(),
            t[3].parse().ok(),
            t[5].to_string(),
        ));
    }
    rows
}

/// QA: the damped-root table printed only as many rows as the train has DOFs, so a train with
/// real roots (the rigid-body root 0 and an overdamped one: 4 roots for 3 DOFs) lost its highest
/// oscillatory root, 42.36 Hz. Every root is printed and agrees with numpy's state-space
/// eigenvalues (testdata/torsion/damped_roots_numpy.json, tools/torsion/damped_roots_numpy.py)
/// to the printed digits: ±0.00006 Hz for 4 decimals, ±0.000006 for ζ with 5. The wind tunnel
/// fan (11 DOFs, 12 roots in the JSON) prints all 12, its highest at 789.16 Hz included.
#[test]
fn damped_root_table_has_every_root() {
    let text = std::fs::read_to_string(repo("testdata/torsion/damped_roots_numpy.json")).unwrap();
    let want: Value = serde_json::from_str(&text).unwrap();
    let want = want["roots"].as_array().unwrap();
    let train = repo("testdata/torsion/overdamped_root.toml");
    let (code, out, err) = run(&["torsion", &train]);
    assert_eq!(code, 0, "{err}");
    let rows = damped_table(&out);
    assert_eq!(rows.len(), 4, "{out}");
    assert_eq!(
        json(&["torsion", &train, "--json"])["damped_roots"]
            .as_array()
            .unwrap()
            .len(),
        4
    );
    for ((fd, fu, z, cat), w) in rows.iter().zip(want) {
        let wd = w["damped_frequency_hz"].as_f64().unwrap();
        let wu = w["undamped_frequency_hz"].as_f64().unwrap();
        assert!((fd - wd).abs() <= 6e-5, "{fd} vs {wd}\n{out}");
        assert!((fu - wu).abs() <= 6e-5, "{fu} vs {wu}\n{out}");
        match (z, w["damping_ratio"].as_f64()) {
            (Some(z), Some(wz)) if cat != "rigid_body" => {
                assert!((z - wz).abs() <= 6e-6, "{z} vs {wz}\n{out}")
            }
            (None, _) => assert_eq!(cat, "rigid_body", "{out}"),
            other => panic!("{other:?}\n{out}"),
        }
    }
    assert_eq!(rows[0].3, "rigid_body");
    assert_eq!(rows[1].3, "overdamped");
    assert!(rows[3].0 > 42.35 && rows[3].0 < 42.37, "{out}");
    // the example: as many rows as the JSON has roots, the highest included
    let fan = example("wind_tunnel_fan.toml");
    let (code, out, err) = run(&["torsion", &fan, "-q"]);
    assert_eq!(code, 0, "{err}");
    let rows = damped_table(&out);
    let v = json(&["torsion", &fan, "--json", "-q"]);
    let roots = v["damped_roots"].as_array().unwrap();
    assert_eq!(roots.len(), 12);
    assert_eq!(rows.len(), roots.len(), "{out}");
    let top = roots[11]["undamped_frequency_hz"].as_f64().unwrap();
    assert!(
        (rows[11].1 - top).abs() <= 6e-5 && top > 789.0,
        "{top}\n{out}"
    );
    assert!(!out.contains("higher damped roots"), "{out}");
    // a chain of 25 lightly damped inertias with a damper to ground: 26 roots (λ = 0 and
    // λ = −c/J of the rigid-body mode, 24 pairs). The natural-frequency table stops after 20
    // (the rigid-body mode and 19 elastic ones), so the root table stops at the same frequency:
    // the two real roots and 19 pairs, and says that 5 are left out
    let mut t = String::new();
    for i in 0..25 {
        t += &format!("[[inertia]]\nname = \"J{i}\"\ninertia = 1\n");
        if i > 0 {
            t += &format!(
                "[[shaft]]\nname = \"k{i}\"\nfrom = \"J{}\"\nto = \"J{i}\"\nstiffness = 1e6\ndamping = 1\n",
                i - 1
            );
        }
    }
    t = t.replace(
        "[[inertia]]\nname = \"J24\"\ninertia = 1\n",
        "[[inertia]]\nname = \"J24\"\ninertia = 1\ndamping = 2\n",
    );
    let chain = tmp("damped_chain.toml");
    std::fs::write(&chain, t).unwrap();
    let (code, out, err) = run(&["torsion", chain.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let rows = damped_table(&out);
    assert_eq!(rows.len(), 21, "{out}");
    assert_eq!(rows[1].3, "overdamped");
    assert!(out.contains("… 5 higher damped roots up to"), "{out}");
}

#[test]
fn errors_and_exit_codes() {
    let bad = tmp("bad_ratio.toml");
    std::fs::write(
        &bad,
        "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"b\"\ninertia = 1\n[[gear]]\nname = \"g\"\nfrom = \"a\"\nto = \"b\"\nspeed_ratio = -3\n",
    )
    .unwrap();
    let (code, _, err) = run(&["torsion", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with("error: gear 'g'.speed_ratio: gear ratio -3 must be > 0"),
        "{err}"
    );
    let (code, _, err) = run(&["torsion", "/nonexistent/train.toml"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/train.toml"));
    // an undamped train forced at its natural frequency: a numerical failure, exit 1
    let w = 2.0_f64.sqrt() * 100.0;
    let res = tmp("resonant.toml");
    std::fs::write(
        &res,
        format!(
            "[[inertia]]\nname = \"a\"\ninertia = 1\n[[inertia]]\nname = \"b\"\ninertia = 1\n[[shaft]]\nname = \"s\"\nfrom = \"a\"\nto = \"b\"\nstiffness = 1e4\n\
             [forced]\nfrequencies = [\"{w} rad/s\"]\n[[forced.torque]]\ninertia = \"a\"\namplitude = 1\n"
        ),
    )
    .unwrap();
    let (code, _, err) = run(&["torsion", res.to_str().unwrap()]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("singular"), "{err}");
    let (code, _, _) = run(&[
        "torsion",
        &example("friswell_9_7_1_chain.toml"),
        "--modes",
        "0",
    ]);
    assert_eq!(code, 2);
}
