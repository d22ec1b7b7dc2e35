//! # rotorlab
//!
//! Facade over the rotorlab crates for library users:
//!
//! ```no_run
//! use rotorlab::lateral::{load_model, analysis::modal::{modal, ModalOptions}};
//! let model = load_model(std::path::Path::new("examples/friswell_5_9_1.toml")).unwrap();
//! let r = modal(&model, 4000.0 * std::f64::consts::PI / 30.0, &ModalOptions::default()).unwrap();
//! println!("{:.3} Hz", r.modes[0].damped_frequency_hz);
//! ```

pub use rotorlab_bearings as bearings;
pub use rotorlab_core as core;
pub use rotorlab_lateral as lateral;
pub use rotorlab_report as report;
pub use rotorlab_standards as standards;
