//! The frame counter (`GpuContext::count_operations`): exact totals past
//! 32 bits, one count per shaded fragment (none for a hidden one), and
//! pictures unchanged by counting.

use lucent_gpu::{AdapterRequest, ForwardRenderer, FrameOps, GpuContext, RenderTarget, bind, counted_wgsl, wgpu};
use lucent_scene::glam::{Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene};

fn ctx() -> GpuContext {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"))
}

/// Each invocation runs `LOOP` iterations of a `vec4` multiply-add.
const LOOPING: &str = "
@group(0) @binding(0) var<storage, read_write> sink: array<vec4<f32>>;
@compute @workgroup_size(64)
fn cs(@builtin(global_invocation_id) id: vec3<u32>) {
    var acc = vec4<f32>(f32(id.x));
    for (var i = 0u; i < 4096u; i++) {
        acc = acc * 0.5 + vec4<f32>(1.0);
    }
    if id.x == 0u { sink[0] = acc; }
}";

/// Runs the counted `LOOPING` over `workgroups` groups of 64 and returns the totals.
fn run_looping(ctx: &GpuContext, workgroups: u32) -> FrameOps {
    let source = counted_wgsl(LOOPING, 1).unwrap_or_else(|e| panic!("{e}"));
    let module = lucent_gpu::shader_module(ctx, "counted loop", &source).unwrap_or_else(|e| panic!("{e}"));
    let pipeline = ctx.device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("counted loop"),
        layout: None,
        module: &module,
        entry_point: Some("cs"),
        compilation_options: Default::default(),
        cache: None,
    });
    let storage = |size: u64, usage: wgpu::BufferUsages| {
        ctx.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size,
            usage: wgpu::BufferUsages::STORAGE | usage,
            mapped_at_creation: false,
        })
    };
    let sink = storage(16, wgpu::BufferUsages::empty());
    let totals = storage(24, wgpu::BufferUsages::COPY_SRC);
    let group = |index: u32, buffer: &wgpu::Buffer| {
        bind::group(&ctx.device, "counted loop", &pipeline.get_bind_group_layout(index), &[buffer.as_entire_binding()])
    };
    let (sink_group, totals_group) = (group(0, &sink), group(1, &totals));
    let mut encoder = ctx.device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &sink_group, &[]);
        pass.set_bind_group(1, &totals_group, &[]);
        pass.dispatch_workgroups(workgroups, 1, 1);
    }
    ctx.queue.submit([encoder.finish()]);
    let bytes = lucent_gpu::read_buffer(ctx, &totals).unwrap_or_else(|e| panic!("{e}"));
    let word = |i: usize| u64::from(u32::from_le_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap()));
    FrameOps { invocations: word(0) | word(1) << 32, alu: word(2) | word(3) << 32, fetches: word(4) | word(5) << 32 }
}

/// One workgroup gives the count per invocation; 2048 give 131072
/// invocations, whose arithmetic (over 5e9 operations) passes 2^32, and
/// the total must still be exactly the product: the carry works.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_totals_are_exact_past_32_bits() {
    let ctx = ctx();
    let one = run_looping(&ctx, 1);
    assert_eq!(one.invocations, 64);
    let per = one.alu / 64;
    assert_eq!(per * 64, one.alu, "every invocation runs the same loop");
    // The loop's vec4 multiply and add (8) and its compare and increment,
    // 4096 times.
    assert!(per >= 4096 * 10, "{per} operations per invocation");
    let many = run_looping(&ctx, 2048);
    assert_eq!(many.invocations, 2048 * 64);
    assert!(many.alu > u64::from(u32::MAX), "the test must pass 32 bits: {}", many.alu);
    assert_eq!(many.alu, per * 2048 * 64);
    assert_eq!(many.fetches, 0);
}

/// Two full-view quads, one behind the other, drawn in `order` by the
/// forward renderer into `size`; returns the totals and the picture.
fn quads(ctx: &GpuContext, near_first: bool, size: (u32, u32)) -> (FrameOps, Vec<u8>) {
    let scene = quad_scene(near_first, size);
    let target = RenderTarget::new(ctx, size.0, size.1).unwrap_or_else(|e| panic!("{e}"));
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    renderer.render(ctx, &scene, &target).unwrap_or_else(|e| panic!("{e}"));
    let image = lucent_gpu::read_texture(ctx, &target.color).unwrap_or_else(|e| panic!("{e}"));
    let ops = ctx.take_frame_ops().unwrap_or_default();
    (ops, image)
}

/// The two quads of [`quads`], the near one first or last.
fn quad_scene(near_first: bool, size: (u32, u32)) -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, size.0 as f32 / size.1 as f32));
    let plane = scene.add_mesh(Mesh::plane(100.0, 100.0, 1));
    let facing = |z: f32| Mat4::from_translation(Vec3::new(0.0, 0.0, z)) * Mat4::from_rotation_x(90f32.to_radians());
    let (near, far) = (facing(0.5), facing(0.0));
    for transform in if near_first { [near, far] } else { [far, near] } {
        let mut object = Object::new(plane);
        object.transform = transform;
        scene.objects.push(object);
    }
    scene
}

/// Work is counted to the pass the timer last handed timestamps to: two
/// passes in one submission keep their own totals, and their sum is the
/// frame's.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_each_timed_pass_keeps_its_own_totals() {
    let counting = ctx().count_operations();
    let size = (32, 24);
    let pixels = u64::from(size.0 * size.1);
    let target = RenderTarget::new(&counting, size.0, size.1).unwrap_or_else(|e| panic!("{e}"));
    let mut timer = lucent_gpu::PassTimer::new(&counting, 4);
    let scenes = [quad_scene(true, size), quad_scene(false, size)];
    let mut renderers: Vec<ForwardRenderer> =
        scenes.iter().map(|_| ForwardRenderer::new(&counting, target.format())).collect();
    counting.take_pass_ops().unwrap();
    let mut encoder = counting.device.create_command_encoder(&Default::default());
    for ((renderer, scene), name) in renderers.iter_mut().zip(&scenes).zip(["front first", "back first"]) {
        let view = renderer.prepare(&counting, scene).unwrap_or_else(|e| panic!("{e}"));
        renderer.encode(&view, &mut encoder, &target.color_view, &target.depth_view, timer.pass(name)).unwrap();
    }
    timer.resolve(&mut encoder);
    counting.queue.submit([encoder.finish()]);
    let passes = counting.take_pass_ops().unwrap_or_else(|e| panic!("{e}"));
    let invocations: Vec<(&str, u64)> = passes.iter().map(|(n, o)| (*n, o.invocations)).collect();
    assert_eq!(invocations, [("front first", pixels), ("back first", 2 * pixels)]);
    assert_eq!(counting.take_frame_ops().unwrap(), FrameOps::default(), "taken, the totals start from zero");
}

/// Each visible fragment is shaded once; a fragment behind an earlier one
/// is not shaded at all (as on a GPU with early depth testing), one in
/// front of an earlier one is (overdraw), and the picture is the one an
/// uncounted context draws.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_frame_counts_each_shaded_fragment_and_no_hidden_one() {
    let size = (64, 48);
    let pixels = u64::from(size.0 * size.1);
    let counting = ctx().count_operations();
    counting.take_frame_ops().expect("a counting context reads its totals");
    let (front_first, counted_image) = quads(&counting, true, size);
    assert_eq!(front_first.invocations, pixels, "{front_first:?}");
    assert!(front_first.alu >= 10 * pixels, "a lit fragment does some arithmetic: {front_first:?}");
    let (back_first, _) = quads(&counting, false, size);
    assert_eq!(back_first.invocations, 2 * pixels, "{back_first:?}");
    assert_eq!(back_first.alu, 2 * front_first.alu, "the same shading, twice per pixel");
    let plain = ctx();
    let (_, plain_image) = quads(&plain, true, size);
    assert_eq!(counted_image, plain_image, "counting changed the picture");
    let e = plain.take_frame_ops().unwrap_err().to_string();
    assert!(e.contains("count_operations"), "{e}");
}

/// The bare twin of a frame executes what the frame was counted to: the
/// same invocations (up to the last partial row), and per invocation the
/// same arithmetic within one loop trip and the same fetches.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_bare_frame_executes_the_counted_work() {
    let counting = ctx().count_operations();
    let size = (40, 30);
    let pixels = u64::from(size.0 * size.1);
    // 2.5 screens of fragments doing 523 operations and 3 fetches each.
    let invocations = 5 * pixels / 2;
    let frame = FrameOps { invocations, alu: 523 * invocations, fetches: 3 * invocations };
    let bare = lucent_gpu::BareFrame::new(&counting, &frame, size).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(bare.work(), lucent_gpu::bare_work(&frame));
    counting.take_frame_ops().unwrap();
    let mut encoder = counting.device.create_command_encoder(&Default::default());
    bare.encode(&mut encoder, &mut lucent_gpu::PassTimer::new(&counting, 8), "bare");
    counting.queue.submit([encoder.finish()]);
    let done = counting.take_frame_ops().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(done.invocations, invocations, "2.5 screens are two passes and half a screen of rows");
    let per = |total: u64| total as f64 / done.invocations as f64;
    assert!((per(done.alu) - 523.0).abs() <= lucent_gpu::BARE_ALU_PER_ITERATION as f64 / 2.0, "{done:?}");
    assert_eq!(per(done.fetches), 3.0, "{done:?}");
}
