//! Thin-film interference (9.ogl.glslthinfil); see `lucent_demos::GlslThinFilm`.
fn main() {
    lucent_demos::main_for::<lucent_demos::GlslThinFilm>();
}
