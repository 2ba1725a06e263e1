//! AFL++ harness of `lucent_fuzz::equirect`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::equirect(data));
}
