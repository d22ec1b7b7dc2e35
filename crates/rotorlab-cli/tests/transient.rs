//! The command-line contract of `transient` (docs/cli.md, docs/transient.md):
//! `rotorlab transient MODEL (--speed S | --run-up A..B) --duration T [-u NODE:MAG@ANGLE]...
//! [--dt] [--gravity] [--output NODES] [--modes N|full] [--method newmark|hht:A] [--json]
//! [--csv FILE] [--plot DIR]`; every command of examples/transient/README.md runs here.

mod common;
use common::*;

use serde_json::Value;

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The run-up example: JSON fields with units, the 1X envelope with the steady-state overlay,
/// plots and table. The run-up peak of the disk's y envelope is within 10% of the steady-state
/// peak and comes after it in speed but by less than 10% of the speed (the rotor passes the
/// first critical in finite time; the sweep rate is moderate: the amplitudes of a run-up at
/// this rate are close to steady, as the table of the example shows).
#[test]
fn run_up_example() {
    let model = repo("examples/rotor_on_fluid_film_bearings.toml");
    let dir = tmp("transient_runup_plots");
    let _ = std::fs::remove_dir_all(&dir);
    let args = [
        "transient",
        &model,
        "--run-up",
        "500rpm..6000rpm",
        "--duration",
        "5s",
        "-u",
        "6:200g*mm@0",
        "--output",
        "6,1",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&with_json);
    assert_eq!(v["command"], "transient");
    let t = nums(&v["time_s"]);
    let s = nums(&v["speed_rpm"]);
    assert_eq!(t.len(), s.len());
    assert!((t[t.len() - 1] - 5.0).abs() < 1e-9);
    assert!((s[0] - 500.0).abs() < 1e-9 && (s[s.len() - 1] - 6000.0).abs() < 1e-6);
    assert_eq!(v["order"], "modal");
    assert!(v["modal_truncation_error"].as_f64().unwrap() <= 0.01);
    let n6 = &v["nodes"][0];
    assert_eq!(n6["node"], 6);
    assert_eq!(nums(&n6["x_m"]).len(), t.len());
    assert_eq!(nums(&n6["y_m"]).len(), t.len());
    let e = &n6["envelope"];
    let sp = nums(&e["speed_rpm"]);
    let amp = nums(&e["y_1x_m"]);
    let st = nums(&e["steady_y_m"]);
    assert_eq!(sp.len(), amp.len());
    assert_eq!(sp.len(), st.len());
    assert!(sp.windows(2).all(|w| w[1] > w[0]));
    let imax = |v: &[f64]| (0..v.len()).max_by(|a, b| v[*a].total_cmp(&v[*b])).unwrap();
    let (ia, is) = (imax(&amp), imax(&st));
    eprintln!(
        "run-up peak {:.4e} at {:.0} rpm, steady {:.4e} at {:.0} rpm",
        amp[ia], sp[ia], st[is], sp[is]
    );
    assert!((amp[ia] / st[is] - 1.0).abs() < 0.1);
    assert!(sp[ia] >= sp[is] - 50.0 && sp[ia] < 1.1 * sp[is]);
    let sum = &n6["summary"];
    assert!(sum["max_radius_m"].as_f64().unwrap() > 1e-6);
    assert!(v["warnings"].as_array().is_some());
    // table and plots
    let mut with_plot = args.to_vec();
    let d = dir.to_string_lossy().to_string();
    with_plot.extend(["--plot", &d]);
    let (code, out, err) = run(&with_plot);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("max radius") && out.contains("steady-state peak"),
        "{out}"
    );
    for f in ["time_traces.svg", "orbit.svg", "envelope.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(svg.starts_with("<svg") || svg.contains("<svg"), "{f}");
    }
}

/// Constant speed: after the start transient the last revolution's 1X x and y at the disk
/// equal `rotorlab unbalance` at that speed (0.1% and 0.1°: the default step gives about 70
/// steps per revolution, whose frequency warping (Ωh)²/12 = 7e-4 changes this response by
/// about 3e-4).
#[test]
fn constant_speed_matches_unbalance_command() {
    let model = repo("examples/rotor_on_fluid_film_bearings.toml");
    let v = json(&[
        "transient",
        &model,
        "--speed",
        "3000rpm",
        "--duration",
        "2s",
        "-u",
        "6:200g*mm@30",
        "--output",
        "6",
        "--json",
    ]);
    let u = json(&[
        "unbalance",
        &model,
        "-u",
        "6:200g*mm@30",
        "--speeds",
        "3000rpm",
        "--nodes",
        "6",
        "--json",
    ]);
    let un = u["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["node"] == 6)
        .unwrap();
    let s = &v["nodes"][0]["summary"];
    for c in ["x", "y"] {
        let z = nums(&un[c][0]);
        let amp = z[0].hypot(z[1]);
        let lag = (-z[1].atan2(z[0])).to_degrees().rem_euclid(360.0);
        let a = s[format!("final_{c}_1x_m")].as_f64().unwrap();
        let l = s[format!("final_{c}_phase_lag_deg")].as_f64().unwrap();
        eprintln!("{c}: {a:.6e} vs {amp:.6e}, lag {l:.3} vs {lag:.3}");
        assert!((a / amp - 1.0).abs() < 1e-3, "{c}: {a} vs {amp}");
        assert!(
            ((l - lag + 540.0).rem_euclid(360.0) - 180.0).abs() < 0.1,
            "{c}: {l} vs {lag}"
        );
    }
}

/// The Friswell example with gravity and a CSV: columns with units, starts at the static sag.
#[test]
fn friswell_gravity_csv() {
    let model = repo("examples/friswell_5_9_1.toml");
    let csv = tmp("transient_friswell.csv");
    let c = csv.to_string_lossy().to_string();
    let (code, out, err) = run(&[
        "transient",
        &model,
        "--run-up",
        "0rpm..4000rpm",
        "--duration",
        "1s",
        "-u",
        "2:100g*mm@0",
        "--gravity",
        "--output",
        "2,4",
        "--csv",
        &c,
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("gravity on"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,speed_rpm,node2_x_m,node2_y_m,node4_x_m,node4_y_m"
    );
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(first[0], 0.0);
    // the static sag at t = 0 (negative y)
    assert!(first[3] < -1e-6, "{first:?}");
}

/// Bad input: exit code 2 and a message naming the flag and the value.
#[test]
fn bad_input() {
    let model = repo("examples/three_mass_rotor.toml");
    let base = ["transient", model.as_str(), "--speed", "3000rpm"];
    for (extra, want) in [
        (
            vec!["--duration", "0s", "-u", "1:1g*mm"],
            "--duration: '0s'",
        ),
        (
            vec!["--duration", "-1s", "-u", "1:1g*mm"],
            "--duration: '-1s'",
        ),
        (vec!["--duration", "NaNs", "-u", "1:1g*mm"], "--duration"),
        (
            vec!["--duration", "1s", "-u", "1:1g*mm", "--dt", "0s"],
            "--dt: '0s'",
        ),
        (
            vec!["--duration", "1s", "-u", "1:1g*mm", "--dt", "1e-9s"],
            "more than the limit",
        ),
        (vec!["--duration", "1s"], "no forcing"),
        (
            vec!["--duration", "1s", "-u", "9:1g*mm"],
            "node 9 does not exist",
        ),
        (
            vec!["--duration", "1s", "-u", "1:1g*mm", "--output", "7"],
            "node 7 does not exist",
        ),
        (
            vec!["--duration", "1s", "-u", "1:1g*mm", "--method", "hht:-0.5"],
            "--method",
        ),
        (
            vec!["--duration", "1s", "-u", "1:1g*mm", "--modes", "0"],
            "--modes: '0'",
        ),
    ] {
        let mut args = base.to_vec();
        args.extend(extra.iter().copied());
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    // --speed and --run-up exclude each other; a ramp must change speed
    let (code, _, err) = run(&[
        "transient",
        &model,
        "--run-up",
        "100rpm..100rpm",
        "--duration",
        "1s",
        "-u",
        "1:1g*mm",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--run-up"), "{err}");
}

/// HHT-α runs and, at constant speed on the damped example, gives the same steady state
/// (its numerical damping acts on the decaying transient, not on the forced 1X response at
/// 70 steps per revolution: within 0.5%).
#[test]
fn hht_option() {
    let model = repo("examples/rotor_on_fluid_film_bearings.toml");
    let get = |m: &str| {
        let v = json(&[
            "transient",
            &model,
            "--speed",
            "3000rpm",
            "--duration",
            "2s",
            "-u",
            "6:200g*mm@30",
            "--output",
            "6",
            "--method",
            m,
            "--json",
        ]);
        assert_eq!(v["method"], if m == "newmark" { "newmark" } else { "hht" });
        v["nodes"][0]["summary"]["final_y_1x_m"].as_f64().unwrap()
    };
    let (a, b) = (get("newmark"), get("hht:-0.05"));
    assert!((a / b - 1.0).abs() < 5e-3, "{a} vs {b}");
}

/// `--rub`: the contact statistics in the JSON and the table; bad specifications are refused.
#[test]
fn rub_flag() {
    let model = repo("examples/rotor_on_fluid_film_bearings.toml");
    let v = json(&[
        "transient",
        &model,
        "--speed",
        "4900rpm",
        "--duration",
        "0.5s",
        "-u",
        "6:200g*mm@0",
        "--output",
        "6",
        "--rub",
        "6:4um:50MN/m:0.1",
        "--json",
    ]);
    let r = &v["rub"];
    assert_eq!(r["rub"]["node"], 6);
    assert!((r["rub"]["clearance_m"].as_f64().unwrap() - 4e-6).abs() < 1e-15);
    assert!((r["rub"]["stiffness_n_m"].as_f64().unwrap() - 5e7).abs() < 1e-3);
    assert!(r["contact_steps"].as_u64().unwrap() > 0);
    assert_eq!(r["newton_unconverged_steps"], 0);
    // the orbit is held near the clearance: the largest radius exceeds it by the penetration
    let pen = r["max_penetration_m"].as_f64().unwrap();
    let rmax = v["nodes"][0]["summary"]["max_radius_m"].as_f64().unwrap();
    assert!(
        (rmax - 4e-6 - pen).abs() < 1e-9 * rmax.max(1e-6) + 1e-12,
        "{rmax} {pen}"
    );
    for (spec, want) in [
        ("6:4um", "NODE:CLEARANCE:STIFFNESS"),
        ("6:0um:50MN/m", "clearance"),
        ("6:4um:-5MN/m", "stiffness"),
        ("6:4um:50MN/m:-0.1", "friction"),
        ("99:4um:50MN/m", "node 99 does not exist"),
    ] {
        let (code, _, err) = run(&[
            "transient",
            &model,
            "--speed",
            "3000rpm",
            "--duration",
            "0.1s",
            "-u",
            "6:1g*mm",
            "--rub",
            spec,
        ]);
        assert_eq!(code, 2, "{spec}: {err}");
        assert!(err.contains(want), "{spec}: {err}");
    }
}
