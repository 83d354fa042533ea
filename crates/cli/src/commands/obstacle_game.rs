//! The command line's side of the game among obstacles, shared by `play`
//! and `sweep`: the domain file read (or the fixture built), the script
//! read, the progress bar. The game itself, its set-up and its summary are
//! [`trackability_game::obstacle_game`]'s.

use crate::format::read_script;
use anyhow::Result;
use std::path::{Path, PathBuf};
use trackability_game::obstacle_game::{self, Ground, ObstacleGame, ObstacleSpec, Script};
use trackability_geometry::Point;

/// The ground of a `--domain FILE` game and the file's GeoJSON `crs`.
pub(crate) fn file_ground(
    path: &Path,
    read: &super::ReadArgs,
) -> Result<(Ground, Option<serde_json::Value>)> {
    let input = super::load_input(path, read)?;
    Ok((
        Ground::domain(input.domain, path.display().to_string()),
        input.crs,
    ))
}

/// The waypoints of `--script FILE`.
pub(crate) fn script(path: Option<&PathBuf>) -> Result<Option<Script>> {
    path.map(|p| {
        let points = read_script::<2>(p)?
            .iter()
            .map(|v| Point::new(v[0], v[1]))
            .collect();
        Ok(Script {
            points,
            source: p.display().to_string(),
        })
    })
    .transpose()
}

/// Plays one game with a progress bar on stderr, every rule checked.
///
/// # Errors
/// Bad input (named), or a rule violation (naming the step and the rule).
pub(crate) fn run(ground: &Ground, spec: &ObstacleSpec) -> Result<ObstacleGame> {
    let mut bar = crate::output::StepProgress::default();
    let game = obstacle_game::play(ground, spec, &mut |done, total| bar.update(done, total))?;
    drop(bar);
    Ok(game)
}
