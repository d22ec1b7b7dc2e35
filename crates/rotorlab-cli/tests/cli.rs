//! The command-line contract (docs/cli.md): commands, flags, JSON field names, exit codes.

mod common;
use common::*;

use serde_json::Value;

/// `modal --json`: modes ascending in damped frequency with the contract fields; values match
/// the Friswell 5.9.1 reference (ROSS 3.1.0) within 0.1 %.
#[test]
fn modal_json_contract() {
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&[
        "modal", &model, "--speed", "4000rpm", "--modes", "8", "--json",
    ]);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("testdata/reference/friswell_5_9_1.json")).unwrap(),
    )
    .unwrap();
    let want = reference["results"]["modal"][2]["damped_natural_frequency_rad_s"]
        .as_array()
        .unwrap();
    let whirl = reference["results"]["modal"][2]["whirl"]
        .as_array()
        .unwrap();
    let mut last = 0.0;
    for (i, m) in modes.iter().enumerate() {
        for f in [
            "damped_frequency_hz",
            "damped_frequency_rad_s",
            "undamped_frequency_hz",
            "log_dec",
            "damping_ratio",
            "whirl",
            "category",
        ] {
            assert!(m.get(f).is_some(), "mode {i} lacks {f}");
        }
        let wd = m["damped_frequency_rad_s"].as_f64().unwrap();
        assert!(wd >= last);
        last = wd;
        let w = want[i].as_f64().unwrap();
        assert!((wd - w).abs() < 1e-3 * w);
        assert!(
            (m["damped_frequency_hz"].as_f64().unwrap() * 2.0 * std::f64::consts::PI - wd).abs()
                < 1e-9 * wd
        );
        assert_eq!(
            m["whirl"].as_str().unwrap(),
            whirl[i].as_str().unwrap().to_lowercase()
        );
        assert_eq!(m["category"].as_str().unwrap(), "zero_damped");
    }
    assert_eq!(v["speed_rpm"].as_f64().unwrap(), 4000.0);
    assert!(v["rotorlab_version"].is_string());
}

/// `campbell --json`: speeds_rpm, tracked modes with per-speed arrays, critical speeds with
/// speed_rpm/order/whirl/log_dec; Nelson–McVaugh 1× critical speeds within 1 %.
#[test]
fn campbell_json_contract() {
    let model = repo("examples/nelson_mcvaugh.toml");
    let v = json(&[
        "campbell",
        &model,
        "--speeds",
        "0rpm..100000rpm:81",
        "--modes",
        "8",
        "--orders",
        "1",
        "--json",
    ]);
    let speeds = v["speeds_rpm"].as_array().unwrap();
    assert_eq!(speeds.len(), 81);
    assert_eq!(speeds[80].as_f64().unwrap(), 100000.0);
    for m in v["modes"].as_array().unwrap() {
        assert_eq!(m["damped_frequency_hz"].as_array().unwrap().len(), 81);
        assert_eq!(m["log_dec"].as_array().unwrap().len(), 81);
        assert!(m.get("whirl").is_some());
    }
    let crit = v["critical_speeds"].as_array().unwrap();
    let want = [15470.0, 17159.0, 46612.0, 49983.0, 64752.0, 96457.0];
    assert!(crit.len() >= 6);
    for (c, w) in crit.iter().zip(want) {
        for f in ["speed_rpm", "order", "whirl", "log_dec"] {
            assert!(c.get(f).is_some(), "critical speed lacks {f}");
        }
        assert!(
            (c["speed_rpm"].as_f64().unwrap() - w).abs() < 0.01 * w,
            "{c} vs {w}"
        );
        assert_eq!(c["order"].as_f64().unwrap(), 1.0);
    }
}

/// `ucs --json`: the support stiffness values and the critical speeds per mode.
#[test]
fn ucs_json_contract() {
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&["ucs", &model, "--stiffness", "1e5..1e9:9", "--json"]);
    let k = v["support_stiffness_n_m"].as_array().unwrap();
    assert_eq!(k.len(), 9);
    assert!((k[4].as_f64().unwrap() - 1e7).abs() < 1e-3);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 4);
    for m in modes {
        assert_eq!(m["critical_speeds_rpm"].as_array().unwrap().len(), 9);
    }
    // critical speeds rise with support stiffness
    let c: Vec<f64> = modes[0]["critical_speeds_rpm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(c.windows(2).all(|w| w[1] > w[0]));
}

/// A ROSS-saved rotor is accepted directly, and `convert` produces a native file with the same
/// frequencies.
#[test]
fn ross_model_and_convert() {
    let ross = repo("testdata/reference/ross_features_example.ross.toml");
    let a = json(&[
        "modal", &ross, "--speed", "500rad/s", "--modes", "10", "--json",
    ]);
    let out = tmp("features.toml");
    let (code, _, err) = run(&["convert", &ross, out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(!text.contains("ross_version"), "converted file is native");
    let b = json(&[
        "modal",
        out.to_str().unwrap(),
        "--speed",
        "500rad/s",
        "--modes",
        "10",
        "--json",
    ]);
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(repo(
            "testdata/reference/ross_features_example.results.json",
        ))
        .unwrap(),
    )
    .unwrap();
    let want = reference["results"][1]["damped_natural_frequency_rad_s"]
        .as_array()
        .unwrap();
    let osc = |v: &Value| -> Vec<f64> {
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|m| m["damped_frequency_rad_s"].as_f64().unwrap() > 0.0)
            .map(|m| m["damped_frequency_rad_s"].as_f64().unwrap())
            .collect()
    };
    let (fa, fb) = (osc(&a), osc(&b));
    for (i, w) in want.iter().enumerate() {
        let w = w.as_f64().unwrap();
        assert!((fa[i] - w).abs() < 1e-6 * w);
        assert!((fb[i] - fa[i]).abs() < 1e-12 * w, "converted model differs");
    }
    // and to JSON
    let outj = tmp("features.json");
    assert_eq!(run(&["convert", &ross, outj.to_str().unwrap()]).0, 0);
    let c = json(&[
        "modal",
        outj.to_str().unwrap(),
        "--speed",
        "500rad/s",
        "--modes",
        "10",
        "--json",
    ]);
    assert!((osc(&c)[0] - fa[0]).abs() < 1e-12 * fa[0]);
}

#[test]
fn speeds_without_units_are_refused() {
    let model = repo("examples/friswell_5_9_1.toml");
    let (code, _, err) = run(&["modal", &model, "--speed", "3000"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--speed") && err.contains("rpm") && err.contains("no unit"),
        "{err}"
    );
    let (code, _, err) = run(&["campbell", &model, "--speeds", "0..3000:5"]);
    assert_eq!(code, 2);
    assert!(err.contains("--speeds"), "{err}");
    let (code, _, err) = run(&["campbell", &model, "--speeds", "3000rpm,1000rpm"]);
    assert_eq!(code, 2);
    assert!(err.contains("increasing"), "{err}");
}

/// QA: `unbalance --speeds 0rpm..1000rpm:100000000` ran for hours and would have needed
/// gigabytes. Every `START..STOP:COUNT` list is refused above 1 000 000 points (the limit of
/// `rotorlab_core::units::parse_list`) before anything is allocated, with the flag and the
/// count in the message; so is a `bearing --speeds` x `--whirl` table above that size.
/// A plot path with an extension other than .svg or .png is refused (it was written as SVG
/// under the misleading name); no extension still gives SVG.
#[test]
fn plot_extension_is_checked() {
    let model = repo("examples/friswell_5_9_1.toml");
    let dir = std::env::temp_dir().join(format!("rotorlab-plotext-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let pdf = dir.join("campbell.pdf");
    let (code, _, err) = run(&["campbell", &model, "--plot", pdf.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains(".pdf") && err.contains("SVG (.svg) or PNG (.png)"),
        "{err}"
    );
    assert!(!pdf.exists());
    let bare = dir.join("campbell");
    let (code, _, err) = run(&["campbell", &model, "--plot", bare.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&bare).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(text.starts_with("<svg"), "{}", &text[..40.min(text.len())]);
}

#[test]
fn huge_sweeps_are_refused() {
    let model = repo("examples/friswell_5_9_1.toml");
    let huge = "0rpm..1000rpm:100000000";
    for (args, flag) in [
        (vec!["unbalance", &model, "--speeds", huge], "--speeds"),
        (vec!["campbell", &model, "--speeds", huge], "--speeds"),
        (
            vec![
                "frf",
                &model,
                "--input",
                "2x",
                "--output",
                "2x",
                "--frequencies",
                "1Hz..100Hz:100000000",
            ],
            "--frequencies",
        ),
        (
            vec!["ucs", &model, "--stiffness", "1e5..1e9:100000000"],
            "--stiffness",
        ),
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.starts_with(&format!("error: {flag}:"))
                && err.contains("100000000 points")
                && err.contains("at most 1000000"),
            "{args:?}: {err}"
        );
    }
    let def = repo("examples/bearings/short_friswell_p181.toml");
    let (code, _, err) = run(&["bearing", &def, "--speeds", huge, "--load", "525N"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.starts_with("error: --speeds:") && err.contains("100000000 points"),
        "{err}"
    );
    let def = repo("examples/bearings/labyrinth_ross_rotor_teeth.toml");
    let (code, _, err) = run(&[
        "bearing",
        &def,
        "--speeds",
        "0rpm..1000rpm:2000",
        "--whirl",
        "0Hz..100Hz:1000",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--whirl") && err.contains("2000000 points") && err.contains("1000000"),
        "{err}"
    );
}

#[test]
fn bad_files_give_clear_errors() {
    let (code, _, err) = run(&["modal", "no/such/model.toml", "--speed", "0rpm"]);
    assert_eq!(code, 2);
    assert!(err.contains("no/such/model.toml"), "{err}");
    let bad = tmp("bad.toml");
    std::fs::write(
        &bad,
        "[[shaft]]\nlength = \"1 m\"\nod = \"10 mm\"\nid = \"20 mm\"\nmaterial = \"steel\"\n",
    )
    .unwrap();
    let (code, _, err) = run(&["modal", bad.to_str().unwrap(), "--speed", "0rpm"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("shaft[0].od") && err.contains("larger than the inner"),
        "{err}"
    );
    assert!(!err.contains("panicked"));
}

/// A rotor model given to every command that reads another kind of file: exit 2, and the
/// error names the commands that read a rotor model.
#[test]
fn wrong_kind_of_file_names_the_right_command() {
    let rotor = repo("examples/pedestal_rotor.toml");
    for args in [
        vec!["bearing", &rotor, "--speeds", "1000rpm"],
        vec!["torsion", &rotor],
        vec!["balance", &rotor],
        vec!["diagnose", &rotor],
        vec!["linear", &rotor],
        vec!["signal", "trend", &rotor],
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("looks like a rotor model"), "{args:?}: {err}");
    }
}

#[test]
fn plots_demo_and_linear() {
    let model = repo("examples/three_mass_rotor.toml");
    let svg = tmp("modes.svg");
    let (code, out, err) = run(&["modal", &model, "--plot", svg.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("Modal analysis"));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("Mode 1"));
    let dir = tmp("demo");
    let (code, out, err) = run(&[
        "demo",
        "--example",
        "friswell",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("critical speeds"));
    for f in [
        "campbell.svg",
        "campbell.json",
        "mode_shapes.svg",
        "modal.json",
        "ucs.svg",
        "ucs.json",
        "friswell.toml",
    ] {
        assert!(dir.join(f).exists(), "demo did not write {f}");
    }
    let v = json(&["linear", &repo("examples/linear_2dof.toml"), "--json"]);
    assert_eq!(v["roots"].as_array().unwrap().len(), 2);
    assert_eq!(v["response"].as_array().unwrap().len(), 40);
    let info = json(&["info", &repo("examples/pedestal_rotor.toml"), "--json"]);
    assert_eq!(info["ndof"].as_u64().unwrap(), 4 * 27 + 2 * 2);
}

/// `convert` into another folder keeps the bearing definition files reachable (QA: the
/// relative `file =` paths were copied unchanged and `info` on the output failed). The
/// property: the rewritten reference, read from the output's folder, is the same file as the
/// original read from the example's folder, and the converted model gives the same modal
/// frequencies (to 1e-12 relative: the same numbers through the same code).
#[test]
fn convert_rebases_bearing_files() {
    let src = repo("examples/rotor_on_fluid_film_bearings.toml");
    let out = tmp("convert-rebase/deep/ff.toml");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    let (code, _, err) = run(&["convert", &src, out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let written: toml::Value = toml::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let want =
        std::fs::canonicalize(repo("examples/bearings/plain_two_axial_groove.toml")).unwrap();
    for b in written["bearings"].as_array().unwrap() {
        let f = b["bearing"]["file"].as_str().unwrap();
        assert!(!std::path::Path::new(f).is_absolute(), "{f}");
        let got = std::fs::canonicalize(out.parent().unwrap().join(f)).unwrap();
        assert_eq!(got, want, "{f}");
    }
    let freqs = |m: &str| -> Vec<f64> {
        json(&["modal", m, "--modes", "4", "--json"])["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["damped_frequency_hz"].as_f64().unwrap())
            .collect()
    };
    let (a, b) = (freqs(&src), freqs(out.to_str().unwrap()));
    assert_eq!(a.len(), 4);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-12 * x.abs().max(1.0), "{a:?} vs {b:?}");
    }
}

/// `convert x.toml x.toml` is refused instead of overwriting the input and dropping its
/// comments (QA), also when the two paths are spelled differently; `stability --q-nodes`,
/// `--q-speed` or `--q-plot` without `--q-sweep` are refused instead of ignored (QA).
#[test]
fn convert_onto_its_input_and_q_flags_without_a_sweep_are_refused() {
    let dir = tmp("convert-same");
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("m.toml");
    std::fs::copy(repo("examples/three_mass_rotor.toml"), &f).unwrap();
    let before = std::fs::read_to_string(&f).unwrap();
    let other = dir.join(".").join("m.toml");
    for out in [f.to_str().unwrap(), other.to_str().unwrap()] {
        let (code, _, err) = run(&["convert", f.to_str().unwrap(), out]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("is the input file"), "{err}");
    }
    assert_eq!(std::fs::read_to_string(&f).unwrap(), before);
    let m = repo("examples/pedestal_rotor.toml");
    for extra in [
        ["--q-nodes", "5"],
        ["--q-speed", "3000rpm"],
        ["--q-plot", "q.svg"],
    ] {
        let mut args = vec!["stability", m.as_str(), "--speeds", "0rpm..3000rpm:3"];
        args.extend(extra);
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains("--q-sweep"), "{err}");
    }
}

/// A model's own warnings (here `implausible_geometry` for `od = "50"`, a 50 m shaft) reach
/// the JSON `warnings` of the analysis, not only stderr.
#[test]
fn model_warnings_reach_the_json() {
    let p = tmp("bare50.toml");
    std::fs::write(
        &p,
        "[[shaft]]\nlength = \"1 m\"\nod = \"50\"\nmaterial = \"steel\"\n[[bearings]]\nz = \"0 m\"\nk = \"10 MN/m\"\n[[bearings]]\nz = \"1 m\"\nk = \"10 MN/m\"\n",
    )
    .unwrap();
    let v = json(&["modal", p.to_str().unwrap(), "--speed", "0rpm", "--json"]);
    let n = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|w| w["code"] == "implausible_geometry")
        .count();
    assert_eq!(n, 3, "{}", v["warnings"]);
}

/// A missing input file is reported once, with its path (QA: "x.csv: No such file or directory
/// (os error 2): No such file or directory (os error 2)"), exit 2.
#[test]
fn a_missing_file_is_reported_once() {
    let (code, _, err) = run(&[
        "diagnose",
        "--record",
        "no-such-file.csv",
        "--speed",
        "1500rpm",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no-such-file.csv"), "{err}");
    assert_eq!(err.matches("os error 2").count(), 1, "{err}");
}

/// QA issue 5: `info` prints component names as written (bearing `NDE` was printed `'nde'`),
/// and `--speed` without `--export` is refused like other flag dependencies
/// (`stability --q-nodes` needs `--q-sweep`) instead of being ignored.
#[test]
fn info_keeps_names_and_refuses_speed_without_export() {
    let model = repo("testdata/qa/m2_unstable_fan.toml");
    let (code, out, _) = run(&["info", &model]);
    assert_eq!(code, 0);
    assert!(
        out.contains("bearing 'NDE' to ground") && out.contains("seal 'seal' to ground"),
        "{out}"
    );
    let v = json(&["info", &model, "--json"]);
    let comps: Vec<String> = v["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|n| n["components"].as_array().unwrap().clone())
        .map(|c| c.as_str().unwrap().to_string())
        .collect();
    assert!(comps.iter().any(|c| c.contains("'DE'")), "{comps:?}");
    let (code, _, err) = run(&["info", &model, "--speed", "1000rpm"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--export"), "{err}");
    let f = tmp("info_speed_export.toml");
    let (code, _, err) = run(&[
        "info",
        &model,
        "--speed",
        "1000rpm",
        "--export",
        f.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
}
