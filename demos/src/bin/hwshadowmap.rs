//! Shadow mapping: a spot light's depth map, compared in the eye pass through a comparison sampler, with bias schemes, PCF, PCSS and the light's and map's views; see `lucent_demos::HwShadowMap`.
fn main() {
    lucent_demos::main_for::<lucent_demos::HwShadowMap>();
}
