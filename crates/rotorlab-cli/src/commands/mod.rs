//! One module per subcommand.

pub mod campbell;
pub mod convert;
pub mod demo;
pub mod frf;
pub mod info;
pub mod linear;
pub mod modal;
pub mod stability;
pub mod statics;
pub mod ucs;
pub mod unbalance;
