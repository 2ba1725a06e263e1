//! The cost of shadow mapping in a frame: the `hwshadowmap` frame at
//! 1024x1024 with a 2048 map and 3x3 PCF (a frame that redraws the map: the
//! depth pass plus the shadowed eye pass) against the sum of a bare
//! depth-only pass at 2048 and a bare textured lit pass at 1024 over the
//! same scene (the `Textured` model, no shadow lookup), all timed by GPU
//! timestamps in the same rounds, round-robin.
//!
//! `cargo bench -p lucent-charts --bench shadow_frame` (ROUNDS=N to change
//! the 9 rounds).

use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, GpuTexture, PassTimer, RenderTarget};
use lucent_lecture::{Demo, HwShadowMap, knobs_for, render_image};
use lucent_light::Model;
use lucent_multipass::shadow::{DepthBias, ShadowPass};

const FRAME: u32 = 1024;
const MAP: u32 = 2048;

/// GPU milliseconds of `name` in one frame recorded by `record`.
fn timed<E: From<lucent_gpu::GpuError> + std::fmt::Debug>(
    ctx: &GpuContext,
    name: &'static str,
    record: impl FnOnce(&mut wgpu::CommandEncoder, &mut PassTimer) -> Result<(), E>,
) -> f64 {
    let frame = PassTimer::new(ctx, 4).time_frame(ctx, record).unwrap();
    frame.passes.into_iter().find(|(n, _)| *n == name).map(|(_, ms)| ms).expect("timestamp queries")
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let rounds: usize = std::env::var("ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(9);
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap();
    let sets = ["map_size=2048".to_string(), "filter=pcf3".to_string()];
    let knobs = knobs_for::<HwShadowMap>(&sets).unwrap();
    let mut scene = HwShadowMap::scene(&knobs.typed()).unwrap();
    scene.camera = HwShadowMap::initial_view().camera(1.0);
    let light = scene.shadow.unwrap().projector;
    let target = RenderTarget::new(&ctx, FRAME, FRAME).unwrap();
    let mut lit_scene = scene.clone();
    lit_scene.shadow = None;
    for o in &mut lit_scene.objects {
        o.model = Model::TEXTURED;
    }
    let mut lit = ForwardRenderer::new(&ctx, target.format());
    let lit_view = lit.prepare(&ctx, &lit_scene).unwrap();
    let mut depth = ShadowPass::new(&ctx);
    depth.prepare(&ctx, &scene, &light, DepthBias::POLYGON_OFFSET, false, None).unwrap();
    let map = GpuTexture::shadow_map(&ctx, "bench map", MAP, &[]);
    let (mut ratios, mut frames, mut bare) = (Vec::new(), Vec::new(), Vec::new());
    for round in 0..=rounds {
        // A fresh demo: its first frame draws the map, the next three reuse it.
        let (_, times, _) = render_image::<HwShadowMap>(&ctx, &knobs, (FRAME, FRAME), 4).unwrap();
        let frame = times.pass_median_ms("shadow map").unwrap() + times.pass_median_ms("eye").unwrap();
        let d = timed(&ctx, "depth", |e, t| depth.encode(&scene, &lit, e, &map.view, None, t.pass("depth")));
        let l =
            timed(&ctx, "lit", |e, t| lit.encode(&lit_view, e, &target.color_view, &target.depth_view, t.pass("lit")));
        if round == 0 {
            continue; // warm-up: pipelines and caches
        }
        eprintln!("round {round}: frame {frame:.2} ms, depth {d:.2} ms + lit {l:.2} ms");
        ratios.push(frame / (d + l));
        frames.push(frame);
        bare.push(d + l);
    }
    let range = |v: &[f64]| (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(0.0, f64::max));
    let (lo, hi) = range(&ratios);
    println!(
        "hwshadowmap 1024x1024, map 2048, pcf3 on {}: frame {:.2} ms, bare depth + lit {:.2} ms, ratio median {:.3} (range {lo:.3} to {hi:.3} over {rounds} rounds)",
        ctx.describe(),
        median(&mut frames),
        median(&mut bare),
        median(&mut ratios.clone()),
    );
}
