// A textured shiny surface, specular before or after texturing; twin of
// textured.rs. options[0]: the sum, SPECULAR_SUM_SINGLE or
// SPECULAR_SUM_SEPARATE (textured.rs's SpecularSum). The texture is read at
// the mip level uv_grad (d uv/dx in xy, d uv/dy in zw) selects.

const SPECULAR_SUM_SINGLE: u32 = 0u;
const SPECULAR_SUM_SEPARATE: u32 = 1u;

fn textured(
    normal: vec3<f32>,
    position: vec3<f32>,
    uv: vec2<f32>,
    uv_grad: vec4<f32>,
    material: Material,
    albedo: texture_2d<f32>,
    albedo_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let texel = material.color * textureSampleGrad(albedo, albedo_sampler, uv, uv_grad.xy, uv_grad.zw).rgb;
    var diffuse = lights.ambient.rgb;
    var specular = vec3<f32>(0.0);
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        diffuse += light.color.rgb * lambert(n, l);
        specular += light.color.rgb * phong(n, l, v, material.exponent) * material.specular;
    }
    if (material.options.x == SPECULAR_SUM_SEPARATE) {
        return texel * diffuse + specular;
    }
    return texel * (diffuse + specular);
}
