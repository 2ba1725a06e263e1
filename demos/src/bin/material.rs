//! The material chart (gldemos.material); see `lucent_demos::MaterialChart`.
fn main() {
    lucent_demos::main_for::<lucent_demos::MaterialChart>();
}
