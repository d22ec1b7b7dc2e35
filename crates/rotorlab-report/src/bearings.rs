//! Charts of bearing calculations: stiffness and damping coefficients against speed.

use rotorlab_bearings::OperatingPoint;
use rotorlab_plot::{
    Annotation, Axis, Chart, Dash, Figure, LegendPosition, Series, Style, palette,
};

/// The eight coefficients against speed (rpm): stiffness (MN/m) over damping (kN·s/m), direct
/// terms solid, cross terms dashed.
pub fn coefficients_figure(name: &str, points: &[OperatingPoint]) -> Figure {
    let names = [(0, 0, "xx"), (0, 1, "xy"), (1, 0, "yx"), (1, 1, "yy")];
    let panel = |title: &str,
                 label: &str,
                 get: &dyn Fn(&OperatingPoint, usize, usize) -> f64,
                 sym: &str| {
        let mut c = Chart::new(title, Axis::linear("Speed (rpm)"), Axis::linear(label))
            .with_size(900, 360)
            .with_legend(LegendPosition::OutsideRight);
        for (k, (i, j, n)) in names.iter().enumerate() {
            let pts: Vec<(f64, f64)> = points
                .iter()
                .map(|p| (p.speed_rpm, get(p, *i, *j)))
                .collect();
            let dash = if i == j { Dash::Solid } else { Dash::Dashed };
            c = c.with_series(
                Series::new(pts)
                    .named(format!("{sym}{n}"))
                    .with_style(Style::line(palette(k)).with_dash(dash)),
            );
        }
        c
    };
    Figure::new(format!("Dynamic coefficients of {name} (rotor frame)"), 1)
        .with_panel(panel(
            "Stiffness",
            "Stiffness (MN/m)",
            &|p, i, j| p.k[i][j] / 1e6,
            "k",
        ))
        .with_panel(panel(
            "Damping",
            "Damping (kN·s/m)",
            &|p, i, j| p.c[i][j] / 1e3,
            "c",
        ))
}

/// The mid-plane film pressure (MPa) against the angle from +x (deg) at one speed, with the
/// load direction marked.
pub fn pressure_chart(name: &str, speed_rpm: f64, load_angle_deg: f64, p: &[(f64, f64)]) -> Chart {
    let pmax = p.iter().fold(0.0f64, |m, v| m.max(v.1)) / 1e6;
    let la = load_angle_deg.rem_euclid(360.0);
    Chart::new(
        format!("Mid-plane film pressure of {name} at {speed_rpm:.0} rpm"),
        Axis::linear("Angle from +x in the direction of rotation (deg)").with_range(0.0, 360.0),
        Axis::linear("Film pressure (MPa)").with_range(0.0, (pmax * 1.1).max(1e-9)),
    )
    .with_size(900, 420)
    .with_legend(LegendPosition::Hidden)
    .with_series(
        Series::new(p.iter().map(|(t, v)| (*t, v / 1e6)).collect())
            .with_style(Style::line(palette(0)).with_width(2.0)),
    )
    .with_series(
        Series::new(vec![(la, 0.0), (la, pmax * 1.05)])
            .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
    )
    .with_annotation(Annotation::new(la, pmax * 1.02, "load direction"))
}
