//! Keyphasor and order analysis on synthetic run-ups with known amplitude, phase and speed
//! profiles (closed forms).

mod common;
use common::*;
use rotorlab_signal::order::{
    AngleModel, KeyphasorOptions, OrderTrackOptions, Tacho, TacholessOptions, cascade, order_track,
    pulse_times, tacholess, tracking_filter,
};
use rotorlab_signal::spectrum::SpectrumOptions;
use rotorlab_signal::{EngUnit, Signal, SignalError};
use std::f64::consts::PI;

const FS: f64 = 10_000.0;
const F0: f64 = 10.0; // Hz at t = 0 (600 rpm)
const ALPHA: f64 = 4.5; // Hz/s: 600 rpm to 6000 rpm in 20 s

/// Shaft angle of the run-up, rad.
fn theta(t: f64) -> f64 {
    2.0 * PI * (F0 * t + 0.5 * ALPHA * t * t)
}

/// Time of revolution k (θ = 2πk).
fn rev_time(k: usize) -> f64 {
    (-F0 + (F0 * F0 + 2.0 * ALPHA * k as f64).sqrt()) / ALPHA
}

/// A keyphasor channel: 0 V, 5 V pulses of 1 ms with linear edges of 0.4 ms centred on the
/// given mark times (so the 2.5 V crossing of each rising edge is the mark itself).
fn keyphasor(n: usize, marks: &[f64]) -> Signal {
    let rise = 4e-4;
    let mut v = vec![0.0; n];
    for &tk in marks {
        let i0 = (((tk - rise) * FS).floor().max(0.0)) as usize;
        let i1 = (((tk + 1e-3) * FS).ceil() as usize).min(n);
        for (i, x) in v.iter_mut().enumerate().take(i1).skip(i0) {
            let t = i as f64 / FS;
            *x = 5.0 * ((t - tk) / rise + 0.5).clamp(0.0, 1.0);
        }
    }
    Signal::new("kp", v, FS, EngUnit::parse("V").unwrap()).unwrap()
}

fn run_up(n: usize, comps: &[(f64, f64, f64)]) -> Signal {
    let x = (0..n)
        .map(|i| {
            let t = i as f64 / FS;
            comps
                .iter()
                .map(|(o, a, lag)| a * (o * theta(t) - lag.to_radians()).cos())
                .sum()
        })
        .collect();
    Signal::new("probe", x, FS, EngUnit::parse("um").unwrap()).unwrap()
}

fn marks(n: usize) -> Vec<f64> {
    let t_end = n as f64 / FS;
    (1..)
        .map(rev_time)
        .take_while(|t| *t < t_end - 2e-3)
        .collect()
}

/// Keyphasor speed on pulses with random timing jitter (±50 µs) and noise-free linear edges:
/// every detected mark equals its jittered time within 1e-9 s and every revolution's speed is
/// 60/Δt exactly (1e-8 relative); the hysteresis ignores a noisy plateau.
#[test]
fn keyphasor_speed_exact_with_jitter() {
    let n = 40_000;
    let mut g = Normal::new(11);
    let m: Vec<f64> = marks(n)
        .into_iter()
        .map(|t| t + 50e-6 * (g.sample()).clamp(-1.0, 1.0))
        .collect();
    let mut kp = keyphasor(n, &m);
    // noise on the plateau and the baseline, below the hysteresis
    for (i, v) in kp.samples.iter_mut().enumerate() {
        if *v == 0.0 || *v == 5.0 {
            *v += 0.2 * ((i * 7919) % 13) as f64 / 13.0 - 0.1;
        }
    }
    let o = KeyphasorOptions {
        threshold: Some(2.5),
        ..Default::default()
    };
    let tach = Tacho::from_signal(&kp, &o).unwrap();
    assert_eq!(tach.rev_times_s.len(), m.len());
    for (a, b) in tach.rev_times_s.iter().zip(&m) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    for (s, w) in tach.speeds().iter().zip(m.windows(2)) {
        let want = 60.0 / (w[1] - w[0]);
        assert!((s.speed_rpm / want - 1.0).abs() < 1e-8);
    }
    // falling edges of an inverted channel give the same marks
    let inv: Vec<f64> = kp.samples.iter().map(|v| -v).collect();
    let o = KeyphasorOptions {
        edge: rotorlab_signal::order::Edge::Falling,
        threshold: Some(-2.5),
        ..Default::default()
    };
    let t2 = pulse_times(&inv, FS, 0.0, "kp", &o).unwrap();
    assert!(max_abs_diff(&t2, &tach.rev_times_s) < 1e-9);
    // two pulses per revolution: every second one is a mark
    let o = KeyphasorOptions {
        pulses_per_rev: 2,
        threshold: Some(2.5),
        ..Default::default()
    };
    let t3 = Tacho::from_signal(&kp, &o).unwrap();
    assert_eq!(t3.rev_times_s.len(), m.len().div_ceil(2));
}

/// The angle model through the marks of a constant-acceleration run-up is exact (θ is
/// quadratic): angle within 1e-9 rad and speed within 1e-9 relative between the marks.
#[test]
fn angle_model_exact_for_constant_acceleration() {
    let m = marks(100_000);
    let model = AngleModel::from_revolutions(&m).unwrap();
    for i in 0..1000 {
        let t = m[0] + (m[m.len() - 1] - m[0]) * i as f64 / 999.0;
        let want = theta(t) - theta(m[0]);
        assert!((model.angle(t).unwrap() - want).abs() < 1e-9, "t = {t}");
        let rpm = 60.0 * (F0 + ALPHA * t);
        assert!((model.speed_rpm(t).unwrap() / rpm - 1.0).abs() < 1e-9);
        let back = model.time_of_angle(want).unwrap();
        assert!((back - t).abs() < 1e-9);
    }
}

/// Order tracking of a 600 → 6000 rpm run-up with 1X = 1 µm at 30° lag and 2X = 0.4 µm at 250°:
/// every revolution gives 1X and 2X amplitudes within 1e-4 relative and phase lags within 0.01°
/// (cubic interpolation to 64 samples/rev; the largest error is at the top speed, where 2X is
/// at fs/50), and the speed of each point is the revolution's mean speed.
#[test]
fn order_track_constant_orders_on_run_up() {
    let n = 200_000;
    let sig = run_up(n, &[(1.0, 1.0, 30.0), (2.0, 0.4, 250.0)]);
    let tach = Tacho::from_signal(&keyphasor(n, &marks(n)), &KeyphasorOptions::default()).unwrap();
    let model = tach.angle_model().unwrap();
    let tr = order_track(&sig, &model, &OrderTrackOptions::default()).unwrap();
    assert!(tr.phase_referenced);
    assert!(tr.points.len() > 1000);
    for p in &tr.points {
        let (v1, v2) = (&p.vectors[0], &p.vectors[1]);
        assert!((v1.amplitude - 1.0).abs() < 1e-4, "{p:?}");
        assert!((v2.amplitude / 0.4 - 1.0).abs() < 1e-4, "{p:?}");
        assert!((v1.phase_lag_deg - 30.0).abs() < 0.01, "{p:?}");
        assert!((v2.phase_lag_deg - 250.0).abs() < 0.01, "{p:?}");
    }
    let sp = tach.speeds();
    for (p, s) in tr.points.iter().zip(&sp) {
        assert!((p.speed_rpm / s.speed_rpm - 1.0).abs() < 1e-9);
    }
    // pk-pk convention doubles the amplitudes
    let o = OrderTrackOptions {
        convention: rotorlab_signal::Amplitude::PeakPeak,
        ..Default::default()
    };
    let tr2 = order_track(&sig, &model, &o).unwrap();
    assert!((tr2.points[10].vectors[0].amplitude - 2.0).abs() < 2e-4);
}

/// Bode data of a resonance passed on a run-up: the 1X response of a single-degree-of-freedom
/// rotor (ω_n = 50 Hz = 3000 rpm, ζ = 0.05) to unbalance, A = r²/√((1−r²)² + (2ζr)²), lag
/// 45° + atan2(2ζr, 1 − r²), imposed with the instantaneous speed. Per revolution the tracked
/// amplitude is within 1 % and the lag within 0.5° of the formula at the revolution's mean
/// speed (the response changes within a revolution near the peak), and the peak of the
/// 50-rpm-step Bode data lies within one step of the resonance peak r = 1/√(1 − 2ζ²)
/// (3007.5 rpm), with the formula's lag there within 1°.
#[test]
fn bode_of_a_resonance() {
    let (wn, z) = (50.0, 0.05);
    let resp = |f: f64| {
        let r = f / wn;
        let a = r * r / ((1.0 - r * r).powi(2) + (2.0 * z * r).powi(2)).sqrt();
        let lag = 45.0 + (2.0 * z * r).atan2(1.0 - r * r).to_degrees();
        (a, lag)
    };
    let n = 200_000;
    let x = (0..n)
        .map(|i| {
            let t = i as f64 / FS;
            let (a, lag) = resp(F0 + ALPHA * t);
            a * (theta(t) - lag.to_radians()).cos()
        })
        .collect();
    let sig = Signal::new("probe", x, FS, EngUnit::parse("um").unwrap()).unwrap();
    let model = AngleModel::from_revolutions(&marks(n)).unwrap();
    let o = OrderTrackOptions {
        orders: vec![1.0],
        ..Default::default()
    };
    let tr = order_track(&sig, &model, &o).unwrap();
    for p in &tr.points {
        let (a, lag) = resp(p.speed_rpm / 60.0);
        let v = p.vectors[0];
        assert!(
            (v.amplitude / a - 1.0).abs() < 0.01,
            "{} rpm: {} vs {a}",
            p.speed_rpm,
            v.amplitude
        );
        assert!(
            (v.phase_lag_deg - lag).abs() < 0.5,
            "{} rpm: {} vs {lag}",
            p.speed_rpm,
            v.phase_lag_deg
        );
    }
    let steps = tr.per_speed_step(50.0).unwrap();
    let peak = steps
        .iter()
        .max_by(|a, b| a.vectors[0].amplitude.total_cmp(&b.vectors[0].amplitude))
        .unwrap();
    let fpk = wn / (1.0 - 2.0 * z * z).sqrt() * 60.0;
    assert!(
        (peak.speed_rpm - fpk).abs() < 50.0,
        "{} vs {fpk}",
        peak.speed_rpm
    );
    let (_, lag_pk) = resp(peak.speed_rpm / 60.0);
    assert!((peak.vectors[0].phase_lag_deg - lag_pk).abs() < 1.0);
    // through the resonance the lag grows by about 180°: from ~45° to ~225°
    assert!(steps[0].vectors[0].phase_lag_deg < 50.0);
    assert!(steps.last().unwrap().vectors[0].phase_lag_deg > 215.0);
    assert!(tr.per_speed_step(0.0).is_err());
}

/// Tracking band-pass at 1X and 2X of the run-up: the filtered 1X equals A1 cos(θ − φ1) within
/// 1e-3 of A1 away from the ends (2 s), its instantaneous vector reads A1 and φ1 (0.1°), and
/// the 2X filter reads A2.
#[test]
fn tracking_filter_follows_the_order() {
    let n = 100_000;
    let sig = run_up(n, &[(1.0, 1.0, 30.0), (2.0, 0.4, 250.0)]);
    let model = AngleModel::from_revolutions(&marks(n)).unwrap();
    let tr = tracking_filter(&sig, &model, 1.0, 2.0).unwrap();
    let t2 = tracking_filter(&sig, &model, 2.0, 2.0).unwrap();
    let (i0, i1) = tr.valid;
    // the low-pass of ±2 Hz has end transients decaying as e^(-4.8 t): skip 2 s at each end
    for i in (i0 + 20_000..i1 - 20_000).step_by(7) {
        let t = i as f64 / FS;
        let want = (theta(t) - 30f64.to_radians()).cos();
        assert!(
            (tr.filtered[i] - want).abs() < 1e-3,
            "sample {i}: {} vs {want}, amp {} lag {}",
            tr.filtered[i],
            tr.amplitude[i],
            tr.phase_lag_deg[i]
        );
        assert!((tr.amplitude[i] - 1.0).abs() < 1e-3);
        // phase relative to the first mark: θ(t) − θ(t_first) is the model angle
        assert!((tr.phase_lag_deg[i] - 30.0).abs() < 0.1);
        assert!((t2.amplitude[i] - 0.4).abs() < 1e-3);
    }
}

/// Tacholess speed from the dominant 1X with noise: within 0.5 % of the true speed at every
/// frame centre after the first 0.4 s, within 3 % before it, where 1X is less than 2.5 lines
/// (12 Hz) from DC (2048-point frames of 4.9 Hz resolution; the speed changes by 0.9 Hz within a
/// frame).
#[test]
fn tacholess_speed_from_dominant_order() {
    let n = 200_000;
    let mut sig = run_up(n, &[(1.0, 1.0, 30.0), (2.0, 0.2, 250.0)]);
    let mut g = Normal::new(5);
    sig.samples.iter_mut().for_each(|v| *v += 0.05 * g.sample());
    let o = TacholessOptions {
        order: 1.0,
        min_rpm: 400.0,
        max_rpm: 7000.0,
        nfft: 2048,
        overlap: 0.5,
    };
    let m = tacholess(&sig.samples, FS, 0.0, &o).unwrap();
    assert!(!m.referenced);
    for &t in &m.t {
        let want = 60.0 * (F0 + ALPHA * t);
        let got = m.speed_rpm(t).unwrap();
        // below 2.5 lines (the first 0.4 s) the tone's negative-frequency image biases the peak
        let tol = if t < 0.4 { 0.03 } else { 0.005 };
        assert!((got / want - 1.0).abs() < tol, "t = {t}: {got} vs {want}");
    }
    // order tracking with the tacholess angle: the 1X amplitude stays within 2 % of 1
    let tr = order_track(
        &sig,
        &m,
        &OrderTrackOptions {
            orders: vec![1.0],
            revs_per_block: 4,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!tr.phase_referenced);
    for p in &tr.points {
        assert!((p.vectors[0].amplitude - 1.0).abs() < 0.02, "{p:?}");
    }
}

/// Cascade of the run-up: each frame's largest line is the 1X at the frame's mean speed within
/// one line, and the row speed is the mean speed over the frame, or over the part of it the
/// keyphasor covers when that is at least half (1e-9 relative).
#[test]
fn cascade_follows_speed() {
    let n = 200_000;
    let sig = run_up(n, &[(1.0, 1.0, 30.0), (2.0, 0.4, 250.0)]);
    let model = AngleModel::from_revolutions(&marks(n)).unwrap();
    let o = SpectrumOptions {
        nfft: 4096,
        overlap: 0.5,
        ..Default::default()
    };
    let c = cascade(&sig, &o, Some(&model)).unwrap();
    let mut with_speed = 0;
    for r in &c.rows {
        let k = (1..r.amplitude.len())
            .max_by(|&i, &j| r.amplitude[i].total_cmp(&r.amplitude[j]))
            .unwrap();
        let f_mid = F0 + ALPHA * r.time_s;
        assert!(
            (c.frequency_hz[k] - f_mid).abs() <= c.resolution_hz,
            "{} s",
            r.time_s
        );
        if let Some(s) = r.speed_rpm {
            with_speed += 1;
            // mean speed over the frame (over the part after the first mark / before the
            // last for the end frames) = speed at the centre for constant acceleration
            let dt = (o.nfft - 1) as f64 / FS;
            let (m0, m1) = model.span();
            let t_a = (r.time_s - dt / 2.0).max(m0);
            let t_b = (r.time_s + dt / 2.0).min(m1);
            let want = (theta(t_b) - theta(t_a)) / (2.0 * PI) * 60.0 / (t_b - t_a);
            assert!((s / want - 1.0).abs() < 1e-9);
        }
    }
    assert!(with_speed > 80);
    // the first frame starts before the first mark (0.097 s) but is mostly covered (QA: it
    // had no speed)
    assert!(c.rows[0].speed_rpm.is_some());
    // a spectrogram without a speed reference has no speeds
    let s = cascade(&sig, &o, None).unwrap();
    assert!(s.rows.iter().all(|r| r.speed_rpm.is_none()));
}

/// Bad input: a keyphasor with no pulses (constant, or never reaching the threshold), with a
/// single pulse, an order above the angle sampling.
#[test]
fn keyphasor_and_order_errors() {
    let flat = Signal::new("kp", vec![1.0; 1000], FS, EngUnit::parse("V").unwrap()).unwrap();
    let e = Tacho::from_signal(&flat, &KeyphasorOptions::default()).unwrap_err();
    assert!(matches!(e, SignalError::NoPulses { .. }) && e.to_string().contains("constant"));
    let kp = keyphasor(20_000, &marks(20_000));
    let o = KeyphasorOptions {
        threshold: Some(7.0),
        ..Default::default()
    };
    let e = Tacho::from_signal(&kp, &o).unwrap_err().to_string();
    assert!(
        e.contains("no rising crossing of the threshold 7") && e.contains("0 .. 5"),
        "{e}"
    );
    let one = keyphasor(20_000, &[0.5]);
    let e = Tacho::from_signal(&one, &KeyphasorOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("at least two revolutions"), "{e}");
    let sig = run_up(20_000, &[(1.0, 1.0, 0.0)]);
    let model = AngleModel::from_revolutions(&marks(20_000)).unwrap();
    let o = OrderTrackOptions {
        orders: vec![40.0],
        ..Default::default()
    };
    let e = order_track(&sig, &model, &o).unwrap_err().to_string();
    assert!(e.contains("cannot resolve order 40"), "{e}");
}

/// QA B1: a constant-speed angle model at 1e30 rpm (or any speed above fs/2) over a 1 s record
/// at 1 kHz is refused with a typed `speed` error instead of allocating 1e28 × samples per
/// revolution (it panicked with a capacity overflow), as is 600 Hz; 499 Hz (under fs/2) passes,
/// and an angle signal beyond the size limit is refused as `samples_per_rev`.
#[test]
fn resample_angle_refuses_absurd_sizes() {
    use rotorlab_signal::order::{AngleModel, resample_angle};
    let fs = 1000.0;
    let x: Vec<f64> = (0..1000).map(|i| (i as f64 * 0.1).sin()).collect();
    let t1 = 0.999;
    let model =
        |hz: f64| AngleModel::new(vec![0.0, t1], vec![0.0, 2.0 * PI * hz * t1], false).unwrap();
    for hz in [1e30 / 60.0, 600.0] {
        match resample_angle(&x, fs, 0.0, &model(hz), 8) {
            Err(rotorlab_signal::SignalError::Invalid { field, .. }) => assert_eq!(field, "speed"),
            other => panic!("{hz}: {:?}", other.map(|a| a.samples.len())),
        }
    }
    assert!(resample_angle(&x, fs, 0.0, &model(499.0), 8).is_ok());
    // 400 revolutions × 2^17 samples per revolution = 5.2e7 > 2^24
    match resample_angle(&x, fs, 0.0, &model(400.0), 1 << 17) {
        Err(rotorlab_signal::SignalError::Invalid { field, .. }) => {
            assert_eq!(field, "samples_per_rev")
        }
        other => panic!("{:?}", other.map(|a| a.samples.len())),
    }
}

/// Keyphasor repair (QA: one missed pulse made a 750 rpm "revolution" with 1X 19 µm and 2X
/// 42 µm, and a glitch a 2492 rpm one). A steady 1500 rpm record (1X 50 µm at 60° lag, no 2X)
/// whose keyphasor misses the pulses of revolutions 39 and 80–81 and has two extra pulses (3 ms
/// after mark 30, mid-revolution after mark 70): the repaired marks equal the true ones to
/// 1e-9 s (constant speed: the missed marks lie at equal spacing), with the warning
/// `keyphasor_repaired` counting 3 inserted and 2 removed pulses; every order-tracked
/// revolution then reads 1500 rpm (1e-6), 1X 50 µm (1e-4) at 60° (0.01°) and 2X below 1e-3 µm.
/// On the 600 → 6000 rpm run-up (4.5 % speed change per revolution at the start) nothing is
/// repaired or warned.
#[test]
fn keyphasor_missed_and_extra_pulses_are_repaired() {
    let fs = FS;
    let n = 60_000;
    let fr = 25.0;
    let truth: Vec<f64> = (1..)
        .map(|k| k as f64 / fr + 1e-4)
        .take_while(|t| *t < n as f64 / fs - 2e-3)
        .collect();
    let mut m: Vec<f64> = truth
        .iter()
        .enumerate()
        .filter(|(k, _)| ![39, 80, 81].contains(k))
        .map(|(_, t)| *t)
        .collect();
    m.push(truth[30] + 3e-3);
    m.push(truth[70] + 0.5 / fr);
    m.sort_by(f64::total_cmp);
    let tach = Tacho::from_signal(&keyphasor(n, &m), &KeyphasorOptions::default()).unwrap();
    assert_eq!(tach.rev_times_s.len(), truth.len());
    for (a, b) in tach.rev_times_s.iter().zip(&truth) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    let w = tach
        .warnings
        .iter()
        .find(|w| w.code == "keyphasor_repaired")
        .expect("keyphasor_repaired");
    assert!(
        w.message.contains("3 missed pulse(s) inserted")
            && w.message.contains("2 extra pulse(s) removed"),
        "{}",
        w.message
    );
    assert!(
        !tach
            .warnings
            .iter()
            .any(|w| w.code == "keyphasor_irregular")
    );
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            50.0 * (2.0 * PI * fr * (t - 1e-4) - 60f64.to_radians()).cos()
        })
        .collect();
    let sig = Signal::new("probe", x, fs, EngUnit::parse("um").unwrap()).unwrap();
    let tr = order_track(
        &sig,
        &tach.angle_model().unwrap(),
        &OrderTrackOptions::default(),
    )
    .unwrap();
    assert_eq!(tr.points.len(), truth.len() - 1);
    for p in &tr.points {
        assert!((p.speed_rpm / 1500.0 - 1.0).abs() < 1e-6, "{p:?}");
        assert!((p.vectors[0].amplitude / 50.0 - 1.0).abs() < 1e-4, "{p:?}");
        assert!((p.vectors[0].phase_lag_deg - 60.0).abs() < 0.01, "{p:?}");
        assert!(p.vectors[1].amplitude < 1e-3, "{p:?}");
    }
    let up = Tacho::from_signal(
        &keyphasor(200_000, &marks(200_000)),
        &KeyphasorOptions::default(),
    )
    .unwrap();
    assert!(up.warnings.is_empty(), "{:?}", up.warnings);
    assert_eq!(up.rev_times_s.len(), marks(200_000).len());
}
