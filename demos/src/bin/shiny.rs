//! The lecture's shiny shader; see `lucent_demos::Shiny`.
fn main() {
    lucent_demos::main_for::<lucent_demos::Shiny>();
}
