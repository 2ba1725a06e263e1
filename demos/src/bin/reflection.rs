//! A mirror reflecting a moving room through a live cube map; see `lucent_demos::Reflection`.
fn main() {
    lucent_demos::main_for::<lucent_demos::Reflection>();
}
