//! Thin-film colour (9.ogl.glslthinfil): the RGB method, the fringe
//! texture and N-wavelength spectral sums against lucent-reference's
//! spectral ground truth, for a soap film in air.
//!
//! The reference is the film's exact reflectance every 1 nm from 360 to
//! 830 nm summed with the tabulated CIE 1931 functions
//! (`lucent_reference::thin_film_color` with `Spectrum::cie_1931(1.0)`,
//! what `render_spectral` shades a traced film with; its own error is below
//! a CIEDE2000 of 0.002, tested). The spectral methods use lucent-light's
//! analytic fit of the CIE functions, so as N grows their error falls to
//! the fit's own, about 0.19, and no further: that floor is the price of
//! the fit, and N = 128 is drawn to show it.
//!
//! The error of a method is the CIEDE2000 difference between its film
//! colour and the reference's, over films 0 to 2000 nm thick (every 10 nm)
//! seen at n.v = 1, 0.8, 0.6 and 0.4. Both colours are the film's
//! reflectance as linear sRGB, normalised (as every lucent-light method
//! is) so that a perfect reflector gives (1, 1, 1); they are converted to
//! CIELAB with that white as L* = 100, the same exposure for both. A
//! soap film reflects at most about 8% at normal incidence (more towards
//! grazing), so these colours are dark (L* below about 40): this is the
//! difference seen next to a white object in the same light, and a
//! brighter exposure of the film alone would show larger differences.
//!
//! `thinfilm` charts the mean error of each method against the GPU time of
//! a forward pass drawing a bubble; `thinfilm-thickness` charts the error
//! against thickness.

use super::{as_uploaded, interleaved_times};
use crate::SeriesChart;
use glam::{DVec3, Mat4, Vec3};
use lucent_eval::FrameTimes;
use lucent_eval::{Sweep, delta_e2000, linear_srgb_to_lab};
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, PassTimer, RenderTarget, TextureSlot};
use lucent_light::{
    FilmMethod, Lut2d, Material, Model, ThinFilmParams, film_color,
    optics::{THIN_FILM_MAX_SAMPLES, fringe_texture},
};
use lucent_reference::{Spectrum, thin_film_color};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};

/// The soap film: index 1.33 in air on both sides.
pub const N_FILM: f64 = 1.33;
/// See [`N_FILM`].
pub const N_SUBSTRATE: f64 = 1.0;
/// The view cosines the error is measured at.
pub const VIEW_COSINES: [f64; 4] = [1.0, 0.8, 0.6, 0.4];
/// Thicknesses are 0 to this, in nm.
pub const MAX_THICKNESS_NM: f64 = 2000.0;
/// Thickness step, in nm.
pub const THICKNESS_STEP_NM: f64 = 10.0;
/// The reference's wavelength step, nm (the CIE table's own).
pub const REFERENCE_STEP_NM: f64 = 1.0;
/// Texels of the fringe texture.
pub const FRINGE_TEXELS: usize = 256;
/// The fringe texture's largest view depth: the thickest film over the
/// smallest view cosine, 2000 / 0.4 nm, so that no (thickness, n.v) of the
/// error grid is clamped at the texture's end.
pub const FRINGE_MAX_DEPTH_NM: f64 = MAX_THICKNESS_NM / 0.4;
/// The film thickness of the timed bubble (the cost does not depend on it).
pub const BUBBLE_THICKNESS_NM: f64 = 1000.0;
/// The wavelength counts of the spectral method (64 and 128 show the
/// floor of the fitted CIE functions).
pub const SPECTRAL_COUNTS: [u32; 6] = [4, 8, 16, 32, 64, 128];

/// A way of colouring the film.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// One wavelength per channel.
    Rgb,
    /// The fringe texture read at view depth `d / (n.v)`.
    Texture,
    /// N wavelengths with the CIE functions.
    Spectral(u32),
}

impl Method {
    /// Every method of the `thinfilm` chart, in its order.
    pub fn all() -> Vec<Method> {
        [Method::Rgb, Method::Texture].into_iter().chain(SPECTRAL_COUNTS.map(Method::Spectral)).collect()
    }

    /// Its name in the CSV: "rgb", "texture" or "spectral".
    pub fn name(self) -> &'static str {
        match self {
            Method::Rgb => "rgb",
            Method::Texture => "texture",
            Method::Spectral(_) => "spectral",
        }
    }

    /// The label of its point or line: "RGB", "texture", "N=4", ...
    pub fn label(self) -> String {
        match self {
            Method::Rgb => "RGB".into(),
            Method::Texture => "texture".into(),
            Method::Spectral(n) => format!("N={n}"),
        }
    }

    /// The film material of this method, `thickness_nm` thick, over a
    /// `base` colour, reflecting `reflected` and highlights of `exponent`.
    pub fn material(self, base: DVec3, reflected: DVec3, exponent: f64, thickness_nm: f64) -> Material {
        let method = match self {
            Method::Rgb => FilmMethod::Rgb,
            Method::Texture => FilmMethod::Texture { max_view_depth_nm: FRINGE_MAX_DEPTH_NM },
            Method::Spectral(wavelengths) => FilmMethod::Spectral { wavelengths },
        };
        let film = ThinFilmParams { thickness_nm, film_index: N_FILM, substrate_index: N_SUBSTRATE, method };
        Material::thin_film(base, reflected, exponent, film).expect("the sweep's film parameters are valid")
    }
}

/// The fringe texture of the texture method (summed with 128 wavelengths,
/// so that its only errors are its view-depth model and its resolution),
/// before it is rounded to half floats.
pub fn fringe_table() -> Lut2d {
    Lut2d::row(fringe_texture(FRINGE_TEXELS, FRINGE_MAX_DEPTH_NM, N_FILM, N_SUBSTRATE, THIN_FILM_MAX_SAMPLES))
}

/// The thicknesses of the error grid, 0 to 2000 nm every 10 nm.
pub fn thicknesses() -> Vec<f64> {
    let steps = (MAX_THICKNESS_NM / THICKNESS_STEP_NM).round() as usize;
    (0..=steps).map(|i| i as f64 * THICKNESS_STEP_NM).collect()
}

fn lab(rgb: DVec3) -> [f64; 3] {
    linear_srgb_to_lab(rgb.to_array())
}

/// The reference colour of the film `thickness_nm` thick at `cos_i`.
pub fn reference_color(spectrum: &Spectrum, cos_i: f64, thickness_nm: f64) -> DVec3 {
    thin_film_color(cos_i, thickness_nm, N_FILM, N_SUBSTRATE, spectrum)
}

/// ΔE2000 of `method`'s film colour against the reference
/// ([`reference_color`]), at each thickness of [`thicknesses`] (outer) and
/// each of [`VIEW_COSINES`] (inner). The CPU evaluates every method in f64
/// (`film_color`), the texture method through the half-float table.
pub fn errors(method: Method, fringes: &Lut2d) -> Vec<[f64; 4]> {
    let spectrum = Spectrum::cie_1931(REFERENCE_STEP_NM).expect("1 nm is a valid step");
    thicknesses()
        .into_iter()
        .map(|d| {
            let material = method.material(DVec3::ZERO, DVec3::ONE, 1.0, d);
            VIEW_COSINES.map(|c| {
                let reference = reference_color(&spectrum, c, d);
                delta_e2000(lab(film_color(c, &material, fringes)), lab(reference))
            })
        })
        .collect()
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 { f64::NAN } else { sum / n as f64 }
}

/// The bubble the cost is timed on: one sphere of radius 1 filling most of
/// a 256x256 view, lit by one point light, in `method`.
pub fn bubble(method: Method) -> Scene {
    let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 3.2), Vec3::ZERO, 1.0));
    let mesh = scene.add_mesh(Mesh::sphere(1.0, 64, 32));
    scene.objects.push(Object {
        mesh,
        transform: Mat4::IDENTITY,
        model: Model::THIN_FILM,
        material: method.material(DVec3::ZERO, DVec3::new(0.55, 0.6, 0.7), 64.0, BUBBLE_THICKNESS_NM),
        surface: Surface::Lit,
    });
    scene.lights.push(WorldLight::point(Vec3::new(-3.0, 4.0, 4.0), Vec3::ONE));
    scene.ambient = Vec3::splat(0.02);
    scene
}

/// Draws the bubble `frames` times at `size` and returns the frame times
/// (the forward pass's GPU time when the adapter has timestamp queries)
/// and the last image.
pub fn time_bubble(
    ctx: &GpuContext,
    method: Method,
    size: u32,
    frames: u32,
) -> Result<(FrameTimes, image::RgbaImage), String> {
    let err = |e: lucent_gpu::GpuError| e.to_string();
    let scene = bubble(method);
    let target = RenderTarget::new(ctx, size, size).map_err(err)?;
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    renderer.prepare(ctx, &scene).map_err(err)?;
    // Bound for every method, so that only the shading differs.
    let fringes = GpuTexture::from_lut(ctx, "thin-film fringes", &fringe_table()).map_err(err)?;
    renderer.set_texture(ctx, 0, TextureSlot::Albedo, &fringes).map_err(err)?;
    let mut timer = PassTimer::new(ctx, 4);
    let mut times = FrameTimes::default();
    for _ in 0..frames.max(1) {
        let view = renderer.prepare(ctx, &scene).map_err(err)?;
        let timed = timer
            .time_frame(ctx, |encoder, timer| {
                renderer.encode(&view, encoder, &target.color_view, &target.depth_view, timer.pass("forward"))
            })
            .map_err(err)?;
        times.push(timed.wall, &timed.passes);
    }
    let image = lucent_gpu::read_texture_rgba8(ctx, &target.color).map_err(err)?;
    Ok((times, image))
}

/// `thinfilm`: each method's mean ΔE2000 against the median GPU time of a
/// forward pass drawing the 256x256 bubble (11 frames, the first left out;
/// the median of [`super::INTERVAL_ROUNDS`] interleaved rounds).
pub fn run(ctx: &GpuContext) -> Result<Sweep, String> {
    let mut sweep = Sweep::new(
        "thinfilm",
        "thin film: RGB, fringe texture and N wavelengths vs spectral reference",
        "mean CIEDE2000 vs spectral reference (CIE 1931 table, 1 nm)",
        "forward pass, 256x256 bubble",
    );
    let fringes = as_uploaded(&fringe_table());
    let methods = Method::all();
    // The fringe texture the counted probe binds (read by the texture method only).
    let fringes_gpu = GpuTexture::from_lut(ctx, "thin-film fringes", &fringe_table()).map_err(|e| e.to_string())?;
    let times = interleaved_times(methods.len(), |i| {
        let (times, _) = time_bubble(ctx, methods[i], 256, 11)?;
        times.pass_median_ms("forward").or(times.median_ms()).ok_or_else(|| "no frame time".into())
    })?;
    for (method, ms) in methods.into_iter().zip(times) {
        let errors = errors(method, &fringes);
        let all = || errors.iter().flatten().copied();
        let (mean_de, max_de) = (mean(all()), all().fold(0.0, f64::max));
        let wavelengths = match method {
            Method::Rgb => 3,
            Method::Texture => 0,
            Method::Spectral(n) => n,
        };
        sweep.push(
            method.label(),
            &[
                ("method", method.name().into()),
                ("wavelengths", if wavelengths == 0 { "-".into() } else { wavelengths.to_string() }),
                ("max_de2000", format!("{max_de:.4}")),
            ],
            ms,
            mean_de,
        );
        let material = method.material(DVec3::ZERO, DVec3::new(0.55, 0.6, 0.7), 64.0, BUBBLE_THICKNESS_NM);
        sweep.set_last_ops(super::model_ops(ctx, Model::THIN_FILM, &material, &[(TextureSlot::Albedo, &fringes_gpu)])?);
    }
    Ok(sweep)
}

/// The methods of the `thinfilm-thickness` chart (64 wavelengths would sit
/// on top of 32).
pub fn thickness_methods() -> Vec<Method> {
    [Method::Rgb, Method::Texture].into_iter().chain([4, 8, 16, 32].map(Method::Spectral)).collect()
}

/// `thinfilm-thickness`: ΔE2000 against thickness, the mean over the four
/// view cosines at each thickness, one line per method. No GPU.
pub fn run_thickness() -> Result<SeriesChart, String> {
    let fringes = as_uploaded(&fringe_table());
    let series = thickness_methods()
        .into_iter()
        .map(|m| {
            let points =
                thicknesses().into_iter().zip(errors(m, &fringes)).map(|(d, e)| (d, mean(e.into_iter()))).collect();
            (m.label(), points)
        })
        .collect();
    Ok(SeriesChart {
        name: "thinfilm-thickness".into(),
        title: "thin film: CIEDE2000 vs the CIE-table spectral reference, mean over n.v = 1, 0.8, 0.6, 0.4".into(),
        x_label: "film thickness (nm), soap film 1.33 in air".into(),
        y_label: "CIEDE2000 against the spectral reference".into(),
        series,
        log_y: true,
    })
}
