//! The lecture's diffuse shader; see `lucent_demos::Diffuse`.
fn main() {
    lucent_demos::main_for::<lucent_demos::Diffuse>();
}
