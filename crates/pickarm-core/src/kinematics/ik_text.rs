//! [`IkReport`] as text: what `pickarm ik` and `demo` print.
use std::fmt::Write;

use super::ik::SolverUsed;
use super::report::{BranchReport, IkReport, IkSolutionReport};
use crate::model::Model;

/// Joint values of `model` in its units, comma-separated.
fn joints_text(model: &Model, q: &[f64]) -> String {
    let units = model.display_units();
    model
        .joints()
        .iter()
        .zip(q)
        .map(|(j, &v)| units.joint_fixed(j.kind(), v))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The solution's branch, singularity, redundant joint and approach deviation.
fn branch_text(model: &Model, s: &IkSolutionReport) -> String {
    let mut branch = match s.branch {
        BranchReport::Closed(b) => b.describe(),
        BranchReport::Numeric { .. } => "numeric".to_string(),
    };
    if let Some(sing) = s.singular {
        branch.push_str(&format!(", {sing:?} singularity").to_lowercase());
    }
    if let Some(v) = s.redundant {
        branch.push_str(&format!(", redundant joint at {v:.4} rad"));
    }
    if s.deviation > 0.0 {
        let a = model.display_units().angle;
        branch.push_str(&format!(", approach {} off", a.format(s.deviation)));
    }
    branch
}

/// `within limits`, or the joints beyond their limits and by how much.
fn limits_text(model: &Model, s: &IkSolutionReport) -> String {
    if s.within_limits {
        return "within limits".to_string();
    }
    let units = model.display_units();
    let v: Vec<String> = s
        .violations
        .iter()
        .map(|v| {
            let kind = model
                .joint_index(&v.joint)
                .map_or(crate::model::JointKind::Revolute, |i| {
                    model.joints()[i].kind()
                });
            format!(
                "{} {} beyond its limit",
                v.joint,
                units.joint_fixed(kind, v.excess.abs())
            )
        })
        .collect();
    format!("OUTSIDE limits: {}", v.join(", "))
}

impl IkReport {
    /// The number of solutions and the solver, its note, then the chosen solution (every
    /// solution when `all`) with branch, joint values in `model`'s units and limit check,
    /// and its copies by whole turns when the report has them.
    pub fn to_text(&self, model: &Model, all: bool) -> String {
        let solver = match self.solver {
            SolverUsed::Analytic => "analytic",
            SolverUsed::Numeric => "numeric",
        };
        let mut s = format!("{} solution(s) ({solver})\n", self.solutions.len());
        if let Some(n) = &self.note {
            let _ = writeln!(s, "  {n}");
        }
        for (i, sol) in self.solutions.iter().enumerate() {
            let chosen = self.chosen == Some(i);
            if !all && !chosen {
                continue;
            }
            let _ = writeln!(
                s,
                "  #{i} [{}]{}: {}  ({})",
                branch_text(model, sol),
                if chosen { " CHOSEN" } else { "" },
                joints_text(model, &sol.joints),
                limits_text(model, sol)
            );
            for copy in sol.turns.iter().flatten() {
                let _ = writeln!(
                    s,
                    "      same configuration by whole turns: {}",
                    joints_text(model, copy)
                );
            }
        }
        s
    }
}
