//! Small dense kernels that work in preallocated buffers: LU with partial pivoting
//! (solves with the matrix and its transpose) and the row-rank analysis that finds
//! redundant constraint equations.

/// An LU factorisation `P A = L U` of an n x n matrix, in a buffer reused between
/// factorisations (no allocation after [`DenseLu::new`]). Storage is dense, but the
/// elimination and the solves skip the zero ends of every row, so a block-banded
/// matrix (a chain of parts, rows ordered along it) costs about band^2 per row.
#[derive(Debug, Clone)]
pub(crate) struct DenseLu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
    tmp: Vec<f64>,
    /// Per row: the first nonzero column (of L), and one past the last one (of U).
    l_start: Vec<usize>,
    u_end: Vec<usize>,
}

impl DenseLu {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            lu: vec![0.0; n * n],
            perm: (0..n).collect(),
            tmp: vec![0.0; n],
            l_start: vec![0; n],
            u_end: vec![0; n],
        }
    }

    /// Factorises the row-major n x n matrix `a`. Fails with the elimination step whose
    /// pivot is below `rel_tol` times the largest entry (the matrix is singular to
    /// that tolerance).
    pub(crate) fn factor(&mut self, a: &[f64], rel_tol: f64) -> Result<(), usize> {
        let n = self.n;
        debug_assert_eq!(a.len(), n * n);
        self.lu.copy_from_slice(a);
        for (i, p) in self.perm.iter_mut().enumerate() {
            *p = i;
        }
        let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let tiny = rel_tol * scale.max(f64::MIN_POSITIVE);
        // Column range of each row's nonzeros (elimination only widens it to the right).
        for (r, row) in self.lu.chunks_exact(n).enumerate() {
            self.l_start[r] = row.iter().position(|x| *x != 0.0).unwrap_or(n);
            self.u_end[r] = row.iter().rposition(|x| *x != 0.0).map_or(0, |c| c + 1);
        }
        let (first, last) = (&mut self.l_start, &mut self.u_end);
        let lu = &mut self.lu;
        for k in 0..n {
            let mut p = k;
            let mut best = if first[k] <= k {
                lu[k * n + k].abs()
            } else {
                0.0
            };
            for r in k + 1..n {
                if first[r] > k {
                    continue;
                }
                let v = lu[r * n + k].abs();
                if v > best {
                    best = v;
                    p = r;
                }
            }
            if best <= tiny || !best.is_finite() {
                return Err(k);
            }
            if p != k {
                let (top, bottom) = lu.split_at_mut(p * n);
                top[k * n..(k + 1) * n].swap_with_slice(&mut bottom[..n]);
                self.perm.swap(k, p);
                first.swap(k, p);
                last.swap(k, p);
            }
            let end = last[k].max(k + 1);
            let (top, bottom) = lu.split_at_mut((k + 1) * n);
            let pivot = top[k * n + k];
            let pivot_tail = &top[k * n + k + 1..k * n + end];
            for (r, row) in bottom.chunks_exact_mut(n).enumerate() {
                let r = r + k + 1;
                if first[r] > k || row[k] == 0.0 {
                    continue;
                }
                let f = row[k] / pivot;
                row[k] = f;
                for (x, &p) in row[k + 1..end].iter_mut().zip(pivot_tail) {
                    *x -= f * p;
                }
                last[r] = last[r].max(end);
            }
        }
        // The tracked ranges bound the nonzeros of L (left of the diagonal) and U.
        for i in 0..n {
            self.l_start[i] = self.l_start[i].min(i);
            self.u_end[i] = self.u_end[i].max(i + 1);
        }
        Ok(())
    }

    /// Solves `A x = b` in place.
    pub(crate) fn solve(&mut self, b: &mut [f64]) {
        let n = self.n;
        let y = &mut self.tmp;
        for (yi, &p) in y.iter_mut().zip(&self.perm) {
            *yi = b[p];
        }
        for (i, row) in self.lu.chunks_exact(n).enumerate() {
            let l = self.l_start[i];
            let s: f64 = row[l..i].iter().zip(&y[l..i]).map(|(a, x)| a * x).sum();
            y[i] -= s;
        }
        for (i, row) in self.lu.chunks_exact(n).enumerate().rev() {
            let u = self.u_end[i];
            let s: f64 = row[i + 1..u]
                .iter()
                .zip(&y[i + 1..u])
                .map(|(a, x)| a * x)
                .sum();
            y[i] = (y[i] - s) / row[i];
        }
        b[..n].copy_from_slice(y);
    }

    /// Solves `A^T x = b` in place.
    pub(crate) fn solve_transpose(&mut self, b: &mut [f64]) {
        let n = self.n;
        let y = &mut self.tmp;
        y.copy_from_slice(&b[..n]);
        // U^T y = b (forward, by columns of U^T = rows of U).
        for (i, row) in self.lu.chunks_exact(n).enumerate() {
            let yi = y[i] / row[i];
            y[i] = yi;
            let u = self.u_end[i];
            for (x, &a) in y[i + 1..u].iter_mut().zip(&row[i + 1..u]) {
                *x -= a * yi;
            }
        }
        // L^T z = y (backward, unit diagonal, by rows of L).
        for (i, row) in self.lu.chunks_exact(n).enumerate().rev() {
            let yi = y[i];
            let l = self.l_start[i];
            for (x, &a) in y[l..i].iter_mut().zip(&row[l..i]) {
                *x -= a * yi;
            }
        }
        for (&p, &yi) in self.perm.iter().zip(y.iter()) {
            b[p] = yi;
        }
    }
}

/// Which rows of a row-major `m x nc` matrix are independent, taken in order: a row is
/// redundant when, after removing its components along the kept rows, less than
/// `rel_tol` of its norm is left. Columns are multiplied by `col_scale` first.
/// Returns `(kept, redundant)` row indices.
pub(crate) fn independent_rows(
    rows: &[f64],
    m: usize,
    nc: usize,
    col_scale: &[f64],
    rel_tol: f64,
) -> (Vec<usize>, Vec<usize>) {
    let mut basis: Vec<Vec<f64>> = Vec::new();
    let (mut kept, mut redundant) = (Vec::new(), Vec::new());
    for k in 0..m {
        let mut v: Vec<f64> = (0..nc).map(|c| rows[k * nc + c] * col_scale[c]).collect();
        let norm0 = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm0 == 0.0 || basis.len() == nc {
            redundant.push(k);
            continue;
        }
        for _ in 0..2 {
            for b in &basis {
                let d: f64 = b.iter().zip(&v).map(|(x, y)| x * y).sum();
                for (x, y) in v.iter_mut().zip(b) {
                    *x -= d * y;
                }
            }
        }
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm <= rel_tol * norm0 {
            redundant.push(k);
        } else {
            v.iter_mut().for_each(|x| *x /= norm);
            basis.push(v);
            kept.push(k);
        }
    }
    (kept, redundant)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_and_transpose_solves() {
        let a = [2.0, 1.0, 0.0, 4.0, -1.0, 3.0, 0.0, 5.0, 1.0];
        let mut lu = DenseLu::new(3);
        lu.factor(&a, 1e-14).unwrap();
        let x = [1.0, -2.0, 0.5];
        let mut b = [0.0; 3];
        let mut bt = [0.0; 3];
        for i in 0..3 {
            for j in 0..3 {
                b[i] += a[i * 3 + j] * x[j];
                bt[i] += a[j * 3 + i] * x[j];
            }
        }
        lu.solve(&mut b);
        lu.solve_transpose(&mut bt);
        for i in 0..3 {
            assert!((b[i] - x[i]).abs() < 1e-14);
            assert!((bt[i] - x[i]).abs() < 1e-14);
        }
        assert!(
            lu.factor(&[1.0, 2.0, 0.0, 2.0, 4.0, 0.0, 0.0, 0.0, 1.0], 1e-12)
                .is_err()
        );
    }

    #[test]
    fn rank_finds_later_dependent_rows() {
        let rows = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 2.0];
        let (kept, red) = independent_rows(&rows, 4, 3, &[1.0; 3], 1e-9);
        assert_eq!(kept, vec![0, 1, 3]);
        assert_eq!(red, vec![2]);
    }
}
