//! The universal covers of the flat torus, Möbius strip and Klein bottle: the plane of
//! their coordinates with the deck transformations the seams glue by.

use std::f64::consts::{PI, TAU};

/// A deck transformation: `k` periods along `u` (each flipping `v` on the Möbius strip
/// and the Klein bottle), then `m` periods of 2π along `v` (torus, Klein bottle).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Deck {
    /// Periods along `u`.
    pub k: i64,
    /// Periods of 2π along `v`.
    pub m: i64,
}

/// Which surface's cover.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cover {
    /// `(u, v) ~ (u + 2π, v) ~ (u, v + 2π)`.
    Torus,
    /// `(u, v) ~ (u + 2π, -v)`, `v ∈ [-w, w]`.
    Mobius,
    /// `(u, v) ~ (u + π, π - v) ~ (u, v + 2π)`.
    Klein,
}

impl Cover {
    /// The period along `u`.
    pub fn period_u(self) -> f64 {
        match self {
            Cover::Torus | Cover::Mobius => TAU,
            Cover::Klein => PI,
        }
    }

    /// Whether `v` is periodic (period 2π).
    fn periodic_v(self) -> bool {
        !matches!(self, Cover::Mobius)
    }

    /// The image of `p` under `g`.
    pub fn apply(self, g: Deck, [u, v]: [f64; 2]) -> [f64; 2] {
        let odd = g.k.rem_euclid(2) == 1;
        let u = u + g.k as f64 * self.period_u();
        let v = match (self, odd) {
            (Cover::Torus, _) | (_, false) => v,
            (Cover::Mobius, true) => -v,
            (Cover::Klein, true) => PI - v,
        };
        let v = if self.periodic_v() {
            v + g.m as f64 * TAU
        } else {
            v
        };
        [u, v]
    }

    /// Whether `g` reverses orientation (flips `v`).
    pub fn flips(self, g: Deck) -> bool {
        self != Cover::Torus && g.k.rem_euclid(2) == 1
    }

    /// The deck transformation taking `s` nearest to `near`, and that image.
    pub fn nearest_image(self, s: [f64; 2], near: [f64; 2]) -> (Deck, [f64; 2]) {
        let k0 = ((near[0] - s[0]) / self.period_u()).round() as i64;
        let mut best = (Deck { k: k0, m: 0 }, s, f64::INFINITY);
        for k in k0 - 1..=k0 + 1 {
            let p = self.apply(Deck { k, m: 0 }, s);
            let m = if self.periodic_v() {
                ((near[1] - p[1]) / TAU).round() as i64
            } else {
                0
            };
            let g = Deck { k, m };
            let q = self.apply(g, s);
            let d = (q[0] - near[0]).powi(2) + (q[1] - near[1]).powi(2);
            if d < best.2 {
                best = (g, q, d);
            }
        }
        (best.0, best.1)
    }

    /// The path lifted into the cover: its first state as given, every next state the
    /// image nearest to the previous lifted one (the spaces interpolate along the
    /// shortest image, so the lift is the path the space draws).
    pub fn lift(self, states: &[[f64; 2]]) -> Vec<[f64; 2]> {
        let mut out: Vec<[f64; 2]> = Vec::with_capacity(states.len());
        for &s in states {
            let next = match out.last() {
                None => s,
                Some(&prev) => self.nearest_image(s, prev).1,
            };
            out.push(next);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn klein_gluing_and_lift() {
        let k = Cover::Klein;
        let g = Deck { k: 1, m: 0 };
        assert_eq!(k.apply(g, [0.5, 1.0]), [0.5 + PI, PI - 1.0]);
        assert!(k.flips(g) && !k.flips(Deck { k: 2, m: 3 }));
        // Across the seam u = π: (π - 0.05, 1.0) continues to (0.05, π - 1.0).
        let lifted = k.lift(&[[PI - 0.05, 1.0], [0.05, PI - 1.0]]);
        assert!((lifted[1][0] - (PI + 0.05)).abs() < 1e-12 && (lifted[1][1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn mobius_lift_flips() {
        let lifted = Cover::Mobius.lift(&[[TAU - 0.05, 0.3], [0.05, -0.3]]);
        assert!((lifted[1][0] - (TAU + 0.05)).abs() < 1e-12 && (lifted[1][1] - 0.3).abs() < 1e-12);
    }
}
