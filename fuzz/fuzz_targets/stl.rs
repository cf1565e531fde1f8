//! Fuzz target for STL meshes (URDF `<mesh filename="...stl">`, binary or ASCII):
//! `pickarm_core::model::urdf::parse_stl`. Nothing may panic or hang; what loads has at
//! least one triangle and only finite vertices.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::model::urdf::parse_stl;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = parse_stl(data) {
        assert!(!mesh.triangles.is_empty());
        for t in &mesh.triangles {
            assert!(t.iter().all(|v| v.iter().all(|x| x.is_finite())));
        }
    }
});
