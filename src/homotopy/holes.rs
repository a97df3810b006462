//! [`surface_holes`]: the holes of a torus, Möbius strip or Klein bottle as blocked
//! regions of the coordinate domain, each checked to be a disc, with one point in each.
//!
//! A ball cuts the surface where the surface passes through it; on the immersed Klein
//! bottle one ball can cut two sheets, so holes are found, not assumed: the domain is
//! scanned on a grid (a cell is blocked when its centre's 3-D point is closer to a ball
//! centre than the ball's radius plus the robot's), the blocked cells are grouped into
//! connected pieces across the seams, and each piece must be a disc (Euler
//! characteristic 1). Each piece gets one point: the surface point closest to a ball's
//! centre where that lies in it, otherwise the piece's deepest cell. If some piece is not
//! a disc the labels would not be exact, and there are none.

use super::cover::Cover;
use std::collections::BTreeSet;
use std::f64::consts::{PI, TAU};

/// Grid cells per axis of the scan.
pub const GRID: usize = 256;

/// The blocked pieces' points (in domain coordinates), or `None` when a piece is not a
/// disc. `point` embeds coordinates, `projections` are the balls' closest surface points,
/// `clearance(p)` is how far a 3-D point is from the nearest ball's blocking radius
/// (negative inside).
pub fn surface_holes(
    cover: Cover,
    half_width: f64,
    point: impl Fn([f64; 2]) -> [f64; 3],
    clearance: impl Fn([f64; 3]) -> f64,
    projections: &[[f64; 2]],
) -> Option<Vec<[f64; 2]>> {
    let grid = Grid::new(cover, half_width);
    let mut depth = vec![f64::NAN; GRID * GRID];
    for i in 0..GRID {
        for j in 0..GRID {
            let c = clearance(point(grid.centre(i, j)));
            if c < 0.0 {
                depth[i * GRID + j] = -c;
            }
        }
    }
    let blocked = |i: usize, j: usize| !depth[i * GRID + j].is_nan();
    let mut piece = vec![usize::MAX; GRID * GRID];
    let mut pieces: Vec<Vec<(usize, usize)>> = Vec::new();
    for i in 0..GRID {
        for j in 0..GRID {
            if !blocked(i, j) || piece[i * GRID + j] != usize::MAX {
                continue;
            }
            let id = pieces.len();
            let mut cells = vec![(i, j)];
            piece[i * GRID + j] = id;
            let mut k = 0;
            while k < cells.len() {
                let (a, b) = cells[k];
                k += 1;
                for di in -1..=1 {
                    for dj in -1..=1 {
                        if let Some((x, y)) = grid.cell(a as i64 + di, b as i64 + dj)
                            && blocked(x, y)
                            && piece[x * GRID + y] == usize::MAX
                        {
                            piece[x * GRID + y] = id;
                            cells.push((x, y));
                        }
                    }
                }
            }
            pieces.push(cells);
        }
    }
    if pieces
        .iter()
        .any(|cells| grid.euler_characteristic(cells) != 1)
    {
        return None;
    }
    // Points: projections first (in ball order), one per piece; then the deepest cell of
    // every piece without one.
    let mut points = Vec::new();
    let mut has_point = vec![false; pieces.len()];
    for &p in projections {
        if let Some((i, j)) = grid.cell_of(p) {
            let id = piece[i * GRID + j];
            if id != usize::MAX && !has_point[id] {
                has_point[id] = true;
                points.push(p);
            }
        }
    }
    for (id, cells) in pieces.iter().enumerate() {
        if !has_point[id] {
            let &(i, j) = cells
                .iter()
                .max_by(|a, b| depth[a.0 * GRID + a.1].total_cmp(&depth[b.0 * GRID + b.1]))?;
            points.push(grid.centre(i, j));
        }
    }
    Some(points)
}

/// The scan grid over the domain, with the seams' gluing.
struct Grid {
    cover: Cover,
    u0: f64,
    du: f64,
    v0: f64,
    dv: f64,
}

impl Grid {
    fn new(cover: Cover, half_width: f64) -> Self {
        let (u1, v0, v1) = match cover {
            Cover::Torus => (TAU, 0.0, TAU),
            Cover::Mobius => (TAU, -half_width, half_width),
            Cover::Klein => (PI, 0.0, TAU),
        };
        Grid {
            cover,
            u0: 0.0,
            du: u1 / GRID as f64,
            v0,
            dv: (v1 - v0) / GRID as f64,
        }
    }

    fn centre(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.u0 + (i as f64 + 0.5) * self.du,
            self.v0 + (j as f64 + 0.5) * self.dv,
        ]
    }

    fn cell_of(&self, p: [f64; 2]) -> Option<(usize, usize)> {
        let i = ((p[0] - self.u0) / self.du).floor() as i64;
        let j = ((p[1] - self.v0) / self.dv).floor() as i64;
        self.cell(i, j)
    }

    /// The cell at grid position `(i, j)`, glued across the seams (`None` off the
    /// Möbius strip's edges).
    fn cell(&self, i: i64, j: i64) -> Option<(usize, usize)> {
        let n = GRID as i64;
        let wraps = i.div_euclid(n);
        let i = i.rem_euclid(n);
        let odd = wraps.rem_euclid(2) == 1;
        let j = match (self.cover, odd) {
            (Cover::Torus, _) | (_, false) => j,
            // v ↦ -v: cell j ↦ n - 1 - j.
            (Cover::Mobius, true) => n - 1 - j,
            // v ↦ π - v: cell j ↦ n/2 - 1 - j (mod n).
            (Cover::Klein, true) => n / 2 - 1 - j,
        };
        let j = match self.cover {
            Cover::Mobius => {
                if !(0..n).contains(&j) {
                    return None;
                }
                j
            }
            _ => j.rem_euclid(n),
        };
        Some((i as usize, j as usize))
    }

    /// The grid vertex `(i, j)` (0 ≤ i ≤ n), glued.
    fn vertex(&self, i: i64, j: i64) -> (i64, i64) {
        let n = GRID as i64;
        let wraps = i.div_euclid(n);
        let i = i.rem_euclid(n);
        let odd = wraps.rem_euclid(2) == 1;
        let j = match (self.cover, odd) {
            (Cover::Torus, _) | (_, false) => j,
            (Cover::Mobius, true) => n - j,
            (Cover::Klein, true) => n / 2 - j,
        };
        match self.cover {
            Cover::Mobius => (i, j),
            _ => (i, j.rem_euclid(n)),
        }
    }

    /// V - E + F of the union of the closed cells.
    fn euler_characteristic(&self, cells: &[(usize, usize)]) -> i64 {
        let mut vertices = BTreeSet::new();
        let mut edges = BTreeSet::new();
        for &(i, j) in cells {
            let (i, j) = (i as i64, j as i64);
            let corners = [
                self.vertex(i, j),
                self.vertex(i + 1, j),
                self.vertex(i + 1, j + 1),
                self.vertex(i, j + 1),
            ];
            for k in 0..4 {
                vertices.insert(corners[k]);
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                edges.insert(if a < b { (a, b) } else { (b, a) });
            }
        }
        vertices.len() as i64 - edges.len() as i64 + cells.len() as i64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(p: [f64; 2]) -> [f64; 3] {
        [p[0], p[1], 0.0]
    }

    #[test]
    fn a_disc_a_band_and_a_seam_crossing_blob() {
        // A round blob in the middle of the torus domain: one disc.
        let blob = |q: [f64; 3]| ((q[0] - 3.0).hypot(q[1] - 3.0)) - 0.5;
        let holes = surface_holes(Cover::Torus, 0.0, flat, blob, &[]).unwrap();
        assert_eq!(holes.len(), 1);
        assert!((holes[0][0] - 3.0).abs() < 0.05 && (holes[0][1] - 3.0).abs() < 0.05);
        // A band all round the torus in u: not a disc, no labels.
        let band = |q: [f64; 3]| (q[1] - 3.0).abs() - 0.2;
        assert!(surface_holes(Cover::Torus, 0.0, flat, band, &[]).is_none());
        // A blob across the Klein bottle's u seam (near u = 0 and, flipped, u = π) is one
        // piece.
        let seam = |q: [f64; 3]| {
            let a = q[0].hypot(q[1] - 1.0);
            let b = (q[0] - PI).hypot(q[1] - (PI - 1.0));
            a.min(b) - 0.3
        };
        assert_eq!(
            surface_holes(Cover::Klein, 0.0, flat, seam, &[])
                .unwrap()
                .len(),
            1
        );
        // Two blobs: two points, the given projection kept for the first.
        let two = |q: [f64; 3]| {
            (q[0] - 1.0)
                .hypot(q[1] - 1.0)
                .min((q[0] - 4.0).hypot(q[1] - 4.0))
                - 0.3
        };
        let holes = surface_holes(Cover::Torus, 0.0, flat, two, &[[4.01, 3.99]]).unwrap();
        assert_eq!(holes.len(), 2);
        assert_eq!(holes[0], [4.01, 3.99]);
    }
}
