//! The wgpu backend: headless or windowed context, render targets, readback, mesh upload, forward pipelines
