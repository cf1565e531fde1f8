//! Fuzz target for a scenario's fruit CSV (`[fruits] file = "fruits.csv"`: header
//! `id,x,y,z[,ax,ay,az]`). Nothing may panic or hang; what loads is finite, has unique
//! ids and unit approach directions; errors are located inside the file.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::model::ModelError;
use pickarm_core::pick::scenario::parse_fruit_csv;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match parse_fruit_csv(&text, "fuzz.csv", 1e-3) {
        Ok(fruits) => {
            let mut ids = std::collections::HashSet::new();
            for f in &fruits {
                assert!(ids.insert(f.id.as_str()), "duplicate id {}", f.id);
                assert!(f.position.iter().all(|x| x.is_finite()), "{:?}", f.position);
                if let Some(a) = f.approach {
                    assert!((a.norm() - 1.0).abs() < 1e-9, "{a:?}");
                }
            }
        }
        Err(ModelError::Invalid { pos, .. }) => {
            assert!(pos.line >= 1 && pos.column >= 1);
            assert!(pos.line <= text.lines().count().max(1) + 1);
        }
        Err(_) => {}
    }
});
