// A soap-film or oil-film surface; twin of film.rs.
// params: x thickness nm, y film index, z substrate index, w fringe texture's
// largest view depth nm; options: x method (0 RGB, 1 spectral, 2 texture),
// y wavelength count.

const FILM_RGB: u32 = 0u;
const FILM_SPECTRAL: u32 = 1u;
const FILM_TEXTURE: u32 = 2u;

fn film_color(n_dot_v: f32, material: Material, fringe: texture_2d<f32>, fringe_sampler: sampler) -> vec3<f32> {
    let p = material.params;
    switch material.options.x {
        case FILM_SPECTRAL: {
            return thin_film_spectral(n_dot_v, p.x, p.y, p.z, material.options.y);
        }
        case FILM_TEXTURE: {
            return thin_film_texture_lookup(fringe, fringe_sampler, p.x, n_dot_v, p.w);
        }
        default: {
            return thin_film_rgb(n_dot_v, p.x, p.y, p.z);
        }
    }
}

fn thin_film_surface(
    normal: vec3<f32>,
    position: vec3<f32>,
    material: Material,
    fringe: texture_2d<f32>,
    fringe_sampler: sampler,
) -> vec3<f32> {
    let n = safe_normalize(normal);
    let v = safe_normalize(-position);
    let film = film_color(max(dot(n, v), 0.0), material, fringe, fringe_sampler);
    var diffuse = lights.ambient.rgb;
    var reflected = material.specular;
    for (var i = 0u; i < min(lights.count, MAX_LIGHTS); i++) {
        let light = lights.items[i];
        let l = to_light(light, position);
        diffuse += light.color.rgb * lambert(n, l);
        reflected += light.color.rgb * phong(n, l, v, material.exponent);
    }
    return material.color * diffuse + film * reflected;
}
