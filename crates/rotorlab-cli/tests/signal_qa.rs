//! Command-line regressions of the QA sweep of the measurement-side commands: inputs are
//! written by the tests; references are closed forms.

mod common;
use common::*;
use serde_json::Value;
use std::f64::consts::PI;
use std::fmt::Write;

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// `time,NAME (UNIT)` CSV of `x(t)` at `fs` for `n` samples, plus an optional keyphasor column.
fn csv(name: &str, header: &str, fs: f64, n: usize, x: impl Fn(f64) -> f64) -> String {
    let mut s = format!("time,{header}\n");
    for i in 0..n {
        let t = i as f64 / fs;
        writeln!(s, "{t},{:.10}", x(t)).unwrap();
    }
    let p = tmp(name);
    std::fs::write(&p, s).unwrap();
    p.display().to_string()
}

/// Finding 3: `signal integrate` of 1 g at 50 Hz + 0.5 g at 160 Hz (10 s, 2560 Hz, periodic) to
/// µm. The exact displacement has RMS g √(½/ω1⁴ + ⅛/ω2⁴) = 70.343 µm; the printed overall was
/// 76.93 µm RMS and 438.7 µm 0-pk (edge transients). Now the levels cover the settled part
/// (2 .. 8 s for the 2 Hz corner) and match within 0.05 % (RMS); the whole-record levels are
/// reported beside them.
#[test]
fn integrate_overall_excludes_edges() {
    let p = csv("accel.csv", "acc (g)", 2560.0, 25600, |t| {
        (2.0 * PI * 50.0 * t).cos() + 0.5 * (2.0 * PI * 160.0 * t).sin()
    });
    let v = json(&["signal", "integrate", &p, "--to", "um", "--json"]);
    let g = 9.80665;
    let (w1, w2) = (2.0 * PI * 50.0, 2.0 * PI * 160.0);
    let rms = g * 1e6 * (0.5 / w1.powi(4) + 0.125 / w2.powi(4)).sqrt();
    let got = f(&v["overall"]["rms"]);
    assert!((got / rms - 1.0).abs() < 5e-4, "{got} vs {rms}");
    assert!((f(&v["overall_interval_s"][0]) - 2.0).abs() < 1e-3, "{v}");
    assert!(f(&v["overall_whole_record"]["zero_peak"]) > f(&v["overall"]["zero_peak"]));
    let (code, out, _) = run(&["signal", "integrate", &p, "--to", "um"]);
    assert_eq!(code, 0);
    assert!(out.contains("settling time is left out"), "{out}");
}

/// Finding 7: the PSD of a velocity is in (mm/s)^2/Hz (text header and JSON), and an unknown
/// unit in a CSV header is warned about (`--units furlong` is refused).
#[test]
fn psd_units_and_unknown_header_unit() {
    let p = csv("vel.csv", "vel (mm/s)", 1000.0, 4096, |t| {
        (2.0 * PI * 50.0 * t).sin()
    });
    let v = json(&["signal", "psd", &p, "--json"]);
    assert_eq!(v["units"], "(mm/s)^2/Hz");
    let (code, out, _) = run(&["signal", "psd", &p]);
    assert_eq!(code, 0);
    assert!(out.contains("PSD ((mm/s)^2/Hz)"), "{out}");
    let q = csv(
        "furlong.csv",
        "vel (furlong/fortnight)",
        1000.0,
        4096,
        |t| (2.0 * PI * 50.0 * t).sin(),
    );
    let (code, _, err) = run(&["signal", "spectrum", &q]);
    assert_eq!(code, 0);
    assert!(err.contains("not a known engineering unit"), "{err}");
    // finding 10: a 2-sample record is refused by the PSD as by the spectrum
    let two = tmp("two.csv");
    std::fs::write(&two, "time,vel (mm/s)\n0,1.0\n0.001,2.0\n").unwrap();
    let two = two.display().to_string();
    for op in ["psd", "spectrum"] {
        let (code, _, err) = run(&["signal", op, &two]);
        assert_ne!(code, 0, "{op} accepted a 2-sample record");
        assert!(err.contains("too short"), "{op}: {err}");
    }
}

/// Finding 8: `diagnose --record` of a velocity record in in/s (unit from the header) is a
/// velocity pickup, not an accelerometer; the level is 0.1 in/s 0-pk = 1.796 mm/s RMS.
#[test]
fn diagnose_record_sensor_from_header_unit() {
    let p = csv("ips.csv", "vel (in/s)", 2560.0, 25600, |t| {
        0.1 * (2.0 * PI * 25.0 * t).cos()
    });
    let v = json(&["diagnose", "--record", &p, "--speed", "1500rpm", "--json"]);
    let point = &v["points"][0];
    assert_eq!(point["sensor"], "velocity", "{point}");
    // 0.1 in/s 0-pk = 2.54 mm/s 0-pk = 1.796 mm/s RMS (a 25 Hz tone, inside the 10–1000 Hz band)
    let rms = point["records"][0]["levels"]["velocity_rms_mm_s"]
        .as_f64()
        .unwrap();
    let want = 0.1 * 25.4 / 2f64.sqrt();
    assert!((rms - want).abs() < 1e-3 * want, "{rms} vs {want}");
}

/// Finding 11: a keyphasor FILE:CHANNEL whose file does not exist says so.
#[test]
fn keyphasor_file_not_found() {
    let p = csv("sig.csv", "vel (mm/s)", 1000.0, 2000, |t| {
        (2.0 * PI * 25.0 * t).sin()
    });
    let (code, _, err) = run(&[
        "signal",
        "order-track",
        &p,
        "--keyphasor",
        "missing_file.csv:kp",
    ]);
    assert_ne!(code, 0);
    assert!(err.contains("does not exist"), "{err}");
}

/// Finding 9: the centreline text table has the attitude-angle column of the JSON.
#[test]
fn centerline_table_has_attitude_angle() {
    let file = format!(
        "{}:gap_a,gap_b",
        repo("examples/signal-advanced/runup_gaps.csv")
    );
    let args = [
        "signal",
        "centerline",
        &file,
        "--keyphasor",
        "keyphasor",
        "--gap-sensitivity",
        "200mV/mil",
        "--rest-gaps=-7.874V,-8.6614V",
        "--clearance",
        "100um",
    ];
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("attitude (deg)"), "{out}");
    let mut j = args.to_vec();
    j.push("--json");
    let v = json(&j);
    // the last row's attitude angle as printed equals the JSON value (2 decimals)
    let last = v["points"].as_array().unwrap().last().unwrap();
    let want = format!("{:.2}", f(&last["attitude_angle_deg"]));
    let row = out.lines().last().unwrap();
    assert_eq!(row.split_whitespace().last().unwrap(), want, "{row}");
}

/// Round four: `signal integrate --to g` of a 25 µm 0-pk displacement at 50.37 Hz (10 s at
/// 2560 Hz, not periodic in the record) read 2.2757 g 0-pk for the exact 25e-6 ω²/g = 0.25534 g
/// (the mirror extension's slope kink rings at the ends after differentiation). The levels now
/// leave out 64 samples at each end and match the closed form within 0.1 % (0-pk, pk-pk) and
/// RMS within 0.1 %; once differentiated (mm/s) likewise; the whole-record levels stay beside.
#[test]
fn differentiation_levels_exclude_the_edge_ringing() {
    let (f0, a) = (50.37, 25.0);
    let p = csv("disp.csv", "d (um)", 2560.0, 25600, |t| {
        a * (2.0 * PI * f0 * t + 0.3).cos()
    });
    let w = 2.0 * PI * f0;
    for (to, peak) in [("g", a * 1e-6 * w * w / 9.80665), ("mm/s", a * 1e-3 * w)] {
        let v = json(&["signal", "integrate", &p, "--to", to, "--json"]);
        let o = &v["overall"];
        assert!((f(&o["zero_peak"]) / peak - 1.0).abs() < 1e-3, "{to}: {v}");
        assert!(
            (f(&o["peak_peak"]) / (2.0 * peak) - 1.0).abs() < 1e-3,
            "{to}: {v}"
        );
        assert!(
            (f(&o["rms"]) / (peak / 2f64.sqrt()) - 1.0).abs() < 1e-3,
            "{to}: {v}"
        );
        assert!(
            (f(&v["overall_interval_s"][0]) - 64.0 / 2560.0).abs() < 1e-9,
            "{v}"
        );
        assert!(
            f(&v["overall_whole_record"]["zero_peak"]) > 1.02 * peak,
            "{to}: {v}"
        );
    }
    let (code, out, _) = run(&["signal", "integrate", &p, "--to", "g"]);
    assert_eq!(code, 0);
    assert!(out.contains("ringing of the differentiation"), "{out}");
}

/// A MAT v5 file (little endian, uncompressed) of double column vectors.
fn write_mat(name: &str, vars: &[(&str, &[f64])]) -> String {
    let mut b = b"MATLAB 5.0 MAT-file, written by a rotorlab test".to_vec();
    b.resize(116, b' ');
    b.extend_from_slice(&[0; 8]);
    b.extend_from_slice(&0x0100u16.to_le_bytes());
    b.extend_from_slice(b"IM");
    let tag = |v: &mut Vec<u8>, ty: u32, n: usize| {
        v.extend_from_slice(&ty.to_le_bytes());
        v.extend_from_slice(&(n as u32).to_le_bytes());
    };
    for (var, x) in vars {
        let mut m = Vec::new();
        tag(&mut m, 6, 8); // miUINT32 array flags: mxDOUBLE_CLASS
        m.extend_from_slice(&6u32.to_le_bytes());
        m.extend_from_slice(&0u32.to_le_bytes());
        tag(&mut m, 5, 8); // miINT32 dimensions n × 1
        m.extend_from_slice(&(x.len() as i32).to_le_bytes());
        m.extend_from_slice(&1i32.to_le_bytes());
        tag(&mut m, 1, var.len()); // miINT8 name, padded to 8
        m.extend_from_slice(var.as_bytes());
        m.resize(m.len().div_ceil(8) * 8, 0);
        tag(&mut m, 9, 8 * x.len()); // miDOUBLE real part
        for v in *x {
            m.extend_from_slice(&v.to_le_bytes());
        }
        tag(&mut b, 14, m.len());
        b.extend_from_slice(&m);
    }
    let p = tmp(name);
    std::fs::write(&p, b).unwrap();
    p.display().to_string()
}

/// Round four: a keyphasor vector half the probe's length in one MAT file (recorded at half
/// the rate, read at the one --fs) read 3000 rpm and a 1X of 0.0002 µm for 1500 rpm and 50 µm,
/// without a word. Now an error naming both lengths; equal lengths work (1500 rpm, 50 µm).
#[test]
fn keyphasor_of_another_length_in_one_file_is_refused() {
    let fs = 5120.0;
    let n = 20480;
    let probe: Vec<f64> = (0..n)
        .map(|i| 50.0 * (2.0 * PI * 25.0 * i as f64 / fs - 1.0).cos())
        .collect();
    let kp = |rate: f64, len: usize| -> Vec<f64> {
        (0..len)
            .map(|i| {
                if (i as f64 / rate * 25.0).fract() < 0.05 {
                    5.0
                } else {
                    0.0
                }
            })
            .collect()
    };
    let bad = write_mat(
        "kp_half.mat",
        &[("probe", &probe), ("kp", &kp(fs / 2.0, n / 2))],
    );
    let (code, _, err) = run(&[
        "signal",
        "order-track",
        &format!("{bad}:probe"),
        "--keyphasor",
        "kp",
        "--fs",
        "5120Hz",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("10240 samples") && err.contains("20480"),
        "{err}"
    );
    let good = write_mat("kp_same.mat", &[("probe", &probe), ("kp", &kp(fs, n))]);
    let v = json(&[
        "signal",
        "order-track",
        &format!("{good}:probe"),
        "--keyphasor",
        "kp",
        "--fs",
        "5120Hz",
        "--revs-per-block",
        "10",
        "--json",
    ]);
    // pulses quantised to the samples (204.8 per revolution): 10-revolution blocks, 0.1 %
    let p = &v["points"][2];
    assert!((f(&p["speed_rpm"]) / 1500.0 - 1.0).abs() < 1e-3, "{p}");
    assert!(
        (f(&p["vectors"][0]["amplitude"]) / 50.0 - 1.0).abs() < 1e-3,
        "{p}"
    );
}

/// Round four, small items: the PSD overlap of an odd segment is scipy's default
/// `nperseg // 2` (1001 → 500; it was 501); a channel without a unit warns `unit_missing`
/// (`--units` silences it); a record shorter than the default spectrum frame warns
/// `single_frame`.
#[test]
fn psd_overlap_unit_missing_and_single_frame() {
    let p = csv("nounit.csv", "x", 2560.0, 5000, |t| {
        (2.0 * PI * 100.0 * t).sin()
    });
    let v = json(&["signal", "psd", &p, "--nperseg", "1001", "--json"]);
    assert_eq!(v["noverlap"], 500, "{}", v["noverlap"]);
    let codes = |v: &Value| -> Vec<String> {
        v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .map(|w| w["code"].as_str().unwrap().to_string())
            .collect()
    };
    let v = json(&["signal", "spectrum", &p, "--json"]);
    let c = codes(&v);
    assert!(c.contains(&"unit_missing".to_string()), "{c:?}");
    assert!(c.contains(&"single_frame".to_string()), "{c:?}");
    let v = json(&[
        "signal", "spectrum", &p, "--units", "g", "--nfft", "1024", "--json",
    ]);
    assert!(codes(&v).is_empty(), "{:?}", codes(&v));
}
