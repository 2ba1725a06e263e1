//! Multipass demos through lucent-graph: what is redrawn, and when.

use lucent_demos::{Demo, Frame, HwShadowMap, PbufferToTexture, Reflection, knobs_for};
use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, PassTimer, RenderTarget, wgpu};
use lucent_scene::Camera;

fn frames<D: Demo>(ctx: &GpuContext, sets: &[&str], n: usize) -> D {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let knobs = knobs_for::<D>(&sets).unwrap();
    let target = RenderTarget::new(ctx, 64, 64).unwrap();
    let mut demo = D::new(ctx, target.format(), &knobs).unwrap();
    let frame = target.frame(1);
    let mut timer = PassTimer::new(ctx, 16);
    for _ in 0..n {
        timer.begin_frame();
        let mut encoder = ctx.device.create_command_encoder(&Default::default());
        demo.render(
            &D::initial_view().camera(1.0),
            Frame { ctx, target: &frame, encoder: &mut encoder, timer: &mut timer },
        )
        .unwrap();
        timer.resolve(&mut encoder);
        ctx.queue.submit([encoder.finish()]);
        demo.submitted();
    }
    demo
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_offscreen_image_is_drawn_only_when_it_changes() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    assert_eq!(frames::<PbufferToTexture>(&ctx, &["animate=false"], 5).frame.offscreen_draws, 1);
    assert_eq!(frames::<PbufferToTexture>(&ctx, &["animate=true"], 5).frame.offscreen_draws, 5);
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_cube_faces_are_redrawn_by_the_update_policy() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let runs = |sets: &[&str]| frames::<Reflection>(&ctx, sets, 8).frame.face_passes;
    // Nothing moves: six faces on the first frame, none after.
    assert_eq!(runs(&["update=on-change", "animate=false", "face_size=16"]), [6, 0, 0, 0, 0, 0, 0, 0]);
    // The room moves but the policy says every 4th frame.
    assert_eq!(runs(&["update=every-n", "update_every=4", "face_size=16"]), [6, 0, 0, 0, 6, 0, 0, 0]);
    assert_eq!(runs(&["update=every-frame", "face_size=16"]), [6; 8]);
    // On change while the room moves: every frame.
    assert_eq!(runs(&["update=on-change", "animate=true", "face_size=16"]), [6; 8]);
}

/// The wall colour a face's texel is closest to in hue (brightness divided out).
fn nearest_wall(rgb: [u8; 3]) -> usize {
    let hue = |c: [f64; 3]| {
        let s = c[0] + c[1] + c[2];
        [c[0] / s, c[1] / s, c[2] / s]
    };
    let srgb_to_linear = |v: u8| {
        let c = f64::from(v) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    let h = hue(rgb.map(srgb_to_linear));
    let dist = |w: [f64; 3]| {
        let w = hue(w);
        (0..3).map(|i| (w[i] - h[i]).powi(2)).sum::<f64>()
    };
    (0..6).min_by(|&a, &b| dist(lucent_demos::WALL_COLORS[a]).total_cmp(&dist(lucent_demos::WALL_COLORS[b]))).unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_six_face_cameras_land_on_the_right_faces() {
    // The empty room has a distinct colour on each axis; each face camera
    // must see, over its whole face, the wall of its own axis, as
    // lucent-texture's face table (and lucent-scene's cube_face test) says.
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let mut room = Reflection::room(0.0);
    room.objects.truncate(6);
    // A white marker up and to the +z side of +X: the +X face must show it
    // in its top-left quarter (s grows along -z, t along -y), not mirrored.
    let marker = room.add_mesh(lucent_scene::Mesh::sphere(0.35, 16, 8));
    room.objects.push(lucent_scene::Object {
        mesh: marker,
        transform: glam::Mat4::from_translation(glam::Vec3::new(3.0, 1.5, 1.5)),
        model: lucent_light::Model::DIFFUSE,
        material: lucent_light::Material::matte(glam::DVec3::ONE),
        surface: lucent_scene::Surface::Lit,
    });
    let size = 16;
    for face in 0..6 {
        let target = RenderTarget::with_format(&ctx, size, size, wgpu::TextureFormat::Rgba8UnormSrgb).unwrap();
        // From the centre of the cubic room every direction of a face meets
        // that face's wall first.
        room.camera = Camera::cube_face(glam::Vec3::ZERO, face, 0.05, 20.0);
        let image = ForwardRenderer::new(&ctx, target.format()).render_to_image(&ctx, &room, &target).unwrap();
        if face == 0 {
            let (m, other) = (image.get_pixel(4, 4), image.get_pixel(11, 4));
            let grey = |p: &image::Rgba<u8>| p[0].abs_diff(p[2]) < 40 && p[1].abs_diff(p[2]) < 40 && p[0] > 120;
            assert!(grey(m), "+X face: the marker should be at texel (4, 4), found {m:?}");
            assert!(!grey(other), "+X face: the marker appears mirrored at (11, 4): {other:?}");
        }
        for (x, y) in [(0, 0), (size - 1, 0), (0, size - 1), (size - 1, size - 1), (size / 2, size / 2)] {
            let p = image.get_pixel(x, y);
            assert_eq!(nearest_wall([p[0], p[1], p[2]]), face, "face {face}, texel ({x}, {y}) shows {p:?}");
        }
    }
}

/// A plan as text with the persistent keys (hashes of float state, which
/// may differ in the last bit between CPUs) left out.
fn plan_text(plan: &lucent_graph::Plan) -> String {
    plan.to_string()
        .lines()
        .map(|l| match l.find("persistent key 0x") {
            Some(at) => {
                let end = l[at + 17..].find(' ').map_or(l.len(), |e| at + 17 + e);
                format!("{}persistent key [hash]{}", &l[..at], &l[end..])
            }
            None => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// What the scene does not need is not built: without the mirror nothing
/// reads the cube map, so its six face passes are culled; the plans with
/// and without it are snapshots.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_scene_without_a_mirror_builds_no_cube_capture() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let with = frames::<Reflection>(&ctx, &["face_size=16"], 1);
    let without = frames::<Reflection>(&ctx, &["face_size=16", "mirror=none"], 1);
    assert_eq!((with.frame.face_passes.as_slice(), without.frame.face_passes.as_slice()), (&[6][..], &[0][..]));
    insta::assert_snapshot!("reflection_with_mirror", plan_text(with.frame.last_plan.as_ref().unwrap()));
    insta::assert_snapshot!("reflection_without_mirror", plan_text(without.frame.last_plan.as_ref().unwrap()));
}

/// A floor on its own can shadow nothing: no shadow-map pass is declared,
/// and the image is the unshadowed one.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_scene_without_casters_builds_no_shadow_pass() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let with = frames::<HwShadowMap>(&ctx, &["map_size=256"], 1);
    let without = frames::<HwShadowMap>(&ctx, &["map_size=256", "casters=none"], 1);
    assert_eq!((with.frame.map_draws, without.frame.map_draws), (1, 0));
    insta::assert_snapshot!("hwshadowmap_with_casters", plan_text(with.frame.last_plan.as_ref().unwrap()));
    insta::assert_snapshot!("hwshadowmap_without_casters", plan_text(without.frame.last_plan.as_ref().unwrap()));
    // Without the pass the floor is lit as if shadows were off: the same
    // image as the camera view, which never shadows.
    let image = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let knobs = knobs_for::<HwShadowMap>(&sets).unwrap();
        lucent_demos::render_image::<HwShadowMap>(&ctx, &knobs, (64, 64), 1).unwrap().0
    };
    let shadowed = image(&["map_size=256", "casters=none"]);
    assert_eq!(shadowed, image(&["map_size=256", "casters=none", "view=camera"]));
    assert_ne!(shadowed, image(&["map_size=256"]), "the casters are gone from the image");
}

/// A static scene redraws no persistent target: the third frame of a still
/// room skips its six faces, of a still offscreen scene its offscreen
/// pass; the moving room redraws them.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_a_static_scene_redraws_no_persistent_target() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let still = frames::<Reflection>(&ctx, &["face_size=16", "update=on-change", "animate=false"], 3);
    let moving = frames::<Reflection>(&ctx, &["face_size=16", "update=on-change", "animate=true"], 3);
    let offscreen = frames::<PbufferToTexture>(&ctx, &["animate=false"], 3);
    insta::assert_snapshot!("reflection_still_third_frame", plan_text(still.frame.last_plan.as_ref().unwrap()));
    insta::assert_snapshot!("reflection_moving_third_frame", plan_text(moving.frame.last_plan.as_ref().unwrap()));
    insta::assert_snapshot!("pbuffer_still_third_frame", plan_text(offscreen.frame.last_plan.as_ref().unwrap()));
}

/// A mesh is cut no finer than its screen size needs: the lit demos' sphere
/// and torus keep 48 segments (7.5 degrees between normals) up to the size
/// where half a pixel of silhouette needs more, then grow with the screen;
/// the counts per screen height are a snapshot, and a re-cut mesh is
/// uploaded again and drawn.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn gpu_the_lit_meshes_follow_their_screen_size() {
    let ctx = GpuContext::headless(&AdapterRequest::from_env().unwrap()).unwrap_or_else(|e| panic!("needs a GPU: {e}"));
    let knobs = knobs_for::<lucent_demos::Shiny>(&[]).unwrap();
    let camera = lucent_demos::Shiny::initial_view().camera(1.0);
    let mut demo = lucent_demos::Shiny::new(&ctx, wgpu::TextureFormat::Rgba8UnormSrgb, &knobs).unwrap();
    let mut lines = Vec::new();
    for height in [128u32, 256, 512, 1024, 2048, 4096] {
        let [sphere, torus] = demo.tessellate(&ctx, &camera, height).unwrap();
        lines.push(format!("{height} px: sphere {sphere} triangles, torus {torus}"));
    }
    insta::assert_snapshot!(lines.join("\n"));
    let counts = |h| demo_counts(&ctx, h);
    assert_eq!(counts(256), counts(512), "both within the normal step's 48 segments");
    assert!(counts(2048)[0] > counts(512)[0] && counts(2048)[1] > counts(512)[1]);
    // Drawn after a re-cut: a 1024 frame after a 256 one, through the renderer's re-upload.
    let sets: Vec<String> = Vec::new();
    let k = knobs_for::<lucent_demos::Shiny>(&sets).unwrap();
    let (small, _, _) = lucent_demos::render_image::<lucent_demos::Shiny>(&ctx, &k, (256, 256), 1).unwrap();
    let (big, _, _) = lucent_demos::render_image::<lucent_demos::Shiny>(&ctx, &k, (1600, 1600), 1).unwrap();
    let lit = |img: &image::RgbaImage| img.pixels().filter(|p| p[0] > 100).count() as f64 / img.len() as f64 * 4.0;
    assert!((lit(&small) - lit(&big)).abs() < 0.01, "the same coverage at both sizes: {} {}", lit(&small), lit(&big));
}

fn demo_counts(ctx: &GpuContext, height: u32) -> [usize; 2] {
    let knobs = knobs_for::<lucent_demos::Shiny>(&[]).unwrap();
    let camera = lucent_demos::Shiny::initial_view().camera(1.0);
    let mut demo = lucent_demos::Shiny::new(ctx, wgpu::TextureFormat::Rgba8UnormSrgb, &knobs).unwrap();
    demo.tessellate(ctx, &camera, height).unwrap()
}
