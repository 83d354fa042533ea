//! Plots with plotters' SVG backend: D(t) with bound lines, measured rates
//! against lambda on log-log axes with both bounds, and sigma against
//! lambda (sigma* and sigma_low).

use plotters::prelude::*;

/// A named curve.
pub(crate) struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    /// Markers instead of a line.
    pub markers: bool,
}

fn range(series: &[Series], f: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let vals = series
        .iter()
        .flat_map(|s| s.points.iter().map(&f))
        .filter(|v| v.is_finite());
    let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if lo.is_finite() {
        (lo, hi)
    } else {
        (0.0, 1.0)
    }
}

/// A line plot on linear axes.
pub(crate) fn linear(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<String, String> {
    let (x0, x1) = range(series, |p| p.0);
    let (y0, y1) = range(series, |p| p.1);
    let pad = ((y1 - y0) * 0.05).max(1e-9);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1.max(x0 + 1e-9), (y0 - pad)..(y1 + pad))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(205, 205, 205))
            .x_desc(x_label)
            .y_desc(y_label)
            .draw()
            .map_err(|e| e.to_string())?;
        let corner = emptiest_corner(series, |p| ((p.0 - x0) / (x1 - x0), (p.1 - y0) / (y1 - y0)));
        draw(&mut chart, series, corner)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// The corner of the plot (in axis-normalized coordinates `norm`) with the
/// fewest data points, where the legend hides the least.
fn emptiest_corner(
    series: &[Series],
    norm: impl Fn(&(f64, f64)) -> (f64, f64),
) -> SeriesLabelPosition {
    let mut count = [0usize; 4];
    for p in series.iter().flat_map(|s| s.points.iter()) {
        let (u, v) = norm(p);
        if !(u.is_finite() && v.is_finite()) {
            continue;
        }
        // The legend covers about the outer half of the width and a third
        // of the height.
        let right = u > 0.45;
        let left = u < 0.55;
        let (top, bottom) = (v > 0.6, v < 0.4);
        for (k, hit) in [top && left, top && right, bottom && left, bottom && right]
            .into_iter()
            .enumerate()
        {
            count[k] += usize::from(hit);
        }
    }
    let best = (0..4).min_by_key(|&k| (count[k], k)).unwrap_or(1);
    [
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::LowerLeft,
        SeriesLabelPosition::LowerRight,
    ][best]
        .clone()
}

/// A plot on log-log axes (all values must be positive).
pub(crate) fn log_log(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<String, String> {
    let (x0, x1) = range(series, |p| if p.0 > 0.0 { p.0 } else { f64::NAN });
    let (y0, y1) = range(series, |p| if p.1 > 0.0 { p.1 } else { f64::NAN });
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (800, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(
                (x0 * 0.9..x1 * 1.1).log_scale(),
                (y0 * 0.7..y1 * 1.4).log_scale(),
            )
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(205, 205, 205))
            .x_desc(x_label)
            .y_desc(y_label)
            .draw()
            .map_err(|e| e.to_string())?;
        let (lx0, lx1, ly0, ly1) = (
            (x0 * 0.9).ln(),
            (x1 * 1.1).ln(),
            (y0 * 0.7).ln(),
            (y1 * 1.4).ln(),
        );
        let corner = emptiest_corner(series, |p| {
            (
                (p.0.ln() - lx0) / (lx1 - lx0),
                (p.1.ln() - ly0) / (ly1 - ly0),
            )
        });
        draw(&mut chart, series, corner)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

fn draw<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    series: &[Series],
    corner: SeriesLabelPosition,
) -> Result<(), String> {
    for s in series {
        let color = s.color;
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        if s.markers {
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))
                .map_err(|e| e.to_string())?
                .label(s.label.clone())
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        } else {
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(s.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(corner)
        .draw()
        .map_err(|e| e.to_string())?;
    Ok(())
}
