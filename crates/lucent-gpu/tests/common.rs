//! Shared by the GPU test files: one device per test binary.

use lucent_gpu::{AdapterRequest, GpuContext};
use std::sync::OnceLock;

/// The adapter chosen by `WGPU_BACKEND` / `WGPU_ADAPTER_NAME`. A missing
/// adapter fails the test with the backend's own explanation; it never
/// passes silently (set `LUCENT_SKIP_GPU=1` to list GPU tests as ignored).
pub fn ctx() -> &'static GpuContext {
    static CTX: OnceLock<GpuContext> = OnceLock::new();
    CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        let ctx = GpuContext::headless(&req).unwrap_or_else(|e| panic!("GPU test needs an adapter: {e}"));
        eprintln!("GPU tests on {}", ctx.describe());
        ctx
    })
}
