//! The six cube-face cameras render each face in the layout lucent-texture
//! documents: pixel (x, y) of a face camera's image looks along the
//! direction of texel (x, y) of that face.

use lucent_scene::{CUBE_FACES, Camera, glam::Vec3, glam::Vec4};
use lucent_texture::{CubeFace, CubeMap, Role, TexelFormat};

#[test]
fn face_cameras_look_along_their_texels() {
    let size = 8;
    let cube = CubeMap::from_fn("probe", size, TexelFormat::Rgba8, Role::Data, |_, _, _| Vec4::ONE).unwrap();
    let center = Vec3::new(1.0, -2.0, 0.5);
    for (index, face) in CubeFace::ALL.into_iter().enumerate() {
        let cam = Camera::cube_face(center, index, 0.1, 10.0);
        let inverse = (cam.projection().unwrap() * cam.view()).inverse();
        for (x, y) in [(0, 0), (7, 0), (0, 7), (3, 5), (7, 7)] {
            let ndc_x = 2.0 * (x as f32 + 0.5) / size as f32 - 1.0;
            let ndc_y = 1.0 - 2.0 * (y as f32 + 0.5) / size as f32;
            let world = inverse.project_point3(Vec3::new(ndc_x, ndc_y, 0.5));
            let dir = (world - center).normalize();
            let expected = cube.texel_direction(face, x, y).normalize();
            assert!(
                dir.abs_diff_eq(expected, 1e-5),
                "face {face:?} texel ({x}, {y}): camera looks along {dir}, texel is {expected}"
            );
        }
        assert!(cam.mirrored, "a face image is a mirror image of a right-handed view");
    }
    // The table is the one the cube map's face lookup uses.
    for (index, (axis, s, t)) in CUBE_FACES.into_iter().enumerate() {
        let (face, uv) = CubeMap::direction_to_face_uv(axis + 0.5 * s + 0.25 * t);
        assert_eq!(face.index() as usize, index);
        assert!((uv.x - 0.75).abs() < 1e-6 && (uv.y - 0.625).abs() < 1e-6, "{face:?}: {uv}");
    }
}

/// A camera at a spot light sees what its depth pass sees: the same
/// clip-space matrix as the projector's `Ps * Ms`.
#[test]
fn a_camera_at_a_projector_has_its_view_projection() {
    use lucent_projector::Projector;
    let spot = Projector::perspective(Vec3::new(2.0, 3.0, 1.0), Vec3::ZERO, Vec3::Y, 0.9, 1.0, 0.5, 12.0).unwrap();
    let camera = lucent_scene::Camera::at_projector(&spot, 1.0);
    let clip = camera.projection().unwrap() * camera.view();
    assert!(clip.abs_diff_eq(spot.view_projection(), 1e-5), "{clip} against {}", spot.view_projection());
}

#[test]
fn world_vertices_are_every_object_vertex_moved_by_its_transform() {
    use lucent_scene::{Mesh, Object, Scene};
    let mut scene = Scene::new(lucent_scene::Camera::looking_at(Vec3::Z * 3.0, Vec3::ZERO, 1.0));
    let cube = scene.add_mesh(Mesh::cube(1.0));
    let mut moved = Object::new(cube);
    moved.transform = glam::Mat4::from_translation(Vec3::new(10.0, 0.0, 0.0));
    scene.objects.extend([Object::new(cube), moved]);
    let n = scene.meshes[0].vertices.len();
    let points = scene.world_vertices();
    assert_eq!(points.len(), 2 * n);
    assert!(points[..n].iter().all(|p| p.abs().max_element() <= 0.5 + 1e-6));
    assert!(points[n..].iter().all(|p| (p.x - 10.0).abs() <= 0.5 + 1e-6));
}
