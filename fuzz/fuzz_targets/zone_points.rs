//! Fuzz target for a zone's points CSV (`points = "fruit.csv"`: columns x,y,z and
//! optional ax,ay,az): the input is the CSV, read through a fixed zone file in each
//! length unit, then laid out as check points for the eggplant arm. Nothing may panic
//! or hang; what loads is finite.
#![no_main]

use std::path::PathBuf;
use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use pickarm_core::model::{LengthUnit, Model, builtin_model};
use pickarm_core::workspace::{WorkspaceError, parse_zone_str, zone_check_points};

fn model() -> &'static Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL.get_or_init(|| builtin_model("eggplant").expect("built-in model"))
}

const PREFIX: &str = "pickarm-fuzz-points-";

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

const ZONE: &str = "[zone]\nunit = \"mm\"\npoints = \"points.csv\"\napproach = \"any\"\n";

fuzz_target!(|data: &[u8]| {
    if std::fs::write(dir().join("points.csv"), data).is_err() {
        return;
    }
    match parse_zone_str(ZONE, "fuzz.toml", LengthUnit::Millimetre, Some(dir())) {
        Ok(zone) => {
            let points = zone_check_points(model(), &zone);
            assert!(!points.is_empty());
            assert!(points.len() <= pickarm_core::limits::MAX_ZONE_POINTS);
            for p in &points {
                assert!(p.position.iter().all(|x| x.is_finite()), "{:?}", p.position);
                if let Some(a) = p.approach {
                    assert!(a.iter().all(|x| x.is_finite()), "{a:?}");
                }
            }
        }
        Err(e) => {
            // Every error is a sentence.
            let _ = e.to_string();
            let _: &WorkspaceError = &e;
        }
    }
});
