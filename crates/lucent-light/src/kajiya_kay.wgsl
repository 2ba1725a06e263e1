// Kajiya-Kay anisotropy, analytic and by lookup table; twin of kajiya_kay.rs.

fn brush_direction(tangent: vec3<f32>, n: vec3<f32>, angle: f32) -> vec3<f32> {
    let t = orthonormal_tangent(tangent, n);
    if (angle == 0.0) {
        return t;
    }
    return safe_normalize(cos(angle) * t + sin(angle) * cross(n, t));
}

fn self_shadow(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return clamp(4.0 * dot(n, l), 0.0, 1.0);
}

fn kajiya_kay_terms(cos_l: f32, cos_v: f32, exponent: f32) -> vec2<f32> {
    let sin_l = sqrt(max(1.0 - cos_l * cos_l, 0.0));
    let sin_v = sqrt(max(1.0 - cos_v * cos_v, 0.0));
    return vec2<f32>(sin_l, safe_pow(max(sin_l * sin_v - cos_l * cos_v, 0.0), exponent));
}

fn kajiya_kay(normal: vec3<f32>, tangent: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {
    let n = safe_normalize(normal);
    let t = brush_direction(tangent, n, material.params.x);
    let v = safe_normalize(-position);
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        let k = kajiya_kay_terms(dot(t, l), dot(t, v), material.exponent) * self_shadow(n, l);
        diffuse += light.color.rgb * k.x;
        specular += light.color.rgb * k.y;
    }
    return material.color * diffuse + material.specular * specular;
}

fn aniso_lut_uv(cos_l: f32, cos_v: f32) -> vec2<f32> {
    return vec2<f32>(cos_l, cos_v) * 0.5 + 0.5;
}

fn aniso_lut(
    normal: vec3<f32>,
    tangent: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    lut: texture_2d<f32>,
    lut_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let t = brush_direction(tangent, n, material.params.x);
    let v = safe_normalize(-position);
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        let k = textureSampleLevel(lut, lut_sampler, aniso_lut_uv(dot(t, l), dot(t, v)), 0.0).rg * self_shadow(n, l);
        diffuse += light.color.rgb * k.x;
        specular += light.color.rgb * k.y;
    }
    return material.color * diffuse + material.specular * specular;
}
