// The fixed-function material of the material chart; twin of classic.rs.
// params.xyz = ambient reflectance, color = diffuse, specular, exponent.

fn classic(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    var out = material.params.xyz * lights.ambient.rgb;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        out += light.color.rgb * (material.color * lambert(n, l) + material.specular * phong(n, l, v, material.exponent));
    }
    return out;
}
