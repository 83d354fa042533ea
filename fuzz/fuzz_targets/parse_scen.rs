#![no_main]
//! The `.scen` reader: no panic; every query it accepts has finite
//! coordinates.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(queries) = trackability_geometry::io::scenario::parse_scen(text) {
            for q in queries {
                assert!(q.from.x.is_finite() && q.from.y.is_finite());
                assert!(q.to.x.is_finite() && q.to.y.is_finite());
            }
        }
    }
});
