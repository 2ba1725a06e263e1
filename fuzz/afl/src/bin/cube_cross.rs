//! AFL++ harness of `lucent_fuzz::cube_cross`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::cube_cross(data));
}
