//! Live cube-map capture: a scene drawn six times, once per face, from one
//! point, into a cube map that the environment-mapped models then read.
//!
//! The six faces are six views of one [`ForwardRenderer`] (view indices
//! `first_view..first_view + 6`), so they share its meshes and pipelines
//! and go into the same submission as the pass that reads the cube.

use crate::MultipassError;
use glam::Vec3;
use lucent_gpu::{
    DEPTH_FORMAT, ForwardRenderer, GpuContext, GpuError, GpuTexture, PassTimer, PreparedView, bind, wgpu,
};
use lucent_scene::{Camera, Scene};

/// The timer's names of the six face passes.
pub const CUBE_FACE_PASSES: [&str; 6] =
    ["cube face 0", "cube face 1", "cube face 2", "cube face 3", "cube face 4", "cube face 5"];

/// The timer's names of the passes that resolve each multisampled face
/// into the cube (`msaa` above 1).
pub const CUBE_FACE_RESOLVES: [&str; 6] =
    ["resolve face 0", "resolve face 1", "resolve face 2", "resolve face 3", "resolve face 4", "resolve face 5"];

/// The passes that copy each resolved face into its layer of the cube.
pub const CUBE_FACE_COPIES: [&str; 6] =
    ["copy face 0", "copy face 1", "copy face 2", "copy face 3", "copy face 4", "copy face 5"];

/// Where a cube map is captured from and what its faces see.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeCapture {
    /// The cube's centre (world space).
    pub at: Vec3,
    /// Near and far planes of the face cameras.
    pub near: f32,
    /// See `near`.
    pub far: f32,
    /// The renderer's view index of face 0; faces take six in a row.
    pub first_view: usize,
}

impl CubeCapture {
    /// Prepares face `face` (0..6, +X..-Z) of the cube for `format`:
    /// `scene`'s camera becomes that face's camera
    /// ([`Camera::cube_face`]), and `renderer`'s view `first_view + face`
    /// holds what it sees until prepared again. `size` is the face's side
    /// in texels: a mesh far denser than a texel is drawn at a level of
    /// detail within half a texel of it.
    pub fn prepare_face(
        &self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        scene: &mut Scene,
        face: usize,
        format: wgpu::TextureFormat,
        size: u32,
    ) -> Result<PreparedView, MultipassError> {
        if face >= 6 {
            return Err(MultipassError::from(GpuError::NoSuch {
                call: "CubeCapture",
                what: "cube face",
                index: face,
                fix: "faces are 0 to 5 (+X to -Z)",
            }));
        }
        scene.camera = Camera::cube_face(self.at, face, self.near, self.far);
        renderer.prepare_view_at(ctx, scene, self.first_view + face, format, Some(size)).map_err(MultipassError::from)
    }

    /// Draws all six faces of `target` in `encoder`, each timed as its
    /// [`CUBE_FACE_PASSES`] name: the whole capture, for a caller that
    /// does not schedule the faces itself (lucent-graph can, to skip a
    /// capture nothing reads or that has not changed).
    pub fn encode(
        &self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        scene: &mut Scene,
        target: &CubeTarget,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<(), MultipassError> {
        for (face, view) in target.faces.iter().enumerate() {
            let prepared = self.prepare_face(ctx, renderer, scene, face, target.format, target.size)?;
            renderer.encode(&prepared, encoder, view, &target.depth, timer.pass(CUBE_FACE_PASSES[face]))?;
        }
        Ok(())
    }
}

/// A cube map the GPU draws into and samples: six face views to render to,
/// one depth buffer they share, and the cube as a [`GpuTexture`].
pub struct CubeTarget {
    /// The cube, its cube view and a linear sampler, for the models.
    pub cube: GpuTexture,
    faces: Vec<wgpu::TextureView>,
    depth: wgpu::TextureView,
    format: wgpu::TextureFormat,
    size: u32,
}

impl CubeTarget {
    /// A cube of `size` texels a side in `format` (a colour format the
    /// device renders to); sizes beyond the device's limit are an error.
    pub fn new(ctx: &GpuContext, size: u32, format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let max = ctx.device.limits().max_texture_dimension_2d.min(ctx.device.limits().max_texture_dimension_3d);
        if size == 0 || size > max {
            return Err(MultipassError::from(GpuError::TargetSize { width: size, height: size, max }));
        }
        let extent = |layers| wgpu::Extent3d { width: size, height: size, depth_or_array_layers: layers };
        let (texture, depth) = ctx.checked("a cube capture target", |device| {
            let texture = device.create_texture(&wgpu::TextureDescriptor {
                label: Some("lucent cube capture"),
                size: extent(6),
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let depth = device.create_texture(&wgpu::TextureDescriptor {
                label: Some("lucent cube capture depth"),
                size: extent(1),
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: DEPTH_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            });
            (texture, depth)
        })?;
        let faces = (0..6)
            .map(|face| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_array_layer: face,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let view = texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::Cube),
            ..Default::default()
        });
        let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let depth = depth.create_view(&Default::default());
        Ok(Self { cube: GpuTexture { texture, view, sampler }, faces, depth, format, size })
    }

    /// Texels a side.
    pub fn size(&self) -> u32 {
        self.size
    }

    /// The texels of face `face` (0..6), row 0 first, as the format's
    /// bytes: drawn into a 2D target by sampling the cube at each texel's
    /// centre ([`CUBE_FACE_WGSL`]), the one readback that works on every
    /// backend.
    pub fn read_face(&self, ctx: &GpuContext, face: usize) -> Result<Vec<u8>, MultipassError> {
        let &(axis, s, t) = lucent_scene::CUBE_FACES.get(face).ok_or(GpuError::NoSuch {
            call: "CubeCapture",
            what: "cube face",
            index: face,
            fix: "faces are 0 to 5 (+X to -Z)",
        })?;
        let what = "reading a cube face";
        let module = lucent_gpu::shader_module(ctx, what, CUBE_FACE_WGSL)?;
        let pipeline = lucent_gpu::fullscreen_pipeline(ctx, what, &module, None, "fs_face", self.format, None)?;
        let uniforms: [[f32; 4]; 4] =
            [axis.extend(0.0).into(), s.extend(0.0).into(), t.extend(0.0).into(), [self.size as f32, 0.0, 0.0, 0.0]];
        let buffer = ctx.buffer_with(what, bytemuck::cast_slice(&uniforms), wgpu::BufferUsages::UNIFORM);
        let nearest = ctx.device.create_sampler(&Default::default());
        let group = bind::group(
            &ctx.device,
            what,
            &pipeline.get_bind_group_layout(0),
            &[
                wgpu::BindingResource::TextureView(&self.cube.view),
                wgpu::BindingResource::Sampler(&nearest),
                buffer.as_entire_binding(),
            ],
        );
        let target = lucent_gpu::RenderTarget::with_format(ctx, self.size, self.size, self.format)?;
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        {
            let mut pass = lucent_gpu::begin_pass(
                &mut encoder,
                what,
                &target.color_view,
                wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                None,
            );
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.draw(0..3, 0..1);
        }
        ctx.queue.submit([encoder.finish()]);
        lucent_gpu::read_texture(ctx, &target.color).map_err(MultipassError::from)
    }
}

/// The shader of [`CubeTarget::read_face`].
pub const CUBE_FACE_WGSL: &str = include_str!("capture.wgsl");
