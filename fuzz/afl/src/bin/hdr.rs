//! AFL++ harness of `lucent_fuzz::hdr`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::hdr(data));
}
