//! The benchmark scene has the triangles it is named for, and a prepared
//! scene renders what `render` renders, bit for bit.

use lucent_reference::glam::DVec3;
use lucent_reference::{AoSettings, Prepared, RenderSettings, Uniform, ambient_occlusion, benchmark, render};

#[test]
fn the_benchmark_scene_has_the_triangles_asked_for() {
    assert_eq!(benchmark::sphere_segments(10_000), 100);
    for n in [10_000usize, 100_000, 1_000_000] {
        let scene = benchmark::scene(n);
        let count = benchmark::triangle_count(&scene);
        assert!(count.abs_diff(n) * 100 < n, "{n}: {count} triangles");
        assert_eq!(benchmark::world_triangles(&scene).len(), count, "{n}");
    }
    assert_eq!(benchmark::triangle_count(&benchmark::scene(10_000)), 10_000);
}

#[test]
fn a_prepared_scene_renders_what_render_renders() {
    let scene = benchmark::scene(2_000);
    let prepared = Prepared::new(&scene).unwrap();
    let env = Uniform(DVec3::new(0.2, 0.3, 0.4));
    let settings = RenderSettings { samples_per_pixel: 2, ..RenderSettings::new(48, 40) };
    assert!(prepared.render(&settings, &env).unwrap() == render(&scene, &settings, &env).unwrap());
    // A second render of the same preparation, with other settings.
    let ao = RenderSettings { ao: Some(AoSettings { samples: 8, max_distance: 1.0 }), ..RenderSettings::new(40, 40) };
    assert!(prepared.ambient_occlusion(&ao).unwrap() == ambient_occlusion(&scene, &ao).unwrap());
    // Invalid settings are refused as by render.
    let zero = RenderSettings { width: 0, ..RenderSettings::new(8, 8) };
    assert!(prepared.render(&zero, &env).is_err() && render(&scene, &zero, &env).is_err());
    assert!(prepared.ambient_occlusion(&RenderSettings::new(8, 8)).is_err());
    // A preparation that owns its scene (what a truth keeps between passes)
    // traces the same bits, and keeps the scene it was given.
    let owned = Prepared::owned(scene.clone()).unwrap();
    assert!(owned.scene() == &scene);
    assert!(owned.render(&settings, &env).unwrap() == render(&scene, &settings, &env).unwrap());
    assert!(owned.ambient_occlusion(&ao).unwrap() == ambient_occlusion(&scene, &ao).unwrap());
}
