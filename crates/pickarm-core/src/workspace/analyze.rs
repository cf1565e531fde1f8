//! The workspace analysis as one call (MuJoCo's `mj_forward` composing its stages):
//! sample the joint space, map the dexterity with the required approach, cover the
//! zone. The CLI, the Python package and the report parse a [`WorkspaceRequest`], call
//! [`analyze_workspace`] and render the [`WorkspaceAnalysis`] (or its report).
use super::{
    Approach, ApproachRequirement, CoverageReport, DexterityMap, DexterityOptions, WorkspaceError,
    WorkspaceMap, WorkspaceOptions, WorkspaceReport, Zone, compute_coverage, compute_dexterity,
    compute_workspace_with_progress, zone_requirement,
};
use crate::limits::MAX_DEXTERITY_CELLS;
use crate::model::Model;

/// What a workspace analysis samples, maps and covers.
#[derive(Debug, Clone)]
pub struct WorkspaceRequest {
    /// Sampling and the section and voxel grids.
    pub options: WorkspaceOptions,
    /// Cells of the dexterity map along the section's height.
    pub dexterity_cells: usize,
    /// The approach the dexterity map requires when there is no zone (a zone brings
    /// its own).
    pub requirement: ApproachRequirement,
    /// The required zone whose coverage is reported.
    pub zone: Option<Zone>,
}

impl Default for WorkspaceRequest {
    /// The CLI's defaults: 4,000,000 samples, 256 section cells, 96 voxels, 128
    /// dexterity cells, the horizontal approach, no zone.
    fn default() -> Self {
        Self {
            options: WorkspaceOptions::default(),
            dexterity_cells: DexterityOptions::default().cells,
            requirement: ApproachRequirement::default(),
            zone: None,
        }
    }
}

impl WorkspaceRequest {
    /// Every value within [`crate::limits`]; a tolerance needs a direction to widen.
    /// Messages name the field as the Python keyword does (`samples: must be 1 to ...`).
    pub fn validate(&self) -> Result<(), WorkspaceError> {
        self.options.validate()?;
        super::sample::option_in_range(
            "dexterity_cells",
            self.dexterity_cells as u64,
            4,
            MAX_DEXTERITY_CELLS as u64,
        )?;
        let t = self.requirement.tolerance;
        if !(t.is_finite() && (0.0..=std::f64::consts::PI).contains(&t)) {
            return Err(WorkspaceError::InvalidOption(format!(
                "tolerance: must be 0 to pi rad, got {t}"
            )));
        }
        if self.requirement.approach == Approach::Any && t > 0.0 {
            return Err(WorkspaceError::InvalidOption(
                "tolerance: the approach `any` has no direction for a tolerance to widen".into(),
            ));
        }
        Ok(())
    }

    /// The approach the dexterity map requires: the zone's, else the request's.
    pub fn dexterity_requirement(&self, model: &Model) -> ApproachRequirement {
        match &self.zone {
            Some(z) => zone_requirement(model, z),
            None => self.requirement,
        }
    }
}

/// The stages' results: the sampled map, the dexterity map and the zone's coverage.
#[derive(Debug, Clone)]
pub struct WorkspaceAnalysis {
    /// The sampled section, voxels, box and reach.
    pub map: WorkspaceMap,
    /// Where the required approach is reachable, with manipulability.
    pub dexterity: DexterityMap,
    /// The zone's coverage (with a zone).
    pub coverage: Option<CoverageReport>,
}

impl WorkspaceAnalysis {
    /// The serializable report (`pickarm workspace --json`).
    pub fn report(&self, model: &Model, request: &WorkspaceRequest) -> WorkspaceReport {
        WorkspaceReport::new(
            model,
            &request.options,
            &self.map,
            &self.dexterity,
            self.coverage.as_ref(),
        )
    }
}

/// Validates `request`, samples the workspace (`progress` gets the samples done and
/// returns false to stop: [`WorkspaceError::Interrupted`]), maps the dexterity and
/// covers the zone.
pub fn analyze_workspace(
    model: &Model,
    request: &WorkspaceRequest,
    progress: &(dyn Fn(u64) -> bool + Sync),
) -> Result<WorkspaceAnalysis, WorkspaceError> {
    request.validate()?;
    let map = compute_workspace_with_progress(model, &request.options, progress)?;
    let dexterity = compute_dexterity(
        model,
        &map,
        &DexterityOptions {
            cells: request.dexterity_cells,
            requirement: request.dexterity_requirement(model),
        },
    );
    let coverage = request.zone.as_ref().map(|z| compute_coverage(model, z));
    Ok(WorkspaceAnalysis {
        map,
        dexterity,
        coverage,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::{MAX_SAMPLES, MAX_VOXEL_CELLS};

    #[test]
    fn requests_are_held_to_the_limits() {
        let ok = WorkspaceRequest::default();
        assert!(ok.validate().is_ok());
        let bad = |f: &dyn Fn(&mut WorkspaceRequest), needle: &str| {
            let mut r = WorkspaceRequest::default();
            f(&mut r);
            let e = r.validate().unwrap_err().to_string();
            assert!(e.contains(needle), "{e}");
        };
        bad(&|r| r.options.samples = 0, "samples: must be 1 to");
        bad(
            &|r| r.options.samples = MAX_SAMPLES + 1,
            "samples: must be 1 to",
        );
        bad(
            &|r| r.options.section_cells = 3,
            "section_cells: must be 4 to 8192",
        );
        bad(
            &|r| r.options.voxel_cells = MAX_VOXEL_CELLS + 1,
            "voxel_cells",
        );
        bad(
            &|r| r.dexterity_cells = MAX_DEXTERITY_CELLS + 1,
            "dexterity_cells",
        );
        bad(
            &|r| r.requirement.tolerance = f64::NAN,
            "tolerance: must be 0 to pi",
        );
        bad(
            &|r| {
                r.requirement = ApproachRequirement {
                    approach: Approach::Any,
                    tolerance: 0.1,
                }
            },
            "no direction",
        );
    }
}
