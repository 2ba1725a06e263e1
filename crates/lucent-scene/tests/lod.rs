//! Levels of detail on a real model: the shared bunny split until it is
//! dense, its levels' triangle counts and error bounds, each bound checked
//! against the surface independently, and the choice by a bound.

mod common;

use lucent_scene::glam::Vec3;
use lucent_scene::{LOD_MIN_TRIANGLES, LevelsOfDetail, Mesh, load_obj};
use std::path::Path;

fn bunny() -> Mesh {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models/bunny/bunny.obj");
    assert!(path.exists(), "{} is missing: these tests read the shared models beside the project", path.display());
    load_obj(&path).unwrap().remove(0)
}

/// The distance from `p` to the triangle `abc` (Ericson's closest point).
fn distance_to_triangle(p: Vec3, [a, b, c]: [Vec3; 3]) -> f32 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return p.distance(a);
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return p.distance(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return p.distance(a + ab * (d1 / (d1 - d3)));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return p.distance(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return p.distance(a + ac * (d2 / (d2 - d6)));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return p.distance(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    }
    let denom = 1.0 / (va + vb + vc);
    p.distance(a + ab * (vb * denom) + ac * (vc * denom))
}

fn corners(m: &Mesh) -> Vec<[Vec3; 3]> {
    let p = |i: u32| Vec3::from(m.vertices[i as usize].position);
    m.indices.chunks_exact(3).map(|t| [p(t[0]), p(t[1]), p(t[2])]).collect()
}

#[test]
fn the_split_bunny_has_levels_whose_bounds_hold() {
    let full = bunny().split_triangles().split_triangles().split_triangles();
    assert!(full.triangle_count() >= LOD_MIN_TRIANGLES);
    let lods = LevelsOfDetail::new(&full);
    let counts: Vec<usize> = lods.levels.iter().map(|l| l.mesh.triangle_count()).collect();
    let errors: Vec<f32> = lods.levels.iter().map(|l| l.max_error).collect();
    eprintln!("triangles {counts:?}, errors {errors:?}");
    assert!(lods.levels.len() >= 4, "{counts:?}");
    assert_eq!(lods.levels[0].mesh, full);
    assert_eq!(errors[0], 0.0);
    for (k, w) in counts.windows(2).enumerate() {
        assert!(2 * w[1] <= w[0], "level {} keeps more than half: {counts:?}", k + 1);
    }
    let diagonal = full.bounds().map(|b| (b.max - b.min).length()).unwrap();
    for (level, e) in lods.levels.iter().zip(&errors).skip(1) {
        level.mesh.validate().unwrap();
        assert!(*e > 0.0 && *e < diagonal * 0.1, "{e} of {diagonal}");
        // Every vertex of the full mesh is within the bound of the level's
        // surface: measured against every triangle of a level of at most
        // a few thousand (the finer levels take the sample of vertices
        // the coarse test affords).
        let triangles = corners(&level.mesh);
        let step = (full.vertices.len() * triangles.len() / 20_000_000).max(1);
        let worst = full
            .vertices
            .iter()
            .step_by(step)
            .map(|v| {
                triangles.iter().map(|&t| distance_to_triangle(Vec3::from(v.position), t)).fold(f32::MAX, f32::min)
            })
            .fold(0.0f32, f32::max);
        eprintln!("level error bound {e}, worst vertex distance {worst} ({:.2})", worst / e);
        assert!(worst <= e * 1.0001, "a vertex {worst} from the level, beyond its bound {e}");
        // The bound is a vertex's displacement, which also counts movement
        // along the surface, so the nearest distance is below it: 0.26 to
        // 0.48 of it on these levels. Below 0.2 the bound would be so loose
        // that a renderer picks needlessly fine levels (a bound stated
        // twice too large fails here).
        assert!(worst >= e * 0.2, "the bound {e} is far above the worst distance {worst}");
    }
    // The choice: the coarsest level within the bound.
    assert_eq!(lods.choose(0.0), 0);
    assert_eq!(lods.choose(errors[2]), 2);
    assert_eq!(lods.choose((errors[2] + errors[3]) * 0.5), 2);
    assert_eq!(lods.choose(f32::INFINITY), lods.levels.len() - 1);
    assert_eq!(lods.choose(f32::NAN), 0);
}
