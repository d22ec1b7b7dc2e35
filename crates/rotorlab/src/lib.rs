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

pub use rotorlab_balance as balance;
pub use rotorlab_bearings as bearings;
pub use rotorlab_core as core;
pub use rotorlab_diagnose as diagnose;
pub use rotorlab_lateral as lateral;
pub use rotorlab_report as report;
pub use rotorlab_signal as signal;
pub use rotorlab_standards as standards;
pub use rotorlab_torsion as torsion;

/// Read a rotor model file and compute the coefficients of its bearings that are given by a
/// bearing calculator definition file (`[[bearings]] bearing = { file = "brg.toml" }`).
pub fn load_model(
    path: &std::path::Path,
) -> Result<rotorlab_lateral::RotorModel, rotorlab_lateral::LateralError> {
    let mut m = rotorlab_lateral::load_model(path)?;
    rotorlab_lateral::bearing_files::resolve_with_roles(
        &mut m,
        &rotorlab_bearings::table_for_rotor_whirl,
        &rotorlab_bearings::rotor_role,
    )?;
    Ok(m)
}
