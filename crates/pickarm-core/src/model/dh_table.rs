//! Denavit-Hartenberg tables as data: the rows a model file gives (or
//! [`dh_from_chain`](super::dh_from_chain) converts a chain into), the table with its base
//! and tool, and the evaluation plan built once per table that the fast
//! forward-kinematics kernel (`kinematics/kernel.rs`) runs on. The plan lives beside the
//! table because the table builds it at construction; the kernel only reads it.
use nalgebra::{Matrix3, Vector3};

use super::joint::JointKind;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Which Denavit-Hartenberg convention the rows follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Convention {
    /// Standard (distal) D-H: `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`; joint i
    /// moves about / along `z_{i-1}` (the seed paper's eq. 3).
    Standard,
    /// Modified (proximal, Craig) D-H: `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`,
    /// with row i holding `a_{i-1}, alpha_{i-1}, d_i, theta_i`; joint i moves about `z_i`.
    Modified,
}

impl Convention {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Modified => "modified",
        }
    }
}

/// The twist angle classified once at compile so forward kinematics can skip the
/// multiplications of the common 0, +-90 and 180 deg cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Twist {
    Zero,
    Plus90,
    Minus90,
    Half,
    General,
}

impl Twist {
    pub(crate) fn classify(cos_alpha: f64, sin_alpha: f64) -> Self {
        match (cos_alpha, sin_alpha) {
            (1.0, 0.0) => Self::Zero,
            (0.0, 1.0) => Self::Plus90,
            (0.0, -1.0) => Self::Minus90,
            (-1.0, 0.0) => Self::Half,
            _ => Self::General,
        }
    }
}

/// One D-H row (SI: m, rad) and the kind of joint it carries.
#[derive(Debug, Clone, PartialEq)]
pub struct DhRow {
    pub(crate) kind: JointKind,
    pub(crate) a: f64,
    pub(crate) alpha: f64,
    pub(crate) d: f64,
    pub(crate) theta: f64,
    pub(crate) cos_alpha: f64,
    pub(crate) sin_alpha: f64,
    pub(crate) twist: Twist,
}

impl DhRow {
    /// A row; the twist's sine and cosine are snapped so 90 deg gives exact zeros.
    pub fn new(kind: JointKind, a: f64, alpha: f64, d: f64, theta: f64) -> Self {
        let (s, c) = alpha.sin_cos();
        let snap = |x: f64| {
            if x.abs() < 1e-15 {
                0.0
            } else if (x.abs() - 1.0).abs() < 1e-15 {
                x.signum()
            } else {
                x
            }
        };
        let (cos_alpha, sin_alpha) = (snap(c), snap(s));
        Self {
            kind,
            a,
            alpha,
            d,
            theta,
            cos_alpha,
            sin_alpha,
            twist: Twist::classify(cos_alpha, sin_alpha),
        }
    }
    /// Revolute or prismatic.
    pub fn kind(&self) -> JointKind {
        self.kind
    }
    /// Link length a (m).
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Link twist alpha (rad).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// Link offset d (m); for a prismatic joint, the offset at joint value 0.
    pub fn d(&self) -> f64 {
        self.d
    }
    /// Joint offset theta (rad): the D-H angle is `q + theta` for a revolute joint.
    pub fn theta(&self) -> f64 {
        self.theta
    }
    /// `(cos alpha, sin alpha)`, precomputed.
    #[inline]
    pub(crate) fn cs_alpha(&self) -> (f64, f64) {
        (self.cos_alpha, self.sin_alpha)
    }

    /// The row's transform at joint value 0 with the joint's own motion left out:
    /// `A_i(q) = motion(q) * fixed` (standard) or `fixed * motion(q)` (modified), with the
    /// motion a rotation about or translation along z.
    pub fn fixed(&self, convention: Convention) -> Pose {
        let rz = Pose::new(rot_z(self.theta), V3::zeros());
        let tz = Pose::from_translation(V3::new(0.0, 0.0, self.d));
        let tx = Pose::from_translation(V3::new(self.a, 0.0, 0.0));
        let (c, s) = self.cs_alpha();
        let rx = Pose::new(
            Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
            V3::zeros(),
        );
        match convention {
            Convention::Standard => rz * tz * tx * rx,
            Convention::Modified => rx * tx * rz * tz,
        }
    }
}

fn rot_z(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// A D-H table: rows, base (world -> frame 0) and tool (frame n -> gripper). The fast
/// forward-kinematics kernel of a [`Model`](super::Model).
#[derive(Debug, Clone, PartialEq)]
pub struct DhTable {
    pub(crate) convention: Convention,
    pub(crate) rows: Vec<DhRow>,
    pub(crate) world_from_base: Pose,
    pub(crate) last_from_gripper: Pose,
    /// `Some` when the tool rotation is a signed permutation of axes (e.g. the seed
    /// paper's Rot(y, 90 deg)): gripper column k = sign_k * last-frame column index_k.
    pub(crate) tool_axes: Option<[(usize, f64); 3]>,
    /// The fast kernel's evaluation plan (standard convention, up to 8 joints).
    pub(crate) plan: Option<DhPlan>,
}

impl DhTable {
    /// A table from its parts.
    pub fn new(
        convention: Convention,
        rows: Vec<DhRow>,
        world_from_base: Pose,
        last_from_gripper: Pose,
    ) -> Self {
        let mut table = Self {
            convention,
            rows,
            world_from_base,
            tool_axes: signed_permutation(&last_from_gripper.rotation),
            last_from_gripper,
            plan: None,
        };
        table.plan = DhPlan::new(&table);
        table
    }
    /// The convention of the rows.
    pub fn convention(&self) -> Convention {
        self.convention
    }
    /// The rows, base first.
    pub fn rows(&self) -> &[DhRow] {
        &self.rows
    }
    /// World -> D-H frame 0.
    pub fn world_from_base(&self) -> &Pose {
        &self.world_from_base
    }
    /// D-H frame n -> gripper.
    pub fn last_from_gripper(&self) -> &Pose {
        &self.last_from_gripper
    }

    /// The general chain of this table: `(placements, axes, last_from_gripper)` with every
    /// joint frame the D-H frame its joint moves (standard: frame i-1 turned by q_i;
    /// modified: frame i), axes along z. The base stays `world_from_base`.
    pub(crate) fn chain(&self) -> (Vec<Pose>, Pose) {
        let n = self.rows.len();
        let mut placements = Vec::with_capacity(n);
        match self.convention {
            Convention::Standard => {
                placements.push(Pose::IDENTITY);
                for row in &self.rows[..n.saturating_sub(1)] {
                    placements.push(row.fixed(self.convention));
                }
                let last = self
                    .rows
                    .last()
                    .map_or(Pose::IDENTITY, |r| r.fixed(self.convention));
                (placements, last.compose(&self.last_from_gripper))
            }
            Convention::Modified => {
                for row in &self.rows {
                    placements.push(row.fixed(self.convention));
                }
                (placements, self.last_from_gripper)
            }
        }
    }

    /// Gripper pose at `q` by plain 4 x 4 products of the rows (the reference the fast
    /// kernel is tested against). `signs[i]` multiplies joint i's value (all 1 for a
    /// table read from a file).
    pub fn gripper_pose_plain(&self, q: &[f64], signs: &[f64]) -> Pose {
        let mut f = self.world_from_base;
        for (i, row) in self.rows.iter().enumerate() {
            let v = q[i] * signs.get(i).copied().unwrap_or(1.0);
            let motion = match row.kind {
                JointKind::Revolute => Pose::new(rot_z(v), V3::zeros()),
                JointKind::Prismatic => Pose::from_translation(V3::new(0.0, 0.0, v)),
            };
            let fixed = row.fixed(self.convention);
            f = match self.convention {
                Convention::Standard => f * motion * fixed,
                Convention::Modified => f * fixed * motion,
            };
        }
        f.compose(&self.last_from_gripper)
    }
}

/// `Some([(index, sign); 3])` when every column of `r` is +-1 times a unit axis (to
/// 1e-15), else `None`.
pub(crate) fn signed_permutation(r: &Matrix3<f64>) -> Option<[(usize, f64); 3]> {
    let mut out = [(0, 0.0); 3];
    for (k, slot) in out.iter_mut().enumerate() {
        let col = r.column(k);
        let (i, v) = col
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
        if (v.abs() - 1.0).abs() > 1e-15
            || col
                .iter()
                .enumerate()
                .any(|(j, x)| j != i && x.abs() > 1e-15)
        {
            return None;
        }
        *slot = (i, v.signum());
    }
    Some(out)
}

/// Longest chain the kernel handles (longer chains use the per-link kernel).
pub(crate) const PLAN_MAX_JOINTS: usize = 8;

/// The evaluation plan of a standard D-H table: the rows as fixed arrays (no bounds
/// checks, no enum matches in the hot loop), with the runs of parallel axes marked.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DhPlan {
    pub(crate) n: usize,
    pub(crate) theta: [f64; 8],
    pub(crate) a: [f64; 8],
    pub(crate) d: [f64; 8],
    /// 1 for a revolute joint (its value adds to theta), 0 for prismatic.
    pub(crate) revolute: [f64; 8],
    /// 1 for a prismatic joint (its value adds to d), 0 for revolute.
    pub(crate) prismatic: [f64; 8],
    /// Link k starts a run of parallel axes.
    pub(crate) run_start: [bool; 8],
    /// Link k ends a run: the frame turns by the run's angle and the link's twist.
    pub(crate) run_end: [bool; 8],
    /// At a run's end: whether the run moves the origin.
    pub(crate) translates: [bool; 8],
    pub(crate) twist: [Twist; 8],
    pub(crate) cos_alpha: [f64; 8],
    pub(crate) sin_alpha: [f64; 8],
    pub(crate) base_identity: bool,
    pub(crate) tool_offset: bool,
}

impl DhPlan {
    /// The plan of `table`, or `None` (modified convention, or too many joints).
    pub(crate) fn new(table: &DhTable) -> Option<Self> {
        let n = table.rows.len();
        if table.convention != Convention::Standard || n == 0 || n > PLAN_MAX_JOINTS {
            return None;
        }
        let mut p = Self {
            n,
            theta: [0.0; 8],
            a: [0.0; 8],
            d: [0.0; 8],
            revolute: [0.0; 8],
            prismatic: [0.0; 8],
            run_start: [false; 8],
            run_end: [false; 8],
            translates: [false; 8],
            twist: [Twist::Zero; 8],
            cos_alpha: [1.0; 8],
            sin_alpha: [0.0; 8],
            base_identity: table.world_from_base.rotation == Matrix3::identity(),
            tool_offset: table.last_from_gripper.translation != Vector3::zeros(),
        };
        let mut first = 0;
        for (k, r) in table.rows.iter().enumerate() {
            p.theta[k] = r.theta;
            p.a[k] = r.a;
            p.d[k] = r.d;
            let prismatic = r.kind == JointKind::Prismatic;
            p.revolute[k] = if prismatic { 0.0 } else { 1.0 };
            p.prismatic[k] = if prismatic { 1.0 } else { 0.0 };
            p.twist[k] = r.twist;
            p.cos_alpha[k] = r.cos_alpha;
            p.sin_alpha[k] = r.sin_alpha;
            p.run_start[k] = k == first;
            if k + 1 == n || r.twist != Twist::Zero {
                p.run_end[k] = true;
                p.translates[k] = table.rows[first..=k]
                    .iter()
                    .any(|r| r.a != 0.0 || r.d != 0.0 || r.kind == JointKind::Prismatic);
                first = k + 1;
            }
        }
        Some(p)
    }
}
