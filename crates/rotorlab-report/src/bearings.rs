//! Charts of bearing calculations: stiffness and damping coefficients against speed.

use rotorlab_bearings::OperatingPoint;
use rotorlab_plot::{Axis, Chart, Dash, Figure, LegendPosition, Series, Style, palette};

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
