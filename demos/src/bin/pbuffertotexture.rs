//! Render to texture (9.ogl.pbuffertotexture); see `lucent_demos::PbufferToTexture`.
fn main() {
    lucent_demos::main_for::<lucent_demos::PbufferToTexture>();
}
