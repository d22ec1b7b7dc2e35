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
