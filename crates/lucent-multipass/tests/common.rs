//! lucent-gpu's one device per test binary, shared by path rather than
//! copied.

#[path = "../../lucent-gpu/tests/common.rs"]
mod gpu_common;

pub use gpu_common::ctx;
