// Evaluates `shade` (bound to one model by shader.rs) on arbitrary inputs,
// so GPU results can be compared with the f64 CPU references.

struct Sample {
    surface: Surface,
    material: Material,
    lights: Lights,
}

@group(0) @binding(0) var<storage, read> samples: array<Sample>;
@group(0) @binding(1) var<storage, read_write> results: array<vec4<f32>>;
@group(0) @binding(2) var material_texture: texture_2d<f32>;
@group(0) @binding(3) var material_sampler: sampler;
@group(0) @binding(4) var normal_texture: texture_2d<f32>;
@group(0) @binding(5) var normal_sampler: sampler;
@group(0) @binding(6) var environment_texture: texture_cube<f32>;
@group(0) @binding(7) var environment_sampler: sampler;
@group(0) @binding(8) var shadow_map: texture_depth_2d;
@group(0) @binding(9) var shadow_sampler: sampler_comparison;
@group(0) @binding(10) var shadow_depths: texture_2d<f32>;
@group(0) @binding(11) var shadow_moments: texture_2d<f32>;
@group(0) @binding(12) var shadow_moments_sampler: sampler;
// The models read `lights` at module scope; each invocation copies its own
// sample's lights here first: the probe checks accuracy, and a pass reads
// its uniform in place instead.
var<private> lights: Lights;

@compute @workgroup_size(64)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&samples)) {
        return;
    }
    lights = samples[i].lights;
    results[i] = vec4<f32>(shade(samples[i].surface, samples[i].material), 1.0);
}
