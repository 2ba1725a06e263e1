//! AFL++ harness of `lucent_fuzz::cli`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::cli(data));
}
