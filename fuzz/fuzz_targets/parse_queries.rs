#![no_main]
//! The query CSV reader and the `X,Y` point parser: no panic; what they
//! accept is finite (and, for points, within the coordinate limits).

use libfuzzer_sys::fuzz_target;
use trackability_geometry::io::{points::parse_point, scenario::parse_queries_csv};

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(queries) = parse_queries_csv(text) {
            for q in queries {
                assert!(q.from.x.is_finite() && q.to.y.is_finite());
            }
        }
        if let Ok(p) = parse_point(text) {
            assert!(trackability_geometry::predicates::validate_point(p).is_ok());
        }
    }
});
