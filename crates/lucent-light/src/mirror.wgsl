// Environment mapping: the cube-map lookup along an eye-space direction, the
// mirror along B(v) and the skybox along the view ray; twin of mirror.rs,
// which documents the frame change and the guards. Needs common.wgsl.

// options.x of mirror and skybox: turn the eye-space direction into the world
// frame (0), or use it as it is, as the lecture's e-map shader does (1).
const ENV_FRAME_WORLD: u32 = 0u;
const ENV_FRAME_EYE: u32 = 1u;

fn environment_direction(dir_eye: vec3<f32>, frame: u32) -> vec3<f32> {
    var d = safe_normalize(dir_eye);
    if (all(d == vec3<f32>(0.0))) {
        d = vec3<f32>(0.0, 0.0, -1.0);
    }
    if (frame == ENV_FRAME_EYE) {
        return d;
    }
    return lights.environment * d;
}

// Level 0 of the cube map, as the CPU twin samples it.
fn environment_sample(
    env: texture_cube<f32>,
    env_sampler: sampler,
    dir_eye: vec3<f32>,
    frame: u32,
) -> vec3<f32> {
    return textureSampleLevel(env, env_sampler, environment_direction(dir_eye, frame), 0.0).rgb;
}

fn mirror(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let frame = material.options.x;
    var dir = environment_direction(bounce(v, n), frame);
    if (frame != ENV_FRAME_EYE) {
        dir = parallax_direction(position, dir);
    }
    return material.color * textureSampleLevel(env, env_sampler, dir, 0.0).rgb;
}

// Twin of mirror.rs's parallax_direction (Lagarde 2012, a box proxy).
fn parallax_far(d: f32, p: f32, lo: f32, hi: f32) -> f32 {
    if (d > 0.0) {
        return (hi - p) / d;
    }
    if (d < 0.0) {
        return (lo - p) / d;
    }
    // No wall ahead on this axis: larger than any real distance.
    return 3.4e38;
}

fn parallax_direction(p_eye: vec3<f32>, dir: vec3<f32>) -> vec3<f32> {
    if (lights.proxy_min.w != 1.0) {
        return dir;
    }
    let p = lights.environment * p_eye + lights.eye_world.xyz;
    let inside = all(p >= lights.proxy_min.xyz) && all(p <= lights.proxy_max.xyz);
    if (!inside) {
        return dir;
    }
    let t = min(
        parallax_far(dir.x, p.x, lights.proxy_min.x, lights.proxy_max.x),
        min(
            parallax_far(dir.y, p.y, lights.proxy_min.y, lights.proxy_max.y),
            parallax_far(dir.z, p.z, lights.proxy_min.z, lights.proxy_max.z),
        ),
    );
    if (t >= 3.0e38) {
        return dir;
    }
    let d = safe_normalize(p + t * dir - lights.probe.xyz);
    if (all(d == vec3<f32>(0.0))) {
        return dir;
    }
    return d;
}

fn skybox(
    position: vec3<f32>,
    material: Material,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    return material.color * environment_sample(env, env_sampler, position, material.options.x);
}
