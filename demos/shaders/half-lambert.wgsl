// An example for `--shader`: Valve's half-Lambert in place of the lecture's
// Lambert, for the demos whose model calls `lambert` (diffuse, shiny, the
// material chart, hwshadowmap's `shadowed`, ...):
//
//     cargo xtask demo diffuse --window --shader demos/shaders/half-lambert.wgsl
//
// A function here takes the place of lucent-light's function of the same
// name, so it keeps that function's signature (lambert's is in
// crates/lucent-light/src/diffuse.wgsl). It may call lucent-light's
// functions (safe_normalize, to_light, ...) and functions of its own, which
// are added beside it. The window watches this file: save an edit and it is
// validated and drawn, or its error is shown while the last good pipelines
// keep drawing.

fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return half_wrap(dot(n, l));
}

// (n.l + 1) / 2, squared: light wraps past the terminator, as in Half-Life.
fn half_wrap(cosine: f32) -> f32 {
    let h = 0.5 * cosine + 0.5;
    return h * h;
}
