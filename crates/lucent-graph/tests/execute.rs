//! Executing plans on the GPU: culled passes do not record, pooled
//! textures and buffers are reused, and a persistent cube or buffer is
//! drawn once and kept.

use lucent_gpu::wgpu;
use lucent_gpu::{AdapterRequest, GpuContext, read_buffer, read_texture};
use lucent_graph::wgpu_types::TextureFormat;
use lucent_graph::{Access, BufferAccess, BufferDesc, BufferId, Executor, FrameGraph, PassContext, Sub, TextureDesc};
use std::cell::Cell;

const DESC: TextureDesc = TextureDesc::d2(8, 8, TextureFormat::Rgba8Unorm);

fn ctx() -> GpuContext {
    GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

fn clear(ctx: &mut PassContext<'_>, target: lucent_graph::TextureId, sub: Sub, rgb: [f64; 3]) {
    let view = ctx.view(target, sub).unwrap().clone();
    ctx.encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r: rgb[0], g: rgb[1], b: rgb[2], a: 1.0 }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_culled_passes_do_not_record_and_textures_are_pooled() {
    let ctx = ctx();
    let mut exec = Executor::new();
    for frame in 0..3 {
        let dead_ran = Cell::new(false);
        let mut g = FrameGraph::new();
        let a = g.transient("a", DESC);
        let unused = g.transient("unused", DESC);
        let screen = g.output("screen", DESC);
        g.pass("red").write(a, Sub::All, Access::Color).record(move |c| {
            clear(c, a, Sub::All, [1.0, 0.0, 0.0]);
            Ok(())
        });
        g.pass("dead").write(unused, Sub::All, Access::Color).record(|_| {
            dead_ran.set(true);
            Ok(())
        });
        g.pass("show").read(a, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color).record(move |c| {
            // Sampling would need a pipeline; a clear that depends on `a` is
            // enough to show the order and the output.
            clear(c, screen, Sub::All, [0.0, 1.0, 0.0]);
            Ok(())
        });
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        let plan = exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        ctx.queue.submit([encoder.finish()]);
        assert!(!dead_ran.get(), "a culled pass recorded");
        assert_eq!(plan.executed().count(), 2);
        let pixels = read_texture(&ctx, exec.texture("screen").unwrap()).unwrap();
        assert_eq!(&pixels[..4], &[0, 255, 0, 255], "frame {frame}");
        assert_eq!(exec.pooled(), 1, "frame {frame}: one transient texture, reused");
    }
}

/// Samples `cube` along -Y (the centre of face 3) into every pixel of
/// `target`: how a test reads what a kept cube holds on every backend (wgpu
/// 30's GL backend cannot copy out of a cube map).
fn show_face_3(
    ctx: &GpuContext,
    c: &mut PassContext<'_>,
    cube: lucent_graph::TextureId,
    target: lucent_graph::TextureId,
) {
    const WGSL: &str = "
@group(0) @binding(0) var cube: texture_cube<f32>;
@group(0) @binding(1) var nearest: sampler;
@vertex fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}
@fragment fn fs() -> @location(0) vec4<f32> {
    return textureSampleLevel(cube, nearest, vec3<f32>(0.0, -1.0, 0.0), 0.0);
}";
    let module = lucent_gpu::shader_module(ctx, "show face 3", WGSL).unwrap();
    let pipeline =
        lucent_gpu::fullscreen_pipeline(ctx, "show face 3", &module, None, "fs", TextureFormat::Rgba8Unorm, None)
            .unwrap();
    let sampler = c.device.create_sampler(&Default::default());
    let group = c.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(c.cube_view(cube).unwrap()),
            },
            wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&sampler) },
        ],
    });
    let view = c.view(target, Sub::All).unwrap().clone();
    let mut pass = c.encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    pass.set_pipeline(&pipeline);
    pass.set_bind_group(0, &group, &[]);
    pass.draw(0..3, 0..1);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_persistent_cube_is_drawn_once_and_kept() {
    let ctx = ctx();
    let mut exec = Executor::new();
    let faces_drawn = Cell::new(0);
    let colours =
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, 0.0, 1.0]];
    for (frame, key) in [(0, 1u64), (1, 1), (2, 1), (3, 2)] {
        let mut g = FrameGraph::new();
        let cube = g.persistent("cube", TextureDesc::cube(8, TextureFormat::Rgba8Unorm), key);
        let screen = g.output("screen", DESC);
        for face in 0..6u32 {
            let faces_drawn = &faces_drawn;
            g.pass(&format!("face {face}")).write(cube, Sub::Face(face), Access::Color).record(move |c| {
                faces_drawn.set(faces_drawn.get() + 1);
                clear(c, cube, Sub::Face(face), colours[face as usize]);
                Ok(())
            });
        }
        // Reading the whole cube needs every face; the pass shows face 3.
        let ctx_ref = &ctx;
        g.pass("show").read(cube, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color).record(move |c| {
            show_face_3(ctx_ref, c, cube, screen);
            Ok(())
        });
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        let before = faces_drawn.get();
        let plan = exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        ctx.queue.submit([encoder.finish()]);
        exec.submitted();
        let drawn = faces_drawn.get() - before;
        let expected = if frame == 0 || key == 2 { 6 } else { 0 };
        assert_eq!(drawn, expected, "frame {frame}: {drawn} face passes ran\n{plan}");
        let pixels = read_texture(&ctx, exec.texture("screen").unwrap()).unwrap();
        assert_eq!(&pixels[..4], &[255, 255, 0, 255], "frame {frame}: face 3 lost its content");
    }
}

/// The history claims a persistent texture's content only once its frame
/// was submitted: a frame whose encoder is dropped leaves the next frame to
/// draw it again, instead of skipping work that never reached the queue.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_history_is_committed_only_after_submission() {
    let ctx = ctx();
    let mut exec = Executor::new();
    let draws = Cell::new(0);
    let mut frame = |submit: bool| {
        let mut g = FrameGraph::new();
        let kept = g.persistent("kept", DESC, 7);
        let screen = g.output("screen", DESC);
        let draws = &draws;
        g.pass("draw kept").write(kept, Sub::All, Access::Color).record(move |c| {
            draws.set(draws.get() + 1);
            clear(c, kept, Sub::All, [0.0, 0.0, 1.0]);
            Ok(())
        });
        g.pass("show").read(kept, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color).record(move |c| {
            clear(c, screen, Sub::All, [0.0, 1.0, 0.0]);
            Ok(())
        });
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        if submit {
            ctx.queue.submit([encoder.finish()]);
            exec.submitted();
        }
    };
    frame(false); // dropped: nothing reached the queue
    frame(true); // so this one draws the texture again
    frame(true); // and this one keeps it
    assert_eq!(draws.get(), 2);
    assert_eq!(exec.history().key("kept"), Some(7));
}

/// A pass whose recording fails comes back as `GraphError::Pass` naming
/// the pass, with the recording's own error as its source, not a string.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_failing_pass_is_named_and_keeps_its_error() {
    #[derive(Debug, thiserror::Error)]
    #[error("the pipeline is missing")]
    struct Missing;
    let ctx = ctx();
    let mut exec = Executor::new();
    let mut g = FrameGraph::new();
    let screen = g.output("screen", DESC);
    g.pass("shade").write(screen, Sub::All, Access::Color).record(|_| Err(Missing.into()));
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    let e = exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap_err();
    assert_eq!(e.to_string(), "pass \"shade\" could not be recorded: the pipeline is missing");
    let source = std::error::Error::source(&e).expect("a source");
    assert!(source.downcast_ref::<Missing>().is_some(), "the source is not the pass's own error: {source:?}");
    assert!(matches!(e, lucent_graph::GraphError::Pass { ref pass, .. } if pass == "shade"));
}

/// A persistent buffer is filled only when its key changes and keeps its
/// content in between; a transient buffer between two copies comes from
/// the pool every frame; the output buffer holds the result each frame.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_buffers_are_kept_pooled_and_read_back() {
    let ctx = ctx();
    let mut exec = Executor::new();
    let fills = Cell::new(0);
    const SIZE: BufferDesc = BufferDesc::bytes(64);
    for (frame, key) in [(0, 1u64), (1, 1), (2, 2), (3, 2)] {
        let mut g = FrameGraph::new();
        let table = g.persistent_buffer("table", SIZE, key);
        let scratch = g.transient_buffer("scratch", SIZE);
        let result = g.output_buffer("result", SIZE);
        let fills = &fills;
        g.pass("fill").write_buffer(table, BufferAccess::CopyDst).record(move |pc| {
            fills.set(fills.get() + 1);
            let words: Vec<u32> = (0..16).map(|i| i * 10 + key as u32).collect();
            let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
            pc.queue.write_buffer(pc.buffer(table)?, 0, &bytes);
            Ok(())
        });
        copy_pass(&mut g, "to scratch", table, scratch);
        copy_pass(&mut g, "to result", scratch, result);
        let before = fills.get();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        let plan = exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        ctx.queue.submit([encoder.finish()]);
        exec.submitted();
        let expected_fills = if frame == 0 || frame == 2 { 1 } else { 0 };
        assert_eq!(fills.get() - before, expected_fills, "frame {frame}\n{plan}");
        let bytes = read_buffer(&ctx, exec.buffer("result").unwrap()).unwrap();
        let words: Vec<u32> = bytes.chunks_exact(4).map(|c| u32::from_le_bytes(c.try_into().unwrap())).collect();
        assert_eq!(words, (0..16).map(|i| i * 10 + key as u32).collect::<Vec<_>>(), "frame {frame}");
        assert_eq!(exec.pooled_buffers(), 1, "frame {frame}: one transient buffer, reused");
    }
}

/// A pass that copies all of buffer `from` into `to`.
fn copy_pass(g: &mut FrameGraph<'_>, name: &str, from: BufferId, to: BufferId) {
    g.pass(name).read_buffer(from, BufferAccess::CopySrc).write_buffer(to, BufferAccess::CopyDst).record(move |pc| {
        let (a, b) = (pc.buffer(from)?.clone(), pc.buffer(to)?.clone());
        pc.encoder.copy_buffer_to_buffer(&a, 0, &b, 0, a.size());
        Ok(())
    });
}

/// A transient can be read back after its frame: `last_texture` names the
/// texture it lived in, a side-effect pass reading it as a copy source
/// keeps it (and gives it the copy usage) to the frame's end, and a name
/// the run did not place has none.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_transient_is_read_back_after_its_frame() {
    let ctx = ctx();
    let mut exec = Executor::new();
    for (frame, rgb) in [(0, [1.0, 0.0, 0.0]), (1, [0.0, 0.0, 1.0])] {
        let mut g = FrameGraph::new();
        let image = g.transient("image", DESC);
        let later = g.transient("later", DESC);
        let unused = g.transient("unused", DESC);
        let screen = g.output("screen", DESC);
        g.pass("draw").write(image, Sub::All, Access::Color).record(move |c| {
            clear(c, image, Sub::All, rgb);
            Ok(())
        });
        g.pass("show").read(image, Sub::All, Access::Sampled).write(later, Sub::All, Access::Color).record(move |c| {
            clear(c, later, Sub::All, [0.0, 1.0, 0.0]);
            Ok(())
        });
        let last = g.transient("last", DESC);
        g.pass("again").read(later, Sub::All, Access::Sampled).write(last, Sub::All, Access::Color).record(move |c| {
            clear(c, last, Sub::All, [1.0, 1.0, 0.0]);
            Ok(())
        });
        g.pass("present").read(last, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
        g.pass("dead").write(unused, Sub::All, Access::Color);
        g.pass("read back").read(image, Sub::All, Access::CopySrc).side_effect();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        let plan = exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        ctx.queue.submit([encoder.finish()]);
        // "last", drawn after the image's last sampled read, would share its
        // texture (one of the same descriptor, free by then) but for the
        // read back, which keeps the image to the frame's end.
        let physical = |name: &str| plan.resources.iter().find(|r| r.name == name).unwrap().physical;
        assert_ne!(physical("image"), physical("last"), "{plan}");
        let pixels = read_texture(&ctx, exec.last_texture("image").unwrap()).unwrap();
        let expected = rgb.map(|c| (c * 255.0) as u8);
        assert_eq!(&pixels[..4], &[expected[0], expected[1], expected[2], 255], "frame {frame}");
        assert!(exec.last_texture("unused").is_none() && exec.last_texture("nothing").is_none());
    }
}

/// The pool drops what it held unused for `POOL_IDLE_RUNS` runs in a row
/// (a resized screen's old transients), and keeps what it used in between.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_pool_drops_what_it_no_longer_uses() {
    let ctx = ctx();
    let mut exec = Executor::new();
    let frame = |exec: &mut Executor, size: u32| {
        let desc = TextureDesc::d2(size, size, TextureFormat::Rgba8Unorm);
        let mut g = FrameGraph::new();
        let image = g.transient("image", desc);
        let scratch = g.transient_buffer("scratch", BufferDesc::bytes(4 * u64::from(size)));
        let screen = g.output("screen", desc);
        g.pass("draw").write(image, Sub::All, Access::Color).write_buffer(scratch, BufferAccess::CopyDst);
        g.pass("show").read(image, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        exec.run(g, &ctx.device, &ctx.queue, &mut encoder).unwrap();
        ctx.queue.submit([encoder.finish()]);
    };
    frame(&mut exec, 8);
    for run in 1..=lucent_graph::POOL_IDLE_RUNS {
        frame(&mut exec, 16);
        assert_eq!((exec.pooled(), exec.pooled_buffers()), (2, 2), "run {run}: the 8x8 ones are kept a while");
    }
    frame(&mut exec, 16);
    assert_eq!((exec.pooled(), exec.pooled_buffers()), (1, 1), "the 8x8 ones are dropped");
}
