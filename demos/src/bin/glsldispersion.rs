//! Chromatic dispersion (9.ogl.glsldispersion); see `lucent_demos::GlslDispersion`.
fn main() {
    lucent_demos::main_for::<lucent_demos::GlslDispersion>();
}
