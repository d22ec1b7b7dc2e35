//! Benchmark of the lateral analyses (issue: foundation, "Performance").
//!
//! Uniform steel shaft (1.5 m, 50 mm) of 100 and 500 elements, two bearings (10 MN/m,
//! 1 kN·s/m) at the ends, three disks at 1/4, 1/2, 3/4 of the length — the rotor ROSS was timed
//! on (testdata/ross/bench_100el.*). Measured: modal analysis at 500 rad/s (lowest 12 modes)
//! and a 200-speed Campbell diagram (12 tracked modes, 0–1000 rad/s, with 1× critical speeds),
//! median of repeated runs; and the agreement of the sparse results with a full dense solve.
//!
//! Run: `cargo bench -p rotorlab-lateral --bench lateral` (add `-- --dense500` to also check the
//! 500-element rotor against a dense solve, which takes about a minute). `-- --only
//! unbalance,frf` runs only the named parts (`modal`, `campbell`, `unbalance`, `frf`, `transient`; the dense
//! check needs `modal` and `campbell`), e.g. under `perf record`.

use rotorlab_lateral::analysis::campbell::{CampbellOptions, campbell};
use rotorlab_lateral::analysis::frf::{Direction, Dof, FrfKind, FrfOptions, Sweep, frf};
use rotorlab_lateral::analysis::modal::{ModalOptions, modal};
use rotorlab_lateral::analysis::response::{
    Probe, Unbalance, UnbalanceOptions, unbalance_response,
};
use rotorlab_lateral::analysis::solve::Method;
use rotorlab_lateral::analysis::transient::{Order, SpeedProfile, TransientOptions, transient};
use rotorlab_lateral::native::parse;
use std::time::{Duration, Instant};

fn model_text(n: usize) -> String {
    let disk = |z: &str| {
        format!(
            "[[disks]]\nz = \"{z}\"\nod = \"0.28 m\"\nbore = \"0.05 m\"\nwidth = \"0.07 m\"\nmaterial = \"steel\"\n"
        )
    };
    format!(
        "name = \"uniform shaft, {n} elements\"\n[[shaft]]\nlength = \"1.5 m\"\nod = \"50 mm\"\nmaterial = \"steel\"\nelements = {n}\n{}{}{}\
         [[bearings]]\nz = \"0 m\"\nk = \"10 MN/m\"\nc = \"1000 N*s/m\"\n[[bearings]]\nz = \"1.5 m\"\nk = \"10 MN/m\"\nc = \"1000 N*s/m\"\n",
        disk("0.375 m"),
        disk("0.75 m"),
        disk("1.125 m")
    )
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn time<T>(reps: usize, mut f: impl FnMut() -> T) -> (Duration, T) {
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let t = Instant::now();
        last = Some(f());
        times.push(t.elapsed());
    }
    (median(times), last.expect("at least one run"))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dense500 = args.iter().any(|a| a == "--dense500");
    let only: Option<Vec<String>> = args
        .iter()
        .position(|a| a == "--only")
        .and_then(|i| args.get(i + 1))
        .map(|l| l.split(',').map(str::to_string).collect());
    let run = |part: &str| only.as_ref().is_none_or(|o| o.iter().any(|p| p == part));
    println!("threads: {}", rayon::current_num_threads());
    let speeds: Vec<f64> = (0..200).map(|i| 1000.0 * i as f64 / 199.0).collect();
    for n in [100usize, 500] {
        let model = parse(&model_text(n), "bench.toml").expect("bench model");
        let opts = ModalOptions {
            n_modes: 12,
            undamped: false,
            ..Default::default()
        };
        let copts = CampbellOptions {
            n_modes: 12,
            orders: vec![1.0],
            ..Default::default()
        };
        let mut modal_and_campbell = None;
        if run("modal") && run("campbell") {
            let (t_modal, r) = time(11, || modal(&model, 500.0, &opts).expect("modal"));
            let (t_camp, c) = time(5, || campbell(&model, &speeds, &copts).expect("campbell"));
            println!(
                "{n:>4} elements ({} DOFs): modal (12 modes) {:>9.2} ms | Campbell 200 speeds {:>8.1} ms | {} critical speeds",
                model.ndof(),
                t_modal.as_secs_f64() * 1e3,
                t_camp.as_secs_f64() * 1e3,
                c.critical_speeds.len()
            );
            modal_and_campbell = Some((r, c));
        } else if run("modal") {
            let (t_modal, _) = time(11, || modal(&model, 500.0, &opts).expect("modal"));
            println!(
                "{n:>4} elements ({} DOFs): modal (12 modes) {:>9.2} ms",
                model.ndof(),
                t_modal.as_secs_f64() * 1e3
            );
        } else if run("campbell") {
            let (t_camp, _) = time(5, || campbell(&model, &speeds, &copts).expect("campbell"));
            println!(
                "{n:>4} elements ({} DOFs): Campbell 200 speeds {:>8.1} ms",
                model.ndof(),
                t_camp.as_secs_f64() * 1e3
            );
        } else {
            println!("{n:>4} elements ({} DOFs):", model.ndof());
        }
        // unbalance response: 4 probes, 1000 speeds
        let nodes = model.n_shaft_nodes();
        let uopts = UnbalanceOptions {
            unbalances: vec![Unbalance {
                node: nodes / 2,
                magnitude: 1e-4,
                angle: 0.0,
            }],
            probes: [0usize, nodes / 4, nodes / 2, nodes - 1]
                .iter()
                .map(|&nd| Probe {
                    label: format!("n{nd}"),
                    node: nd,
                    angle: std::f64::consts::FRAC_PI_4,
                })
                .collect(),
            parallel: true,
            ..Default::default()
        };
        let speeds1000: Vec<f64> = (0..1000).map(|i| 1000.0 * i as f64 / 999.0).collect();
        if run("unbalance") {
            // the response alone (the target), then as the CLI runs it, with the
            // stability check at the sweep speeds (analysis::unstable)
            let bare = UnbalanceOptions {
                skip_stability_check: true,
                ..uopts.clone()
            };
            let (t_unb, _) = time(5, || {
                unbalance_response(&model, &speeds1000, &bare).expect("unbalance")
            });
            println!(
                "      unbalance response, 4 probes, 1000 speeds: {:>8.1} ms",
                t_unb.as_secs_f64() * 1e3
            );
            let (t_chk, _) = time(3, || {
                unbalance_response(&model, &speeds1000, &uopts).expect("unbalance")
            });
            println!(
                "        … with the stability check (unstable_at_speed): {:>8.1} ms",
                t_chk.as_secs_f64() * 1e3
            );
        }
        // FRF: 2 input columns, 4 outputs, 1000 frequencies at 500 rad/s
        let dof = |node, direction| Dof { node, direction };
        let fopts = FrfOptions {
            sweep: Sweep::Fixed { speed_rad_s: 500.0 },
            frequencies: (1..=1000).map(|i| i as f64).collect(),
            inputs: vec![dof(nodes / 2, Direction::X), dof(nodes / 2, Direction::Y)],
            outputs: vec![
                dof(0, Direction::X),
                dof(nodes / 4, Direction::X),
                dof(nodes / 2, Direction::X),
                dof(nodes - 1, Direction::Y),
            ],
            kind: FrfKind::Receptance,
        };
        if run("frf") {
            let (t_frf, _) = time(5, || frf(&model, &fopts).expect("frf"));
            println!(
                "      FRF, 2 inputs x 4 outputs, 1000 frequencies: {:>8.1} ms",
                t_frf.as_secs_f64() * 1e3
            );
        }
        // transient: start-up at 3000 rpm for 1 s (full order, factorised once) and a run-up
        // 0 → 6000 rpm in 2 s (default modal basis, and full order refactorised every step)
        if run("transient") && n == 100 {
            let base = TransientOptions {
                unbalances: uopts.unbalances.clone(),
                nodes: vec![nodes / 2],
                ..Default::default()
            };
            let c = TransientOptions {
                profile: SpeedProfile::Constant { speed: 314.159 },
                duration: 1.0,
                ..base.clone()
            };
            let (t_c, rc) = time(3, || transient(&model, &c).expect("transient"));
            println!(
                "      transient, constant 3000 rpm, 1 s: {:>8.1} ms ({} steps, {:.1} us/step, {} order)",
                t_c.as_secs_f64() * 1e3,
                rc.steps,
                t_c.as_secs_f64() * 1e6 / rc.steps as f64,
                rc.order
            );
            let mut radius = Vec::new();
            for order in [Order::ModalAuto, Order::Full] {
                let ru = TransientOptions {
                    profile: SpeedProfile::Ramp {
                        from: 0.0,
                        to: 628.319,
                    },
                    duration: 2.0,
                    order: Some(order),
                    ..base.clone()
                };
                let (t_r, rr) = time(3, || transient(&model, &ru).expect("transient"));
                println!(
                    "      transient, run-up 0-6000 rpm, 2 s, {order:?}: {:>8.1} ms ({} steps, {:.1} us/step, basis {:?}, truncation {:?})",
                    t_r.as_secs_f64() * 1e3,
                    rr.steps,
                    t_r.as_secs_f64() * 1e6 / rr.steps as f64,
                    rr.basis_vectors,
                    rr.modal_truncation_error
                );
                radius.push(rr.nodes[0].summary.max_radius_m);
            }
            println!(
                "        largest orbit radius at mid-span: modal {:.6e} m, full {:.6e} m (difference {:.2e})",
                radius[0],
                radius[1],
                (radius[0] - radius[1]).abs() / radius[1]
            );
        }
        // agreement with a full dense solve (every root of the 2n-state problem)
        let Some((r, c)) = &modal_and_campbell else {
            continue;
        };
        if n == 100 || dense500 {
            let picks: Vec<usize> = if n == 100 {
                vec![0, 40, 99, 150, 199]
            } else {
                vec![199]
            };
            let mut worst: f64 = 0.0;
            let t = Instant::now();
            for &s in &picks {
                let d = modal(
                    &model,
                    speeds[s],
                    &ModalOptions {
                        n_modes: 40,
                        method: Method::Dense,
                        undamped: false,
                    },
                )
                .expect("dense modal");
                let dense: Vec<f64> = d
                    .modes
                    .iter()
                    .filter(|m| m.category.is_oscillatory())
                    .map(|m| m.damped_frequency_rad_s)
                    .collect();
                for line in &c.modes {
                    let f = line.damped_frequency_rad_s[s];
                    let nearest = dense
                        .iter()
                        .map(|g| (g - f).abs() / f)
                        .fold(f64::INFINITY, f64::min);
                    worst = worst.max(nearest);
                }
            }
            println!(
                "      Campbell vs dense solve at {} speeds: largest relative difference {worst:.2e} (dense check took {:.1} s)",
                picks.len(),
                t.elapsed().as_secs_f64()
            );
            let dm = modal(
                &model,
                500.0,
                &ModalOptions {
                    n_modes: 12,
                    method: Method::Dense,
                    undamped: false,
                },
            )
            .expect("dense");
            let md = r
                .modes
                .iter()
                .zip(&dm.modes)
                .map(|(a, b)| {
                    (a.damped_frequency_rad_s - b.damped_frequency_rad_s).abs()
                        / b.damped_frequency_rad_s
                })
                .fold(0.0, f64::max);
            println!("      modal vs dense solve: largest relative difference {md:.2e}");
        }
    }
}
