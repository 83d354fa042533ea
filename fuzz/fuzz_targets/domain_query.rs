#![no_main]
//! Domain construction on structured input (an outer ring and holes on a
//! small integer grid, scaled, with two query points): no panic; a valid
//! domain passes `check_domain` with the query points when they are free.

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use trackability_geometry::{Domain, Point};

#[derive(Arbitrary, Debug)]
struct Input {
    outer: Vec<(i8, i8)>,
    holes: Vec<Vec<(i8, i8)>>,
    from: (i8, i8),
    to: (i8, i8),
    /// Scale exponent: coordinates times 2^(scale / 8 - 16).
    scale: u8,
}

fuzz_target!(|input: Input| {
    if input.outer.len() > 64 || input.holes.len() > 8 || input.holes.iter().any(|h| h.len() > 32) {
        return;
    }
    let s = 2f64.powi(i32::from(input.scale / 8) - 16);
    let p = |&(x, y): &(i8, i8)| Point::new(f64::from(x) * s, f64::from(y) * s);
    let outer: Vec<Point> = input.outer.iter().map(p).collect();
    let holes: Vec<Vec<Point>> = input.holes.iter().map(|h| h.iter().map(p).collect()).collect();
    if let Ok(domain) = Domain::new(outer, holes) {
        let extra: Vec<Point> = [p(&input.from), p(&input.to)]
            .into_iter()
            .filter(|&q| domain.contains(q))
            .collect();
        trackability_fuzz::check_domain(domain, &extra);
    }
});
