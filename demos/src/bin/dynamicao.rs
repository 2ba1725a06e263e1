//! Dynamic ambient occlusion: Bunnell's disc elements (1 to 3 passes, flat or in a tree) or screen-space GTAO, following a moving torus; see `lucent_demos::DynamicAo`.
fn main() {
    lucent_demos::main_for::<lucent_demos::DynamicAo>();
}
