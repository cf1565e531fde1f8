//! What a design minimises: the objective terms a study file names and their weights.

/// One term of an objective.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectiveTerm {
    /// The seed paper's eq. 1 of the two lengths (unit^2).
    Paper,
    /// The section area from the workspace sampling (unit^2).
    Area,
    /// The voxel volume from the workspace sampling (unit^3).
    Volume,
    /// Total reach: the sum of the link offsets and the tool offset, `Model::reach_bound` (unit).
    Reach,
}

impl ObjectiveTerm {
    pub(super) fn parse(s: &str) -> Option<Self> {
        match s {
            "paper" => Some(Self::Paper),
            "area" => Some(Self::Area),
            "volume" => Some(Self::Volume),
            "reach" => Some(Self::Reach),
            _ => None,
        }
    }
    /// The name used in study files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::Area => "area",
            Self::Volume => "volume",
            Self::Reach => "reach",
        }
    }
    /// The power of length the term has (paper and area 2, volume 3, reach 1).
    pub fn length_dimension(self) -> i32 {
        match self {
            Self::Paper | Self::Area => 2,
            Self::Volume => 3,
            Self::Reach => 1,
        }
    }
}

/// What a design minimises: a weighted sum of terms (one term with weight 1 for a plain
/// objective), in the model's units.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// `(term, weight)` pairs.
    pub terms: Vec<(ObjectiveTerm, f64)>,
}

impl Objective {
    /// The power of length the objective has when every term has the same one (`None`
    /// for a weighted sum of terms of different dimensions: it has no unit).
    pub fn length_dimension(&self) -> Option<i32> {
        let dims: Vec<i32> = self
            .terms
            .iter()
            .map(|(t, _)| t.length_dimension())
            .collect();
        let first = *dims.first()?;
        dims.iter().all(|d| *d == first).then_some(first)
    }

    /// The objective as its weighted terms, `w*term + ...` (a weight of 1 left out): how
    /// the JSON summary and the report name it.
    pub fn formula(&self) -> String {
        self.terms
            .iter()
            .map(|(t, w)| {
                if *w == 1.0 {
                    t.name().to_string()
                } else {
                    format!("{w}*{}", t.name())
                }
            })
            .collect::<Vec<_>>()
            .join(" + ")
    }
}
