//! Regression tests of the QA sweep of the measurement-side commands (one per finding). Every
//! input is synthesised here; the references are closed forms or properties that must hold.

use rotorlab_signal::convert::{Method, convert, settled_range};
use rotorlab_signal::envelope::{BandSelection, EnvelopeOptions, envelope_spectrum};
use rotorlab_signal::nonlinear::{Embedding, LyapunovOptions, largest_lyapunov, poincare};
use rotorlab_signal::order::{
    AngleModel, KeyphasorOptions, OrderTrackOptions, Tacho, TacholessOptions, order_track,
    tacholess, tacholess_checked,
};
use rotorlab_signal::spectrum::{
    Detrend, SpectrumOptions, WelchOptions, amplitude_spectrum, welch,
};
use rotorlab_signal::units::{EngUnit, Overall, overall, squared};
use rotorlab_signal::{Signal, Window};
use std::f64::consts::PI;

const G: f64 = 9.80665;

fn sig(name: &str, x: Vec<f64>, fs: f64, unit: &str) -> Signal {
    Signal::new(name, x, fs, EngUnit::parse(unit).unwrap()).unwrap()
}

/// Deterministic standard normal numbers (xorshift + Box–Muller).
fn gauss(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed.max(1);
    let mut u = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| (-2.0 * u().ln()).sqrt() * (2.0 * PI * u()).cos())
        .collect()
}

/// Orbit of a 50 Hz 1X ellipse plus a 2X circle at 5120 Hz (102.4 samples per revolution), with a
/// square keyphasor pulse (its edge is located only to within a sample), optionally with a ½X
/// component of `half` µm.
fn orbit(half: f64) -> (Signal, Signal, AngleModel) {
    let (fs, f) = (5120.0, 50.0);
    let n = 10240;
    let t: Vec<f64> = (0..n).map(|i| i as f64 / fs).collect();
    let w = 2.0 * PI * f;
    let a: Vec<f64> = t
        .iter()
        .map(|&t| 30.0 * (w * t).cos() + 3.0 * (2.0 * w * t).cos() + half * (0.5 * w * t).cos())
        .collect();
    let b: Vec<f64> = t
        .iter()
        .map(|&t| 10.0 * (w * t).sin() + 3.0 * (2.0 * w * t).sin() + half * (0.5 * w * t).sin())
        .collect();
    let kp: Vec<f64> = t
        .iter()
        .map(|&t| if (t * f).fract() < 0.05 { 5.0 } else { 0.0 })
        .collect();
    let tacho = Tacho::from_signal(
        &sig("kp", kp, fs, "V"),
        &KeyphasorOptions {
            pulses_per_rev: 1,
            ..Default::default()
        },
    )
    .unwrap();
    (
        sig("pa", a, fs, "um"),
        sig("pb", b, fs, "um"),
        tacho.angle_model().unwrap(),
    )
}

/// Finding 1: a synchronous orbit seen through a square keyphasor at 102.4 samples/rev is
/// period 1 (it was "period 2": d1 = 0.0511 against the bare tolerance 0.05, from the ±½-sample
/// mark scatter), and a real ½X subharmonic (d1 of order 1) is still period 2.
#[test]
fn poincare_period_is_robust_to_keyphasor_sampling() {
    let (a, b, m) = orbit(0.0);
    let p = poincare(&a, Some(&b), &m, 90.0, 8).unwrap();
    assert_eq!(
        p.period,
        Some(1),
        "d = {:?}, τ = {}",
        p.return_distance,
        p.period_tolerance
    );
    // the jitter is real: d1 exceeds the bare tolerance, but stays under the allowance
    assert!(p.return_distance[0] > 0.02 && p.return_distance[0] < p.period_tolerance);
    let (a, b, m) = orbit(8.0);
    let p = poincare(&a, Some(&b), &m, 90.0, 8).unwrap();
    assert_eq!(
        p.period,
        Some(2),
        "d = {:?}, τ = {}",
        p.return_distance,
        p.period_tolerance
    );
    assert!(p.return_distance[0] > 0.5, "{:?}", p.return_distance);
}

fn am(noise: f64, seed: u64) -> Signal {
    let fs = 10240.0;
    let n = 51200;
    let e = gauss(n, seed);
    let x = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            (1.0 + 0.5 * (2.0 * PI * 37.0 * t).cos()) * (2.0 * PI * 800.0 * t).cos() + noise * e[i]
        })
        .collect();
    sig("acc", x, fs, "g")
}

fn line_near(s: &rotorlab_signal::spectrum::Spectrum, f: f64) -> f64 {
    s.peaks(usize::MAX, 0.0)
        .into_iter()
        .find(|p| (p.frequency_hz - f).abs() < 1.0)
        .map(|p| p.amplitude)
        .unwrap_or(0.0)
}

/// Finding 2: an amplitude-modulated tone, (1 + 0.5 cos 2π37t) cos 2π800t, is not impulsive.
/// With noise of σ = 0.05 the kurtogram's largest cell is a noise band (K = 0.66 in 2340–2360 Hz)
/// and without noise a band of rounding (K = 0.04 in 3413–5120 Hz, no energy); `--band auto` must
/// fall back to the whole band (warning `kurtogram_not_impulsive`), where the envelope line at
/// 37 Hz is m = 0.5 (closed form; 1 % for the noise). An impulsive record still gets its
/// resonance band.
#[test]
fn kurtogram_band_needs_significance_and_energy() {
    let o = EnvelopeOptions {
        band: BandSelection::Kurtogram { levels: None },
        spectrum: SpectrumOptions {
            nfft: 16384,
            ..SpectrumOptions::default()
        },
        ..EnvelopeOptions::default()
    };
    for (noise, seed) in [(0.0, 1), (0.05, 7), (0.05, 11), (0.05, 12345)] {
        let e = envelope_spectrum(&am(noise, seed), &o).unwrap();
        assert_eq!(
            e.band_source, "full",
            "noise {noise} seed {seed}: {:?}",
            e.band_hz
        );
        assert!(
            e.warnings
                .iter()
                .any(|w| w.code == "kurtogram_not_impulsive")
        );
        let a = line_near(&e.spectrum, 37.0);
        assert!(
            (a / 0.5 - 1.0).abs() < 0.01,
            "noise {noise}: 37 Hz line {a}"
        );
    }
    // impacts at 107 Hz ringing at 3 kHz (ζ = 2 %) in noise: the band holds 3 kHz
    let fs = 10240.0;
    let n = 51200;
    let e = gauss(n, 99);
    let mut x: Vec<f64> = e.iter().map(|v| 0.1 * v).collect();
    let (fr, zeta) = (3000.0, 0.02);
    let wr = 2.0 * PI * fr;
    let period = fs / 107.0;
    let mut k = 0.0;
    while k < n as f64 {
        let i0 = k.ceil() as usize;
        for (i, xi) in x.iter_mut().enumerate().skip(i0).take(400) {
            let t = (i as f64 - k) / fs;
            *xi += (-zeta * wr * t).exp() * (wr * t).sin();
        }
        k += period;
    }
    let best = rotorlab_signal::envelope::fast_kurtogram(&x, fs, None)
        .unwrap()
        .best;
    let e = envelope_spectrum(&sig("acc", x, fs, "g"), &o).unwrap();
    assert_eq!(e.band_source, "kurtogram", "{:?}", e.warnings);
    // the significant best cell is Antoni's best cell, and its envelope shows the impact rate
    assert_eq!(e.kurtogram_band, Some(best));
    let strongest = e
        .spectrum
        .peaks(usize::MAX, 0.0)
        .into_iter()
        .filter(|p| p.frequency_hz > 50.0 && p.frequency_hz < 500.0)
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .unwrap();
    assert!(
        (strongest.frequency_hz - 107.0).abs() < 1.0,
        "{strongest:?}"
    );
}

/// Finding 3: 1 g at 50 Hz + 0.5 g at 160 Hz, periodic over 10 s at 2560 Hz, integrated twice
/// with the default 2 Hz corner. The exact displacement is −g (cos ω1t/ω1² + 0.5 sin ω2t/ω2²):
/// RMS 70.343 µm, 0-pk 103.84 µm. Over the settled part (4/fc = 2 s left out at each end) the
/// waveform must match the exact integral within 0.05 µm (0.05 % of the 0-pk; the smooth high-pass
/// settles, the brick wall did not: 24 µm mid-record), the RMS within 0.05 % and the 0-pk within
/// 0.2 %; a
/// non-periodic record (50.37 / 161.3 Hz) within 0.2 µm.
#[test]
fn integration_levels_exclude_the_settling_transient() {
    let (fs, n) = (2560.0, 25600);
    for (f1, f2, tol) in [(50.0, 160.0, 0.05), (50.37, 161.3, 0.2)] {
        let (w1, w2) = (2.0 * PI * f1, 2.0 * PI * f2);
        let t: Vec<f64> = (0..n).map(|i| i as f64 / fs).collect();
        let a: Vec<f64> = t
            .iter()
            .map(|&t| (w1 * t).cos() + 0.5 * (w2 * t).sin())
            .collect();
        let d: Vec<f64> = t
            .iter()
            .map(|&t| -G * ((w1 * t).cos() / (w1 * w1) + 0.5 * (w2 * t).sin() / (w2 * w2)) * 1e6)
            .collect();
        let y = convert(
            &sig("acc", a, fs, "g"),
            &EngUnit::parse("um").unwrap(),
            Method::Frequency,
            2.0,
        )
        .unwrap();
        let (i0, i1) = settled_range(n, fs, 2.0).unwrap();
        assert_eq!((i0, i1), (5120, n - 5120));
        let err = (i0..i1)
            .map(|i| (y.samples[i] - d[i]).abs())
            .fold(0.0, f64::max);
        assert!(
            err < tol,
            "{f1} Hz: max error {err} um over the settled part"
        );
        let (go, want): (Overall, Overall) = (overall(&y.samples[i0..i1]), overall(&d[i0..i1]));
        assert!(
            (go.rms / want.rms - 1.0).abs() < 5e-4,
            "{} vs {}",
            go.rms,
            want.rms
        );
        assert!((go.zero_peak / want.zero_peak - 1.0).abs() < 2e-3);
    }
    // the closed-form levels of the periodic record
    let rms = G
        * 1e6
        * (0.5 / (2.0 * PI * 50.0f64).powi(4) + 0.125 / (2.0 * PI * 160.0f64).powi(4)).sqrt();
    assert!((rms - 70.343).abs() < 1e-3, "{rms}");
    // a record shorter than three settling times has no settled part
    assert_eq!(settled_range(1000, 1000.0, 2.0), None);
}

/// Finding 4: a pure 25 Hz tone on 1.25 Hz lines (Hann) has no sidebands at ±5 Hz (its main-lobe
/// neighbour at 23.75 Hz, 2.12 = half the carrier, was taken for fc − fm); a real AM tone,
/// (1 + 0.5 cos 2π5t) 3 cos 2π25t, has them at 0.75 = 3 × 0.5/2 (closed form, 0.5 %); spacing
/// below two main-lobe half-widths is refused with a warning.
#[test]
fn sidebands_are_local_maxima_outside_the_carrier_lobe() {
    let (fs, n) = (2560.0, 25600);
    let o = SpectrumOptions {
        nfft: 2048,
        ..SpectrumOptions::default()
    };
    let tone: Vec<f64> = (0..n)
        .map(|i| 3.0 * (2.0 * PI * 25.0 * i as f64 / fs).cos())
        .collect();
    let s = amplitude_spectrum(&tone, fs, "mm/s", &o).unwrap();
    let (m, w) = s.sidebands_checked(25.0, 5.0, 2, 3);
    assert!(w.is_empty());
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].label, "fc");
    assert!((m[0].amplitude / 3.0 - 1.0).abs() < 1e-6);
    let amx: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            3.0 * (1.0 + 0.5 * (2.0 * PI * 5.0 * t).cos()) * (2.0 * PI * 25.0 * t).cos()
        })
        .collect();
    let s = amplitude_spectrum(&amx, fs, "mm/s", &o).unwrap();
    let (m, _) = s.sidebands_checked(25.0, 5.0, 1, 3);
    assert_eq!(m.len(), 3, "{m:?}");
    for mk in m.iter().filter(|mk| mk.label != "fc") {
        assert!((mk.amplitude / 0.75 - 1.0).abs() < 5e-3, "{mk:?}");
    }
    let (m, w) = s.sidebands_checked(25.0, 2.0, 2, 3);
    assert_eq!(m.len(), 1);
    assert_eq!(w[0].code, "sidebands_not_resolved");
}

/// Finding 5: tacholess order tracking of a run-up 10 → 40 Hz in 20 s (θ = 2π(10t + 0.75t²)),
/// 2 µm 1X at 30° lag and 0.5 µm 2X at 100°: the amplitudes within 0.5 % / 1 % and the 1X
/// relative phase constant within 0.5° over the run (it drifted by 41°, with −3 % / −12 %
/// amplitudes, before the phase refinement); the 2X relative phase is 100° + 2(φ1 − 30°).
#[test]
fn tacholess_angle_does_not_drift() {
    let (fs, n) = (5120.0, 102400);
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            let th = 2.0 * PI * (10.0 * t + 0.75 * t * t);
            2.0 * (th - 30f64.to_radians()).cos() + 0.5 * (2.0 * th - 100f64.to_radians()).cos()
        })
        .collect();
    let m = tacholess(
        &x,
        fs,
        0.0,
        &TacholessOptions {
            order: 1.0,
            min_rpm: 500.0,
            max_rpm: 2500.0,
            nfft: 8192,
            overlap: 0.5,
        },
    )
    .unwrap();
    let s = sig("probe", x, fs, "um");
    let tr = order_track(
        &s,
        &m,
        &OrderTrackOptions {
            orders: vec![1.0, 2.0],
            revs_per_block: 50,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(tr.points.len() >= 8);
    let ph0 = tr.points[0].vectors[0].phase_lag_deg;
    for p in &tr.points {
        let (v1, v2) = (&p.vectors[0], &p.vectors[1]);
        assert!((v1.amplitude / 2.0 - 1.0).abs() < 5e-3, "{p:?}");
        assert!((v2.amplitude / 0.5 - 1.0).abs() < 1e-2, "{p:?}");
        let d1 = (v1.phase_lag_deg - ph0 + 180.0).rem_euclid(360.0) - 180.0;
        assert!(d1.abs() < 0.5, "1X phase drift {d1}°");
        let want2 = (100.0 + 2.0 * (v1.phase_lag_deg - 30.0)).rem_euclid(360.0);
        let d2 = (v2.phase_lag_deg - want2 + 180.0).rem_euclid(360.0) - 180.0;
        assert!(d2.abs() < 1.0, "2X phase {} vs {want2}", v2.phase_lag_deg);
        // speed at the block's mid-time: 60 (10 + 1.5 t) rpm, within 0.5 %
        let want = 60.0 * (10.0 + 1.5 * p.time_s);
        assert!(
            (p.speed_rpm / want - 1.0).abs() < 5e-3,
            "{} vs {want}",
            p.speed_rpm
        );
    }
}

/// Finding 6: a pure sine with a non-default embedding (τ = 5, m = 3, 50 steps) has no
/// exponential divergence: λ₁ is not estimated (it was 1.753 /s, the slope of the oscillating
/// separations), and the warning says so.
#[test]
fn sine_lyapunov_is_not_a_growth_rate() {
    let fs = 2560.0;
    let x: Vec<f64> = (0..5000)
        .map(|i| 4.2426 * (2.0 * PI * 25.0 * i as f64 / fs - 1.0).cos())
        .collect();
    let o = LyapunovOptions {
        steps: Some(50),
        ..LyapunovOptions::new(
            Embedding {
                dimension: 3,
                delay: 5,
            },
            1.0 / fs,
        )
    };
    let l = largest_lyapunov(&x, &o).unwrap();
    assert_eq!(l.exponent, None, "slope {}", l.fit_slope);
    assert!(l.warnings.iter().any(|w| w.code == "no_divergence"));
}

/// Finding 7: a squared compound unit is parenthesised: (mm/s)^2/Hz, not mm/s^2/Hz (which reads
/// as an acceleration per Hz); simple units are not.
#[test]
fn psd_units_of_compound_units() {
    assert_eq!(squared("mm/s"), "(mm/s)^2");
    assert_eq!(squared("m/s^2"), "(m/s^2)^2");
    assert_eq!(squared("g"), "g^2");
    assert_eq!(squared(""), "");
    let x: Vec<f64> = (0..1024).map(|i| (i as f64 * 0.3).sin()).collect();
    let o = WelchOptions {
        nperseg: 256,
        noverlap: 128,
        window: Window::Hann,
        detrend: Detrend::Constant,
    };
    assert_eq!(welch(&x, 1000.0, "mm/s", &o).unwrap().units, "(mm/s)^2/Hz");
    assert_eq!(welch(&x, 1000.0, "g", &o).unwrap().units, "g^2/Hz");
    // finding 10: the PSD refuses a frame the spectrum refuses (2 samples)
    let o2 = WelchOptions {
        nperseg: 2,
        noverlap: 1,
        window: Window::Hann,
        detrend: Detrend::Constant,
    };
    assert!(welch(&x[..2], 1000.0, "g", &o2).is_err());
    let s = SpectrumOptions {
        nfft: 2,
        window: Window::Hann,
        ..SpectrumOptions::default()
    };
    assert!(amplitude_spectrum(&x[..2], 1000.0, "g", &s).is_err());
}

/// Finding 10: revs_per_block = 0 is refused, and a block longer than the record is an error,
/// not an empty track. Finding 12: a constant 3000 rpm with a speed scatter of ±0.03 rpm falls
/// in one step of 100 rpm (a speed within 0.1 % of a step of a boundary is on it).
#[test]
fn order_track_blocks_and_speed_steps() {
    let fs = 2560.0;
    // 50 Hz (3000 rpm) for 10 s: 500 revolutions, marks every 1/50 s with ±1e-7 s of scatter
    let marks: Vec<f64> = (0..500)
        .map(|k| k as f64 / 50.0 + if k % 2 == 0 { 1e-7 } else { -1e-7 })
        .collect();
    let m = AngleModel::from_revolutions(&marks).unwrap();
    let x: Vec<f64> = (0..25600)
        .map(|i| (2.0 * PI * 50.0 * i as f64 / fs).cos())
        .collect();
    let s = sig("vel", x, fs, "mm/s");
    let o = |r| OrderTrackOptions {
        orders: vec![1.0],
        revs_per_block: r,
        ..Default::default()
    };
    assert!(order_track(&s, &m, &o(0)).is_err());
    let e = order_track(&s, &m, &o(600)).unwrap_err().to_string();
    assert!(e.contains("fewer than one block of 600"), "{e}");
    let tr = order_track(&s, &m, &o(1)).unwrap();
    let speeds: Vec<f64> = tr.points.iter().map(|p| p.speed_rpm).collect();
    assert!(speeds.iter().any(|v| *v < 3000.0) && speeds.iter().any(|v| *v > 3000.0));
    let steps = tr.per_speed_step(100.0).unwrap();
    assert_eq!(
        steps.len(),
        1,
        "{:?}",
        steps.iter().map(|p| p.speed_rpm).collect::<Vec<_>>()
    );
    assert!((steps[0].vectors[0].amplitude - 1.0).abs() < 1e-3);
}

/// Finding 12: the CWT frequency grid ends at the stated upper frequency (10 → 100 Hz at 8
/// voices stopped at 95.137 Hz = 10 · 2^(26/8)).
#[test]
fn cwt_grid_includes_the_upper_end() {
    let f = rotorlab_signal::cwt::log_frequencies(10.0, 100.0, 8).unwrap();
    assert_eq!(f[0], 10.0);
    assert_eq!(*f.last().unwrap(), 100.0);
    assert!((f[f.len() - 2] - 10.0 * 2f64.powf(26.0 / 8.0)).abs() < 1e-9);
    // a whole number of steps is not given a duplicate end
    let g = rotorlab_signal::cwt::log_frequencies(10.0, 80.0, 4).unwrap();
    assert_eq!(g.len(), 13);
    assert_eq!(*g.last().unwrap(), 80.0);
}

/// Findings 7 and 11: reading CSV and MAT files. An unknown unit in a CSV header is kept as a
/// label with the warning `unknown_unit`; a header-only file and a one-row file with a time
/// column say so; a MAT file with a valid header and garbage after it names the problem without
/// parser internals.
#[test]
fn file_reading_messages() {
    use rotorlab_signal::io::{ReadOptions, read};
    let dir = std::env::temp_dir().join(format!("rotorlab-qa-signal-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("furlong.csv");
    std::fs::write(&p, "time,vel (furlong/fortnight)\n0,1\n0.001,2\n0.002,3\n").unwrap();
    let s = read(&p, None, &ReadOptions::default()).unwrap();
    assert!(
        s.warnings.iter().any(|w| w.code == "unknown_unit"),
        "{:?}",
        s.warnings
    );
    let p = dir.join("header.csv");
    std::fs::write(&p, "time,vel (mm/s)\n").unwrap();
    let e = read(&p, None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("no data rows"), "{e}");
    let p = dir.join("one.csv");
    std::fs::write(&p, "time,vel (mm/s)\n0,1.0\n").unwrap();
    let e = read(&p, None, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("one data row"), "{e}");
    let p = dir.join("garbage.mat");
    let mut b = b"MATLAB 5.0 MAT-file, written by a test".to_vec();
    b.resize(116, b' ');
    b.extend_from_slice(&[0; 8]);
    b.extend_from_slice(&[0x00, 0x01, b'I', b'M']);
    b.extend_from_slice(&[0xff; 64]);
    std::fs::write(&p, &b).unwrap();
    let e = read(
        &p,
        None,
        &ReadOptions {
            fs_hz: Some(1000.0),
            time_column: None,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not a readable MATLAB v5 file"), "{e}");
    assert!(!e.contains("ParseError") && !e.contains("code:"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Tacholess speed where the followed component vanishes: the run-up of
/// `tacholess_angle_does_not_drift` (10 → 40 Hz in 20 s), its 1X faded out between 8 and 12 s
/// over white noise of 0.02 µm RMS (xorshift). The frames whose band holds no clear peak are
/// reported (`tacholess_weak_component`, their span inside the gap widened by one frame of
/// 1.6 s); the clean record gives no warning at all. (Before, the speed there followed the
/// noise without a word.)
#[test]
fn tacholess_warns_where_the_component_vanishes() {
    let (fs, n) = (5120.0, 102400);
    let opts = TacholessOptions {
        order: 1.0,
        min_rpm: 500.0,
        max_rpm: 2500.0,
        nfft: 8192,
        overlap: 0.5,
    };
    let mut seed: u64 = 0x2545_F491_4F6C_DD1D;
    let mut noise = || {
        // sum of 4 uniforms: near-Gaussian, variance 4/12
        (0..4)
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .sum::<f64>()
            * (3.0f64).sqrt()
    };
    let run = |fade: bool, noise: &mut dyn FnMut() -> f64| -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 / fs;
                let th = 2.0 * PI * (10.0 * t + 0.75 * t * t);
                let a = if fade && (8.0..12.0).contains(&t) {
                    0.0
                } else {
                    2.0
                };
                a * (th - 0.5).cos() + 0.02 * noise()
            })
            .collect()
    };
    let (_, w) = tacholess_checked(&run(false, &mut noise), fs, 0.0, &opts).unwrap();
    assert!(w.is_empty(), "{w:?}");
    let (_, w) = tacholess_checked(&run(true, &mut noise), fs, 0.0, &opts).unwrap();
    let weak = w
        .iter()
        .find(|w| w.code == "tacholess_weak_component")
        .unwrap_or_else(|| panic!("{w:?}"));
    // "between A and B s": frame centres inside the gap widened by one frame (1.6 s)
    let nums: Vec<f64> = weak
        .message
        .split("between ")
        .nth(1)
        .unwrap()
        .split(" s)")
        .next()
        .unwrap()
        .split(" and ")
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        nums[0] >= 8.0 - 0.8 && nums[1] <= 12.0 + 0.8 && nums[0] < nums[1],
        "{}",
        weak.message
    );
}
