//! # rotorlab-report
//!
//! Turns analysis results into the pictures engineers expect, through the generic chart
//! library `rotorlab-plot`: Campbell diagrams coloured by log decrement and styled by whirl,
//! mode shapes along the rotor in both planes, and undamped critical speed maps with the
//! bearing stiffness overlaid. Units are in every axis label (rpm for speeds, Hz for
//! frequencies, N/m for stiffness).

pub mod api617;
pub mod bearings;
pub mod forced;
pub mod lateral;
pub mod signal;
pub mod signal_ext;
pub mod signal_trend;
pub mod stability;
pub mod torsion;
pub mod transient;

pub use rotorlab_plot::{Chart, Figure, PlotError, render_figure_svg, render_svg};

/// The largest |x| or |y| of `pts`, and at least `lim` (the half-range of a plot centred on
/// the origin: polar plots and orbits).
pub(crate) fn max_abs(lim: f64, pts: &[(f64, f64)]) -> f64 {
    pts.iter()
        .fold(lim, |m, (a, b)| m.max(a.abs()).max(b.abs()))
}

/// Centre a polar plot or an orbit on the origin: both axes ±1.1 × `lim` (±1 when `lim` is 0).
pub(crate) fn centred(mut chart: Chart, lim: f64) -> Chart {
    let lim = if lim > 0.0 { lim * 1.1 } else { 1.0 };
    chart.x = chart.x.with_range(-lim, lim);
    chart.y = chart.y.with_range(-lim, lim);
    chart
}
