//! Fuzz target for zone files: parse and check the `[zone]` table, then lay out its
//! check points for the eggplant arm (the grid of a rectangle or box, or the listed
//! points). An input may carry a points file after a line `---`: it is written as
//! `points.csv` next to the zone, so `points = "points.csv"` reads it. Nothing may
//! panic or hang.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use pickarm_core::model::{LengthUnit, Model, builtin_model};
use pickarm_core::workspace::{parse_zone_str, zone_check_points};

fn model() -> &'static Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL.get_or_init(|| builtin_model("eggplant").expect("built-in model"))
}

const PREFIX: &str = "pickarm-fuzz-zone-";

/// A folder of this process in memory (`/dev/shm`, else the temporary directory) for
/// the points file: a file written per input on a disk costs milliseconds. Folders of
/// processes that are gone are removed first.
fn dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let shm = std::path::Path::new("/dev/shm");
        let base = if shm.is_dir() {
            shm.to_path_buf()
        } else {
            std::env::temp_dir()
        };
        if let Ok(entries) = std::fs::read_dir(&base) {
            for e in entries.flatten() {
                let name = e.file_name().to_string_lossy().into_owned();
                if let Some(pid) = name
                    .strip_prefix(PREFIX)
                    .and_then(|p| p.parse::<u32>().ok())
                {
                    if !std::path::Path::new(&format!("/proc/{pid}")).exists() {
                        let _ = std::fs::remove_dir_all(e.path());
                    }
                }
            }
        }
        let d = base.join(format!("{PREFIX}{}", std::process::id()));
        std::fs::create_dir_all(&d).expect("scratch folder");
        d
    })
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let (zone_text, points) = match text.split_once("\n---\n") {
        Some((z, p)) => (z, p),
        None => (&*text, ""),
    };
    if text.contains("points") {
        let _ = std::fs::write(dir().join("points.csv"), points);
    }
    let Ok(zone) = parse_zone_str(zone_text, "fuzz.toml", LengthUnit::Millimetre, Some(dir()))
    else {
        return;
    };
    let points = zone_check_points(model(), &zone);
    assert!(points.len() <= pickarm_core::limits::MAX_ZONE_POINTS + 1);
    assert!(
        points
            .iter()
            .all(|p| p.position.iter().all(|x| x.is_finite()))
    );
});
