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

fn opt(v: Option<f64>, prec: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.prec$}"),
        _ => "–".into(),
    }
}

fn verdict(b: bool) -> &'static str {
    if b { "pass" } else { "**FAIL**" }
}

/// The lateral analysis report as Markdown: inputs, journal loads, each unbalance case with
/// its margins, limits and clearance checks, the Level I screen, the complete model's log
/// decrement and the verdict, with the plots (`(caption, file name)` pairs, relative to the
/// report) embedded.
pub fn markdown(r: &Api617Result, plots: &[(String, String)]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "# API 617 lateral analysis: {}\n", r.model);
    let _ = writeln!(s, "Criteria: {}.\n", r.edition);
    let _ = writeln!(
        s,
        "Method and choices: rotorlab `docs/api617.md`. Amplitudes are orbit major axes, µm \
         peak-to-peak; speeds in rpm.\n"
    );
    let _ = writeln!(s, "## Operating conditions\n");
    let _ = writeln!(s, "| item | value |\n|---|---|");
    let _ = writeln!(
        s,
        "| machine | {} |",
        match r.machine {
            rotorlab_lateral::model::Machine::Compressor => "centrifugal compressor (B = 3)",
            rotorlab_lateral::model::Machine::Turbine => "turbine (B = 1.5)",
        }
    );
    let _ = writeln!(
        s,
        "| minimum operating speed | {:.0} rpm |",
        r.min_speed_rpm
    );
    let _ = writeln!(
        s,
        "| maximum continuous speed (MCS) | {:.0} rpm |",
        r.mcs_rpm
    );
    let _ = writeln!(s, "| trip speed | {:.0} rpm |", r.trip_rpm);
    let _ = writeln!(
        s,
        "| vibration limit A_vl = min(25.4, 25.4·√(12000/MCS)) | {:.2} µm pk-pk |\n",
        r.avl_um
    );
    let _ = writeln!(s, "## Journal static loads\n");
    let _ = writeln!(
        s,
        "| bearing | node | load (N) | W (kg) |\n|---|---|---|---|"
    );
    for j in &r.journals {
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {:.2} |",
            j.bearing, j.node, j.load_n, j.w_kg
        );
    }
    let _ = writeln!(s, "\n## Unbalance response\n");
    if r.cases.is_empty() {
        let _ = writeln!(s, "No forward critical speed below 125 % of trip speed.\n");
    } else {
        let _ = writeln!(
            s,
            "| case | critical (rpm) | whirl | shape | peak (rpm) | peak (µm) | AF | SM required (%) | SM actual (%) | margin | A1 (µm) | A1 ≤ A_vl | S_cc |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for c in &r.cases {
            let _ = writeln!(
                s,
                "| {} | {:.0} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} | {} | {:.2} |",
                c.case,
                c.critical_speed_rpm,
                c.whirl.map_or("straight line", |w| w.as_str()),
                c.shape,
                opt(c.peak_speed_rpm, 0),
                opt(c.peak_um, 3),
                opt(c.amplification_factor, 2),
                opt(c.required_margin_pct, 2),
                opt(c.actual_margin_pct, 2),
                verdict(c.margin_pass),
                c.a1_um,
                verdict(c.vibration_pass),
                c.scale_factor
            );
        }
        if !r.backward_not_excited_rpm.is_empty() {
            let _ = writeln!(
                s,
                "\nBackward critical speeds without a response peak of their own (not excited by the unbalance, no case): {} rpm.",
                r.backward_not_excited_text()
            );
        }
        for c in &r.cases {
            let _ = writeln!(s, "\n### Case {}\n", c.case);
            if let (Some(curve), Some(node)) = (c.peak_curve, c.probe_node)
                && curve != rotorlab_lateral::analysis::api617::PeakCurve::MajorAxis
            {
                let _ = writeln!(
                    s,
                    "AF from the {} probe at node {node}: no bearing's orbit major axis peaks near this critical.\n",
                    curve.as_str()
                );
            }
            let _ = writeln!(
                s,
                "| unbalance node | z (m) | W (kg) | basis | U applied (g·mm) | angle (deg) |\n|---|---|---|---|---|---|"
            );
            for u in &c.unbalances {
                let _ = writeln!(
                    s,
                    "| {} | {:.3} | {:.2} | {} | {:.1} | {:.0} |",
                    u.node, u.z_m, u.w_kg, u.w_basis, u.magnitude_g_mm, u.angle_deg
                );
            }
            if !c.clearances.is_empty() {
                let _ = writeln!(
                    s,
                    "\n| clearance | z (m) | diametral (µm) | 75 % (µm) | S_cc × major (µm) | at (rpm) | check |\n|---|---|---|---|---|---|---|"
                );
                for x in &c.clearances {
                    let _ = writeln!(
                        s,
                        "| {} | {:.3} | {:.0} | {:.1} | {:.2} | {:.0} | {} |",
                        x.name,
                        x.z_m,
                        x.clearance_um,
                        x.limit_um,
                        x.scaled_major_um,
                        x.at_rpm,
                        verdict(x.pass)
                    );
                }
            }
        }
    }
    if let Some(l) = &r.level1 {
        let _ = writeln!(s, "\n## Level I stability screen\n");
        let _ = writeln!(
            s,
            "Seals, cross-coupling and internal damping removed; at MCS; Q applied {}.\n",
            l.placement_rule
        );
        let _ = writeln!(s, "| stage | node | q (N/m) |\n|---|---|---|");
        for st in &l.stages {
            let _ = writeln!(s, "| {} | {} | {:.1} |", st.name, st.node, st.q_n_m);
        }
        let _ = writeln!(s, "\n| item | value | criterion |\n|---|---|---|");
        let _ = writeln!(s, "| Q_A | {:.1} N/m | |", l.qa_n_m);
        let _ = writeln!(s, "| Q_0 | {} | |", l.sweep.q0_text(1));
        let _ = writeln!(
            s,
            "| Q_0 / Q_A | {} | ≥ 2: {} |",
            opt(l.criteria.q_ratio, 3),
            verdict(l.criteria.q_ratio_pass)
        );
        let _ = writeln!(
            s,
            "| log dec at Q_A | {:.4} | ≥ 0.1: {} |",
            l.criteria.log_dec_at_qa,
            verdict(l.criteria.log_dec_pass)
        );
        let _ = writeln!(
            s,
            "| first critical on rigid supports | {} rpm | |",
            opt(l.rigid_critical_rpm, 0)
        );
        let _ = writeln!(
            s,
            "| CSR | {} | region {} (gas density {} kg/m³) |",
            opt(l.csr, 3),
            match l.criteria.csr_region {
                Some(rotorlab_standards::api617::CsrRegion::A) => "A",
                Some(rotorlab_standards::api617::CsrRegion::B) => "B",
                None => "not assessed",
            },
            opt(l.gas_density_kg_m3, 2)
        );
        let _ = writeln!(
            s,
            "| Level II analysis required | {} | |",
            if l.criteria.level2_required {
                "**yes**"
            } else {
                "no"
            }
        );
    }
    if let Some(c) = &r.complete_model {
        let _ = writeln!(
            s,
            "\n## Complete model at MCS\n\nFirst forward mode (mode {}) at {:.3} Hz: log dec {} (≥ 0.1: {}), with the model's own seals and cross-coupling.",
            c.mode,
            c.frequency_hz,
            opt(c.log_dec, 4),
            verdict(c.pass)
        );
    }
    let _ = writeln!(
        s,
        "\n## Verdict\n\n{}",
        match r.verdict {
            "pass" => "PASS: every separation margin, vibration limit and clearance is met and no Level II analysis is required.".to_string(),
            "fail" => "**FAIL**: see the items marked FAIL above (or Level II required).".to_string(),
            _ => format!("**NOT ASSESSED**: {}.", r.not_assessed.join("; ")),
        }
    );
    if !r.warnings.is_empty() {
        let _ = writeln!(s, "\n## Warnings\n");
        for w in &r.warnings {
            let _ = writeln!(s, "- `{}`: {}", w.code, w.message);
        }
    }
    if !plots.is_empty() {
        let _ = writeln!(s, "\n## Plots\n");
        for (cap, file) in plots {
            let _ = writeln!(s, "![{cap}]({file})\n");
        }
    }
    s
}
