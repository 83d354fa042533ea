#![no_main]
//! The waypoint script reader in two and three dimensions: no panic;
//! accepted scripts hold at least one waypoint, all finite.

use libfuzzer_sys::fuzz_target;
use trackability_geometry::io::points::parse_waypoints;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(w) = parse_waypoints::<2>(text) {
            assert!(!w.is_empty() && w.iter().flatten().all(|x| x.is_finite()));
        }
        if let Ok(w) = parse_waypoints::<3>(text) {
            assert!(!w.is_empty() && w.iter().flatten().all(|x| x.is_finite()));
        }
    }
});
