// A textured shiny surface, specular before or after texturing; twin of
// textured.rs. options[0]: 0 = single sum, 1 = separate specular.

fn textured(
    normal: vec3<f32>,
    position: vec3<f32>,
    uv: vec2<f32>,
    material: Material,
    lights: Lights,
    albedo: texture_2d<f32>,
    albedo_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let texel = material.color * textureSampleLevel(albedo, albedo_sampler, uv, 0.0).rgb;
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        diffuse += light.color.rgb * lambert(n, l);
        specular += light.color.rgb * phong(n, l, v, material.exponent) * material.specular;
    }
    if (material.options.x == 1u) {
        return texel * diffuse + specular;
    }
    return texel * (diffuse + specular);
}
