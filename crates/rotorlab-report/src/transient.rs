//! Charts of lateral transient responses (docs/transient.md): x and y against time, the
//! orbits, and for run-ups and coast-downs the per-revolution 1X amplitude against speed with
//! the steady-state unbalance response overlaid.
//!
//! Displacements in µm (0-pk), time in s, speed in rpm.

use rotorlab_lateral::analysis::transient::{SpeedProfile, TransientResult};
use rotorlab_plot::{Axis, Chart, Dash, Figure, LegendPosition, Series, Style, palette};

const UM: f64 = 1e6;

/// x and y of every output node against time (two panels), µm.
pub fn traces_figure(r: &TransientResult) -> Figure {
    let mut fig = Figure::new(format!("Transient response: {}", r.model), 1);
    for (comp, label) in [(0, "x"), (1, "y")] {
        let mut chart = Chart::new(
            format!("{label} displacement"),
            Axis::linear("Time (s)"),
            Axis::linear(format!("{label} (µm)")),
        )
        .with_size(900, 320)
        .with_legend(LegendPosition::OutsideRight);
        for (k, n) in r.nodes.iter().enumerate().take(8) {
            let v = if comp == 0 { &n.x_m } else { &n.y_m };
            let pts = r.time_s.iter().zip(v).map(|(t, x)| (*t, x * UM)).collect();
            chart = chart.with_series(
                Series::new(pts)
                    .named(format!("node {}", n.node))
                    .with_style(Style::line(palette(k)).with_width(1.0)),
            );
        }
        fig = fig.with_panel(chart);
    }
    fig
}

/// Orbits (y against x) of the output nodes over the whole run, µm, equal axes.
pub fn orbit_chart(r: &TransientResult) -> Chart {
    let mut chart = Chart::new(
        format!("Orbits: {}", r.model),
        Axis::linear("x (µm)"),
        Axis::linear("y (µm)"),
    )
    .with_size(640, 640)
    .with_legend(LegendPosition::OutsideRight);
    let mut lim: f64 = 0.0;
    for (k, n) in r.nodes.iter().enumerate().take(8) {
        let pts: Vec<(f64, f64)> = n
            .x_m
            .iter()
            .zip(&n.y_m)
            .map(|(x, y)| (x * UM, y * UM))
            .collect();
        lim = crate::max_abs(lim, &pts);
        chart = chart.with_series(
            Series::new(pts)
                .named(format!("node {}", n.node))
                .with_style(Style::line(palette(k)).with_width(0.8)),
        );
    }
    crate::centred(chart, lim)
}

/// 1X amplitude per revolution (µm 0-pk, x and y of every output node) against speed (rpm),
/// with the steady-state unbalance response at the same speeds dashed. For a constant speed
/// the horizontal axis is time.
pub fn envelope_chart(r: &TransientResult) -> Chart {
    let ramp = matches!(r.profile, SpeedProfile::Ramp { .. });
    let xlabel = if ramp {
        "Rotor speed (rpm)"
    } else {
        "Time (s)"
    };
    let mut chart = Chart::new(
        format!("1X amplitude per revolution: {}", r.model),
        Axis::linear(xlabel),
        Axis::linear("1X amplitude (µm 0-pk)"),
    )
    .with_size(900, 480)
    .with_legend(LegendPosition::OutsideRight);
    let mut k = 0;
    for n in r.nodes.iter().take(4) {
        let e = &n.envelope;
        let xs = if ramp { &e.speed_rpm } else { &e.time_s };
        for (label, amp, steady) in [
            ("x", &e.x_1x_m, &e.steady_x_m),
            ("y", &e.y_1x_m, &e.steady_y_m),
        ] {
            let c = palette(k);
            k += 1;
            let pts = xs.iter().zip(amp).map(|(s, a)| (*s, a * UM)).collect();
            chart = chart.with_series(
                Series::new(pts)
                    .named(format!("node {} {label} (transient)", n.node))
                    .with_style(Style::line(c)),
            );
            if let Some(st) = steady {
                let pts = xs.iter().zip(st).map(|(s, a)| (*s, a * UM)).collect();
                chart = chart.with_series(
                    Series::new(pts)
                        .named(format!("node {} {label} (steady state)", n.node))
                        .with_style(Style::line(c).with_dash(Dash::Dashed)),
                );
            }
        }
    }
    chart
}
