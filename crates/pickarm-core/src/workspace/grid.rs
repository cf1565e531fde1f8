//! Occupancy grids (2-D section, 3-D voxels) and their area / volume estimates.

/// A uniform axis of a grid: `cells` cells of width `cell` from `min`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridAxis {
    /// Lower edge of the first cell (m).
    pub min: f64,
    /// Cell width (m).
    pub cell: f64,
    /// Number of cells.
    pub cells: usize,
}

impl GridAxis {
    /// An axis covering `[min, max]` with cells of width close to `cell` (at least one cell).
    pub fn covering(min: f64, max: f64, cell: f64) -> Self {
        let cells = (((max - min) / cell).ceil() as usize).max(1);
        Self { min, cell, cells }
    }
    /// Upper edge of the last cell.
    pub fn max(&self) -> f64 {
        self.min + self.cell * self.cells as f64
    }
    /// The cell containing `x`, if any.
    #[inline(always)]
    pub fn index(&self, x: f64) -> Option<usize> {
        let t = (x - self.min) / self.cell;
        if t >= 0.0 && t < self.cells as f64 {
            Some(t as usize)
        } else {
            None
        }
    }
    /// Centre of cell `i`.
    pub fn center(&self, i: usize) -> f64 {
        self.min + self.cell * (i as f64 + 0.5)
    }
}

/// An area or volume estimated from an occupancy grid, with its error bound.
///
/// With `interior` the occupied cells whose face neighbours are all occupied, `boundary`
/// the other occupied cells and `frontier` the empty cells next to an occupied one,
/// the true measure lies in `[interior, occupied + frontier]` cells (assuming the
/// sampling hits every cell the set covers more than a sliver of, which holds when the
/// samples per cell are many, and the set has no features thinner than a cell).
/// `value` is `interior + boundary / 2` cells, and `error_bound` the larger distance
/// from it to either end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The estimate (m^2 or m^3).
    pub value: f64,
    /// Half-width of the interval the true value lies in, around `value` (m^2 or m^3).
    pub error_bound: f64,
    /// Area or volume of one cell (m^2 or m^3).
    pub cell_measure: f64,
    /// Occupied cells.
    pub occupied: usize,
    /// Occupied cells with an empty face neighbour.
    pub boundary: usize,
    /// Empty cells with an occupied face neighbour.
    pub frontier: usize,
}

impl Estimate {
    fn from_counts(occupied: usize, boundary: usize, frontier: usize, cell_measure: f64) -> Self {
        let interior = occupied - boundary;
        let value = (interior as f64 + 0.5 * boundary as f64) * cell_measure;
        let lower = interior as f64 * cell_measure;
        let upper = (occupied + frontier) as f64 * cell_measure;
        Self {
            value,
            error_bound: (value - lower).max(upper - value),
            cell_measure,
            occupied,
            boundary,
            frontier,
        }
    }
}

/// A 2-D occupancy map over (r, z), row-major by z: cell `(ir, iz)` is at `iz * nr + ir`.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    /// Horizontal axis (r).
    pub r: GridAxis,
    /// Vertical axis (z).
    pub z: GridAxis,
    /// Whether the lower r edge is a mirror line (r = 0 of a revolved section), so that
    /// cells there are not boundary cells for lack of a neighbour.
    pub mirror_r_min: bool,
    cells: Vec<bool>,
}

impl OccupancyGrid {
    /// An empty grid.
    pub fn new(r: GridAxis, z: GridAxis, mirror_r_min: bool) -> Self {
        Self {
            r,
            z,
            mirror_r_min,
            cells: vec![false; r.cells * z.cells],
        }
    }
    /// A grid from a cell vector (length `r.cells * z.cells`).
    pub(crate) fn from_cells(
        r: GridAxis,
        z: GridAxis,
        mirror_r_min: bool,
        cells: Vec<bool>,
    ) -> Self {
        debug_assert_eq!(cells.len(), r.cells * z.cells);
        Self {
            r,
            z,
            mirror_r_min,
            cells,
        }
    }
    /// Whether cell `(ir, iz)` is occupied.
    pub fn get(&self, ir: usize, iz: usize) -> bool {
        self.cells[iz * self.r.cells + ir]
    }
    /// Marks a cell.
    pub fn set(&mut self, ir: usize, iz: usize, value: bool) {
        self.cells[iz * self.r.cells + ir] = value;
    }
    /// The cell containing `(r, z)`, if inside the grid.
    pub fn cell_of(&self, r: f64, z: f64) -> Option<(usize, usize)> {
        Some((self.r.index(r)?, self.z.index(z)?))
    }
    /// Whether the cell containing `(r, z)` is occupied (false outside the grid).
    pub fn contains(&self, r: f64, z: f64) -> bool {
        self.cell_of(r, z).is_some_and(|(i, k)| self.get(i, k))
    }
    fn neighbour(&self, ir: usize, iz: usize, dr: isize, dz: isize) -> bool {
        let (nr, nz) = (ir as isize + dr, iz as isize + dz);
        if nr < 0 && self.mirror_r_min {
            return self.get(ir, iz);
        }
        if nr < 0 || nz < 0 || nr >= self.r.cells as isize || nz >= self.z.cells as isize {
            return false;
        }
        self.get(nr as usize, nz as usize)
    }
    fn is_boundary(&self, ir: usize, iz: usize) -> bool {
        [(1, 0), (-1, 0), (0, 1), (0, -1)]
            .iter()
            .any(|&(dr, dz)| !self.neighbour(ir, iz, dr, dz))
    }
    /// The occupied cells with an empty face neighbour: the map's boundary.
    pub fn boundary_cells(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for iz in 0..self.z.cells {
            for ir in 0..self.r.cells {
                if self.get(ir, iz) && self.is_boundary(ir, iz) {
                    out.push((ir, iz));
                }
            }
        }
        out
    }
    /// The area of the occupied set with its error bound ([`Estimate`]).
    pub fn area(&self) -> Estimate {
        let (mut occupied, mut boundary, mut frontier) = (0, 0, 0);
        for iz in 0..self.z.cells {
            for ir in 0..self.r.cells {
                let near = [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .map(|(dr, dz)| self.neighbour(ir, iz, dr, dz));
                if self.get(ir, iz) {
                    occupied += 1;
                    boundary += usize::from(near.iter().any(|n| !n));
                } else {
                    frontier += usize::from(near.iter().any(|n| *n));
                }
            }
        }
        Estimate::from_counts(occupied, boundary, frontier, self.r.cell * self.z.cell)
    }
    /// `sum over occupied cells of 2 pi r_centre * cell area`: the volume of the solid
    /// swept by turning the set a full turn about r = 0 (Pappus), as an estimate with the
    /// same rules as [`OccupancyGrid::area`].
    pub fn revolved_volume(&self) -> Estimate {
        let est = self.area();
        let (mut interior, mut boundary, mut frontier) = (0.0, 0.0, 0.0);
        for iz in 0..self.z.cells {
            for ir in 0..self.r.cells {
                let w = std::f64::consts::TAU * self.r.center(ir).abs() * self.r.cell * self.z.cell;
                let near = [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .map(|(dr, dz)| self.neighbour(ir, iz, dr, dz));
                if self.get(ir, iz) {
                    if near.iter().any(|n| !n) {
                        boundary += w
                    } else {
                        interior += w
                    }
                } else if near.iter().any(|n| *n) {
                    frontier += w;
                }
            }
        }
        let value = interior + 0.5 * boundary;
        Estimate {
            value,
            error_bound: (0.5 * boundary).max(0.5 * boundary + frontier),
            cell_measure: est.cell_measure,
            ..est
        }
    }
}

/// A 3-D voxel occupancy grid, as a bit set, index `(iz * ny + iy) * nx + ix`.
#[derive(Debug, Clone, PartialEq)]
pub struct VoxelGrid {
    /// x, y, z axes.
    pub axes: [GridAxis; 3],
    bits: Vec<u64>,
}

impl VoxelGrid {
    /// An empty grid.
    pub fn new(axes: [GridAxis; 3]) -> Self {
        let n = axes[0].cells * axes[1].cells * axes[2].cells;
        Self {
            axes,
            bits: vec![0; n.div_ceil(64)],
        }
    }
    /// Linear index of the voxel containing `p`, if inside.
    #[inline(always)]
    pub fn index_of(&self, p: [f64; 3]) -> Option<usize> {
        let mut idx = [0usize; 3];
        for k in 0..3 {
            let a = &self.axes[k];
            let t = (p[k] - a.min) * (1.0 / a.cell);
            if !(t >= 0.0 && t < a.cells as f64) {
                return None;
            }
            idx[k] = t as usize;
        }
        Some((idx[2] * self.axes[1].cells + idx[1]) * self.axes[0].cells + idx[0])
    }
    /// Marks voxel `i`.
    #[inline(always)]
    pub fn mark(&mut self, i: usize) {
        self.bits[i >> 6] |= 1 << (i & 63);
    }
    /// Whether voxel `(ix, iy, iz)` is occupied.
    pub fn get(&self, ix: usize, iy: usize, iz: usize) -> bool {
        let i = (iz * self.axes[1].cells + iy) * self.axes[0].cells + ix;
        self.bits[i >> 6] & (1 << (i & 63)) != 0
    }
    /// Merges another grid of the same shape into this one.
    pub(crate) fn union(&mut self, other: &VoxelGrid) {
        for (a, b) in self.bits.iter_mut().zip(&other.bits) {
            *a |= b;
        }
    }
    /// Occupied voxels.
    pub fn count(&self) -> usize {
        self.bits.iter().map(|b| b.count_ones() as usize).sum()
    }
    fn at(&self, ix: isize, iy: isize, iz: isize) -> bool {
        let [a, b, c] = self.axes;
        if ix < 0
            || iy < 0
            || iz < 0
            || ix >= a.cells as isize
            || iy >= b.cells as isize
            || iz >= c.cells as isize
        {
            return false;
        }
        self.get(ix as usize, iy as usize, iz as usize)
    }
    /// The volume of the occupied set with its error bound ([`Estimate`], 6-neighbourhood).
    pub fn volume(&self) -> Estimate {
        let [a, b, c] = self.axes;
        let (mut occupied, mut boundary, mut frontier) = (0, 0, 0);
        const N: [(isize, isize, isize); 6] = [
            (1, 0, 0),
            (-1, 0, 0),
            (0, 1, 0),
            (0, -1, 0),
            (0, 0, 1),
            (0, 0, -1),
        ];
        for iz in 0..c.cells as isize {
            for iy in 0..b.cells as isize {
                for ix in 0..a.cells as isize {
                    let here = self.at(ix, iy, iz);
                    let mut any_empty = false;
                    let mut any_full = false;
                    for (dx, dy, dz) in N {
                        if self.at(ix + dx, iy + dy, iz + dz) {
                            any_full = true
                        } else {
                            any_empty = true
                        }
                    }
                    if here {
                        occupied += 1;
                        boundary += usize::from(any_empty);
                    } else {
                        frontier += usize::from(any_full);
                    }
                }
            }
        }
        Estimate::from_counts(occupied, boundary, frontier, a.cell * b.cell * c.cell)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disc_area_is_within_its_bound() {
        let ax = GridAxis::covering(-1.2, 1.2, 0.01);
        let mut g = OccupancyGrid::new(ax, ax, false);
        for iz in 0..ax.cells {
            for ir in 0..ax.cells {
                let (x, y) = (ax.center(ir), ax.center(iz));
                // Mark cells the disc touches (as dense sampling would).
                let dx = (x.abs() - 0.005).max(0.0);
                let dy = (y.abs() - 0.005).max(0.0);
                g.set(ir, iz, dx * dx + dy * dy < 1.0);
            }
        }
        let a = g.area();
        assert!(
            (a.value - std::f64::consts::PI).abs() <= a.error_bound,
            "{a:?}"
        );
        assert!(a.error_bound < 0.06 * std::f64::consts::PI);
    }
}
