//! `pickarm workspace`: reachable workspace, dexterity and coverage of a required zone.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::model::Model;
use pickarm_core::workspace::{
    Approach, ApproachRequirement, WorkspaceAnalysis, WorkspaceOptions, WorkspaceRequest, Zone,
    analyze_workspace, load_zone, point_cloud,
};

use super::common::ModelArg;
use crate::post::workspace_plots::{cloud_csv, cloud_ply, section_figures};
use crate::post::{save_figure, write_atomic};

/// Arguments of `pickarm workspace`.
#[derive(clap::Args, Debug)]
pub struct WorkspaceArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Joint-space samples (low-discrepancy, within the joint limits).
    #[arg(long, short = 'n', default_value_t = 4_000_000, allow_negative_numbers = true, value_parser = super::common::samples)]
    samples: u64,
    /// Seed of the sequence's shift.
    #[arg(long, default_value_t = pickarm_core::rng::DEFAULT_SEED, allow_negative_numbers = true, value_parser = super::common::seed)]
    seed: u64,
    /// Required zone: a built-in name (`eggplant`) or a zone file; adds coverage.
    #[arg(long)]
    zone: Option<String>,
    /// Required approach without a zone: `horizontal`, `any` or `ax,ay,az` (default
    /// horizontal). A zone file gives its own.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "zone")]
    approach: Option<String>,
    /// Tolerance on the approach without a zone (degrees, default 0). A zone file gives
    /// its own.
    #[arg(long, allow_negative_numbers = true, value_parser = super::common::tolerance_degrees, conflicts_with = "zone")]
    tolerance: Option<f64>,
    /// Section cells along the height.
    #[arg(long, default_value_t = 256, allow_negative_numbers = true, value_parser = super::common::section_cells)]
    section_cells: usize,
    /// Voxels along each side of the cube (0: no volume).
    #[arg(long, default_value_t = 96, allow_negative_numbers = true, value_parser = super::common::voxel_cells)]
    voxel_cells: usize,
    /// Dexterity cells along the height.
    #[arg(long, default_value_t = 128, allow_negative_numbers = true, value_parser = super::common::dexterity_cells)]
    dexterity_cells: usize,
    /// Write figures (section.svg/png, manipulability.svg/png) and the point cloud
    /// (cloud.csv, cloud.ply) into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Points in the exported cloud.
    #[arg(long, default_value_t = 20_000, allow_negative_numbers = true, value_parser = super::common::cloud_points)]
    cloud: u64,
    /// Print JSON instead of text (SI units: m, m^2, m^3).
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm workspace`.
pub fn run(args: &WorkspaceArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let request = workspace_request(args, &model)?;
    let analysis = analyze_with_progress(args, &model, &request)?;
    if let Some(dir) = &args.out {
        write_workspace_files(args, &model, &analysis, request.zone.as_ref(), dir)?;
    }
    if args.json {
        let report = analysis.report(&model, &request);
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(ExitCode::SUCCESS);
    }
    print!("{}", analysis.to_text(&model, &request));
    Ok(ExitCode::SUCCESS)
}

/// The library's workspace request of the command line: zone (in the model's length
/// unit), approach requirement, sampling and grid sizes.
fn workspace_request(args: &WorkspaceArgs, model: &Model) -> Result<WorkspaceRequest> {
    let zone: Option<Zone> = match &args.zone {
        Some(z) => Some(load_zone(z, model.display_units().length)?),
        None => None,
    };
    let requirement = ApproachRequirement {
        approach: match &args.approach {
            Some(a) => a
                .parse()
                .map_err(|e: String| anyhow::anyhow!("--approach: {e}"))?,
            None => Approach::Horizontal,
        },
        tolerance: args.tolerance.unwrap_or(0.0).to_radians(),
    };
    Ok(WorkspaceRequest {
        options: WorkspaceOptions {
            samples: args.samples,
            seed: args.seed,
            section_cells: args.section_cells,
            voxel_cells: args.voxel_cells,
        },
        dexterity_cells: args.dexterity_cells,
        requirement,
        zone,
    })
}

/// Runs the analysis, with a sampling progress bar on long text runs (20 million
/// samples or more).
fn analyze_with_progress(
    args: &WorkspaceArgs,
    model: &Model,
    request: &WorkspaceRequest,
) -> Result<WorkspaceAnalysis> {
    let bar = (args.samples >= 20_000_000 && !args.json).then(|| {
        let b = indicatif::ProgressBar::new(args.samples);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "sampling {bar:40} {pos}/{len} ({per_sec}, {eta})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let analysis = analyze_workspace(model, request, &|done| {
        if let Some(b) = &bar {
            b.set_position(done);
        }
        true
    })?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    Ok(analysis)
}

/// Writes the section and manipulability figures and the point cloud into `dir`
/// (and names them on stderr in text mode).
fn write_workspace_files(
    args: &WorkspaceArgs,
    model: &Model,
    analysis: &WorkspaceAnalysis,
    zone: Option<&Zone>,
    dir: &Path,
) -> Result<()> {
    let ls = model.display_units().length.from_si();
    let WorkspaceAnalysis { map, dexterity, .. } = analysis;
    let mut written = Vec::new();
    let (fig, heat) = section_figures(model, &map.section, dexterity, zone, None);
    written.extend(save_figure(&fig, dir, "section", (900, 900))?);
    written.extend(save_figure(&heat, dir, "manipulability", (900, 900))?);
    let cloud = point_cloud(model, &map.sampler, args.cloud.min(args.samples));
    for (name, bytes) in [
        ("cloud.csv", cloud_csv(&cloud, ls)),
        ("cloud.ply", cloud_ply(&cloud, ls)),
    ] {
        let p = dir.join(name);
        write_atomic(&p, &bytes)?;
        written.push(p);
    }
    if !args.json {
        for p in &written {
            eprintln!("wrote {}", p.display());
        }
    }
    Ok(())
}
