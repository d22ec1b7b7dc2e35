//! Charts of forced and static responses: Bode and polar plots of probe readings, orbits,
//! deflected shapes with bending moment, static deflection with shear and moment diagrams,
//! and frequency response functions.
//!
//! Displacements are drawn in µm, forces in N, moments in N·m, speeds in rpm; every axis label
//! names its unit and amplitude convention.

use rotorlab_lateral::analysis::frf::FrfResult;
use rotorlab_lateral::analysis::response::UnbalanceResult;
use rotorlab_lateral::analysis::shape::{DeflectedShape, ShaftForces};
use rotorlab_lateral::analysis::statics::StaticResult;
use rotorlab_lateral::model::RotorModel;
use rotorlab_plot::{
    Annotation, Axis, Chart, Dash, Figure, LegendPosition, Marker, MarkerShape, Series, Style,
    palette,
};

const UM: f64 = 1e6;

/// Bode plot of every probe: amplitude (µm, in the probes' convention) and phase lag (deg)
/// against speed (rpm), peaks marked.
pub fn bode_figure(r: &UnbalanceResult) -> Figure {
    let conv = r
        .probes
        .first()
        .map(|p| p.amplitude_convention.as_str())
        .unwrap_or("pk-pk");
    let mut amp = Chart::new(
        "Amplitude",
        Axis::linear("Rotor speed (rpm)"),
        Axis::linear(format!("Amplitude (µm {conv})")),
    )
    .with_size(900, 380)
    .with_legend(LegendPosition::TopLeft);
    let mut phase = Chart::new(
        "Phase",
        Axis::linear("Rotor speed (rpm)"),
        Axis::linear("Phase lag (deg)").with_range(0.0, 360.0),
    )
    .with_size(900, 300)
    .with_legend(LegendPosition::Hidden);
    for (k, p) in r.probes.iter().enumerate() {
        let c = palette(k);
        let pts: Vec<(f64, f64)> = r
            .speeds_rpm
            .iter()
            .zip(&p.amplitude_m)
            .map(|(s, a)| (*s, a * UM))
            .collect();
        amp = amp.with_series(
            Series::new(pts)
                .named(format!("{} (node {})", p.label, p.node))
                .with_style(Style::line(c)),
        );
        if let Some(pk) = &p.peak {
            amp = amp.with_annotation(
                Annotation::new(
                    pk.speed_rpm,
                    pk.amplitude_m * UM,
                    format!("{:.0}", pk.speed_rpm),
                )
                .with_color(c)
                .with_marker(Marker::new(MarkerShape::Circle)),
            );
        }
        // break the phase line at the 0/360 wrap so it does not draw a vertical stroke
        let mut seg: Vec<(f64, f64)> = Vec::new();
        for (i, (s, l)) in r.speeds_rpm.iter().zip(&p.phase_lag_deg).enumerate() {
            if i > 0 && (l - p.phase_lag_deg[i - 1]).abs() > 180.0 {
                phase = phase
                    .with_series(Series::new(std::mem::take(&mut seg)).with_style(Style::line(c)));
            }
            seg.push((*s, *l));
        }
        phase = phase.with_series(Series::new(seg).with_style(Style::line(c)));
    }
    Figure::new(format!("Unbalance response (Bode): {}", r.model), 1)
        .with_panel(amp)
        .with_panel(phase)
}

/// Polar (Nyquist) plot of every probe: the reading `A·e^{−i·lag}` in µm, so the phase lag grows
/// clockwise from +x; a few speeds labelled in rpm.
pub fn polar_chart(r: &UnbalanceResult) -> Chart {
    let conv = r
        .probes
        .first()
        .map(|p| p.amplitude_convention.as_str())
        .unwrap_or("pk-pk");
    let mut lim: f64 = 0.0;
    let mut chart = Chart::new(
        format!("Unbalance response (polar): {}", r.model),
        Axis::linear(format!("In phase with the reference (µm {conv})")),
        Axis::linear(format!("Quadrature; lag grows clockwise (µm {conv})")),
    )
    .with_size(640, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    for (k, p) in r.probes.iter().enumerate() {
        let c = palette(k);
        let pts: Vec<(f64, f64)> = p
            .amplitude_m
            .iter()
            .zip(&p.phase_lag_deg)
            .map(|(a, l)| {
                let (s, co) = l.to_radians().sin_cos();
                (a * UM * co, -a * UM * s)
            })
            .collect();
        lim = crate::max_abs(lim, &pts);
        // label the first and last speeds and the peak
        let n = pts.len();
        let peak = p
            .amplitude_m
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, _)| i)
            .unwrap_or(0);
        for i in [0, peak, n.saturating_sub(1)] {
            if let Some(&(x, y)) = pts.get(i) {
                chart = chart.with_annotation(
                    Annotation::new(x, y, format!("{:.0}", r.speeds_rpm[i]))
                        .with_color(c)
                        .with_marker(Marker::new(MarkerShape::Circle)),
                );
            }
        }
        chart = chart.with_series(
            Series::new(pts)
                .named(format!("{} (node {})", p.label, p.node))
                .with_style(Style::line(c)),
        );
    }
    crate::centred(chart, lim)
}

/// Orbits of the reported nodes at speed index `k`: `x(t) = Re(X e^{iΩt})`, `y(t)` likewise,
/// in µm (0-pk), with the position at t = 0 (the keyphasor mark) as a dot.
pub fn orbit_chart(r: &UnbalanceResult, k: usize) -> Chart {
    let mut lim: f64 = 0.0;
    let speed = r.speeds_rpm.get(k).copied().unwrap_or(f64::NAN);
    let mut chart = Chart::new(
        format!("Orbits at {speed:.0} rpm: {}", r.model),
        Axis::linear("x (µm, 0-pk)"),
        Axis::linear("y (µm, 0-pk)"),
    )
    .with_size(640, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    for (j, nr) in r.nodes.iter().enumerate().take(8) {
        let (Some(x), Some(y)) = (nr.x.get(k), nr.y.get(k)) else {
            continue;
        };
        let c = palette(j);
        let pts: Vec<(f64, f64)> = (0..=120)
            .map(|i| {
                let t = i as f64 / 120.0 * std::f64::consts::TAU;
                let (s, co) = t.sin_cos();
                ((x[0] * co - x[1] * s) * UM, (y[0] * co - y[1] * s) * UM)
            })
            .collect();
        lim = crate::max_abs(lim, &pts);
        let whirl = nr
            .whirl
            .get(k)
            .copied()
            .flatten()
            .map(|w| w.as_str())
            .unwrap_or("-");
        chart = chart
            .with_series(
                Series::new(pts)
                    .named(format!("node {} ({whirl})", nr.node))
                    .with_style(Style::line(c)),
            )
            .with_series(
                Series::new(vec![(x[0] * UM, y[0] * UM)])
                    .with_style(Style::markers(c, MarkerShape::Circle)),
            );
    }
    crate::centred(chart, lim)
}

fn bearing_marks(model: &RotorModel, mut chart: Chart) -> Chart {
    for b in model.bearings() {
        if let Some(z) = model.nodes_z.get(b.node) {
            chart = chart.with_annotation(
                Annotation::new(*z, 0.0, b.name.clone())
                    .with_color(palette(7))
                    .with_marker(Marker::new(MarkerShape::Triangle)),
            );
        }
    }
    chart
}

fn force_panel(
    title: &str,
    label: &str,
    f: &ShaftForces,
    vals: impl Fn(usize) -> Vec<(String, f64)>,
) -> Chart {
    let mut chart = Chart::new(
        title,
        Axis::linear("Axial position z (m)"),
        Axis::linear(label),
    )
    .with_size(900, 300)
    .with_legend(LegendPosition::Auto);
    let names: Vec<String> = if f.z_m.is_empty() {
        Vec::new()
    } else {
        vals(0).into_iter().map(|(n, _)| n).collect()
    };
    for (j, name) in names.iter().enumerate() {
        let pts: Vec<(f64, f64)> = f
            .z_m
            .iter()
            .enumerate()
            .map(|(i, z)| (*z, vals(i)[j].1))
            .collect();
        chart = chart.with_series(
            Series::new(pts)
                .named(name.clone())
                .with_style(Style::line(palette(j))),
        );
    }
    chart
}

/// Deflected shape at one speed (major-axis envelope ± and the shape at t = 0 in both planes,
/// µm 0-pk) over the bending moment (resultant, N·m 0-pk) and shear force (N 0-pk).
pub fn shape_figure(model: &RotorModel, s: &DeflectedShape) -> Figure {
    let z: Vec<f64> = s.nodes.iter().map(|n| n.z_m).collect();
    let line = |f: &dyn Fn(&rotorlab_lateral::analysis::shape::ShapeNode) -> f64| {
        z.iter()
            .zip(&s.nodes)
            .map(|(z, n)| (*z, f(n) * UM))
            .collect::<Vec<_>>()
    };
    let mut shape = Chart::new(
        "Deflected shape",
        Axis::linear("Axial position z (m)"),
        Axis::linear("Displacement (µm, 0-pk)"),
    )
    .with_size(900, 380)
    .with_legend(LegendPosition::Auto)
    .with_series(
        Series::new(line(&|n| n.major_m))
            .named("orbit major axis (envelope)")
            .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
    )
    .with_series(
        Series::new(line(&|n| -n.major_m))
            .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
    )
    .with_series(
        Series::new(line(&|n| n.x_t0_m))
            .named("x at t = 0")
            .with_style(Style::line(palette(0))),
    )
    .with_series(
        Series::new(line(&|n| n.y_t0_m))
            .named("y at t = 0")
            .with_style(Style::line(palette(1))),
    );
    shape = bearing_marks(model, shape);
    let moment = force_panel(
        "Bending moment",
        "Bending moment (N·m, 0-pk)",
        &s.forces,
        |i| {
            vec![(
                "resultant (ellipse major axis)".into(),
                s.forces.moment_n_m[i],
            )]
        },
    );
    let shear = force_panel("Shear force", "Shear force (N, 0-pk)", &s.forces, |i| {
        vec![("resultant (ellipse major axis)".into(), s.forces.shear_n[i])]
    });
    Figure::new(
        format!(
            "Deflected shape at {:.0} rpm ({:.2} Hz): {}",
            s.speed_rpm, s.frequency_hz, model.name
        ),
        1,
    )
    .with_panel(shape)
    .with_panel(moment)
    .with_panel(shear)
}

/// Static deflection (x and y, µm) with the bearings marked, over the shear force (N) and
/// bending moment (N·m) diagrams in both planes.
pub fn static_figure(model: &RotorModel, r: &StaticResult) -> Figure {
    let mut defl = Chart::new(
        "Static deflection",
        Axis::linear("Axial position z (m)"),
        Axis::linear("Deflection (µm)"),
    )
    .with_size(900, 380)
    .with_legend(LegendPosition::Auto);
    for (j, (name, f)) in [
        (
            "x",
            (|n: &rotorlab_lateral::analysis::statics::StaticNode| n.x_m) as fn(_) -> f64,
        ),
        ("y", |n| n.y_m),
    ]
    .into_iter()
    .enumerate()
    {
        let pts: Vec<(f64, f64)> = r
            .nodes
            .iter()
            .filter_map(|n| n.z_m.map(|z| (z, f(n) * UM)))
            .collect();
        defl = defl.with_series(Series::new(pts).named(name).with_style(
            Style::line(palette(j)).with_marker(Marker {
                shape: MarkerShape::Circle,
                size: 4.0,
                filled: true,
            }),
        ));
    }
    defl = bearing_marks(model, defl);
    let f = &r.forces;
    let shear = force_panel("Shear force", "Shear force (N)", f, |i| {
        vec![
            ("V in x–z".into(), f.shear_x_n[i][0]),
            ("V in y–z".into(), f.shear_y_n[i][0]),
        ]
    });
    let moment = force_panel(
        "Bending moment",
        "Bending moment M = EI w'' (N·m)",
        f,
        |i| {
            vec![
                ("M in x–z".into(), f.moment_x_n_m[i][0]),
                ("M in y–z".into(), f.moment_y_n_m[i][0]),
            ]
        },
    );
    Figure::new(
        format!(
            "Static analysis of {} ({} supports, g = ({:.3}, {:.3}) m/s²)",
            r.model,
            r.supports.as_str(),
            r.gravity_m_s2[0],
            r.gravity_m_s2[1]
        ),
        1,
    )
    .with_panel(defl)
    .with_panel(shear)
    .with_panel(moment)
}

/// Frequency response functions: magnitude (log scale, in the FRF's unit) and phase (deg)
/// against frequency (Hz), one line per output/input pair.
pub fn frf_figure(r: &FrfResult) -> Figure {
    let mut mag = Chart::new(
        format!("{} magnitude", r.kind.as_str()),
        Axis::linear("Frequency (Hz)"),
        Axis::log10(format!(
            "|H| ({})",
            r.pairs.first().map(|p| p.unit.as_str()).unwrap_or("-")
        )),
    )
    .with_size(900, 380)
    .with_legend(LegendPosition::Auto);
    let mut phase = Chart::new(
        "Phase",
        Axis::linear("Frequency (Hz)"),
        Axis::linear("Phase of H (deg)").with_range(-180.0, 180.0),
    )
    .with_size(900, 300)
    .with_legend(LegendPosition::Hidden);
    for (k, p) in r.pairs.iter().enumerate() {
        let c = palette(k);
        let pts: Vec<(f64, f64)> = r
            .frequencies_hz
            .iter()
            .zip(&p.h)
            .filter(|(_, h)| h[0].hypot(h[1]) > 0.0)
            .map(|(f, h)| (*f, h[0].hypot(h[1])))
            .collect();
        mag = mag.with_series(Series::new(pts).named(p.label()).with_style(Style::line(c)));
        let mut seg: Vec<(f64, f64)> = Vec::new();
        let mut last: Option<f64> = None;
        for (f, h) in r.frequencies_hz.iter().zip(&p.h) {
            let a = h[1].atan2(h[0]).to_degrees();
            if last.is_some_and(|l| (a - l).abs() > 180.0) {
                phase = phase
                    .with_series(Series::new(std::mem::take(&mut seg)).with_style(Style::line(c)));
            }
            seg.push((*f, a));
            last = Some(a);
        }
        phase = phase.with_series(Series::new(seg).with_style(Style::line(c)));
    }
    Figure::new(
        match r.speed_rpm {
            Some(s) => format!("{} at {s:.0} rpm: {}", r.kind.as_str(), r.model),
            None => format!("{} (synchronous): {}", r.kind.as_str(), r.model),
        },
        1,
    )
    .with_panel(mag)
    .with_panel(phase)
}
