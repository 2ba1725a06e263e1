//! Disc occlusion on the CPU: the form factor's exact limit, the tree's
//! invariants, the passes, and the inputs where the method breaks.

use glam::{Mat4, Vec3};
use lucent_ao::{
    AoError, DiscNode, DiscParams, DiscTree, Element, MAX_PASSES, STRADDLE, disc_ambient, disc_gather, disc_occlusion,
    disc_passes, element_pass, elements_from_triangles,
};
use proptest::prelude::*;
use std::f32::consts::PI;

fn disc(position: Vec3, normal: Vec3, area: f32) -> DiscNode {
    DiscNode {
        position: position.to_array(),
        area,
        normal: normal.to_array(),
        radius: (area / PI).sqrt(),
        skip: 1,
        first: 0,
        count: 1,
        pad: 0,
    }
}

/// Positions, normals and indices of a mesh.
type Part = (Vec<[f32; 3]>, Vec<[f32; 3]>, Vec<u32>);

/// A grid of `n` x `n` quads of side `size`, at height `y`, facing `normal_y` (+1 up, -1 down).
fn grid(n: u32, size: f32, y: f32, normal_y: f32) -> Part {
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            p.push([(i as f32 / n as f32 - 0.5) * size, y, (j as f32 / n as f32 - 0.5) * size]);
        }
    }
    let mut idx = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            let (b, c, d) = (a + 1, a + n + 1, a + n + 2);
            if normal_y > 0.0 {
                idx.extend([a, c, b, b, c, d]);
            } else {
                idx.extend([a, b, c, b, d, c]);
            }
        }
    }
    (p.clone(), vec![[0.0, normal_y, 0.0]; p.len()], idx)
}

fn elements(parts: &[Part]) -> Vec<Element> {
    parts.iter().flat_map(|(p, n, i)| elements_from_triangles(p, n, i, Mat4::IDENTITY).unwrap()).collect()
}

#[test]
fn a_disc_seen_face_on_occludes_its_exact_solid_angle() {
    // Independent formula: the cosine-weighted form factor of a disc of
    // radius R on the axis at distance d is R^2 / (R^2 + d^2).
    for (r, d) in [(0.1f32, 1.0f32), (1.0, 1.0), (2.0, 0.5), (0.01, 3.0)] {
        let e = disc(Vec3::new(0.0, d, 0.0), -Vec3::Y, PI * r * r);
        let exact = r * r / (r * r + d * d);
        let f = disc_occlusion(Vec3::ZERO, Vec3::Y, &e);
        assert!((f - exact).abs() < 1e-6 * exact.max(1.0), "R {r} d {d}: {f} vs {exact}");
    }
}

#[test]
fn discs_that_cannot_occlude_do_not() {
    let p = Vec3::ZERO;
    let n = Vec3::Y;
    // Coincident (zero distance): no direction, no occlusion, no NaN.
    assert_eq!(disc_occlusion(p, n, &disc(p, -Vec3::Y, 1.0)), 0.0);
    // Edge-on to the receiver.
    assert_eq!(disc_occlusion(p, n, &disc(Vec3::Y, Vec3::X, 1.0)), 0.0);
    // Facing away (the far side of a closed object).
    assert_eq!(disc_occlusion(p, n, &disc(Vec3::Y, Vec3::Y, 1.0)), 0.0);
    // Behind the receiver's tangent plane.
    assert_eq!(disc_occlusion(p, n, &disc(-Vec3::Y, Vec3::Y, 1.0)), 0.0);
    // Zero area, including at zero distance.
    assert_eq!(disc_occlusion(p, n, &disc(Vec3::Y, -Vec3::Y, 0.0)), 0.0);
    assert_eq!(disc_occlusion(p, n, &disc(p, -Vec3::Y, 0.0)), 0.0);
}

proptest! {
    #[test]
    fn occlusion_is_finite_and_below_one(
        p in prop::array::uniform3(-10.0f32..10.0), q in prop::array::uniform3(-10.0f32..10.0),
        n in prop::array::uniform3(-1.0f32..1.0), m in prop::array::uniform3(-1.0f32..1.0),
        area in 0.0f32..100.0, scale in prop::sample::select(vec![0.0f32, 1e-20, 1e-6, 1.0]),
    ) {
        let n = lucent_ao::safe_normalize(Vec3::from(n)).unwrap_or(Vec3::Y);
        let m = Vec3::from(m).clamp_length_max(1.0);
        let p = Vec3::from(p);
        let q = p + (Vec3::from(q) - p) * scale;
        let f = disc_occlusion(p, n, &disc(q, m, area));
        prop_assert!(f.is_finite() && (0.0..1.0).contains(&f), "{f}");
        prop_assert!((0.0..=1.0).contains(&disc_ambient(f * 5.0)));
    }
}

#[test]
fn the_tree_holds_every_element_once_in_preorder() {
    let els = elements(&[grid(9, 2.0, 0.0, 1.0), grid(4, 0.5, 0.3, -1.0)]);
    let tree = DiscTree::build(&els).unwrap();
    assert_eq!(tree.nodes.len(), 2 * els.len() - 1);
    let mut order = tree.order.clone();
    order.sort_unstable();
    assert_eq!(order, (0..els.len() as u32).collect::<Vec<_>>());
    for (i, node) in tree.nodes.iter().enumerate() {
        assert!(node.skip as usize > i && node.skip as usize <= tree.nodes.len());
        // A subtree spans 2 count - 1 nodes, and its leaves are its range.
        assert_eq!(node.skip as usize - i, 2 * node.count as usize - 1, "node {i}");
        let leaves = &tree.elements[node.first as usize..(node.first + node.count) as usize];
        let area: f32 = leaves.iter().map(|l| l.area).sum();
        assert!((area - node.area).abs() <= 1e-5 * area.max(1.0));
        for l in leaves {
            let reach = (Vec3::from(l.position) - Vec3::from(node.position)).length() + l.radius;
            assert!(reach <= node.radius * (1.0 + 1e-5) + 1e-6, "node {i} misses a leaf");
        }
    }
}

/// The flat sum, written out without the tree.
fn brute_force(tree: &DiscTree, p: Vec3, n: Vec3, max: f32) -> f32 {
    tree.elements
        .iter()
        .filter(|e| (Vec3::from(e.position) - p).length_squared() <= max * max)
        .map(|e| disc_occlusion(p, n, e))
        .sum()
}

#[test]
fn opening_zero_is_the_flat_sum_and_the_tree_converges_to_it() {
    let els = elements(&[grid(16, 2.0, 0.0, 1.0), grid(8, 0.6, 0.25, -1.0)]);
    let tree = DiscTree::build(&els).unwrap();
    let receivers: Vec<(Vec3, Vec3)> = (0..40).map(|k| (Vec3::new(k as f32 * 0.04 - 0.8, 0.0, 0.1), Vec3::Y)).collect();
    let flat = DiscParams { opening: 0.0, max_distance: 0.7 };
    for &(p, n) in &receivers {
        let exact = brute_force(&tree, p, n, 0.7);
        let got = disc_gather(&tree.nodes, None, p, n, u32::MAX, &flat);
        assert!((got - exact).abs() < 1e-5, "{got} vs {exact}");
    }
    let error = |opening| {
        let params = DiscParams { opening, max_distance: 0.7 };
        receivers
            .iter()
            .map(|&(p, n)| {
                (disc_gather(&tree.nodes, None, p, n, u32::MAX, &params) - brute_force(&tree, p, n, 0.7)).abs()
            })
            .fold(0.0f32, f32::max)
    };
    let (coarse, fine) = (error(1.5), error(6.0));
    assert!(fine < coarse && fine < 0.02, "opening 1.5: {coarse}, opening 6: {fine}");
}

#[test]
fn the_second_pass_undoes_double_shadowing_by_stacked_occluders() {
    // Two plates stacked above a floor: the receiver under both counts the
    // upper plate although the lower one hides it. The upper plate's
    // downward elements are themselves shadowed by the lower plate, so the
    // second pass gives them less weight and the receiver more light.
    let els = elements(&[grid(12, 3.0, 0.0, 1.0), grid(6, 0.8, 0.3, -1.0), grid(6, 0.8, 0.5, -1.0)]);
    let tree = DiscTree::build(&els).unwrap();
    let params = DiscParams { opening: 0.0, max_distance: f32::INFINITY };
    let at = |passes| {
        let w = disc_passes(&tree, passes, &params).unwrap();
        disc_ambient(disc_gather(&tree.nodes, w.as_deref(), Vec3::ZERO, Vec3::Y, u32::MAX, &params))
    };
    let (one, two, three) = (at(1), at(2), at(3));
    assert!(two > one + 0.02, "pass 1 {one}, pass 2 {two}");
    assert!((0.0..=1.0).contains(&three));
}

/// The cosine-weighted form factor of an `a` x `b` rectangle parallel to
/// the receiver at height `h`, seen from under its centre (the classic
/// closed form for a corner, four times).
fn rectangle_form_factor(a: f64, b: f64, h: f64) -> f64 {
    let (x, y) = (a / 2.0 / h, b / 2.0 / h);
    let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    4.0 / (2.0 * std::f64::consts::PI) * (x / sx * (y / sx).atan() + y / sy * (x / sy).atan())
}

#[test]
fn a_thin_occluder_shadows_the_floor_under_it_and_stays_in_range() {
    // A plate of no thickness: elements facing down and up at the same
    // height, coincident in pairs, 0.2 above a floor.
    let els = elements(&[grid(10, 2.0, 0.0, 1.0), grid(5, 0.5, 0.2, -1.0), grid(5, 0.5, 0.2, 1.0)]);
    let tree = DiscTree::build(&els).unwrap();
    let exact = 1.0 - rectangle_form_factor(0.5, 0.5, 0.2) as f32;
    for opening in [0.0, 2.0] {
        let params = DiscParams { opening, max_distance: 1.0 };
        let under: Vec<f32> = (1..=MAX_PASSES)
            .map(|passes| {
                let w = disc_passes(&tree, passes, &params).unwrap();
                let leaf = element_pass(&tree, w.as_deref(), &params);
                assert!(leaf.iter().all(|a| a.is_finite() && (0.0..=1.0).contains(a)));
                disc_ambient(disc_gather(&tree.nodes, w.as_deref(), Vec3::ZERO, Vec3::Y, u32::MAX, &params))
            })
            .collect();
        // One occluder layer: the first pass is close to the exact value.
        assert!((under[0] - exact).abs() < 0.15, "opening {opening}: pass 1 {} vs exact {exact}", under[0]);
        // Where the method fails: the plate's underside is shadowed by the
        // floor itself, so the second pass discounts it and the floor under
        // the plate comes out far too light; the third pass swings back.
        assert!(under[1] > exact + 0.3, "opening {opening}: pass 2 {} vs exact {exact}", under[1]);
        assert!(under[0] < under[2] && under[2] < under[1], "opening {opening}: {under:?}");
    }
}

#[test]
fn zero_area_and_degenerate_elements_occlude_nothing() {
    // A collapsed triangle and a vertex no triangle uses.
    let p = [[0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.3, 1.0, 0.0]];
    let els = elements_from_triangles(&p, &[[0.0, 0.0, 0.0]; 4], &[0, 1, 2], Mat4::IDENTITY).unwrap();
    assert!(els.iter().all(|e| e.area == 0.0 && e.normal.is_finite()));
    let tree = DiscTree::build(&els).unwrap();
    let params = DiscParams { opening: 2.0, max_distance: 5.0 };
    assert_eq!(disc_gather(&tree.nodes, None, Vec3::ZERO, Vec3::Y, u32::MAX, &params), 0.0);
    assert!(element_pass(&tree, None, &params).iter().all(|&a| a == 1.0));
}

#[test]
fn bad_inputs_are_errors_that_say_what_to_do() {
    let messages = [
        elements_from_triangles(&[[0.0; 3]], &[[0.0; 3]], &[0, 0, 3], Mat4::IDENTITY).unwrap_err(),
        elements_from_triangles(&[[0.0; 3]], &[[0.0; 3]], &[0, 0], Mat4::IDENTITY).unwrap_err(),
        elements_from_triangles(&[[0.0; 3]], &[], &[], Mat4::IDENTITY).unwrap_err(),
        elements_from_triangles(&[[f32::NAN, 0.0, 0.0]], &[[0.0; 3]], &[], Mat4::IDENTITY).unwrap_err(),
        DiscTree::build(&[]).unwrap_err(),
        DiscParams { opening: -1.0, max_distance: 1.0 }.validate().unwrap_err(),
        DiscParams { opening: 1.0, max_distance: 0.0 }.validate().unwrap_err(),
        DiscParams { opening: 1.0, max_distance: f32::NAN }.validate().unwrap_err(),
        disc_passes(
            &DiscTree::build(&elements(&[grid(1, 1.0, 0.0, 1.0)])).unwrap(),
            4,
            &DiscParams { opening: 1.0, max_distance: 1.0 },
        )
        .unwrap_err(),
    ];
    assert!(matches!(messages[0], AoError::Index { triangle: 0, index: 3, vertices: 1 }));
    insta::assert_snapshot!(messages.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"));
}

#[test]
fn reference_values() {
    // A small tree and the form factor at fixed configurations, to catch
    // any change to either.
    let els = elements(&[grid(1, 1.0, 0.0, 1.0), grid(1, 0.5, 0.4, -1.0)]);
    let tree = DiscTree::build(&els).unwrap();
    let mut s = String::new();
    for (i, n) in tree.nodes.iter().enumerate() {
        s += &format!(
            "node {i}: p {:?} area {:.4} normal {:?} radius {:.4} skip {} first {} count {}\n",
            n.position.map(|x| (x * 1e4).round() / 1e4),
            n.area,
            n.normal.map(|x| (x * 1e4).round() / 1e4),
            n.radius,
            n.skip,
            n.first,
            n.count
        );
    }
    for (name, p, n, d) in [
        ("face on, d = 1", Vec3::ZERO, Vec3::Y, disc(Vec3::Y, -Vec3::Y, 0.5)),
        ("45 degrees off axis", Vec3::ZERO, Vec3::Y, disc(Vec3::new(1.0, 1.0, 0.0), -Vec3::Y, 0.5)),
        ("a closed group (m = 0)", Vec3::ZERO, Vec3::Y, disc(Vec3::new(0.0, 2.0, 0.0), Vec3::ZERO, 4.0)),
    ] {
        s += &format!("{name}: {:.6}\n", disc_occlusion(p, n, &d));
    }
    insta::assert_snapshot!(s);
}

/// A group that straddles the maximum distance is one disc only at
/// [`STRADDLE`] times the opening's distance, not taken whole or dropped
/// by where its centre falls: two discs facing a receiver, one inside the
/// distance and one outside, whose group is far enough to be one disc by
/// the opening alone, not by twice it, and has its centre outside.
#[test]
fn a_group_across_the_maximum_distance_counts_only_its_elements_inside() {
    let near = disc(Vec3::new(0.0, 0.4, 0.0), -Vec3::Y, 0.01);
    let far = disc(Vec3::new(0.0, 0.8, 0.0), -Vec3::Y, 0.01);
    let tree = DiscTree::build(&[
        Element { position: near.position.into(), normal: -Vec3::Y, area: 0.01 },
        Element { position: far.position.into(), normal: -Vec3::Y, area: 0.01 },
    ])
    .unwrap();
    let (r, d) = (tree.nodes[0].radius, Vec3::from(tree.nodes[0].position).length());
    let opening = 1.5;
    assert!(opening * r < d && d < STRADDLE * opening * r, "radius {r} at {d}: one disc by the opening alone");
    let params = DiscParams { opening, max_distance: 0.5 };
    let got = disc_gather(&tree.nodes, None, Vec3::ZERO, Vec3::Y, u32::MAX, &params);
    let want = disc_occlusion(Vec3::ZERO, Vec3::Y, &near);
    assert!((got - want).abs() <= 1e-6 * want, "{got} against the near disc's {want}");
    // Wholly inside, the same group is one disc.
    let inside = DiscParams { opening, max_distance: 2.0 };
    let got = disc_gather(&tree.nodes, None, Vec3::ZERO, Vec3::Y, u32::MAX, &inside);
    assert_eq!(got, disc_occlusion(Vec3::ZERO, Vec3::Y, &tree.nodes[0]));
}
