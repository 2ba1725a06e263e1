//! Timings that rank: the median's confidence interval holds the true
//! median as often as it says, and the Pareto front treats settings whose
//! intervals overlap as tied on time.

use lucent_eval::{Sweep, median_interval};

/// SplitMix64, for reproducible draws.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn the_stated_confidence_is_the_binomial_one() {
    let c = |n: usize| median_interval(&vec![1.0; n]).unwrap().confidence;
    assert!((c(3) - 0.75).abs() < 1e-12);
    assert!((c(5) - 0.9375).abs() < 1e-12);
    assert!((c(6) - 0.96875).abs() < 1e-12);
    // From 9 samples the interval drops the extremes: 1 - 2 * 10 / 512.
    assert!((c(9) - (1.0 - 20.0 / 512.0)).abs() < 1e-12);
    for n in 6..60 {
        assert!(c(n) >= 0.95, "n = {n}: {}", c(n));
    }
    assert!(median_interval(&[f64::NAN]).is_none());
    let i = median_interval(&[5.0, 1.0, f64::INFINITY, 3.0]).unwrap();
    assert_eq!((i.median, i.lo, i.hi), (3.0, 1.0, 5.0));
}

#[test]
fn the_interval_holds_the_true_median_as_often_as_it_says() {
    // A skewed timing distribution (a floor plus exponential noise, plus
    // one draw in ten descheduled ten times longer), median known by
    // sampling it a million times.
    let mut rng = Rng(3);
    let mut draw = || {
        let t = 10.0 - 2.0 * rng.next().max(1e-12).ln();
        if rng.next() < 0.1 { t * 10.0 } else { t }
    };
    let mut big: Vec<f64> = (0..1_000_000).map(|_| draw()).collect();
    big.sort_by(f64::total_cmp);
    let truth = big[big.len() / 2];
    for n in [7usize, 9, 15] {
        let trials = 4000;
        let held = (0..trials)
            .filter(|_| {
                let s: Vec<f64> = (0..n).map(|_| draw()).collect();
                let i = median_interval(&s).unwrap();
                i.lo <= truth && truth <= i.hi
            })
            .count();
        let rate = held as f64 / trials as f64;
        let stated = median_interval(&vec![0.0; n]).unwrap().confidence;
        // Within four standard errors of the stated coverage.
        let se = (stated * (1.0 - stated) / trials as f64).sqrt();
        assert!((rate - stated).abs() < 4.0 * se + 1e-3, "n = {n}: held {rate}, stated {stated}");
    }
}

#[test]
fn settings_whose_times_overlap_are_ranked_by_error_alone() {
    let interval = |median: f64, lo: f64, hi: f64| lucent_eval::Interval { median, lo, hi, confidence: 0.95 };
    let mut sweep = Sweep::new("t", "t", "error", "time");
    // a is faster by median but ties with b within noise; b is more accurate.
    sweep.push("a", &[], interval(10.0, 8.0, 14.0), 0.02);
    sweep.push("b", &[], interval(12.0, 9.0, 15.0), 0.01);
    // c is surely faster than both, and worse: it stays on the front.
    sweep.push("c", &[], interval(3.0, 2.9, 3.1), 0.05);
    // d is surely slower than b and worse: dominated.
    sweep.push("d", &[], interval(30.0, 29.0, 31.0), 0.015);
    let front: Vec<&str> = sweep.pareto_front().iter().map(|&i| sweep.points[i].label.as_str()).collect();
    assert_eq!(front, ["c", "b"]);
    // Without intervals a's lower median would keep it on the front.
    let mut plain = Sweep::new("t", "t", "error", "time");
    for p in &sweep.points {
        plain.push(p.label.clone(), &[], p.ms, p.error);
    }
    let front: Vec<&str> = plain.pareto_front().iter().map(|&i| plain.points[i].label.as_str()).collect();
    assert_eq!(front, ["c", "a", "b"]);
    let csv = sweep.to_csv();
    assert!(csv.starts_with("label,ms,ms_lo,ms_hi,error,pareto\n"), "{csv}");
    assert!(csv.contains("a,10.000000,8.000000,14.000000,2.000000e-2,false"), "{csv}");
}

/// Ties on time do not chain: the texture method ties N = 8 on time, N = 8
/// ties N = 16, yet the texture method is surely faster than N = 16 (the
/// committed thin-film run had this shape). N = 16 beats N = 8 on error and
/// N = 8 beats the texture method, but N = 8 is off the front, so nothing
/// that stays on it beats the texture method: it must stay.
#[test]
fn a_point_leaves_the_front_only_for_one_that_stays() {
    let interval = |median: f64, lo: f64, hi: f64| lucent_eval::Interval { median, lo, hi, confidence: 0.95 };
    let mut sweep = Sweep::new("t", "t", "error", "time");
    sweep.push("texture", &[], interval(7.0, 6.8, 7.3), 14.0);
    sweep.push("N=8", &[], interval(7.3, 7.2, 7.6), 8.0);
    sweep.push("N=16", &[], interval(7.6, 7.5, 8.0), 0.78);
    let front: Vec<&str> = sweep.pareto_front().iter().map(|&i| sweep.points[i].label.as_str()).collect();
    assert_eq!(front, ["texture", "N=16"]);
    assert_eq!(sweep.cheapest_within(10.0).unwrap().label, "N=16");
    assert_eq!(sweep.cheapest_within(20.0).unwrap().label, "texture");
}
