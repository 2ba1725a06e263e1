//! The GPU's `diffuse` scene against lucent-reference's ray-traced one:
//! both shade with lucent-light's diffuse model, and nothing in the scene is
//! approximate, so the images must agree.

use lucent_demos::{Demo, Diffuse, knobs_for, render_image};
use lucent_eval::flip;
use lucent_gpu::{AdapterRequest, GpuContext};
use lucent_reference::{RenderSettings, Uniform, glam::DVec3, render};

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_diffuse_matches_the_ray_traced_reference() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap())
        .unwrap_or_else(|e| panic!("needs a GPU adapter: {e}"));
    for sets in [vec![], vec!["light=directional".to_string(), "lights=4".to_string(), "ambient=0.1".to_string()]] {
        let knobs = knobs_for::<Diffuse>(&sets).unwrap();
        let (gpu, _, _) = render_image::<Diffuse>(&ctx, &knobs, (256, 256), 1).unwrap();
        let mut scene = Diffuse::scene(&knobs.typed()).unwrap();
        scene.camera = Diffuse::initial_view().camera(1.0);
        // The forward pass has no shadows; the reference is asked for the
        // same light transport.
        let settings = RenderSettings { shadows: false, ..RenderSettings::new(256, 256) };
        let reference = render(&scene, &settings, &Uniform(DVec3::ZERO)).unwrap().to_srgb8();
        let s = flip(&reference, &gpu).unwrap().stats;
        eprintln!("{sets:?}: FLIP mean {:.4}, p99 {:.4}", s.mean, s.p99);
        assert!(s.mean < 0.02, "{sets:?}: GPU and reference differ, FLIP mean {:.4} (p99 {:.4})", s.mean, s.p99);
    }
}
