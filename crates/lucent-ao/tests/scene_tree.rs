//! Trees of each object's own, moved and assembled into a scene's: a
//! similarity moves a built tree exactly, the assembled tree keeps the
//! layout the stackless walk relies on ([`DiscTree::check`]), a patched
//! one is the one assembled anew, and degenerate poses make no NaN.

use glam::{Mat4, Quat, Vec3};
use lucent_ao::{
    AoError, Change, DiscParams, DiscTree, Element, Part, SceneTree, Similarity, disc_gather, elements_from_triangles,
};

/// Positions, normals and indices of a mesh.
type Mesh = (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<u32>);

/// A wavy `n` x `n` grid of side 1 about the origin: normals that differ
/// from vertex to vertex, so that a wrong rotation of them shows.
fn wavy(n: u32, phase: f32) -> Mesh {
    let (mut p, mut normals, mut idx) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..=n {
        for i in 0..=n {
            let (x, z) = (i as f32 / n as f32 - 0.5, j as f32 / n as f32 - 0.5);
            p.push([x, 0.1 * (6.0 * x + phase).sin() * (4.0 * z).cos(), z]);
            let slope = Vec3::new(-0.6 * (6.0 * x + phase).cos() * (4.0 * z).cos(), 1.0, 0.4 * (6.0 * x).sin());
            normals.push(slope.normalize().to_array());
        }
    }
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            idx.extend([a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2]);
        }
    }
    (p, normals, idx)
}

fn elements(m: &Mesh, transform: Mat4) -> Vec<Element> {
    elements_from_triangles(&m.0, &m.1, &m.2, transform).unwrap()
}

/// A pose with rotation, translation and uniform scale `s`.
fn pose(s: f32, at: Vec3, angle: f32) -> Mat4 {
    Mat4::from_scale_rotation_translation(Vec3::splat(s), Quat::from_euler(glam::EulerRot::YXZ, angle, 0.4, -0.3), at)
}

/// The occlusion at `p` facing `n`, every leaf visited (opening 0): the
/// same for any grouping of the same discs.
fn flat(tree: &DiscTree, p: Vec3, n: Vec3) -> f32 {
    let params = DiscParams { opening: 0.0, max_distance: f32::INFINITY };
    disc_gather(&tree.nodes, None, p, n, u32::MAX, &params)
}

fn receivers() -> Vec<(Vec3, Vec3)> {
    (0..12)
        .map(|k| {
            let t = k as f32 * 0.7;
            (
                Vec3::new(t.cos() * 0.8, -0.6 + 0.1 * k as f32, t.sin() * 0.7),
                Vec3::new(0.2 * t.sin(), 1.0, 0.1).normalize(),
            )
        })
        .collect()
}

fn close(a: f32, b: f32, rel: f32) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + 1e-6
}

#[test]
fn a_tree_moved_by_a_similarity_has_the_discs_of_the_moved_elements() {
    let mesh = wavy(8, 0.0);
    let own = DiscTree::build(&elements(&mesh, Mat4::IDENTITY)).unwrap();
    for (s, at, angle) in
        [(1.0, Vec3::new(0.3, 0.5, -0.2), 1.1), (2.5, Vec3::new(-1.0, 2.0, 0.5), -0.7), (0.3, Vec3::Y, 3.0)]
    {
        let transform = pose(s, at, angle);
        let placed = own.placed(&Similarity::of(transform).expect("a similarity")).expect("finite");
        placed.check().unwrap();
        let world = elements(&mesh, transform);
        for (leaf, &input) in placed.elements.iter().zip(&placed.order) {
            let e = world[input as usize];
            let what = format!("scale {s}, element {input}: {leaf:?} against {e:?}");
            assert!((Vec3::from(leaf.position) - e.position).length() < 1e-5 * s.max(1.0), "{what}");
            assert!((Vec3::from(leaf.normal) - e.normal).length() < 1e-5, "{what}");
            assert!(close(leaf.area, e.area, 1e-4), "{what}");
            assert!(close(leaf.radius, (e.area / std::f32::consts::PI).sqrt(), 1e-4), "{what}");
        }
        // The inner discs too: the same leaves, so the flat walk (which
        // reads leaves only) agrees, and the tree walk with groups, which
        // reads the inner discs, agrees with the built tree's own walk
        // placed the same way.
        let built = DiscTree::build(&world).unwrap();
        for (p, n) in receivers() {
            let (p, n) = (transform.transform_point3(p), transform.transform_vector3(n).normalize());
            assert!(close(flat(&placed, p, n), flat(&built, p, n), 1e-4), "scale {s} at {p}");
        }
        let params = DiscParams { opening: 1.5, max_distance: f32::INFINITY };
        for (p, n) in receivers() {
            let ours = disc_gather(&own.nodes, None, p, n, u32::MAX, &params);
            let (wp, wn) = (transform.transform_point3(p), transform.transform_vector3(n).normalize());
            let moved = disc_gather(&placed.nodes, None, wp, wn, u32::MAX, &params);
            assert!(close(ours, moved, 1e-4), "scale {s}: the grouped walk moved with the tree: {ours} vs {moved}");
        }
    }
}

#[test]
fn only_rotations_translations_and_uniform_scales_are_similarities() {
    let yes = [Mat4::IDENTITY, pose(3.0, Vec3::new(1.0, -2.0, 3.0), 0.9), pose(1e-3, Vec3::ZERO, -2.0)];
    for m in yes {
        let s = Similarity::of(m).unwrap_or_else(|| panic!("{m:?} is a similarity"));
        assert!(close(s.scale(), m.x_axis.truncate().length(), 1e-5));
    }
    let shear =
        Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    let mut projective = Mat4::IDENTITY;
    projective.x_axis.w = 0.1;
    let no = [
        ("non-uniform scale", Mat4::from_scale(Vec3::new(1.0, 2.0, 1.0))),
        ("a scale off by 1e-4", Mat4::from_scale(Vec3::new(1.0, 1.0001, 1.0))),
        ("shear", shear),
        ("mirror", Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0))),
        ("zero scale", Mat4::from_scale(Vec3::ZERO)),
        ("vanishing scale", pose(1e-12, Vec3::ONE, 0.5)),
        ("projective", projective),
        ("NaN", Mat4::from_translation(Vec3::new(f32::NAN, 0.0, 0.0))),
    ];
    for (what, m) in no {
        assert_eq!(Similarity::of(m), None, "{what}");
    }
}

/// Three objects: their own trees, placed, as parts of a scene.
fn objects(poses: &[Mat4]) -> (Vec<Mesh>, Vec<DiscTree>) {
    let meshes: Vec<Mesh> = (0..poses.len()).map(|k| wavy(4 + 2 * k as u32, k as f32)).collect();
    let trees = meshes
        .iter()
        .zip(poses)
        .map(|(m, &t)| {
            DiscTree::build(&elements(m, Mat4::IDENTITY)).unwrap().placed(&Similarity::of(t).unwrap()).unwrap()
        })
        .collect();
    (meshes, trees)
}

fn parts<'a>(trees: &'a [DiscTree], moved: &[bool]) -> Vec<Part<'a>> {
    let mut base = 0;
    trees
        .iter()
        .zip(moved)
        .map(|(tree, &moved)| {
            let part = Part { tree, vertex_base: base, moved };
            base += tree.elements.len() as u32;
            part
        })
        .collect()
}

#[test]
fn an_assembled_tree_keeps_the_walks_layout_and_each_objects_elements() {
    let poses = [
        pose(1.0, Vec3::ZERO, 0.0),
        pose(0.5, Vec3::new(0.2, 0.4, 0.1), 1.0),
        pose(2.0, Vec3::new(-2.0, 0.3, 1.0), -1.0),
    ];
    let (meshes, trees) = objects(&poses);
    let scene = SceneTree::assemble(&parts(&trees, &[true; 3])).unwrap();
    let tree = scene.tree();
    tree.check().unwrap();
    let world: Vec<Element> = meshes.iter().zip(&poses).flat_map(|(m, &t)| elements(m, t)).collect();
    assert_eq!(tree.elements.len(), world.len());
    // `order` maps each leaf to its element in scene order, object after
    // object: the per-vertex scatter puts each value back at its vertex.
    let areas = tree.input_order(&tree.elements.iter().map(|l| l.area).collect::<Vec<_>>());
    for (k, (a, e)) in areas.iter().zip(&world).enumerate() {
        assert!(close(*a, e.area, 1e-4), "element {k}: area {a} scattered to it, {} its own", e.area);
    }
    let built = DiscTree::build(&world).unwrap();
    let params = DiscParams { opening: 1.5, max_distance: f32::INFINITY };
    for (p, n) in receivers() {
        assert!(close(flat(tree, p, n), flat(&built, p, n), 1e-4), "at {p}");
        // Grouped another way, the far field differs a little.
        let (ours, theirs) = (
            disc_gather(&tree.nodes, None, p, n, u32::MAX, &params),
            disc_gather(&built.nodes, None, p, n, u32::MAX, &params),
        );
        assert!((ours - theirs).abs() < 0.02 + 0.05 * theirs, "at {p}: {ours} vs one tree's {theirs}");
    }
    // One object alone is its own tree.
    let one = SceneTree::assemble(&parts(&trees[..1], &[true])).unwrap();
    assert_eq!(one.tree(), &trees[0]);
    assert_eq!(SceneTree::assemble(&[]).unwrap_err(), AoError::Empty);
}

#[test]
fn a_patched_tree_is_the_one_assembled_anew_and_names_every_change() {
    let mut poses = [
        pose(1.0, Vec3::ZERO, 0.0),
        pose(0.5, Vec3::new(0.2, 0.4, 0.1), 1.0),
        pose(2.0, Vec3::new(-3.0, 0.3, 1.0), -1.0),
    ];
    let (_, trees) = objects(&poses);
    let mut scene = SceneTree::assemble(&parts(&trees, &[true; 3])).unwrap();
    // A small move keeps the grouping: the object and the nodes above it change.
    for (step, at, whole) in [
        (1, Vec3::new(0.25, 0.45, 0.1), false),
        (2, Vec3::new(0.3, 0.4, 0.0), false),
        (3, Vec3::new(-9.0, 0.0, 5.0), true),
    ] {
        poses[1] = pose(0.5, at, 1.0 + step as f32 * 0.1);
        let (_, moved) = objects(&poses);
        let trees = [trees[0].clone(), moved[1].clone(), trees[2].clone()];
        let before = scene.tree().clone();
        let change = scene.update(&parts(&trees, &[false, true, false])).unwrap();
        let fresh = SceneTree::assemble(&parts(&trees, &[true; 3])).unwrap();
        assert_eq!(scene.tree(), fresh.tree(), "step {step}");
        scene.tree().check().unwrap();
        match change {
            Change::Whole => assert!(whole, "step {step}: the grouping held, yet everything is rewritten"),
            Change::Ranges { nodes, leaves } => {
                assert!(!whole, "step {step}: the grouping changed, yet only ranges are named");
                let inside = |ranges: &[std::ops::Range<usize>], k: usize| ranges.iter().any(|r| r.contains(&k));
                let after = scene.tree();
                for k in 0..after.nodes.len() {
                    assert!(
                        after.nodes[k] == before.nodes[k] || inside(&nodes, k),
                        "step {step}: node {k} changed unnamed"
                    );
                }
                for k in 0..after.elements.len() {
                    let same = after.elements[k] == before.elements[k] && after.order[k] == before.order[k];
                    assert!(same || inside(&leaves, k), "step {step}: leaf {k} changed unnamed");
                }
                // Only the moved object and the two nodes above the objects.
                let written: usize = nodes.iter().map(|r| r.len()).sum();
                assert_eq!(written, trees[1].nodes.len() + 2, "step {step}: {nodes:?}");
                assert_eq!(leaves.iter().map(|r| r.len()).sum::<usize>(), trees[1].elements.len());
            }
        }
    }
}

#[test]
fn the_check_finds_each_broken_rule() {
    let (_, trees) = objects(&[pose(1.0, Vec3::ZERO, 0.0), pose(1.0, Vec3::X, 0.0)]);
    let good = SceneTree::assemble(&parts(&trees, &[true; 2])).unwrap().tree().clone();
    good.check().unwrap();
    let inner = good.nodes.iter().position(|n| n.count > 2).unwrap();
    let leaf = good.nodes.iter().position(|n| n.count == 1).unwrap();
    // Each breaks one rule of a copy, given an inner node and a leaf.
    type Break = fn(&mut DiscTree, usize, usize);
    let breaks: [(&str, Break); 8] = [
        ("a skip past its subtree", |t, i, _| t.nodes[i].skip += 1),
        ("an inner area not the leaves' sum", |t, i, _| t.nodes[i].area *= 1.01),
        ("a radius that misses a leaf", |t, i, _| t.nodes[i].radius *= 0.9),
        ("a leaf's first out of order", |t, _, l| t.nodes[l].first += 1),
        ("a leaf unlike its element", |t, _, l| t.elements[t.nodes[l].first as usize].area += 1.0),
        ("a repeated order entry", |t, _, _| t.order[1] = t.order[0]),
        ("a NaN centre", |t, i, _| t.nodes[i].position[0] = f32::NAN),
        ("a count that its children do not make", |t, i, _| t.nodes[i].count -= 1),
    ];
    for (what, breaking) in breaks {
        let mut t = good.clone();
        breaking(&mut t, inner, leaf);
        assert!(matches!(t.check(), Err(AoError::Layout { .. })), "{what}: {:?}", t.check());
    }
}

#[test]
fn degenerate_poses_make_finite_trees() {
    let mesh = wavy(4, 0.0);
    // A pose that moves discs past f32's range is no placement: the caller
    // builds from world-space elements instead, which names the vertex.
    let far: Mesh = (mesh.0.iter().map(|p| p.map(|x| x * 1e30)).collect(), mesh.1.clone(), mesh.2.clone());
    let own_far = DiscTree::build(&elements(&far, Mat4::IDENTITY)).unwrap();
    let grow = Similarity::of(Mat4::from_scale(Vec3::splat(1e9))).unwrap();
    assert_eq!(own_far.placed(&grow), None);
    // Zero and vanishing scales are no similarity; built from the
    // world-space elements they make finite discs of no area, and a scene
    // holding them keeps its layout.
    let own = DiscTree::build(&elements(&mesh, Mat4::IDENTITY)).unwrap();
    for s in [0.0, 1e-12, 1e-30] {
        let transform = Mat4::from_scale_rotation_translation(Vec3::splat(s), Quat::from_rotation_y(0.3), Vec3::ONE);
        assert_eq!(Similarity::of(transform), None, "scale {s}");
        let world = DiscTree::build(&elements(&mesh, transform)).unwrap();
        world.check().unwrap_or_else(|e| panic!("scale {s}: {e}"));
        let trees = [world, own.clone()];
        let scene = SceneTree::assemble(&parts(&trees, &[true; 2])).unwrap();
        scene.tree().check().unwrap_or_else(|e| panic!("scale {s}: {e}"));
    }
}
