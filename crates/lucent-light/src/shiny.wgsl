// The lecture's shiny (Phong) model; twin of shiny.rs.

fn phong(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, exponent: f32) -> f32 {
    if (all(n == vec3<f32>(0.0))) {
        return 0.0;
    }
    let r = safe_normalize(bounce(l, n));
    return safe_pow(max(0.0, dot(r, v)), exponent);
}

fn shiny(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        diffuse += light.color.rgb * lambert(n, l);
        specular += light.color.rgb * phong(n, l, v, material.exponent);
    }
    return material.color * diffuse + material.specular * specular;
}
