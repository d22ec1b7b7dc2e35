//! The command-line contract of `balance` (docs/cli.md, docs/balancing.md):
//! `rotorlab balance JOB.toml [--method least-squares|weighted|min-max] [--json] [--plot DIR]`
//! with JSON `influence_coefficients`, `corrections` (plane, mass, units, angle_deg, split),
//! `predicted_residual`, `condition_number` and `warnings`; every example in
//! examples/balancing/ runs.

mod common;
use common::*;

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// The two-plane trial-run case through the CLI: 1.96@238 and 1.06@121 within 3 % and 2°.
#[test]
fn balance_json_contract() {
    let v = json(&[
        "balance",
        &repo("examples/balancing/two_plane_trial_runs.toml"),
        "--json",
    ]);
    assert_eq!(v["command"], "balance");
    assert_eq!(v["method"], "least-squares");
    let ic = v["influence_coefficients"].as_array().unwrap();
    assert_eq!(ic.len(), 4);
    for f in [
        "sensor",
        "speed_rpm",
        "plane",
        "amplitude",
        "units",
        "angle_deg",
    ] {
        assert!(!ic[0][f].is_null(), "influence_coefficients: missing {f}");
    }
    let c = v["corrections"].as_array().unwrap();
    for f in ["plane", "mass", "units", "angle_deg"] {
        assert!(!c[0][f].is_null(), "corrections: missing {f}");
    }
    assert!(c[0]["split"].is_array() && c[1]["split"].is_null());
    for (k, (m, a)) in [(1.96, 238.0), (1.06, 121.0)].iter().enumerate() {
        let mass = c[k]["mass"].as_f64().unwrap();
        let ang = c[k]["angle_deg"].as_f64().unwrap();
        assert_eq!(c[k]["units"], "g");
        assert!(
            (mass - m).abs() / m < 0.03 && angle_diff(ang, *a) < 2.0,
            "{mass}@{ang}"
        );
    }
    let pr = v["predicted_residual"].as_array().unwrap();
    assert_eq!(pr.len(), 2);
    for f in ["sensor", "speed_rpm", "amplitude", "units", "angle_deg"] {
        assert!(!pr[0][f].is_null(), "predicted_residual: missing {f}");
    }
    assert!(v["condition_number"].as_f64().unwrap() > 1.0);
    assert!(v["warnings"].is_array());
    assert!(v["balance_quality"]["iso"]["u_per_g_mm"].as_f64().unwrap() > 0.0);
}

/// Every example runs, by each method where it applies, with its reference numbers.
#[test]
fn balance_examples() {
    let v = json(&[
        "balance",
        &repo("examples/balancing/single_plane_textbook.toml"),
        "--json",
    ]);
    let w = &v["corrections"][0];
    assert!((w["mass"].as_f64().unwrap() - 81.373).abs() < 0.001, "{w}");
    assert!((w["angle_deg"].as_f64().unwrap() - 324.462).abs() < 0.001);
    for m in ["least-squares", "weighted", "min-max"] {
        let v = json(&[
            "balance",
            &repo("examples/balancing/goodman.toml"),
            "--method",
            m,
            "--json",
        ]);
        assert_eq!(v["method"], m);
        if m != "min-max" {
            assert!((v["corrections"][0]["mass"].as_f64().unwrap() - 0.81).abs() < 0.01);
            assert!((v["corrections"][1]["mass"].as_f64().unwrap() - 1.48).abs() < 0.01);
        }
    }
    // model-based first guess on examples/pedestal_rotor.toml (resolved relative to the job)
    let v = json(&[
        "balance",
        &repo("examples/balancing/pedestal_model_first_guess.toml"),
        "--json",
    ]);
    assert!(
        v["influence_coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c["source"] == "model")
    );
    let red: Vec<f64> = v["predicted_residual"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["reduction_percent"].as_f64().unwrap())
        .collect();
    assert!(red.iter().sum::<f64>() / red.len() as f64 > 60.0, "{red:?}");
    // modal balancing, N+2
    let v = json(&[
        "balance",
        &repo("examples/balancing/modal_flexible_rotor.toml"),
        "--json",
    ]);
    assert_eq!(v["modal"]["method"], "N+2");
    assert_eq!(v["modal"]["modes"].as_array().unwrap().len(), 2);
    let w: Vec<(f64, f64)> = v["correction_kg_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| (x[0].as_f64().unwrap(), x[1].as_f64().unwrap()))
        .collect();
    let (sx, sy) = w.iter().fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
    assert!(
        sx.abs() < 1e-12 && sy.abs() < 1e-12,
        "no resultant force: {sx} {sy}"
    );
    // the human tables
    let (code, out, err) = run(&[
        "balance",
        &repo("examples/balancing/two_plane_trial_runs.toml"),
    ]);
    assert_eq!(code, 0, "{err}");
    for s in [
        "influence coefficients",
        "corrections",
        "split onto positions",
        "predicted residual",
        "ISO 21940-11",
        "condition number",
    ] {
        assert!(out.contains(s), "missing '{s}' in\n{out}");
    }
}

/// QA: the predicted residual of an exact fit (2 readings, 2 planes: zero up to round-off,
/// about 4e-14 um) printed a phase of 315.0 deg. The table prints "-" for it; the JSON keeps
/// the number (docs/balancing.md). A residual that is not zero (Goodman's least squares)
/// keeps its phase in the table.
#[test]
fn residual_phase_of_a_zero_residual() {
    let job = repo("examples/balancing/two_plane_trial_runs.toml");
    let (code, out, err) = run(&["balance", &job]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<&str>> = out
        .lines()
        .skip_while(|l| !l.starts_with("predicted residual"))
        .skip(2)
        .take_while(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().collect())
        .collect();
    assert_eq!(rows.len(), 2, "{out}");
    for r in &rows {
        assert_eq!((r[3], r[4]), ("0.0000", "-"), "{out}");
    }
    let v = json(&["balance", &job, "--json"]);
    for p in v["predicted_residual"].as_array().unwrap() {
        assert!(
            p["amplitude"].as_f64().unwrap() < 1e-12 * p["as_found_amplitude"].as_f64().unwrap()
        );
        assert!(p["angle_deg"].is_f64());
    }
    let (code, out, _) = run(&["balance", &repo("examples/balancing/goodman.toml")]);
    assert_eq!(code, 0);
    let phases: Vec<&str> = out
        .lines()
        .skip_while(|l| !l.starts_with("predicted residual"))
        .skip(2)
        .take_while(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().nth(4).unwrap())
        .collect();
    assert!(
        !phases.is_empty() && phases.iter().all(|p| p.parse::<f64>().is_ok()),
        "{out}"
    );
}

/// --plot writes the polar construction of each sensor/speed and the corrections as SVG.
#[test]
fn balance_plots() {
    let dir = tmp("balance_plots");
    let (code, out, err) = run(&[
        "balance",
        &repo("examples/balancing/two_plane_trial_runs.toml"),
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("3 polar plots written"), "{out}");
    for f in [
        "polar_S1_1480rpm.svg",
        "polar_S2_1480rpm.svg",
        "corrections.svg",
    ] {
        let s = std::fs::read_to_string(dir.join(f)).unwrap();
        let want = if f == "corrections.svg" {
            "P1"
        } else {
            "as found"
        };
        assert!(s.starts_with("<svg") && s.contains(want), "{f}");
    }
}

/// Bad input exits with 2 and names the field and value; doubtful results warn on stderr.
#[test]
fn balance_bad_input() {
    let bad = tmp("bad_angle.toml");
    std::fs::write(
        &bad,
        "[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"P\"\nradius = \"0.1 m\"\n[[sensors]]\nname = \"S\"\nunits = \"um pp\"\n[[runs]]\nname = \"a\"\nreadings = { S = \"40@720\" }\n",
    )
    .unwrap();
    let (code, _, err) = run(&["balance", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        err.contains("runs[0].readings.S") && err.contains("720"),
        "{err}"
    );
    let (code, _, err) = run(&["balance", "/nonexistent/job.toml"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/job.toml"), "{err}");
    let (code, _, _) = run(&[
        "balance",
        &repo("examples/balancing/goodman.toml"),
        "--method",
        "simplex",
    ]);
    assert_eq!(code, 2);
    // a weak trial: result with a warning on stderr and in the JSON
    let weak = tmp("weak.toml");
    std::fs::write(
        &weak,
        "[machine]\nspeed = \"3000 rpm\"\n[[planes]]\nname = \"P\"\nradius = \"0.1 m\"\n[[sensors]]\nname = \"S\"\nunits = \"um pp\"\n[[runs]]\nname = \"a\"\nreadings = { S = \"40@20\" }\n[[runs]]\nname = \"t\"\nadd = [{ plane = \"P\", weight = \"1 g@0\" }]\nreadings = { S = \"40.5@20.5\" }\n",
    )
    .unwrap();
    let (code, out, err) = run(&["balance", weak.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("warning:") && err.contains("30 %"), "{err}");
    assert!(out.contains("\"weak_trial\""));
}
