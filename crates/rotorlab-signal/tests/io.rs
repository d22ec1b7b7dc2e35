//! Readers: the real CWRU MAT files, pyuff-written UFF 58 (ASCII and binary), WAV written by
//! hound in every sample format, CSV; and the bad-input errors.

mod common;
use common::*;
use rotorlab_signal::SignalError;
use rotorlab_signal::io::{Format, ReadOptions, detect, info, read};

fn fs(v: f64) -> ReadOptions {
    ReadOptions {
        fs_hz: Some(v),
        ..Default::default()
    }
}

/// The four CWRU files load with their variables and the RPM stored with each record (values of
/// the CWRU README: 1797 rpm for 105, 1796 for 130, 118 and 097), and the fault records' three
/// accelerometer channels are found by their short names.
#[test]
fn cwru_files_load_with_variables_and_rpm() {
    for (file, rec, rpm, n_ch) in [
        ("105_inner_race_007_0hp_12k_de.mat", "105", 1797.0, 3),
        ("130_outer_race_007_at6_0hp_12k_de.mat", "130", 1796.0, 3),
        ("118_ball_007_0hp_12k_de.mat", "118", 1796.0, 3),
        ("097_normal_0hp.mat", "097", 1796.0, 2),
    ] {
        let p = cwru(file);
        let fi = info(&p, &ReadOptions::default()).unwrap();
        assert_eq!(fi.format, Format::Mat);
        assert_eq!(fi.channels.len(), n_ch, "{file}: {:?}", fi.channels);
        let r = fi.rpm.unwrap();
        assert!((r - rpm).abs() < 1.0, "{file}: {r}");
        assert!(fi.scalars.iter().any(|s| s.name == format!("X{rec}RPM")));
        let de = read(&p, Some("DE"), &fs(12_000.0)).unwrap();
        assert_eq!(de.meta.name, format!("X{rec}_DE_time"));
        assert_eq!(de.meta.file_rpm, fi.rpm);
        assert!(de.len() > 100_000);
    }
    // record 97 has the length of the 48 kHz records (CWRU README)
    let n = read(
        &cwru("097_normal_0hp.mat"),
        Some("X097_DE_time"),
        &fs(48_000.0),
    )
    .unwrap()
    .len();
    assert_eq!(n, 243_938);
}

/// A MAT file has no sample rate: reading without one says how to give it.
#[test]
fn mat_without_sample_rate_is_an_error() {
    let e = read(
        &cwru("105_inner_race_007_0hp_12k_de.mat"),
        Some("DE"),
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, SignalError::SampleRate { .. }));
    assert!(e.to_string().contains("--fs"), "{e}");
    let e = read(
        &cwru("105_inner_race_007_0hp_12k_de.mat"),
        Some("XY"),
        &fs(12e3),
    )
    .unwrap_err();
    let m = e.to_string();
    assert!(
        m.contains("no channel 'XY'") && m.contains("X105_DE_time"),
        "{m}"
    );
    let e = read(&cwru("105_inner_race_007_0hp_12k_de.mat"), None, &fs(12e3)).unwrap_err();
    assert!(
        matches!(e, SignalError::ChannelNeeded { count: 3, .. }),
        "{e}"
    );
    let m = e.to_string();
    assert!(
        m.contains("3 channels") && m.contains("FILE:CHANNEL") && m.contains("0: X105_DE_time"),
        "{m}"
    );
}

/// UFF 58 written by pyuff (testdata/signal, tools/signal/uff_fixtures.py): ASCII double and
/// single precision and binary 58b records give exactly the samples pyuff reads back (the same
/// decimal strings or bytes), the labels, the direction and the sample rate (1/dx rounded from
/// the 6-digit field to 5120 Hz, with a warning).
#[test]
fn uff58_ascii_and_binary_match_pyuff() {
    let fx = fixture("uff58_expected.json");
    for file in ["uff58_ascii.uff", "uff58_binary.uff"] {
        let p = repo("testdata/signal").join(file);
        assert_eq!(detect(&p).unwrap(), Format::Uff);
        let fi = info(&p, &ReadOptions::default()).unwrap();
        let want = fx["files"][file].as_array().unwrap();
        assert_eq!(fi.channels.len(), want.len());
        for (i, w) in want.iter().enumerate() {
            let name = w["id1"].as_str().unwrap();
            assert_eq!(fi.channels[i].name, name);
            let s = read(&p, Some(name), &ReadOptions::default()).unwrap();
            // bitwise equal but for serde_json's default float parsing, which may be 1 ulp off
            let want = vecf(&w["data"]);
            assert_eq!(s.samples.len(), want.len());
            for (a, b) in s.samples.iter().zip(&want) {
                assert!(
                    (a - b).abs() <= 2.0 * f64::EPSILON * b.abs(),
                    "{file} {name}: {a} vs {b}"
                );
            }
            assert_eq!(s.fs_hz, 5120.0);
            assert!(s.warnings.iter().any(|w| w.code == "sample_rate_rounded"));
            assert_eq!(
                s.meta.unit.symbol,
                w["ordinate_axis_units_lab"].as_str().unwrap()
            );
        }
        let s = read(&p, Some("probe Y"), &ReadOptions::default()).unwrap();
        assert_eq!(s.meta.orientation_deg, Some(90.0));
        assert_eq!(s.meta.unit.kind, rotorlab_signal::Kind::Displacement);
        let s = read(&p, Some("0"), &ReadOptions::default()).unwrap();
        assert_eq!(s.meta.unit.kind, rotorlab_signal::Kind::Acceleration);
    }
}

fn write_wav(path: &std::path::Path, bits: u16, float: bool, frames: &[[f64; 2]]) {
    let spec = hound::WavSpec {
        channels: 2,
        sample_rate: 25_600,
        bits_per_sample: bits,
        sample_format: if float {
            hound::SampleFormat::Float
        } else {
            hound::SampleFormat::Int
        },
    };
    let mut w = hound::WavWriter::create(path, spec).unwrap();
    let full = (1i64 << (bits - 1)) as f64;
    for fr in frames {
        for v in fr {
            if float {
                w.write_sample(*v as f32).unwrap();
            } else {
                let q = ((v * full).round() as i64).clamp(-(full as i64), full as i64 - 1);
                w.write_sample(q as i32).unwrap();
            }
        }
    }
    w.finalize().unwrap();
}

/// WAV 8/16/24/32-bit integer and 32-bit float, two channels: channel 1 is read back as the
/// written integers / 2^(bits−1) (exactly) or the written f32 values, at the header's rate.
#[test]
fn wav_all_sample_formats() {
    let dir = scratch("wav");
    let frames: Vec<[f64; 2]> = (0..1000)
        .map(|i| {
            let t = i as f64 / 25_600.0;
            [
                0.5 * (2.0 * std::f64::consts::PI * 100.0 * t).sin(),
                0.25 - i as f64 * 5e-4,
            ]
        })
        .collect();
    for (bits, float) in [
        (8, false),
        (16, false),
        (24, false),
        (32, false),
        (32, true),
    ] {
        let p = dir.join(format!("x{bits}{float}.wav"));
        write_wav(&p, bits, float, &frames);
        let fi = info(&p, &ReadOptions::default()).unwrap();
        assert_eq!(fi.channels.len(), 2);
        assert_eq!(fi.channels[1].fs_hz, Some(25_600.0));
        let s = read(&p, Some("1"), &ReadOptions::default()).unwrap();
        assert_eq!(s.fs_hz, 25_600.0);
        assert_eq!(s.len(), 1000);
        let full = (1i64 << (bits - 1)) as f64;
        for (i, fr) in frames.iter().enumerate() {
            let want = if float {
                fr[1] as f32 as f64
            } else {
                ((fr[1] * full).round()).clamp(-full, full - 1.0) / full
            };
            assert_eq!(s.samples[i], want, "{bits} bit float={float} sample {i}");
        }
        assert!(read(&p, None, &ReadOptions::default()).is_err());
        let e = read(&p, Some("2"), &ReadOptions::default()).unwrap_err();
        assert!(e.to_string().contains("channel 1"), "{e}");
    }
}

/// CSV with a time column and units in the headers; without a time column (needs a rate);
/// NaN and bad numbers reported with their position; non-uniform time refused.
#[test]
fn csv_time_column_units_and_errors() {
    let dir = scratch("csv");
    let p = dir.join("rec.csv");
    let mut text = String::from("# test record\ntime (s),DE accel (g),probe_x [um]\n");
    for i in 0..500 {
        let t = i as f64 / 2000.0;
        text += &format!("{t:.7},{},{}\n", (i as f64 * 0.1).sin(), i as f64 * 0.5);
    }
    std::fs::write(&p, &text).unwrap();
    let fi = info(&p, &ReadOptions::default()).unwrap();
    assert_eq!(fi.format, Format::Csv);
    assert_eq!(fi.channels.len(), 2);
    assert_eq!(fi.channels[0].name, "DE accel");
    assert_eq!(fi.channels[0].unit.as_deref(), Some("g"));
    let s = read(&p, Some("probe_x"), &ReadOptions::default()).unwrap();
    assert!((s.fs_hz - 2000.0).abs() < 1e-6, "{}", s.fs_hz);
    assert_eq!(s.meta.unit.symbol, "um");
    assert_eq!(s.samples[10], 5.0);
    let s = read(&p, Some("DE accel (g)"), &ReadOptions::default()).unwrap();
    assert_eq!(s.meta.unit.symbol, "g");

    // no time column: a rate is needed
    let q = dir.join("norate.csv");
    std::fs::write(&q, "a;b\n1;2\n3;4\n5;6\n").unwrap();
    let e = read(&q, Some("b"), &ReadOptions::default()).unwrap_err();
    assert!(matches!(e, SignalError::SampleRate { .. }), "{e}");
    let s = read(&q, Some("b"), &fs(100.0)).unwrap();
    assert_eq!(s.samples, vec![2.0, 4.0, 6.0]);

    // NaN with its position
    let q = dir.join("nan.csv");
    std::fs::write(&q, "x\n1\n2\nnan\n4\n").unwrap();
    let e = read(&q, None, &fs(10.0)).unwrap_err();
    assert!(matches!(e, SignalError::NonFinite { index: 2, .. }), "{e}");
    assert!(e.to_string().contains("t = 0.2 s"), "{e}");
    let q = dir.join("inf.csv");
    std::fs::write(&q, "x\n1\ninf\n").unwrap();
    assert!(
        read(&q, None, &fs(10.0))
            .unwrap_err()
            .to_string()
            .contains("inf")
    );
    let q = dir.join("bad.csv");
    std::fs::write(&q, "x\n1\n2\nabc\n").unwrap();
    let e = read(&q, None, &fs(10.0)).unwrap_err().to_string();
    assert!(e.contains("row 3") && e.contains("'abc'"), "{e}");
    let q = dir.join("uneven.csv");
    std::fs::write(&q, "t,x\n0,1\n0.1,2\n0.3,3\n0.4,4\n").unwrap();
    let e = read(&q, Some("x"), &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("not uniformly sampled"), "{e}");
    // zero sample rate
    let e = read(&p, Some("0"), &fs(0.0)).unwrap_err().to_string();
    assert!(e.contains("sample rate 0"), "{e}");
}

/// A file that is not what its extension claims: CSV text named .wav, WAV bytes named .mat,
/// random bytes named .uff, an empty file, a missing file.
#[test]
fn content_must_match_extension() {
    let dir = scratch("ext");
    let p = dir.join("fake.wav");
    std::fs::write(&p, "t,x\n0,1\n").unwrap();
    let e = read(&p, None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("extension says WAV but the content is CSV"),
        "{e}"
    );
    let w = dir.join("real.wav");
    write_wav(&w, 16, false, &[[0.0, 0.0]; 10]);
    let m = dir.join("fake.mat");
    std::fs::copy(&w, &m).unwrap();
    let e = read(&m, None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("extension says MATLAB v5 MAT but the content is WAV"),
        "{e}"
    );
    let u = dir.join("fake.uff");
    std::fs::write(&u, [0u8, 159, 146, 150, 1, 2, 3, 255, 0, 0]).unwrap();
    let e = read(&u, None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("not a UFF 58 file") && e.contains("first bytes"),
        "{e}"
    );
    let z = dir.join("empty.csv");
    std::fs::write(&z, "").unwrap();
    assert!(
        read(&z, None, &ReadOptions::default())
            .unwrap_err()
            .to_string()
            .contains("empty")
    );
    let e = read(&dir.join("missing.csv"), None, &ReadOptions::default()).unwrap_err();
    assert!(matches!(e, SignalError::Io { .. }));
    // a MAT header followed by garbage
    let g = dir.join("garbage.mat");
    let mut b = b"MATLAB 5.0 MAT-file, Platform: test".to_vec();
    b.resize(200, 7);
    std::fs::write(&g, b).unwrap();
    let e = read(&g, None, &fs(1e3)).unwrap_err().to_string();
    assert!(e.contains("not a readable MATLAB v5 file"), "{e}");
}

/// The unit of a CSV time column (QA: `time (ms)` was read as seconds, a 2560 Hz record as
/// 2.56 Hz and every frequency 1000× low): ms, us and min scale the column, giving 2560 Hz
/// (1e-9) and the same t0; an unknown unit is an error naming it; a column in seconds whose
/// rate is below 20 Hz warns `low_sample_rate` (the likely ms-as-s mistake); and a rate from
/// written times prints as 10240, not 10239.9999999744 (9 significant digits).
#[test]
fn csv_time_column_unit() {
    let dir = scratch("csv_time_unit");
    let write = |name: &str, head: &str, scale: f64, rate: f64| {
        let p = dir.join(name);
        let mut text = format!("{head},acc (g)\n");
        for i in 0..2048 {
            let t = (0.5 + i as f64 / rate) / scale;
            text += &format!("{t:.14},{}\n", (i as f64 * 0.3).sin());
        }
        std::fs::write(&p, text).unwrap();
        p
    };
    for (head, scale) in [
        ("time (ms)", 1e-3),
        ("t [us]", 1e-6),
        ("time (min)", 60.0),
        ("time (s)", 1.0),
    ] {
        let s = read(
            &write("a.csv", head, scale, 2560.0),
            Some("acc"),
            &ReadOptions::default(),
        )
        .unwrap();
        assert!((s.fs_hz / 2560.0 - 1.0).abs() < 1e-9, "{head}: {}", s.fs_hz);
        assert!((s.t0_s - 0.5).abs() < 1e-9, "{head}: {}", s.t0_s);
        assert!(
            !s.warnings.iter().any(|w| w.code == "low_sample_rate"),
            "{head}"
        );
    }
    let e = read(
        &write("b.csv", "time (furlong)", 1.0, 2560.0),
        Some("acc"),
        &ReadOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("'furlong' is not a time unit"), "{e}");
    // milliseconds written under "(s)": 2.56 Hz, warned
    let s = read(
        &write("c.csv", "time (s)", 1e-3, 2560.0),
        Some("acc"),
        &ReadOptions::default(),
    )
    .unwrap();
    assert!((s.fs_hz - 2.56).abs() < 1e-9);
    assert!(s.warnings.iter().any(|w| w.code == "low_sample_rate"));
    let s = read(
        &write("d.csv", "time (s)", 1.0, 10240.0),
        Some("acc"),
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(s.fs_hz, 10240.0);
}
