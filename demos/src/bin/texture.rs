//! Texture mapping: unlit or diffuse, filtering, mipmaps and wrap modes on a receding plane; see `lucent_demos::TextureDemo`.
fn main() {
    lucent_demos::main_for::<lucent_demos::TextureDemo>();
}
