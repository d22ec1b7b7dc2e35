//! The command-line contract of `unbalance`, `frf`, `static` and `stability` (docs/cli.md):
//! JSON field names and units, checked against outside numbers where the command computes
//! one, and the errors for bad input.

mod common;
use common::*;

use serde_json::Value;

fn c(v: &Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

/// `unbalance --json` reproduces the Friswell 5.9.1 reference response (ROSS 3.1) at all four
/// speeds and nodes within 0.1 % (the acceptance tolerance; the library test holds 1e-7), with
/// the contract fields `speeds_rad_s` and `nodes[].node/x/y` as `[re, im]` metres.
#[test]
fn unbalance_json_matches_friswell_reference() {
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("testdata/reference/friswell_5_9_1.json")).unwrap(),
    )
    .unwrap();
    let u = &reference["unbalance_response"];
    let speeds: Vec<String> = u["speeds_rad_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| format!("{}rad/s", v.as_f64().unwrap()))
        .collect();
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&[
        "unbalance",
        &model,
        "--unbalance",
        "2:1e-4kg*m@0deg",
        "--speeds",
        &speeds.join(","),
        "--probe",
        "0",
        "--probe",
        "2",
        "--probe",
        "4",
        "--probe",
        "6",
        "--json",
    ]);
    assert_eq!(v["command"], "unbalance");
    let got_speeds = v["speeds_rad_s"].as_array().unwrap();
    assert_eq!(got_speeds.len(), 4);
    let nodes = v["nodes"].as_array().unwrap();
    assert_eq!(nodes.len(), 4);
    for n in nodes {
        let node = n["node"].as_u64().unwrap();
        let want = &u["response"][node.to_string()];
        for dir in ["x", "y"] {
            for k in 0..4 {
                let (re, im) = c(&n[dir][k]);
                let w = &want[dir][k];
                let (wr, wi) = (w["re"].as_f64().unwrap(), w["im"].as_f64().unwrap());
                let err = (re - wr).hypot(im - wi) / wr.hypot(wi);
                assert!(
                    err < 1e-3,
                    "node {node} {dir} speed {k}: {re}+{im}i vs {wr}+{wi}i"
                );
            }
        }
    }
    // probes: x and y at each node, pk-pk by default, phase lag in [0, 360)
    let probes = v["probes"].as_array().unwrap();
    assert_eq!(probes.len(), 8);
    assert_eq!(probes[0]["amplitude_convention"], "pk-pk");
    let (re, im) = c(&nodes[0]["x"][2]);
    let amp = probes[0]["amplitude_m"][2].as_f64().unwrap();
    assert!((amp - 2.0 * re.hypot(im)).abs() < 1e-12 * amp);
    // x = Re(X e^{iΩt}) with X real negative: the reading peaks half a turn late (180° lag)
    assert!((probes[0]["phase_lag_deg"][2].as_f64().unwrap() - 180.0).abs() < 1e-6);
}

/// Units on the command line: 100 g·mm equals 1e-4 kg·m; an rms table is pk-pk/(2√2).
#[test]
fn unbalance_units_and_conventions() {
    let model = repo("examples/friswell_5_9_1.toml");
    let base = [
        "unbalance",
        &model,
        "--speeds",
        "1000rpm,3000rpm",
        "--probe",
        "P=4:30",
        "--json",
    ];
    let mut a = base.to_vec();
    a.extend(["--unbalance", "2:1e-4kg*m@30"]);
    let mut b = base.to_vec();
    b.extend(["--unbalance", "2:100g*mm@30deg", "--amplitude", "rms"]);
    let (va, vb) = (json(&a), json(&b));
    for k in 0..2 {
        let pa = va["probes"][0]["amplitude_m"][k].as_f64().unwrap();
        let pb = vb["probes"][0]["amplitude_m"][k].as_f64().unwrap();
        assert!((pb - pa / (2.0 * 2f64.sqrt())).abs() < 1e-12 * pa);
    }
    assert_eq!(vb["probes"][0]["label"], "P");
    assert_eq!(vb["probes"][0]["angle_deg"].as_f64(), Some(30.0));
}

/// Plots and CSV are written; the text table names units.
#[test]
fn unbalance_outputs() {
    let model = repo("examples/pedestal_rotor.toml");
    let (bode, polar, orbit, shape, csv) = (
        tmp("bode.svg"),
        tmp("polar.svg"),
        tmp("orbit.svg"),
        tmp("shape.svg"),
        tmp("u.csv"),
    );
    let (code, out, err) = run(&[
        "unbalance",
        &model,
        "-u",
        "10:100g*mm@0",
        "-u",
        "16:100g*mm@180",
        "--speeds",
        "1000rpm..12000rpm:56",
        "--bode",
        bode.to_str().unwrap(),
        "--polar",
        polar.to_str().unwrap(),
        "--orbit",
        orbit.to_str().unwrap(),
        "--shape",
        shape.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("um pk-pk") && out.contains("lag deg"), "{out}");
    for p in [&bode, &polar, &orbit, &shape] {
        let s = std::fs::read_to_string(p).unwrap();
        assert!(
            s.starts_with("<svg") || s.starts_with("<?xml"),
            "{}",
            p.display()
        );
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 57);
    assert!(text.starts_with("speed_rpm,4x_amplitude_m_pkpk,4x_phase_lag_deg"));
}

/// The bad inputs named by the issue: a missing node, a reversed or empty speed range, a probe
/// angle that is not a number — exit code 2 and a message naming the problem.
#[test]
fn unbalance_bad_input() {
    let model = repo("examples/friswell_5_9_1.toml");
    let cases: [(&[&str], &str); 6] = [
        (
            &["-u", "9:1g*mm@0", "--speeds", "0..1000rpm:5"],
            "node 9 does not exist",
        ),
        (
            &["-u", "2:1g*mm@0", "--speeds", "1000rpm..0rpm:5"],
            "below START",
        ),
        (
            &["-u", "2:1g*mm@0", "--speeds", "1000rpm..2000rpm:0"],
            "speeds",
        ),
        (
            &[
                "-u",
                "2:1g*mm@0",
                "--speeds",
                "0..1000rpm:5",
                "--probe",
                "2:left",
            ],
            "angle 'left'",
        ),
        (
            &[
                "-u",
                "2:1g*mm@0",
                "--speeds",
                "0..1000rpm:5",
                "--probe",
                "12",
            ],
            "node 12",
        ),
        (&["-u", "2:1kg@0", "--speeds", "0..1000rpm:5"], "unbalance"),
    ];
    for (args, msg) in cases {
        let mut a = vec!["unbalance", model.as_str()];
        a.extend_from_slice(args);
        let (code, _, err) = run(&a);
        assert_eq!(code, 2, "{a:?}: {err}");
        assert!(err.contains(msg), "{a:?}: expected '{msg}' in: {err}");
    }
}

/// `static --json`: `nodes[].node/x_m/y_m` and `bearings[].fx_n/fy_n`; on rigid supports the
/// reactions carry the rotor weight (107.117 kg × g) split by the lever rule of the disk and
/// shaft masses (0.2 %: the model's rotor mass is printed to 3 decimals).
#[test]
fn static_json_contract() {
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&["static", &model, "--supports", "rigid", "--json"]);
    assert_eq!(v["command"], "static");
    let b = v["bearings"].as_array().unwrap();
    assert_eq!(b.len(), 2);
    let total: f64 = b.iter().map(|b| b["fy_n"].as_f64().unwrap()).sum();
    let weight = 107.117 * 9.80665;
    assert!(
        (total - weight).abs() < 1e-3 * weight,
        "{total} vs {weight}"
    );
    // lever rule: shaft (uniform, 1.5 m) mass at mid-span, disks 32.590 kg at 0.5 m and
    // 51.525 kg at 1.0 m: moment about z = 0 gives the right reaction
    let shaft = 107.117 - 32.590 - 51.525;
    let right = 9.80665 * (shaft * 0.75 + 32.590 * 0.5 + 51.525 * 1.0) / 1.5;
    assert!((b[1]["fy_n"].as_f64().unwrap() - right).abs() < 2e-3 * right);
    let nodes = v["nodes"].as_array().unwrap();
    assert!(nodes[0]["x_m"].is_number() && nodes[3]["y_m"].as_f64().unwrap() < 0.0);
    // gravity direction and loads
    let v = json(&[
        "static",
        &model,
        "--supports",
        "rigid",
        "--gravity",
        "0",
        "--load",
        "3:1kN,0",
        "--json",
    ]);
    let fx: f64 = v["bearings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b["fx_n"].as_f64().unwrap())
        .sum();
    assert!((fx + 1000.0).abs() < 1e-6, "{fx}");
    let (code, _, err) = run(&["static", &model, "--load", "3:1kN"]);
    assert_eq!(code, 2);
    assert!(err.contains("FX,FY"), "{err}");
    let (code, _, err) = run(&["static", &model, "--gravity", "9.8 m"]);
    assert_eq!(code, 2);
    assert!(err.contains("--gravity"), "{err}");
}

/// `stability --json`: per-mode `log_dec` arrays and `thresholds`; with a cross-coupling above
/// the threshold of the Jeffcott rotor the onset is found and reported.
#[test]
fn stability_json_contract() {
    let model = repo("examples/pedestal_rotor.toml");
    let v = json(&[
        "stability",
        &model,
        "--speeds",
        "0rpm..12000rpm:13",
        "--modes",
        "6",
        "--json",
        "-q",
    ]);
    assert_eq!(v["command"], "stability");
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 6);
    assert_eq!(modes[0]["log_dec"].as_array().unwrap().len(), 13);
    assert!(v["thresholds"].is_array());
    // the seal and both bearings (cross-coupling growing with speed in their tables)
    let d = v["destabilizing"].as_array().unwrap();
    assert_eq!(d.len(), 3, "{d:?}");
    assert!(
        d.iter().any(|x| x.as_str().unwrap().contains("12000 rpm")),
        "{d:?}"
    );
    for t in v["thresholds"].as_array().unwrap() {
        assert!(t["speed_rpm"].is_number() && t["frequency_hz"].is_number());
        assert!(t["whirl"].is_string() || t["whirl"].is_null());
    }
}

/// `stability --q-sweep`: Q_0 of the first forward mode; the log decrement falls with Q.
#[test]
fn stability_q_sweep() {
    let model = repo("examples/friswell_5_9_1.toml");
    let plot = tmp("q.svg");
    let v = json(&[
        "stability",
        &model,
        "--speeds",
        "0rpm,3000rpm",
        "--q-sweep",
        "0..2MN/m:9",
        "--q-speed",
        "3000rpm",
        "--q-plot",
        plot.to_str().unwrap(),
        "--json",
    ]);
    let s = &v["q_sweep"];
    let d: Vec<f64> = s["log_dec"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(d.len(), 9);
    assert!(d[8] < d[0]);
    assert_eq!(s["placement"][0]["node"], 3);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
}

/// `frf`: at zero speed (no gyroscopic coupling) the receptance matrix is reciprocal,
/// H_ij = H_ji, and a mobility is iω times the receptance.
#[test]
fn frf_contract_and_reciprocity() {
    let model = repo("examples/friswell_5_9_1.toml");
    let v = json(&[
        "frf",
        &model,
        "--input",
        "2x,4y",
        "--output",
        "2x,4y",
        "--frequencies",
        "5Hz..80Hz:16",
        "--json",
    ]);
    let pairs = v["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 4);
    assert_eq!(pairs[0]["unit"], "m/N");
    // pairs: outputs fastest: (2x<-2x), (4y<-2x), (2x<-4y), (4y<-4y)
    let (h1, h2) = (
        pairs[1]["h"].as_array().unwrap(),
        pairs[2]["h"].as_array().unwrap(),
    );
    assert_eq!(h1.len(), 16);
    for (a, b) in h1.iter().zip(h2) {
        let (a, b) = (c(a), c(b));
        assert!((a.0 - b.0).hypot(a.1 - b.1) <= 1e-9 * a.0.hypot(a.1).max(1e-30));
    }
    let m = json(&[
        "frf",
        &model,
        "--input",
        "2x",
        "--output",
        "2x",
        "--frequencies",
        "5Hz..80Hz:16",
        "--kind",
        "mobility",
        "--json",
    ]);
    let f = v["frequencies_rad_s"].as_array().unwrap();
    for k in 0..16 {
        let w = f[k].as_f64().unwrap();
        let (r, i) = c(&pairs[0]["h"][k]);
        let (mr, mi) = c(&m["pairs"][0]["h"][k]);
        assert!(
            (mr + w * i).abs() < 1e-9 * w * r.hypot(i)
                && (mi - w * r).abs() < 1e-9 * w * r.hypot(i)
        );
    }
    let (code, _, err) = run(&[
        "frf",
        &model,
        "--input",
        "2z",
        "--output",
        "2x",
        "--frequencies",
        "5Hz..80Hz:16",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("direction 'z'"), "{err}");
}

/// `stability` on the internal-damping example: one onset, forward, at the forward mode's
/// natural frequency (the onset speed Ω = ω_n (1 + c_e/c_i) is within 1 % of ω_n for this
/// lightly damped rotor); `--shape` plots the mode at the onset.
#[test]
fn stability_internal_damping_onset() {
    let model = repo("examples/internal_damping_rotor.toml");
    let shape = tmp("onset.svg");
    let v = json(&[
        "stability",
        &model,
        "--speeds",
        "0rpm..8000rpm:33",
        "--modes",
        "4",
        "--shape",
        shape.to_str().unwrap(),
        "--json",
    ]);
    let t = &v["onset"];
    assert_eq!(t["kind"], "onset");
    assert_eq!(t["whirl"], "forward");
    assert_eq!(t["converged"], true);
    let (speed_hz, f) = (
        t["speed_rpm"].as_f64().unwrap() / 60.0,
        t["frequency_hz"].as_f64().unwrap(),
    );
    assert!((speed_hz - f).abs() < 0.01 * f, "{speed_hz} Hz vs {f} Hz");
    assert!(t["shape"].as_array().unwrap().len() >= 11);
    assert_eq!(v["stable"], false);
    assert!(v["destabilizing"][0].as_str().unwrap().contains("internal"));
    assert!(
        std::fs::read_to_string(&shape)
            .unwrap()
            .contains("Onset of instability")
    );
}

/// QA issue 2: the unbalance response of the unstable QA fan (testdata/qa/m2_unstable_fan.toml;
/// ROSS: smallest log dec −0.031059 at 5000 rpm, testdata/ross/qa_m2_log_dec.json) warns
/// `unstable_at_speed` in the JSON warnings and on stderr, naming the range and the log dec
/// (printed to 4 decimals); the amplitudes are the formal solution and stay as they are; a
/// synchronous FRF over the same speeds and an FRF at 6000 rpm warn too, a stable friswell
/// sweep does not.
#[test]
fn unstable_rotor_forced_response_is_warned_about() {
    let model = repo("testdata/qa/m2_unstable_fan.toml");
    let args = [
        "unbalance",
        &model,
        "-u",
        "16:200g*mm",
        "--speeds",
        "5000rpm..7000rpm:5",
        "--probe",
        "16",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&with_json);
    let w = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|w| w["code"] == "unstable_at_speed")
        .expect("unstable_at_speed");
    let msg = w["message"].as_str().unwrap();
    assert!(
        msg.contains("5000.0–7000.0 rpm") && msg.contains("-0.0311"),
        "{msg}"
    );
    let (code, _, err) = run(&args);
    assert_eq!(code, 0);
    assert!(err.contains("unstable"), "{err}");
    for extra in [
        &["--synchronous", "--frequencies", "5000rpm..7000rpm:5"][..],
        &["--speed", "6000rpm", "--frequencies", "50Hz..150Hz:5"][..],
    ] {
        let mut a = vec![
            "frf",
            model.as_str(),
            "--input",
            "16x",
            "--output",
            "16x",
            "--json",
        ];
        a.extend_from_slice(extra);
        let v = json(&a);
        assert!(
            v["warnings"]
                .as_array()
                .unwrap()
                .iter()
                .any(|w| w["code"] == "unstable_at_speed"),
            "{a:?}: {}",
            v["warnings"]
        );
    }
    let stable = json(&[
        "unbalance",
        &repo("examples/friswell_5_9_1.toml"),
        "-u",
        "2:1e-4kg*m",
        "--speeds",
        "0rpm..4000rpm:9",
        "--json",
    ]);
    assert!(
        !stable["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w["code"] == "unstable_at_speed")
    );
}

/// `frf --force`: the response to a harmonic force F = 100 N at a 30° lead at 2x is F times
/// the receptance column of 2x (linearity; 1e-9), at the speed given, which the JSON names
/// (`speed_rpm`, documented as kept; QA: it was missing with `--force`).
#[test]
fn frf_force_response_is_force_times_receptance() {
    let model = repo("examples/friswell_5_9_1.toml");
    let common = [
        "--output",
        "2x,4y",
        "--frequencies",
        "5Hz..80Hz:8",
        "--speed",
        "3000rpm",
        "--json",
        "-q",
    ];
    let mut a = vec!["frf", model.as_str(), "--input", "2x"];
    a.extend(common);
    let h = json(&a);
    let mut b = vec!["frf", model.as_str(), "--force", "2x:100N@30"];
    b.extend(common);
    let r = json(&b);
    for v in [&r, &h] {
        assert!(
            (v["speed_rpm"].as_f64().unwrap() - 3000.0).abs() < 1e-9,
            "{}",
            v["speed_rpm"]
        );
    }
    let f = (
        100.0 * 30f64.to_radians().cos(),
        100.0 * 30f64.to_radians().sin(),
    );
    for (o, out) in r["outputs"].as_array().unwrap().iter().enumerate() {
        for k in 0..8 {
            let (hr, hi) = c(&h["pairs"][o]["h"][k]);
            let (xr, xi) = c(&out["response"][k]);
            let (er, ei) = (f.0 * hr - f.1 * hi, f.0 * hi + f.1 * hr);
            assert!(
                (xr - er).hypot(xi - ei) <= 1e-9 * er.hypot(ei),
                "output {o}, frequency {k}: {xr} {xi} vs {er} {ei}"
            );
        }
    }
}
