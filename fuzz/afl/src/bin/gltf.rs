//! AFL++ harness of `lucent_fuzz::gltf`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::gltf(data));
}
