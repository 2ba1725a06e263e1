//! Shared build script for crates with GPU tests.
//!
//! GPU tests carry `#[cfg_attr(lucent_skip_gpu, ignore = "...")]`. Setting
//! `LUCENT_SKIP_GPU=1` turns the cfg on, so those tests are listed as ignored;
//! without it they run, and a missing adapter makes them fail. They can never
//! pass by skipping.
fn main() {
    println!("cargo::rustc-check-cfg=cfg(lucent_skip_gpu)");
    println!("cargo::rerun-if-env-changed=LUCENT_SKIP_GPU");
    if std::env::var("LUCENT_SKIP_GPU").is_ok_and(|v| v == "1") {
        println!("cargo::rustc-cfg=lucent_skip_gpu");
    }
}
