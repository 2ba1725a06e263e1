//! A tangent-space brick normal map beside the geometric normals; see `lucent_demos::NormalMap`.
fn main() {
    lucent_demos::main_for::<lucent_demos::NormalMap>();
}
