//! Class labels: invariant under small deformations that cross no obstacle, changed by
//! moving a path across one (plane, sphere, torus, Möbius strip, Klein bottle); the
//! paper's surfaces give their modes pairwise different labels.

use pathmodes::homotopy::label;
use pathmodes::io::{LoadedProblem, Scene, load_problem};
use pathmodes::modes::densify;
use pathmodes::pipeline::RunOptions;
use pathmodes::prelude::*;
use pathmodes::{Problem, with_problem};
use proptest::prelude::*;
use std::f64::consts::PI;

fn world(name: &str) -> LoadedProblem {
    load_problem(format!("{}/worlds/{name}.toml", env!("CARGO_MANIFEST_DIR")).as_ref())
        .expect("world loads")
}

/// The path through `waypoints` (coordinates), drawn by the space, as coordinates; `None`
/// when a state of it is in collision.
fn drawn<S: StateSpace>(p: &Problem<S>, waypoints: &[[f64; 2]]) -> Option<Vec<Vec<f64>>> {
    let states: Vec<S::State> = waypoints
        .iter()
        .map(|w| {
            let mut s = p.space.state_from_coordinates(w).ok()?;
            p.space.enforce_bounds(&mut s);
            Some(s)
        })
        .collect::<Option<_>>()?;
    let dense = densify(&p.space, &states, 0.005 * p.space.maximum_extent());
    dense
        .iter()
        .all(|s| p.validity.is_valid(s))
        .then(|| dense.iter().map(|s| p.space.coordinates(s)).collect())
}

/// `path` with its interior states moved by a smooth bump of amplitude `t × amp`
/// (end points fixed: whole frequencies).
fn bumped(path: &[Vec<f64>], amp: [f64; 2], freq: [f64; 2], t: f64) -> Vec<[f64; 2]> {
    let n = (path.len() - 1).max(1) as f64;
    path.iter()
        .enumerate()
        .map(|(i, s)| {
            let x = i as f64 / n;
            [
                s[0] + t * amp[0] * (PI * freq[0] * x).sin(),
                s[1] + t * amp[1] * (PI * freq[1] * x).sin(),
            ]
        })
        .collect()
}

/// Whether the deformation of `base` by the bump, checked at 11 stages, stays free; and
/// the two ends' labels.
fn deformed_labels<S: StateSpace>(
    p: &Problem<S>,
    scene: &Scene,
    base: &[Vec<f64>],
    amp: [f64; 2],
    freq: [f64; 2],
) -> Option<(String, String)> {
    let mut last = None;
    for k in 0..=10 {
        let stage = drawn(p, &bumped(base, amp, freq, k as f64 / 10.0))?;
        last = Some(stage);
    }
    Some((label(scene, base)?, label(scene, &last?)?))
}

/// The half-extents of the blocked states around `centre` within `window` (a grid scan).
fn hole_box<S: StateSpace>(p: &Problem<S>, centre: [f64; 2], window: [f64; 2]) -> [f64; 2] {
    let mut ext = [0.0f64, 0.0f64];
    for i in -60..=60 {
        for j in -60..=60 {
            let d = [window[0] * i as f64 / 60.0, window[1] * j as f64 / 60.0];
            let Ok(mut s) = p
                .space
                .state_from_coordinates(&[centre[0] + d[0], centre[1] + d[1]])
            else {
                continue;
            };
            p.space.enforce_bounds(&mut s);
            if !p.validity.is_valid(&s) {
                ext = [ext[0].max(d[0].abs()), ext[1].max(d[1].abs())];
            }
        }
    }
    ext
}

/// A path from `start` round the box `centre ± half` on the side `side` (±1 in v) to
/// `goal`.
fn around(
    start: [f64; 2],
    goal: [f64; 2],
    centre: [f64; 2],
    half: [f64; 2],
    side: f64,
) -> Vec<[f64; 2]> {
    let (a, b) = (half[0], side * half[1]);
    vec![
        start,
        [centre[0] - a, centre[1]],
        [centre[0] - a, centre[1] + b],
        [centre[0] + a, centre[1] + b],
        [centre[0] + a, centre[1]],
        goal,
    ]
}

/// One space's two properties, on `cases` random cases each.
struct Case {
    world: &'static str,
    /// A point inside the hole the "across" property goes round, and a window holding
    /// the hole (and no other).
    hole: [f64; 2],
    window: [f64; 2],
    /// Where random start and goal coordinates are drawn.
    domain: [[f64; 2]; 2],
}

const CASES: [Case; 6] = [
    Case {
        world: "plane-one-disc",
        hole: [5.0, 5.0],
        window: [2.0, 2.0],
        domain: [[0.0, 10.0], [0.0, 10.0]],
    },
    Case {
        world: "plane-cup",
        hole: [6.5, 5.0],
        window: [4.0, 4.0],
        domain: [[0.0, 10.0], [0.0, 10.0]],
    },
    Case {
        world: "sphere",
        hole: [0.0, PI / 2.0],
        window: [1.0, 1.0],
        domain: [[-PI, PI], [0.2, 2.9]],
    },
    Case {
        world: "torus",
        hole: [1.57, 1.57],
        window: [1.2, 1.5],
        domain: [[0.0, 2.0 * PI], [0.0, 2.0 * PI]],
    },
    Case {
        world: "mobius",
        hole: [1.586, 0.0],
        window: [0.8, 0.45],
        domain: [[0.0, 2.0 * PI], [-0.5, 0.5]],
    },
    Case {
        world: "klein",
        hole: [0.54, 1.1],
        window: [0.4, 1.0],
        domain: [[0.0, PI], [0.0, 2.0 * PI]],
    },
];

fn point_in(domain: [[f64; 2]; 2], f: [f64; 2]) -> [f64; 2] {
    [
        domain[0][0] + f[0] * (domain[0][1] - domain[0][0]),
        domain[1][0] + f[1] * (domain[1][1] - domain[1][0]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, max_global_rejects: 50_000, ..ProptestConfig::default() })]

    /// Moving a path a little, through free states only, keeps its label.
    #[test]
    fn labels_survive_small_free_deformations(
        which in 0..CASES.len(),
        pts in prop::array::uniform3(prop::array::uniform2(0.02f64..0.98)),
        amp in prop::array::uniform2(-0.08f64..0.08),
        freq in prop::array::uniform2(1u32..5),
    ) {
        let case = &CASES[which];
        let loaded = world(case.world);
        let scene = &loaded.scene;
        let waypoints: Vec<[f64; 2]> = pts.iter().map(|&f| point_in(case.domain, f)).collect();
        let freq = [f64::from(freq[0]), f64::from(freq[1])];
        let result = with_problem!(&loaded.problem, p => {
            drawn(p, &waypoints).and_then(|base| deformed_labels(p, scene, &base, amp, freq))
        });
        prop_assume!(result.is_some());
        let (before, after) = result.unwrap();
        prop_assert_eq!(before, after, "{}", case.world);
    }

    /// Two paths that differ by going round one hole on either side get different labels.
    #[test]
    fn labels_change_across_an_obstacle(
        which in 0..CASES.len(),
        ends in prop::array::uniform2(prop::array::uniform2(0.02f64..0.98)),
        margin in 0.05f64..0.2,
    ) {
        let case = &CASES[which];
        let loaded = world(case.world);
        let scene = &loaded.scene;
        let (start, goal) = (point_in(case.domain, ends[0]), point_in(case.domain, ends[1]));
        let labels = with_problem!(&loaded.problem, p => {
            let half = hole_box(p, case.hole, case.window);
            let half = [half[0] + margin, half[1] + margin];
            let one = drawn(p, &around(start, goal, case.hole, half, 1.0));
            let other = drawn(p, &around(start, goal, case.hole, half, -1.0));
            one.zip(other).map(|(a, b)| (label(scene, &a), label(scene, &b)))
        });
        prop_assume!(labels.is_some());
        let (a, b) = labels.unwrap();
        prop_assert!(a.is_some() && b.is_some());
        prop_assert_ne!(a, b, "{}", case.world);
    }
}

/// The Möbius strip's window fits the strip: the detour's v stays within ±w.
#[test]
fn case_windows_hold_their_holes() {
    for case in &CASES {
        let loaded = world(case.world);
        let half = with_problem!(&loaded.problem, p => hole_box(p, case.hole, case.window));
        assert!(
            half[0] > 0.0 && half[1] > 0.0,
            "{}: no hole at {:?}",
            case.world,
            case.hole
        );
        assert!(
            half[0] < 0.95 * case.window[0] && half[1] < 0.95 * case.window[1],
            "{}: hole {half:?} fills the window {:?}",
            case.world,
            case.window
        );
    }
}

/// On the paper's four surfaces the modes found carry pairwise different labels.
#[test]
fn paper_surfaces_label_modes_apart() {
    for name in ["sphere", "torus", "mobius", "klein"] {
        for seed in [1, 2, 3] {
            let mut loaded = world(name);
            loaded.problem.params_mut().seed = seed;
            let mut set = loaded.problem.run(&RunOptions::default()).unwrap();
            set.scene = Some(loaded.scene.clone());
            pathmodes::homotopy::label_modes(&mut set);
            let classes = set.classes.clone().expect("surface modes are labelled");
            assert_eq!(classes.unlabelled, 0, "{name} seed {seed}");
            assert!(
                classes.shared.is_empty(),
                "{name} seed {seed}: {:?}",
                set.modes.iter().map(|m| &m.class).collect::<Vec<_>>()
            );
            assert_eq!(classes.distinct, set.modes.len());
        }
    }
}

/// SE(2): the positions' H-signature tells the three windows apart; a body that does not
/// contain its origin gets no label.
#[test]
fn se2_windows_get_three_labels() {
    let loaded = world("se2-three-windows");
    let through = |y: f64| vec![vec![1.0, 5.0, 0.0], vec![5.0, y, 0.3], vec![9.0, 5.0, 0.0]];
    let labels: Vec<Option<String>> = [2.0, 5.0, 8.0]
        .iter()
        .map(|&y| label(&loaded.scene, &through(y)))
        .collect();
    assert!(labels.iter().all(Option::is_some), "{labels:?}");
    assert!(
        labels[0] != labels[1] && labels[1] != labels[2] && labels[0] != labels[2],
        "{labels:?}"
    );
    // Turning the body on the way does not change the label.
    let turned = vec![
        vec![1.0, 5.0, 0.0],
        vec![5.0, 2.0, 3.0],
        vec![7.0, 3.0, -2.0],
        vec![9.0, 5.0, 0.0],
    ];
    assert_eq!(label(&loaded.scene, &turned), labels[0]);
    let mut offset = loaded.scene.clone();
    for part in &mut offset.robot.shapes {
        part.pose.xyz[0] += 2.0;
    }
    assert_eq!(label(&offset, &through(5.0)), None);
}
