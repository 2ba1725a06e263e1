// The lecture's diffuse (Lambert) model; twin of diffuse.rs.

fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 {
    return max(0.0, dot(n, l));
}

fn diffuse(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {
    let n = safe_normalize(normal);
    var light = lights.ambient.rgb;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let l = lights.items[i];
        light += l.color.rgb * lambert(n, to_light(l, position));
    }
    return material.color * light;
}
