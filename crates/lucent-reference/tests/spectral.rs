//! The tabulated CIE functions, the spectra built on them, and the
//! thin-film ground truth: its convergence in the wavelength step, the
//! fitted functions' error against it, and the traced film against the
//! formula.

use lucent_eval::{delta_e2000, linear_srgb_to_lab};
use lucent_light::{
    FilmMethod, Material, Model, ThinFilmParams,
    optics::{thin_film_reflectance, thin_film_spectral},
};
use lucent_reference::{
    Background, RenderSettings, SpectralSample, Spectrum, Uniform, cie_1931, cie_1931_table, glam::DVec3,
    render_spectral, thin_film_color,
};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, glam::Mat4, glam::Vec3};

fn de(a: DVec3, b: DVec3) -> f64 {
    delta_e2000(linear_srgb_to_lab(a.to_array()), linear_srgb_to_lab(b.to_array()))
}

/// Rows of CIE 15's 5 nm table (T.4) at 380, 500, 555, 600 and 700 nm: the
/// committed 1 nm table must hold the same values there.
#[test]
fn the_table_is_the_cie_table() {
    let t = cie_1931_table();
    assert_eq!(t.len(), 471, "360 to 830 nm every 1 nm");
    for (nm, want) in [
        (380, [0.001368, 0.000039, 0.006450]),
        (500, [0.004900, 0.323000, 0.272000]),
        (555, [0.512050, 1.000000, 0.005750]),
        (600, [1.062200, 0.631000, 0.000800]),
        (700, [0.011359, 0.004102, 0.000000]),
    ] {
        let got = t[nm - 360];
        for c in 0..3 {
            assert!((got[c] - want[c]).abs() <= 1e-6 + 1e-5 * want[c], "{nm} nm: {got:?} vs {want:?}");
        }
    }
    // The sum of y-bar at 1 nm, as published: 106.856895.
    let y: f64 = t.iter().map(|v| v.y).sum();
    assert!((y - 106.8569).abs() < 1e-3, "{y}");
    assert!(t.iter().all(|v| v.is_finite() && v.min_element() >= 0.0));
}

#[test]
fn between_rows_the_functions_interpolate_and_outside_they_vanish() {
    let t = cie_1931_table();
    let mid = cie_1931(554.5);
    assert!((mid - (t[194] + t[195]) / 2.0).abs().max_element() < 1e-15);
    assert_eq!(cie_1931(600.0), t[240]);
    for l in [359.9, 830.1, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(cie_1931(l), DVec3::ZERO, "{l}");
    }
    assert_eq!(cie_1931(830.0), t[470]);
}

#[test]
fn a_cie_spectrum_sums_to_white_and_refuses_bad_steps() {
    for step in [0.5, 1.0, 5.0, 10.0, 470.0] {
        let s = Spectrum::cie_1931(step).unwrap();
        let sum: DVec3 = s.samples().iter().map(|s| s.weight).sum();
        assert!((sum - DVec3::ONE).abs().max_element() < 1e-12, "step {step}: {sum}");
        assert!((s.integrate(|_| 0.25) - DVec3::splat(0.25)).abs().max_element() < 1e-12);
        assert_eq!(s.integrate(|_| f64::NAN), DVec3::ZERO);
        let last = s.samples().last().unwrap().wavelength_nm;
        assert!(last <= 830.0 + 1e-9 && last > 830.0 - step - 1e-9, "step {step}: {last}");
    }
    assert_eq!(Spectrum::cie_1931(1.0).unwrap().samples().len(), 471);
    for bad in [0.0, -1.0, 0.01, 471.0, f64::NAN, f64::INFINITY] {
        let e = Spectrum::cie_1931(bad).unwrap_err().to_string();
        assert!(e.contains("cie_1931 step") && e.contains("use a step"), "{e}");
    }
}

/// The thin-film chart's grid: films 0 to 2000 nm every 10 nm, at n.v 1,
/// 0.8, 0.6 and 0.4, a soap film (1.33) in air.
fn film_grid() -> impl Iterator<Item = (f64, f64)> {
    (0..=200).flat_map(|i| [1.0, 0.8, 0.6, 0.4].map(move |c| (f64::from(i) * 10.0, c)))
}

/// The reference's own error is negligible: against its 1 nm step, 2 nm
/// moves no colour of the grid by more than a CIEDE2000 of 0.001 and 5 nm
/// by 0.005, while 10 nm is off by more than 0.02 and 20 nm by more than
/// 0.5 (the thickest, most oblique films oscillate every 20 to 30 nm), so
/// the sum has converged well before 1 nm. Steps below the table's 1 nm
/// only interpolate it, which moves a colour by less than 0.005.
#[test]
fn the_film_reference_has_converged_at_1_nm() {
    let reference = Spectrum::cie_1931(1.0).unwrap();
    let worst = |step: f64| {
        let s = Spectrum::cie_1931(step).unwrap();
        film_grid()
            .map(|(d, c)| de(thin_film_color(c, d, 1.33, 1.0, &s), thin_film_color(c, d, 1.33, 1.0, &reference)))
            .fold(0.0, f64::max)
    };
    let [w05, w2, w5, w10, w20] = [0.5, 2.0, 5.0, 10.0, 20.0].map(worst);
    eprintln!(
        "film reference, worst CIEDE2000 against 1 nm: 0.5 nm {w05:.5}, 2 nm {w2:.5}, 5 nm {w5:.5}, 10 nm {w10:.4}, 20 nm {w20:.3}"
    );
    assert!(w2 < 0.001 && w5 < 0.005, "2 nm {w2}, 5 nm {w5}");
    assert!(w10 > 0.02 && w20 > 0.5, "10 nm {w10}, 20 nm {w20}: a coarse sum must show");
    assert!(w05 < 0.005, "0.5 nm {w05}");
}

/// What the reference is for: lucent-light's spectral method converges to
/// the colour of its fitted matching functions, which is off the table's by
/// a mean CIEDE2000 near 0.2 on soap films. A reference built on the fit
/// would report 0 here.
#[test]
fn the_fitted_functions_are_measurably_off_the_table() {
    let table = Spectrum::cie_1931(1.0).unwrap();
    let (mut sum, mut worst, mut n) = (0.0, 0.0f64, 0);
    for (d, c) in film_grid() {
        let e = de(thin_film_spectral(c, d, 1.33, 1.0, 128), thin_film_color(c, d, 1.33, 1.0, &table));
        sum += e;
        worst = worst.max(e);
        n += 1;
    }
    let mean = sum / f64::from(n);
    eprintln!("fitted CIE functions at 128 wavelengths against the table: mean CIEDE2000 {mean:.3}, worst {worst:.3}");
    assert!((0.1..0.4).contains(&mean), "mean {mean}");
    assert!((0.4..2.0).contains(&worst), "worst {worst}");
}

/// A film plane traced spectrally shades every pixel with the formula's
/// colour at that pixel's n.v, whatever colour method its material names:
/// black base, no lights, a white sky reflected, so a pixel is exactly
/// `thin_film_color(n.v)`.
#[test]
fn a_traced_film_is_the_formula_at_every_pixel() {
    let (d, n_film) = (700.0, 1.33);
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 2.5), Vec3::ZERO, 1.0));
    let plane = scene.add_mesh(Mesh::plane(6.0, 6.0, 1));
    let film = ThinFilmParams { thickness_nm: d, film_index: n_film, substrate_index: 1.0, method: FilmMethod::Rgb };
    let material = Material::thin_film(DVec3::ZERO, DVec3::ONE, 1.0, film).unwrap();
    scene.objects.push(Object {
        transform: Mat4::IDENTITY,
        model: Model::THIN_FILM,
        material,
        surface: Surface::Lit,
        ..Object::new(plane)
    });
    scene.ambient = Vec3::ZERO;
    let settings = RenderSettings { background: Background::Color(DVec3::ZERO), ..RenderSettings::new(24, 24) };
    let spectrum = Spectrum::cie_1931(5.0).unwrap();
    let image =
        render_spectral(&scene, &settings, &Uniform(DVec3::ZERO), &spectrum, &lucent_reference::NoDispersion).unwrap();
    let rays = lucent_reference::CameraRays::new(&scene.camera, 24, 24, None).unwrap();
    let mut checked = 0;
    for y in 0..24 {
        for x in 0..24 {
            let (origin, dir) = rays.world_ray(f64::from(x) + 0.5, f64::from(y) + 0.5, Default::default());
            let dir = dir.normalize();
            let cos = -dir.y;
            // Only pixels well inside the 6 x 6 plane.
            let hit = origin + dir * (-origin.y / dir.y);
            if cos <= 0.05 || hit.x.abs() > 2.9 || hit.z.abs() > 2.9 {
                continue;
            }
            let want = thin_film_color(cos, d, n_film, 1.0, &spectrum);
            let got = DVec3::from_array(image.pixel(x, y).map(f64::from));
            assert!((got - want).abs().max_element() < 2e-5, "({x}, {y}) n.v {cos}: {got} vs {want}");
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked} pixels on the film");
    // One wavelength alone is that wavelength's reflectance, in grey.
    let one = Spectrum::new(vec![SpectralSample { wavelength_nm: 550.0, weight: DVec3::ONE }]).unwrap();
    let image =
        render_spectral(&scene, &settings, &Uniform(DVec3::ZERO), &one, &lucent_reference::NoDispersion).unwrap();
    let (_, dir) = rays.world_ray(12.5, 12.5, Default::default());
    let r = thin_film_reflectance(-dir.normalize().y, d, n_film, 1.0, 550.0);
    let got = image.pixel(12, 12);
    assert!(got.iter().all(|v| (f64::from(*v) - r).abs() < 1e-6), "{got:?} vs {r}");
}
