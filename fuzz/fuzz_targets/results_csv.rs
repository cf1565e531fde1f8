//! Fuzz target for the results CSV reader (`pickarm plot --results FILE`,
//! `pickarm_post::csv::results_from_csv`). Nothing may panic or hang. What loads has
//! at least one instant, strictly increasing finite times and finite values, and writes
//! back to a CSV that reads again with the same times.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_post::PostError;
use pickarm_post::csv::{results_csv, results_from_csv};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match results_from_csv(&text, "fuzz.csv") {
        Ok(res) => {
            assert!(!res.times.is_empty());
            assert!(res.times.iter().all(|t| t.is_finite()));
            assert!(res.times.windows(2).all(|w| w[0] < w[1]), "{:?}", res.times);
            for j in &res.joints {
                for s in [&j.displacement, &j.velocity, &j.acceleration, &j.torque] {
                    assert!(s.iter().all(|v| v.is_finite()), "{}", j.name);
                }
            }
            let again = results_from_csv(&results_csv(&res), "fuzz.csv")
                .expect("written results read back");
            assert_eq!(again.times, res.times);
        }
        Err(PostError::Csv { line, .. }) => {
            assert!(line <= text.lines().count().max(1) + 1, "line {line}");
        }
        Err(_) => {}
    }
});
