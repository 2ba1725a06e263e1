//! Live shaders: an edited WGSL file is checked before it reaches a
//! pipeline. A broken edit is an error with the file, line and column, and
//! the pipelines keep drawing what they drew; a good one rebuilds the
//! pipelines that hold the file, and only those (a technique's file, in a
//! crate built on lucent-gpu, is lucent-multipass's test).

use lucent_gpu::live::with_functions;
use lucent_gpu::{AdapterRequest, ForwardRenderer, GpuContext, RenderTarget};
use lucent_light::{Material, Model, wgsl::Part};
use lucent_scene::glam::{DVec3, Mat4, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

fn ctx() -> GpuContext {
    let req = AdapterRequest::from_env().unwrap_or_else(|e| panic!("{e}"));
    GpuContext::headless(&req).unwrap_or_else(|e| panic!("needs a GPU adapter: {e}")).live_shaders()
}

/// A diffuse sphere beside a shiny one, so that an edit of one model shows
/// whether the other's pipeline was touched.
fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 1.0));
    let sphere = scene.add_mesh(Mesh::sphere(0.9, 32, 16));
    let material = Material::matte(DVec3::new(0.8, 0.6, 0.4));
    scene.objects.push(Object::lit(
        sphere,
        Mat4::from_translation(Vec3::new(-1.0, 0.0, 0.0)),
        Model::DIFFUSE,
        material,
    ));
    let shiny = Material::lecture_plastic(DVec3::new(0.3, 0.5, 0.9));
    scene.objects.push(Object::lit(sphere, Mat4::from_translation(Vec3::new(1.0, 0.0, 0.0)), Model::SHINY, shiny));
    scene.lights.push(WorldLight::point(Vec3::new(1.0, 2.0, 4.0), Vec3::ONE));
    scene
}

/// The mean of each half of the image's red channel (the diffuse sphere's
/// half, the shiny one's).
fn halves(image: &image::RgbaImage) -> (f64, f64) {
    let (w, h) = image.dimensions();
    let mean = |x0: u32, x1: u32| {
        let sum: u64 =
            (x0..x1).flat_map(|x| (0..h).map(move |y| (x, y))).map(|(x, y)| image.get_pixel(x, y)[0] as u64).sum();
        sum as f64 / ((x1 - x0) * h) as f64
    };
    (mean(0, w / 2), mean(w / 2, w))
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_broken_edit_is_refused_with_its_place_and_a_good_one_rebuilds_only_its_pipelines() {
    let ctx = ctx();
    let live = ctx.live().expect("a live context");
    let (scene, target) = (scene(), RenderTarget::new(&ctx, 128, 64).unwrap());
    let mut renderer = ForwardRenderer::new(&ctx, target.format());
    let first = renderer.render_to_image(&ctx, &scene, &target).unwrap();
    let path = Part::Diffuse.path();
    assert!(live.files_used().iter().any(|f| f.path == path), "the diffuse pipeline holds diffuse.wgsl");
    let original = live.text(path).unwrap();

    // A typo on line 8, column 13 of diffuse.wgsl: `safe_normalise`.
    let broken = original.replace("safe_normalize(normal)", "safe_normalise(normal)");
    let line = original.lines().position(|l| l.contains("safe_normalize(normal)")).unwrap() as u32 + 1;
    let e = live.replace(path, &broken).unwrap_err();
    assert_eq!((e.path.as_str(), e.line, e.column), (path, line, 13), "{e}");
    assert!(e.to_string().contains("safe_normalise"), "{e}");
    assert_eq!(renderer.render_to_image(&ctx, &scene, &target).unwrap(), first, "the last good pipelines draw");

    // Half the light, through a function of the user's in place of `diffuse`.
    let user = "fn diffuse(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {\n\
                \x20   return 0.5 * dimmed(material.color * lambert(safe_normalize(normal), to_light(lights.items[0], position)));\n\
                }\nfn dimmed(c: vec3<f32>) -> vec3<f32> { return c; }\n";
    let spliced = with_functions(&original, user, true).unwrap();
    assert_eq!(spliced.replaced, ["diffuse"]);
    let done = live.replace(path, &spliced.text).unwrap();
    assert!(done.model && done.modules.iter().any(|m| m.contains("Diffuse")), "{done:?}");
    let halved = renderer.render_to_image(&ctx, &scene, &target).unwrap();
    let ((d0, s0), (d1, s1)) = (halves(&first), halves(&halved));
    // Half the light is 0.73 of the encoded value where the sphere is lit, and
    // the dark background around it is the same in both.
    assert!(d1 < 0.9 * d0 && d1 > 0.5 * d0, "the diffuse sphere is darker: {d0:.1} -> {d1:.1}");
    assert_eq!(s0, s1, "the shiny sphere's pipeline, which does not hold the edit, draws the same");

    live.restore(path);
    assert_eq!(renderer.render_to_image(&ctx, &scene, &target).unwrap(), first, "restored, the first image again");
}

/// `--shader`'s functions: in place of the model's of the same name, a
/// broken one refused with its place in the user's own file, none of the
/// model's names refused with what to do.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_users_functions_replace_the_models_and_their_errors_are_placed_in_their_file() {
    let ctx = ctx();
    let live = ctx.live().unwrap();
    let (scene, target) = (scene(), RenderTarget::new(&ctx, 128, 64).unwrap());
    let mut renderer = ForwardRenderer::new(&ctx, target.format());
    let first = renderer.render_to_image(&ctx, &scene, &target).unwrap();
    let broken = "// my diffuse\nfn diffuse(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {\n\
                  \x20   return material.colour;\n}\n";
    let e = live.replace_functions("my.wgsl", broken).unwrap_err();
    assert_eq!((e.path.as_str(), e.line), ("my.wgsl", 3), "{e}");
    assert_eq!(renderer.render_to_image(&ctx, &scene, &target).unwrap(), first, "nothing changed");
    let flat = broken.replace("material.colour", "material.color");
    let done = live.replace_functions("my.wgsl", &flat).unwrap();
    assert!(done.iter().all(|r| r.model) && !done.is_empty());
    let unlit = renderer.render_to_image(&ctx, &scene, &target).unwrap();
    let (d0, s0) = halves(&first);
    let (d1, s1) = halves(&unlit);
    assert!(d1 > d0 && s1 == s0, "the diffuse sphere is its flat colour now, the shiny one the same: {d0} {d1}");
    let e = live.replace_functions("my.wgsl", "fn mine() {}").unwrap_err();
    assert!(e.to_string().contains("none of its functions (mine)"), "{e}");
}
