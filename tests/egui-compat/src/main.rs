//! Only resolved, never built: see Cargo.toml.
fn main() {}
