//! Glass mixed by exact and Schlick Fresnel (9.d3d.fresnel); see `lucent_demos::Fresnel`.
fn main() {
    lucent_demos::main_for::<lucent_demos::Fresnel>();
}
