//! Mirrors in a cube map (the lecture's e-map shader); see `lucent_demos::EnvMap`.
fn main() {
    lucent_demos::main_for::<lucent_demos::EnvMap>();
}
