//! The files of one played game, written one way for play (both games),
//! sweep and reproduce: the trajectory CSV in DESIGN.md's layout, the game
//! drawing, the D(t) plot with the bounds that apply, and the replay. Each
//! picture draws at most [`super::MAX_PICTURE_POINTS`] steps.

use super::{html, plots, svg, thin, MAX_PICTURE_POINTS};
use crate::format::num;
use plotters::style::RGBColor;
use trackability_game::trajectory::{Step, Trajectory};
use trackability_geometry::Point;

/// The colours of the D(t) plot (Okabe-Ito: blue, vermillion, bluish
/// green, orange).
pub(crate) const MEASURED: RGBColor = super::palette::BLUE;
/// The upper bound's colour.
pub(crate) const UPPER: RGBColor = super::palette::VERMILLION;
/// The lower bound's colour.
pub(crate) const LOWER: RGBColor = super::palette::GREEN;
/// The phase ends' colour.
pub(crate) const PHASES: RGBColor = super::palette::ORANGE;

/// The trajectory as CSV: `t,px,py,qx,qy,ox,oy,d` (and `pz,qz,oz` in 3D),
/// numbers in shortest round-trip form.
pub(crate) fn trajectory_csv(t: &Trajectory) -> String {
    let mut s = t.header().join(",");
    s.push('\n');
    for row in t.rows() {
        let cells: Vec<String> = row.iter().map(|&v| num(v)).collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

fn steps(t: &Trajectory) -> Vec<&Step> {
    thin(&t.steps, MAX_PICTURE_POINTS)
}

/// The game drawn (over its domain, if any): P, Q, the reports and the
/// error disks of radius `radius(D)`.
pub(crate) fn game_svg(t: &Trajectory, radius: impl Fn(f64) -> f64, title: &str) -> String {
    let steps = steps(t);
    let at = |f: fn(&Step) -> [f64; 3]| -> Vec<Point> {
        steps.iter().map(|s| Point::new(f(s)[0], f(s)[1])).collect()
    };
    let radii: Vec<f64> = steps.iter().map(|s| radius(s.d)).collect();
    svg::game_svg_in(
        t.domain.as_deref(),
        &at(|s| s.p),
        &at(|s| s.q),
        &at(|s| s.o),
        &radii,
        title,
    )
}

/// The self-contained replay page.
pub(crate) fn replay(t: &Trajectory, radius: impl Fn(f64) -> f64, title: &str) -> String {
    let frames: Vec<html::Frame> = steps(t)
        .iter()
        .map(|s| html::Frame {
            t: s.t,
            p: [s.p[0], s.p[1]],
            q: [s.q[0], s.q[1]],
            o: [s.o[0], s.o[1]],
            d: s.d,
            radius: radius(s.d),
        })
        .collect();
    let rings = t
        .domain
        .as_deref()
        .map(html::domain_rings)
        .unwrap_or_default();
    html::replay(title, &frames, &rings, 5000)
}

/// A bound drawn as the line D0 + rate t over the game.
pub(crate) struct BoundLine {
    /// The legend.
    pub label: String,
    /// The rate.
    pub rate: f64,
    /// The colour.
    pub color: RGBColor,
}

/// D(t) measured (`what` names the distance), the bound lines and the
/// phase ends, as an SVG plot.
///
/// # Errors
/// The plotting library's.
pub(crate) fn distance_svg(
    t: &Trajectory,
    what: &str,
    bounds: &[BoundLine],
    title: &str,
) -> anyhow::Result<String> {
    let d0 = t.steps.first().map_or(f64::NAN, |s| s.d);
    let t_end = t.steps.last().map_or(0.0, |s| s.t);
    let mut series = vec![plots::Series {
        label: what.into(),
        points: steps(t).iter().map(|s| (s.t, s.d)).collect(),
        color: MEASURED,
        markers: false,
    }];
    for b in bounds {
        series.push(plots::Series {
            label: b.label.clone(),
            points: vec![(0.0, d0), (t_end, d0 + b.rate * t_end)],
            color: b.color,
            markers: false,
        });
    }
    if !t.phase_ends.is_empty() {
        series.push(plots::Series {
            label: "phase ends".into(),
            points: t.phase_ends.clone(),
            color: PHASES,
            markers: true,
        });
    }
    plots::linear(&format!("D(t): {title}"), "t", "D(t)", &series)
        .map_err(|e| anyhow::anyhow!("plot: {e}"))
}
