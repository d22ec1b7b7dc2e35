//! Charts of the API 617 lateral analysis: the response of each unbalance case with the
//! operating range, the separation margins and the vibration limit; the Level I cross-coupling
//! sweep; and the critical speed ratio chart with the region A/B boundary.

use rotorlab_lateral::analysis::api617::{Api617Result, ApiCase, LevelOne};
use rotorlab_plot::{
    Annotation, Axis, Chart, Dash, LegendPosition, Marker, MarkerShape, Series, Style, palette,
};
use rotorlab_standards::api617::csr_boundary;

fn vline(x: f64, y0: f64, y1: f64) -> Vec<(f64, f64)> {
    vec![(x, y0), (x, y1)]
}

/// Orbit major axis (µm pk-pk) at every bearing probe against speed for one case, with the
/// operating range, trip speed, A_vl, the response peak and its required margin band.
pub fn case_chart(r: &Api617Result, c: &ApiCase) -> Chart {
    let ymax = c
        .probe_major_um
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .fold(r.avl_um, f64::max)
        * 1.1;
    let smax = c.speeds_rpm.last().copied().unwrap_or(1.0);
    let unb: Vec<String> = c
        .unbalances
        .iter()
        .map(|u| {
            format!(
                "{:.0} g·mm @ {:.0}° at node {}",
                u.magnitude_g_mm, u.angle_deg, u.node
            )
        })
        .collect();
    let mut chart = Chart::new(
        format!(
            "API 617 case {}: {} mode near {:.0} rpm ({})",
            c.case,
            c.shape,
            c.critical_speed_rpm,
            unb.join(", ")
        ),
        Axis::linear("Rotor speed (rpm)").with_range(0.0, smax),
        Axis::linear("Orbit major axis at the bearings (µm pk-pk)").with_range(0.0, ymax),
    )
    .with_size(960, 520)
    .with_legend(LegendPosition::TopLeft);
    let grey = palette(7);
    for (x, name) in [
        (r.min_speed_rpm, "min speed"),
        (r.mcs_rpm, "MCS"),
        (r.trip_rpm, "trip"),
    ] {
        chart = chart
            .with_series(
                Series::new(vline(x, 0.0, ymax))
                    .with_style(Style::line(grey).with_dash(Dash::Dotted)),
            )
            .with_annotation(Annotation::new(x, ymax * 0.97, name).with_color(grey));
    }
    chart = chart.with_series(
        Series::new(vec![(r.min_speed_rpm, r.avl_um), (r.mcs_rpm, r.avl_um)])
            .named(format!("A_vl = {:.2} µm", r.avl_um))
            .with_style(
                Style::line(palette(3))
                    .with_dash(Dash::Dashed)
                    .with_width(2.5),
            ),
    );
    for (k, (node, v)) in c.probe_major_um.iter().enumerate() {
        chart = chart.with_series(
            Series::new(
                c.speeds_rpm
                    .iter()
                    .copied()
                    .zip(v.iter().copied())
                    .collect(),
            )
            .named(format!("bearing node {node}"))
            .with_style(Style::line(palette(k))),
        );
    }
    if let (Some(nc), Some(pk)) = (c.peak_speed_rpm, c.peak_um) {
        let af = c
            .amplification_factor
            .map(|a| format!("AF {a:.2}"))
            .unwrap_or_else(|| "critically damped".into());
        chart = chart.with_annotation(
            Annotation::new(nc, pk, format!("{nc:.0} rpm, {af}"))
                .with_marker(Marker::new(MarkerShape::Diamond)),
        );
        if let Some(req) = c.required_margin_pct {
            // the speed the margin requires the peak to stay clear of
            let edge = match c.side {
                Some(rotorlab_standards::api617::Side::Below) => {
                    r.min_speed_rpm * (1.0 - req / 100.0)
                }
                _ => r.mcs_rpm * (1.0 + req / 100.0),
            };
            chart = chart.with_series(
                Series::new(vline(edge, 0.0, ymax))
                    .named(format!("required margin {req:.1} %"))
                    .with_style(Style::line(palette(1)).with_dash(Dash::Dashed)),
            );
        }
    }
    chart
}

/// The Level I sweep: log decrement of the first forward mode against applied Q.
pub fn level1_chart(r: &Api617Result, l: &LevelOne) -> Chart {
    crate::stability::q_sweep_chart(
        &l.sweep,
        Some(l.qa_n_m),
        &format!(
            "API 617 Level I: {} at {:.0} rpm, Q at {}",
            r.model, r.mcs_rpm, l.placement_rule
        ),
    )
}

/// Critical speed ratio against average gas density: the A/B boundary and the rotor's point.
pub fn csr_chart(r: &Api617Result, l: &LevelOne) -> Chart {
    let rho_max = l.gas_density_kg_m3.unwrap_or(0.0).max(60.0) * 1.2;
    let pts: Vec<(f64, f64)> = (0..=120)
        .map(|i| i as f64 * 0.5)
        .filter_map(|rho| csr_boundary(rho).ok().flatten().map(|b| (rho, b)))
        .collect();
    let csr = l.csr.unwrap_or(f64::NAN);
    let ymax = csr.max(3.5) * 1.15;
    let mut chart = Chart::new(
        format!("API 617 Level I: critical speed ratio, {}", r.model),
        Axis::linear("Average gas density (kg/m³)").with_range(0.0, rho_max),
        Axis::linear("CSR = MCS / first critical on rigid supports (-)").with_range(1.0, ymax),
    )
    .with_size(800, 520)
    .with_legend(LegendPosition::TopRight)
    .with_series(
        Series::new(pts)
            .named("region A / region B boundary")
            .with_style(Style::line(palette(3)).with_width(2.5)),
    )
    .with_series(
        Series::new(vline(60.0, 2.0, ymax)).with_style(Style::line(palette(3)).with_width(2.5)),
    )
    .with_annotation(Annotation::new(5.0, 1.4, "region A"))
    .with_annotation(Annotation::new(5.0, ymax * 0.9, "region B"));
    if let (Some(rho), true) = (l.gas_density_kg_m3, csr.is_finite()) {
        chart = chart.with_annotation(
            Annotation::new(rho, csr, format!("this rotor: CSR {csr:.2}"))
                .with_color(palette(0))
                .with_marker(Marker::new(MarkerShape::Circle)),
        );
    }
    chart
}
