//! Planning without a device: culling, lifetimes, pooling, usages,
//! up-to-date persistent resources, and every misuse as an error.

use lucent_graph::wgpu_types::{BufferUsages, TextureFormat, TextureUsages};
use lucent_graph::{Access, BufferAccess, BufferDesc, FrameGraph, GraphError, History, PassStatus, Sub, TextureDesc};

const COLOR: TextureDesc = TextureDesc::d2(256, 256, TextureFormat::Rgba8Unorm);
const DEPTH: TextureDesc = TextureDesc::d2(256, 256, TextureFormat::Depth32Float);
const SHADOW: TextureDesc = TextureDesc::d2(1024, 1024, TextureFormat::Depth32Float);

/// The frame the issue describes: six cube faces, a shadow map, the main
/// pass, a blur and a composite, plus a debug branch nobody reads.
fn sixteen_passes(g: &mut FrameGraph<'_>, cube_key: u64) {
    let cube = g.persistent("reflection cube", TextureDesc::cube(128, TextureFormat::Rgba8Unorm), cube_key);
    let cube_depth = g.transient("cube depth", TextureDesc::d2(128, 128, TextureFormat::Depth32Float));
    let shadow = g.transient("shadow map", SHADOW);
    let depth = g.transient("depth", DEPTH);
    let hdr = g.transient("scene colour", COLOR);
    let bright = g.transient("bright parts", COLOR);
    let blur_a = g.transient("blur a", COLOR);
    let blur_b = g.transient("blur b", COLOR);
    let debug = g.transient("debug view", COLOR);
    let overlay = g.transient("debug overlay", COLOR);
    let screen = g.output("screen", COLOR);
    g.pass("shadow").write(shadow, Sub::All, Access::Depth);
    for face in 0..6 {
        g.pass(&format!("cube face {face}"))
            .read(shadow, Sub::All, Access::Sampled)
            .write(cube, Sub::Face(face), Access::Color)
            .write(cube_depth, Sub::All, Access::Depth);
    }
    g.pass("main")
        .read(shadow, Sub::All, Access::Sampled)
        .read(cube, Sub::All, Access::Sampled)
        .write(hdr, Sub::All, Access::Color)
        .write(depth, Sub::All, Access::Depth);
    g.pass("bright pass").read(hdr, Sub::All, Access::Sampled).write(bright, Sub::All, Access::Color);
    g.pass("blur horizontal").read(bright, Sub::All, Access::Sampled).write(blur_a, Sub::All, Access::Color);
    g.pass("blur vertical").read(blur_a, Sub::All, Access::Sampled).write(blur_b, Sub::All, Access::Color);
    g.pass("debug shadow view").read(shadow, Sub::All, Access::Sampled).write(debug, Sub::All, Access::Color);
    g.pass("debug overlay").read(debug, Sub::All, Access::Sampled).write(overlay, Sub::All, Access::Storage);
    g.pass("composite").read(hdr, Sub::All, Access::Sampled).read(blur_b, Sub::All, Access::Sampled).write(
        screen,
        Sub::All,
        Access::Color,
    );
    g.pass("copy to screen").read(blur_b, Sub::All, Access::CopySrc).write(screen, Sub::All, Access::CopyDst);
    g.pass("present").read(screen, Sub::All, Access::Sampled).side_effect();
}

#[test]
fn a_dead_branch_is_culled_and_transients_share_textures() {
    let mut g = FrameGraph::new();
    let scene = g.transient("scene", COLOR);
    let bloom = g.transient("bloom", COLOR);
    let unused = g.transient("unused", COLOR);
    let screen = g.output("screen", COLOR);
    g.pass("draw").write(scene, Sub::All, Access::Color);
    g.pass("dead branch").read(scene, Sub::All, Access::Sampled).write(unused, Sub::All, Access::Color);
    g.pass("bloom").read(scene, Sub::All, Access::Sampled).write(bloom, Sub::All, Access::Color);
    g.pass("tonemap").read(bloom, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
    let plan = g.compile(&History::default()).unwrap();
    assert_eq!(plan.passes[1].status, PassStatus::Culled);
    assert_eq!(plan.executed().count(), 3);
    // scene lives in passes 0..=2, bloom in 2..=3: they overlap, so two textures.
    assert_ne!(plan.resources[0].physical, plan.resources[1].physical);
    insta::assert_snapshot!(plan.to_string());
}

#[test]
fn disjoint_spans_share_one_physical_texture() {
    let mut g = FrameGraph::new();
    let a = g.transient("a", COLOR);
    let b = g.transient("b", COLOR);
    let c = g.transient("c", COLOR);
    let screen = g.output("screen", COLOR);
    g.pass("write a").write(a, Sub::All, Access::Color);
    g.pass("a to b").read(a, Sub::All, Access::Sampled).write(b, Sub::All, Access::Color);
    g.pass("b to c").read(b, Sub::All, Access::Sampled).write(c, Sub::All, Access::Color);
    g.pass("c to screen").read(c, Sub::All, Access::Sampled).write(screen, Sub::All, Access::Color);
    let plan = g.compile(&History::default()).unwrap();
    // a (0..=1) and c (2..=3) never overlap: they share; b overlaps both.
    assert_eq!(plan.resources[0].physical, plan.resources[2].physical);
    assert_ne!(plan.resources[0].physical, plan.resources[1].physical);
    assert_eq!(plan.physical.len(), 3, "a+c, b, screen");
    let shared = &plan.physical[plan.resources[0].physical.unwrap()];
    assert_eq!(shared.usage, TextureUsages::RENDER_ATTACHMENT | TextureUsages::TEXTURE_BINDING);
    insta::assert_snapshot!(plan.to_string());
}

#[test]
fn the_sixteen_pass_frame() {
    let mut g = FrameGraph::new();
    sixteen_passes(&mut g, 7);
    assert_eq!(g.pass_count(), 16);
    let plan = g.compile(&History::default()).unwrap();
    assert_eq!(plan.count(PassStatus::Culled), 2, "the debug branch");
    insta::assert_snapshot!(plan.to_string());
}

#[test]
fn a_persistent_cube_is_redrawn_only_when_its_inputs_change() {
    let mut history = History::default();
    let frame = |key, history: &History| {
        let mut g = FrameGraph::new();
        sixteen_passes(&mut g, key);
        g.compile(history).unwrap()
    };
    // First frame: nothing is kept yet, so the six faces run.
    let first = frame(7, &history);
    assert_eq!(first.count(PassStatus::UpToDate), 0);
    assert!((1..=6).all(|i| first.passes[i].status == PassStatus::Run));
    first.commit(&mut history);
    // Same inputs: the faces are skipped, and the main pass reads last frame's cube.
    let second = frame(7, &history);
    assert_eq!(second.count(PassStatus::UpToDate), 6);
    assert_eq!(second.passes[7].status, PassStatus::Run);
    insta::assert_snapshot!(second.to_string());
    second.commit(&mut history);
    // Something moved: the key changes and the faces run again.
    let third = frame(8, &history);
    assert_eq!(third.count(PassStatus::UpToDate), 0);
    assert!((1..=6).all(|i| third.passes[i].status == PassStatus::Run));
}

#[test]
fn misuse_is_reported_at_compile_time() {
    let mut errors = Vec::new();
    // Reading a resource nobody writes.
    let mut g = FrameGraph::new();
    let a = g.transient("a", COLOR);
    let s = g.output("screen", COLOR);
    g.pass("blit").read(a, Sub::All, Access::Sampled).write(s, Sub::All, Access::Color);
    errors.push(g.compile(&History::default()).unwrap_err());
    // Writing one resource twice in one pass (a face and the whole cube).
    let mut g = FrameGraph::new();
    let cube = g.output("cube", TextureDesc::cube(64, TextureFormat::Rgba8Unorm));
    g.pass("faces").write(cube, Sub::Face(2), Access::Color).write(cube, Sub::All, Access::Color);
    errors.push(g.compile(&History::default()).unwrap_err());
    // A pass reading what it writes.
    let mut g = FrameGraph::new();
    let a = g.output("a", COLOR);
    g.pass("feedback").read(a, Sub::All, Access::Sampled).write(a, Sub::All, Access::Color);
    errors.push(g.compile(&History::default()).unwrap_err());
    // A pass reading what only a later pass writes.
    let mut g = FrameGraph::new();
    let a = g.transient("a", COLOR);
    let b = g.transient("b", COLOR);
    let s = g.output("screen", COLOR);
    g.pass("first").read(b, Sub::All, Access::Sampled).write(a, Sub::All, Access::Color);
    g.pass("second").read(a, Sub::All, Access::Sampled).write(b, Sub::All, Access::Color);
    g.pass("show").read(a, Sub::All, Access::Sampled).write(s, Sub::All, Access::Color);
    errors.push(g.compile(&History::default()).unwrap_err());
    assert!(matches!(errors[0], GraphError::UnwrittenRead { .. }));
    assert!(matches!(errors[1], GraphError::DoubleWrite { .. }));
    assert!(matches!(errors[2], GraphError::Cycle { .. }));
    assert!(matches!(errors[3], GraphError::Cycle { .. }));
    insta::assert_snapshot!(errors.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"));
}

/// Descriptors that cannot exist, names used twice, parts a texture does
/// not have and accesses its format forbids: each is a typed error naming
/// the pass and the resource, found before anything reaches wgpu.
#[test]
fn impossible_resources_and_uses_are_typed_errors() {
    let compile = |build: &dyn Fn(&mut FrameGraph<'_>)| {
        let mut g = FrameGraph::new();
        build(&mut g);
        g.compile(&History::default()).unwrap_err()
    };
    let errors = [
        compile(&|g| {
            g.output("empty", TextureDesc::d2(0, 64, TextureFormat::Rgba8Unorm));
        }),
        compile(&|g| {
            g.output("no layers", TextureDesc { layers: 0, ..COLOR });
        }),
        compile(&|g| {
            // 64x32 has 7 levels (64, 32, ..., 1); 8 cannot exist.
            g.output("long chain", TextureDesc { mip_levels: 8, ..TextureDesc::d2(64, 32, TextureFormat::Rgba8Unorm) });
        }),
        compile(&|g| {
            g.output("same", COLOR);
            g.transient("same", COLOR);
        }),
        compile(&|g| {
            let cube = g.output("cube", TextureDesc::cube(32, TextureFormat::Rgba8Unorm));
            g.pass("seventh face").write(cube, Sub::Face(6), Access::Color);
        }),
        compile(&|g| {
            let t =
                g.output("mipped", TextureDesc { mip_levels: 3, ..TextureDesc::d2(8, 8, TextureFormat::Rgba8Unorm) });
            g.pass("fourth level").write(t, Sub::FaceMip(0, 3), Access::Color);
        }),
        compile(&|g| {
            let d = g.output("colour as depth", COLOR);
            g.pass("depth prepass").write(d, Sub::All, Access::Depth);
        }),
        compile(&|g| {
            let d = g.output("depth as colour", TextureDesc::d2(64, 64, TextureFormat::Depth32Float));
            g.pass("shade").write(d, Sub::All, Access::Color);
        }),
        compile(&|g| {
            let mut other = FrameGraph::new();
            other.output("a", COLOR);
            let foreign = other.output("b", COLOR);
            g.output("screen", COLOR);
            g.pass("blit").write(foreign, Sub::All, Access::Color);
        }),
        compile(&|g| {
            g.output_buffer("odd", BufferDesc::bytes(6));
        }),
        compile(&|g| {
            g.output_buffer("nothing", BufferDesc::bytes(0));
        }),
        compile(&|g| {
            // A texture handle of another graph whose index is a buffer here.
            let mut other = FrameGraph::new();
            let foreign = other.output("texture", COLOR);
            g.output_buffer("results", BufferDesc::bytes(64));
            g.pass("shade").write(foreign, Sub::All, Access::Color);
        }),
        compile(&|g| {
            // And a buffer handle whose index is a texture here.
            let mut other = FrameGraph::new();
            let foreign = other.output_buffer("buffer", BufferDesc::bytes(64));
            g.output("screen", COLOR);
            g.pass("copy").write_buffer(foreign, BufferAccess::CopyDst);
        }),
    ];
    let kinds: Vec<&str> = errors
        .iter()
        .map(|e| match e {
            GraphError::BadDescriptor { .. } => "BadDescriptor",
            GraphError::DuplicateName { .. } => "DuplicateName",
            GraphError::OutOfRange { .. } => "OutOfRange",
            GraphError::WrongFormat { .. } => "WrongFormat",
            GraphError::ForeignResource { .. } => "ForeignResource",
            GraphError::BadBuffer { .. } => "BadBuffer",
            GraphError::WrongKind { .. } => "WrongKind",
            _ => "other",
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "BadDescriptor",
            "BadDescriptor",
            "BadDescriptor",
            "DuplicateName",
            "OutOfRange",
            "OutOfRange",
            "WrongFormat",
            "WrongFormat",
            "ForeignResource",
            "BadBuffer",
            "BadBuffer",
            "WrongKind",
            "WrongKind"
        ]
    );
    insta::assert_snapshot!(errors.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n"));
    // The full chain itself is fine, as are the last face and level.
    let mut g = FrameGraph::new();
    let t = g.output("chain", TextureDesc { mip_levels: 7, ..TextureDesc::d2(64, 32, TextureFormat::Rgba8Unorm) });
    let cube = g.output("cube", TextureDesc::cube(32, TextureFormat::Rgba8Unorm));
    g.pass("last level").write(t, Sub::Mip(6), Access::Color);
    g.pass("last face").write(cube, Sub::Face(5), Access::Color);
    assert_eq!(g.compile(&History::default()).unwrap().executed().count(), 2);
}

#[test]
fn faces_and_mips_are_separate_parts() {
    assert!(!Sub::Face(0).overlaps(Sub::Face(1)));
    assert!(Sub::Face(0).overlaps(Sub::All));
    assert!(Sub::Mip(1).overlaps(Sub::Face(3)));
    assert!(!Sub::FaceMip(1, 0).overlaps(Sub::FaceMip(1, 1)));
    assert!(!Sub::FaceMip(1, 0).overlaps(Sub::Face(2)));
    // Six passes each writing its own face of one cube are fine.
    let mut g = FrameGraph::new();
    let cube = g.output("cube", TextureDesc::cube(32, TextureFormat::Rgba8Unorm));
    for f in 0..6 {
        g.pass(&format!("face {f}")).write(cube, Sub::Face(f), Access::Color);
    }
    assert_eq!(g.compile(&History::default()).unwrap().executed().count(), 6);
}

/// Buffers take part in the graph as textures do: a pass reading a buffer
/// depends on the pass that wrote it, a chain nothing reads is culled,
/// transient buffers of one size with disjoint lifetimes share memory, and
/// each physical buffer's usages are the union of its accesses.
#[test]
fn buffers_are_planned_culled_and_pooled_like_textures() {
    let mut g = FrameGraph::new();
    let elements = g.transient_buffer("elements", BufferDesc::bytes(4096));
    let nodes = g.transient_buffer("nodes", BufferDesc::bytes(1024));
    let occlusion = g.transient_buffer("occlusion", BufferDesc::bytes(4096));
    let unused = g.transient_buffer("debug copy", BufferDesc::bytes(4096));
    let results = g.output_buffer("results", BufferDesc::bytes(4096));
    let screen = g.output("screen", COLOR);
    g.pass("elements").write_buffer(elements, BufferAccess::Storage);
    g.pass("nodes").read_buffer(elements, BufferAccess::Storage).write_buffer(nodes, BufferAccess::Storage);
    g.pass("debug").read_buffer(nodes, BufferAccess::CopySrc).write_buffer(unused, BufferAccess::CopyDst);
    g.pass("gather").read_buffer(nodes, BufferAccess::Storage).write_buffer(occlusion, BufferAccess::Storage);
    g.pass("copy out").read_buffer(occlusion, BufferAccess::CopySrc).write_buffer(results, BufferAccess::CopyDst);
    g.pass("shade").read_buffer(occlusion, BufferAccess::Storage).write(screen, Sub::All, Access::Color);
    let plan = g.compile(&History::default()).unwrap();
    let status: Vec<PassStatus> = plan.passes.iter().map(|p| p.status).collect();
    assert_eq!(
        status,
        [PassStatus::Run, PassStatus::Run, PassStatus::Culled, PassStatus::Run, PassStatus::Run, PassStatus::Run]
    );
    // "elements" ends at pass 1 and "occlusion" starts at pass 3: one buffer.
    assert_eq!(plan.resources[0].physical, plan.resources[2].physical);
    assert_eq!(plan.resources[3].physical, None, "the culled pass's buffer is never made");
    assert_eq!(plan.buffers.len(), 3, "elements+occlusion, nodes, results");
    let shared = &plan.buffers[plan.resources[0].physical.unwrap()];
    assert_eq!(shared.usage, BufferUsages::STORAGE | BufferUsages::COPY_SRC);
    assert_eq!(plan.physical.len(), 1, "buffers take no texture");
    insta::assert_snapshot!(plan.to_string());
}

/// A multisampled texture is a 2D attachment of 2, 4, 8 or 16 samples:
/// another count, layers or levels are a `BadDescriptor`, and sampling or
/// copying it (instead of its resolve) a `WrongFormat` that says to resolve
/// it; drawn into and resolved, it plans, and its plan shows the samples.
#[test]
fn multisampled_textures_are_attachments_only() {
    let msaa = TextureDesc::d2(64, 64, TextureFormat::Rgba8Unorm).multisampled(4);
    let compile = |build: &dyn Fn(&mut FrameGraph<'_>)| {
        let mut g = FrameGraph::new();
        build(&mut g);
        g.compile(&History::default())
    };
    let three = compile(&|g| {
        g.output("three", TextureDesc::d2(64, 64, TextureFormat::Rgba8Unorm).multisampled(3));
    });
    assert!(matches!(&three, Err(GraphError::BadDescriptor { reason, .. }) if reason.contains("1, 2, 4, 8 or 16")));
    let cube = compile(&|g| {
        g.output("cube", TextureDesc::cube(64, TextureFormat::Rgba8Unorm).multisampled(4));
    });
    assert!(matches!(&cube, Err(GraphError::BadDescriptor { reason, .. }) if reason.contains("one layer")));
    for access in [Access::Sampled, Access::CopySrc, Access::Storage] {
        let sampled = compile(&|g| {
            let t = g.transient("samples", msaa);
            let out = g.output("screen", COLOR);
            g.pass("draw").write(t, Sub::All, Access::Color);
            g.pass("blur").read(t, Sub::All, access).write(out, Sub::All, Access::Color);
        });
        assert!(
            matches!(&sampled, Err(GraphError::WrongFormat { fix, format, .. }) if fix.contains("resolve") && format.contains("4 samples")),
            "{access:?}: {sampled:?}"
        );
    }
    let plan = compile(&|g| {
        let t = g.transient("samples", msaa);
        let out = g.output("screen", TextureDesc::d2(64, 64, TextureFormat::Rgba8Unorm));
        g.pass("draw").write(t, Sub::All, Access::Color);
        g.pass("resolve").read(t, Sub::All, Access::Color).write(out, Sub::All, Access::Color);
    })
    .unwrap();
    assert!(plan.to_string().contains("Rgba8Unorm x4 samples"), "{plan}");
}
