// Colour from spectra: the CIE 1931 colour-matching functions (the fit of
// Wyman, Sloan and Shirley 2013), XYZ to linear sRGB, and the normalisation
// that maps a white reflector to (1, 1, 1); twin of cie.rs, which documents
// them. Needs nothing but itself.

const SPECTRAL_MIN_NM: f32 = 380.0;
const SPECTRAL_MAX_NM: f32 = 780.0;

const D65_WHITE_XYZ: vec3<f32> = vec3<f32>(0.9504559270516717, 1.0, 1.0890577507598784);

// The rows of the XYZ -> linear sRGB matrix.
const SRGB_FROM_XYZ_R: vec3<f32> = vec3<f32>(3.2409699419045213, -1.5373831775700935, -0.4986107602930033);
const SRGB_FROM_XYZ_G: vec3<f32> = vec3<f32>(-0.9692436362808798, 1.8759675015077206, 0.04155505740717561);
const SRGB_FROM_XYZ_B: vec3<f32> = vec3<f32>(0.05563007969699361, -0.20397695888897657, 1.0569715142428786);

fn cie_lobe(lambda_nm: f32, mu: f32, inv_below: f32, inv_above: f32) -> f32 {
    let t = (lambda_nm - mu) * select(inv_above, inv_below, lambda_nm < mu);
    return exp(-0.5 * t * t);
}

fn cie_cmf(lambda_nm: f32) -> vec3<f32> {
    let l = lambda_nm;
    return vec3<f32>(
        1.056 * cie_lobe(l, 599.8, 0.0264, 0.0323) + 0.362 * cie_lobe(l, 442.0, 0.0624, 0.0374)
            - 0.065 * cie_lobe(l, 501.1, 0.0490, 0.0382),
        0.821 * cie_lobe(l, 568.8, 0.0213, 0.0247) + 0.286 * cie_lobe(l, 530.9, 0.0613, 0.0322),
        1.217 * cie_lobe(l, 437.0, 0.0845, 0.0278) + 0.681 * cie_lobe(l, 459.0, 0.0385, 0.0725),
    );
}

fn xyz_to_linear_srgb(xyz: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(dot(SRGB_FROM_XYZ_R, xyz), dot(SRGB_FROM_XYZ_G, xyz), dot(SRGB_FROM_XYZ_B, xyz));
}

fn xyz_to_srgb_white_balanced(xyz: vec3<f32>, white_xyz: vec3<f32>) -> vec3<f32> {
    return xyz_to_linear_srgb(xyz * (D65_WHITE_XYZ / max(white_xyz, vec3<f32>(1e-30))));
}

fn spectral_wavelength(k: u32, n: u32) -> f32 {
    return SPECTRAL_MIN_NM + (SPECTRAL_MAX_NM - SPECTRAL_MIN_NM) * (f32(k) + 0.5) / f32(max(n, 1u));
}
