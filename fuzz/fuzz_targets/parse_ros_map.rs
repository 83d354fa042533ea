#![no_main]
//! The ROS map readers: the YAML (the input up to its first NUL byte) and
//! the PGM image (the rest) parse without a panic; a map both accept
//! becomes a domain or a typed error, and an accepted domain passes the
//! checks of `trackability_fuzz::check_domain`.

use libfuzzer_sys::fuzz_target;
use trackability_geometry::io::ros_map::{self, UnknownCells};
use trackability_geometry::io::ReadLimits;

fuzz_target!(|data: &[u8]| {
    let (yaml, image) = match data.iter().position(|&b| b == 0) {
        Some(k) => (&data[..k], &data[k + 1..]),
        None => (data, &[][..]),
    };
    let yaml = std::str::from_utf8(yaml).ok().and_then(|t| ros_map::parse_yaml(t).ok());
    let image = ros_map::parse_pgm(image).ok();
    if let (Some(yaml), Some(image)) = (yaml, image) {
        let limits = ReadLimits {
            max_vertices: trackability_fuzz::FUZZ_MAX_VERTICES,
        };
        for unknown in [UnknownCells::Blocked, UnknownCells::Free] {
            if let Ok((domain, _)) = ros_map::read(&yaml, &image, unknown, &limits) {
                trackability_fuzz::check_domain(domain, &[]);
            }
        }
    }
});
