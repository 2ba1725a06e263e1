// Oren-Nayar's qualitative rough-diffuse model; twin of lib.rs.

fn oren_nayar_terms(roughness: f32) -> vec2<f32> {
    let s2 = roughness * roughness;
    return vec2<f32>(1.0 - 0.5 * s2 / (s2 + 0.33), 0.45 * s2 / (s2 + 0.09));
}

fn oren_nayar(normal: vec3<f32>, position: vec3<f32>, material: Material) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let ab = oren_nayar_terms(max(material.params.x, 0.0));
    let nv = clamp(dot(n, v), 0.0, 1.0);
    var light = lights.ambient.rgb;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let item = lights.items[i];
        let l = to_light(item, position);
        let nl = max(dot(n, l), 0.0);
        // cos(phi) sin(alpha) tan(beta) = (l.v - (n.l)(n.v)) / max(n.l, n.v).
        let s = max(dot(l, v) - nl * nv, 0.0);
        let t = max(max(nl, nv), 1e-6);
        light += item.color.rgb * nl * (ab.x + ab.y * s / t);
    }
    return material.color * light;
}
