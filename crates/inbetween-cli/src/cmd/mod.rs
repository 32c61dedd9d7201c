//! One module per subcommand.

pub mod demo;
pub mod plot;
pub mod sample;
pub mod schema;
