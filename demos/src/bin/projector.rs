//! Projector texture mapping: a slide thrown onto a scene from positions alone, with or without the back-projection; see `lucent_demos::ProjectorDemo`.
fn main() {
    lucent_demos::main_for::<lucent_demos::ProjectorDemo>();
}
