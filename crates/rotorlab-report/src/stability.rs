//! Charts of stability analyses: log decrement of every tracked mode against speed, with the
//! instability thresholds marked, and the log decrement against applied cross-coupled
//! stiffness (API 617 Level I sweep) with `Q_A` and `Q_0` marked.

use rotorlab_lateral::analysis::campbell::ThresholdKind;
use rotorlab_lateral::analysis::stability::{CrossCouplingSweep, StabilityResult};
use rotorlab_plot::{
    Annotation, Axis, Chart, Dash, LegendPosition, Marker, MarkerShape, Series, Style, palette,
};

/// Log decrement (–) of each tracked mode against speed (rpm); the zero line dashed; onsets
/// and recoveries of instability marked with their speed.
pub fn log_dec_chart(r: &StabilityResult) -> Chart {
    let smin = r.speeds_rpm.first().copied().unwrap_or(0.0);
    let smax = r.speeds_rpm.last().copied().unwrap_or(1.0);
    let mut chart = Chart::new(
        format!("Stability: log decrement against speed, {}", r.model),
        Axis::linear("Rotor speed (rpm)").with_range(smin, smax.max(smin + 1.0)),
        Axis::linear("Log decrement (-); < 0 is unstable"),
    )
    .with_size(900, 520)
    .with_legend(LegendPosition::OutsideRight)
    .with_series(
        Series::new(vec![(smin, 0.0), (smax, 0.0)])
            .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
    );
    for (k, m) in r.modes.iter().enumerate() {
        let pts: Vec<(f64, f64)> = r
            .speeds_rpm
            .iter()
            .zip(&m.log_dec)
            .filter_map(|(s, d)| d.map(|d| (*s, d)))
            .collect();
        let whirl = m.whirl.map(|w| w.as_str()).unwrap_or("-");
        chart = chart.with_series(
            Series::new(pts)
                .named(format!("mode {} ({whirl})", m.mode))
                .with_style(Style::line(palette(k))),
        );
    }
    for t in &r.thresholds {
        let label = match t.kind {
            ThresholdKind::Onset => format!("onset {:.0} rpm (mode {})", t.speed_rpm, t.mode),
            ThresholdKind::Recovery => format!("stable again {:.0} rpm", t.speed_rpm),
        };
        chart = chart.with_annotation(
            Annotation::new(t.speed_rpm, 0.0, label).with_marker(Marker::new(MarkerShape::Diamond)),
        );
    }
    chart
}

/// Log decrement of the first forward mode against the applied cross-coupled stiffness (N/m),
/// with `Q_A` (the anticipated cross-coupling, if given) and `Q_0` marked.
pub fn q_sweep_chart(s: &CrossCouplingSweep, q_a: Option<f64>, title: &str) -> Chart {
    let qmax = s.q_n_m.last().copied().unwrap_or(1.0).max(1e-9);
    let mut chart = Chart::new(
        title,
        Axis::linear("Applied cross-coupled stiffness Q (N/m)").with_range(0.0, qmax),
        Axis::linear("Log decrement of the first forward mode (-)"),
    )
    .with_size(900, 480)
    .with_legend(LegendPosition::Auto)
    .with_series(
        Series::new(vec![(0.0, 0.0), (qmax, 0.0)])
            .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
    )
    .with_series(
        Series::new(
            s.q_n_m
                .iter()
                .copied()
                .zip(s.log_dec.iter().copied())
                .collect(),
        )
        .named(format!("at {:.0} rpm", s.speed_rpm))
        .with_style(Style::line(palette(0)).with_marker(Marker {
            shape: MarkerShape::Circle,
            size: 4.0,
            filled: true,
        })),
    );
    if let Some(q0) = s.q0_n_m {
        chart = chart.with_annotation(
            Annotation::new(q0, 0.0, format!("Q0 = {q0:.4e} N/m"))
                .with_marker(Marker::new(MarkerShape::Diamond)),
        );
    }
    if let Some(qa) = q_a {
        let d = interp(&s.q_n_m, &s.log_dec, qa);
        chart = chart.with_annotation(
            Annotation::new(qa, d, format!("QA = {qa:.4e} N/m"))
                .with_color(palette(1))
                .with_marker(Marker::new(MarkerShape::Square)),
        );
    }
    chart
}

/// Linear interpolation of `y(x)` (x increasing), clamped at the ends.
fn interp(x: &[f64], y: &[f64], at: f64) -> f64 {
    match x.iter().position(|v| *v >= at) {
        Some(0) => y.first().copied().unwrap_or(f64::NAN),
        Some(i) => {
            let t = (at - x[i - 1]) / (x[i] - x[i - 1]);
            y[i - 1] + t * (y[i] - y[i - 1])
        }
        None => y.last().copied().unwrap_or(f64::NAN),
    }
}
