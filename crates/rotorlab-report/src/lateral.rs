//! Charts of lateral analyses.

use rotorlab_lateral::analysis::campbell::CampbellResult;
use rotorlab_lateral::analysis::modal::{ModalResult, Mode};
use rotorlab_lateral::analysis::ucs::UcsResult;
use rotorlab_lateral::analysis::whirl::Whirl;
use rotorlab_lateral::model::{ConnectionKind, RotorModel};
use rotorlab_plot::{
    Annotation, Axis, Chart, Color, ColorBar, Colormap, Dash, Figure, LegendPosition, Marker,
    MarkerShape, Series, Style, palette,
};

const GREY: Color = Color {
    r: 120,
    g: 120,
    b: 120,
};
const FORWARD: Color = Color {
    r: 31,
    g: 119,
    b: 180,
};
const BACKWARD: Color = Color {
    r: 214,
    g: 39,
    b: 40,
};
/// Campbell excitation lines n×Ω: thin and black, so that they differ from the thick grey
/// whirl-style legend entries (and from the viridis / palette mode lines) in colour and width,
/// not only in dash.
const EXCITATION: Color = Color { r: 0, g: 0, b: 0 };
const EXCITATION_WIDTH: f64 = 1.0;

fn dash_of(w: Option<Whirl>) -> Dash {
    match w {
        Some(Whirl::Forward) => Dash::Solid,
        Some(Whirl::Backward) => Dash::Dashed,
        _ => Dash::Dotted,
    }
}

/// Campbell diagram: damped natural frequency (Hz) of each tracked line against speed (rpm),
/// each line coloured by its log decrement (colour bar) and drawn solid for forward, dashed for
/// backward and dotted for mixed/undefined whirl (legend entries thick grey); excitation lines
/// n×Ω thin black (1X solid, 2X dashed, further orders dotted); critical speeds
/// marked and labelled in rpm.
pub fn campbell_chart(r: &CampbellResult) -> Chart {
    let logs: Vec<f64> = r
        .modes
        .iter()
        .flat_map(|l| l.log_dec.iter().flatten().copied())
        .filter(|v| v.is_finite())
        .collect();
    let (mut lo, mut hi) = logs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    if !lo.is_finite() || !hi.is_finite() {
        lo = 0.0;
        hi = 1.0;
    }
    // heavily damped (support) modes would squeeze the scale: cap it at the 90th percentile
    // (at least 1); larger values take the top colour
    let mut sorted = logs.clone();
    sorted.sort_by(|a, b| a.total_cmp(b));
    if let Some(p90) = sorted.get((sorted.len() as f64 * 0.9) as usize).copied() {
        hi = hi.min(p90.max(1.0)).max(lo + 1e-9);
    }
    // an undamped model (all |δ| at rounding level) has nothing to colour: one colour per line
    let undamped = lo.abs().max(hi.abs()) < 1e-6;
    if hi - lo < 1e-9 {
        hi = lo + 1e-3;
    }
    let label = if lo < 0.0 {
        "log decrement (< 0: unstable)"
    } else {
        "log decrement"
    };
    let bar = ColorBar::new(label, lo, hi, Colormap::Viridis);
    let fmax = r
        .modes
        .iter()
        .flat_map(|l| l.damped_frequency_hz.iter().copied())
        .fold(0.0, f64::max)
        * 1.08;
    let smax = r.speeds_rpm.last().copied().unwrap_or(1.0);
    let smin = r.speeds_rpm.first().copied().unwrap_or(0.0);
    let mut chart = Chart::new(
        format!("Campbell diagram: {}", r.model),
        Axis::linear("Rotor speed (rpm)").with_range(smin, smax.max(smin + 1.0)),
        Axis::linear("Damped natural frequency (Hz)").with_range(0.0, fmax.max(1.0)),
    )
    .with_size(900, 560)
    .with_legend(LegendPosition::TopLeft);
    if !undamped {
        chart = chart.with_colorbar(bar.clone());
    }
    for (k, order) in r.orders.iter().enumerate() {
        // frequency (Hz) = order × speed (rpm) / 60
        let pts = vec![(smin, order * smin / 60.0), (smax, order * smax / 60.0)];
        chart = chart.with_series(
            Series::new(pts).named(format!("{order}X")).with_style(
                Style::line(EXCITATION)
                    .with_width(EXCITATION_WIDTH)
                    .with_dash(match k {
                        0 => Dash::Solid,
                        1 => Dash::Dashed,
                        _ => Dash::Dotted,
                    }),
            ),
        );
    }
    for (li, line) in r.modes.iter().enumerate() {
        let pts: Vec<(f64, f64)> = r
            .speeds_rpm
            .iter()
            .zip(&line.damped_frequency_hz)
            .map(|(s, f)| (*s, *f))
            .collect();
        let vals: Vec<f64> = line.log_dec.iter().map(|v| v.unwrap_or(f64::NAN)).collect();
        let vals: Vec<f64> = vals
            .iter()
            .map(|v| {
                if v.is_finite() {
                    v.clamp(bar.min, bar.max)
                } else {
                    bar.min
                }
            })
            .collect();
        let series = Series::new(pts).with_style(
            Style::line(if undamped {
                palette(li + usize::from(li >= 7))
            } else {
                FORWARD
            })
            .with_width(2.2)
            .with_dash(dash_of(line.whirl)),
        );
        chart = chart.with_series(if undamped {
            series
        } else {
            series.colored_by(&vals, &bar)
        });
    }
    // legend entries for the line styles
    chart = chart
        .with_series(
            Series::new(vec![])
                .named("forward whirl")
                .with_style(Style::line(GREY).with_width(2.2)),
        )
        .with_series(
            Series::new(vec![])
                .named("backward whirl")
                .with_style(Style::line(GREY).with_width(2.2).with_dash(Dash::Dashed)),
        )
        .with_series(
            Series::new(vec![])
                .named("mixed whirl")
                .with_style(Style::line(GREY).with_width(2.2).with_dash(Dash::Dotted)),
        );
    for c in &r.critical_speeds {
        let color = match c.whirl {
            Some(Whirl::Backward) => BACKWARD,
            _ => FORWARD,
        };
        chart = chart.with_annotation(
            Annotation::new(c.speed_rpm, c.frequency_hz, format!("{:.0}", c.speed_rpm))
                .with_marker(Marker::new(MarkerShape::Circle))
                .with_color(color),
        );
    }
    chart
}

/// Markers of bearings (triangles) and disks (squares) on the rotor axis of a mode-shape panel.
fn component_series(model: &RotorModel) -> Vec<Series> {
    let brg: Vec<(f64, f64)> = model
        .bearings()
        .filter(|c| c.kind == ConnectionKind::Bearing)
        .map(|c| (model.nodes_z[c.node], 0.0))
        .collect();
    let seals: Vec<(f64, f64)> = model
        .bearings()
        .filter(|c| c.kind == ConnectionKind::Seal)
        .map(|c| (model.nodes_z[c.node], 0.0))
        .collect();
    let disks: Vec<(f64, f64)> = model
        .disks
        .iter()
        .map(|d| (model.nodes_z[d.node], 0.0))
        .collect();
    let mut out = vec![];
    if !brg.is_empty() {
        out.push(
            Series::new(brg)
                .named("bearing")
                .with_style(Style::markers(GREY, MarkerShape::Triangle)),
        );
    }
    if !seals.is_empty() {
        out.push(
            Series::new(seals)
                .named("seal")
                .with_style(Style::markers(GREY, MarkerShape::Diamond)),
        );
    }
    if !disks.is_empty() {
        out.push(Series::new(disks).named("disk").with_style(Style::markers(
            Color {
                r: 90,
                g: 90,
                b: 90,
            },
            MarkerShape::Square,
        )));
    }
    out
}

/// One mode-shape panel: the x and y translations (real part, after normalisation) and the
/// orbit semi-major axis envelope along the shaft; node markers coloured by the node's whirl.
pub fn mode_shape_chart(model: &RotorModel, mode: &Mode) -> Chart {
    let whirl = mode.whirl.map(|w| w.as_str()).unwrap_or("whirl undefined");
    let ld = mode
        .log_dec
        .map(|v| format!("δ = {v:.3}"))
        .unwrap_or_else(|| mode.category.as_str().replace('_', " "));
    let title = format!(
        "Mode {}: {:.2} Hz ({:.0} cpm), {ld}, {whirl}",
        mode.mode, mode.damped_frequency_hz, mode.damped_frequency_cpm
    );
    shape_chart(model, title, &mode.shape)
}

/// The mode shape at an instability threshold (onset or recovery), titled with its mode,
/// speed, frequency and whirl.
pub fn threshold_shape_chart(
    model: &RotorModel,
    t: &rotorlab_lateral::analysis::campbell::Threshold,
) -> Chart {
    let kind = match t.kind {
        rotorlab_lateral::analysis::campbell::ThresholdKind::Onset => "Onset of instability",
        rotorlab_lateral::analysis::campbell::ThresholdKind::Recovery => "Stable again",
    };
    let title = format!(
        "{kind}: mode {} at {:.0} rpm, {:.2} Hz, {}",
        t.mode,
        t.speed_rpm,
        t.frequency_hz,
        t.whirl.map(|w| w.as_str()).unwrap_or("whirl undefined")
    );
    shape_chart(model, title, &t.shape)
}

/// A shape along the rotor: x and y (real parts), the orbit envelope, node whirl markers and
/// the components.
fn shape_chart(
    model: &RotorModel,
    title: String,
    shape: &[rotorlab_lateral::analysis::modal::NodeShape],
) -> Chart {
    let shaft: Vec<_> = shape.iter().filter(|n| n.z_m.is_some()).collect();
    let z = |n: &&rotorlab_lateral::analysis::modal::NodeShape| n.z_m.unwrap_or(0.0);
    let x: Vec<(f64, f64)> = shaft.iter().map(|n| (z(n), n.x[0])).collect();
    let y: Vec<(f64, f64)> = shaft.iter().map(|n| (z(n), n.y[0])).collect();
    let env: Vec<(f64, f64)> = shaft.iter().map(|n| (z(n), n.orbit.major)).collect();
    let envn: Vec<(f64, f64)> = shaft.iter().map(|n| (z(n), -n.orbit.major)).collect();
    let zmax = model.nodes_z.last().copied().unwrap_or(1.0);
    let zmin = model.nodes_z.first().copied().unwrap_or(0.0);
    let mut chart = Chart::new(
        title,
        Axis::linear("Axial position z (m)").with_range(zmin, zmax.max(zmin + 1e-6)),
        Axis::linear("Normalised displacement (-)").with_range(-1.15, 1.15),
    )
    .with_size(620, 380)
    .with_legend(LegendPosition::Auto)
    .with_series(
        Series::new(env)
            .named("orbit semi-major axis")
            .with_style(Style::line(GREY).with_width(1.0)),
    )
    .with_series(Series::new(envn).with_style(Style::line(GREY).with_width(1.0)))
    .with_series(
        Series::new(x)
            .named("x (horizontal)")
            .with_style(Style::line(palette(0)).with_width(2.2)),
    )
    .with_series(
        Series::new(y).named("y (vertical)").with_style(
            Style::line(palette(1))
                .with_width(2.2)
                .with_dash(Dash::Dashed),
        ),
    );
    let fwd: Vec<(f64, f64)> = shaft
        .iter()
        .filter(|n| n.whirl == Some(Whirl::Forward))
        .map(|n| (z(n), n.orbit.major))
        .collect();
    let bwd: Vec<(f64, f64)> = shaft
        .iter()
        .filter(|n| n.whirl == Some(Whirl::Backward))
        .map(|n| (z(n), n.orbit.major))
        .collect();
    if !fwd.is_empty() {
        chart = chart.with_series(
            Series::new(fwd)
                .named("node whirl forward")
                .with_style(Style::markers(FORWARD, MarkerShape::Circle)),
        );
    }
    if !bwd.is_empty() {
        chart = chart.with_series(
            Series::new(bwd)
                .named("node whirl backward")
                .with_style(Style::markers(BACKWARD, MarkerShape::Cross)),
        );
    }
    for s in component_series(model) {
        chart = chart.with_series(s);
    }
    chart
}

/// Mode shapes of a modal result (the first `max_modes` oscillatory modes) as a grid figure.
pub fn mode_shapes_figure(model: &RotorModel, r: &ModalResult, max_modes: usize) -> Figure {
    let mut fig = Figure::new(
        format!("Mode shapes of {} at {:.0} rpm", r.model, r.speed_rpm),
        2,
    );
    for (i, m) in r
        .modes
        .iter()
        .filter(|m| m.category.is_oscillatory())
        .take(max_modes)
        .enumerate()
    {
        // one legend for the figure, on the first panel
        let mut c = mode_shape_chart(model, m);
        if i > 0 {
            c = c.with_legend(LegendPosition::Hidden);
        }
        fig = fig.with_panel(c);
    }
    if fig.panels.is_empty() {
        fig = fig.with_panel(Chart::new(
            "no oscillating modes",
            Axis::linear("Axial position z (m)"),
            Axis::linear("Normalised displacement (-)"),
        ));
    }
    fig
}

/// Undamped critical speed map: critical speed (rpm) against support stiffness (N/m), log–log,
/// with each bearing's kxx/kyy curve against speed and the intersections marked.
pub fn ucs_chart(r: &UcsResult) -> Chart {
    let title = format!(
        "Undamped critical speed map: {} ({} synchronous whirl)",
        r.model,
        match r.whirl {
            rotorlab_lateral::analysis::ucs::UcsWhirl::Forward => "forward",
            rotorlab_lateral::analysis::ucs::UcsWhirl::Backward => "backward",
            rotorlab_lateral::analysis::ucs::UcsWhirl::None => "no gyroscopic,",
        }
    );
    let mut chart = Chart::new(
        title,
        Axis::log10("Support stiffness (N/m)"),
        Axis::log10("Critical speed (rpm)"),
    )
    .with_size(860, 560)
    .with_legend(LegendPosition::TopLeft);
    for (j, m) in r.modes.iter().enumerate() {
        let pts: Vec<(f64, f64)> = r
            .support_stiffness_n_m
            .iter()
            .zip(&m.critical_speeds_rpm)
            .map(|(k, w)| (*k, w.unwrap_or(f64::NAN)))
            .collect();
        chart = chart.with_series(
            Series::new(pts)
                .named(format!("mode {}", m.mode))
                .with_style(Style::line(palette(j)).with_width(2.2)),
        );
    }
    let (kmin, kmax) = (
        r.support_stiffness_n_m.first().copied().unwrap_or(1.0),
        r.support_stiffness_n_m.last().copied().unwrap_or(10.0),
    );
    let wmax = r
        .modes
        .iter()
        .flat_map(|m| m.critical_speeds_rpm.iter().flatten().copied())
        .fold(0.0, f64::max);
    let wmin = r
        .modes
        .iter()
        .flat_map(|m| m.critical_speeds_rpm.iter().flatten().copied())
        .fold(f64::INFINITY, f64::min);
    for (b, curve) in r.bearings.iter().enumerate() {
        let mk = |k: &Vec<f64>| -> Vec<(f64, f64)> {
            if curve.speeds_rpm.len() <= 1 {
                // constant bearing: a vertical line at its stiffness
                vec![(k[0], wmin * 0.5), (k[0], wmax * 2.0)]
            } else {
                k.iter()
                    .zip(&curve.speeds_rpm)
                    .map(|(k, s)| (*k, *s))
                    .collect()
            }
        };
        let color = palette(6 + b);
        chart = chart.with_series(
            Series::new(mk(&curve.kxx_n_m))
                .named(format!("{} kxx", curve.name))
                .with_style(Style::line(color).with_dash(Dash::Dashed)),
        );
        if curve.kyy_n_m != curve.kxx_n_m {
            chart = chart.with_series(
                Series::new(mk(&curve.kyy_n_m))
                    .named(format!("{} kyy", curve.name))
                    .with_style(Style::line(color).with_dash(Dash::Dotted)),
            );
        }
    }
    for x in &r.intersections {
        if x.stiffness_n_m >= kmin && x.stiffness_n_m <= kmax {
            chart = chart.with_annotation(
                Annotation::new(
                    x.stiffness_n_m,
                    x.speed_rpm,
                    format!("{:.0} rpm", x.speed_rpm),
                )
                .with_marker(Marker::new(MarkerShape::Circle)),
            );
        }
    }
    chart
}
