//! Scalar constraint equations built from four primitives, with their exact Jacobian
//! rows and the quadratic-velocity right-hand side `gamma` of the acceleration equations.
//!
//! Coordinates: per moving part the world position of its centre of mass `r` and its
//! orientation (Euler parameters). Jacobians are taken with respect to the virtual
//! displacement `(dr, dpi)` of each part, `dpi` a small world-frame rotation, so
//! velocities are `(r_dot, omega)` with omega in world coordinates; 6 columns per
//! moving part, ground has none.
use nalgebra::{Matrix3, Vector3};

use super::element::{Freedom, JointId, JointType, MotionId};

type V3 = Vector3<f64>;

/// Where an equation comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Source {
    /// A joint.
    Joint(JointId),
    /// A motion (driver).
    Motion(MotionId),
}

/// One scalar equation.
#[derive(Debug, Clone)]
pub(crate) struct Equation {
    pub source: Source,
    pub label: &'static str,
    pub prim: Primitive,
}

/// The geometric building blocks (vectors are in the part's body frame; parts are
/// indices into the part list, 0 = ground).
#[derive(Debug, Clone)]
pub(crate) enum Primitive {
    /// `(P_I - P_J) . e_axis`: one world component of the origin separation.
    Point {
        i: usize,
        si: V3,
        j: usize,
        sj: V3,
        axis: usize,
    },
    /// `a_i . b_j`: two part-fixed directions perpendicular.
    Dot1 { i: usize, a: V3, j: usize, b: V3 },
    /// `(P_I - P_J) . b_j`: separation perpendicular to a direction fixed on j.
    Dot2 {
        i: usize,
        si: V3,
        j: usize,
        sj: V3,
        b: V3,
    },
    /// Angle from x_J to x_I about z_J: `atan2(x_I . y_J, x_I . x_J)`.
    Angle {
        i: usize,
        xi: V3,
        j: usize,
        xj: V3,
        yj: V3,
    },
}

/// The state the primitives read, indexed by part (ground included, at rest at the origin).
pub(crate) struct State<'a> {
    pub r: &'a [V3],
    pub rot: &'a [Matrix3<f64>],
    pub v: &'a [V3],
    pub w: &'a [V3],
}

/// Adds `coef` into the 3 columns `block` (0 = translation, 1 = rotation) of part `p`.
#[inline]
fn put(row: &mut [f64], p: usize, block: usize, coef: &V3) {
    if p == 0 {
        return;
    }
    let c = 6 * (p - 1) + 3 * block;
    row[c] += coef.x;
    row[c + 1] += coef.y;
    row[c + 2] += coef.z;
}

impl Primitive {
    /// The two parts involved.
    pub(crate) fn parts(&self) -> (usize, usize) {
        match *self {
            Primitive::Point { i, j, .. }
            | Primitive::Dot1 { i, j, .. }
            | Primitive::Dot2 { i, j, .. }
            | Primitive::Angle { i, j, .. } => (i, j),
        }
    }

    /// The value (for `Angle`, in (-pi, pi]).
    pub(crate) fn value(&self, st: &State) -> f64 {
        match *self {
            Primitive::Point { i, si, j, sj, axis } => {
                let d = st.r[i] + st.rot[i] * si - st.r[j] - st.rot[j] * sj;
                d[axis]
            }
            Primitive::Dot1 { i, a, j, b } => (st.rot[i] * a).dot(&(st.rot[j] * b)),
            Primitive::Dot2 { i, si, j, sj, b } => {
                let d = st.r[i] + st.rot[i] * si - st.r[j] - st.rot[j] * sj;
                d.dot(&(st.rot[j] * b))
            }
            Primitive::Angle { i, xi, j, xj, yj } => {
                let x = st.rot[i] * xi;
                (x.dot(&(st.rot[j] * yj))).atan2(x.dot(&(st.rot[j] * xj)))
            }
        }
    }

    /// The Jacobian row as `(part, translational, rotational)` coefficients for the
    /// two parts involved (entries for ground are ignored).
    pub(crate) fn coefficients(&self, st: &State) -> [(usize, V3, V3); 2] {
        match *self {
            Primitive::Point { i, si, j, sj, axis } => {
                let mut e = V3::zeros();
                e[axis] = 1.0;
                let (s_i, s_j) = (st.rot[i] * si, st.rot[j] * sj);
                [(i, e, s_i.cross(&e)), (j, -e, -s_j.cross(&e))]
            }
            Primitive::Dot1 { i, a, j, b } => {
                let (a, b) = (st.rot[i] * a, st.rot[j] * b);
                let axb = a.cross(&b);
                [(i, V3::zeros(), axb), (j, V3::zeros(), -axb)]
            }
            Primitive::Dot2 { i, si, j, sj, b } => {
                let (s_i, s_j, b) = (st.rot[i] * si, st.rot[j] * sj, st.rot[j] * b);
                let d = st.r[i] + s_i - st.r[j] - s_j;
                [(i, b, s_i.cross(&b)), (j, -b, b.cross(&(s_j + d)))]
            }
            Primitive::Angle { i, xi, j, xj, yj } => {
                let g = angle_gradient(st, i, xi, j, xj, yj).0;
                [(i, V3::zeros(), g), (j, V3::zeros(), -g)]
            }
        }
    }

    /// Adds the Jacobian row (length 6 x moving parts) into `row`.
    pub(crate) fn jacobian(&self, st: &State, row: &mut [f64]) {
        for (p, lin, ang) in self.coefficients(st) {
            put(row, p, 0, &lin);
            put(row, p, 1, &ang);
        }
    }

    /// The first time derivative at the velocities in `st`, and the second at the
    /// accelerations `acc_v` (linear) and `acc_w` (angular).
    pub(crate) fn rates(&self, st: &State, acc_v: &[V3], acc_w: &[V3]) -> (f64, f64) {
        let (mut d1, mut d2) = (0.0, 0.0);
        for (p, lin, ang) in self.coefficients(st) {
            if p != 0 {
                d1 += lin.dot(&st.v[p]) + ang.dot(&st.w[p]);
                d2 += lin.dot(&acc_v[p]) + ang.dot(&acc_w[p]);
            }
        }
        (d1, d2 - self.gamma(st))
    }

    /// `gamma`: minus the part of the equation's second time derivative that is
    /// quadratic in the velocities, so that `J * accelerations = gamma`.
    pub(crate) fn gamma(&self, st: &State) -> f64 {
        match *self {
            Primitive::Point { i, si, j, sj, axis } => {
                let (s_i, s_j) = (st.rot[i] * si, st.rot[j] * sj);
                let (wi, wj) = (st.w[i], st.w[j]);
                -(wi.cross(&wi.cross(&s_i)) - wj.cross(&wj.cross(&s_j)))[axis]
            }
            Primitive::Dot1 { i, a, j, b } => {
                let (a, b) = (st.rot[i] * a, st.rot[j] * b);
                let (wi, wj) = (st.w[i], st.w[j]);
                let (ad, bd) = (wi.cross(&a), wj.cross(&b));
                -(wi.cross(&ad).dot(&b) + 2.0 * ad.dot(&bd) + a.dot(&wj.cross(&bd)))
            }
            Primitive::Dot2 { i, si, j, sj, b } => {
                let (s_i, s_j, b) = (st.rot[i] * si, st.rot[j] * sj, st.rot[j] * b);
                let (wi, wj) = (st.w[i], st.w[j]);
                let d = st.r[i] + s_i - st.r[j] - s_j;
                let dd = st.v[i] + wi.cross(&s_i) - st.v[j] - wj.cross(&s_j);
                let bd = wj.cross(&b);
                -(b.dot(&(wi.cross(&wi.cross(&s_i)) - wj.cross(&wj.cross(&s_j))))
                    + 2.0 * dd.dot(&bd)
                    + d.dot(&wj.cross(&bd)))
            }
            Primitive::Angle { i, xi, j, xj, yj } => {
                let gd = angle_gradient(st, i, xi, j, xj, yj).1;
                -gd.dot(&(st.w[i] - st.w[j]))
            }
        }
    }
}

/// The gradient `g` of the angle with respect to part i's rotation (part j's is `-g`)
/// and its time derivative along the current velocities.
fn angle_gradient(st: &State, i: usize, xi: V3, j: usize, xj: V3, yj: V3) -> (V3, V3) {
    let (x, xa, ya) = (st.rot[i] * xi, st.rot[j] * xj, st.rot[j] * yj);
    let (c, s) = (x.dot(&xa), x.dot(&ya));
    let n = c * c + s * s;
    let (u, w) = (x.cross(&ya), x.cross(&xa));
    let g = (u * c - w * s) / n;
    let (wi, wj) = (st.w[i], st.w[j]);
    let (xd, xad, yad) = (wi.cross(&x), wj.cross(&xa), wj.cross(&ya));
    let cd = xd.dot(&xa) + x.dot(&xad);
    let sd = xd.dot(&ya) + x.dot(&yad);
    let ud = xd.cross(&ya) + x.cross(&yad);
    let wd = xd.cross(&xa) + x.cross(&xad);
    let nd = 2.0 * (c * cd + s * sd);
    let gd = (u * cd + ud * c - w * sd - wd * s) / n - (u * c - w * s) * (nd / (n * n));
    (g, gd)
}

/// Marker data a joint's equations are built from (body-frame vectors).
pub(crate) struct MarkerGeom {
    pub part: usize,
    pub pos: V3,
    pub x: V3,
    pub y: V3,
    pub z: V3,
}

/// The equations of one joint, in ADAMS order (position, then orientation).
pub(crate) fn joint_equations(
    kind: JointType,
    id: JointId,
    mi: &MarkerGeom,
    mj: &MarkerGeom,
) -> Vec<Equation> {
    let (i, j) = (mi.part, mj.part);
    let point = |axis: usize, label| Equation {
        source: Source::Joint(id),
        label,
        prim: Primitive::Point {
            i,
            si: mi.pos,
            j,
            sj: mj.pos,
            axis,
        },
    };
    let dot1 = |a: V3, b: V3, label| Equation {
        source: Source::Joint(id),
        label,
        prim: Primitive::Dot1 { i, a, j, b },
    };
    let dot2 = |b: V3, label| Equation {
        source: Source::Joint(id),
        label,
        prim: Primitive::Dot2 {
            i,
            si: mi.pos,
            j,
            sj: mj.pos,
            b,
        },
    };
    let points = || {
        vec![
            point(0, "x position"),
            point(1, "y position"),
            point(2, "z position"),
        ]
    };
    let parallel = || vec![dot1(mi.z, mj.x, "z_i . x_j"), dot1(mi.z, mj.y, "z_i . y_j")];
    let mut eqs = Vec::new();
    match kind {
        JointType::Fixed => {
            eqs.extend(points());
            eqs.extend(parallel());
            eqs.push(dot1(mi.x, mj.y, "x_i . y_j"));
        }
        JointType::Revolute => {
            eqs.extend(points());
            eqs.extend(parallel());
        }
        JointType::Translational => {
            eqs.extend(parallel());
            eqs.push(dot1(mi.x, mj.y, "x_i . y_j"));
            eqs.push(dot2(mj.x, "d . x_j"));
            eqs.push(dot2(mj.y, "d . y_j"));
        }
        JointType::Cylindrical => {
            eqs.extend(parallel());
            eqs.push(dot2(mj.x, "d . x_j"));
            eqs.push(dot2(mj.y, "d . y_j"));
        }
        JointType::Spherical => eqs.extend(points()),
        JointType::Universal => {
            eqs.extend(points());
            eqs.push(dot1(mi.z, mj.z, "z_i . z_j"));
        }
        JointType::Planar => {
            eqs.push(dot2(mj.z, "d . z_j"));
            eqs.extend(parallel());
        }
    }
    debug_assert_eq!(eqs.len(), kind.constraint_count());
    eqs
}

/// The primitive measuring a joint's scalar displacement along `freedom`.
pub(crate) fn displacement_primitive(
    freedom: Freedom,
    mi: &MarkerGeom,
    mj: &MarkerGeom,
) -> Primitive {
    match freedom {
        Freedom::Rotational => Primitive::Angle {
            i: mi.part,
            xi: mi.x,
            j: mj.part,
            xj: mj.x,
            yj: mj.y,
        },
        Freedom::Translational => Primitive::Dot2 {
            i: mi.part,
            si: mi.pos,
            j: mj.part,
            sj: mj.pos,
            b: mj.z,
        },
    }
}
