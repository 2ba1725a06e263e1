//! Brushed metal (9.d3d.hlslanis); see `lucent_demos::HlslAnis`.
fn main() {
    lucent_demos::main_for::<lucent_demos::HlslAnis>();
}
