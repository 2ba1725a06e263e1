//! AFL++ harness of `lucent_fuzz::jpeg`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::jpeg(data));
}
