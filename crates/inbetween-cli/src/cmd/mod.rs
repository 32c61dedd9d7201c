//! One module per subcommand.

pub mod demo;
pub mod face;
pub mod fit;
pub mod flatten;
pub mod length;
pub mod plot;
pub mod sample;
pub mod schema;
pub mod track;
