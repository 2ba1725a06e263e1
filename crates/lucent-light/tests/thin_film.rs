//! Thin-film interference: the Airy reflectance against the textbook
//! formula and its classic special cases (no film, quarter and half wave),
//! the colour methods against each other, the fringe texture of the
//! original method, and finite output at every degenerate input.

use lucent_light::{
    SplitMix64,
    glam::DVec3,
    optics::{
        THIN_FILM_GRAZING_COS, THIN_FILM_RGB_WAVELENGTHS_NM, fresnel_dielectric, fringe_texture, spectral_wavelength,
        spectrum_to_rgb, thin_film_reflectance, thin_film_rgb, thin_film_spectral, thin_film_texture_lookup,
    },
};
use std::f64::consts::PI;
use std::fmt::Write;

#[derive(Clone, Copy, Debug)]
struct Complex(f64, f64);

impl Complex {
    fn add(self, o: Self) -> Self {
        Self(self.0 + o.0, self.1 + o.1)
    }
    fn mul(self, o: Self) -> Self {
        Self(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: Self) -> Self {
        let d = o.0 * o.0 + o.1 * o.1;
        Self((self.0 * o.0 + self.1 * o.1) / d, (self.1 * o.0 - self.0 * o.1) / d)
    }
    fn norm2(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
}

/// The textbook Airy formula, straight from a optics text: angles through
/// `sin`, complex arithmetic, no phase reduction.
fn textbook(cos_i: f64, d: f64, n2: f64, n3: f64, lambda: f64) -> f64 {
    let n1 = 1.0;
    let sin_i = (1.0 - cos_i * cos_i).sqrt();
    let cos2 = (1.0 - (n1 * sin_i / n2).powi(2)).sqrt();
    let cos3 = (1.0 - (n1 * sin_i / n3).powi(2)).sqrt();
    let delta = 4.0 * PI * n2 * d * cos2 / lambda;
    let e = Complex(delta.cos(), delta.sin());
    let airy = |r12: f64, r23: f64| {
        let num = Complex(r12, 0.0).add(Complex(r23, 0.0).mul(e));
        let den = Complex(1.0, 0.0).add(Complex(r12 * r23, 0.0).mul(e));
        num.div(den).norm2()
    };
    let s =
        airy((n1 * cos_i - n2 * cos2) / (n1 * cos_i + n2 * cos2), (n2 * cos2 - n3 * cos3) / (n2 * cos2 + n3 * cos3));
    let p =
        airy((n2 * cos_i - n1 * cos2) / (n2 * cos_i + n1 * cos2), (n3 * cos2 - n2 * cos3) / (n3 * cos2 + n2 * cos3));
    0.5 * (s + p)
}

fn wavelengths() -> impl Iterator<Item = f64> {
    (0..=40).map(|k| 380.0 + 10.0 * f64::from(k))
}

#[test]
fn the_reflectance_is_the_textbook_airy_formula() {
    let mut rng = SplitMix64(5);
    for _ in 0..100_000 {
        let c = rng.range(0.01, 1.0);
        let (n2, n3) = (rng.range(1.0, 2.6), rng.range(1.0, 2.6));
        let d = rng.range(0.0, 5000.0);
        let l = rng.range(380.0, 780.0);
        let (ours, book) = (thin_film_reflectance(c, d, n2, n3, l), textbook(c, d, n2, n3, l));
        assert!((ours - book).abs() < 1e-9, "cos {c}, d {d}, n {n2} on {n3}, {l} nm: {ours} vs {book}");
    }
    // A thick film: the phase is reduced modulo 2 pi first, which loses
    // nothing in f64.
    for l in wavelengths() {
        let (ours, book) = (thin_film_reflectance(0.8, 1e6, 1.33, 1.5, l), textbook(0.8, 1e6, 1.33, 1.5, l));
        assert!((ours - book).abs() < 1e-7, "{l} nm: {ours} vs {book}");
    }
}

#[test]
fn zero_thickness_is_the_bare_substrate() {
    let cosines = (0..=200).map(|k| f64::from(k) / 200.0).chain([1e-5, 2e-5, 1e-4, 1e-3]);
    for c in cosines {
        for n_film in [1.0, 1.2, 1.33, 1.5, 2.4] {
            for n_sub in [1.0, 1.33, 1.5, 1.9] {
                let bare = fresnel_dielectric(c, 1.0, n_sub);
                for l in wavelengths() {
                    let r = thin_film_reflectance(c, 0.0, n_film, n_sub, l);
                    assert!((r - bare).abs() < 1e-12, "cos {c}, film {n_film} on {n_sub}, {l} nm: {r} vs {bare}");
                }
            }
        }
    }
    // And a film of the substrate's own index is no film at all, at any thickness.
    for d in [10.0, 333.0, 5000.0] {
        let r = thin_film_reflectance(0.6, d, 1.5, 1.5, 550.0);
        assert!((r - fresnel_dielectric(0.6, 1.0, 1.5)).abs() < 1e-12);
    }
}

#[test]
fn a_quarter_wave_film_gives_the_textbook_reflectance() {
    let mut s = String::from("quarter-wave films at normal incidence, 550 nm\n");
    for (what, n_film, n_sub) in [
        ("MgF2 on crown glass", 1.38, 1.52),
        ("water on glass", 1.33, 1.5),
        ("ideal coating sqrt(1.52)", 1.52f64.sqrt(), 1.52),
        ("TiO2 on crown glass", 2.4, 1.52),
    ] {
        let d = 550.0 / (4.0 * n_film);
        let r = thin_film_reflectance(1.0, d, n_film, n_sub, 550.0);
        let expected = ((n_film * n_film - n_sub) / (n_film * n_film + n_sub)).powi(2);
        let bare = fresnel_dielectric(1.0, 1.0, n_sub);
        assert!((r - expected).abs() < 1e-14, "{what}: {r} vs {expected}");
        writeln!(s, "{what}: n_film {n_film:.4}, d {d:.3} nm: R {r:.6} (bare substrate {bare:.6})").unwrap();
        // A low-index film reflects less than the bare glass and is a minimum
        // in wavelength there; a high-index one more, and is a maximum.
        let (below, above) =
            (thin_film_reflectance(1.0, d, n_film, n_sub, 500.0), thin_film_reflectance(1.0, d, n_film, n_sub, 600.0));
        if n_film < n_sub {
            assert!(r < bare && r <= below && r <= above, "{what}");
        } else {
            assert!(r > bare && r > below && r > above, "{what}");
        }
    }
    // The perfect antireflection coating reflects nothing at its wavelength.
    let n = 1.52f64.sqrt();
    assert!(thin_film_reflectance(1.0, 550.0 / (4.0 * n), n, 1.52, 550.0) < 1e-30);
    println!("{s}");
    insta::assert_snapshot!(s);
}

#[test]
fn a_half_wave_film_is_absent() {
    for (n_film, n_sub) in [(1.38, 1.52), (1.33, 1.0), (2.4, 1.5), (1.2, 1.9)] {
        for l in [450.0, 550.0, 650.0] {
            for m in 1..=3 {
                let d = f64::from(m) * l / (2.0 * n_film);
                let r = thin_film_reflectance(1.0, d, n_film, n_sub, l);
                let bare = fresnel_dielectric(1.0, 1.0, n_sub);
                assert!((r - bare).abs() < 1e-12, "{m} half waves of {n_film} on {n_sub} at {l} nm: {r} vs {bare}");
            }
        }
    }
}

#[test]
fn the_reflectance_is_in_zero_to_one() {
    let mut rng = SplitMix64(9);
    for _ in 0..200_000 {
        let c = rng.range(-0.2, 1.2);
        let (n2, n3) = (rng.range(0.5, 4.0), rng.range(0.5, 4.0));
        let d = rng.range(-10.0, 1e5);
        let l = rng.range(300.0, 900.0);
        let r = thin_film_reflectance(c, d, n2, n3, l);
        assert!((0.0..=1.0).contains(&r), "({c}, {d}, {n2}, {n3}, {l}) = {r}");
    }
}

#[test]
fn grazing_light_is_reflected() {
    for (d, n_film, n_sub) in [(300.0, 1.33, 1.0), (100.0, 1.38, 1.52), (1000.0, 1.5, 1.33), (500.0, 2.4, 1.5)] {
        let mut last = 0.0;
        for c in [1e-1, 1e-2, 1e-3, 1e-4] {
            let r = thin_film_reflectance(c, d, n_film, n_sub, 550.0);
            assert!(r >= last - 0.05, "{n_film} on {n_sub}, {d} nm: R({c}) = {r} after {last}");
            last = r;
        }
        assert!(last > 0.99, "{n_film} on {n_sub}, {d} nm: R(1e-4) = {last}");
        assert_eq!(thin_film_reflectance(THIN_FILM_GRAZING_COS / 2.0, d, n_film, n_sub, 550.0), 1.0);
        assert_eq!(thin_film_reflectance(0.0, d, n_film, n_sub, 550.0), 1.0);
    }
}

/// The film's colour from 2000 wavelengths: the reference the cheaper
/// methods are measured against.
fn dense(cos_i: f64, d: f64, n_film: f64, n_sub: f64) -> DVec3 {
    let n = 2000;
    let spectrum: Vec<f64> =
        (0..n).map(|k| thin_film_reflectance(cos_i, d, n_film, n_sub, spectral_wavelength(k, n))).collect();
    spectrum_to_rgb(&spectrum)
}

fn err(a: DVec3, b: DVec3) -> f64 {
    (a - b).abs().max_element()
}

#[test]
fn spectral_sampling_converges_and_three_wavelengths_alias() {
    let mut table = String::from("normal incidence: max channel error against 2000 wavelengths\n");
    for (what, n_film, n_sub) in [("film 1.33 on glass 1.5", 1.33, 1.5), ("soap bubble 1.33 in air", 1.33, 1.0)] {
        writeln!(table, "{what}\n    d nm   rgb (650/510/475)   spectral 16   spectral 64   spectral 128").unwrap();
        for d in [0.0, 100.0, 250.0, 500.0, 1000.0, 1500.0, 3000.0, 5000.0] {
            let truth = dense(1.0, d, n_film, n_sub);
            let e = |v: DVec3| err(v, truth);
            let spectral = |n: u32| thin_film_spectral(1.0, d, n_film, n_sub, n);
            writeln!(
                table,
                "{d:>8}   {:.6}            {:.6}      {:.6}      {:.6}",
                e(thin_film_rgb(1.0, d, n_film, n_sub)),
                e(spectral(16)),
                e(spectral(64)),
                e(spectral(128))
            )
            .unwrap();
        }

        // 128 against 64 samples: the spectral sum has converged for every
        // film up to 1000 nm.
        let mut worst = 0.0f64;
        for k in 0..=200 {
            let d = 5.0 * f64::from(k);
            let (a, b) =
                (thin_film_spectral(1.0, d, n_film, n_sub, 128), thin_film_spectral(1.0, d, n_film, n_sub, 64));
            worst = worst.max(err(a, b));
        }
        assert!(worst < 1e-4, "{what}: 128 against 64 wavelengths differ by {worst}");

        // The RGB method: fine for thin films, wrong for thick ones.
        let rgb_err = |d: f64| err(thin_film_rgb(1.0, d, n_film, n_sub), dense(1.0, d, n_film, n_sub));
        let (at100, at1500) = (rgb_err(100.0), rgb_err(1500.0));
        assert!(at1500 > 3.0 * at100, "{what}: {at1500} at 1500 nm, {at100} at 100 nm");
        let mean = |lo: f64| (0..=20).map(|k| rgb_err(lo + 5.0 * f64::from(k))).sum::<f64>() / 21.0;
        let (thin, thick) = (mean(50.0), mean(1450.0));
        assert!(thick > 3.0 * thin, "{what}: mean RGB error {thin} at 50-150 nm, {thick} at 1450-1550 nm");
    }
    println!("{table}");
    insta::assert_snapshot!(table);
}

#[test]
fn rgb_uses_one_wavelength_per_channel() {
    for d in [0.0, 120.0, 777.0] {
        let rgb = thin_film_rgb(0.7, d, 1.4, 1.6);
        let each = THIN_FILM_RGB_WAVELENGTHS_NM.map(|l| thin_film_reflectance(0.7, d, 1.4, 1.6, l));
        assert_eq!(rgb.to_array(), each);
    }
    // No film: both methods see a flat spectrum, so they agree on its grey.
    let bare = fresnel_dielectric(1.0, 1.0, 1.5);
    assert!(err(thin_film_rgb(1.0, 0.0, 1.33, 1.5), DVec3::splat(bare)) < 1e-15);
    assert!(err(thin_film_spectral(1.0, 0.0, 1.33, 1.5, 128), DVec3::splat(bare)) < 1e-14);
}

#[test]
fn the_fringe_texture_holds_the_spectral_colour_at_each_view_depth() {
    let (width, max_depth) = (256, 2000.0);
    let tex = fringe_texture(width, max_depth, 1.33, 1.0, 64);
    assert_eq!(tex.len(), width);
    for (i, texel) in tex.iter().enumerate() {
        let depth = max_depth * i as f64 / (width - 1) as f64;
        let exact = thin_film_spectral(1.0, depth, 1.33, 1.0, 64);
        let texel_rgb = DVec3::new(f64::from(texel[0]), f64::from(texel[1]), f64::from(texel[2]));
        assert!(err(texel_rgb, exact) < 1e-6 && texel[3] == 1.0, "texel {i}");
        // At normal incidence, a texel centre reads back its texel (to the
        // rounding of depth -> texel coordinate).
        assert!(err(thin_film_texture_lookup(&tex, depth, 1.0, max_depth), texel_rgb) < 1e-12);
    }
    // Between two texels: linear; beyond either end: clamped.
    let (a, b) = (&tex[10], &tex[11]);
    let mid = thin_film_texture_lookup(&tex, max_depth * 10.25 / 255.0, 1.0, max_depth);
    for c in 0..3 {
        let expected = 0.75 * f64::from(a[c]) + 0.25 * f64::from(b[c]);
        assert!((mid[c] - expected).abs() < 1e-9);
    }
    let last = DVec3::new(f64::from(tex[255][0]), f64::from(tex[255][1]), f64::from(tex[255][2]));
    assert_eq!(thin_film_texture_lookup(&tex, 5000.0, 1.0, max_depth), last);
    assert_eq!(thin_film_texture_lookup(&tex, 100.0, 0.0, max_depth), last);
    assert_eq!(
        thin_film_texture_lookup(&tex, -5.0, 1.0, max_depth).to_array(),
        [tex[0][0], tex[0][1], tex[0][2]].map(f64::from)
    );
    // The view depth is thickness / n.v.
    assert_eq!(
        thin_film_texture_lookup(&tex, 300.0, 0.5, max_depth),
        thin_film_texture_lookup(&tex, 600.0, 1.0, max_depth)
    );
    // Degenerate textures.
    assert!(fringe_texture(0, max_depth, 1.33, 1.0, 64).is_empty());
    assert_eq!(thin_film_texture_lookup(&Vec::<[f32; 4]>::new(), 100.0, 1.0, max_depth), DVec3::ZERO);
    let one = fringe_texture(1, max_depth, 1.33, 1.0, 64);
    assert_eq!(one.len(), 1);
    assert_eq!(thin_film_texture_lookup(&one, 1234.0, 0.3, max_depth).x, f64::from(one[0][0]));
}

#[test]
fn the_original_texture_method_against_the_exact_film() {
    // The texture method reads normal incidence's colour at d / (n.v); the
    // exact film has the phase 4 pi n d cos_t / lambda and angle-dependent
    // amplitudes. Head on they agree to the texture's interpolation error;
    // obliquely the fringes move the wrong way.
    let (n_film, n_sub, max_depth) = (1.33, 1.0, 4000.0);
    let tex = fringe_texture(1024, max_depth, n_film, n_sub, 64);
    let mut s = String::from("soap bubble (1.33 in air), 0-1000 nm: texture lookup against thin_film_spectral(n.v)\n");
    let mut errors = Vec::new();
    for nv in [1.0, 0.8, 0.5, 0.3] {
        let (mut max, mut sum) = (0.0f64, 0.0);
        for k in 0..=200 {
            let d = 5.0 * f64::from(k);
            let e = err(thin_film_texture_lookup(&tex, d, nv, max_depth), thin_film_spectral(nv, d, n_film, n_sub, 64));
            max = max.max(e);
            sum += e;
        }
        writeln!(s, "n.v {nv}: max channel error {max:.4}, mean {:.4}", sum / 201.0).unwrap();
        errors.push(max);
    }
    println!("{s}");
    insta::assert_snapshot!(s);
    assert!(errors[0] < 0.01, "head on, only interpolation: {}", errors[0]);
    assert!(errors[2] > 10.0 * errors[0], "{errors:?}");
}

/// `thin_film.wgsl`'s `thin_film_reflectance`, line for line in f32: the
/// algorithm's guards must hold in the GPU's precision too.
fn thin_film_reflectance_f32(cos_i: f32, thickness_nm: f32, n_film: f32, n_substrate: f32, lambda_nm: f32) -> f32 {
    let clamp_index = |n: f32| if n >= 1.0 { n.min(10.0) } else { 1.0 };
    let clamp_thickness = |d: f32| if d > 0.0 { d.min(1e7) } else { 0.0 };
    let airy = |r12: f32, r23: f32, cd: f32, sd: f32| {
        let x = r12 * r23;
        let (nr, ni, dr, di) = (r12 + r23 * cd, r23 * sd, 1.0 + x * cd, x * sd);
        (nr * nr + ni * ni) / (dr * dr + di * di).max(1e-30)
    };
    // WGSL's `!(c >= GRAZING)`: NaN is grazing too.
    let c = cos_i.clamp(0.0, 1.0);
    if c.is_nan() || c < 1e-5 {
        return 1.0;
    }
    let (n2, n3) = (clamp_index(n_film), clamp_index(n_substrate));
    let d = clamp_thickness(thickness_nm);
    let lambda = if lambda_nm > 1.0 { lambda_nm } else { 1.0 };
    let (n2s, n3s) = (n2 * n2, n3 * n3);
    let q2 = ((n2 - 1.0) * (n2 + 1.0) + c * c).sqrt();
    let q3 = ((n3 - 1.0) * (n3 + 1.0) + c * c).sqrt();
    let t = 2.0 * d * q2 / lambda;
    let u = t + 0.5;
    let delta = std::f32::consts::TAU * ((u - u.floor()) - 0.5);
    let (sd, cd) = delta.sin_cos();
    let s = airy((c - q2) / (c + q2), (q2 - q3) / (q2 + q3), cd, sd);
    let p = airy((n2s * c - q2) / (n2s * c + q2), (n3s * q2 - n2s * q3) / (n3s * q2 + n2s * q3), cd, sd);
    (0.5 * (s + p)).clamp(0.0, 1.0)
}

const AWKWARD: [f64; 18] = [
    0.0,
    -0.0,
    1e-300,
    1e-40,
    1e-5,
    1e-3,
    0.5,
    1.0,
    1.5,
    -1.0,
    2.0,
    1e6,
    1e7,
    1e30,
    f64::MAX,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

#[test]
fn every_input_gives_finite_output() {
    for c in AWKWARD {
        for d in AWKWARD {
            for n2 in AWKWARD {
                for n3 in AWKWARD {
                    for l in [550.0, 0.0, -1.0, 1e-30, 1e30, f64::NAN] {
                        let r = thin_film_reflectance(c, d, n2, n3, l);
                        assert!((0.0..=1.0).contains(&r), "({c}, {d}, {n2}, {n3}, {l}) = {r}");
                        let as32 = |x: f64| x as f32;
                        let r32 = thin_film_reflectance_f32(as32(c), as32(d), as32(n2), as32(n3), as32(l));
                        assert!((0.0..=1.0).contains(&r32), "f32 ({c}, {d}, {n2}, {n3}, {l}) = {r32}");
                    }
                    let rgb = thin_film_rgb(c, d, n2, n3);
                    assert!(rgb.is_finite() && rgb.min_element() >= 0.0 && rgb.max_element() <= 1.0);
                }
            }
            let spectral = thin_film_spectral(c, d, 1.33, 1.5, 16);
            assert!(spectral.is_finite(), "spectral({c}, {d}) = {spectral}");
        }
    }
    // The named failure points, with every method.
    for (c, d, n_film, n_sub) in [
        (1.0, 0.0, 1.33, 1.5),
        (0.0, 300.0, 1.33, 1.5),
        (1.0, 1e6, 1.33, 1.5),
        (0.3, 1e6, 1.33, 1.0),
        (1.0, 300.0, 1.0, 1.0),
        (0.0, 0.0, 1.0, 1.0),
        (2e-5, 0.0, 1.0, 1.0),
        (2e-5, 500.0, 1.0001, 1.0),
        (1.0, 300.0, 1.0, 1.5),
    ] {
        for n in [0, 1, 2, 64, 128, 1000] {
            assert!(thin_film_spectral(c, d, n_film, n_sub, n).is_finite(), "({c}, {d}, {n_film}, {n_sub}, {n})");
        }
        let tex = fringe_texture(16, d, n_film, n_sub, 32);
        assert!(tex.iter().flatten().all(|v| v.is_finite()));
        for nv in [c, 0.0, -1.0, f64::NAN, 1e-300] {
            for max_depth in [d, 0.0, -1.0, 1e-300, f64::NAN, f64::INFINITY] {
                assert!(thin_film_texture_lookup(&tex, d, nv, max_depth).is_finite());
            }
        }
    }
    // Spectral sample counts are clamped to 1..=128.
    assert_eq!(thin_film_spectral(0.9, 400.0, 1.33, 1.5, 0), thin_film_spectral(0.9, 400.0, 1.33, 1.5, 1));
    assert_eq!(thin_film_spectral(0.9, 400.0, 1.33, 1.5, 1000), thin_film_spectral(0.9, 400.0, 1.33, 1.5, 128));
}

#[test]
fn the_f32_algorithm_tracks_the_f64_one() {
    // What the GPU twin can be held to: f32 rounding, mostly of the phase.
    let mut rng = SplitMix64(13);
    let mut worst = 0.0f64;
    for _ in 0..100_000 {
        let (c, n2, n3) = (rng.range(0.0, 1.0) as f32, rng.range(1.0, 2.5) as f32, rng.range(1.0, 2.5) as f32);
        let (d, l) = (rng.range(0.0, 2000.0) as f32, rng.range(380.0, 780.0) as f32);
        let r64 = thin_film_reflectance(c.into(), d.into(), n2.into(), n3.into(), l.into());
        let r32 = thin_film_reflectance_f32(c, d, n2, n3, l);
        worst = worst.max((r64 - f64::from(r32)).abs());
    }
    println!("worst |f32 - f64| over 100k films up to 2000 nm: {worst:.2e}");
    assert!(worst < 1e-4, "{worst}");
}

#[test]
fn reference_values() {
    let mut s = String::from("film 1.33 on glass 1.5, normal incidence\n");
    for d in [0.0, 250.0, 500.0] {
        let r = [450.0, 550.0, 650.0].map(|l| thin_film_reflectance(1.0, d, 1.33, 1.5, l));
        writeln!(
            s,
            "d {d:>3} nm: R(450, 550, 650) = [{:.9}, {:.9}, {:.9}]\n  rgb      = {:.9}\n  spectral = {:.9}",
            r[0],
            r[1],
            r[2],
            thin_film_rgb(1.0, d, 1.33, 1.5),
            thin_film_spectral(1.0, d, 1.33, 1.5, 128)
        )
        .unwrap();
    }
    writeln!(s, "soap bubble 1.33 in air, 400 nm, 45 degrees").unwrap();
    let c = 0.5f64.sqrt();
    writeln!(s, "  R(550) = {:.9}", thin_film_reflectance(c, 400.0, 1.33, 1.0, 550.0)).unwrap();
    writeln!(s, "  rgb      = {:.9}", thin_film_rgb(c, 400.0, 1.33, 1.0)).unwrap();
    writeln!(s, "  spectral = {:.9}", thin_film_spectral(c, 400.0, 1.33, 1.0, 128)).unwrap();
    insta::assert_snapshot!(s);
}
