// Normal mapping: texture rgb read as a tangent-space normal, lit by the
// shiny model; twin of normal_mapped.rs (which has the conventions).
// params.x: strength in [0, 1]; options[0]: 0 = OpenGL map (green up the
// image), 1 = DirectX map (green down the image).

const NORMAL_MAP_OPENGL: u32 = 0u;
const NORMAL_MAP_MIN_LENGTH2: f32 = 1e-4;
const TANGENT_MIN_SIN2: f32 = 1e-6;

fn tangent_space_normal(texel: vec3<f32>, strength: f32, green: u32) -> vec3<f32> {
    var d = texel * 2.0 - vec3<f32>(1.0);
    if (green == NORMAL_MAP_OPENGL) {
        d.y = -d.y;
    }
    let z = vec3<f32>(0.0, 0.0, 1.0);
    let len2 = dot(d, d);
    var unit = z;
    if (len2 >= NORMAL_MAP_MIN_LENGTH2) {
        unit = d * inverseSqrt(len2);
    }
    let m = safe_normalize(z + clamp(strength, 0.0, 1.0) * (unit - z));
    if (all(m == vec3<f32>(0.0))) {
        return z;
    }
    return m;
}

fn perturbed_normal(normal: vec3<f32>, tangent: vec4<f32>, mapped: vec3<f32>) -> vec3<f32> {
    let n = safe_normalize(normal);
    if (all(n == vec3<f32>(0.0))) {
        return n;
    }
    let off = tangent.xyz - n * dot(n, tangent.xyz);
    let along = dot(off, off) > TANGENT_MIN_SIN2 * dot(tangent.xyz, tangent.xyz);
    let t = orthonormal_tangent(select(vec3<f32>(0.0), tangent.xyz, along), n);
    let w = select(1.0, -1.0, tangent.w < 0.0);
    let b = cross(n, t) * w;
    return t * mapped.x + b * mapped.y + n * mapped.z;
}

fn normal_mapped(
    normal: vec3<f32>,
    tangent: vec4<f32>,
    position: vec3<f32>,
    uv: vec2<f32>,
    uv_grad: vec4<f32>,
    material: Material,
    albedo: texture_2d<f32>,
    albedo_sampler: sampler,
    normal_map: texture_2d<f32>,
    normal_sampler: sampler,
) -> vec3<f32> {
    let texel = textureSampleGrad(normal_map, normal_sampler, uv, uv_grad.xy, uv_grad.zw).rgb;
    let mapped = tangent_space_normal(texel, material.params.x, material.options.x);
    let n = perturbed_normal(normal, tangent, mapped);
    let v = safe_normalize(-position);
    let color = material.color * textureSampleGrad(albedo, albedo_sampler, uv, uv_grad.xy, uv_grad.zw).rgb;
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        diffuse += light.color.rgb * lambert(n, l);
        specular += light.color.rgb * phong(n, l, v, material.exponent);
    }
    return color * diffuse + material.specular * specular;
}
