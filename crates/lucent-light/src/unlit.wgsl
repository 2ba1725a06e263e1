// A texture sent straight to the framebuffer, tinted by the material
// colour; twin of unlit.rs.

fn unlit(uv: vec2<f32>, uv_grad: vec4<f32>, material: Material, albedo: texture_2d<f32>, albedo_sampler: sampler) -> vec3<f32> {
    return material.color * textureSampleGrad(albedo, albedo_sampler, uv, uv_grad.xy, uv_grad.zw).rgb;
}
