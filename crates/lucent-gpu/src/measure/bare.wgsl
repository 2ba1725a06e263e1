// The bare twin of a frame's counted work (bare.rs): full-screen passes
// whose every fragment does a given number of arithmetic iterations and
// texture fetches, nothing else. The loops' results feed the output, so
// no compiler can drop them.

struct Bare {
    // Loop trips of the arithmetic (BARE_ALU_PER_ITERATION operations each).
    iterations: u32,
    // Texture fetches (one textureSampleLevel each, plus its loop's own arithmetic).
    fetches: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(0) var<uniform> bare: Bare;
@group(0) @binding(1) var bare_image: texture_2d<f32>;
@group(0) @binding(2) var bare_sampler: sampler;

@vertex
fn vs_fullscreen(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u)) * 2.0 - 1.0;
    return vec4<f32>(xy, 0.0, 1.0);
}

@fragment
fn fs_bare(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    var a = vec4<f32>(position.xy * 0.001, 0.25, 0.5);
    for (var i = 0u; i < bare.iterations; i++) {
        a = a * 0.999 + vec4<f32>(0.001);
    }
    for (var j = 0u; j < bare.fetches; j++) {
        a = a + textureSampleLevel(bare_image, bare_sampler, a.xy, 0.0);
    }
    return a;
}
