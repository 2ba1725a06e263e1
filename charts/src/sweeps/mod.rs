//! One module per technique.

pub mod diffuse;
pub mod shiny;
