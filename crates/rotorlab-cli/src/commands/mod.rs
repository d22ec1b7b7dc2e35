//! One module per subcommand.

pub mod api617;
pub mod balance;
pub mod bearing;
pub mod campbell;
pub mod convert;
pub mod demo;
pub mod diagnose;
pub mod frf;
pub mod info;
pub mod iso21940;
pub mod linear;
pub mod modal;
pub mod signal;
pub mod signal_ext;
pub mod stability;
pub mod statics;
pub mod torsion;
pub mod transient;
pub mod ucs;
pub mod unbalance;
