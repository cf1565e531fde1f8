//! A coverage as text: what `pickarm workspace` and `optimize` print and the report lists.
use crate::model::LengthUnit;

use super::coverage::{CoverageReport, UncoveredPart};

/// Ids listed by name before the rest is counted: a line stays readable for a zone of
/// thousands of fruit.
const LISTED_IDS: usize = 12;

/// One line on a part of a zone that is not covered: the reason, the number of check
/// points and their extent (`r`/`z` for a section rectangle, else `x`/`y`/`z`), in the
/// model's length unit to 0.1 mm.
pub fn uncovered_text(u: &UncoveredPart, rectangle: bool, unit: LengthUnit) -> String {
    uncovered_line(u, "", rectangle, unit)
}

/// The extent of an uncovered part: a point, or the ranges of its coordinates.
fn extent_text(u: &UncoveredPart, rectangle: bool, unit: LengthUnit) -> String {
    let c = |v: f64| unit.number_to(v, unit.decimals());
    let lsym = unit.symbol();
    let (lo, hi) = (u.min, u.max);
    match (rectangle, u.count == 1) {
        (false, true) => format!("at x {}, y {}, z {} {lsym}", c(lo.x), c(lo.y), c(lo.z)),
        (true, true) => format!("at r {}, z {} {lsym}", c(lo.x), c(lo.y)),
        (true, false) => format!(
            "r {}..{}, z {}..{} {lsym}",
            c(lo.x),
            c(hi.x),
            c(lo.y),
            c(hi.y)
        ),
        (false, false) => format!(
            "x {}..{}, y {}..{}, z {}..{} {lsym}",
            c(lo.x),
            c(hi.x),
            c(lo.y),
            c(hi.y),
            c(lo.z),
            c(hi.z)
        ),
    }
}

/// [`uncovered_text`] with the points' ids (`names`, empty for none) after their count.
fn uncovered_line(u: &UncoveredPart, names: &str, rectangle: bool, unit: LengthUnit) -> String {
    format!(
        "unreachable ({}): {} point{}{}, {}",
        u.reason.name(),
        u.count,
        if u.count == 1 { "" } else { "s" },
        if names.is_empty() {
            String::new()
        } else {
            format!(" ({names})")
        },
        extent_text(u, rectangle, unit)
    )
}

/// The uncovered parts of a coverage, one line per reason ([`uncovered_text`]); for a zone
/// of listed points (a fruit file) each line names the unreached ids, so a reader can
/// find them in the file and in `pick`'s list.
pub fn uncovered_lines(c: &CoverageReport, rectangle: bool, unit: LengthUnit) -> Vec<String> {
    c.uncovered
        .iter()
        .map(|u| {
            let ids: Vec<&str> = c
                .unreached_points
                .iter()
                .filter(|p| p.reason == u.reason)
                .map(|p| p.id.as_str())
                .collect();
            let more = ids.len().saturating_sub(LISTED_IDS);
            let mut names = ids[..ids.len().min(LISTED_IDS)].join(", ");
            if more > 0 {
                names.push_str(&format!(" and {more} more"));
            }
            uncovered_line(u, &names, rectangle, unit)
        })
        .collect()
}

impl CoverageReport {
    /// The coverage line (fraction, points, grid spacing, solver) and one indented line
    /// per uncovered part; `rectangle` for a section-rectangle zone.
    pub fn to_text(&self, unit: LengthUnit, rectangle: bool) -> String {
        // Listed points have no grid: their spacing is 0 and is not printed.
        let spacing = if self.spacing > 0.0 {
            format!(
                ", spacing {} {}",
                unit.number_to(self.spacing, 2),
                unit.symbol()
            )
        } else {
            String::new()
        };
        let mut s = format!(
            "coverage: {:.2} % ({} of {} check points{spacing}, {})\n",
            self.fraction * 100.0,
            self.covered,
            self.points,
            if self.analytic {
                "closed-form IK"
            } else {
                "numeric IK"
            }
        );
        for line in uncovered_lines(self, rectangle, unit) {
            s.push_str(&format!("  {line}\n"));
        }
        s
    }
}
