// The forward-lit pass: transforms to eye space and shades every fragment
// with `shade`, which shader.rs binds to one lighting model.

struct Camera {
    projection: mat4x4<f32>,
}

struct Object {
    model_view: mat4x4<f32>,
    // Normal matrix (the cofactor of model_view's linear part).
    normal: mat3x3<f32>,
    material: Material,
}

@group(0) @binding(0) var<uniform> camera: Camera;
// Read in place by every model (never copied into a parameter).
@group(0) @binding(1) var<uniform> lights: Lights;
@group(1) @binding(0) var<uniform> object: Object;
// The object's textures (1x1 white, flat and white cube ones by default).
@group(2) @binding(0) var material_texture: texture_2d<f32>;
@group(2) @binding(1) var material_sampler: sampler;
@group(2) @binding(2) var normal_texture: texture_2d<f32>;
@group(2) @binding(3) var normal_sampler: sampler;
@group(2) @binding(4) var environment_texture: texture_cube<f32>;
@group(2) @binding(5) var environment_sampler: sampler;
// The shadow light's depth map (1x1 at the far plane by default) and its
// comparison sampler (LessEqual, linear, clamped).
@group(2) @binding(6) var shadow_map: texture_depth_2d;
@group(2) @binding(7) var shadow_sampler: sampler_comparison;
// The same map as plain floats, for textureLoad (which GLSL cannot do on a
// depth texture).
@group(2) @binding(8) var shadow_depths: texture_2d<f32>;
// Its VSM moments (1x1 at the far plane by default).
@group(2) @binding(9) var shadow_moments: texture_2d<f32>;
@group(2) @binding(10) var shadow_moments_sampler: sampler;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
    @location(3) tangent: vec4<f32>,
}

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) eye_position: vec3<f32>,
    // Not normalised here: the models normalise after interpolation.
    @location(1) eye_normal: vec3<f32>,
    @location(2) eye_tangent: vec4<f32>,
    @location(3) uv: vec2<f32>,
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let eye = object.model_view * vec4<f32>(in.position, 1.0);
    var out: VertexOut;
    out.clip = camera.projection * eye;
    out.eye_position = eye.xyz;
    out.eye_normal = object.normal * in.normal;
    // Tangents lie in the surface, so they move with the surface (the
    // model-view matrix), not with the normal matrix.
    out.eye_tangent = vec4<f32>((object.model_view * vec4<f32>(in.tangent.xyz, 0.0)).xyz, in.tangent.w);
    out.uv = in.uv;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    // Derivatives of uv across the pixel choose the mip level; they are taken
    // here, in uniform control flow, and handed to the models.
    let s = Surface(in.eye_position, in.eye_normal, in.eye_tangent, in.uv, vec4<f32>(dpdx(in.uv), dpdy(in.uv)));
    return vec4<f32>(shade(s, object.material), 1.0);
}
