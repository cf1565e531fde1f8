//! Runs of equal cells along the rows of a section grid: the section figure draws one
//! rectangle per run and the viewer's scene lists one cell per run, so both stay small.
use pickarm_core::workspace::OccupancyGrid;

/// Horizontal runs of equal cells `(r0, r1, z0, z1, value)` of a grid, its coordinates
/// times `scale`. `value` gives a cell's value, `None` for a cell left out; neighbours in
/// a row with the same value merge into one run.
pub(crate) fn runs(
    grid: &OccupancyGrid,
    scale: f64,
    value: impl Fn(usize, usize) -> Option<f64>,
) -> Vec<(f64, f64, f64, f64, f64)> {
    let mut out = Vec::new();
    for iz in 0..grid.z.cells {
        let (z0, z1) = (
            grid.z.min + grid.z.cell * iz as f64,
            grid.z.min + grid.z.cell * (iz + 1) as f64,
        );
        let mut ir = 0;
        while ir < grid.r.cells {
            match value(ir, iz) {
                None => ir += 1,
                Some(v) => {
                    let start = ir;
                    while ir + 1 < grid.r.cells && value(ir + 1, iz) == Some(v) {
                        ir += 1;
                    }
                    let r0 = grid.r.min + grid.r.cell * start as f64;
                    let r1 = grid.r.min + grid.r.cell * (ir + 1) as f64;
                    out.push((r0 * scale, r1 * scale, z0 * scale, z1 * scale, v));
                    ir += 1;
                }
            }
        }
    }
    out
}
