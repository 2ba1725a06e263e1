//! The overlay without a window: its widgets leave every knob as it is
//! until someone moves one (CPU only), and its picture is a golden image
//! (egui's predictable rendering, the same on every backend).
#![cfg(feature = "window")]

mod common;

use lucent_demos::overlay::{Action, Overlay, OverlayView, style};
use lucent_demos::{Demo, Knobs, PassStatus, PlannedPass, knobs_for};
use lucent_eval::{RecentFrames, Tolerance};
use std::time::Duration;

fn view<'a>(demo: &'static str, recent: &'a RecentFrames, passes: &'a [PlannedPass]) -> OverlayView<'a> {
    OverlayView {
        demo,
        adapter: "Vulkan: llvmpipe (a fixed name for the picture)",
        recent,
        passes,
        auto: Some(false),
        messages: &[],
        shaders: "WGSL: 3 of the demo's files watched; save an edit to see it",
        truth: Some(lucent_demos::overlay::TruthView {
            on: false,
            name: "",
            gpu_view: "",
            progress: "",
            stats: None,
            images: None,
            size: [1.0, 1.0],
        }),
    }
}

/// A frame's input at `time` seconds (a second apart, egui's fade-in of a
/// new window is over by the next frame).
fn input(size: (f32, f32), time: f64) -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(size.0, size.1))),
        time: Some(time),
        ..Default::default()
    }
}

/// Three passes of egui over every demo's knobs, as the window's first
/// frames run it: no widget may call itself changed (egui's slider once
/// rounded a default that was off its step, a knob nobody touched).
fn untouched<D: Demo>() {
    let egui = egui::Context::default();
    style(&egui);
    let mut knobs: Knobs = knobs_for::<D>(&[]).unwrap();
    let before = knobs.clone();
    let mut overlay = Overlay::new(&knobs, true);
    let recent = RecentFrames::new(8);
    for frame in 0..3 {
        let mut actions = Vec::new();
        let out = egui.run_ui(input((900.0, 2000.0), frame as f64), |ui| {
            actions = overlay.show(ui.ctx(), &view(D::NAME, &recent, &[]), &mut knobs)
        });
        // No painter here: the textures are dropped knowingly.
        let mut out = out;
        out.textures_delta.clear();
        assert!(!actions.contains(&Action::KnobsChanged), "{}: a widget changed a knob by being drawn", D::NAME);
    }
    assert_eq!(knobs, before, "{}: the knobs are as they were", D::NAME);
    assert!(knobs.assignments().is_empty(), "{}: nothing set: {:?}", D::NAME, knobs.assignments());
}

#[test]
fn no_widget_changes_a_knob_by_being_drawn() {
    use lucent_demos::*;
    untouched::<Diffuse>();
    untouched::<Shiny>();
    untouched::<MaterialChart>();
    untouched::<HlslAnis>();
    untouched::<SeparateSpecular>();
    untouched::<GlslThinFilm>();
    untouched::<TextureDemo>();
    untouched::<NormalMap>();
    untouched::<PbufferToTexture>();
    untouched::<EnvMap>();
    untouched::<Fresnel>();
    untouched::<GlslDispersion>();
    untouched::<Reflection>();
    untouched::<ProjectorDemo>();
    untouched::<HwShadowMap>();
    untouched::<DepthOfFieldDemo>();
    untouched::<DynamicAo>();
}

/// The overlay of `hwshadowmap` with figures fixed for the picture, drawn
/// into an offscreen target over a grey frame.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn the_overlay_looks_as_it_did() {
    use lucent_gpu::{PassTimer, RenderTarget, wgpu};
    let ctx = common::ctx();
    let (w, h) = (420, 800);
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let target = RenderTarget::with_format(ctx, w, h, format).unwrap();
    let mut painter = lucent_demos::gui::Painter::new(ctx, format);
    let egui = egui::Context::default();
    style(&egui);
    let mut knobs = knobs_for::<lucent_demos::HwShadowMap>(&["filter=pcf5".into()]).unwrap();
    let mut overlay = Overlay::new(&knobs, true);
    let mut recent = RecentFrames::new(32);
    for i in 0..20 {
        let eye = 4.0 + (i % 5) as f64 * 0.1;
        recent.push(Duration::from_micros(6_000 + i * 50), &[("eye", eye), ("overlay", 0.8)]);
        let recording = 0.7 + (i % 4) as f64 * 0.05;
        recent.push_cpu(&[("frame recording (CPU)", recording), ("prepare (CPU)", 0.5), ("frame graph (CPU)", 0.15)]);
    }
    let passes = [
        PlannedPass { name: "shadow map".into(), status: PassStatus::UpToDate },
        PlannedPass { name: "eye".into(), status: PassStatus::Run },
        PlannedPass { name: "overlay".into(), status: PassStatus::Run },
    ];
    // Three passes, a second apart, as egui lays a new window out and
    // fades it in over its first frames; the last is drawn over a grey frame.
    let mut timer = PassTimer::new(ctx, 2);
    for pass in 0..3 {
        let out = egui.run_ui(input((w as f32, h as f32), pass as f64), |ui| {
            overlay.show(ui.ctx(), &view("hwshadowmap", &recent, &passes), &mut knobs);
        });
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        if pass == 2 {
            let grey = wgpu::LoadOp::Clear(wgpu::Color { r: 0.3, g: 0.3, b: 0.3, a: 1.0 });
            drop(lucent_gpu::begin_pass(&mut encoder, "frame", &target.color_view, grey, None));
        }
        let paint = lucent_demos::gui::PaintTarget { view: &target.color_view, size: (w, h) };
        painter.paint(ctx, &egui, out, &mut encoder, paint, &mut timer);
        ctx.queue.submit([encoder.finish()]);
    }
    let mut image = lucent_gpu::read_texture_rgba8(ctx, &target.color).unwrap();
    // Opaque, as on a screen (egui's blending leaves alpha below one).
    image.pixels_mut().for_each(|p| p[3] = 255);
    common::check("overlay-hwshadowmap", &image, Tolerance::default());
}
