//! Specular before or after texturing (9.ogl.separatespecular); see `lucent_demos::SeparateSpecular`.
fn main() {
    lucent_demos::main_for::<lucent_demos::SeparateSpecular>();
}
