//! SE(2) and SE(3) against the generic sanity checks, their gluings (θ ± 2π, q ≡ -q),
//! and a test that orientations are sampled uniformly.

use pathmodes::prelude::*;
use pathmodes::space::{PlannerRng, Se2, Se3, sanity};
use rand::SeedableRng;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI, TAU};

const TRIALS: usize = 2_000;

#[test]
fn se2_passes_the_sanity_checks() {
    let se2 = Se2::new([[0.0, 10.0], [-2.0, 3.0]], 0.3, 0.7).unwrap();
    sanity::check_space(&se2, 11, TRIALS).unwrap();
    // A heavy rotation weight: turning dominates the metric.
    let heavy = Se2::new([[0.0, 1.0], [0.0, 1.0]], 0.0, 25.0).unwrap();
    sanity::check_space(&heavy, 12, TRIALS).unwrap();
}

#[test]
fn se3_passes_the_sanity_checks() {
    let se3 = Se3::new([[0.0, 10.0], [-2.0, 3.0], [0.0, 4.0]], 0.7).unwrap();
    sanity::check_space(&se3, 13, TRIALS).unwrap();
    let heavy = Se3::new([[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]], 25.0).unwrap();
    sanity::check_space(&heavy, 14, TRIALS).unwrap();
}

#[test]
fn se2_angles_wrap_around() {
    let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 2.0).unwrap();
    let pairs = vec![
        (vec![1.0, 1.0, 0.5], vec![1.0, 1.0, 0.5 + TAU], 0.0),
        (
            vec![1.0, 1.0, PI - 0.1],
            vec![1.0, 1.0, -PI + 0.1],
            2.0 * 0.2,
        ),
        (vec![1.0, 1.0, 0.0], vec![4.0, 5.0, -7.0 * TAU], 5.0),
        (vec![1.0, 1.0, PI], vec![1.0, 1.0, -PI], 0.0),
    ];
    sanity::check_gluing(&se2, &pairs, 1e-9).unwrap();
}

#[test]
fn se3_identifies_q_with_minus_q() {
    let se3 = Se3::new([[0.0, 10.0], [0.0, 10.0], [0.0, 10.0]], 1.0).unwrap();
    let h = FRAC_1_SQRT_2;
    let pairs = vec![
        (
            vec![1.0, 1.0, 1.0, 0.0, 0.0, h, h],
            vec![1.0, 1.0, 1.0, 0.0, 0.0, -h, -h],
            0.0,
        ),
        // A half turn about x, either way round, is π away from the identity.
        (
            vec![1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            vec![1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
            PI,
        ),
        // Non-unit quaternions are normalized.
        (
            vec![1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 3.0],
            vec![1.0, 1.0, 1.0, 0.0, 0.0, 2.0, 2.0],
            FRAC_PI_2,
        ),
    ];
    sanity::check_gluing(&se3, &pairs, 1e-9).unwrap();
}

/// Under the Haar measure the rotation angle θ of a uniform rotation has density
/// `(1 - cos θ) / π` on `[0, π]`: compare binned counts with a chi-square bound.
#[test]
fn se3_orientations_are_uniform() {
    let se3 = Se3::new([[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]], 1.0).unwrap();
    let identity = [0.5, 0.5, 0.5, 0.0, 0.0, 0.0, 1.0];
    let mut rng = PlannerRng::seed_from_u64(21);
    const BINS: usize = 12;
    const N: usize = 60_000;
    let mut counts = [0usize; BINS];
    for _ in 0..N {
        let mut s = se3.sample_uniform(&mut rng);
        s[..3].copy_from_slice(&identity[..3]);
        let theta = se3.distance(&identity, &s);
        let bin = ((theta / PI) * BINS as f64).floor() as usize;
        counts[bin.min(BINS - 1)] += 1;
    }
    // P(θ ≤ x) = (x - sin x) / π.
    let cdf = |x: f64| (x - x.sin()) / PI;
    let mut chi2 = 0.0;
    for (k, &c) in counts.iter().enumerate() {
        let (lo, hi) = (
            PI * k as f64 / BINS as f64,
            PI * (k + 1) as f64 / BINS as f64,
        );
        let expected = N as f64 * (cdf(hi) - cdf(lo));
        chi2 += (c as f64 - expected).powi(2) / expected;
    }
    // 11 degrees of freedom: P(χ² > 31.3) ≈ 0.001.
    assert!(chi2 < 31.3, "chi-square {chi2} for counts {counts:?}");
}

#[test]
fn rigid_spaces_reject_bad_input() {
    assert!(Se2::new([[0.0, 1.0], [1.0, 1.0]], 0.0, 1.0).is_err());
    assert!(Se2::new([[0.0, 1.0], [0.0, 1.0]], f64::NAN, 1.0).is_err());
    assert!(Se2::new([[0.0, 1.0], [0.0, 1.0]], 0.0, -1.0).is_err());
    assert!(Se3::new([[0.0, 1.0], [0.0, 1.0], [0.0, f64::INFINITY]], 1.0).is_err());
    let se3 = Se3::new([[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]], 1.0).unwrap();
    assert!(se3.state_from_coordinates(&[0.0; 7]).is_err());
    assert!(se3.state_from_coordinates(&[0.0; 3]).is_err());
    let se2 = Se2::new([[0.0, 1.0], [0.0, 1.0]], 0.0, 1.0).unwrap();
    assert!(se2.state_from_coordinates(&[0.0, 0.0]).is_err());
    assert_eq!(se2.kind(), "se2");
    assert_eq!(se3.kind(), "se3");
}
