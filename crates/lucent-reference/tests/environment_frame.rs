//! The environment-mapped mirror model against the traced mirror: a sphere
//! shaded by `Model::MIRROR` (a lit surface looking the environment up
//! along `B(v)`, turned to the world frame by `Lights::environment`) is the
//! same image as the sphere traced as `Surface::Mirror` whose rays escape to
//! the same environment, for any camera. The lecture's eye-space lookup
//! (`ENV_FRAME_EYE`) agrees only while the camera is not turned.

use lucent_light::{EnvironmentFrame, Material, Model};
use lucent_math::Frame;
use lucent_reference::glam::DVec3;
use lucent_reference::{Background, FaceColors, RenderSettings, render};
use lucent_scene::glam::{Quat, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface};

fn sphere_scene(camera: Camera, model: Model, material: Material, surface: Surface) -> Scene {
    let mut scene = Scene::new(camera);
    let mesh = scene.add_mesh(Mesh::sphere(1.0, 96, 48));
    scene.objects.push(Object { model, material, surface, ..Object::new(mesh) });
    scene
}

/// The fraction of sphere pixels where the two renders differ by more than
/// 0.02 in some channel, and how many sphere pixels there were.
fn mismatch(camera: Camera, frame: EnvironmentFrame) -> (f64, usize) {
    let env = FaceColors::default();
    let settings =
        RenderSettings { max_depth: 0, background: Background::Color(DVec3::ZERO), ..RenderSettings::new(96, 96) };
    let white = Material::mirror(DVec3::ONE, frame).unwrap();
    let model = render(&sphere_scene(camera, Model::MIRROR, white, Surface::Lit), &settings, &env).unwrap();
    let traced = render(&sphere_scene(camera, Model::DIFFUSE, white, Surface::Mirror), &settings, &env).unwrap();
    let (mut sphere, mut differ) = (0usize, 0usize);
    for (a, b) in model.linear.iter().zip(&traced.linear) {
        if *b == [0.0; 3] {
            continue; // background
        }
        sphere += 1;
        if a.iter().zip(b).any(|(x, y)| (x - y).abs() > 0.02) {
            differ += 1;
        }
    }
    (differ as f64 / sphere.max(1) as f64, sphere)
}

#[test]
fn the_mirror_model_is_the_traced_mirror_for_any_camera() {
    let unturned = Camera {
        frame: Frame::from_translation(Vec3::new(0.0, 0.0, 4.0)),
        ..Camera::looking_at(Vec3::Z, Vec3::ZERO, 1.0)
    };
    let turned = Camera::looking_at(Vec3::new(3.0, 2.0, -2.5), Vec3::ZERO, 1.0);
    let rolled = Camera {
        frame: Frame::new(
            Quat::from_rotation_y(2.2) * Quat::from_rotation_z(0.8),
            Quat::from_rotation_y(2.2) * Vec3::new(0.0, 0.0, 4.0),
        ),
        ..turned
    };
    for camera in [unturned, turned, rolled] {
        let (fraction, pixels) = mismatch(camera, EnvironmentFrame::World);
        assert!(pixels > 2000, "the sphere must fill the view ({pixels} pixels)");
        // Only silhouette pixels may differ: there the tracer falls back to
        // the geometric normal where the smooth one would reflect inwards.
        assert!(fraction < 0.03, "world frame: {:.1}% of sphere pixels differ", 100.0 * fraction);
    }
    let (fraction, _) = mismatch(unturned, EnvironmentFrame::Eye);
    assert!(fraction < 0.03, "unturned camera: the eye-space lookup is right ({fraction})");
    for camera in [turned, rolled] {
        let (fraction, _) = mismatch(camera, EnvironmentFrame::Eye);
        assert!(fraction > 0.5, "turned camera: the eye-space lookup must be wrong ({fraction})");
    }
}
