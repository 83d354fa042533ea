//! Builds a domain file repeatedly (for profilers): parse excluded.
//!
//! `cargo run --release -p trackability-geometry --example profile_build -- FILE [ROUNDS]`
use trackability_geometry::io;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(args.get(1).ok_or("usage: profile_build FILE [ROUNDS]")?);
    let rounds: usize = args.get(2).map_or(Ok(5), |s| s.parse())?;
    let text = std::fs::read_to_string(path)?;
    let format = io::Format::from_path(path).ok_or("unknown format")?;
    let t = std::time::Instant::now();
    for _ in 0..rounds {
        let d = io::parse_domain(&text, format)?;
        std::hint::black_box(d.num_vertices());
    }
    println!(
        "{:.2} ms per build",
        t.elapsed().as_secs_f64() / rounds as f64 * 1e3
    );
    Ok(())
}
