// The element passes of Bunnell's method, appended to disc.wgsl: every
// element's AO from the others (cs_elements, twin of disc.rs
// `element_pass`), then every node's weight from its leaves (cs_nodes, twin
// of `node_pass`) for the next pass.
//
// cs_scatter puts the leaves' AO back in input order (one value per mesh
// vertex) when the AO is interpolated from the vertices instead of
// gathered per pixel.
//
// Both passes write one buffer, leaves first and nodes from `node_offset` on (a
// multiple of 64, so the next pass can bind the node part as its
// `disc_weights`): four storage buffers in all, the most downlevel devices
// allow a stage.

struct DiscPass {
    walk: DiscParams,
    node_offset: u32,
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

@group(0) @binding(2) var<storage, read> disc_elements: array<DiscNode>;
@group(0) @binding(3) var<storage, read_write> disc_ao: array<f32>;
@group(0) @binding(4) var<uniform> disc_pass: DiscPass;
@group(0) @binding(5) var<storage, read> disc_order: array<u32>;
@group(0) @binding(6) var<storage, read_write> disc_vertex_ao: array<f32>;

@compute @workgroup_size(64)
fn cs_elements(@builtin(global_invocation_id) id: vec3<u32>) {
    let k = id.x;
    if k >= disc_pass.walk.count {
        return;
    }
    let e = disc_elements[k];
    disc_ao[k] = disc_ambient(disc_gather(e.position, e.normal, k, disc_pass.walk));
}

fn node_weight(node: DiscNode) -> f32 {
    var sum = 0.0;
    var area = 0.0;
    var plain = 0.0;
    for (var k = node.first; k < node.first + node.count; k += 1u) {
        let v = disc_ao[k];
        sum += disc_elements[k].area * v;
        area += disc_elements[k].area;
        plain += v;
    }
    if area > 0.0 {
        return sum / area;
    }
    return plain / f32(node.count);
}

@compute @workgroup_size(64)
fn cs_nodes(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= disc_pass.walk.count {
        return;
    }
    disc_ao[disc_pass.node_offset + i] = node_weight(disc_nodes[i]);
}

// Each element's AO back in the order of the input elements (the meshes'
// vertices, object after object), for the geometry pass to interpolate:
// twin of tree.rs `DiscTree::input_order`.
@compute @workgroup_size(64)
fn cs_scatter(@builtin(global_invocation_id) id: vec3<u32>) {
    let k = id.x;
    if k >= disc_pass.walk.count {
        return;
    }
    disc_vertex_ao[disc_order[k]] = disc_ao[k];
}
