//! Snapshots of the procedural meshes and of every loader error message, so
//! that a change to either is seen and reviewed.

mod common;

use common::{bad_inputs, kind, scratch};
use lucent_scene::Mesh;
use std::fmt::Write;

/// Fixed precision with negative zero folded, so that snapshots are stable.
fn num(v: f32) -> String {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    format!("{v:>7.4}")
}

fn nums(v: &[f32]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(",")
}

/// Counts, bounds, the first triangles, and the vertices they use plus the
/// last vertex: enough to see the layout, the winding and the frames.
fn summary(m: &Mesh) -> String {
    let mut s = String::new();
    let b = m.bounds().expect("non-empty");
    writeln!(s, "{}: {} vertices, {} triangles", m.name, m.vertices.len(), m.triangle_count()).unwrap();
    writeln!(s, "bounds ({}) .. ({})", nums(&b.min.to_array()), nums(&b.max.to_array())).unwrap();
    let triangles: Vec<_> = m.indices.chunks_exact(3).take(2).collect();
    writeln!(s, "first triangles {triangles:?}").unwrap();
    let mut shown: Vec<usize> = triangles.concat().iter().map(|&i| i as usize).collect();
    shown.push(m.vertices.len() - 1);
    shown.sort_unstable();
    shown.dedup();
    for i in shown {
        let v = &m.vertices[i];
        writeln!(
            s,
            "v{i:<3} p({}) n({}) uv({}) t({})",
            nums(&v.position),
            nums(&v.normal),
            nums(&v.uv),
            nums(&v.tangent)
        )
        .unwrap();
    }
    s
}

#[test]
fn procedural_meshes() {
    let meshes = [Mesh::sphere(1.0, 8, 4), Mesh::torus(2.0, 0.5, 6, 4), Mesh::plane(2.0, 1.0, 2), Mesh::cube(1.0)];
    insta::assert_snapshot!(meshes.iter().map(summary).collect::<Vec<_>>().join("\n"));
}

#[test]
fn loader_error_messages() {
    let dir = scratch("error_messages");
    let mut s = String::new();
    for (what, _, result) in bad_inputs(&dir) {
        let message = match result {
            Ok(_) => "loaded".to_owned(),
            Err(e) => format!("{}: {e}", kind(&e)),
        };
        writeln!(s, "{what}\n  {}", message.replace(dir.to_str().expect("utf-8 temp dir"), "<tmp>")).unwrap();
    }
    insta::assert_snapshot!(s);
}

/// What each typed shadow setting hands the models: lucent-light's filter
/// code and taps, its bias scheme and amount, and the PCSS radius and VSM
/// bleed reduction, which only their own filter carries (the others read
/// none, so none is passed). Reviewed: PCSS keeps its 7x7 search and
/// filter, the slope scheme's amount is 0 (its offset is in the map).
#[test]
fn shadow_settings_as_the_models_see_them() {
    use lucent_scene::{ShadowBias, ShadowFilter, ShadowLight};
    let projector = lucent_projector::Projector::perspective(
        glam::Vec3::new(0.0, 4.0, 0.0),
        glam::Vec3::ZERO,
        glam::Vec3::Z,
        1.0,
        1.0,
        0.5,
        10.0,
    )
    .unwrap();
    let filters = [
        ShadowFilter::Nearest,
        ShadowFilter::Hardware,
        ShadowFilter::Pcf { taps: 5 },
        ShadowFilter::Pcss { light_radius: 0.15 },
        ShadowFilter::Vsm { blur: 2, bleed_reduction: 0.2 },
    ];
    let biases = [
        ShadowBias::Constant(0.05),
        ShadowBias::Slope { units: 10, slope_scale: 2.5 },
        ShadowBias::NormalOffset(1.5),
        ShadowBias::Adaptive(0.01),
    ];
    let eye = lucent_math::Frame::default();
    let mut lines = Vec::new();
    for (filter, bias) in filters.iter().zip(biases.iter().cycle()) {
        let l = ShadowLight { projector, size: 512, filter: *filter, bias: *bias, depth_test: true }.lookup(&eye);
        lines.push(format!(
            "{filter:?} / {bias:?}: filter {} taps {} scheme {} amount {} radius {} bleed {}",
            l.filter as u32, l.kernel, l.scheme as u32, l.bias, l.light_radius, l.bleed_reduction
        ));
    }
    insta::assert_snapshot!(lines.join("\n"));
}
