#![no_main]
//! The Moving AI grid map reader: no panic on any input; an accepted domain
//! passes the checks of `trackability_fuzz::check_domain`.

use libfuzzer_sys::fuzz_target;
use trackability_geometry::io::Format;

fuzz_target!(|data: &[u8]| trackability_fuzz::parse_and_check(data, Format::GridMap));
