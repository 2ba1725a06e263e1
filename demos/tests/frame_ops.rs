//! What a demo's frame executes, counted (`lucent_demos::frame_ops`): the
//! charts' cost that does not depend on the machine's load follows the
//! knobs the way the work does.

use lucent_demos::{
    Demo, DepthOfFieldDemo, Diffuse, DynamicAo, HwShadowMap, Reflection, TextureDemo, frame_ops, knobs_for,
};
use lucent_eval::Ops;
use lucent_gpu::{AdapterRequest, GpuContext};
use std::sync::{Mutex, OnceLock};

/// One counting context, one frame at a time: its totals are shared by
/// everything drawn on it, and the tests run on several threads.
fn counting() -> std::sync::MutexGuard<'static, GpuContext> {
    static CTX: OnceLock<Mutex<GpuContext>> = OnceLock::new();
    let ctx = CTX.get_or_init(|| {
        let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
        Mutex::new(GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}")).count_operations())
    });
    ctx.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

const SIZE: u32 = 128;

fn ops<D: Demo>(sets: &[&str], frame: u32) -> Ops {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap_or_else(|e| panic!("{e}"));
    let ops = frame_ops::<D>(&counting(), &knobs, (SIZE, SIZE), frame).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{} {sets:?} frame {frame}: {ops:?}", D::NAME);
    ops
}

fn invocations(o: &Ops) -> f64 {
    o.invocations.expect("a frame's count has invocations")
}

/// The gather's loop runs once per tap: each tap adds the same arithmetic
/// and one fetch, whatever the count, and the passes shade the same pixels.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_each_gather_tap_costs_the_same() {
    let [a, b, c] = [16, 48, 128].map(|n| ops::<DepthOfFieldDemo>(&["method=gather", &format!("samples={n}")], 2));
    let (per_tap, per_tap_more) = ((b.alu - a.alu) / 32.0, (c.alu - b.alu) / 80.0);
    assert!(per_tap > 10.0, "a tap does arithmetic: {per_tap}");
    assert!((per_tap - per_tap_more).abs() < 1e-6 * per_tap, "{per_tap} vs {per_tap_more} per tap");
    assert_eq!((b.fetches - a.fetches, c.fetches - b.fetches), (32.0, 80.0));
    assert_eq!(invocations(&a), invocations(&c));
}

/// Every texel of the six faces is shaded at least once (the room closes
/// around the mirror) and seldom twice, so doubling the face size adds at
/// least its texels; a scene without a mirror shades no face at all.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_cube_capture_costs_its_faces_texels() {
    let cube = |face: u32| ops::<Reflection>(&[&format!("face_size={face}"), "update=every-frame", "animate=false"], 2);
    let (small, large) = (cube(128), cube(256));
    let texels = 6.0 * f64::from(256 * 256 - 128 * 128) / f64::from(SIZE * SIZE);
    let added = invocations(&large) - invocations(&small);
    assert!(added >= texels && added <= 1.5 * texels, "{added} invocations per pixel added for {texels} texels");
    let none = ops::<Reflection>(&["mirror=none", "update=every-frame", "animate=false"], 2);
    let faces_of_small = 6.0 * f64::from(128 * 128) / f64::from(SIZE * SIZE);
    assert!(invocations(&small) - invocations(&none) >= faces_of_small, "{small:?} vs {none:?}");
    assert!(invocations(&none) < 1.5, "the main pass alone: {none:?}");
}

/// The frame that draws the shadow map counts the map's fragments, four
/// times as many at twice the size; the next frame keeps the map and
/// counts only the eye pass, the same at every map size.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_kept_shadow_map_costs_only_the_frame_that_draws_it() {
    let [first_512, first_1024] = [512, 1024].map(|m| ops::<HwShadowMap>(&[&format!("map_size={m}")], 1));
    let [next_512, next_1024] = [512, 1024].map(|m| ops::<HwShadowMap>(&[&format!("map_size={m}")], 2));
    assert_eq!(next_512, next_1024, "a kept map costs nothing whatever its size");
    assert_eq!(
        (first_512.alu, first_512.fetches),
        (next_512.alu, next_512.fetches),
        "a depth-only map does no arithmetic"
    );
    let map = |first: &Ops| invocations(first) - invocations(&next_512);
    let ratio = map(&first_1024) / map(&first_512);
    assert!((ratio - 4.0).abs() < 0.04, "map fragments at 1024 over 512: {ratio}");
}

/// A context that does not count says how to make one that does.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_plain_context_counts_nothing_and_says_so() {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    let plain = GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    let knobs = knobs_for::<HwShadowMap>(&[]).unwrap();
    let e = frame_ops::<HwShadowMap>(&plain, &knobs, (SIZE, SIZE), 1).unwrap_err().to_string();
    assert!(e.contains("count_operations"), "{e}");
}

/// Every demo a chart counts can be counted in each of its methods: every
/// pipeline it builds takes the counter (a pipeline over the device's
/// limits with it would fail here, not in a chart run).
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_every_charted_method_can_be_counted() {
    let positive = |o: Ops| assert!(invocations(&o) > 0.0 && o.alu > 0.0, "{o:?}");
    for method in ["disc", "gtao"] {
        positive(ops::<DynamicAo>(&[&format!("method={method}"), "animate=false"], 2));
    }
    positive(ops::<DynamicAo>(&["method=disc", "ao_at=vertex", "animate=false"], 2));
    for method in ["original", "gather", "accumulation"] {
        positive(ops::<DepthOfFieldDemo>(&[&format!("method={method}"), "samples=4"], 2));
    }
    for filter in ["none", "hardware", "pcf3", "pcss", "vsm"] {
        positive(ops::<HwShadowMap>(&[&format!("filter={filter}")], 1));
    }
    positive(ops::<TextureDemo>(&["filter=linear", "mipmaps=on"], 2));
    positive(ops::<Diffuse>(&[], 2));
}
