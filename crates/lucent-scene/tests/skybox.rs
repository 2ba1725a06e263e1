//! The skybox faces inwards and sits between the eye's near and far planes.

use lucent_scene::glam::{Vec3, Vec4Swizzles};
use lucent_scene::{Camera, Mesh, Scene, skybox_transform};

#[test]
fn the_inward_sphere_faces_its_centre_by_normal_and_by_winding() {
    let mesh = Mesh::inward_sphere();
    mesh.validate().unwrap();
    for v in &mesh.vertices {
        let (p, n) = (Vec3::from(v.position), Vec3::from(v.normal));
        assert!((p.length() - 1.0).abs() < 1e-5 && n.dot(p) < -0.99, "{p} {n}");
    }
    let mut facing_in = 0;
    for tri in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| Vec3::from(mesh.vertices[tri[k] as usize].position));
        let face = (b - a).cross(c - a);
        // Degenerate triangles at the poles have no winding to check.
        if face.length() > 1e-6 {
            assert!(face.dot(a + b + c) < 0.0, "a triangle winds outwards");
            facing_in += 1;
        }
    }
    assert!(facing_in > mesh.indices.len() / 3 - 100);
}

#[test]
fn the_skybox_is_one_object_centred_on_the_eye_inside_the_far_plane() {
    let camera = Camera::looking_at(Vec3::new(1.0, 2.0, 5.0), Vec3::ZERO, 1.5);
    let mut scene = Scene::new(camera);
    let index = scene.add_skybox();
    assert_eq!((index, scene.objects.len()), (0, 1));
    assert_eq!(scene.objects[0].model, lucent_light::Model::SKYBOX);
    let m = skybox_transform(&camera);
    assert!((m * Vec3::ZERO.extend(1.0)).xyz().abs_diff_eq(camera.frame.origin, 1e-6));
    let radius = (m * Vec3::X.extend(0.0)).length();
    assert!(camera.lens.near < radius && radius < camera.lens.far, "{radius}");
}
