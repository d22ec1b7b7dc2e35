//! Benchmark of the finite-length journal bearing (issue: bearings, "Performance"): one
//! operating point (equilibrium + 8 coefficients) of a plain bearing, L/D = 0.5, on a 60 × 20
//! grid (60 cells round, 20 along the length = 10 over the half the solver uses), and a
//! 20-speed table on all cores; the other calculators' operating points for scale (a 4-pad
//! tilting-pad bearing on its default grid, the Kanki & Kawakami seal, a ball bearing, a
//! magnetic bearing). Median of repeated runs.
//!
//! Run: `cargo bench -p rotorlab-bearings --bench bearings`.

use rotorlab_bearings::LoadFrame;
use rotorlab_bearings::file::BearingDef;
use rotorlab_bearings::reynolds::{Cavitation, FiniteBearing};
use std::time::{Duration, Instant};

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn main() {
    let b = FiniteBearing {
        radius_m: 0.05,
        length_m: 0.05,
        clearance_m: 7.5e-5,
        viscosity_pa_s: 0.02,
        grooves: vec![],
        n_theta: 60,
        n_z: 10,
        cavitation: Cavitation::Reynolds,
        turbulence: Default::default(),
        lobes: None,
        density_kg_m3: 870.0,
    };
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    let frame = LoadFrame::default();
    let runs: Vec<Duration> = (0..21)
        .map(|_| {
            let t = Instant::now();
            b.operating_point(5000.0, omega, &frame)
                .expect("operating point");
            t.elapsed()
        })
        .collect();
    println!(
        "threads: {}\none operating point, 60 x 20 grid: {:>8.2} ms",
        rayon::current_num_threads(),
        median(runs).as_secs_f64() * 1e3
    );
    let def = BearingDef::Plain {
        name: "bench".into(),
        bearing: b.clone(),
    };
    let speeds: Vec<f64> = (1..=20).map(|i| 300.0 * i as f64 / 20.0 + 50.0).collect();
    let runs: Vec<Duration> = (0..7)
        .map(|_| {
            let t = Instant::now();
            def.operating_points(&speeds, Some(5000.0), &frame)
                .expect("table");
            t.elapsed()
        })
        .collect();
    println!(
        "20-speed table, 60 x 20 grid:      {:>8.2} ms",
        median(runs).as_secs_f64() * 1e3
    );
    // grid convergence of the eccentricity and kxx at one point
    for (nt, nz) in [(30, 5), (60, 10), (120, 20), (240, 40)] {
        let g = FiniteBearing {
            n_theta: nt,
            n_z: nz,
            ..b.clone()
        };
        let t = Instant::now();
        let p = g.operating_point(5000.0, omega, &frame).expect("point");
        println!(
            "grid {nt:>3} x {:>2}: eps {:.6}  kxx {:.6e} N/m  cyy {:.6e} N*s/m  ({:.1} ms)",
            2 * nz,
            p.eccentricity_ratio.unwrap(),
            p.k[0][0],
            p.c[1][1],
            t.elapsed().as_secs_f64() * 1e3
        );
    }
    // the other calculators, from the example definitions
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/bearings/");
    for (file, load, rpm) in [
        ("tilting_pad_4_lbp.toml", Some(5000.0), 3000.0),
        ("seal_kanki_kawakami.toml", None, 2000.0),
        ("labyrinth_ross_rotor_teeth.toml", None, 8000.0),
        ("ball_6205.toml", Some(2000.0), 1800.0),
        ("amb_pid.toml", None, 3000.0),
    ] {
        let def = rotorlab_bearings::file::load(std::path::Path::new(&format!("{dir}{file}")))
            .expect("example definition");
        let w = rpm * std::f64::consts::PI / 30.0;
        let n = if file.starts_with("tilting") { 5 } else { 21 };
        let runs: Vec<Duration> = (0..n)
            .map(|_| {
                let t = Instant::now();
                def.operating_points(&[w], load, &frame).expect("point");
                t.elapsed()
            })
            .collect();
        println!(
            "{file:<28} one point: {:>10.4} ms",
            median(runs).as_secs_f64() * 1e3
        );
    }
}
