//! Charts of the orbit, envelope, wavelet and nonlinear signal tools (`rotorlab-signal` modules
//! `orbit`, `envelope`, `cwt`, `nonlinear`): orbits with keyphasor marks, full spectra, shaft
//! centreline, envelope spectra with fault lines, kurtograms and scalograms (rotorlab-plot
//! heat maps), Poincaré sections and phase planes, correlation sums and divergence curves.
//! Units are in every axis label and colour-bar label.

use rotorlab_plot::{
    Annotation, Axis, Cells, Chart, ColorBar, Colormap, Dash, HeatMap, LegendPosition, Marker,
    MarkerShape, Series, Style, palette,
};
use rotorlab_signal::cwt::Cwt;
use rotorlab_signal::envelope::{FaultReport, Kurtogram};
use rotorlab_signal::nonlinear::{CorrelationDimension, Lyapunov, PhasePlane, Poincare};
use rotorlab_signal::orbit::{Centerline, FullSpectrum, OrbitAnalysis};
use rotorlab_signal::spectrum::Spectrum;

/// Cells centred on `c` (edges half-way between neighbours on the axis' scale); a single
/// centre gets a cell from `lone.0` to `lone.1`.
fn centred_cells(c: &[f64], lone: (f64, f64)) -> Cells {
    if c.len() >= 2 {
        Cells::Centers(c.to_vec())
    } else {
        Cells::Edges(vec![lone.0, lone.1])
    }
}

/// Orbit: the raw orbit over at most `revs` revolutions (mean removed, grey), the nX-filtered
/// orbits (one colour per order) and the keyphasor marks (dots on the filtered orbits at θ = 0,
/// crosses on the raw orbit). Axes in the probes' unit, equal scales.
pub fn orbit_chart(r: &OrbitAnalysis, title: &str, revs: usize) -> Chart {
    let u = &r.units;
    let mut chart = Chart::new(
        title,
        Axis::linear(format!("x, horizontal ({u})")),
        Axis::linear(format!("y, vertical ({u})")),
    )
    .with_size(680, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    let mut lim: f64 = 0.0;
    let raw = &r.raw;
    if raw.marks.len() >= 2 {
        let t0 = raw.marks[0].time_s;
        let t1 = raw.marks[revs.min(raw.marks.len() - 1).max(1)].time_s;
        let idx: Vec<usize> = (0..raw.time_s.len())
            .filter(|&i| raw.time_s[i] >= t0 && raw.time_s[i] <= t1)
            .collect();
        if !idx.is_empty() {
            let n = idx.len() as f64;
            let mx = idx.iter().map(|&i| raw.x[i]).sum::<f64>() / n;
            let my = idx.iter().map(|&i| raw.y[i]).sum::<f64>() / n;
            let pts: Vec<(f64, f64)> = idx
                .iter()
                .map(|&i| (raw.x[i] - mx, raw.y[i] - my))
                .collect();
            lim = crate::max_abs(lim, &pts);
            chart = chart.with_series(
                Series::new(pts)
                    .named(format!(
                        "raw ({} rev{}, {})",
                        revs.min(raw.marks.len() - 1),
                        if revs == 1 { "" } else { "s" },
                        raw.precession.map(|p| p.as_str()).unwrap_or("-")
                    ))
                    .with_style(Style::line(palette(7)).with_width(1.0)),
            );
            let marks: Vec<(f64, f64)> = raw
                .marks
                .iter()
                .filter(|m| m.time_s >= t0 && m.time_s <= t1)
                .map(|m| (m.x - mx, m.y - my))
                .collect();
            chart = chart.with_series(
                Series::new(marks)
                    .named("keyphasor (raw)")
                    .with_style(Style::markers(palette(7), MarkerShape::Cross)),
            );
        }
    }
    for (k, f) in r.filtered.iter().enumerate() {
        let c = palette(k);
        let e = &f.ellipse;
        let pts: Vec<(f64, f64)> = f.x.iter().copied().zip(f.y.iter().copied()).collect();
        lim = crate::max_abs(lim, &pts);
        chart = chart
            .with_series(
                Series::new(pts)
                    .named(format!(
                        "{}X ({}{})",
                        e.order,
                        e.precession.map(|p| p.as_str()).unwrap_or("line"),
                        if f.compensated {
                            ", slow-roll comp."
                        } else {
                            ""
                        }
                    ))
                    .with_style(Style::line(c).with_width(2.0)),
            )
            .with_series(
                Series::new(vec![(f.x[0], f.y[0])])
                    .with_style(Style::markers(c, MarkerShape::Circle)),
            );
    }
    crate::centred(chart, lim)
}

/// Full spectrum: backward lines at negative, forward lines at positive frequency, within
/// ±`fmax` Hz, with the largest peaks labelled.
pub fn full_spectrum_chart(s: &FullSpectrum, title: &str, fmax: f64) -> Chart {
    let pts: Vec<(f64, f64)> = s
        .frequency_hz
        .iter()
        .zip(&s.amplitude)
        .filter(|(f, _)| f.abs() <= fmax)
        .map(|(f, a)| (*f, *a))
        .collect();
    let mut chart = Chart::new(
        title,
        Axis::linear("Frequency (Hz): < 0 backward, > 0 forward").with_range(-fmax, fmax),
        Axis::linear(format!(
            "Circle radius ({} {})",
            s.units,
            s.amplitude_convention.label()
        )),
    )
    .with_size(900, 480)
    .with_legend(LegendPosition::Hidden)
    .with_series(Series::new(pts).with_style(Style::line(palette(0)).with_width(1.2)));
    for p in s
        .peaks(6, 0.0)
        .iter()
        .filter(|p| p.frequency_hz.abs() <= fmax)
    {
        chart = chart.with_annotation(
            Annotation::new(
                p.frequency_hz,
                p.amplitude,
                format!("{:.2} Hz", p.frequency_hz),
            )
            .with_marker(Marker::new(MarkerShape::Circle)),
        );
    }
    chart
}

/// Shaft average centreline: the shaft centre's path (µm), coloured by speed, with the
/// clearance circle when the eccentricity is known.
pub fn centerline_chart(c: &Centerline, title: &str) -> Chart {
    let um = 1e6;
    let pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p.x_m * um, p.y_m * um)).collect();
    let speeds: Vec<f64> = c.points.iter().map(|p| p.speed_rpm).collect();
    let (smin, smax) = speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(*s), b.max(*s))
        });
    let bar = ColorBar::new("Speed (rpm)", smin, smax.max(smin + 1.0), Colormap::Viridis);
    let mut lim = crate::max_abs(0.0, &pts);
    let mut chart = Chart::new(
        title,
        Axis::linear("x, horizontal (µm)"),
        Axis::linear("y, vertical (µm)"),
    )
    .with_size(700, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::Hidden);
    if let Some(cl) = c.options.radial_clearance {
        let r = cl * um;
        lim = lim.max(r);
        let circle: Vec<(f64, f64)> = (0..=180)
            .map(|i| {
                let t = i as f64 / 180.0 * std::f64::consts::TAU;
                (r * t.cos(), r * t.sin())
            })
            .collect();
        chart = chart.with_series(
            Series::new(circle)
                .named("clearance")
                .with_style(Style::line(palette(7)).with_dash(Dash::Dashed)),
        );
    }
    chart = chart
        .with_series(
            Series::new(pts)
                .with_style(Style::line(palette(0)).with_marker(Marker::new(MarkerShape::Circle)))
                .colored_by(&speeds, &bar),
        )
        .with_colorbar(bar);
    crate::centred(chart, lim)
}

/// Envelope spectrum up to `fmax` Hz with the fault lines' harmonics marked (triangles at the
/// kinematic frequencies, labelled with the rank of the found line).
pub fn envelope_chart(s: &Spectrum, faults: Option<&FaultReport>, title: &str, fmax: f64) -> Chart {
    let pts: Vec<(f64, f64)> = s
        .frequency_hz
        .iter()
        .zip(&s.amplitude)
        .filter(|(f, _)| **f <= fmax)
        .map(|(f, a)| (*f, *a))
        .collect();
    let top = pts.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut chart = Chart::new(
        title,
        Axis::linear("Frequency (Hz)").with_range(0.0, fmax),
        Axis::linear(format!(
            "Envelope amplitude ({} {})",
            s.units,
            s.amplitude_convention.label()
        )),
    )
    .with_size(900, 480)
    .with_legend(LegendPosition::TopRight)
    .with_series(
        Series::new(pts)
            .named("envelope spectrum")
            .with_style(Style::line(palette(0)).with_width(1.2)),
    );
    if let Some(r) = faults {
        for (k, l) in r.lines.iter().enumerate() {
            let c = palette(k + 1);
            let y = top * (1.03 + 0.04 * k as f64);
            let marks: Vec<(f64, f64)> = l
                .harmonics
                .iter()
                .filter(|h| h.expected_hz <= fmax)
                .map(|h| (h.expected_hz, y))
                .collect();
            let finding = match l.rank {
                Some(1) => "strongest line".to_string(),
                Some(r) => format!("rank {r}"),
                None => "no line".to_string(),
            };
            chart = chart.with_series(
                Series::new(marks)
                    .named(format!("{} × {:.4}: {finding}", l.name, l.multiple))
                    .with_style(Style::markers(c, MarkerShape::Triangle)),
            );
        }
    }
    chart
}

/// Kurtogram: a heat map of the spectral kurtosis (colour, dimensionless, clipped at 0 as in
/// Antoni's plots) against frequency (Hz, the finest column grid) and decomposition level (one
/// row per level, centred on it: 0, 1, 1.6, 2, 2.6, …, so the rows of the 1/3-binary levels
/// are thinner; level 0 on top), with the best band marked.
pub fn kurtogram_chart(k: &Kurtogram, title: &str) -> Chart {
    let kmax = k
        .kurtosis
        .iter()
        .flatten()
        .cloned()
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max)
        .max(1e-12);
    let fs2 = k.frequency_hz.last().copied().unwrap_or(1.0)
        + k.frequency_hz.first().copied().unwrap_or(0.0);
    let heat = HeatMap::new(
        centred_cells(&k.frequency_hz, (0.0, fs2.max(1e-12))),
        centred_cells(&k.levels, (-0.5, 0.5)),
        k.kurtosis.clone(),
        "Spectral kurtosis (-), clipped at 0",
    )
    .with_range(0.0, kmax);
    Chart::new(
        title,
        Axis::linear("Frequency (Hz)"),
        Axis::linear("Level (-): bandwidth fs / 2^(level + 1)").reversed(),
    )
    .with_size(900, 560)
    .with_legend(LegendPosition::Hidden)
    .with_heatmap(heat)
    .with_annotation(
        Annotation::new(
            k.best.center_hz,
            k.best.level,
            format!(
                "K = {:.2}, level {:.1}, {:.0} Hz ± {:.0} Hz",
                k.best.kurtosis,
                k.best.level,
                k.best.center_hz,
                k.best.bandwidth_hz / 2.0
            ),
        )
        // dark text on its white halo stays readable on every colour of the map
        .with_color(rotorlab_plot::Color::hex(0x222222))
        .with_marker(Marker::new(MarkerShape::Diamond)),
    )
}

/// Scalogram: a heat map of |W| (colour, in the signal's unit with the normalisation named)
/// against time (s) and frequency (Hz, logarithmic; rows centred on the analysis frequencies
/// with geometric-mean edges), with the cone of influence (dashed: values outside it, nearer
/// than √B·a to either end of the record, are biased low) and optionally the ridge outside it.
pub fn scalogram_chart(w: &Cwt, title: &str, ridge: bool) -> Chart {
    let units = if w.units.trim().is_empty() {
        "unit not given"
    } else {
        w.units.as_str()
    };
    let label = format!(
        "|W| ({}{})",
        units,
        match w.normalisation {
            rotorlab_signal::cwt::Normalisation::Amplitude => ", 0-pk",
            rotorlab_signal::cwt::Normalisation::L2 => "·√samples, l2",
        }
    );
    let (r0, r1) = w.record_s;
    let lone_t = if r1 > r0 {
        (r0, r1)
    } else {
        (r0 - 0.5, r0 + 0.5)
    };
    let lone_f = w
        .frequency_hz
        .first()
        .map_or((1.0, 2.0), |f| (f / 2f64.sqrt(), f * 2f64.sqrt()));
    let heat = HeatMap::new(
        centred_cells(&w.time_s, lone_t),
        centred_cells(&w.frequency_hz, lone_f),
        w.magnitude.clone(),
        label,
    );
    let mut chart = Chart::new(
        title,
        Axis::linear("Time (s)"),
        Axis::log10("Frequency (Hz)"),
    )
    .with_size(900, 560)
    .with_legend(LegendPosition::Hidden)
    .with_heatmap(heat);
    let coi = Style::line(rotorlab_plot::Color::WHITE)
        .with_width(1.25)
        .with_dash(Dash::Dashed);
    for side in [0.0, 1.0] {
        let pts: Vec<(f64, f64)> = w
            .frequency_hz
            .iter()
            .zip(&w.coi_s)
            .map(|(f, c)| (r0 + side * (r1 - r0) + (1.0 - 2.0 * side) * c, *f))
            .collect();
        chart = chart.with_series(Series::new(pts).named("cone of influence").with_style(coi));
    }
    if ridge {
        let pts: Vec<(f64, f64)> = w
            .ridge()
            .iter()
            .map(|p| (p.time_s, if p.in_coi { f64::NAN } else { p.frequency_hz }))
            .collect();
        chart = chart.with_series(
            Series::new(pts)
                .named("ridge")
                .with_style(Style::line(rotorlab_plot::Color::WHITE).with_width(1.5)),
        );
    }
    chart
}

/// Poincaré section: one dot per revolution.
pub fn poincare_chart(p: &Poincare, title: &str) -> Chart {
    let pts: Vec<(f64, f64)> = p.points.iter().map(|q| (q.x, q.y)).collect();
    Chart::new(
        title,
        Axis::linear(p.x_label.clone()),
        Axis::linear(p.y_label.clone()),
    )
    .with_size(640, 600)
    .with_legend(LegendPosition::Hidden)
    .with_series(Series::new(pts).with_style(Style::markers(palette(0), MarkerShape::Circle)))
}

/// Phase plane: displacement against velocity, with the Poincaré points over it when given.
pub fn phase_plane_chart(pp: &PhasePlane, section: Option<&Poincare>, title: &str) -> Chart {
    let pts: Vec<(f64, f64)> =
        pp.x.iter()
            .copied()
            .zip(pp.velocity.iter().copied())
            .collect();
    let mut chart = Chart::new(
        title,
        Axis::linear(format!("x ({})", pp.units)),
        Axis::linear(format!("dx/dt ({})", pp.velocity_units)),
    )
    .with_size(640, 600)
    .with_legend(LegendPosition::TopRight)
    .with_series(
        Series::new(pts)
            .named("trajectory")
            .with_style(Style::line(palette(7)).with_width(0.8)),
    );
    if let Some(p) = section {
        chart = chart.with_series(
            Series::new(p.points.iter().map(|q| (q.x, q.y)).collect())
                .named("once per revolution")
                .with_style(Style::markers(palette(3), MarkerShape::Circle)),
        );
    }
    chart
}

/// Correlation sum C(r) on log–log axes with the fitted scaling region and slope D2.
pub fn correlation_chart(c: &CorrelationDimension, title: &str) -> Chart {
    let pts: Vec<(f64, f64)> = c
        .radius
        .iter()
        .zip(&c.correlation_sum)
        .filter(|(_, v)| **v > 0.0)
        .map(|(r, v)| (*r, *v))
        .collect();
    let (ra, rb) = c.fit_range;
    let fit: Vec<(f64, f64)> = pts
        .iter()
        .filter(|(r, _)| *r >= ra * 0.999 && *r <= rb * 1.001)
        .copied()
        .collect();
    Chart::new(
        title,
        Axis::log10("Radius r (unit of the series)"),
        Axis::log10("Correlation sum C(r) (-)"),
    )
    .with_size(700, 520)
    .with_legend(LegendPosition::BottomRight)
    .with_series(
        Series::new(pts)
            .named("C(r)")
            .with_style(Style::line(palette(0)).with_marker(Marker::new(MarkerShape::Circle))),
    )
    .with_series(
        Series::new(fit)
            .named(format!("fit: D2 = {:.3}", c.dimension))
            .with_style(Style::line(palette(3)).with_width(3.0)),
    )
}

/// Mean log divergence against time with the fitted slope λ₁.
pub fn divergence_chart(l: &Lyapunov, time_unit: &str, title: &str) -> Chart {
    let pts: Vec<(f64, f64)> = l
        .time
        .iter()
        .copied()
        .zip(l.mean_log_divergence.iter().copied())
        .collect();
    let (a, b) = l.fit_steps;
    let y0 = l.mean_log_divergence[a];
    let fit = vec![
        (l.time[a], y0),
        (l.time[b], y0 + l.fit_slope * (l.time[b] - l.time[a])),
    ];
    Chart::new(
        title,
        Axis::linear(format!("Time ({time_unit})")),
        Axis::linear("Mean ln(divergence) (-)"),
    )
    .with_size(700, 500)
    .with_legend(LegendPosition::BottomRight)
    .with_series(
        Series::new(pts)
            .named("<ln d(k)>")
            .with_style(Style::line(palette(0))),
    )
    .with_series(
        Series::new(fit)
            .named(match l.exponent {
                Some(e) => format!("slope λ1 = {e:.4} /{time_unit}"),
                None => format!(
                    "slope {:.4} /{time_unit}: no divergence, λ1 not estimated",
                    l.fit_slope
                ),
            })
            .with_style(
                Style::line(palette(3))
                    .with_dash(Dash::Dashed)
                    .with_width(2.5),
            ),
    )
}
