//! The command-line contract of `rotorlab signal` (docs/cli.md#signal, docs/signals.md): the
//! CWRU files, the example run-up (examples/signal/runup.csv, tools/signal/example_runup.py) and
//! generated signals with known content.

mod common;
use common::*;
use serde_json::Value;
use std::f64::consts::PI;
use std::fmt::Write as _;

fn cwru(file: &str) -> String {
    let local = std::path::PathBuf::from(repo("../shared/data/cwru")).join(file);
    if local.exists() {
        return local.display().to_string();
    }
    format!("/work/shared/data/cwru/{file}")
}

fn arr(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// A CSV with a time column and one channel.
fn write_csv(name: &str, header: &str, fs: f64, x: &[f64]) -> String {
    let p = tmp(name);
    let mut s = format!("time (s),{header}\n");
    for (i, v) in x.iter().enumerate() {
        writeln!(s, "{:.10},{v}", i as f64 / fs).unwrap();
    }
    std::fs::write(&p, s).unwrap();
    p.display().to_string()
}

/// `signal info` lists the CWRU variables, their length and the stored RPM.
#[test]
fn signal_info_cwru_and_uff() {
    let v = json(&[
        "signal",
        "info",
        &cwru("130_outer_race_007_at6_0hp_12k_de.mat"),
        "--json",
    ]);
    assert_eq!(v["command"], "signal info");
    assert_eq!(v["format"], "mat");
    let names: Vec<&str> = v["channels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["X130_DE_time", "X130_FE_time", "X130_BA_time"]);
    assert_eq!(v["rpm"].as_f64().unwrap(), 1796.0);
    assert!(v["channels"][0]["fs_hz"].is_null());
    let v = json(&[
        "signal",
        "info",
        &cwru("097_normal_0hp.mat"),
        "--fs",
        "48kHz",
        "--json",
    ]);
    assert_eq!(v["channels"][0]["n_samples"], 243_938);
    assert!((v["channels"][0]["duration_s"].as_f64().unwrap() - 243_938.0 / 48e3).abs() < 1e-9);
    let (code, out, _) = run(&["signal", "info", &repo("testdata/signal/uff58_ascii.uff")]);
    assert_eq!(code, 0);
    assert!(
        out.contains("DE accel") && out.contains("5120") && out.contains("m/s^2"),
        "{out}"
    );
}

/// Spectral JSON contract on a CWRU record: `frequency_hz` and `amplitude` arrays, `units`,
/// `amplitude_convention`, `peaks` sorted by amplitude, harmonic markers of the file's RPM; and
/// the time-domain overall level equals the energy-corrected spectrum's total RMS (Parseval,
/// 1 % with Hann frames and averaging).
#[test]
fn signal_spectrum_json_contract_cwru() {
    let f = format!("{}:DE", cwru("105_inner_race_007_0hp_12k_de.mat"));
    let v = json(&[
        "signal",
        "spectrum",
        &f,
        "--fs",
        "12kHz",
        "--units",
        "g",
        "--harmonics",
        "file:3",
        "--json",
    ]);
    assert_eq!(v["command"], "signal spectrum");
    assert_eq!(v["units"], "g");
    assert_eq!(v["amplitude_convention"], "0-pk");
    assert_eq!(v["channel"], "X105_DE_time");
    let fr = arr(&v["frequency_hz"]);
    let am = arr(&v["amplitude"]);
    assert_eq!(fr.len(), 4097);
    assert_eq!(am.len(), fr.len());
    assert!((fr[1] - 12000.0 / 8192.0).abs() < 1e-12);
    let peaks = v["peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 10);
    let pa: Vec<f64> = peaks
        .iter()
        .map(|p| p["amplitude"].as_f64().unwrap())
        .collect();
    assert!(pa.windows(2).all(|w| w[0] >= w[1]));
    assert!(peaks[0]["frequency_hz"].as_f64().unwrap() > 0.0);
    let h = v["harmonics"].as_array().unwrap();
    assert_eq!(h.len(), 3);
    assert!((h[0]["expected_hz"].as_f64().unwrap() - 29.95).abs() < 1e-9);
    assert_eq!(h[1]["label"], "2X");
    let e = json(&[
        "signal",
        "spectrum",
        &f,
        "--fs",
        "12kHz",
        "--units",
        "g",
        "--correction",
        "energy",
        "--amplitude",
        "rms",
        "--band",
        "0Hz..6kHz",
        "--json",
    ]);
    let band = e["band"]["rms"].as_f64().unwrap();
    let rms = e["overall"]["rms"].as_f64().unwrap();
    assert!((band / rms - 1.0).abs() < 0.01, "{band} vs {rms}");
}

/// A tone between bins through the CLI: with --window flat-top the largest line is the tone's
/// amplitude within 0.1 %, in every convention (pk-pk = 2 × 0-pk, RMS = 0-pk/√2), and the
/// interpolated peak is within 1e-4 relative with the default Hann window. CSV output has a
/// header naming the unit and convention.
#[test]
fn signal_spectrum_tone_between_bins() {
    let fs = 4096.0;
    let x: Vec<f64> = (0..16384)
        .map(|i| 0.8 * (2.0 * PI * 123.37 * i as f64 / fs + 0.4).sin())
        .collect();
    let p = write_csv("tone.csv", "acc (g)", fs, &x);
    for (conv, want) in [("0-pk", 0.8), ("pk-pk", 1.6), ("rms", 0.8 / 2f64.sqrt())] {
        let v = json(&[
            "signal",
            "spectrum",
            &format!("{p}:acc"),
            "--window",
            "flat-top",
            "--amplitude",
            conv,
            "--lines",
            "2048",
            "--json",
        ]);
        let top = arr(&v["amplitude"]).into_iter().fold(0.0, f64::max);
        assert!((top / want - 1.0).abs() < 1e-3, "{conv}: {top}");
        assert_eq!(v["nfft"], 4096);
    }
    let v = json(&["signal", "spectrum", &p, "--json"]);
    let pk = &v["peaks"][0];
    assert!((pk["frequency_hz"].as_f64().unwrap() / 123.37 - 1.0).abs() < 1e-4);
    assert!((pk["amplitude"].as_f64().unwrap() / 0.8 - 1.0).abs() < 1e-4);
    let (code, out, _) = run(&[
        "signal",
        "spectrum",
        &p,
        "--csv",
        "--max-frequency",
        "200Hz",
    ]);
    assert_eq!(code, 0);
    assert!(out.starts_with("frequency_hz,amplitude (g 0-pk)"), "{out}");
    assert_eq!(out.lines().count(), 1 + 401);
}

/// `signal psd` of white noise of variance σ² at fs: mean level 2σ²/fs within 3 % (16 segments
/// of 4096 lines), the `psd` array in g^2/Hz, and the RMS from its integral within 2 % of σ.
#[test]
fn signal_psd_white_noise() {
    // a deterministic uniform sequence (LCG) scaled to unit variance: σ² = 1
    let mut s: u64 = 12345;
    let x: Vec<f64> = (0..65536)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 12f64.sqrt()
        })
        .collect();
    let fs = 1000.0;
    let p = write_csv("noise.csv", "n (g)", fs, &x);
    let v = json(&["signal", "psd", &p, "--nperseg", "8192", "--json"]);
    assert_eq!(v["units"], "g^2/Hz");
    let psd = arr(&v["psd"]);
    let inner = &psd[1..psd.len() - 1];
    let mean = inner.iter().sum::<f64>() / inner.len() as f64;
    assert!((mean / (2.0 / fs) - 1.0).abs() < 0.03, "{mean}");
    assert!((v["rms"].as_f64().unwrap() - 1.0).abs() < 0.02);
    assert_eq!(v["n_segments"], 15);
}

/// Order tracking and Bode data of the example run-up (600 → 3000 rpm in 16 s; SDOF 1X
/// resonance at 1800 rpm, ζ = 0.05,
/// lag 45° + SDOF lag; constant 2X of 3 µm at 120°): below 1400 rpm and above 2300 rpm, where the
/// response changes little within a revolution (the residual 2X error is the sideband of the
/// 1X amplitude ramp, which grows 4 % per revolution at 700 rpm), the per-step 1X amplitude is
/// within 3 % and the
/// lag within 2° of the formula at the step's speed and the 2X within 5 % and 2°; the peak step
/// lies within 100 rpm of 1800 rpm.
#[test]
fn signal_bode_example_run_up() {
    let f = repo("examples/signal/runup.csv");
    let svg = tmp("bode.svg");
    let polar = tmp("polar.svg");
    let v = json(&[
        "signal",
        "bode",
        &format!("{f}:probe"),
        "--keyphasor",
        "keyphasor",
        "--step",
        "100rpm",
        "--plot",
        svg.to_str().unwrap(),
        "--polar",
        polar.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["command"], "signal bode");
    assert_eq!(v["units"], "um");
    assert_eq!(v["amplitude_convention"], "0-pk");
    assert_eq!(v["phase_referenced"], true);
    assert_eq!(v["speed_step_rpm"], 100.0);
    let resp = |rpm: f64| {
        let r = rpm / 60.0 / 30.0;
        let a = 40.0 * r * r / ((1.0 - r * r).powi(2) + (0.1 * r).powi(2)).sqrt();
        (a, 45.0 + (0.1 * r).atan2(1.0 - r * r).to_degrees())
    };
    let pts = v["points"].as_array().unwrap();
    let mut best = (0.0, 0.0);
    for p in pts {
        let s = p["speed_rpm"].as_f64().unwrap();
        let v1 = &p["vectors"][0];
        let v2 = &p["vectors"][1];
        let a1 = v1["amplitude"].as_f64().unwrap();
        if a1 > best.1 {
            best = (s, a1);
        }
        if !(1400.0..=2300.0).contains(&s) {
            let (a, lag) = resp(s);
            assert!((a1 / a - 1.0).abs() < 0.03, "{s} rpm: {a1} vs {a}");
            assert!(
                (v1["phase_lag_deg"].as_f64().unwrap() - lag).abs() < 2.0,
                "{s} rpm"
            );
            assert!(
                (v2["amplitude"].as_f64().unwrap() / 3.0 - 1.0).abs() < 0.05,
                "{s} rpm"
            );
            assert!(
                (v2["phase_lag_deg"].as_f64().unwrap() - 120.0).abs() < 2.0,
                "{s} rpm"
            );
        }
    }
    assert!((best.0 - 1800.0).abs() < 100.0, "peak at {} rpm", best.0);
    for p in [&svg, &polar] {
        let s = std::fs::read_to_string(p).unwrap();
        assert!(
            s.starts_with("<svg") || s.starts_with("<?xml"),
            "{}",
            &s[..50]
        );
    }
    // per revolution: CSV with a header per order
    let (code, out, err) = run(&[
        "signal",
        "order-track",
        &format!("{f}:probe"),
        "--keyphasor",
        "keyphasor",
        "--orders",
        "1,2",
        "--amplitude",
        "pk-pk",
        "--csv",
    ]);
    assert_eq!(code, 0, "{err}");
    let header = out.lines().next().unwrap();
    assert_eq!(
        header,
        "time_s,speed_rpm,revolutions,amplitude_1x (um pk-pk),phase_lag_1x_deg,amplitude_2x (um pk-pk),phase_lag_2x_deg"
    );
    // one row per whole revolution between the first and last mark
    assert!(out.lines().count() > 300);
}

/// Cascade of the run-up against speed from the keyphasor; a spectrogram without one.
#[test]
fn signal_cascade_and_spectrogram() {
    let f = format!("{}:probe", repo("examples/signal/runup.csv"));
    let v = json(&[
        "signal",
        "cascade",
        &f,
        "--keyphasor",
        "keyphasor",
        "--nfft",
        "512",
        "--max-frequency",
        "200Hz",
        "--json",
    ]);
    assert_eq!(v["kind"], "cascade");
    let fr = arr(&v["frequency_hz"]);
    assert!(*fr.last().unwrap() <= 200.0);
    let rows = v["rows"].as_array().unwrap();
    assert!(rows.len() > 20);
    let with_speed: Vec<&Value> = rows.iter().filter(|r| !r["speed_rpm"].is_null()).collect();
    assert!(with_speed.len() > 20);
    // speed rises through the run-up
    let s: Vec<f64> = with_speed
        .iter()
        .map(|r| r["speed_rpm"].as_f64().unwrap())
        .collect();
    assert!(s.windows(2).all(|w| w[1] > w[0]));
    let svg = tmp("spectrogram.svg");
    let v = json(&[
        "signal",
        "cascade",
        &f,
        "--nfft",
        "512",
        "--json",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(v["kind"], "spectrogram");
    assert!(v["rows"][0]["speed_rpm"].is_null());
    // the plots are heat maps: rows x lines, merged to at most one cell per pixel
    let svg = std::fs::read_to_string(&svg).unwrap();
    let g = &svg[svg.find("<g class=\"heatmap\">").expect("a heat map")..];
    assert!(g[..g.find("</g>").unwrap()].matches("<rect").count() > 20);
    assert!(svg.contains(">Time (s)</text>"));
    let cascade_svg = tmp("cascade.svg");
    json(&[
        "signal",
        "cascade",
        &f,
        "--keyphasor",
        "keyphasor",
        "--nfft",
        "512",
        "--max-frequency",
        "200Hz",
        "--json",
        "--plot",
        cascade_svg.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(&cascade_svg).unwrap();
    assert!(svg.contains("<g class=\"heatmap\">") && svg.contains(">Rotor speed (rpm)</text>"));
}

/// Filtering and integration through the CLI, with the output read back: a 50 Hz + 400 Hz
/// acceleration in g, low-passed at 150 Hz (zero phase) keeps the 50 Hz tone (|H|² = 1 − 1e-4)
/// and removes the 400 Hz one (|H|² < 1e-6); integrated to mm/s the 50 Hz tone of 2 g reads
/// 2 × 9.80665 / (2π 50) × 1000 = 62.43 mm/s 0-pk within 0.5 %.
#[test]
fn signal_filter_and_integrate() {
    let fs = 10_000.0;
    let x: Vec<f64> = (0..50_000)
        .map(|i| {
            let t = i as f64 / fs;
            2.0 * (2.0 * PI * 50.0 * t).sin() + 0.5 * (2.0 * PI * 400.0 * t).sin()
        })
        .collect();
    let p = write_csv("acc.csv", "acc (g)", fs, &x);
    let out = tmp("lp.csv");
    let v = json(&[
        "signal",
        "filter",
        &p,
        "--band",
        "lowpass:150Hz",
        "--order",
        "6",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["units"], "g");
    let s = json(&[
        "signal",
        "spectrum",
        out.to_str().unwrap(),
        "--lines",
        "8192",
        "--json",
    ]);
    let pk = &s["peaks"][0];
    assert!((pk["frequency_hz"].as_f64().unwrap() - 50.0).abs() < 1e-3);
    assert!((pk["amplitude"].as_f64().unwrap() / 2.0 - 1.0).abs() < 1e-3);
    let a = arr(&s["amplitude"]);
    let k400 = (400.0 / s["resolution_hz"].as_f64().unwrap()).round() as usize;
    assert!(a[k400] < 1e-5, "{}", a[k400]);
    let vel = tmp("vel.csv");
    let v = json(&[
        "signal",
        "integrate",
        &p,
        "--to",
        "mm/s",
        "--highpass",
        "5Hz",
        "--out",
        vel.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["units"], "mm/s");
    let s = json(&[
        "signal",
        "spectrum",
        vel.to_str().unwrap(),
        "--lines",
        "8192",
        "--json",
    ]);
    let want = 2.0 * 9.80665 / (2.0 * PI * 50.0) * 1000.0;
    let pk = &s["peaks"][0];
    assert!(
        (pk["amplitude"].as_f64().unwrap() / want - 1.0).abs() < 0.005,
        "{pk}"
    );
    assert_eq!(s["units"], "mm/s");
}

/// Bad input, exit code 2 with a clear message: a MAT file without --fs, a channel that does not
/// exist, a NaN sample (with its position), a file that is not what its extension claims, a
/// zero sample rate, a keyphasor without pulses, a bare number for a frequency.
#[test]
fn signal_bad_input() {
    let mat = cwru("105_inner_race_007_0hp_12k_de.mat");
    let check = |args: &[&str], want: &[&str]| {
        let (code, _, err) = run(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        for w in want {
            assert!(err.contains(w), "{args:?}: '{w}' not in: {err}");
        }
    };
    check(
        &["signal", "spectrum", &format!("{mat}:DE")],
        &["no sample rate", "--fs"],
    );
    check(
        &["signal", "spectrum", &format!("{mat}:XX"), "--fs", "12kHz"],
        &["no channel 'XX'", "X105_DE_time"],
    );
    let nan = tmp("nan.csv");
    std::fs::write(&nan, "t,x\n0,1\n0.001,2\n0.002,nan\n0.003,3\n").unwrap();
    check(
        &["signal", "spectrum", nan.to_str().unwrap()],
        &["sample 2", "t = 0.002 s", "NaN"],
    );
    let fake = tmp("fake.wav");
    std::fs::write(&fake, "t,x\n0,1\n").unwrap();
    check(
        &["signal", "info", fake.to_str().unwrap()],
        &["extension says WAV but the content is CSV"],
    );
    check(
        &["signal", "spectrum", &format!("{mat}:DE"), "--fs", "0Hz"],
        &["sample rate 0"],
    );
    check(
        &["signal", "spectrum", &format!("{mat}:DE"), "--fs", "12000"],
        &["--fs", "unit"],
    );
    let f = format!("{}:probe", repo("examples/signal/runup.csv"));
    check(
        &[
            "signal",
            "order-track",
            &f,
            "--keyphasor",
            "keyphasor",
            "--threshold",
            "9",
        ],
        &["keyphasor", "no rising crossing of the threshold 9"],
    );
    check(
        &["signal", "order-track", &f],
        &["--keyphasor", "--tacholess"],
    );
    check(
        &["signal", "integrate", &format!("{mat}:DE"), "--fs", "12kHz"],
        &["--to is needed", "--units"],
    );
}

/// The speed reference's warnings reach the JSON `warnings` (they were printed on stderr
/// only, against docs/cli.md): a tacholess Bode and cascade carry `no_keyphasor`; with the
/// keyphasor channel of the same record, the Bode has none of it.
#[test]
fn speed_reference_warnings_are_in_the_json() {
    let input = format!("{}:probe", repo("examples/signal/runup.csv"));
    let codes = |v: &Value| -> Vec<String> {
        v["warnings"]
            .as_array()
            .unwrap_or_else(|| panic!("no warnings array: {v}"))
            .iter()
            .map(|w| w["code"].as_str().unwrap().to_string())
            .collect()
    };
    let tl = json(&[
        "signal",
        "bode",
        &input,
        "--tacholess",
        "300rpm..6000rpm",
        "--step",
        "100rpm",
        "--json",
    ]);
    assert!(
        codes(&tl).contains(&"no_keyphasor".to_string()),
        "{:?}",
        codes(&tl)
    );
    let kp = json(&[
        "signal",
        "bode",
        &input,
        "--keyphasor",
        "keyphasor",
        "--step",
        "100rpm",
        "--json",
    ]);
    assert!(
        !codes(&kp).contains(&"no_keyphasor".to_string()),
        "{:?}",
        codes(&kp)
    );
    let cascade = json(&[
        "signal",
        "cascade",
        &input,
        "--tacholess",
        "300rpm..6000rpm",
        "--json",
    ]);
    assert!(
        codes(&cascade).contains(&"no_keyphasor".to_string()),
        "{:?}",
        codes(&cascade)
    );
}

/// QA (docs walk): inputs a new user gets wrong, each with a message that names the problem.
/// A rotor model given to `signal` (it read "malformed CSV: record 32 … found record with 2
/// fields"); a WAV file cut short (it read hound's "Failed to read enough bytes."); sidebands
/// 0 Hz apart (accepted, with "use more lines (at least inf…)"); a band above half the sample
/// rate (accepted silently, labelled up to 100 kHz).
#[test]
fn signal_input_mistakes_are_named() {
    let (code, _, err) = run(&["signal", "info", &repo("examples/friswell_5_9_1.toml")]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("not a recording") && err.contains("looks like a rotor model"),
        "{err}"
    );
    // a 1000-frame 16-bit WAV cut at 1000 bytes
    let mut wav = Vec::new();
    let data: Vec<u8> = (0..1000i16).flat_map(|v| v.to_le_bytes()).collect();
    wav.extend(b"RIFF");
    wav.extend(&(36 + data.len() as u32).to_le_bytes());
    wav.extend(b"WAVEfmt ");
    wav.extend(&16u32.to_le_bytes());
    wav.extend(&1u16.to_le_bytes()); // PCM
    wav.extend(&1u16.to_le_bytes()); // mono
    wav.extend(&8000u32.to_le_bytes());
    wav.extend(&16000u32.to_le_bytes());
    wav.extend(&2u16.to_le_bytes());
    wav.extend(&16u16.to_le_bytes());
    wav.extend(b"data");
    wav.extend(&(data.len() as u32).to_le_bytes());
    wav.extend(&data);
    let full = tmp("full.wav");
    std::fs::write(&full, &wav).unwrap();
    let (code, _, err) = run(&["signal", "spectrum", full.to_str().unwrap(), "--units", "g"]);
    assert_eq!(code, 0, "{err}");
    let cut = tmp("cut.wav");
    std::fs::write(&cut, &wav[..1000]).unwrap();
    let (code, _, err) = run(&["signal", "spectrum", cut.to_str().unwrap(), "--units", "g"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("ends at frame 478 of the 1000") && err.contains("truncated"),
        "{err}"
    );
    let head = tmp("head.wav");
    std::fs::write(&head, &wav[..16]).unwrap();
    let (code, _, err) = run(&["signal", "spectrum", head.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("ends before its header does"), "{err}");
    let f = full.to_str().unwrap();
    let (code, _, err) = run(&[
        "signal",
        "spectrum",
        f,
        "--units",
        "g",
        "--sidebands",
        "100Hz:0Hz",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--sidebands") && err.contains("above 0 Hz"),
        "{err}"
    );
    // 8 kHz: the spectrum ends at 4 kHz
    let (code, _, err) = run(&[
        "signal",
        "spectrum",
        f,
        "--units",
        "g",
        "--band",
        "5kHz..6kHz",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--band") && err.contains("4000 Hz"), "{err}");
    let (code, out, err) = run(&[
        "signal",
        "spectrum",
        f,
        "--units",
        "g",
        "--band",
        "1kHz..100kHz",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("band_clipped") || err.contains("the band ends there"),
        "{err}"
    );
    assert!(out.contains("band 1000.000 .. 4000.000 Hz"), "{out}");
}
