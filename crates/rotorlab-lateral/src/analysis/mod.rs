//! Analyses of the lateral model.

pub mod campbell;
pub mod frf;
pub mod modal;
pub mod response;
pub mod shape;
pub mod solve;
pub mod stability;
pub mod statics;
pub mod ucs;
pub mod whirl;
