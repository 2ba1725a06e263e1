// Environment mapping: the cube-map lookup along an eye-space direction, the
// mirror along B(v) and the skybox along the view ray; twin of mirror.rs,
// which documents the frame change and the guards. Needs common.wgsl.

// options.x of mirror and skybox: turn the eye-space direction into the world
// frame (0), or use it as it is, as the lecture's e-map shader does (1).
const ENV_FRAME_WORLD: u32 = 0u;
const ENV_FRAME_EYE: u32 = 1u;

fn environment_direction(dir_eye: vec3<f32>, lights: Lights, frame: u32) -> vec3<f32> {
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
    lights: Lights,
    frame: u32,
) -> vec3<f32> {
    return textureSampleLevel(env, env_sampler, environment_direction(dir_eye, lights, frame), 0.0).rgb;
}

fn mirror(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    lights: Lights,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    return material.color * environment_sample(env, env_sampler, bounce(v, n), lights, material.options.x);
}

fn skybox(
    position: vec3<f32>,
    material: Material,
    lights: Lights,
    env: texture_cube<f32>,
    env_sampler: sampler,
) -> vec3<f32> {
    return material.color * environment_sample(env, env_sampler, position, lights, material.options.x);
}
