//! Envelope analysis: the analytic signal and the band-pass envelope against scipy, closed forms
//! of amplitude modulation and spectral kurtosis, the fast kurtogram against an independent
//! numpy port of Antoni's code, and the CWRU bearing records (BPFI, BPFO, ball).

mod common;
use common::*;

use rotorlab_signal::envelope::*;
use rotorlab_signal::io::{ReadOptions, read};
use rotorlab_signal::spectrum::SpectrumOptions;
use rotorlab_signal::units::EngUnit;
use rotorlab_signal::{Signal, Window};
use serde_json::Value;
use std::f64::consts::PI;

fn fx(name: &str) -> Value {
    let p = repo("testdata/signal2").join(name);
    serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// `scipy.signal.hilbert` (testdata/signal2/hilbert.json, tools/signal2/fixtures.py) for odd and
/// even lengths: the same FFT algorithm, so agreement to 1e-12 of the signal's peak (rounding).
#[test]
fn analytic_signal_matches_scipy_hilbert() {
    let f = fx("hilbert.json");
    for key in ["n1001", "n1000"] {
        let x = vecf(&f[key]["x"]);
        let (re, im) = (vecf(&f[key]["re"]), vecf(&f[key]["im"]));
        let a = analytic_signal(&x);
        let scale = max_abs(&x);
        for i in 0..x.len() {
            assert!((a[i].re - re[i]).abs() < 1e-12 * scale, "{key} re[{i}]");
            assert!((a[i].im - im[i]).abs() < 1e-12 * scale, "{key} im[{i}]");
        }
    }
    assert!(analytic_signal(&[]).is_empty());
}

/// The envelope of a band-passed signal (Butterworth order 4, 2–5 kHz, zero phase, then
/// |hilbert|) agrees with scipy's `butter(…, output='sos')` → `sosfiltfilt` → `hilbert` to 1e-9
/// of its peak (the agreement level for shared operations).
#[test]
fn band_pass_envelope_matches_scipy() {
    let f = fx("hilbert.json");
    let e = &f["envelope"];
    let x = vecf(&e["x"]);
    let want = vecf(&e["envelope"]);
    let sig = Signal::new("x", x, 12_000.0, EngUnit::parse("g").unwrap()).unwrap();
    let o = EnvelopeOptions {
        band: BandSelection::Band {
            low_hz: 2000.0,
            high_hz: 5000.0,
        },
        spectrum: SpectrumOptions {
            nfft: 4096,
            ..EnvelopeOptions::default().spectrum
        },
        ..EnvelopeOptions::default()
    };
    let r = envelope_spectrum(&sig, &o).unwrap();
    let scale = max_abs(&want);
    let worst = r
        .envelope
        .iter()
        .zip(&want)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9 * scale, "worst {worst:e} of {scale}");
    assert_eq!(r.band_source, "given");
    assert_eq!(r.spectrum.units, "g");
}

/// Amplitude modulation (1 + m cos Ωt) cos ω_c t with both frequencies periodic in the record:
/// the envelope is exactly 1 + m cos Ωt, so the envelope spectrum has the line m (0-pk) at Ω and
/// the mean 1; the squared envelope (1 + m cos Ωt)² has 2m at Ω and m²/2 at 2Ω. Tolerance 1e-9
/// (bin-centred lines, flat-top not needed).
#[test]
fn envelope_of_amplitude_modulation_closed_form() {
    let (fs, n) = (8192.0, 32768);
    let (fc, fm, m) = (1000.0, 25.0, 0.4);
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            (1.0 + m * (2.0 * PI * fm * t).cos()) * (2.0 * PI * fc * t).cos()
        })
        .collect();
    let sig = Signal::new("am", x, fs, EngUnit::parse("m/s^2").unwrap()).unwrap();
    let so = SpectrumOptions {
        nfft: 8192,
        ..EnvelopeOptions::default().spectrum
    };
    let r = envelope_spectrum(
        &sig,
        &EnvelopeOptions {
            spectrum: so,
            ..EnvelopeOptions::default()
        },
    )
    .unwrap();
    assert!((r.envelope_mean - 1.0).abs() < 1e-9);
    let line = |s: &rotorlab_signal::spectrum::Spectrum, f: f64| {
        s.amplitude[(f / s.resolution_hz).round() as usize]
    };
    assert!(
        (line(&r.spectrum, fm) - m).abs() < 1e-9,
        "{}",
        line(&r.spectrum, fm)
    );
    let p = r.spectrum.peaks(1, 0.0)[0];
    assert!((p.frequency_hz - fm).abs() < 1e-6);
    let r2 = envelope_spectrum(
        &sig,
        &EnvelopeOptions {
            spectrum: so,
            kind: EnvelopeKind::Squared,
            ..EnvelopeOptions::default()
        },
    )
    .unwrap();
    // the square of a compound unit is parenthesised (it was "m/s^2^2")
    assert_eq!(r2.spectrum.units, "(m/s^2)^2");
    assert!((line(&r2.spectrum, fm) - 2.0 * m).abs() < 1e-9);
    assert!((line(&r2.spectrum, 2.0 * fm) - m * m / 2.0).abs() < 1e-9);
    assert!((r2.envelope_mean - (1.0 + m * m / 2.0)).abs() < 1e-9);
}

/// Spectral kurtosis against `scipy.signal.stft` frames with numpy moments (1e-9), and its closed
/// forms: −1 for a steady tone on a bin centre (|X| identical in every frame: exact, 1e-12) and 0
/// for Gaussian white noise (estimator standard deviation √(4/K) for K frames; the mean over 120
/// interior lines is within 3σ/√120, each line within 5σ).
#[test]
fn spectral_kurtosis_scipy_and_closed_forms() {
    let f = fx("sk.json");
    let x = vecf(&f["x"]);
    let want = vecf(&f["kurtosis"]);
    let sk = spectral_kurtosis(&x, 12_000.0, 256, 0.5, Window::Hann).unwrap();
    assert_eq!(sk.n_frames, f["n_frames"].as_u64().unwrap() as usize);
    for (k, (a, b)) in sk.kurtosis.iter().zip(&want).enumerate() {
        assert!(
            (a - b).abs() < 1e-9 * b.abs().max(1.0),
            "line {k}: {a} vs {b}"
        );
    }
    // steady tone on bin 40 of 256 (fs = 256 Hz → 40 Hz): hop 128 = whole cycles
    let tone: Vec<f64> = (0..256 * 64)
        .map(|i| (2.0 * PI * 40.0 * i as f64 / 256.0 + 0.2).cos())
        .collect();
    let sk = spectral_kurtosis(&tone, 256.0, 256, 0.5, Window::Hann).unwrap();
    assert!((sk.kurtosis[40] + 1.0).abs() < 1e-12, "{}", sk.kurtosis[40]);
    // white noise
    let mut g = Normal::new(99);
    let noise: Vec<f64> = (0..256 * 2000).map(|_| g.sample()).collect();
    let sk = spectral_kurtosis(&noise, 256.0, 256, 0.0, Window::Hann).unwrap();
    let sigma = (4.0 / sk.n_frames as f64).sqrt();
    let interior = &sk.kurtosis[4..124];
    let mean = interior.iter().sum::<f64>() / interior.len() as f64;
    assert!(
        mean.abs() < 3.0 * sigma / (interior.len() as f64).sqrt() + 0.01,
        "{mean}"
    );
    assert!(
        interior.iter().all(|v| v.abs() < 5.0 * sigma),
        "{interior:?}"
    );
    assert!(spectral_kurtosis(&noise[..100], 256.0, 256, 0.0, Window::Hann).is_err());
}

/// The fast kurtogram matrix against the independent numpy port of Antoni's reference code
/// (testdata/signal2/kurtogram.json): every cell to 1e-9 (same filters and arithmetic, different
/// FIR implementations), and the best band; the synthetic signal rings at 3.5 kHz and the best
/// band holds it.
#[test]
fn fast_kurtogram_matches_reference_port() {
    let f = fx("kurtogram.json");
    let s = &f["synthetic"];
    let x = vecf(&s["x"]);
    let k = fast_kurtogram(&x, 12_000.0, Some(5)).unwrap();
    let want: Vec<Vec<f64>> = s["kurtosis"].as_array().unwrap().iter().map(vecf).collect();
    assert_eq!(k.kurtosis.len(), want.len());
    assert_eq!(k.levels, vecf(&s["row_levels"]));
    for (r, (a, b)) in k.kurtosis.iter().zip(&want).enumerate() {
        assert_eq!(a.len(), b.len());
        for (c, (u, v)) in a.iter().zip(b).enumerate() {
            assert!(
                (u - v).abs() < 1e-9 * v.abs().max(1.0),
                "row {r} col {c}: {u} vs {v}"
            );
        }
    }
    let b = &s["best"];
    assert!((k.best.level - b["level"].as_f64().unwrap()).abs() < 1e-12);
    assert!((k.best.center_hz - b["center_hz"].as_f64().unwrap()).abs() < 1e-9);
    assert!((k.best.bandwidth_hz - b["bandwidth_hz"].as_f64().unwrap()).abs() < 1e-9);
    assert!((k.best.kurtosis - b["kurtosis"].as_f64().unwrap()).abs() < 1e-9);
    assert!(
        k.best.low_hz <= 3500.0 && 3500.0 <= k.best.high_hz,
        "{:?}",
        k.best
    );
    assert_eq!(k.frequency_hz.len(), 96);
    // every row's bands tile 0 … fs/2
    for row in &k.bands {
        assert!((row[0].low_hz).abs() < 1e-9);
        assert!((row[row.len() - 1].high_hz - 6000.0).abs() < 1e-6);
    }
    // bad input
    assert!(fast_kurtogram(&x[..200], 12_000.0, None).is_err());
    let e = fast_kurtogram(&x, 12_000.0, Some(6)).unwrap_err();
    assert!(e.to_string().contains("log2(N) − 7"), "{e}");
}

fn cwru_de(file: &str) -> Signal {
    read(
        &cwru(file),
        Some("DE"),
        &ReadOptions {
            fs_hz: Some(12_000.0),
            ..ReadOptions::default()
        },
    )
    .unwrap()
}

/// The kurtograms of CWRU records 105 and 130 (8 levels) agree with the reference port: the best
/// cell and the maximum of every row to 1e-9.
#[test]
fn cwru_kurtogram_matches_reference_port() {
    let f = fx("kurtogram.json");
    for (key, file) in [
        ("cwru_105", "105_inner_race_007_0hp_12k_de.mat"),
        ("cwru_130", "130_outer_race_007_at6_0hp_12k_de.mat"),
    ] {
        let s = cwru_de(file);
        assert_eq!(s.len() as u64, f[key]["n_samples"].as_u64().unwrap());
        let k = fast_kurtogram(&s.samples, 12_000.0, Some(8)).unwrap();
        let b = &f[key]["best"];
        assert!(
            (k.best.center_hz - b["center_hz"].as_f64().unwrap()).abs() < 1e-9,
            "{key}"
        );
        assert!(
            (k.best.kurtosis - b["kurtosis"].as_f64().unwrap()).abs() < 1e-9,
            "{key}"
        );
        for (r, m) in vecf(&f[key]["max_per_row"]).iter().enumerate() {
            let got = k.kurtosis[r]
                .iter()
                .cloned()
                .fold(f64::NEG_INFINITY, f64::max);
            assert!(
                (got - m).abs() < 1e-9 * m.abs().max(1.0),
                "{key} row {r}: {got} vs {m}"
            );
        }
    }
}

/// Issue acceptance on the CWRU drive-end records at the speed stored in the files: the
/// strongest line of the envelope spectrum (5 Hz … 1 kHz; Hann frames of 16384 samples) lies within
/// 1 % of BPFI = 5.4152 × shaft speed for the inner-race record 105 and of BPFO = 3.5848 × for the
/// outer-race record 130, with a fixed 2–5 kHz band and with the band of the kurtogram
/// (`--band auto`). Measured: −0.31 % (105, 161.7 Hz) and +0.32 % (130, 107.6 Hz).
#[test]
fn cwru_envelope_lines_at_bpfi_and_bpfo() {
    for (file, name, mult) in [
        ("105_inner_race_007_0hp_12k_de.mat", "BPFI", 5.4152),
        ("130_outer_race_007_at6_0hp_12k_de.mat", "BPFO", 3.5848),
    ] {
        let s = cwru_de(file);
        let shaft = s.meta.file_rpm.unwrap() / 60.0;
        for band in [
            BandSelection::Band {
                low_hz: 2000.0,
                high_hz: 5000.0,
            },
            BandSelection::Kurtogram { levels: None },
        ] {
            let e = envelope_spectrum(
                &s,
                &EnvelopeOptions {
                    band,
                    ..EnvelopeOptions::default()
                },
            )
            .unwrap();
            let rep = fault_lines(
                &e.spectrum,
                shaft,
                &[(name.to_string(), mult)],
                3,
                0.01,
                (5.0, 1000.0),
            )
            .unwrap();
            let top = rep.strongest.unwrap();
            let dev = (top.frequency_hz - mult * shaft) / (mult * shaft);
            assert!(
                dev.abs() < 0.01,
                "{file} {band:?}: strongest {} Hz, {dev}",
                top.frequency_hz
            );
            assert_eq!(rep.lines[0].rank, Some(1));
            assert!((rep.lines[0].relative_amplitude - 1.0).abs() < 1e-12);
            // the second harmonic is marked too
            assert_eq!(rep.lines[0].harmonics.len(), 3);
        }
    }
}

/// The ball-fault record 118 is weakly expressed (CWRU README): in the envelope spectrum (2–5 kHz
/// and kurtogram bands) the line at 2 × BSF = 4.7135 × shaft speed is NOT the strongest — the
/// strongest lines are the shaft speed (1X, 29.9 Hz) and 215 Hz — and no peak lies within 1 % of
/// 2 × BSF. The report says so (rank `None`) instead of claiming a ball fault.
#[test]
fn cwru_ball_fault_is_reported_as_not_evident() {
    let s = cwru_de("118_ball_007_0hp_12k_de.mat");
    let shaft = s.meta.file_rpm.unwrap() / 60.0;
    for band in [
        BandSelection::Band {
            low_hz: 2000.0,
            high_hz: 5000.0,
        },
        BandSelection::Kurtogram { levels: None },
    ] {
        let e = envelope_spectrum(
            &s,
            &EnvelopeOptions {
                band,
                ..EnvelopeOptions::default()
            },
        )
        .unwrap();
        let rep = fault_lines(
            &e.spectrum,
            shaft,
            &[("2xBSF".to_string(), 4.7135)],
            2,
            0.01,
            (5.0, 1000.0),
        )
        .unwrap();
        let l = &rep.lines[0];
        assert!(l.rank.is_none(), "{band:?}: {l:?}");
        let top = rep.strongest.unwrap().frequency_hz;
        assert!(
            (top - shaft).abs() < 0.5 || (top - 215.4).abs() < 1.0,
            "{band:?}: strongest {top}"
        );
    }
}

/// Bad input: a band above the Nyquist frequency, reversed, a NaN sample.
#[test]
fn envelope_bad_input() {
    let sig = Signal::new("x", vec![0.0; 1000], 1000.0, EngUnit::parse("g").unwrap()).unwrap();
    for (lo, hi) in [(100.0, 600.0), (300.0, 200.0), (-1.0, 100.0)] {
        let e = envelope_spectrum(
            &sig,
            &EnvelopeOptions {
                band: BandSelection::Band {
                    low_hz: lo,
                    high_hz: hi,
                },
                ..EnvelopeOptions::default()
            },
        )
        .unwrap_err();
        assert!(e.to_string().contains("fs/2 = 500"), "{e}");
    }
    let mut bad = sig.clone();
    bad.samples[17] = f64::NAN;
    let e = envelope_spectrum(&bad, &EnvelopeOptions::default()).unwrap_err();
    assert!(e.to_string().contains("sample 17"), "{e}");
    let s = rotorlab_signal::spectrum::amplitude_spectrum(
        &[0.0; 64],
        64.0,
        "g",
        &SpectrumOptions {
            nfft: 64,
            ..SpectrumOptions::default()
        },
    )
    .unwrap();
    assert!(fault_lines(&s, 0.0, &[], 1, 0.01, (0.0, 10.0)).is_err());
    assert!(fault_lines(&s, 10.0, &[("X".into(), -1.0)], 1, 0.01, (0.0, 10.0)).is_err());
}

/// QA A3: a narrowband burst (4 Hann-windowed bursts of 40 ms at 8100 Hz, fs 20 kHz) plus
/// outer-race impacts on a 3500 Hz resonance at 107.5 Hz: the fast kurtogram's most impulsive
/// cell is the burst's, narrower than the defect frequency (a band narrower than the fault
/// frequency cannot carry its sidebands). With `impulsive_band_min_width` every chosen cell is
/// at least as wide as asked (487 Hz = 3 × BPFI of a 6205 at 30 Hz), and the width 0 gives the
/// same band as `impulsive_band`.
#[test]
fn kurtogram_band_respects_a_minimum_width() {
    let fs = 20_000.0;
    let n = 100_000;
    let mut rng = Lcg(11);
    let bpfo = 107.5;
    let mut x: Vec<f64> = (0..n).map(|_| 0.05 * rng.normal()).collect();
    let mut t = 0.0;
    while t < n as f64 / fs {
        let i0 = (t * fs) as usize;
        for k in 0..200 {
            if i0 + k < n {
                let tk = k as f64 / fs;
                x[i0 + k] +=
                    0.5 * (-0.05 * 2.0 * PI * 3500.0 * tk).exp() * (2.0 * PI * 3500.0 * tk).sin();
            }
        }
        t += 1.0 / bpfo;
    }
    let len = (0.04 * fs) as usize;
    for s0 in [0.6, 1.9, 3.1, 4.3] {
        let i0 = (s0 * fs) as usize;
        for k in 0..len {
            let w = 0.5 - 0.5 * (2.0 * PI * k as f64 / (len - 1) as f64).cos();
            let tt = (i0 + k) as f64 / fs;
            x[i0 + k] += 0.6 * w * (2.0 * PI * 8100.0 * tt).sin();
        }
    }
    let k = fast_kurtogram(&x, fs, None).unwrap();
    let free = impulsive_band(&k, &x, fs).unwrap();
    assert_eq!(impulsive_band_min_width(&k, &x, fs, 0.0).unwrap(), free);
    assert!(free.bandwidth_hz < bpfo, "{free:?}");
    let wide = impulsive_band_min_width(&k, &x, fs, 487.4).unwrap();
    assert!(wide.bandwidth_hz >= 487.4, "{wide:?}");
}

/// A small deterministic generator for the test above (LCG + Box–Muller).
struct Lcg(u64);
impl Lcg {
    fn u(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        (-2.0 * self.u().ln()).sqrt() * (2.0 * PI * self.u()).cos()
    }
}
