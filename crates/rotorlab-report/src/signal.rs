//! Charts of measured-signal results: spectra with peak labels, PSDs, nX amplitude and phase
//! against speed (Bode), polar plots of nX vectors, cascades/spectrograms (heat maps, or the
//! older marker style). Every axis names its unit and amplitude convention.

use rotorlab_plot::{
    Annotation, Axis, Cells, Chart, ColorBar, Colormap, Figure, HeatMap, LegendPosition, Marker,
    MarkerShape, Series, Style, palette,
};
use rotorlab_signal::order::{Cascade, OrderPoint};
use rotorlab_signal::spectrum::{Peak, Psd, Spectrum};
use rotorlab_signal::units::Amplitude;

/// Amplitude spectrum up to `max_hz`, the given peaks labelled with their frequency.
pub fn spectrum_chart(title: &str, s: &Spectrum, peaks: &[Peak], max_hz: f64) -> Chart {
    let pts: Vec<(f64, f64)> = s
        .frequency_hz
        .iter()
        .zip(&s.amplitude)
        .take_while(|(f, _)| **f <= max_hz)
        .map(|(f, a)| (*f, *a))
        .collect();
    let mut c = Chart::new(
        title,
        Axis::linear("Frequency (Hz)"),
        Axis::linear(format!(
            "Amplitude ({} {})",
            s.units,
            s.amplitude_convention.label()
        )),
    )
    .with_size(900, 420)
    .with_legend(LegendPosition::Hidden)
    .with_series(Series::new(pts).with_style(Style::line(palette(0)).with_width(1.0)));
    for p in peaks.iter().filter(|p| p.frequency_hz <= max_hz).take(8) {
        c = c.with_annotation(
            Annotation::new(
                p.frequency_hz,
                p.amplitude,
                format!("{:.2} Hz", p.frequency_hz),
            )
            .with_marker(Marker::new(MarkerShape::Circle))
            .with_color(palette(1)),
        );
    }
    c
}

/// PSD on a logarithmic axis up to `max_hz`.
pub fn psd_chart(title: &str, p: &Psd, max_hz: f64) -> Chart {
    let pts: Vec<(f64, f64)> = p
        .frequency_hz
        .iter()
        .zip(&p.psd)
        .take_while(|(f, _)| **f <= max_hz)
        .map(|(f, a)| (*f, *a))
        .collect();
    Chart::new(
        title,
        Axis::linear("Frequency (Hz)"),
        Axis::log10(format!("PSD ({})", p.units)),
    )
    .with_size(900, 420)
    .with_legend(LegendPosition::Hidden)
    .with_series(Series::new(pts).with_style(Style::line(palette(0)).with_width(1.0)))
}

/// Bode plot of nX vectors: amplitude and phase lag against speed, one line per order.
pub fn bode_figure(
    title: &str,
    points: &[OrderPoint],
    orders: &[f64],
    units: &str,
    conv: Amplitude,
) -> Figure {
    let mut amp = Chart::new(
        "Amplitude",
        Axis::linear("Rotor speed (rpm)"),
        Axis::linear(format!("Amplitude ({units} {})", conv.label())),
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
    for (i, o) in orders.iter().enumerate() {
        let c = palette(i);
        let pts = points
            .iter()
            .map(|p| (p.speed_rpm, p.vectors[i].amplitude))
            .collect();
        amp = amp.with_series(
            Series::new(pts)
                .named(format!("{}X", fmt_order(*o)))
                .with_style(Style::line(c)),
        );
        // break the phase line at the 0/360 wrap
        let mut seg: Vec<(f64, f64)> = Vec::new();
        let mut last: Option<f64> = None;
        for p in points {
            let l = p.vectors[i].phase_lag_deg;
            if let Some(q) = last
                && (l - q).abs() > 180.0
            {
                phase = phase
                    .with_series(Series::new(std::mem::take(&mut seg)).with_style(Style::line(c)));
            }
            seg.push((p.speed_rpm, l));
            last = Some(l);
        }
        phase = phase.with_series(Series::new(seg).with_style(Style::line(c)));
    }
    Figure::new(title, 1).with_panel(amp).with_panel(phase)
}

fn fmt_order(o: f64) -> String {
    if (o - o.round()).abs() < 1e-9 {
        format!("{}", o.round() as i64)
    } else {
        format!("{o}")
    }
}

/// Polar plot of nX vectors: A e^{−i·lag}, so the lag grows clockwise from +x; first, peak and
/// last speeds labelled in rpm.
pub fn polar_chart(
    title: &str,
    points: &[OrderPoint],
    orders: &[f64],
    units: &str,
    conv: Amplitude,
) -> Chart {
    let mut chart = Chart::new(
        title,
        Axis::linear(format!(
            "In phase with the keyphasor ({units} {})",
            conv.label()
        )),
        Axis::linear(format!(
            "Quadrature; lag grows clockwise ({units} {})",
            conv.label()
        )),
    )
    .with_size(640, 640)
    .with_equal_aspect()
    .with_legend(LegendPosition::OutsideRight);
    let mut lim: f64 = 0.0;
    for (i, o) in orders.iter().enumerate() {
        let c = palette(i);
        let pts: Vec<(f64, f64)> = points
            .iter()
            .map(|p| {
                let v = p.vectors[i];
                let (s, co) = v.phase_lag_deg.to_radians().sin_cos();
                (v.amplitude * co, -v.amplitude * s)
            })
            .collect();
        lim = crate::max_abs(lim, &pts);
        let peak = points
            .iter()
            .enumerate()
            .max_by(|a, b| {
                a.1.vectors[i]
                    .amplitude
                    .total_cmp(&b.1.vectors[i].amplitude)
            })
            .map(|(k, _)| k)
            .unwrap_or(0);
        for k in [0, peak, pts.len().saturating_sub(1)] {
            if let Some(&(x, y)) = pts.get(k) {
                chart = chart.with_annotation(
                    Annotation::new(x, y, format!("{:.0}", points[k].speed_rpm))
                        .with_color(c)
                        .with_marker(Marker::new(MarkerShape::Circle)),
                );
            }
        }
        chart = chart.with_series(
            Series::new(pts)
                .named(format!("{}X", fmt_order(*o)))
                .with_style(Style::line(c)),
        );
    }
    crate::centred(chart, lim)
}

/// Cascade (against speed, when the rows have speeds) or spectrogram (against time) in the marker
/// style (see [`cascade_heatmap_chart`] for the heat map): one marker
/// per line up to `max_hz`, coloured by amplitude. At most `max_columns` columns are drawn
/// (neighbouring lines merged by their maximum).
pub fn cascade_chart(title: &str, c: &Cascade, max_hz: f64, max_columns: usize) -> Chart {
    let by_speed = c.rows.iter().all(|r| r.speed_rpm.is_some());
    let nl = c
        .frequency_hz
        .iter()
        .take_while(|f| **f <= max_hz)
        .count()
        .max(1);
    let group = nl.div_ceil(max_columns.max(1));
    let mut pts = Vec::new();
    let mut vals = Vec::new();
    for r in &c.rows {
        let y = if by_speed {
            r.speed_rpm.unwrap_or(f64::NAN)
        } else {
            r.time_s
        };
        for g in (0..nl).step_by(group) {
            let end = (g + group).min(nl);
            let v = r.amplitude[g..end].iter().cloned().fold(0.0, f64::max);
            pts.push((c.frequency_hz[g], y));
            vals.push(v);
        }
    }
    let max = vals.iter().cloned().fold(0.0, f64::max);
    let bar = ColorBar::new(
        format!("Amplitude ({} {})", c.units, c.amplitude_convention.label()),
        0.0,
        if max > 0.0 { max } else { 1.0 },
        Colormap::Viridis,
    );
    let mut st = Style::markers(palette(0), MarkerShape::Square);
    st.marker = Some(Marker {
        shape: MarkerShape::Square,
        size: 3.0,
        filled: true,
    });
    Chart::new(
        title,
        Axis::linear("Frequency (Hz)"),
        Axis::linear(if by_speed {
            "Rotor speed (rpm)"
        } else {
            "Time (s)"
        }),
    )
    .with_size(900, 600)
    .with_legend(LegendPosition::Hidden)
    .with_series(Series::new(pts).with_style(st).colored_by(&vals, &bar))
    .with_colorbar(bar)
}

/// Cascade (against speed) or spectrogram (against time) as a heat map: one cell per line up
/// to `max_hz` and per row, coloured by amplitude (linear, 0 to the largest), rows centred on
/// their speed or frame time. rotorlab-plot merges lines narrower than a pixel by their maximum.
///
/// When at least two rows have a speed and those speeds strictly rise or strictly fall, the
/// chart is against speed and shows only those rows (frames outside the speed reference, e.g.
/// before the first keyphasor mark, are left out). Speeds that go up and down fall back to the
/// marker style of [`cascade_chart`]; without speeds the rows are placed at their frame times.
/// Fewer than two rows or lines also fall back to [`cascade_chart`].
pub fn cascade_heatmap_chart(title: &str, c: &Cascade, max_hz: f64) -> Chart {
    let nl = c.rows.iter().map(|r| r.amplitude.len()).fold(
        c.frequency_hz.iter().take_while(|f| **f <= max_hz).count(),
        usize::min,
    );
    let monotonic =
        |v: &[f64]| v.windows(2).all(|w| w[1] > w[0]) || v.windows(2).all(|w| w[1] < w[0]);
    let with_speed: Vec<(f64, &[f64])> = c
        .rows
        .iter()
        .filter_map(|r| r.speed_rpm.map(|s| (s, r.amplitude.as_slice())))
        .collect();
    let (rows, label): (Vec<(f64, &[f64])>, &str) = if with_speed.len() >= 2 {
        (with_speed, "Rotor speed (rpm)")
    } else {
        let rows = c.rows.iter().map(|r| (r.time_s, r.amplitude.as_slice()));
        (rows.collect(), "Time (s)")
    };
    let ys: Vec<f64> = rows.iter().map(|r| r.0).collect();
    if nl < 2 || ys.len() < 2 || !monotonic(&ys) {
        return cascade_chart(title, c, max_hz, 400);
    }
    let z: Vec<Vec<f64>> = rows.iter().map(|r| r.1[..nl].to_vec()).collect();
    let max = z
        .iter()
        .flatten()
        .cloned()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    let heat = HeatMap::new(
        Cells::Centers(c.frequency_hz[..nl].to_vec()),
        Cells::Centers(ys),
        z,
        format!("Amplitude ({} {})", c.units, c.amplitude_convention.label()),
    )
    .with_range(0.0, if max > 0.0 { max } else { 1.0 });
    Chart::new(title, Axis::linear("Frequency (Hz)"), Axis::linear(label))
        .with_size(900, 600)
        .with_legend(LegendPosition::Hidden)
        .with_heatmap(heat)
}
