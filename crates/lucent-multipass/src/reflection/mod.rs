//! Live reflection: a cube map captured from a point through one forward
//! renderer (`capture.rs`: six face views in one submission, `capture.wgsl`
//! reading a face back on every backend) and the whole frame
//! (`frame.rs`: the face passes into a persistent cube redrawn by its
//! [`CubeUpdate`] policy, then the main pass that binds the cube to every
//! object whose model reads the environment; none reading it culls the
//! faces).
//!
//! One renderer draws many views into one submission: here a cube map
//! captured from a point (views 0 to 5) and the screen that reads it
//! (view 6); each `PreparedView` draws what was prepared for it.
//!
//! ```no_run
//! use lucent_gpu::{ForwardRenderer, GpuContext, PassTimer, RenderTarget, TextureSlot};
//! use lucent_multipass::reflection::{CubeCapture, CubeTarget};
//! # fn run(ctx: &GpuContext, room: &mut lucent_scene::Scene, scene: &lucent_scene::Scene, target: &RenderTarget, mirror: usize) -> Result<(), lucent_multipass::MultipassError> {
//! let (cube, mut renderer) = (CubeTarget::new(ctx, 256, target.format())?, ForwardRenderer::new(ctx, target.format()));
//! let capture = CubeCapture { at: lucent_scene::glam::Vec3::ZERO, near: 0.05, far: 50.0, first_view: 0 };
//! let mut encoder = ctx.device.create_command_encoder(&Default::default());
//! capture.encode(ctx, &mut renderer, room, &cube, &mut encoder, &mut PassTimer::new(ctx, 8))?;
//! let view = renderer.prepare_view(ctx, scene, 6, target.format())?;
//! renderer.set_texture(ctx, mirror, TextureSlot::Environment, &cube.cube)?;
//! renderer.encode(&view, &mut encoder, &target.color_view, &target.depth_view, None)?;
//! ctx.queue.submit([encoder.finish()]);
//! # Ok(()) }
//! ```

mod capture;
mod frame;

pub use capture::{CUBE_FACE_COPIES, CUBE_FACE_PASSES, CUBE_FACE_RESOLVES, CUBE_FACE_WGSL, CubeCapture, CubeTarget};
pub use frame::{CubeFaces, CubeUpdate, REFLECTION_MAIN_PASS, ReflectionFrame};
