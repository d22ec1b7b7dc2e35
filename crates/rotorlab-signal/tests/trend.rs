//! Trending (`rotorlab_signal::trend`) against closed forms: the statistics of a known series,
//! band RMS of known tones, time-domain statistics of a sinusoid and a square wave, a
//! synthetic growing 1X (alarm crossings), a 1X whose phase turns (vector change and
//! acceptance region), warnings, time stamps and manifest errors.

mod common;
use common::*;
use num_complex::Complex64;
use rotorlab_signal::order::KeyphasorOptions;
use rotorlab_signal::trend::{
    self, AlarmLevel, BaselineSpec, Level, Manifest, Measured, QuantityKind, QuantitySpec,
    RecordValues, SpeedSource, days_from_civil, iso_utc, measure, parse_time,
};
use rotorlab_signal::{EngUnit, Signal, SignalError};
use std::f64::consts::PI;
use std::path::Path;

const G: f64 = 9.80665;

fn sig(name: &str, unit: &str, fs: f64, n: usize, f: impl Fn(f64) -> f64) -> Signal {
    let x = (0..n).map(|i| f(i as f64 / fs)).collect();
    Signal::new(name, x, fs, EngUnit::parse(unit).unwrap()).unwrap()
}

fn rec(label: &str, day: f64, values: Vec<Measured>) -> RecordValues {
    RecordValues {
        label: label.into(),
        file: format!("{label}.wav"),
        channel: "x".into(),
        time_s: 1.7e9 + day * 86400.0,
        time_source: "manifest",
        values,
    }
}

fn val(v: f64, units: &str) -> Measured {
    Measured {
        value: v,
        vector: None,
        units: units.into(),
        speed_rpm: None,
        warnings: vec![],
    }
}

fn codes(t: &trend::Trend) -> Vec<&str> {
    t.warnings.iter().map(|w| w.code.as_str()).collect()
}

/// The statistics of a known series: baseline 2.0, 2.2, 1.8, 2.1, 1.9 mm/s has mean 2.0 and
/// sample σ = √(0.1/4) = 0.158113883…; the limit mean + 3σ = 2.474341649…; with k = 2.5 it is
/// 2.395284708…. The readings 2.3, 2.5, 3.0 after it cross the 3σ limit at 2.5 and the fixed
/// 2.8 mm/s alert at 3.0; z-scores (x − 2)/σ. Exact to 1e-12 (plain arithmetic).
#[test]
fn statistical_limits_of_a_known_series() {
    let series = [2.0, 2.2, 1.8, 2.1, 1.9, 2.3, 2.5, 3.0];
    let records: Vec<RecordValues> = series
        .iter()
        .enumerate()
        .map(|(i, v)| rec(&format!("r{i}"), 30.0 * i as f64, vec![val(*v, "mm/s")]))
        .collect();
    let mut q = QuantitySpec::new(QuantityKind::VelocityRms);
    q.alert = Some(Level::parse("alert", "2.8 mm/s").unwrap());
    q.danger = Some(Level::parse("danger", "0.5 in/s").unwrap()); // 12.7 mm/s
    let t = trend::analyse(
        None,
        std::slice::from_ref(&q),
        records.clone(),
        &BaselineSpec::First(5),
        "default",
    )
    .unwrap();
    let qt = &t.quantities[0];
    let sigma = (0.1f64 / 4.0).sqrt();
    assert!((qt.baseline.mean - 2.0).abs() < 1e-12);
    assert!((qt.baseline.std.unwrap() - sigma).abs() < 1e-12);
    assert!((qt.limits.statistical.unwrap() - (2.0 + 3.0 * sigma)).abs() < 1e-12);
    assert!((qt.limits.statistical.unwrap() - 2.474341649025257).abs() < 1e-12);
    assert_eq!(qt.limits.alert, Some(2.8));
    assert!((qt.limits.danger.unwrap() - 12.7).abs() < 1e-12);
    for (p, v) in qt.points.iter().zip(series) {
        assert!((p.z_score.unwrap() - (v - 2.0) / sigma).abs() < 1e-12);
    }
    let alarms: Vec<AlarmLevel> = qt.points.iter().map(|p| p.alarm).collect();
    use AlarmLevel::*;
    assert_eq!(alarms, [Ok, Ok, Ok, Ok, Ok, Ok, Statistical, Alert]);
    let fc: Vec<(&str, usize)> = qt
        .first_crossings
        .iter()
        .map(|c| (c.limit, c.record))
        .collect();
    assert_eq!(fc, [("statistical", 6), ("alert", 7)]);
    assert!((qt.first_crossings[0].days_from_first - 180.0).abs() < 1e-9);
    assert_eq!(t.baseline.records, [0, 1, 2, 3, 4]);
    assert!(t.warnings.is_empty(), "{:?}", t.warnings);
    // k = 2.5, and a named set of baseline records (order of the labels does not matter)
    q.k = 2.5;
    let t = trend::analyse(
        None,
        std::slice::from_ref(&q),
        records,
        &BaselineSpec::Labels(vec!["r2".into(), "r0".into(), "r1".into()]),
        "commissioning",
    )
    .unwrap();
    let qt = &t.quantities[0];
    let s3 = (0.08f64 / 2.0).sqrt(); // 2.0, 2.2, 1.8: σ = 0.2
    assert!((qt.limits.statistical.unwrap() - (2.0 + 2.5 * s3)).abs() < 1e-12);
    assert_eq!(t.baseline.records, [0, 1, 2]);
    assert_eq!(codes(&t), ["few_baseline_records"]);
}

/// Band RMS from the spectrum against the tones' closed forms: an acceleration of 2 g at 50 Hz
/// and 1 g at 400 Hz (in the band 10 Hz .. 1 kHz) and 3 g at 2 kHz (outside) has the velocity
/// RMS √((2g/(2π·50))² + (g/(2π·400))²)/√2 and the acceleration RMS √(2² + 1²)/√2 g; the same
/// signal recorded by a velocity pickup (in/s) gives the same mm/s and the same g by jω.
/// Tolerance 1e-3: the Hann lines of a tone spread over ±2 lines of 1.25 Hz, where 1/f
/// weights differ from the tone's by (Δf/f)² ≈ 6e-4 at 50 Hz.
#[test]
fn band_rms_against_tones() {
    let fs = 10_240.0;
    let n = 40_960;
    let tones = [(50.0, 2.0), (400.0, 1.0), (2000.0, 3.0)];
    let acc = sig("acc", "g", fs, n, |t| {
        tones
            .iter()
            .map(|(f, a)| a * (2.0 * PI * f * t + 0.3 * f).sin())
            .sum::<f64>()
            + 0.7
    });
    let vel_want = ((2.0 * G / (2.0 * PI * 50.0)).powi(2) + (G / (2.0 * PI * 400.0)).powi(2))
        .sqrt()
        / 2f64.sqrt()
        * 1000.0;
    let acc_want = 5f64.sqrt() / 2f64.sqrt();
    let mut v = QuantitySpec::new(QuantityKind::VelocityRms);
    v.band_hz = Some((10.0, 1000.0));
    let mut a = QuantitySpec::new(QuantityKind::AccelerationRms);
    a.band_hz = Some((10.0, 1000.0));
    let mv = measure(&v, &acc, &SpeedSource::None).unwrap();
    assert_eq!(mv.units, "mm/s");
    assert!(
        (mv.value / vel_want - 1.0).abs() < 1e-3,
        "{} {vel_want}",
        mv.value
    );
    let ma = measure(&a, &acc, &SpeedSource::None).unwrap();
    assert_eq!(ma.units, "g");
    assert!((ma.value / acc_want - 1.0).abs() < 1e-3, "{}", ma.value);
    // a velocity pickup in in/s reading the same motion: v = ∫a dt
    let vel = sig("vel", "in/s", fs, n, |t| {
        tones
            .iter()
            .map(|(f, a)| -a * G / (2.0 * PI * f) / 0.0254 * (2.0 * PI * f * t + 0.3 * f).cos())
            .sum()
    });
    let mv2 = measure(&v, &vel, &SpeedSource::None).unwrap();
    assert!((mv2.value / vel_want - 1.0).abs() < 1e-3, "{}", mv2.value);
    let ma2 = measure(&a, &vel, &SpeedSource::None).unwrap();
    assert!((ma2.value / acc_want - 1.0).abs() < 1e-3, "{}", ma2.value);
    // a band between two lines has no level (fuzzing: fs = 1e30 Hz gave 0 mm/s, read as
    // quiet): with 4096-sample frames at 10 240 Hz the lines lie every 2.5 Hz, so 101..102 Hz
    // holds none
    let mut narrow = QuantitySpec::new(QuantityKind::AccelerationRms);
    narrow.band_hz = Some((101.0, 102.0));
    narrow.nfft = Some(4096);
    let e = measure(&narrow, &acc, &SpeedSource::None).unwrap_err();
    assert!(e.to_string().contains("holds no spectral line"), "{e}");
    narrow.band_hz = Some((101.0, 103.0));
    assert!(measure(&narrow, &acc, &SpeedSource::None).is_ok());
    // a sample rate beyond any acquisition system is refused where the signal is made
    let e = Signal::new("x", vec![0.0; 8], 1e30, EngUnit::parse("g").unwrap()).unwrap_err();
    assert!(e.to_string().contains("above 1e9 Hz"), "{e}");
    // a displacement unit for a velocity quantity is refused
    v.unit = Some(EngUnit::parse("um").unwrap());
    let e = measure(&v, &acc, &SpeedSource::None).unwrap_err();
    assert!(e.to_string().contains("not a Velocity unit"), "{e}");
}

/// Time-domain statistics: a sinusoid of amplitude 3 sampled over whole periods with its crest
/// on a sample has peak 3, peak-to-peak 6, crest factor √2 and kurtosis 3/2 (Σcos⁴ = 3N/8
/// exactly for ≥ 5 samples per period: 1e-12); a ±2 square wave has crest factor 1 and
/// kurtosis 1. Band-passed at 500 Hz .. 2 kHz, a 1 kHz tone plus a 20 Hz tone ten times larger keeps
/// the kurtosis of the 1 kHz sinusoid (1.5 within 1 %: the Butterworth 4 band-pass attenuates
/// the 20 Hz tone by about (20/500)^4 = 2.6e-6 in each of its two passes).
#[test]
fn time_domain_statistics_closed_forms() {
    let fs = 8000.0;
    let s = sig("x", "g", fs, 8000, |t| {
        3.0 * (2.0 * PI * 100.0 * t).cos() + 1.0
    });
    let m = |k: QuantityKind, s: &Signal| {
        measure(&QuantitySpec::new(k), s, &SpeedSource::None)
            .unwrap()
            .value
    };
    assert!((m(QuantityKind::Peak, &s) - 3.0).abs() < 1e-12);
    assert!((m(QuantityKind::PeakToPeak, &s) - 6.0).abs() < 1e-12);
    assert!((m(QuantityKind::CrestFactor, &s) - 2f64.sqrt()).abs() < 1e-12);
    assert!((m(QuantityKind::Kurtosis, &s) - 1.5).abs() < 1e-12);
    let sq = Signal::new(
        "sq",
        (0..8000)
            .map(|i| if (i / 80) % 2 == 0 { 2.0 } else { -2.0 })
            .collect(),
        fs,
        EngUnit::parse("g").unwrap(),
    )
    .unwrap();
    assert!((m(QuantityKind::CrestFactor, &sq) - 1.0).abs() < 1e-12);
    assert!((m(QuantityKind::Kurtosis, &sq) - 1.0).abs() < 1e-12);
    // peak in another unit of the same kind
    let mut q = QuantitySpec::new(QuantityKind::Peak);
    q.unit = Some(EngUnit::parse("m/s^2").unwrap());
    let p = measure(&q, &s, &SpeedSource::None).unwrap();
    assert!((p.value - 3.0 * G).abs() < 1e-9);
    assert_eq!(p.units, "m/s^2");
    // band-passed kurtosis
    let two = sig("two", "g", fs, 16000, |t| {
        (2.0 * PI * 1000.0 * t).sin() + 10.0 * (2.0 * PI * 20.0 * t).sin()
    });
    let mut k = QuantitySpec::new(QuantityKind::Kurtosis);
    assert!(measure(&k, &two, &SpeedSource::None).unwrap().value < 1.6);
    k.band_hz = Some((500.0, 2000.0));
    let kv = measure(&k, &two, &SpeedSource::None).unwrap().value;
    assert!((kv / 1.5 - 1.0).abs() < 0.01, "{kv}");
    // a constant channel has no crest factor
    let c = sig("c", "g", fs, 100, |_| 1.0);
    let e = measure(
        &QuantitySpec::new(QuantityKind::CrestFactor),
        &c,
        &SpeedSource::None,
    )
    .unwrap_err();
    assert!(e.to_string().contains("constant"), "{e}");
}

const FS: f64 = 4096.0;

/// A keyphasor for constant speed: marks at t_k = (k − θ0/2π)/f, 5 V pulses with linear edges
/// centred on each mark.
fn keyphasor(n: usize, f: f64, theta0: f64) -> Signal {
    let rise = 2.0 / FS;
    let mut v = vec![0.0; n];
    let t_end = n as f64 / FS;
    let k0 = (theta0 / (2.0 * PI)).ceil() as i64;
    for k in k0.. {
        let tk = (k as f64 - theta0 / (2.0 * PI)) / f;
        if tk > t_end {
            break;
        }
        for (i, x) in v.iter_mut().enumerate() {
            let t = i as f64 / FS;
            if t > tk - rise && t < tk + 0.004 {
                *x = 5.0 * ((t - tk) / rise + 0.5).clamp(0.0, 1.0);
            }
        }
    }
    Signal::new("kp", v, FS, EngUnit::parse("V").unwrap()).unwrap()
}

/// A proximity-probe record at `rpm`: 1X of `a1` µm 0-pk at lag `lag1` and a 2X of 1 µm at
/// 30°, starting at shaft angle θ0.
fn probe_record(rpm: f64, a1: f64, lag1: f64, theta0: f64) -> (Signal, Signal) {
    let f = rpm / 60.0;
    let n = 2 * FS as usize;
    let x = sig("probe", "um", FS, n, |t| {
        let th = 2.0 * PI * f * t + theta0;
        a1 * (th - lag1.to_radians()).cos() + (2.0 * th - 30f64.to_radians()).cos()
    });
    (x, keyphasor(n, f, theta0))
}

fn nx(order: f64) -> QuantitySpec {
    let mut q = QuantitySpec::new(QuantityKind::Nx);
    q.order = order;
    q.name = format!("{order}X");
    q
}

fn measure_all(qs: &[QuantitySpec], amps: &[f64], lags: &[f64], rpm: &[f64]) -> Vec<RecordValues> {
    amps.iter()
        .zip(lags)
        .zip(rpm)
        .enumerate()
        .map(|(i, ((a, l), r))| {
            let (x, kp) = probe_record(*r, *a, *l, 0.7 * i as f64);
            let sp = SpeedSource::Keyphasor(&kp, KeyphasorOptions::default());
            let values = qs.iter().map(|q| measure(q, &x, &sp).unwrap()).collect();
            rec(&format!("r{i:02}"), 7.0 * i as f64, values)
        })
        .collect()
}

/// A synthetic growing 1X: 10 µm 0-pk at 45° lag with baseline scatter (1, 1.02, 0.98, 1.01,
/// 0.99), then × 1.15 per record. Order tracking recovers each amplitude within 1e-6 and lag
/// within 1e-4° (noise-free, exact whole revolutions, 136 samples per 1X cycle); the limits follow from the formula:
/// mean + 3σ of the five amplitudes, vector σ_v = σ (collinear vectors), and the first records
/// above the 3σ limit and the fixed 15 µm alert are found in closed form. The same records in
/// velocity (differentiation by jω at 1X): 10 µm at 30 Hz is 2π·30·10e-3 = 1.885 mm/s, the lag
/// 90° less.
#[test]
fn growing_1x_crosses_its_limits() {
    let scatter = [1.0, 1.02, 0.98, 1.01, 0.99];
    let amps: Vec<f64> = (0..12)
        .map(|i| {
            if i < 5 {
                10.0 * scatter[i]
            } else {
                10.0 * 1.15f64.powi(i as i32 - 4)
            }
        })
        .collect();
    let lags = vec![45.0; 12];
    let rpm = vec![1800.0; 12];
    let mut q1 = nx(1.0);
    q1.alert = Some(Level::parse("alert", "15 um").unwrap());
    q1.vector_alert = Some(Level::parse("vector_alert", "4 um").unwrap());
    let mut qv = nx(1.0);
    qv.name = "1X velocity".into();
    qv.unit = Some(EngUnit::parse("mm/s").unwrap());
    let qs = [q1, qv, nx(2.0)];
    let recs = measure_all(&qs, &amps, &lags, &rpm);
    for (r, a) in recs.iter().zip(&amps) {
        let m = &r.values[0];
        assert!((m.value / a - 1.0).abs() < 1e-6, "{} {a}", m.value);
        let lag = (-m.vector.unwrap().arg()).to_degrees().rem_euclid(360.0);
        assert!((lag - 45.0).abs() < 1e-4, "{lag}");
        assert!((m.speed_rpm.unwrap() - 1800.0).abs() < 1e-6);
        let v = &r.values[1];
        let want = 2.0 * PI * 30.0 * a * 1e-3;
        assert!((v.value / want - 1.0).abs() < 1e-6, "{} {want}", v.value);
        let vlag = (-v.vector.unwrap().arg()).to_degrees().rem_euclid(360.0);
        assert!((vlag - (45.0 - 90.0 + 360.0)).abs() < 1e-4, "{vlag}");
        // 2X at 60 Hz has 68 samples per cycle: the 4-point cubic resampling of order
        // tracking loses about 1e-6 there ((ωΔt)^4 / 1000)
        assert!(
            (r.values[2].value - 1.0).abs() < 1e-5,
            "{}",
            r.values[2].value
        );
    }
    let t = trend::analyse(None, &qs, recs, &BaselineSpec::First(5), "default").unwrap();
    let b: Vec<f64> = amps[..5].to_vec();
    let mean = b.iter().sum::<f64>() / 5.0;
    let sd = (b.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 4.0).sqrt();
    let q = &t.quantities[0];
    assert_eq!(q.phase_referenced, Some(true));
    assert!((q.baseline.mean - mean).abs() < 1e-5);
    assert!((q.baseline.std.unwrap() / sd - 1.0).abs() < 1e-4);
    assert!((q.limits.statistical.unwrap() - (mean + 3.0 * sd)).abs() < 1e-5);
    assert!((q.limits.vector_statistical.unwrap() / (3.0 * sd) - 1.0).abs() < 1e-4);
    assert!((q.baseline.mean_vector_phase_lag_deg.unwrap() - 45.0).abs() < 1e-4);
    let first = |lim: f64| (5..12).find(|&i| amps[i] > lim).unwrap();
    let want_stat = first(mean + 3.0 * sd);
    let want_alert = (5..12).find(|&i| amps[i] >= 15.0).unwrap();
    let want_vec_alert = (5..12).find(|&i| amps[i] - mean >= 4.0).unwrap();
    let fc = |name: &str| {
        q.first_crossings
            .iter()
            .find(|c| c.limit == name)
            .map(|c| c.record)
    };
    assert_eq!(fc("statistical"), Some(want_stat));
    assert_eq!(fc("alert"), Some(want_alert));
    assert_eq!(fc("vector_alert"), Some(want_vec_alert));
    assert_eq!((want_stat, want_alert, want_vec_alert), (5, 7, 7));
    for p in &q.points[5..] {
        let want = amps[p.record] - mean;
        assert!((p.vector_change.unwrap() - want).abs() < 1e-5);
    }
    // velocity quantity: same crossings (the same vectors times jω)
    let qvt = &t.quantities[1];
    assert_eq!(qvt.units, "mm/s");
    assert_eq!(
        qvt.first_crossings
            .iter()
            .find(|c| c.limit == "statistical")
            .map(|c| c.record),
        Some(want_stat)
    );
    // the constant 2X stays inside its limits
    assert!(
        t.quantities[2]
            .points
            .iter()
            .all(|p| p.value < 1.0 + 1e-5 && p.value > 1.0 - 1e-5)
    );
}

/// A 1X whose amplitude stays 10 µm but whose phase lag turns 8° per record after a baseline
/// at 45° ± 1°: the amplitude never leaves its statistical band, but the vector change
/// |X − X̄| = 2A sin(Δφ/2) does (closed form, 1e-4 relative), and so does the phase sector of
/// the acceptance region φ̄ ± 3σ_φ (σ_φ of −1, 0, 1, 0.5, −0.5° about their mean, in closed
/// form).
#[test]
fn turning_phase_leaves_the_acceptance_region() {
    let da = [1.0, 1.01, 0.99, 1.005, 0.995];
    let dp = [-1.0, 0.0, 1.0, 0.5, -0.5];
    let amps: Vec<f64> = (0..9)
        .map(|i| if i < 5 { 10.0 * da[i] } else { 10.0 })
        .collect();
    let lags: Vec<f64> = (0..9)
        .map(|i| {
            if i < 5 {
                45.0 + dp[i]
            } else {
                45.0 + 8.0 * (i as f64 - 4.0)
            }
        })
        .collect();
    let q = nx(1.0);
    let recs = measure_all(std::slice::from_ref(&q), &amps, &lags, &[1800.0; 9]);
    let t = trend::analyse(None, &[q], recs, &BaselineSpec::First(5), "default").unwrap();
    let qt = &t.quantities[0];
    let acc = qt.limits.acceptance.unwrap();
    let sphi = (dp.iter().map(|d| d * d).sum::<f64>() / 4.0).sqrt();
    assert!((acc.phase_lag_center_deg - 45.0).abs() < 1e-3);
    assert!((acc.phase_lag_half_width_deg - 3.0 * sphi).abs() < 1e-3);
    let xbar: Complex64 = (0..5)
        .map(|i| Complex64::from_polar(amps[i], -lags[i].to_radians()))
        .sum::<Complex64>()
        / 5.0;
    for p in &qt.points[5..] {
        assert!(!p.exceeded.contains(&"statistical"), "{p:?}");
        let x = Complex64::from_polar(10.0, -lags[p.record].to_radians());
        let want = (x - xbar).norm();
        assert!((p.vector_change.unwrap() / want - 1.0).abs() < 1e-4);
        // ≈ 2A sin(Δφ/2) from a mean near 10 µm at 45°
        let dphi = (lags[p.record] - 45.0).to_radians();
        assert!((want - 20.0 * (dphi / 2.0).sin()).abs() < 0.05);
        assert!(p.exceeded.contains(&"vector_statistical"));
        assert!(p.exceeded.contains(&"outside_acceptance"));
        assert_eq!(p.alarm, AlarmLevel::Statistical);
    }
    assert!(qt.points[..5].iter().all(|p| p.alarm == AlarmLevel::Ok));
}

/// Without a keyphasor, an nX quantity with a given speed reads the amplitude from a flat-top
/// spectrum (within 0.1 %: the largest line within ±3 lines, flat-top scalloping < 0.06 %),
/// with no phase; the trend says so (`nx_no_phase`).
#[test]
fn nx_amplitude_without_keyphasor() {
    let (x, _) = probe_record(1790.0, 12.0, 80.0, 0.3);
    let q = nx(1.0);
    let m = measure(&q, &x, &SpeedSource::Speed(1790.0)).unwrap();
    assert!(m.vector.is_none());
    assert!((m.value / 12.0 - 1.0).abs() < 1e-3, "{}", m.value);
    let m2 = measure(&nx(2.0), &x, &SpeedSource::Speed(1790.0)).unwrap();
    assert!((m2.value - 1.0).abs() < 1e-3, "{}", m2.value);
    let recs: Vec<RecordValues> = (0..3)
        .map(|i| rec(&format!("r{i}"), i as f64, vec![m.clone()]))
        .collect();
    let t = trend::analyse(
        None,
        std::slice::from_ref(&q),
        recs,
        &BaselineSpec::First(2),
        "d",
    )
    .unwrap();
    assert!(codes(&t).contains(&"nx_no_phase"));
    assert_eq!(t.quantities[0].phase_referenced, Some(false));
    assert!(t.quantities[0].limits.acceptance.is_none());
    let e = measure(&q, &x, &SpeedSource::None).unwrap_err();
    assert!(e.to_string().contains("speed reference"), "{e}");
}

/// Warnings: a one-record baseline has no σ (no statistical limit, `baseline_too_small`); a
/// three-record one is flagged `few_baseline_records`; a baseline value far from the others
/// (modified z-score > 3.5) is a `baseline_outlier`; equal times are `duplicate_time`; a record
/// at another speed is `speed_differs_from_baseline`; every record in the baseline is
/// `no_records_after_baseline`.
#[test]
fn warnings_of_a_doubtful_baseline() {
    let q = QuantitySpec::new(QuantityKind::VelocityRms);
    let series = |v: &[f64]| -> Vec<RecordValues> {
        v.iter()
            .enumerate()
            .map(|(i, x)| rec(&format!("r{i}"), i as f64, vec![val(*x, "mm/s")]))
            .collect()
    };
    let qs = std::slice::from_ref(&q);
    let t = trend::analyse(None, qs, series(&[1.0, 2.0]), &BaselineSpec::First(1), "d").unwrap();
    assert!(t.quantities[0].limits.statistical.is_none());
    assert!(t.quantities[0].baseline.std.is_none());
    assert!(codes(&t).contains(&"baseline_too_small"));
    let t = trend::analyse(
        None,
        qs,
        series(&[1.0, 1.1, 0.9, 2.0]),
        &BaselineSpec::First(3),
        "d",
    )
    .unwrap();
    assert_eq!(codes(&t), ["few_baseline_records"]);
    assert!(t.warnings[0].message.contains("50 %"));
    let t = trend::analyse(
        None,
        qs,
        series(&[1.0, 1.01, 0.99, 1.02, 0.98, 1.5, 1.0]),
        &BaselineSpec::First(6),
        "d",
    )
    .unwrap();
    assert_eq!(codes(&t), ["baseline_outlier"]);
    assert!(
        t.warnings[0].message.contains("'r5'"),
        "{}",
        t.warnings[0].message
    );
    let mut r = series(&[1.0, 1.01, 0.99]);
    r[2].time_s = r[1].time_s;
    let t = trend::analyse(None, qs, r, &BaselineSpec::First(3), "d").unwrap();
    assert!(codes(&t).contains(&"duplicate_time"));
    assert!(codes(&t).contains(&"no_records_after_baseline"));
    // speeds
    let q1 = nx(1.0);
    let recs = measure_all(
        std::slice::from_ref(&q1),
        &[10.0, 10.1, 9.9, 10.0],
        &[45.0; 4],
        &[1800.0, 1801.0, 1799.0, 1500.0],
    );
    let t = trend::analyse(None, &[q1], recs, &BaselineSpec::First(3), "d").unwrap();
    let w: Vec<&str> = codes(&t);
    assert!(w.contains(&"speed_differs_from_baseline"), "{w:?}");
    assert!(t.warnings.iter().any(|w| w.message.contains("'r03'")));
    // errors
    let e = trend::analyse(None, qs, series(&[1.0]), &BaselineSpec::First(0), "d").unwrap_err();
    assert!(e.to_string().contains("0 records"), "{e}");
    let e = trend::analyse(
        None,
        qs,
        series(&[1.0]),
        &BaselineSpec::Labels(vec!["nope".into()]),
        "d",
    )
    .unwrap_err();
    assert!(e.to_string().contains("no record labelled 'nope'"), "{e}");
    let e = trend::analyse(None, qs, vec![], &BaselineSpec::First(1), "d").unwrap_err();
    assert!(e.to_string().contains("no records"), "{e}");
}

/// Time stamps: 2024-03-01T00:00:00Z is 1709251200 s after the epoch (19783 days), an offset
/// of +01:00 is an hour earlier in UTC, a bare date is midnight UTC, and the ISO text reads
/// back; 2000-03-01 is day 11017 (the leap day of 2000 included).
#[test]
fn time_stamps() {
    assert_eq!(days_from_civil(1970, 1, 1), 0);
    assert_eq!(days_from_civil(2000, 3, 1), 11017);
    assert_eq!(days_from_civil(2024, 3, 1), 19783);
    assert_eq!(
        parse_time("t", "2024-03-01T00:00:00Z").unwrap(),
        1709251200.0
    );
    assert_eq!(
        parse_time("t", "2024-03-01T08:00:00+01:00").unwrap(),
        1709251200.0 + 7.0 * 3600.0
    );
    assert_eq!(parse_time("t", "2024-03-01").unwrap(), 1709251200.0);
    assert_eq!(iso_utc(1709251200.0 + 7.0 * 3600.0), "2024-03-01T07:00:00Z");
    assert_eq!(iso_utc(951782400.0), "2000-02-29T00:00:00Z");
    let e = parse_time("records[0].time", "yesterday").unwrap_err();
    assert!(e.to_string().contains("records[0].time"), "{e}");
    let e = parse_time("t", "08:00:00").unwrap_err();
    assert!(e.to_string().contains("no date"), "{e}");
}

fn write_csv(path: &Path, fs: f64, header: &str, x: &[f64]) {
    use std::fmt::Write as _;
    let mut s = format!("time (s),{header}\n");
    for (i, v) in x.iter().enumerate() {
        writeln!(s, "{:.9},{v}", i as f64 / fs).unwrap();
    }
    std::fs::write(path, s).unwrap();
}

/// A manifest read from disk: CSV records in V calibrated with the manifest's sensitivity
/// (100 mV/g), times from the manifest and, for one record, from the file's modification time
/// (set to 1.7e9 s); velocity RMS of a 1 g, 80 Hz tone = g/(2π·80)/√2 = 13.79 mm/s within
/// 1e-3. Manifest errors name the field.
#[test]
fn manifest_from_disk() {
    let d = scratch("trend-manifest");
    let fs = 5120.0;
    for (i, a) in [1.0, 1.0, 2.0].iter().enumerate() {
        let x: Vec<f64> = (0..10240)
            .map(|k| 0.1 * a * (2.0 * PI * 80.0 * k as f64 / fs).sin())
            .collect();
        write_csv(&d.join(format!("m{i}.csv")), fs, "acc (V)", &x);
    }
    let f = std::fs::File::options()
        .write(true)
        .open(d.join("m2.csv"))
        .unwrap();
    f.set_modified(std::time::UNIX_EPOCH + std::time::Duration::from_secs(1_700_000_000))
        .unwrap();
    drop(f);
    let text = r#"
title = "test"
[defaults]
sensitivity = "100mV/g"
sensor = "accelerometer"
[baseline]
first = 2
[baselines.one]
records = ["m0"]
[[quantities]]
kind = "velocity_rms"
alert = 20.0
[[records]]
file = "m0.csv"
label = "m0"
time = 2023-01-01T00:00:00Z
[[records]]
file = "m1.csv"
label = "m1"
time = "2023-02-01T00:00:00Z"
[[records]]
file = "m2.csv"
label = "m2"
"#;
    let m = Manifest::parse(&d.join("t.toml"), text).unwrap();
    let t = trend::run_manifest(&m, &d, None).unwrap();
    let want = G / (2.0 * PI * 80.0) / 2f64.sqrt() * 1000.0;
    let q = &t.quantities[0];
    assert_eq!(q.units, "mm/s");
    assert_eq!(q.band_hz, Some([10.0, 1000.0]));
    assert!(
        (q.points[0].value / want - 1.0).abs() < 1e-3,
        "{}",
        q.points[0].value
    );
    assert!((q.points[2].value / (2.0 * want) - 1.0).abs() < 1e-3);
    assert_eq!(t.records[2].time_unix_s, 1.7e9);
    assert_eq!(t.records[2].time_source, "file_modified");
    assert!(codes(&t).contains(&"time_from_file"));
    assert_eq!(q.first_crossings[0].limit, "statistical");
    assert_eq!(q.first_crossings[1].limit, "alert");
    let t = trend::run_manifest(&m, &d, Some("one")).unwrap();
    assert!(codes(&t).contains(&"baseline_too_small"));
    let e = trend::run_manifest(&m, &d, Some("two")).unwrap_err();
    assert!(e.to_string().contains("no baseline named 'two'"), "{e}");

    let bad = |text: &str, want: &str| {
        let e: SignalError = match Manifest::parse(&d.join("t.toml"), text) {
            Err(e) => e,
            Ok(m) => trend::run_manifest(&m, &d, None).unwrap_err(),
        };
        assert!(e.to_string().contains(want), "'{want}' not in: {e}");
    };
    let q = "[[quantities]]\nkind = \"velocity_rms\"\n";
    bad(
        &format!("{q}[[records]]\nfile = \"m0.csv\"\nsensitivity = \"100mV/g\"\ntiem = 1\n"),
        "unknown field `tiem`",
    );
    bad(
        "[[quantities]]\nkind = \"velocity\"\n[[records]]\nfile = \"m0.csv\"\n",
        "quantities[0].kind",
    );
    bad(
        &format!("{q}[baseline]\nfirst = 2\nrecords = [\"a\"]\n[[records]]\nfile = \"m0.csv\"\n"),
        "exactly one of",
    );
    bad(
        &format!("{q}[[records]]\nfile = \"m0.csv\"\nsensitivity = \"100mV/g\"\ntime = 5\n"),
        "records[0].time",
    );
    bad(
        &format!(
            "{q}[[records]]\nfile = \"m0.csv\"\nsensitivity = \"100mV/um\"\nsensor = \"accelerometer\"\ntime = 2023-01-01\n"
        ),
        "records[0].sensitivity",
    );
    bad(
        &format!("{q}[[records]]\nfile = \"nothere.csv\"\ntime = 2023-01-01\n"),
        "nothere.csv",
    );
    bad(
        "[[quantities]]\nkind = \"velocity_rms\"\nalert = \"3 g\"\n[[records]]\nfile = \"m0.csv\"\nsensitivity = \"100mV/g\"\ntime = 2023-01-01\n",
        "cannot be compared",
    );
    bad(
        "[[quantities]]\nkind = \"crest_factor\"\nunit = \"g\"\n[[records]]\nfile = \"m0.csv\"\n",
        "dimensionless",
    );
    bad("[[records]]\nfile = \"m0.csv\"\n", "no [[quantities]]");
    bad(
        "[[quantities]]\nkind = \"nx\"\nband = \"10Hz..20Hz\"\n[[records]]\nfile = \"m0.csv\"\n",
        "quantities[0].band",
    );
    bad(
        &format!("{q}[[records]]\nfile = \"m0.csv\"\ntime = 2023-01-01\n"),
        "cannot give velocity RMS",
    );
}
