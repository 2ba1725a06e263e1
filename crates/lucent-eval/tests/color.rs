//! CIEDE2000 against the published test data, and linear sRGB to CIELAB.

use lucent_eval::{D65_WHITE, delta_e2000, linear_srgb_to_lab};

/// Table 1 of Sharma, Wu and Dalal, "The CIEDE2000 color-difference
/// formula: implementation notes, supplementary test data, and
/// mathematical observations" (Color Res. Appl. 30(1), 2005): all 34 pairs
/// `(L*a*b* 1, L*a*b* 2, ΔE00)`, given there to four decimals. Pairs 7 to 16
/// straddle the hue discontinuities (a neutral colour, hues 180 degrees
/// apart, the mean hue wrapping past 0) that a careless implementation
/// gets wrong.
const SHARMA_2005: [([f64; 3], [f64; 3], f64); 34] = [
    ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
    ([50.0, 3.1571, -77.2803], [50.0, 0.0, -82.7485], 2.8615),
    ([50.0, 2.8361, -74.0200], [50.0, 0.0, -82.7485], 3.4412),
    ([50.0, -1.3802, -84.2814], [50.0, 0.0, -82.7485], 1.0000),
    ([50.0, -1.1848, -84.8006], [50.0, 0.0, -82.7485], 1.0000),
    ([50.0, -0.9009, -85.5211], [50.0, 0.0, -82.7485], 1.0000),
    ([50.0, 0.0, 0.0], [50.0, -1.0, 2.0], 2.3669),
    ([50.0, -1.0, 2.0], [50.0, 0.0, 0.0], 2.3669),
    ([50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0009], 7.1792),
    ([50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0010], 7.1792),
    ([50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0011], 7.2195),
    ([50.0, 2.4900, -0.0010], [50.0, -2.4900, 0.0012], 7.2195),
    ([50.0, -0.0010, 2.4900], [50.0, 0.0009, -2.4900], 4.8045),
    ([50.0, -0.0010, 2.4900], [50.0, 0.0010, -2.4900], 4.8045),
    ([50.0, -0.0010, 2.4900], [50.0, 0.0011, -2.4900], 4.7461),
    ([50.0, 2.5, 0.0], [50.0, 0.0, -2.5], 4.3065),
    ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
    ([50.0, 2.5, 0.0], [61.0, -5.0, 29.0], 22.8977),
    ([50.0, 2.5, 0.0], [56.0, -27.0, -3.0], 31.9030),
    ([50.0, 2.5, 0.0], [58.0, 24.0, 15.0], 19.4535),
    ([50.0, 2.5, 0.0], [50.0, 3.1736, 0.5854], 1.0000),
    ([50.0, 2.5, 0.0], [50.0, 3.2972, 0.0], 1.0000),
    ([50.0, 2.5, 0.0], [50.0, 1.8634, 0.5757], 1.0000),
    ([50.0, 2.5, 0.0], [50.0, 3.2592, 0.3350], 1.0000),
    ([60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644),
    ([63.0109, -31.0961, -5.8663], [62.8187, -29.7946, -4.0864], 1.2630),
    ([61.2901, 3.7196, -5.3901], [61.4292, 2.2480, -4.9620], 1.8731),
    ([35.0831, -44.1164, 3.7933], [35.0232, -40.0716, 1.5901], 1.8645),
    ([22.7233, 20.0904, -46.6940], [23.0331, 14.9730, -42.5619], 2.0373),
    ([36.4612, 47.8580, 18.3852], [36.2715, 50.5065, 21.2231], 1.4146),
    ([90.8027, -2.0831, 1.4410], [91.1528, -1.6435, 0.0447], 1.4441),
    ([90.9257, -0.5406, -0.9208], [88.6381, -0.8985, -0.7239], 1.5381),
    ([6.7747, -0.2908, -2.4247], [5.8714, -0.0985, -2.2286], 0.6377),
    ([2.0776, 0.0795, -1.1350], [0.9033, -0.0636, -0.5514], 0.9082),
];

#[test]
fn delta_e2000_matches_the_published_test_pairs() {
    for (i, (lab1, lab2, expected)) in SHARMA_2005.iter().enumerate() {
        let got = delta_e2000(*lab1, *lab2);
        // The table rounds to four decimals.
        assert!(
            (got - expected).abs() <= 5e-5,
            "pair {}: {lab1:?} vs {lab2:?} gave {got:.6}, expected {expected}",
            i + 1
        );
        // The formula is symmetric (the table lists some pairs both ways).
        let back = delta_e2000(*lab2, *lab1);
        assert!((got - back).abs() < 1e-12, "pair {}: {got} one way, {back} the other", i + 1);
    }
}

#[test]
fn delta_e2000_of_equal_colours_is_zero() {
    for lab in [[0.0, 0.0, 0.0], [50.0, 0.0, 0.0], [50.0, 2.6772, -79.7751], [100.0, -40.0, 60.0], [-3.0, 1.0, 1.0]] {
        assert_eq!(delta_e2000(lab, lab), 0.0, "{lab:?}");
    }
}

#[test]
fn delta_e2000_is_finite_for_out_of_range_colours() {
    let far = [[-20.0, 300.0, -300.0], [150.0, -1e3, 1e3], [0.0, 1e-300, -1e-300]];
    for a in far {
        for b in far {
            assert!(delta_e2000(a, b).is_finite(), "{a:?} vs {b:?}");
        }
    }
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn white_and_black_are_the_ends_of_the_lightness_axis() {
    assert!(close(linear_srgb_to_lab([1.0, 1.0, 1.0]), [100.0, 0.0, 0.0], 1e-12));
    assert_eq!(linear_srgb_to_lab([0.0, 0.0, 0.0]), [0.0, 0.0, 0.0]);
    // Greys are neutral at every level, and 18% grey is L* 49.5.
    for g in [1e-4, 0.01, 0.18, 0.5, 2.0] {
        let [_, a, b] = linear_srgb_to_lab([g; 3]);
        assert!(a.abs() < 1e-10 && b.abs() < 1e-10, "grey {g}: a* {a}, b* {b}");
    }
    assert!((linear_srgb_to_lab([0.18; 3])[0] - 49.496).abs() < 1e-3);
    // The D65 white of the matrix is the standard one, (0.3127, 0.3290).
    let sum: f64 = D65_WHITE.iter().sum();
    assert!((D65_WHITE[0] / sum - 0.3127).abs() < 1e-12 && (D65_WHITE[1] / sum - 0.3290).abs() < 1e-12);
    assert!((D65_WHITE[1] - 1.0).abs() < 1e-15);
}

#[test]
fn the_srgb_primaries_have_their_textbook_lab_values() {
    // Linear sRGB red, green and blue, as tabulated for D65 (e.g. by
    // Bruce Lindbloom's calculator), to 0.01.
    let cases = [
        ([1.0, 0.0, 0.0], [53.2408, 80.0925, 67.2032]),
        ([0.0, 1.0, 0.0], [87.7347, -86.1827, 83.1793]),
        ([0.0, 0.0, 1.0], [32.2970, 79.1875, -107.8602]),
    ];
    for (rgb, lab) in cases {
        let got = linear_srgb_to_lab(rgb);
        assert!(close(got, lab, 0.01), "{rgb:?}: {got:?}, expected {lab:?}");
    }
}

#[test]
fn negative_components_are_continued_not_clamped() {
    // Slightly out of gamut: finite, and close to the in-gamut neighbour.
    let inside = linear_srgb_to_lab([0.3, 0.0, 0.2]);
    let outside = linear_srgb_to_lab([0.3, -0.001, 0.2]);
    assert!(outside.iter().all(|v| v.is_finite()));
    assert!(delta_e2000(inside, outside) < 0.5, "{inside:?} vs {outside:?}");
    // All negative: below black, on the continued linear segment.
    let [l, _, _] = linear_srgb_to_lab([-0.01; 3]);
    assert!((l - -0.01 * 903.2963).abs() < 1e-3, "L* {l}");
    // Brighter than white goes above 100.
    assert!(linear_srgb_to_lab([2.0; 3])[0] > 100.0);
}
