//! # rotorlab-lateral
//!
//! Lateral (bending) vibration of rotor–bearing–support systems:
//!
//! - [`native`]: the rotor model file (TOML/JSON) and its validation;
//! - [`ross`]: import of rotors saved by ROSS 3.x;
//! - [`model`]: the validated model in SI units;
//! - [`elements`]: shaft (Euler–Bernoulli/Timoshenko; consistent, distributed, lumped mass;
//!   tapered; layered), disk, point-mass and connection element matrices;
//! - [`assembly`]: global M, C, G, K on a shared banded/sparse pattern;
//! - [`analysis`]: modal analysis, Campbell diagrams with MAC tracking and critical speeds,
//!   undamped critical speed maps.
//!
//! DOFs per shaft node: `[x, y, α, β]` (docs/conventions.md); units SI.

// Index loops mirror the matrix formulas of the element and assembly code.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod assembly;
pub mod bearing_files;
pub mod elements;
pub mod error;
pub mod material;
pub mod model;
pub mod native;
pub mod ross;

pub use error::LateralError;
pub use model::RotorModel;

/// Where a model came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelFormat {
    /// rotorlab's own TOML/JSON schema
    Native,
    /// a rotor saved by ROSS (`Rotor.save`)
    Ross,
}

/// Detect the format of a model file from its content.
pub fn detect_format(text: &str) -> ModelFormat {
    if ross::looks_like_ross(text) {
        ModelFormat::Ross
    } else {
        ModelFormat::Native
    }
}

/// Parse model text (native or ROSS, detected from the content). `file` names it in errors.
pub fn parse_model(text: &str, file: &str) -> Result<RotorModel, LateralError> {
    match detect_format(text) {
        ModelFormat::Native => native::parse(text, file),
        ModelFormat::Ross => ross::parse(text, file),
    }
}

/// Read and parse a model file.
pub fn load_model(path: &std::path::Path) -> Result<RotorModel, LateralError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| LateralError::Io {
        file: file.clone(),
        message: e.to_string(),
    })?;
    parse_model(&text, &file)
}
