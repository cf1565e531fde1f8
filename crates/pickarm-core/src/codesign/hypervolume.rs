//! The hypervolume of a set of points (minimised objectives) against a reference point:
//! the measure of the region they dominate that the reference bounds (Zitzler and
//! Thiele 1998). Exact: a sweep in two dimensions, slicing along the last objective
//! (HSO, While et al. 2006) in more.

/// The hypervolume dominated by `points` (each minimised, same length as `reference`)
/// and bounded by `reference`; points not strictly better than the reference in every
/// objective add nothing.
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let inside: Vec<Vec<f64>> = points
        .iter()
        .filter(|p| p.len() == reference.len() && p.iter().zip(reference).all(|(x, r)| x < r))
        .cloned()
        .collect();
    volume(inside, reference)
}

fn volume(mut points: Vec<Vec<f64>>, reference: &[f64]) -> f64 {
    let d = reference.len();
    if points.is_empty() || d == 0 {
        return 0.0;
    }
    if d == 1 {
        let best = points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        return reference[0] - best;
    }
    if d == 2 {
        points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
        let mut total = 0.0;
        let mut y_bound = reference[1];
        for p in &points {
            if p[1] < y_bound {
                total += (reference[0] - p[0]) * (y_bound - p[1]);
                y_bound = p[1];
            }
        }
        return total;
    }
    // Slice along the last objective: between consecutive values, the points at or
    // below the slice's bottom dominate a (d-1)-dimensional region.
    points.sort_by(|a, b| a[d - 1].total_cmp(&b[d - 1]));
    let sub_reference = &reference[..d - 1];
    let mut total = 0.0;
    for k in 0..points.len() {
        let bottom = points[k][d - 1];
        let top = points.get(k + 1).map_or(reference[d - 1], |p| p[d - 1]);
        if top <= bottom {
            continue;
        }
        let slice: Vec<Vec<f64>> = points[..=k].iter().map(|p| p[..d - 1].to_vec()).collect();
        total += volume(slice, sub_reference) * (top - bottom);
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_points_in_the_plane() {
        // (1, 3) and (2, 1) against (4, 4): boxes 3*1 and 2*3 overlapping in 2*1, so
        // 3 + 6 - 2 = 7 by hand.
        let hv = hypervolume(&[vec![1.0, 3.0], vec![2.0, 1.0]], &[4.0, 4.0]);
        assert_eq!(hv, 7.0);
    }

    #[test]
    fn dominated_and_outside_points_add_nothing() {
        let hv = hypervolume(
            &[vec![1.0, 1.0], vec![2.0, 2.0], vec![5.0, 0.0]],
            &[4.0, 4.0],
        );
        assert_eq!(hv, 9.0);
    }

    #[test]
    fn three_dimensions_by_inclusion_exclusion() {
        // Boxes [p, r] for p = (1,2,3), (2,1,2), (3,3,1) against r = (4,4,4):
        // sum of singles - pairwise intersections + triple intersection.
        let p = [[1.0, 2.0, 3.0], [2.0, 1.0, 2.0], [3.0, 3.0, 1.0]];
        let r = [4.0, 4.0, 4.0];
        let vol = |q: [f64; 3]| (r[0] - q[0]) * (r[1] - q[1]) * (r[2] - q[2]);
        let max3 = |a: [f64; 3], b: [f64; 3]| [a[0].max(b[0]), a[1].max(b[1]), a[2].max(b[2])];
        let expected = vol(p[0]) + vol(p[1]) + vol(p[2])
            - vol(max3(p[0], p[1]))
            - vol(max3(p[0], p[2]))
            - vol(max3(p[1], p[2]))
            + vol(max3(max3(p[0], p[1]), p[2]));
        let hv = hypervolume(&p.map(|q| q.to_vec()), &r);
        assert!((hv - expected).abs() < 1e-12, "{hv} vs {expected}");
    }
}
