//! The procedural meshes are valid, closed where they should be, wound
//! outwards, and carry tangent frames that agree with their UVs.

mod common;

use common::*;
use lucent_scene::glam::{Vec3, Vec4};
use lucent_scene::{Aabb, MAX_DIVISIONS, Mesh};

fn all() -> Vec<Mesh> {
    vec![
        Mesh::sphere(1.5, 32, 16),
        Mesh::sphere(1.0, 3, 2),
        Mesh::torus(2.0, 0.5, 24, 12),
        Mesh::torus(1.0, 1.0, 3, 3),
        Mesh::plane(4.0, 2.0, 4),
        Mesh::plane(1.0, 1.0, 1),
        Mesh::cube(2.0),
    ]
}

/// Meshes fine enough that a triangle's UV directions stay close to the
/// analytic frame at its corners (a 3-sided torus spans 120 degrees of tube
/// per triangle, so chords and tangents part by more than a right angle).
fn fine() -> Vec<Mesh> {
    vec![Mesh::sphere(1.5, 32, 16), Mesh::torus(2.0, 0.5, 24, 12), Mesh::plane(4.0, 2.0, 4), Mesh::cube(2.0)]
}

#[test]
fn every_procedural_mesh_validates() {
    for m in all() {
        m.validate().unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn winding_is_counter_clockwise_from_outside() {
    for m in all() {
        assert_winding_matches_normals(&m, 0.0);
    }
    // Fine meshes follow their normals closely, not just in sign.
    assert_winding_matches_normals(&Mesh::sphere(1.0, 32, 16), 0.95);
    assert_winding_matches_normals(&Mesh::torus(2.0, 0.5, 48, 24), 0.95);
    assert_winding_matches_normals(&Mesh::cube(1.0), 0.999_99);
}

#[test]
fn closed_meshes_share_every_edge_between_two_triangles() {
    assert_closed(&Mesh::sphere(1.0, 32, 16));
    assert_closed(&Mesh::sphere(1.0, 3, 2));
    assert_closed(&Mesh::torus(2.0, 0.5, 24, 12));
    assert_closed(&Mesh::torus(3.0, 1.0, 3, 3));
    assert_closed(&Mesh::cube(1.0));
}

#[test]
fn tangent_frames_are_orthonormal_and_follow_the_uvs() {
    for m in all() {
        assert_tangent_frames(&m);
    }
    for m in fine() {
        assert_handedness(&m);
    }
}

#[test]
fn uvs_stay_in_the_unit_square() {
    for m in all() {
        for v in &m.vertices {
            assert!(v.uv.iter().all(|x| (0.0..=1.0).contains(x)), "{}: uv {:?}", m.name, v.uv);
        }
    }
}

#[test]
fn sphere_normals_are_radial_and_poles_are_finite() {
    let m = Mesh::sphere(2.0, 32, 16);
    for v in &m.vertices {
        let (p, n) = (Vec3::from(v.position), Vec3::from(v.normal));
        assert!((p.length() - 2.0).abs() < 1e-5, "{p}");
        assert!(p.normalize().dot(n) > 0.999_99, "{p} {n}");
    }
    let poles: Vec<_> = m.vertices.iter().filter(|v| v.normal[1].abs() == 1.0).collect();
    assert_eq!(poles.len(), 2 * 32, "one pole vertex per column at each pole");
    for v in poles {
        assert!(Vec4::from(v.tangent).is_finite() && v.tangent[1] == 0.0, "{:?}", v.tangent);
    }
}

#[test]
fn counts() {
    let cases = [
        // A sphere: one triangle per column at each pole, two per cell between.
        (Mesh::sphere(1.0, 32, 16), 2 * 32 + 15 * 33, 2 * 32 * 15),
        (Mesh::sphere(1.0, 3, 2), 2 * 3 + 4, 2 * 3),
        (Mesh::torus(2.0, 0.5, 24, 12), 25 * 13, 2 * 24 * 12),
        (Mesh::plane(1.0, 1.0, 4), 25, 32),
        (Mesh::cube(1.0), 24, 12),
    ];
    for (m, vertices, triangles) in cases {
        assert_eq!((m.vertices.len(), m.triangle_count()), (vertices, triangles), "{}", m.name);
    }
}

fn assert_bounds(m: &Mesh, min: Vec3, max: Vec3) {
    let b = m.bounds().expect("non-empty");
    assert!(b.min.abs_diff_eq(min, 1e-5) && b.max.abs_diff_eq(max, 1e-5), "{}: {b:?}", m.name);
}

#[test]
fn bounds() {
    assert_bounds(&Mesh::sphere(1.5, 32, 16), Vec3::splat(-1.5), Vec3::splat(1.5));
    assert_bounds(&Mesh::torus(2.0, 0.5, 24, 12), Vec3::new(-2.5, -0.5, -2.5), Vec3::new(2.5, 0.5, 2.5));
    assert_bounds(&Mesh::plane(4.0, 2.0, 3), Vec3::new(-2.0, 0.0, -1.0), Vec3::new(2.0, 0.0, 1.0));
    assert_bounds(&Mesh::cube(3.0), Vec3::splat(-1.5), Vec3::splat(1.5));
    let b = Mesh::cube(2.0).bounds().expect("non-empty");
    assert_eq!((b.center(), b.radius()), (Vec3::ZERO, 3f32.sqrt()));
    assert_eq!(Mesh::default().bounds(), None::<Aabb>);
}

#[test]
fn plane_faces_up_with_u_along_x_and_v_along_z() {
    let m = Mesh::plane(2.0, 2.0, 2);
    for v in &m.vertices {
        assert_eq!(v.normal, [0.0, 1.0, 0.0]);
        assert!(
            (v.position[0] - (2.0 * v.uv[0] - 1.0)).abs() < 1e-6
                && (v.position[2] - (2.0 * v.uv[1] - 1.0)).abs() < 1e-6
        );
    }
}

#[test]
fn cube_has_flat_faces() {
    let m = Mesh::cube(1.0);
    for face in m.vertices.chunks(4) {
        assert!(face.iter().all(|v| v.normal == face[0].normal));
        let n = Vec3::from(face[0].normal);
        assert!(face.iter().all(|v| (Vec3::from(v.position).dot(n) - 0.5).abs() < 1e-6));
    }
}

#[test]
fn silly_arguments_are_clamped() {
    assert_eq!(Mesh::sphere(1.0, 0, 0), Mesh::sphere(1.0, 3, 2));
    assert_eq!(Mesh::sphere(-2.0, 8, 4), Mesh::sphere(2.0, 8, 4));
    assert_eq!(Mesh::sphere(f32::NAN, 8, 4), Mesh::sphere(1.0, 8, 4));
    assert_eq!(Mesh::torus(1.0, 0.5, 1, 2), Mesh::torus(1.0, 0.5, 3, 3));
    assert_eq!(Mesh::torus(1.0, 5.0, 8, 8), Mesh::torus(1.0, 1.0, 8, 8));
    assert_eq!(Mesh::torus(f32::INFINITY, -0.5, 8, 8), Mesh::torus(1.0, 0.5, 8, 8));
    assert_eq!(Mesh::plane(-1.0, f32::NAN, 0), Mesh::plane(1.0, 1.0, 1));
    assert_eq!(Mesh::cube(f32::NEG_INFINITY), Mesh::cube(1.0));
    assert_eq!(Mesh::sphere(1.0, u32::MAX, 2), Mesh::sphere(1.0, MAX_DIVISIONS, 2));
    for m in [Mesh::sphere(0.0, 8, 4), Mesh::cube(0.0), Mesh::torus(0.0, 0.0, 3, 3), Mesh::plane(0.0, 0.0, 1)] {
        m.validate().unwrap_or_else(|e| panic!("zero size: {e}"));
    }
}

#[test]
fn mikktspace_agrees_with_the_analytic_tangents() {
    for m in fine() {
        let mut mikk = m.clone();
        mikk.compute_tangents();
        assert_eq!(mikk.vertices.len(), m.vertices.len(), "{}: no vertex needs splitting", m.name);
        assert_eq!(mikk.indices, m.indices);
        for (i, (a, b)) in m.vertices.iter().zip(&mikk.vertices).enumerate() {
            let (ta, tb) = (Vec4::from(a.tangent), Vec4::from(b.tangent));
            assert_eq!(ta.w, tb.w, "{}: vertex {i} handedness", m.name);
            let cos = ta.truncate().dot(tb.truncate());
            assert!(cos > 0.98, "{}: vertex {i} analytic {ta} vs MikkTSpace {tb}", m.name);
        }
    }
}

/// Only a plane is flat, wherever it is turned and however finely it is
/// cut; so only a lone plane is a scene that can cast no shadow.
#[test]
fn only_flat_meshes_alone_cast_no_shadows() {
    use lucent_scene::{Camera, Object, Scene};
    let flat: Vec<bool> = all().iter().map(Mesh::is_flat).collect();
    assert_eq!(flat, [false, false, false, false, true, true, false]);
    // A plane turned off the axes and moved stays flat; bend one vertex
    // by a thousandth of its size and it is not.
    let mut plane = Mesh::plane(4.0, 2.0, 4);
    let turn = lucent_scene::glam::Mat4::from_rotation_x(0.7) * lucent_scene::glam::Mat4::from_translation(Vec3::ONE);
    for v in &mut plane.vertices {
        v.position = turn.transform_point3(Vec3::from(v.position)).to_array();
    }
    assert!(plane.is_flat());
    plane.vertices[7].position[1] += 0.004;
    assert!(!plane.is_flat());

    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 2.0, 5.0), Vec3::ZERO, 1.0));
    assert!(!scene.may_cast_shadows(), "an empty scene");
    let floor = scene.add_mesh(Mesh::plane(8.0, 8.0, 1));
    let ball = scene.add_mesh(Mesh::sphere(0.5, 16, 8));
    scene.objects.push(Object::new(floor));
    assert!(!scene.may_cast_shadows(), "a floor alone");
    scene.objects.push(Object::new(ball));
    assert!(scene.may_cast_shadows(), "a ball over the floor");
    scene.objects.remove(0);
    assert!(scene.may_cast_shadows(), "a ball alone counts (conservatively)");
    let other = Scene::new(scene.camera).add_mesh(Mesh::cube(1.0));
    scene.objects[0].mesh = other;
    assert!(!scene.may_cast_shadows(), "another scene's mesh is no caster (the renderer refuses it)");
}

#[test]
fn a_mesh_handle_works_only_in_its_own_scene() {
    use lucent_scene::{Camera, Object, Scene};
    let camera = Camera::looking_at(Vec3::new(0.0, 2.0, 5.0), Vec3::ZERO, 1.0);
    let (mut a, mut b) = (Scene::new(camera), Scene::new(camera));
    let cube = a.add_mesh(Mesh::cube(1.0));
    let plane = b.add_mesh(Mesh::plane(1.0, 1.0, 1));
    assert_eq!((cube.index(), plane.index()), (0, 0), "the same index in both");
    assert_eq!(a.mesh(cube).unwrap().name, "cube");
    // b holds a mesh at index 0, but the handle is a's: an error, not b's plane.
    let e = b.mesh(cube).unwrap_err();
    assert!(matches!(e, lucent_scene::SceneError::ForeignMesh { index: 0 }), "{e}");
    assert!(e.to_string().contains("Scene::add_mesh"), "{e}");
    b.objects.push(Object::new(cube));
    let e = b.check_meshes().unwrap_err().to_string();
    assert!(e.starts_with("object 0: mesh handle 0 belongs to another Scene"), "{e}");
    // A clone shares the handles; a cut mesh list is reported, not indexed.
    let mut c = a.clone();
    assert_eq!(c.mesh(cube).unwrap(), a.mesh(cube).unwrap());
    c.meshes.clear();
    assert!(matches!(c.mesh(cube), Err(lucent_scene::SceneError::MissingMesh { index: 0, meshes: 0 })));
    // Equality is about content, not identity.
    let (mut d, mut e) = (Scene::new(camera), Scene::new(camera));
    d.add_mesh(Mesh::cube(1.0));
    e.add_mesh(Mesh::cube(1.0));
    assert_eq!(d, e);
}

#[test]
fn a_tiled_mesh_repeats_its_texture_about_the_given_point() {
    let plane = Mesh::plane(2.0, 2.0, 2);
    let about = lucent_scene::glam::Vec2::new(0.5, 1.0);
    let tiled = plane.clone().tiled(4.0, about);
    for (a, b) in plane.vertices.iter().zip(&tiled.vertices) {
        let (u, v) = (lucent_scene::glam::Vec2::from(a.uv), lucent_scene::glam::Vec2::from(b.uv));
        assert_eq!(v, (u - about) * 4.0 + 0.5, "{u} -> {v}");
        assert_eq!((a.position, a.normal), (b.position, b.normal));
    }
    // The point itself lands on the middle of a copy.
    let at = plane.vertices.iter().position(|v| v.uv == [0.5, 1.0]).expect("a vertex at (0.5, 1)");
    assert_eq!(tiled.vertices[at].uv, [0.5, 0.5]);
    assert_eq!(tiled.indices, plane.indices);
}

#[test]
fn a_mesh_is_found_by_its_name() {
    let mut scene = lucent_scene::Scene::new(lucent_scene::Camera::looking_at(Vec3::Z, Vec3::ZERO, 1.0));
    let a = scene.add_mesh(Mesh::cube(1.0));
    let b = scene.add_mesh(Mesh { name: "floor".into(), ..Mesh::plane(1.0, 1.0, 1) });
    scene.add_mesh(Mesh { name: "floor".into(), ..Mesh::plane(2.0, 2.0, 1) });
    assert_eq!(scene.find_mesh(&scene.meshes[0].name.clone()), Some(a));
    assert_eq!(scene.find_mesh("floor"), Some(b), "the first of that name");
    assert_eq!(scene.find_mesh("wall"), None);
}

#[test]
fn a_scene_adopts_the_objects_of_one_built_the_same_way() {
    use lucent_scene::{Camera, Object, Scene, SceneError};
    let build = |n: usize| {
        let mut s = Scene::new(Camera::looking_at(Vec3::new(0.0, 2.0, 5.0), Vec3::ZERO, 1.0));
        let ball = s.add_mesh(Mesh::sphere(0.5, 16, 8));
        s.objects.extend((0..n).map(|_| Object::new(ball)));
        s
    };
    let (kept, fresh) = (build(1), build(3));
    let adopted: Vec<Object> = fresh.objects.iter().map(|o| kept.adopt(&fresh, o.clone()).unwrap()).collect();
    assert!(adopted.iter().all(|o| kept.mesh(o.mesh).is_ok() && fresh.mesh(o.mesh).is_err()));
    // A scene whose mesh at that index differs does not adopt it.
    let mut other = build(1);
    other.meshes[0] = Mesh::cube(1.0);
    assert!(matches!(other.adopt(&fresh, fresh.objects[0].clone()), Err(SceneError::ForeignMesh { index: 0 })));
}
