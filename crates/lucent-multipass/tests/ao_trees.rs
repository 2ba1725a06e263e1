//! The disc tree kept object by object between frames (`TreeCache`), on
//! the CPU: whatever moved, the tree it keeps is one the walk can use
//! (`DiscTree::check`) and holds the scene's elements as they are now (the
//! walk over every leaf, which no grouping changes, matches a tree built
//! from them), while only new meshes and poses that are no similarity are
//! built from elements.

use lucent_ao::{Change, DiscParams, DiscTree, disc_gather, disc_passes, element_pass};
use lucent_multipass::ao::{TreeCache, scene_elements};
use lucent_scene::glam::{Mat4, Quat, Vec3};
use lucent_scene::{Camera, Mesh, Object, Scene};

/// A floor, a sphere resting on it and a torus above it (the one that moves).
fn scene() -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.4, 1.6, 2.0), Vec3::ZERO, 1.0));
    let floor = scene.add_mesh(Mesh::plane(2.0, 2.0, 8));
    let sphere = scene.add_mesh(Mesh::sphere(0.25, 12, 6));
    let torus = scene.add_mesh(Mesh::torus(0.3, 0.1, 12, 6));
    scene.objects.push(Object::new(floor));
    scene
        .objects
        .push(Object { transform: Mat4::from_translation(Vec3::new(-0.5, 0.25, -0.2)), ..Object::new(sphere) });
    scene.objects.push(Object { transform: torus_pose(0.0, Vec3::ONE), ..Object::new(torus) });
    scene
}

fn torus_pose(t: f32, scale: Vec3) -> Mat4 {
    let at = Vec3::new(0.2 + 0.1 * t.cos(), 0.4, 0.1 * t.sin());
    Mat4::from_scale_rotation_translation(scale, Quat::from_rotation_y(t) * Quat::from_rotation_x(0.4), at)
}

/// Receivers over the floor and beside the sphere, facing up and sideways.
fn receivers() -> Vec<(Vec3, Vec3)> {
    (0..10)
        .map(|k| {
            let t = k as f32 * 0.6;
            (
                Vec3::new(0.6 * t.cos(), 0.01 + 0.05 * k as f32, 0.6 * t.sin()),
                Vec3::new(0.3 * t.sin(), 1.0, 0.0).normalize(),
            )
        })
        .collect()
}

/// The kept tree against one built from the scene's elements now: the
/// same layout rules, and the same occlusion from every leaf.
fn assert_current(cache: &TreeCache, scene: &Scene, what: &str) {
    let tree = cache.tree().expect("updated");
    tree.check().unwrap_or_else(|e| panic!("{what}: {e}"));
    let built = DiscTree::build(&scene_elements(scene).unwrap()).unwrap();
    assert_eq!(tree.elements.len(), built.elements.len(), "{what}");
    let every = DiscParams { opening: 0.0, max_distance: f32::INFINITY };
    for (p, n) in receivers() {
        let (ours, truth) = (
            disc_gather(&tree.nodes, None, p, n, u32::MAX, &every),
            disc_gather(&built.nodes, None, p, n, u32::MAX, &every),
        );
        assert!((ours - truth).abs() <= 1e-4 * truth.max(1e-3), "{what} at {p}: {ours} vs {truth}");
    }
}

#[test]
fn a_still_model_keeps_its_tree_while_the_torus_moves() {
    let mut scene = scene();
    let mut cache = TreeCache::default();
    assert_eq!(cache.update(&scene).unwrap(), Change::Whole);
    assert_current(&cache, &scene, "first frame");
    assert_eq!((cache.builds, cache.placed), (3, 3), "one tree a mesh, every object placed");
    let mut patched = 0;
    for frame in 1..8 {
        scene.objects[2].transform = torus_pose(frame as f32 * 0.3, Vec3::ONE);
        let change = cache.update(&scene).unwrap();
        patched += usize::from(matches!(change, Change::Ranges { .. }));
        assert_current(&cache, &scene, &format!("frame {frame}"));
        assert_eq!((cache.builds, cache.placed), (3, 1), "frame {frame}: only the torus placed, nothing built");
    }
    assert!(patched > 0, "a torus moving this little keeps the grouping: patched in place");
    // A still frame places nothing and changes nothing.
    let change = cache.update(&scene).unwrap();
    assert_eq!((cache.placed, change), (0, Change::Ranges { nodes: vec![], leaves: vec![] }));
}

#[test]
fn a_pose_that_is_no_similarity_is_built_from_its_world_elements() {
    let mut scene = scene();
    let mut cache = TreeCache::default();
    for frame in 0..4 {
        // Squashed, a shape of its own in every pose: built each frame.
        let squash = Vec3::new(1.0, 0.5 + 0.1 * frame as f32, 1.2);
        scene.objects[2].transform = torus_pose(frame as f32 * 0.3, squash);
        cache.update(&scene).unwrap();
        assert_current(&cache, &scene, &format!("frame {frame}"));
        assert_eq!(cache.builds, 3 + frame, "frame {frame}: the squashed torus built again, nothing else");
    }
}

#[test]
fn a_new_mesh_is_built_and_a_vanishing_scale_makes_no_nan() {
    let mut scene = scene();
    let mut cache = TreeCache::default();
    cache.update(&scene).unwrap();
    // The sphere cut finer: more elements, its tree built anew.
    let sphere = scene.objects[1].mesh;
    scene.meshes[sphere.index()] = Mesh::sphere(0.25, 16, 8);
    cache.update(&scene).unwrap();
    assert_current(&cache, &scene, "the finer sphere");
    assert_eq!(cache.builds, 4);
    for scale in [0.0, 1e-20, 1.0] {
        scene.objects[2].transform = torus_pose(1.0, Vec3::splat(scale));
        cache.update(&scene).unwrap();
        assert_current(&cache, &scene, &format!("the torus at scale {scale}"));
    }
}

/// Each vertex's AO after two element passes (the second weighted by the
/// first), in mesh order: what the per-vertex scatter uploads.
fn vertex_ao(tree: &DiscTree, params: &DiscParams) -> Vec<f32> {
    let weights = disc_passes(tree, 2, params).unwrap();
    tree.input_order(&element_pass(tree, weights.as_deref(), params))
}

/// Every leaf walked (opening 0), the kept tree gives each vertex the AO
/// one tree over the whole scene gives: its leaves, weights and order
/// stand for the same elements. With groups (the demo's opening of 2) the
/// far field is grouped by object: pure groups are smaller than the mixed
/// ones a tree over the whole scene makes near a floor, so the walk opens
/// fewer and is a little further off.
#[test]
fn every_vertex_gets_the_ao_one_tree_over_the_scene_gives() {
    let mut scene = scene();
    scene.objects[2].transform = torus_pose(0.7, Vec3::splat(0.8));
    let mut cache = TreeCache::default();
    cache.update(&scene).unwrap();
    let (kept, one) = (cache.tree().unwrap(), DiscTree::build(&scene_elements(&scene).unwrap()).unwrap());
    let every = DiscParams { opening: 0.0, max_distance: 0.6 };
    let flat = vertex_ao(&one, &every);
    let mean = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f32>() / a.len() as f32;
    let largest = |a: &[f32], b: &[f32]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max);
    assert!(largest(&vertex_ao(kept, &every), &flat) < 1e-4, "every leaf walked, yet the vertices' AO differs");
    let grouped = DiscParams { opening: 2.0, max_distance: 0.6 };
    let (ours, theirs) = (vertex_ao(kept, &grouped), vertex_ao(&one, &grouped));
    let (e_ours, e_theirs) = (mean(&ours, &flat), mean(&theirs, &flat));
    eprintln!(
        "opening 2 against every leaf: kept tree off by {e_ours:.5} on average (largest {:.5}), one tree by \
         {e_theirs:.5} (largest {:.5})",
        largest(&ours, &flat),
        largest(&theirs, &flat)
    );
    // Measured 0.0059 against 0.0038 (before the walk took groups across
    // the maximum distance more carefully, lucent_ao::STRADDLE, 0.0094
    // against 0.0082).
    assert!(e_ours < 1.8 * e_theirs, "grouped by object, the far field is off by {e_ours} against {e_theirs}");
}
