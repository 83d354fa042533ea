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
    let corner = free_corner(series, |p| ((p.0 - x0) / (x1 - x0), (p.1 - y0) / (y1 - y0)));
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (WIDTH, height(series, &corner))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (plot, below) = root.split_vertically(PLOT_HEIGHT);
        let mut chart = ChartBuilder::on(&plot)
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
        draw(&mut chart, series, corner, &below)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// The plot's width and the height of the plot itself, in pixels.
const WIDTH: u32 = 800;
const PLOT_HEIGHT: u32 = 500;

/// Pixels per entry of a legend drawn below the plot.
const LEGEND_ROW: u32 = 18;

/// The document's height: the plot's, and a legend's below it when no
/// corner holds one (`corner` is None).
fn height(series: &[Series], corner: &Option<SeriesLabelPosition>) -> u32 {
    match corner {
        Some(_) => PLOT_HEIGHT,
        None => PLOT_HEIGHT + LEGEND_ROW * series.len() as u32 + 12,
    }
}

/// The corner of the plot (in axis-normalized coordinates `norm`) where a
/// legend covers no data point, if any: the legend never hides data (when
/// every corner holds some, it is drawn below the plot instead).
fn free_corner(
    series: &[Series],
    norm: impl Fn(&(f64, f64)) -> (f64, f64),
) -> Option<SeriesLabelPosition> {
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
    let best = (0..4).find(|&k| count[k] == 0)?;
    Some(
        [
            SeriesLabelPosition::UpperLeft,
            SeriesLabelPosition::UpperRight,
            SeriesLabelPosition::LowerLeft,
            SeriesLabelPosition::LowerRight,
        ][best]
            .clone(),
    )
}

/// The legend in its own area below the plot, one entry a row (a swatch
/// and the series' label).
fn legend_below<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    series: &[Series],
) -> Result<(), String> {
    for (i, s) in series.iter().enumerate() {
        let (x, y) = (90, 6 + (LEGEND_ROW * i as u32 + LEGEND_ROW / 2) as i32);
        let color = s.color;
        if s.markers {
            area.draw(&Circle::new((x + 10, y), 4, color.filled()))
        } else {
            area.draw(&PathElement::new(
                vec![(x, y), (x + 20, y)],
                color.stroke_width(2),
            ))
        }
        .map_err(|e| e.to_string())?;
        let font = ("sans-serif", 13).into_font().color(&BLACK).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            ),
        );
        area.draw(&Text::new(s.label.clone(), (x + 30, y), font))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The ticks of a log axis over `[lo, hi]`: the labelled ones (every
/// decade, and 2 and 5 times it when the axis spans up to four decades, or
/// every integer multiple within about one decade; 3 times it beyond four)
/// and the unlabelled ones (every integer multiple of every decade).
pub(crate) fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return (Vec::new(), Vec::new());
    }
    let decades = (hi / lo).log10();
    let labelled: &[u32] = if decades <= 1.3 {
        &[1, 2, 3, 4, 5, 6, 7, 8, 9]
    } else if decades <= 4.0 {
        &[1, 2, 5]
    } else {
        &[1, 3]
    };
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let (mut bold, mut light) = (Vec::new(), Vec::new());
    for k in k0..=k1 {
        for m in 1..=9u32 {
            let v = f64::from(m) * 10f64.powi(k);
            if v < lo || v > hi {
                continue;
            }
            if labelled.contains(&m) {
                bold.push(v);
            } else {
                light.push(v);
            }
        }
    }
    (bold, light)
}

/// A log axis tick's label: the shortest decimal of one or two
/// significant digits (`0.02`, `5`, `300`), or `2e-5` beyond four decades
/// from 1.
pub(crate) fn tick_label(v: f64) -> String {
    let k = (v.log10() + 1e-9).floor() as i32;
    if !(-4..=4).contains(&k) {
        return format!("{v:.0e}");
    }
    let decimals = usize::try_from(-k).unwrap_or(0);
    let text = format!("{v:.decimals$}");
    // 1.5-style labels do not occur (mantissas are integers), but keep
    // the text short if one does.
    text.trim_end_matches('.').to_string()
}

/// A plot on log-log axes (all values must be positive), ticked at every
/// decade with labelled intermediate ticks ([`log_ticks`]).
pub(crate) fn log_log(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<String, String> {
    let (x0, x1) = range(series, |p| if p.0 > 0.0 { p.0 } else { f64::NAN });
    let (y0, y1) = range(series, |p| if p.1 > 0.0 { p.1 } else { f64::NAN });
    let (lx0, lx1, ly0, ly1) = (
        (x0 * 0.9).ln(),
        (x1 * 1.1).ln(),
        (y0 * 0.7).ln(),
        (y1 * 1.4).ln(),
    );
    let corner = free_corner(series, |p| {
        (
            (p.0.ln() - lx0) / (lx1 - lx0),
            (p.1.ln() - ly0) / (ly1 - ly0),
        )
    });
    let mut out = String::new();
    {
        let root =
            SVGBackend::with_string(&mut out, (WIDTH, height(series, &corner))).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (plot, below) = root.split_vertically(PLOT_HEIGHT);
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(axis(x0 * 0.9, x1 * 1.1), axis(y0 * 0.7, y1 * 1.4))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(205, 205, 205))
            .x_label_formatter(&|v| tick_label(*v))
            .y_label_formatter(&|v| tick_label(*v))
            .x_desc(x_label)
            .y_desc(y_label)
            .draw()
            .map_err(|e| e.to_string())?;
        draw(&mut chart, series, corner, &below)?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// A log axis over `[lo, hi]` with [`log_ticks`]' ticks.
fn axis(
    lo: f64,
    hi: f64,
) -> plotters::coord::combinators::WithKeyPoints<plotters::coord::combinators::LogCoord<f64>> {
    let (bold, light) = log_ticks(lo, hi);
    (lo..hi)
        .log_scale()
        .with_key_points(bold)
        .with_light_points(light)
}

/// The series, and their legend in `corner`, or in `below` (the area under
/// the plot) when no corner is free of data.
fn draw<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, DB, CT>,
    series: &[Series],
    corner: Option<SeriesLabelPosition>,
    below: &DrawingArea<DB, plotters::coord::Shift>,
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
    match corner {
        Some(corner) => chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(corner)
            .draw()
            .map_err(|e| e.to_string()),
        None => legend_below(below, series),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn height_of(svg: &str) -> u32 {
        svg.split("height=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .and_then(|h| h.parse().ok())
            .unwrap()
    }

    #[test]
    fn a_legend_covers_no_data() {
        let series = |points: Vec<(f64, f64)>| {
            vec![Series {
                label: "the one series".into(),
                points,
                color: RGBColor(0, 114, 178),
                markers: true,
            }]
        };
        // Data in every corner: the legend goes below the plot.
        let full = series(vec![(1.0, 1.0), (1.0, 100.0), (100.0, 1.0), (100.0, 100.0)]);
        let svg = log_log("t", "x", "y", &full).unwrap();
        assert!(height_of(&svg) > PLOT_HEIGHT, "{}", height_of(&svg));
        assert!(svg.contains("the one series"));
        // A free corner holds it, and the plot keeps its height.
        let diagonal = series(vec![(1.0, 1.0), (10.0, 10.0), (100.0, 100.0)]);
        let svg = log_log("t", "x", "y", &diagonal).unwrap();
        assert_eq!(height_of(&svg), PLOT_HEIGHT);
        assert!(svg.contains("the one series"));
        let svg = linear("t", "x", "y", &full).unwrap();
        assert!(height_of(&svg) > PLOT_HEIGHT);
    }

    #[test]
    fn log_axes_tick_every_decade_and_label_intermediate_ticks() {
        // rates_vs_lambda's x axis: lambda 1.35 to 17.6, 1.1 decades.
        let (bold, light) = log_ticks(1.35, 17.6);
        let labels: Vec<String> = bold.iter().map(|&v| tick_label(v)).collect();
        assert_eq!(labels, ["2", "3", "4", "5", "6", "7", "8", "9", "10"]);
        assert!(light.is_empty());
        // Three decades: 1, 2, 5 labelled, the rest light.
        let (bold, light) = log_ticks(0.001, 1.0);
        let labels: Vec<String> = bold.iter().map(|&v| tick_label(v)).collect();
        assert_eq!(
            labels,
            ["0.001", "0.002", "0.005", "0.01", "0.02", "0.05", "0.1", "0.2", "0.5", "1"]
        );
        assert_eq!(light.len(), 6 * 3);
        // Beyond four decades from 1: exponent form.
        assert_eq!(tick_label(2e-5), "2e-5");
        assert_eq!(tick_label(300.0), "300");
    }
}
