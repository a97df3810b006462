//! Synthetic path databases: recorded-looking paths made by perturbing known modes, for
//! testing and timing [`compress`](super::compress).

use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::{RngExt, SeedableRng};

/// How [`perturbed_paths`] perturbs.
#[derive(Clone, Debug, PartialEq)]
pub struct PerturbOptions {
    /// Number of paths to make (taken from the modes in turn: path `i` from mode
    /// `i % modes`).
    pub count: usize,
    /// States per path (resampled evenly by length along the mode, ends kept).
    pub states: usize,
    /// Largest smooth displacement of a coordinate, in coordinate units.
    pub amplitude: f64,
    /// Largest extra jitter of each state's coordinates, in coordinate units.
    pub jitter: f64,
    /// Seed; path `i` uses its own generator seeded from this and `i`.
    pub seed: u64,
}

/// Paths near `modes`, each with the source mode's index: every mode is resampled to
/// `states` states, then each coordinate of the interior states is displaced by a smooth
/// bump `Σ_j a_j sin(jπt)` (three harmonics, `Σ|a_j| ≤ amplitude`, zero at the ends)
/// plus independent jitter (`≤ jitter`, tapered to zero at the ends). A perturbed path
/// that is out of bounds or collides is drawn again (32 times, the displacement halved
/// every eight); after that the resampled mode itself is used, or, if even that touches
/// an obstacle, the mode as it is. Start and goal are kept exactly.
///
/// Every coordinate is displaced, which suits the plane, the surfaces and joint spaces,
/// not quaternion coordinates. Deterministic: the result depends only on the arguments.
pub fn perturbed_paths<S: StateSpace>(
    problem: &Problem<S>,
    modes: &[Path<S>],
    options: &PerturbOptions,
) -> Vec<(usize, Vec<Vec<f64>>)> {
    if modes.is_empty() {
        return Vec::new();
    }
    let resampled: Vec<Path<S>> = modes
        .iter()
        .map(|m| resample(problem, m, options.states.max(2)))
        .collect();
    (0..options.count)
        .map(|i| {
            let k = i % modes.len();
            let mut rng = PlannerRng::seed_from_u64(
                options.seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15),
            );
            let base = &resampled[k];
            // Modes hug obstacles, so about half of the random bumps push a path into
            // one: draw again, halving the displacement every eight draws.
            for attempt in 0..32 {
                let scale = 0.5f64.powi(attempt / 8);
                if let Some(path) = perturb(problem, base, options, scale, &mut rng) {
                    return (k, path);
                }
            }
            let fallback = if problem.check_path(base) {
                base
            } else {
                &modes[k]
            };
            (
                k,
                fallback
                    .iter()
                    .map(|s| problem.space.coordinates(s))
                    .collect(),
            )
        })
        .collect()
}

/// `n` states evenly spaced by length along `path` (its end points included).
fn resample<S: StateSpace>(problem: &Problem<S>, path: &[S::State], n: usize) -> Path<S> {
    let space = &problem.space;
    let mut lengths = vec![0.0];
    for w in path.windows(2) {
        lengths.push(lengths[lengths.len() - 1] + space.distance(&w[0], &w[1]));
    }
    let total = lengths[lengths.len() - 1];
    let mut out = Vec::with_capacity(n);
    let mut segment = 0;
    for i in 0..n {
        let s = total * i as f64 / (n - 1) as f64;
        while segment + 2 < lengths.len() && lengths[segment + 1] < s {
            segment += 1;
        }
        let span = lengths[segment + 1] - lengths[segment];
        let t = if span > 0.0 {
            ((s - lengths[segment]) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(space.interpolate(&path[segment], &path[segment + 1], t));
    }
    out[0] = path[0].clone();
    out[n - 1] = path[path.len() - 1].clone();
    out
}

fn perturb<S: StateSpace>(
    problem: &Problem<S>,
    base: &[S::State],
    options: &PerturbOptions,
    scale: f64,
    rng: &mut PlannerRng,
) -> Option<Vec<Vec<f64>>> {
    let space = &problem.space;
    let dimension = space.dimension();
    // Three harmonics per coordinate, amplitudes summing to at most `amplitude`.
    let harmonics: Vec<[f64; 3]> = (0..dimension)
        .map(|_| {
            let a = [0.5, 0.3, 0.2].map(|w| w * options.amplitude * rng.random_range(-1.0..=1.0));
            a.map(|x| x * scale)
        })
        .collect();
    let n = base.len();
    let mut path: Path<S> = Vec::with_capacity(n);
    for (i, state) in base.iter().enumerate() {
        if i == 0 || i == n - 1 {
            path.push(state.clone());
            continue;
        }
        let t = i as f64 / (n - 1) as f64;
        let taper = (std::f64::consts::PI * t).sin();
        let mut c = space.coordinates(state);
        for (d, value) in c.iter_mut().enumerate() {
            let bump: f64 = (0..3)
                .map(|j| harmonics[d][j] * ((j + 1) as f64 * std::f64::consts::PI * t).sin())
                .sum();
            let jitter = options.jitter * scale * taper * rng.random_range(-1.0..=1.0);
            *value += bump + jitter;
        }
        let mut s = space.state_from_coordinates(&c).ok()?;
        space.enforce_bounds(&mut s);
        path.push(s);
    }
    problem
        .check_path(&path)
        .then(|| path.iter().map(|s| space.coordinates(s)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::PlannerParams;

    #[test]
    fn perturbed_paths_are_valid_keep_their_ends_and_are_reproducible() {
        let p = crate::problem::fixtures::disc(1.0, PlannerParams::default());
        let modes = vec![
            vec![[1.0, 5.0], [5.0, 7.0], [9.0, 5.0]],
            vec![[1.0, 5.0], [5.0, 3.0], [9.0, 5.0]],
        ];
        let options = PerturbOptions {
            count: 20,
            states: 50,
            amplitude: 0.5,
            jitter: 0.05,
            seed: 3,
        };
        let paths = perturbed_paths(&p, &modes, &options);
        assert_eq!(paths.len(), 20);
        assert_eq!(paths, perturbed_paths(&p, &modes, &options));
        let mut moved = 0;
        for (i, (k, path)) in paths.iter().enumerate() {
            assert_eq!(*k, i % 2);
            assert_eq!(path.len(), 50);
            assert_eq!(path[0], vec![1.0, 5.0]);
            assert_eq!(path[49], vec![9.0, 5.0]);
            let states: Vec<[f64; 2]> = path.iter().map(|c| [c[0], c[1]]).collect();
            assert!(p.check_path(&states));
            // Above the disc for mode 0, below for mode 1.
            assert_eq!(path[25][1] > 5.0, *k == 0);
            moved += usize::from((path[25][1] - [7.0, 3.0][*k]).abs() > 1e-3);
        }
        assert!(moved > 15, "only {moved} paths were perturbed");
    }
}
