//! Analyses of the lateral model.

pub mod api617;
pub mod campbell;
pub mod frf;
pub mod modal;
pub mod nonsync;
pub mod response;
pub mod shape;
pub mod solve;
pub mod stability;
pub mod statics;
pub mod transient;
pub mod ucs;
pub mod unstable;
pub mod whirl;
