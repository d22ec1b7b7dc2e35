//! Polar charts of a balancing job (rotorlab-plot): the construction of each sensor/speed
//! (as-found reading, the readings of the runs, the effect of each trial, the predicted
//! residual) and the corrections with the plane's weight positions.
//!
//! Readings are drawn as complex amplitudes `Re D` (right) and `Im D` (up): with phase lag a
//! reading at φ lies φ degrees clockwise from the positive x axis. Weights are drawn at their
//! angle in the job's convention, counter-clockwise from the reference mark (x axis).

use crate::balance::BalanceResult;
use rotorlab_plot::{
    Annotation, Axis, Chart, Dash, LegendPosition, Marker, MarkerShape, Series, Style, palette,
};

fn xy(conv_lag: bool, a: f64, ang: f64) -> (f64, f64) {
    let t = ang.to_radians();
    if conv_lag {
        (a * t.cos(), -a * t.sin())
    } else {
        (a * t.cos(), a * t.sin())
    }
}

fn square(mut c: Chart, lim: f64) -> Chart {
    let lim = if lim > 0.0 { 1.15 * lim } else { 1.0 };
    c.x = c.x.with_range(-lim, lim);
    c.y = c.y.with_range(-lim, lim);
    c
}

/// The polar construction of row `i` (`r.readings[i]`).
pub fn construction_chart(r: &BalanceResult, i: usize) -> Chart {
    let row = &r.readings[i];
    let lag = matches!(r.conventions.phase, crate::vector::PhaseConvention::Lag);
    let mut c = Chart::new(
        format!(
            "{} at {:.0} rpm: polar construction",
            row.sensor, row.speed_rpm
        ),
        Axis::linear(format!("in phase ({})", row.units)),
        Axis::linear(format!(
            "quadrature ({}); phase {} {}",
            row.units,
            if lag { "lag" } else { "lead" },
            if lag {
                "clockwise"
            } else {
                "counter-clockwise"
            }
        )),
    )
    .with_size(640, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    let mut lim: f64 = 0.0;
    let mut first: Option<(f64, f64)> = None;
    for (k, (name, a, ang)) in row.runs.iter().enumerate() {
        let Some(ang) = ang else { continue };
        let p = xy(lag, *a, *ang);
        lim = lim.max(a.abs());
        let col = palette(k);
        c = c.with_series(
            Series::new(vec![(0.0, 0.0), p])
                .named(format!("{name}: {a:.3}@{ang:.0}"))
                .with_style(Style::line(col).with_marker(Marker::new(MarkerShape::Circle))),
        );
        c = c.with_annotation(Annotation::new(p.0, p.1, name.clone()).with_color(col));
        match first {
            None => first = Some(p),
            Some(o) => {
                // the effect of the trial: from the as-found to this reading
                c = c.with_series(
                    Series::new(vec![o, p]).with_style(Style::line(col).with_dash(Dash::Dashed)),
                );
            }
        }
    }
    if let Some((a, ang)) = row.predicted {
        let p = xy(lag, a, ang);
        lim = lim.max(a);
        c = c.with_series(
            Series::new(vec![(0.0, 0.0), p])
                .named(format!("predicted residual: {a:.3}@{ang:.0}"))
                .with_style(
                    Style::line(palette(7))
                        .with_width(2.5)
                        .with_marker(Marker::new(MarkerShape::Diamond)),
                ),
        );
    }
    square(c, lim)
}

/// The corrections of all planes: each correction vector, its split onto the plane's
/// positions, in the plane's mass units.
pub fn corrections_chart(r: &BalanceResult) -> Chart {
    let mut c = Chart::new(
        format!("Corrections ({})", r.method.as_str()),
        Axis::linear("weight (mass units of each plane)"),
        Axis::linear(format!(
            "weight; angle counter-clockwise = {} rotation",
            match r.conventions.weight_angle {
                crate::vector::AngleDirection::AgainstRotation => "against",
                crate::vector::AngleDirection::WithRotation => "with",
            }
        )),
    )
    .with_size(640, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    let mut lim: f64 = 0.0;
    for (k, w) in r.corrections.iter().enumerate() {
        let col = palette(k);
        let p = xy(false, w.mass, w.angle_deg);
        lim = lim.max(w.mass);
        c = c.with_series(
            Series::new(vec![(0.0, 0.0), p])
                .named(format!(
                    "{}: {:.3} {}@{:.1}",
                    w.plane, w.mass, w.units, w.angle_deg
                ))
                .with_style(
                    Style::line(col)
                        .with_width(2.5)
                        .with_marker(Marker::new(MarkerShape::Circle)),
                ),
        );
        if let Some(parts) = &w.split {
            for q in parts {
                let m = q.installed_mass.unwrap_or(q.mass);
                let p = xy(false, m, q.position_deg);
                lim = lim.max(m);
                c = c.with_series(
                    Series::new(vec![(0.0, 0.0), p])
                        .with_style(Style::line(col).with_dash(Dash::Dashed)),
                );
                c = c.with_annotation(
                    Annotation::new(p.0, p.1, format!("{m:.2} @ {:.0}", q.position_deg))
                        .with_color(col),
                );
            }
        }
    }
    square(c, lim)
}
