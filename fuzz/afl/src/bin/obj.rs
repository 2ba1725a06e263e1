//! AFL++ harness of `lucent_fuzz::obj`.
fn main() {
    afl::fuzz!(|data: &[u8]| lucent_fuzz::obj(data));
}
