//! Depth of field: a thin lens's circle of confusion, by the original's blur-and-mix, a depth-aware gather or the accumulation of pinhole frames; see `lucent_demos::DepthOfFieldDemo`.
fn main() {
    lucent_demos::main_for::<lucent_demos::DepthOfFieldDemo>();
}
