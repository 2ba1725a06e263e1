//! One module per technique.

pub mod shiny;
