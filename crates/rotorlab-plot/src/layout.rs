//! Validation, axis ranges and the placement of the plot area, ticks, legend and colour bar.

use crate::error::PlotError;
use crate::font::text_width;
use crate::geom::Rect;
use crate::model::{Chart, ColorBar, LegendPosition, Scale};
use crate::ticks::{MAX_ABS, Ticks, auto_range, drawable, ticks};

/// Smallest and largest allowed chart side in px.
pub(crate) const MIN_SIDE: u32 = 100;
pub(crate) const MAX_SIDE: u32 = 10_000;

/// Font sizes (em, px).
pub(crate) const TITLE_SIZE: f64 = 16.0;
pub(crate) const LABEL_SIZE: f64 = 14.0;
pub(crate) const TICK_SIZE: f64 = 12.0;
pub(crate) const LEGEND_SIZE: f64 = 12.5;

/// Baseline offset below the top of a text line, and half cap-height, in em.
pub(crate) const ASCENT: f64 = 0.76;
pub(crate) const HALF_CAP: f64 = 0.36;

/// Tick mark length, gap between tick and label, colour bar width, legend metrics (px).
pub(crate) const TICK_LEN: f64 = 5.0;
pub(crate) const TICK_GAP: f64 = 4.0;
pub(crate) const CBAR_W: f64 = 14.0;
pub(crate) const LEGEND_PAD: f64 = 8.0;
pub(crate) const LEGEND_ROW: f64 = 18.0;
pub(crate) const LEGEND_SAMPLE: f64 = 28.0;

/// Maps data values of one axis to px.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AxisMap {
    pub scale: Scale,
    pub lo: f64,
    pub hi: f64,
    p0: f64,
    p1: f64,
}

fn transform(scale: Scale, v: f64) -> f64 {
    match scale {
        Scale::Linear => v,
        Scale::Log10 => v.log10(),
    }
}

impl AxisMap {
    /// Maps `lo..hi` onto px `p0..p1`.
    pub fn new(scale: Scale, (lo, hi): (f64, f64), p0: f64, p1: f64) -> AxisMap {
        AxisMap {
            scale,
            lo,
            hi,
            p0,
            p1,
        }
    }

    /// The px position of `v`, or `None` if `v` cannot be drawn on this axis.
    /// Far-off values are pulled in to a billion plot lengths, keeping px finite.
    pub fn px(&self, v: f64) -> Option<f64> {
        if !drawable(self.scale, v) {
            return None;
        }
        let (a, b) = (
            transform(self.scale, self.lo),
            transform(self.scale, self.hi),
        );
        let u = ((transform(self.scale, v) - a) / (b - a)).clamp(-1e9, 1e9);
        let p = self.p0 + u * (self.p1 - self.p0);
        p.is_finite().then_some(p)
    }
}

/// Where everything goes, in absolute px.
pub(crate) struct Layout {
    /// The chart's own cell.
    pub cell: Rect,
    /// The plot area (inside the axes).
    pub plot: Rect,
    pub x: AxisMap,
    pub y: AxisMap,
    pub xticks: Ticks,
    pub yticks: Ticks,
    /// Legend box size, if there is a legend.
    pub legend_size: Option<(f64, f64)>,
    /// Legend placed to the right of the plot area.
    pub legend_outside: bool,
    /// Colour bar rectangle and its ticks.
    pub colorbar: Option<(Rect, Ticks)>,
    /// Whether any series has a drawable point.
    pub has_data: bool,
}

fn series_label(chart: &Chart, i: usize) -> String {
    match &chart.series[i].name {
        Some(n) => format!("'{n}'"),
        None => format!("#{i}"),
    }
}

fn check_range(
    axis: &'static str,
    scale: Scale,
    range: Option<(f64, f64)>,
) -> Result<(), PlotError> {
    let Some((min, max)) = range else {
        return Ok(());
    };
    let finite = min.is_finite() && max.is_finite() && min.abs() <= MAX_ABS && max.abs() <= MAX_ABS;
    if !finite || min >= max {
        return Err(PlotError::InvalidRange { axis, min, max });
    }
    if scale == Scale::Log10 && min <= 0.0 {
        return Err(PlotError::NonPositiveLogRange { axis, min, max });
    }
    Ok(())
}

/// Checks everything that would make a chart impossible to draw.
pub(crate) fn validate(chart: &Chart) -> Result<(), PlotError> {
    let ok = |s: u32| (MIN_SIDE..=MAX_SIDE).contains(&s);
    if !ok(chart.width) || !ok(chart.height) {
        return Err(PlotError::InvalidSize {
            width: chart.width,
            height: chart.height,
            min: MIN_SIDE,
            max: MAX_SIDE,
        });
    }
    check_range("x", chart.x.scale, chart.x.range)?;
    check_range("y", chart.y.scale, chart.y.range)?;
    if let Some(bar) = &chart.colorbar {
        let span = bar.max - bar.min;
        if !(bar.min.is_finite() && bar.max.is_finite() && span > 0.0 && span.is_finite()) {
            return Err(PlotError::InvalidColorBar {
                min: bar.min,
                max: bar.max,
            });
        }
        if bar.scale == Scale::Log10 && bar.min <= 0.0 {
            return Err(PlotError::NonPositiveLogColorBar {
                min: bar.min,
                max: bar.max,
            });
        }
    }
    if let Some(h) = &chart.heatmap {
        if chart.colorbar.is_some() {
            return Err(PlotError::ColorBarConflict);
        }
        crate::heatmap::validate(h, chart.x.scale, chart.y.scale)?;
    }
    for (i, s) in chart.series.iter().enumerate() {
        if let Some(colors) = s.colors.as_ref().filter(|c| c.len() != s.points.len()) {
            return Err(PlotError::ColorCount {
                series: series_label(chart, i),
                colors: colors.len(),
                points: s.points.len(),
            });
        }
        let mut sizes = vec![("line width", s.style.width)];
        if let Some(m) = s.style.marker {
            sizes.push(("marker size", m.size));
        }
        for (what, value) in sizes {
            if !(value.is_finite() && value >= 0.0) {
                return Err(PlotError::InvalidStyle {
                    series: series_label(chart, i),
                    what,
                    value,
                });
            }
        }
    }
    Ok(())
}

fn extend(acc: &mut Option<(f64, f64)>, v: f64) {
    *acc = Some(match *acc {
        None => (v, v),
        Some((a, b)) => (a.min(v), b.max(v)),
    });
}

/// A (min, max) pair, if there were any values.
type Extent = Option<(f64, f64)>;

/// The colour bar drawn at the right: the chart's own, or its heat map's.
pub(crate) fn effective_colorbar(chart: &Chart) -> Option<ColorBar> {
    match (&chart.colorbar, &chart.heatmap) {
        (Some(bar), _) => Some(bar.clone()),
        (None, Some(h)) => h.color_bar().ok(),
        (None, None) => None,
    }
}

/// The outer x and y edges of the heat map, if the chart has a valid one.
fn heatmap_extent(chart: &Chart) -> Option<((f64, f64), (f64, f64))> {
    let h = chart.heatmap.as_ref()?;
    let (xe, ye) = crate::heatmap::validate(h, chart.x.scale, chart.y.scale).ok()?;
    let span = |e: &[f64]| {
        let (a, b) = (e[0], e[e.len() - 1]);
        (a.min(b), a.max(b))
    };
    Some((span(&xe), span(&ye)))
}

/// The (x, y) extents of all drawable points and annotations, and whether any series has one.
fn data_extent(chart: &Chart) -> (Extent, Extent, bool) {
    let (xs, ys) = (chart.x.scale, chart.y.scale);
    let (mut ex, mut ey) = (None, None);
    let visible = |x: f64, y: f64| drawable(xs, x) && drawable(ys, y);
    for &(x, y) in chart.series.iter().flat_map(|s| s.points.iter()) {
        if visible(x, y) {
            extend(&mut ex, x);
            extend(&mut ey, y);
        }
    }
    let has_data = ex.is_some();
    for a in chart.annotations.iter().filter(|a| visible(a.x, a.y)) {
        extend(&mut ex, a.x);
        extend(&mut ey, a.y);
    }
    (ex, ey, has_data)
}

/// Ticks for an axis of `len` px, thinned until neighbouring labels keep `gap` px apart.
/// `extent(label)` is the label's size along the axis.
fn fit_ticks(map: &AxisMap, len: f64, per_tick: f64, extent: &dyn Fn(&str) -> f64) -> Ticks {
    let mut target = ((len / per_tick).round() as usize).clamp(2, 10);
    loop {
        let t = ticks(map.scale, map.lo, map.hi, target);
        let crowded = t.major.windows(2).zip(t.labels.windows(2)).any(|(v, l)| {
            let d = match (map.px(v[0]), map.px(v[1])) {
                (Some(a), Some(b)) => (a - b).abs(),
                _ => f64::INFINITY,
            };
            d < (extent(&l[0]) + extent(&l[1])) / 2.0 + 10.0
        });
        if !crowded || target <= 2 {
            return t;
        }
        target -= 1;
    }
}

/// Width and height of the legend box, if any series is named.
fn legend_size(chart: &Chart) -> Option<(f64, f64)> {
    if chart.legend == LegendPosition::Hidden {
        return None;
    }
    let names: Vec<&String> = chart
        .series
        .iter()
        .filter_map(|s| s.name.as_ref())
        .collect();
    if names.is_empty() {
        return None;
    }
    let text_w = names
        .iter()
        .map(|n| text_width(n, LEGEND_SIZE))
        .fold(0.0, f64::max);
    let w = 2.0 * LEGEND_PAD + LEGEND_SAMPLE + 6.0 + text_w;
    let h = 2.0 * LEGEND_PAD - 4.0 + LEGEND_ROW * names.len() as f64;
    Some((w, h))
}

/// Lays out a chart whose cell's top-left corner is `(ox, oy)`; `auto_outside` puts
/// an automatic legend outside the plot area.
pub(crate) fn layout(chart: &Chart, ox: f64, oy: f64, auto_outside: bool) -> Layout {
    let l = layout_once(chart, ox, oy, auto_outside);
    let linear = chart.x.scale == Scale::Linear && chart.y.scale == Scale::Linear;
    if !chart.equal_aspect || !linear {
        return l;
    }
    // widen the range of the axis with more px per unit until both have the same; the tick
    // labels of the new range may move the plot edge by a few px, so repeat a few times
    let mut c = chart.clone();
    let mut l = l;
    for _ in 0..6 {
        let (sx, sy) = (
            l.plot.w() / (l.x.hi - l.x.lo),
            l.plot.h() / (l.y.hi - l.y.lo),
        );
        if !(sx.is_finite() && sy.is_finite() && sx > 0.0 && sy > 0.0)
            || (sx - sy).abs() <= 1e-4 * sx.max(sy)
        {
            break;
        }
        let s = sx.min(sy);
        let (xm, ym) = (0.5 * (l.x.lo + l.x.hi), 0.5 * (l.y.lo + l.y.hi));
        let (hx, hy) = (0.5 * l.plot.w() / s, 0.5 * l.plot.h() / s);
        c.x.range = Some((xm - hx, xm + hx));
        c.y.range = Some((ym - hy, ym + hy));
        l = layout_once(&c, ox, oy, auto_outside);
    }
    l
}

fn layout_once(chart: &Chart, ox: f64, oy: f64, auto_outside: bool) -> Layout {
    let (w, h) = (f64::from(chart.width), f64::from(chart.height));
    let cell = Rect {
        x0: ox,
        y0: oy,
        x1: ox + w,
        y1: oy + h,
    };
    let (ex, ey, mut has_data) = data_extent(chart);
    // a heat map fixes automatic ranges to its outer edges
    let hm = heatmap_extent(chart);
    has_data |= hm.is_some();
    let xr = chart.x.range.unwrap_or_else(|| match hm {
        Some((x, _)) => x,
        None => auto_range(chart.x.scale, ex),
    });
    let yr = chart.y.range.unwrap_or_else(|| match hm {
        Some((_, y)) => y,
        None => auto_range(chart.y.scale, ey),
    });

    let top = if chart.title.is_empty() { 16.0 } else { 42.0 };
    let x_label = if chart.x.label.is_empty() {
        0.0
    } else {
        8.0 + LABEL_SIZE
    };
    let bottom = TICK_LEN + TICK_GAP + TICK_SIZE + x_label + 12.0;
    let plot_h = (h - top - bottom).max(20.0);
    let (py0, py1) = (oy + top, oy + top + plot_h);

    let y = if chart.y.reversed {
        AxisMap::new(chart.y.scale, yr, py0, py1)
    } else {
        AxisMap::new(chart.y.scale, yr, py1, py0)
    };
    let tick_h = |_: &str| TICK_SIZE;
    let yticks = fit_ticks(&y, plot_h, 48.0, &tick_h);
    let ytick_w = yticks
        .labels
        .iter()
        .map(|l| text_width(l, TICK_SIZE))
        .fold(0.0, f64::max);
    let y_label = if chart.y.label.is_empty() {
        0.0
    } else {
        LABEL_SIZE + 10.0
    };
    let left = 10.0 + y_label + ytick_w + TICK_GAP + TICK_LEN;

    let legend_size = legend_size(chart);
    let legend_outside = match (chart.legend, legend_size) {
        (LegendPosition::OutsideRight, Some(_)) => true,
        (LegendPosition::Auto, Some((_, lh))) => auto_outside || lh > 0.6 * plot_h,
        _ => false,
    };
    let mut right = 18.0;
    if let (true, Some((lw, _))) = (legend_outside, legend_size) {
        right += lw + 4.0;
    }
    let colorbar_ticks = effective_colorbar(chart).map(|bar| {
        let map = AxisMap::new(bar.scale, (bar.min, bar.max), py1, py0);
        let t = fit_ticks(&map, plot_h, 48.0, &tick_h);
        let tw = t
            .labels
            .iter()
            .map(|l| text_width(l, TICK_SIZE))
            .fold(0.0, f64::max);
        let label = if bar.label.is_empty() {
            0.0
        } else {
            8.0 + LABEL_SIZE
        };
        (t, 14.0 + CBAR_W + 4.0 + TICK_GAP + tw + label + 6.0)
    });
    if let Some((_, extra)) = &colorbar_ticks {
        right += extra;
    }

    // The x ticks depend on the plot width; widen the right margin once if the last
    // label would stick out of the cell.
    let mut pass = 0;
    let (x, xticks, plot_w) = loop {
        let plot_w = (w - left - right).max(20.0);
        let (xa, xb) = (ox + left, ox + left + plot_w);
        let x = if chart.x.reversed {
            AxisMap::new(chart.x.scale, xr, xb, xa)
        } else {
            AxisMap::new(chart.x.scale, xr, xa, xb)
        };
        let label_w = |l: &str| text_width(l, TICK_SIZE);
        let xticks = fit_ticks(&x, plot_w, 90.0, &label_w);
        let overflow = xticks
            .major
            .iter()
            .zip(&xticks.labels)
            .filter_map(|(v, l)| x.px(*v).map(|p| p + label_w(l) / 2.0 - (ox + w - 4.0)))
            .fold(0.0, f64::max);
        if overflow <= 0.0 || pass > 0 {
            break (x, xticks, plot_w);
        }
        right += overflow;
        pass += 1;
    };
    let plot = Rect {
        x0: ox + left,
        y0: py0,
        x1: ox + left + plot_w,
        y1: py1,
    };
    let colorbar = colorbar_ticks.map(|(t, _)| {
        let legend_w = match (legend_outside, legend_size) {
            (true, Some((lw, _))) => lw + 12.0,
            _ => 0.0,
        };
        let x0 = plot.x1 + 14.0 + legend_w;
        (
            Rect {
                x0,
                y0: plot.y0,
                x1: x0 + CBAR_W,
                y1: plot.y1,
            },
            t,
        )
    });
    Layout {
        cell,
        plot,
        x,
        y,
        xticks,
        yticks,
        legend_size,
        legend_outside,
        colorbar,
        has_data,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Axis, Series};

    /// A polar chart with its legend outside: without `equal_aspect` the plot area is taller
    /// than wide and a 45° vector is drawn at another angle (QA: 120° corrections drawn at
    /// 112°); with it one unit is the same px length on both axes (to 1e-3) and the vector is
    /// at 45° (0.05°).
    #[test]
    fn equal_aspect_draws_true_angles() {
        let chart = |equal: bool| {
            let c = Chart::new(
                "polar",
                Axis::linear("in phase (µm)"),
                Axis::linear("quadrature (µm)"),
            )
            .with_size(640, 640)
            .with_legend(LegendPosition::OutsideRight)
            .with_series(
                Series::new(vec![(0.0, 0.0), (7.0, 7.0)]).named("a long probe name, node 12"),
            );
            let mut c = if equal { c.with_equal_aspect() } else { c };
            c.x = c.x.clone().with_range(-10.0, 10.0);
            c.y = c.y.clone().with_range(-10.0, 10.0);
            c
        };
        let angle = |l: &Layout| {
            let (x0, y0) = (l.x.px(0.0).unwrap(), l.y.px(0.0).unwrap());
            let (x1, y1) = (l.x.px(7.0).unwrap(), l.y.px(7.0).unwrap());
            (y0 - y1).atan2(x1 - x0).to_degrees()
        };
        let l = layout(&chart(false), 0.0, 0.0, false);
        assert!((angle(&l) - 45.0).abs() > 1.0, "{}", angle(&l));
        let l = layout(&chart(true), 0.0, 0.0, false);
        let (sx, sy) = (
            l.plot.w() / (l.x.hi - l.x.lo),
            l.plot.h() / (l.y.hi - l.y.lo),
        );
        assert!((sx - sy).abs() <= 1e-3 * sx, "{sx} {sy}");
        assert!((angle(&l) - 45.0).abs() < 0.05, "{}", angle(&l));
        // the data range is widened, never narrowed
        assert!(l.x.lo <= -10.0 && l.x.hi >= 10.0 && l.y.lo <= -10.0 && l.y.hi >= 10.0);
    }
}
