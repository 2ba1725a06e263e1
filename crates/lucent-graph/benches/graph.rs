//! CPU cost of a 16-pass frame: build the graph and compile the plan (what
//! every frame pays before any GPU work), and, when a GPU adapter exists,
//! the executor's run as well: textures from the pool, views, and each pass
//! recording an empty render pass on its target. Nothing is submitted, so
//! no GPU work is included. Medians of many frames.
//!
//! `cargo bench -p lucent-graph --bench graph` (or `cargo test --bench graph`
//! for the dev profile).

use lucent_gpu::wgpu;
use lucent_graph::wgpu_types::TextureFormat;
use lucent_graph::{Access, Executor, FrameGraph, GraphError, History, PassContext, Sub, TextureDesc, TextureId};
use std::time::Instant;

const COLOR: TextureDesc = TextureDesc::d2(512, 512, TextureFormat::Rgba8Unorm);

/// One pass: its reads, its writes, and (with `record`) an empty render
/// pass on its first write, as a real pass would begin one.
fn pass(
    g: &mut FrameGraph<'static>,
    name: &str,
    reads: &[TextureId],
    writes: &[(TextureId, Sub, Access)],
    record: bool,
) {
    let mut b = g.pass(name);
    for &r in reads {
        b = b.read(r, Sub::All, Access::Sampled);
    }
    for &(w, sub, access) in writes {
        b = b.write(w, sub, access);
    }
    if record {
        let (target, sub, access) = writes[0];
        b.record(move |pc| Ok(begin(pc, target, sub, access)?));
    }
}

fn begin(pc: &mut PassContext<'_>, target: TextureId, sub: Sub, access: Access) -> Result<(), GraphError> {
    let view = pc.view(target, sub)?.clone();
    let color = (access == Access::Color).then_some(wgpu::RenderPassColorAttachment {
        view: &view,
        depth_slice: None,
        resolve_target: None,
        ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
    });
    let depth = (access == Access::Depth).then_some(wgpu::RenderPassDepthStencilAttachment {
        view: &view,
        depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
        stencil_ops: None,
    });
    pc.encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: None,
        color_attachments: &[color],
        depth_stencil_attachment: depth,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    Ok(())
}

fn build(key: u64, record: bool) -> FrameGraph<'static> {
    let mut g = FrameGraph::new();
    let cube = g.persistent("reflection cube", TextureDesc::cube(256, TextureFormat::Rgba8Unorm), key);
    let cube_depth = g.transient("cube depth", TextureDesc::d2(256, 256, TextureFormat::Depth32Float));
    let shadow = g.transient("shadow map", TextureDesc::d2(1024, 1024, TextureFormat::Depth32Float));
    let depth = g.transient("depth", TextureDesc::d2(512, 512, TextureFormat::Depth32Float));
    let hdr = g.transient("scene colour", COLOR);
    let bright = g.transient("bright", COLOR);
    let blur_a = g.transient("blur a", COLOR);
    let blur_b = g.transient("blur b", COLOR);
    let ao = g.transient("ao", COLOR);
    let screen = g.output("screen", COLOR);
    let (c, d) = (Access::Color, Access::Depth);
    pass(&mut g, "shadow", &[], &[(shadow, Sub::All, d)], record);
    for face in 0..6 {
        pass(
            &mut g,
            &format!("cube face {face}"),
            &[shadow],
            &[(cube, Sub::Face(face), c), (cube_depth, Sub::All, d)],
            record,
        );
    }
    pass(&mut g, "depth prepass", &[], &[(depth, Sub::All, d)], record);
    pass(&mut g, "ao", &[depth], &[(ao, Sub::All, c)], record);
    pass(&mut g, "main", &[shadow, cube, ao], &[(hdr, Sub::All, c)], record);
    pass(&mut g, "bright", &[hdr], &[(bright, Sub::All, c)], record);
    pass(&mut g, "blur h", &[bright], &[(blur_a, Sub::All, c)], record);
    pass(&mut g, "blur v", &[blur_a], &[(blur_b, Sub::All, c)], record);
    pass(&mut g, "composite", &[hdr, blur_b], &[(screen, Sub::All, c)], record);
    g
}

fn report(label: &str, mut times: Vec<f64>) {
    times.sort_by(f64::total_cmp);
    println!(
        "16-pass frame, {label}: median {:.1} us (p10 {:.1}, p90 {:.1}) over {} frames",
        times[times.len() / 2],
        times[times.len() / 10],
        times[times.len() * 9 / 10],
        times.len()
    );
}

fn main() {
    let mut kept = History::default();
    build(1, false).compile(&History::default()).unwrap().commit(&mut kept);
    for (label, history) in
        [("build + compile, cube stale", History::default()), ("build + compile, cube up to date", kept)]
    {
        let times = (0..2000)
            .map(|_| {
                let t = Instant::now();
                let plan = build(1, false).compile(&history).unwrap();
                std::hint::black_box(&plan);
                t.elapsed().as_secs_f64() * 1e6
            })
            .collect();
        report(label, times);
    }
    let Ok(ctx) = lucent_gpu::AdapterRequest::from_env().and_then(|r| lucent_gpu::GpuContext::headless(&r)) else {
        println!("no GPU adapter: the executor's recording is not measured");
        return;
    };
    let mut executor = Executor::new();
    // Every frame redraws the cube (a new key), so all 16 passes record.
    let times = (0..500u64)
        .map(|frame| {
            let mut encoder = ctx.device.create_command_encoder(&Default::default());
            let t = Instant::now();
            let plan = executor.run(build(frame, true), &ctx.device, &ctx.queue, &mut encoder).unwrap();
            let us = t.elapsed().as_secs_f64() * 1e6;
            std::hint::black_box((plan, encoder.finish()));
            us
        })
        .skip(10)
        .collect();
    report(&format!("build + compile + record on {}", ctx.describe()), times);
}
