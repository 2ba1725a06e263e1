// The accumulation of depth of field in f32: each pinhole frame is added to
// a storage buffer with its weight, and the sum is written out once. Adding
// 64 frames by blending into half floats rounds at every addition and
// darkened the image by most of an 8-bit step.

struct Accumulate {
    // x the frame's weight, y 1 for the first frame (which replaces), z the width.
    params: vec4<f32>,
}

@group(0) @binding(0) var<uniform> accumulate: Accumulate;
@group(0) @binding(1) var frame: texture_2d<f32>;
@group(0) @binding(2) var<storage, read_write> sum: array<vec4<f32>>;
@group(0) @binding(3) var resolved: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8)
fn cs_add(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(frame);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    let i = id.y * size.x + id.x;
    let c = textureLoad(frame, vec2<i32>(id.xy), 0) * accumulate.params.x;
    sum[i] = select(sum[i] + c, c, accumulate.params.y == 1.0);
}

@compute @workgroup_size(8, 8)
fn cs_resolve(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(resolved);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    textureStore(resolved, vec2<i32>(id.xy), vec4<f32>(sum[id.y * size.x + id.x].rgb, 1.0));
}
