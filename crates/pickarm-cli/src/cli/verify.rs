//! `pickarm verify`: ADAMS-style model verify of the mechanism.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{LoadedMechanism, VerifyOptions, VerifyReport};

use super::common::ModelArg;

/// Arguments of `pickarm verify`.
#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Dynamic quantities (torques) are wanted: parts without mass fail the verify.
    #[arg(long)]
    dynamics: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm verify`: exit 0 when verified, 1 when not.
pub fn run(args: &VerifyArgs) -> Result<ExitCode> {
    let loaded = LoadedMechanism::load(&args.model.model, &args.model.urdf_options())?;
    let report = loaded.verify(&VerifyOptions {
        dynamics: args.dynamics,
        ..Default::default()
    });
    let mech = &loaded.mechanism;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "model: {}{}",
            mech.name(),
            if mech.is_generated() {
                " (mechanism generated from the D-H rows)"
            } else {
                ""
            }
        );
        let length = mech.display_units().length;
        print!(
            "{}",
            super::info::mass_table_text(
                &report.mass_properties,
                report.default_masses,
                length.from_si(),
                length.symbol()
            )
        );
        print!("{}", describe(&report));
    }
    Ok(if report.verified {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The verify report as text, ending with the verdict.
pub fn describe(r: &VerifyReport) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let none = |v: &[String]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.join(", ")
        }
    };
    let joints: Vec<String> = r
        .joints
        .iter()
        .map(|(t, n)| format!("{n} {}", t.name()))
        .collect();
    let equations: usize = r.joints.iter().map(|(t, n)| t.constraint_count() * n).sum();
    let _ = writeln!(
        s,
        "moving parts:        {} (ground not counted)",
        r.moving_parts
    );
    let _ = writeln!(
        s,
        "joints:              {}",
        if joints.is_empty() {
            "none".into()
        } else {
            joints.join(", ")
        }
    );
    let _ = writeln!(s, "motions:             {}", r.motions);
    let _ = writeln!(
        s,
        "Gruebler count:      {} (6 x {} moving parts - {equations} joint equations - {} motions)",
        r.gruebler, r.moving_parts, r.motions
    );
    let _ = writeln!(
        s,
        "degrees of freedom:  {} (from the rank of the constraint Jacobian)",
        r.dof
    );
    if r.redundant.is_empty() {
        let _ = writeln!(s, "redundant equations: none");
    } else {
        let _ = writeln!(
            s,
            "redundant equations: {} (dropped, as ADAMS does):",
            r.redundant.len()
        );
        for e in &r.redundant {
            let _ = writeln!(s, "  joint {}: {}", e.joint, e.equation);
        }
    }
    let _ = writeln!(s, "parts without mass:  {}", none(&r.massless_parts));
    let _ = writeln!(
        s,
        "parts not connected to ground: {}",
        none(&r.unconnected_parts)
    );
    let _ = writeln!(
        s,
        "assembly at t = 0:   {}",
        if r.assembled { "ok" } else { "failed" }
    );
    for w in &r.warnings {
        let _ = writeln!(s, "{w}");
    }
    if r.verified {
        let _ = writeln!(s, "Model verified successfully");
    } else {
        let _ = writeln!(s, "Model verification failed:");
        for f in &r.failures {
            let _ = writeln!(s, "  - {f}");
        }
    }
    s
}
