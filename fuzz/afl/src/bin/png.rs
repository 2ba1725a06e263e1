//! AFL++ harness of `lucent_fuzz::png`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::png(data));
}
