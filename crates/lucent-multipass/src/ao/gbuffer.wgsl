// The geometry pass of the AO demo: what the screen-space passes read, per
// pixel, instead of lighting it. The view-space unit normal facing the
// camera (and in w the AO interpolated from the vertices, where that is
// how it is computed) and the albedo for the final image; positions come from the depth
// buffer (GL cannot render to 32-bit float colour targets, and the depth's
// precision is ample).

struct GObject {
    clip_from_object: mat4x4<f32>,
    view_from_object: mat4x4<f32>,
    normal_from_object: mat3x3<f32>,
    albedo: vec4<f32>,
}

@group(0) @binding(0) var<uniform> object: GObject;

struct GVarying {
    @builtin(position) clip: vec4<f32>,
    @location(0) view_position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) ao: f32,
}

// `ao` is the vertex's disc AO when the AO is interpolated from the
// vertices, 1 otherwise.
@vertex
fn vs_gbuffer(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(4) ao: f32) -> GVarying {
    var out: GVarying;
    out.clip = object.clip_from_object * vec4<f32>(position, 1.0);
    out.view_position = (object.view_from_object * vec4<f32>(position, 1.0)).xyz;
    out.normal = object.normal_from_object * normal;
    out.ao = ao;
    return out;
}

struct GTargets {
    @location(0) normal: vec4<f32>,
    @location(1) albedo: vec4<f32>,
}

// The unit view-space normal, turned to the camera. A zero interpolated
// normal (opposite vertex normals) falls back to the face's own, from the
// position's derivatives.
fn facing_normal(in: GVarying, front: bool) -> vec3<f32> {
    var n = in.normal;
    let face = cross(dpdx(in.view_position), dpdy(in.view_position));
    if !(dot(n, n) > 1e-20) {
        n = face;
    }
    n = n * inverseSqrt(max(dot(n, n), 1e-30));
    if !front {
        n = -n;
    }
    return n;
}

@fragment
fn fs_gbuffer(in: GVarying, @builtin(front_facing) front: bool) -> GTargets {
    let n = facing_normal(in, front);
    var out: GTargets;
    out.normal = vec4<f32>(n, clamp(in.ao, 0.0, 1.0));
    out.albedo = object.albedo;
    return out;
}
