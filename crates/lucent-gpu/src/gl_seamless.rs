//! Seamless cube-map filtering on desktop OpenGL: the crate's one use of
//! `unsafe`.
//!
//! WebGPU, Vulkan, Metal, D3D12 and GLES 3 filter cube maps seamlessly: a
//! bilinear footprint that crosses a face edge blends in the neighbouring
//! face. Desktop OpenGL does so only after
//! `glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS)`, which wgpu-hal 30 never calls,
//! and llvmpipe through EGL (the software GL lucent's tests run on) is a
//! desktop core context. Without it every cube map shows a line along each
//! face edge and GL needs its own CPU sampler and its own image tolerances.
//! wgpu-hal 31 makes this call itself, but the crates people combine with a
//! wgpu renderer (egui-wgpu, glyphon) are on wgpu 30, so lucent stays there
//! and makes the call once, through wgpu's hal access to the GL context,
//! when the device opens. Remove this module when the workspace moves to
//! wgpu 31.

/// Enables seamless cube-map filtering on `device` when it runs on desktop
/// OpenGL; does nothing on any other backend or on GLES (always seamless,
/// where the enum would be an error). Returns whether it enabled it.
#[cfg(any(target_os = "linux", target_os = "windows", target_os = "freebsd"))]
#[allow(unsafe_code)]
pub(crate) fn enable(device: &wgpu::Device) -> bool {
    use glow::HasContext;
    // SAFETY: the hal device is only borrowed for this call and nothing of
    // it is destroyed. `lock` makes the context current on this thread for
    // the guard's life, as wgpu-hal itself does before every GL call, and
    // holds wgpu-hal's own lock so no other GL call runs meanwhile. The one
    // state change is a capability wgpu-hal never reads, sets or resets:
    // it only changes how cube maps are filtered, to what every other
    // backend already does.
    unsafe {
        let Some(hal) = device.as_hal::<wgpu::hal::api::Gles>() else { return false };
        let gl = hal.context().lock();
        if gl.version().is_embedded {
            return false;
        }
        gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
        gl.is_enabled(glow::TEXTURE_CUBE_MAP_SEAMLESS)
    }
}

/// No desktop GL backend on this platform: every backend wgpu offers here
/// is seamless already.
#[cfg(not(any(target_os = "linux", target_os = "windows", target_os = "freebsd")))]
pub(crate) fn enable(_device: &wgpu::Device) -> bool {
    false
}
