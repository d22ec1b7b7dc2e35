//! Chaos diagnostics against published invariants (logistic map, Hénon map, Lorenz flow), a pure
//! sine, numpy's histogram mutual information, and Poincaré sections of synthetic synchronous,
//! subharmonic and quasi-periodic motion.

mod common;
mod systems;
use common::*;
use systems::*;

use rotorlab_signal::Signal;
use rotorlab_signal::nonlinear::*;
use rotorlab_signal::order::AngleModel;
use rotorlab_signal::units::EngUnit;
use serde_json::Value;
use std::f64::consts::{LN_2, PI};

/// Largest Lyapunov exponent of the logistic map at r = 4: ln 2 = 0.6931 per iteration
/// (exact: the map is conjugate to the tent map). The issue asks for 5 %; Rosenstein's method
/// with m = 1 or 2 and 5000 points gives 0.691 (0.3 %), tested to 2 %.
#[test]
fn logistic_map_lyapunov_is_ln2() {
    let x = logistic(4.0, 0.1, 100, 5000);
    for m in [1, 2] {
        let o = LyapunovOptions {
            theiler: Some(1),
            ..LyapunovOptions::new(
                Embedding {
                    dimension: m,
                    delay: 1,
                },
                1.0,
            )
        };
        let l = largest_lyapunov(&x, &o).unwrap();
        assert!(
            (l.exponent.unwrap() / LN_2 - 1.0).abs() < 0.02,
            "m = {m}: {:?}",
            l.exponent
        );
        assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    }
}

/// The Hénon map (a = 1.4, b = 0.3), x series embedded with m = 2, τ = 1: correlation dimension
/// 1.21 ± 0.01 (Grassberger & Procaccia 1983) — the issue asks for 0.1, 6000 points give 1.198;
/// largest Lyapunov exponent 0.419 per iteration (0.418 in Rosenstein et al. 1993, Table I) — 5 %,
/// measured 0.408 (the neighbours of a 6000-point series start at ~1e-3 of the attractor, leaving
/// ~7 iterations of linear growth); false nearest neighbours vanish at m = 2 (Kennel et al. 1992).
#[test]
fn henon_correlation_dimension_lyapunov_and_fnn() {
    let x = henon(6000, 1000);
    let e = Embedding {
        dimension: 2,
        delay: 1,
    };
    let c = correlation_dimension(&x, &CorrelationOptions::new(e)).unwrap();
    assert!(
        (c.dimension - 1.21).abs() < 0.1,
        "D2 = {} over {:?}",
        c.dimension,
        c.fit_range
    );
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let l = largest_lyapunov(
        &x,
        &LyapunovOptions {
            theiler: Some(1),
            ..LyapunovOptions::new(e, 1.0)
        },
    )
    .unwrap();
    assert!(
        (l.exponent.unwrap() / 0.419 - 1.0).abs() < 0.05,
        "{:?}",
        l.exponent
    );
    let f = false_nearest_neighbours(&x, 1, &FnnOptions::default()).unwrap();
    assert_eq!(f.dimension, Some(2), "{:?}", f.false_fraction);
    assert!(f.false_fraction[0] > 0.5);
}

/// The Lorenz flow (σ = 10, ρ = 28, β = 8/3; RK4 at h = 1 ms, sampled every 10 ms, 10 000
/// samples), x series: delay from the first minimum of the mutual information (16 bins), 0.16 s;
/// false nearest neighbours vanish at m = 3 (Kennel et al. 1992); λ₁ = 0.906 /s (Sprott 2003;
/// Wolf et al. 1985: 0.90) — 10 %, measured 0.89 with m = 3 (Rosenstein's method on 10 000
/// samples); D2 = 2.05 ± 0.01 (Grassberger & Procaccia 1983) — 0.15, measured 1.96–2.01 for
/// m = 3–5: 4000 points resolve the scaling region over one decade only, and the finite size
/// biases D2 low.
#[test]
fn lorenz_delay_dimension_lyapunov_and_correlation_dimension() {
    let (x, _, _) = lorenz(0.01, 10, 10_000, 50.0);
    let mi = mutual_information(&x, 60, 16);
    let tau = first_minimum(&mi).unwrap();
    // the smoothed minimum of a smooth curve is the same within a lag
    assert!(first_minimum_smoothed(&mi, 2).unwrap().abs_diff(tau) <= 1);
    assert!(
        (14..=19).contains(&tau),
        "first minimum of the mutual information at {tau}"
    );
    let f = false_nearest_neighbours(
        &x,
        tau,
        &FnnOptions {
            theiler: 10,
            ..FnnOptions::default()
        },
    )
    .unwrap();
    assert_eq!(f.dimension, Some(3), "{:?}", f.false_fraction);
    let e = Embedding {
        dimension: 3,
        delay: tau,
    };
    let l = largest_lyapunov(&x, &LyapunovOptions::new(e, 0.01)).unwrap();
    assert!(
        (l.exponent.unwrap() / 0.906 - 1.0).abs() < 0.10,
        "λ = {:?} over {:?}",
        l.exponent,
        l.fit_steps
    );
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    for m in [3, 5] {
        let c = correlation_dimension(
            &x,
            &CorrelationOptions {
                theiler: 50,
                ..CorrelationOptions::new(Embedding {
                    dimension: m,
                    delay: tau,
                })
            },
        )
        .unwrap();
        assert!(
            (c.dimension - 2.05).abs() < 0.15,
            "m = {m}: D2 = {}",
            c.dimension
        );
    }
}

/// A pure sine (1 Hz at 37.3179 samples per cycle, so no state repeats exactly): the
/// autocorrelation's first zero is at a quarter period (closed form ρ(k) = cos(2πk/T) for a long
/// record: 9.33 → 9 samples), the mutual information's first minimum near it (±1 sample with 16
/// bins; with 32 bins the jagged estimate needs the smoothed minimum), D2 = 1 (a closed curve) within 0.05 and
/// λ₁ = 0 within 0.01 /s, with the warning that there is no divergence.
#[test]
fn pure_sine_is_one_dimensional_and_not_chaotic() {
    let fs = 37.3179;
    let x = sine(1.0, fs, 5000);
    let tau = delay_from_autocorrelation(&x, 50, 0.0).unwrap();
    assert_eq!(tau, 9);
    let r = autocorrelation(&x, 20);
    for (k, v) in r.iter().enumerate() {
        assert!(
            (v - (2.0 * PI * k as f64 / fs).cos()).abs() < 5e-3,
            "ρ({k}) = {v}"
        );
    }
    let mi = mutual_information(&x, 30, 16);
    let m0 = first_minimum(&mi).unwrap();
    assert!((8..=10).contains(&m0), "{m0}");
    // with 32 bins the raw estimate has a spurious minimum at 4 lags; the 5-lag average finds
    // the quarter period (9.33 samples) within 1.5 lags
    let mi32 = mutual_information(&x, 30, 32);
    assert_eq!(first_minimum(&mi32), Some(4));
    let ms = first_minimum_smoothed(&mi32, 2).unwrap();
    assert!((8..=11).contains(&ms), "{ms}");
    let e = Embedding {
        dimension: 2,
        delay: tau,
    };
    let c = correlation_dimension(
        &x,
        &CorrelationOptions {
            theiler: 40,
            ..CorrelationOptions::new(e)
        },
    )
    .unwrap();
    assert!((c.dimension - 1.0).abs() < 0.05, "D2 = {}", c.dimension);
    let l = largest_lyapunov(&x, &LyapunovOptions::new(e, 1.0 / fs)).unwrap();
    assert_eq!(l.exponent, None, "slope {}", l.fit_slope);
    assert!(l.fit_slope.abs() < 0.01, "λ = {}", l.fit_slope);
    assert!(l.warnings.iter().any(|w| w.code == "no_divergence"));
    // a sine with a whole number of samples per period repeats its states exactly: said so
    let x = sine(1.0, 40.0, 4000);
    let c = correlation_dimension(
        &x,
        &CorrelationOptions {
            theiler: 40,
            ..CorrelationOptions::new(Embedding {
                dimension: 2,
                delay: 10,
            })
        },
    );
    match c {
        Ok(c) => assert!(c.warnings.iter().any(|w| w.code == "repeated_states")),
        Err(e) => assert!(e.to_string().contains("repeat exactly"), "{e}"),
    }
}

/// Mutual information and autocorrelation against numpy (testdata/signal2/mi.json: a Lorenz x
/// series from the script's own RK4, `numpy.histogram2d` with 16 equal-width bins over the range,
/// natural logarithm): 1e-12 (the same counts; the last bin is closed in both).
#[test]
fn mutual_information_matches_numpy() {
    let p = repo("testdata/signal2/mi.json");
    let f: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    let x = vecf(&f["x"]);
    let bins = f["bins"].as_u64().unwrap() as usize;
    let want = vecf(&f["mutual_information"]);
    let got = mutual_information(&x, want.len() - 1, bins);
    for (k, (a, b)) in got.iter().zip(&want).enumerate() {
        assert!((a - b).abs() < 1e-12, "lag {k}: {a} vs {b}");
    }
    let want = vecf(&f["autocorrelation"]);
    for (k, (a, b)) in autocorrelation(&x, want.len() - 1)
        .iter()
        .zip(&want)
        .enumerate()
    {
        assert!((a - b).abs() < 1e-12, "lag {k}: {a} vs {b}");
    }
}

fn steady(rpm: f64, secs: f64) -> AngleModel {
    let p = 60.0 / rpm;
    let t: Vec<f64> = (0..)
        .map(|k| k as f64 * p)
        .take_while(|t| *t < secs)
        .collect();
    AngleModel::from_revolutions(&t).unwrap()
}

fn sig(name: &str, f: impl Fn(f64) -> f64, fs: f64, secs: f64) -> Signal {
    let n = (fs * secs) as usize;
    Signal::new(
        name,
        (0..n).map(|i| f(i as f64 / fs)).collect(),
        fs,
        EngUnit::parse("um").unwrap(),
    )
    .unwrap()
}

/// Once-per-revolution sections (3000 rpm, keyphasor at θ = 0): synchronous motion collapses to
/// one point, the value of the motion at the section phase (closed form, 1e-6 of the amplitude:
/// cubic interpolation at 20 samples per cycle); a ½X subharmonic alternates between two points
/// (period 2); an incommensurate 0.37X component spreads the points (no period up to 8). Without
/// a second probe the second coordinate is dx/dt (central differences: (ωΔt)²/6 = 1.6 % at 20
/// samples per cycle, tested to 2 %).
#[test]
fn poincare_sections_period_detection() {
    let (rpm, fs, secs) = (3000.0, 1000.0, 4.0);
    let w = 2.0 * PI * rpm / 60.0;
    let model = steady(rpm, secs);
    let x = sig("x", |t| 10.0 * (w * t - 0.5).cos(), fs, secs);
    let y = sig("y", |t| 10.0 * (w * t - 0.5).sin(), fs, secs);
    let p = poincare(&x, Some(&y), &model, 90.0, 8).unwrap();
    assert_eq!(p.period, Some(1));
    assert!(p.points.len() >= 190);
    let (ex, ey) = (10.0 * (PI / 2.0 - 0.5).cos(), 10.0 * (PI / 2.0 - 0.5).sin());
    for q in &p.points {
        assert!((q.x - ex).abs() < 1e-5 && (q.y - ey).abs() < 1e-5, "{q:?}");
    }
    // dx/dt as the second coordinate
    let p = poincare(&x, None, &model, 0.0, 8).unwrap();
    let v = -10.0 * w * (-0.5f64).sin();
    for q in &p.points[1..p.points.len() - 1] {
        assert!((q.y - v).abs() < 0.02 * 10.0 * w, "{q:?} vs {v}");
    }
    assert!(p.y_label.contains("/s"));
    // ½X subharmonic
    let x2 = sig(
        "x",
        |t| 10.0 * (w * t).cos() + 4.0 * (0.5 * w * t + 0.3).cos(),
        fs,
        secs,
    );
    let p = poincare(&x2, None, &model, 0.0, 8).unwrap();
    assert_eq!(p.period, Some(2), "{:?}", p.return_distance);
    // quasi-periodic
    let x3 = sig(
        "x",
        |t| 10.0 * (w * t).cos() + 4.0 * (0.37 * w * t).cos(),
        fs,
        secs,
    );
    let p = poincare(&x3, None, &model, 0.0, 8).unwrap();
    assert_eq!(p.period, None, "{:?}", p.return_distance);
    // a keyphasor outside the record
    let late = AngleModel::from_revolutions(&[100.0, 100.02, 100.04]).unwrap();
    assert!(poincare(&x, None, &late, 0.0, 8).is_err());
}

/// Phase-plane velocity of a sine against the closed form Aω cos (central differences, relative
/// error (ωΔt)²/6 = 6.6e-4 at 50 samples per cycle; the ends are one-sided, second order).
#[test]
fn phase_plane_velocity() {
    let s = sig("x", |t| 3.0 * (2.0 * PI * 20.0 * t).sin(), 1000.0, 1.0);
    let pp = phase_plane(&s, 1).unwrap();
    let aw = 3.0 * 2.0 * PI * 20.0;
    let eps = (2.0 * PI * 20.0 / 1000.0f64).powi(2) / 6.0;
    for (i, v) in pp.velocity.iter().enumerate().skip(1).take(998) {
        let want = aw * (2.0 * PI * 20.0 * i as f64 / 1000.0).cos();
        assert!((v - want).abs() < 1.05 * eps * aw, "{i}: {v} vs {want}");
    }
    assert!((pp.velocity[0] - aw).abs() < 0.01 * aw);
    assert_eq!(pp.velocity_units, "um/s");
    assert_eq!(phase_plane(&s, 10).unwrap().x.len(), 100);
}

/// Bad input: zero delay or dimension, a series too short for the embedding, a constant series.
#[test]
fn nonlinear_bad_input() {
    let x = henon(100, 10);
    let e = Embedding {
        dimension: 0,
        delay: 1,
    };
    assert!(e.points(&x).is_err());
    let e = Embedding {
        dimension: 10,
        delay: 12,
    };
    let err = e.points(&x).unwrap_err();
    assert!(err.to_string().contains("too few"), "{err}");
    let c = correlation_dimension(
        &[1.0; 200],
        &CorrelationOptions::new(Embedding {
            dimension: 2,
            delay: 1,
        }),
    )
    .unwrap_err();
    assert!(c.to_string().contains("coincide"), "{c}");
    assert!(false_nearest_neighbours(&x, 0, &FnnOptions::default()).is_err());
    let l = LyapunovOptions::new(
        Embedding {
            dimension: 2,
            delay: 1,
        },
        0.0,
    );
    assert!(largest_lyapunov(&x, &l).is_err());
}
