//! Drawings in world coordinates, written as SVG (y up).

use std::fmt::Write as _;
use trackability_geometry::FaceClass;
use trackability_geometry::{Domain, Point, VisibilityGraph};

/// How a legend entry is drawn: a stroke, a dot or a filled box, in the
/// style of the class it names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Swatch {
    /// A short stroke (paths, edges).
    Line,
    /// A dot (points).
    Dot,
    /// A ring (error disks).
    Ring,
    /// A filled box (areas).
    Area,
}

/// One legend entry: the class whose style it shows, how, and its words.
pub(crate) struct Legend {
    pub class: &'static str,
    pub swatch: Swatch,
    pub label: String,
}

impl Legend {
    pub(crate) fn new(class: &'static str, swatch: Swatch, label: impl Into<String>) -> Self {
        Self {
            class,
            swatch,
            label: label.into(),
        }
    }
}

/// The shortest side a drawing is given, in pixels: a long thin strip (a
/// phase gadget is 1200 x 90) is drawn wider instead of 60 pixels high.
const MIN_SHORT_SIDE: f64 = 180.0;

/// How much wider than asked a drawing may grow for [`MIN_SHORT_SIDE`].
const MAX_STRETCH: f64 = 3.0;

/// Pixels per legend row and the header's top line.
const ROW: f64 = 18.0;

/// Pixels per character of the title (bold 13 px sans-serif, a little
/// wider than its average glyph): a drawing is at least as wide as its
/// title, so a tall narrow domain does not clip it.
const TITLE_CHAR: f64 = 7.5;

/// The width of a finished document: the drawing's, at least 400 pixels
/// and at least the title's.
fn document_width(drawing: f64, title: &str) -> f64 {
    drawing
        .max(400.0)
        .max(16.0 + TITLE_CHAR * title.chars().count() as f64)
}

/// A world-to-picture transform for a bounding box.
pub(crate) struct Canvas {
    lo: Point,
    hi: Point,
    scale: f64,
    width: f64,
    height: f64,
    margin: f64,
    body: String,
}

impl Canvas {
    /// A canvas showing the box [lo, hi], its longer side about `size`
    /// pixels (its shorter side at least [`MIN_SHORT_SIDE`], the longer
    /// then growing up to [`MAX_STRETCH`] times `size`).
    pub(crate) fn new(lo: Point, hi: Point, size: f64) -> Self {
        let (w, h) = ((hi.x - lo.x).max(1e-12), (hi.y - lo.y).max(1e-12));
        let fit = size / w.max(h);
        let scale = fit
            .max(MIN_SHORT_SIDE / w.min(h))
            .min(MAX_STRETCH * size / w.max(h));
        let margin = 20.0;
        Self {
            lo,
            hi,
            scale,
            width: w * scale + 2.0 * margin,
            height: h * scale + 2.0 * margin,
            margin,
            body: String::new(),
        }
    }

    fn x(&self, p: Point) -> f64 {
        self.margin + (p.x - self.lo.x) * self.scale
    }

    fn y(&self, p: Point) -> f64 {
        self.height - self.margin - (p.y - self.lo.y) * self.scale
    }

    fn pt(&self, p: Point) -> String {
        format!("{:.3},{:.3}", self.x(p), self.y(p))
    }

    /// A closed polygon with holes (even-odd fill).
    pub(crate) fn polygon(&mut self, rings: &[&[Point]], class: &str) {
        let mut d = String::new();
        for r in rings {
            for (i, p) in r.iter().enumerate() {
                let _ = write!(d, "{}{} ", if i == 0 { "M" } else { "L" }, self.pt(*p));
            }
            d.push_str("Z ");
        }
        let _ = writeln!(
            self.body,
            r#"<path class="{class}" fill-rule="evenodd" d="{}"/>"#,
            d.trim_end()
        );
    }

    /// An open polyline.
    pub(crate) fn polyline(&mut self, pts: &[Point], class: &str) {
        let s: Vec<String> = pts.iter().map(|p| self.pt(*p)).collect();
        let _ = writeln!(
            self.body,
            r#"<polyline class="{class}" fill="none" points="{}"/>"#,
            s.join(" ")
        );
    }

    /// A segment.
    pub(crate) fn line(&mut self, a: Point, b: Point, class: &str) {
        let _ = writeln!(
            self.body,
            r#"<line class="{class}" x1="{:.3}" y1="{:.3}" x2="{:.3}" y2="{:.3}"/>"#,
            self.x(a),
            self.y(a),
            self.x(b),
            self.y(b)
        );
    }

    /// A circle of world radius `r` (or pixel radius if `pixels`).
    pub(crate) fn circle(&mut self, c: Point, r: f64, pixels: bool, class: &str) {
        let rr = if pixels { r } else { r * self.scale };
        let _ = writeln!(
            self.body,
            r#"<circle class="{class}" cx="{:.3}" cy="{:.3}" r="{:.3}"/>"#,
            self.x(c),
            self.y(c),
            rr
        );
    }

    /// A domain: everything in its box that is not free space drawn as an
    /// obstacle (holes, and what lies inside a hole without being free,
    /// such as a building's courtyard), free space light on top.
    pub(crate) fn domain(&mut self, domain: &Domain) {
        let (lo, hi) = domain.bounding_box();
        let corners = [lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)];
        self.polygon(&[&corners], "blocked");
        for poly in domain.polygons() {
            let mut rings: Vec<&[Point]> = vec![&poly.outer];
            rings.extend(poly.holes.iter().map(|h| h.as_slice()));
            self.polygon(&rings, "free");
        }
    }

    /// A label at a point, to its upper right (`left`: to its upper left,
    /// anchored at its end), so two labels of nearby points can be set
    /// apart.
    pub(crate) fn text(&mut self, at: Point, s: &str, class: &str) {
        self.label(at, s, class, false);
    }

    /// As [`Canvas::text`], on the chosen side.
    pub(crate) fn label(&mut self, at: Point, s: &str, class: &str, left: bool) {
        let (dx, dy, anchor) = if left {
            (-6.0, 14.0, "end")
        } else {
            (6.0, -6.0, "start")
        };
        let _ = writeln!(
            self.body,
            r#"<text class="{class}" x="{:.3}" y="{:.3}" text-anchor="{anchor}">{}</text>"#,
            self.x(at) + dx,
            self.y(at) + dy,
            escape(s)
        );
    }

    /// A scale bar under the drawing: a round length (1, 2 or 5 times a
    /// power of ten) near a quarter of the width, in the domain's units.
    fn scale_bar(&self) -> String {
        let world = self.hi.x - self.lo.x;
        let target = world / 4.0;
        let k = target.log10().floor();
        let unit = 10f64.powf(k);
        let length = [5.0, 2.0, 1.0]
            .into_iter()
            .map(|m| m * unit)
            .find(|&l| l <= target)
            .unwrap_or(unit);
        let (x0, y) = (self.margin, self.height + 18.0);
        let x1 = x0 + length * self.scale;
        format!(
            concat!(
                r#"<g class="scalebar"><line class="bar" x1="{x0:.3}" y1="{y:.3}" x2="{x1:.3}" y2="{y:.3}"/>"#,
                r#"<line class="bar" x1="{x0:.3}" y1="{a:.3}" x2="{x0:.3}" y2="{b:.3}"/>"#,
                r#"<line class="bar" x1="{x1:.3}" y1="{a:.3}" x2="{x1:.3}" y2="{b:.3}"/>"#,
                r#"<text class="label" x="{tx:.3}" y="{ty:.3}">{label} (domain units)</text></g>"#
            ),
            x0 = x0,
            x1 = x1,
            y = y,
            a = y - 4.0,
            b = y + 4.0,
            tx = x1 + 8.0,
            ty = y + 4.0,
            label = crate::format::num(length)
        )
    }

    /// The finished document: the title and the legend in a header above
    /// the drawing (never over it), the scale bar below when `scale_bar`.
    pub(crate) fn finish(self, title: &str, legend: &[Legend], scale_bar: bool) -> String {
        // Legend entries in rows that fit the width.
        let width = document_width(self.width, title);
        let mut rows: Vec<Vec<(f64, &Legend)>> = vec![Vec::new()];
        let mut x = 8.0;
        for entry in legend {
            let w = 34.0 + 6.5 * entry.label.chars().count() as f64;
            if x + w > width && x > 8.0 {
                rows.push(Vec::new());
                x = 8.0;
            }
            if let Some(row) = rows.last_mut() {
                row.push((x, entry));
            }
            x += w + 10.0;
        }
        let header = ROW * (1.0 + rows.len() as f64) + 4.0;
        let footer = if scale_bar { 34.0 } else { 0.0 };
        let mut head = format!(
            r#"<text class="title" x="8" y="{:.1}">{}</text>"#,
            ROW - 4.0,
            escape(title)
        );
        for (r, row) in rows.iter().enumerate() {
            let y = ROW * (r as f64 + 2.0) - 4.0;
            for (x, e) in row {
                let mid = y - 4.0;
                let swatch = match e.swatch {
                    Swatch::Line => format!(
                        r#"<line class="{}" x1="{x:.1}" y1="{mid:.1}" x2="{:.1}" y2="{mid:.1}"/>"#,
                        e.class,
                        x + 24.0
                    ),
                    Swatch::Dot => format!(
                        r#"<circle class="{}" cx="{:.1}" cy="{mid:.1}" r="4"/>"#,
                        e.class,
                        x + 12.0
                    ),
                    Swatch::Ring => format!(
                        r#"<circle class="{}" cx="{:.1}" cy="{mid:.1}" r="6"/>"#,
                        e.class,
                        x + 12.0
                    ),
                    Swatch::Area => format!(
                        r#"<rect class="{}" x="{x:.1}" y="{:.1}" width="24" height="10"/>"#,
                        e.class,
                        mid - 5.0
                    ),
                };
                let _ = write!(
                    head,
                    r#"<g class="legend-entry">{swatch}<text class="legend" x="{:.1}" y="{y:.1}">{}</text></g>"#,
                    x + 30.0,
                    escape(&e.label)
                );
            }
        }
        let bar = if scale_bar {
            self.scale_bar()
        } else {
            String::new()
        };
        let (w, h) = (width, self.height + header + footer);
        format!(
            concat!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.3} {h:.3}">"#,
                "\n<title>{t}</title>\n<style>{style}</style>\n",
                r#"<rect class="bg" x="0" y="0" width="{w:.3}" height="{h:.3}"/>"#,
                "\n<g class=\"legend-box\">{head}</g>\n",
                "<g transform=\"translate(0 {header:.1})\">\n{body}{bar}</g>\n",
                "</svg>\n"
            ),
            w = w,
            h = h,
            t = escape(title),
            style = style(),
            head = head,
            header = header,
            body = self.body,
            bar = bar
        )
    }
}

/// The drawings' CSS, in the palette's colours.
fn style() -> String {
    use super::palette::{hex, BLUE, GREEN, ORANGE, PURPLE, SKY, VERMILLION};
    let (blue, ver, ora, green, sky, purple) = (
        hex(BLUE),
        hex(VERMILLION),
        hex(ORANGE),
        hex(GREEN),
        hex(SKY),
        hex(PURPLE),
    );
    format!(
        ".bg{{fill:#ffffff}}.free{{fill:#ffffff;stroke:#333;stroke-width:1}}.blocked{{fill:#b4b4b4}}\
.tri{{stroke:#9a9a9a;stroke-width:0.4}}.vis{{stroke:{sky};stroke-width:0.6}}.path{{stroke:{ver};stroke-width:2;fill:none}}\
.p{{stroke:{blue};stroke-width:2;fill:none}}.q{{stroke:{ver};stroke-width:1.2;fill:none}}.o{{fill:{ora};opacity:0.8}}\
.disk{{fill:none;stroke:{ora};stroke-width:0.8}}.start{{fill:{blue}}}.goal{{fill:{ora};stroke:#222;stroke-width:1}}\
.legend,.label{{font:12px sans-serif;fill:#222}}.title{{font:bold 13px sans-serif;fill:#222}}\
.path-a{{stroke:{blue};stroke-width:1.2;fill:none}}.path-b{{stroke:{green};stroke-width:1.2;fill:none}}\
.path-c{{stroke:{purple};stroke-width:1.2;stroke-dasharray:4 2;fill:none}}.mark{{fill:#222}}.bar{{stroke:#222;stroke-width:1.5}}"
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The domain, optionally its triangulation, its visibility graph and paths.
pub(crate) fn domain_svg(
    domain: &Domain,
    triangulation: bool,
    graph: Option<&VisibilityGraph>,
    paths: &[Vec<Point>],
    title: &str,
) -> String {
    let (lo, hi) = domain.bounding_box();
    let mut c = Canvas::new(lo, hi, 800.0);
    c.domain(domain);
    if triangulation {
        for (t, class) in domain.triangulation().triangles() {
            if class == FaceClass::Free {
                for i in 0..3 {
                    c.line(t[i], t[(i + 1) % 3], "tri");
                }
            }
        }
    }
    if let Some(g) = graph {
        for (a, b) in g.segments(domain) {
            c.line(a, b, "vis");
        }
    }
    for p in paths {
        c.polyline(p, "path");
        if let (Some(a), Some(b)) = (p.first(), p.last()) {
            c.circle(*a, 4.0, true, "start");
            c.circle(*b, 4.0, true, "goal");
        }
    }
    let holes: usize = domain.polygons().iter().map(|p| p.holes.len()).sum();
    let mut legend = vec![
        Legend::new(
            "free",
            Swatch::Area,
            format!("free space ({} vertices)", domain.num_vertices()),
        ),
        Legend::new(
            "blocked",
            Swatch::Area,
            format!("obstacles ({holes} holes)"),
        ),
    ];
    if triangulation {
        legend.push(Legend::new("tri", Swatch::Line, "triangulation"));
    }
    if graph.is_some() {
        legend.push(Legend::new("vis", Swatch::Line, "visibility graph"));
    }
    if !paths.is_empty() {
        legend.push(Legend::new(
            "path",
            Swatch::Line,
            format!("{} shortest paths", paths.len()),
        ));
        legend.push(Legend::new("start", Swatch::Dot, "start"));
        legend.push(Legend::new("goal", Swatch::Dot, "goal"));
    }
    c.finish(title, &legend, true)
}

/// A generated environment: the domain, its named paths (each with its
/// class: `path-a`, `path-b`, `path-c` or `path`) and labelled points; the
/// legend names only the classes drawn.
pub(crate) fn fixture_svg(
    domain: &Domain,
    paths: &[(Vec<Point>, &str)],
    points: &[(Point, String)],
    title: &str,
) -> String {
    let (lo, hi) = domain.bounding_box();
    let mut c = Canvas::new(lo, hi, 1000.0);
    c.domain(domain);
    for (p, class) in paths {
        c.polyline(p, class);
    }
    for (p, label) in points {
        c.circle(*p, 3.0, true, "mark");
        c.text(*p, label, "label");
    }
    let mut legend = vec![
        Legend::new(
            "free",
            Swatch::Area,
            format!("free space ({} vertices)", domain.num_vertices()),
        ),
        Legend::new("blocked", Swatch::Area, "obstacles"),
    ];
    for (class, label) in [
        ("path-a", "paths to q_a"),
        ("path-b", "paths to q_b"),
        ("path-c", "paths to q_c (reports)"),
        ("path", "paths"),
    ] {
        if paths.iter().any(|(_, c)| *c == class) {
            legend.push(Legend::new(class, Swatch::Line, label));
        }
    }
    if !points.is_empty() {
        legend.push(Legend::new("mark", Swatch::Dot, "named points"));
    }
    c.finish(title, &legend, true)
}

/// A game drawn over a domain (or alone): the error disks at intervals
/// (never clipped: the picture's box holds them), the reports, the
/// target's path and the tracker's on top, the starts labelled apart.
pub(crate) fn game_svg_in(
    domain: Option<&Domain>,
    ps: &[Point],
    qs: &[Point],
    os: &[Point],
    radii: &[f64],
    title: &str,
) -> String {
    let every = (qs.len() / 12).max(1);
    let disks: Vec<usize> = (0..qs.len().min(radii.len())).step_by(every).collect();
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    let mut grow = |p: Point, r: f64| {
        lo = Point::new(lo.x.min(p.x - r), lo.y.min(p.y - r));
        hi = Point::new(hi.x.max(p.x + r), hi.y.max(p.y + r));
    };
    for p in ps.iter().chain(qs).chain(os) {
        grow(*p, 0.0);
    }
    for &k in &disks {
        grow(qs[k], radii[k]);
    }
    if let Some(d) = domain {
        let (a, b) = d.bounding_box();
        grow(a, 0.0);
        grow(b, 0.0);
    }
    let pad = 0.03 * (hi.x - lo.x).max(hi.y - lo.y).max(1e-9);
    let mut c = Canvas::new(
        Point::new(lo.x - pad, lo.y - pad),
        Point::new(hi.x + pad, hi.y + pad),
        800.0,
    );
    if let Some(d) = domain {
        c.domain(d);
    }
    for &k in &disks {
        c.circle(qs[k], radii[k], false, "disk");
    }
    let odd = (os.len() / 400).max(1);
    for k in (0..os.len()).step_by(odd) {
        c.circle(os[k], 1.5, true, "o");
    }
    c.polyline(qs, "q");
    c.polyline(ps, "p");
    if let (Some(p), Some(q)) = (ps.first(), qs.first()) {
        c.circle(*p, 4.0, true, "start");
        c.circle(*q, 4.0, true, "goal");
        // P(0) to the lower left of its point, Q(0) to the upper right:
        // they never overlap, however near the starts are.
        c.label(*p, "P(0)", "label", true);
        c.label(*q, "Q(0)", "label", false);
    }
    let mut legend = vec![
        Legend::new("p", Swatch::Line, "tracker P"),
        Legend::new("q", Swatch::Line, "target Q"),
        Legend::new("o", Swatch::Dot, "reports Q~"),
        Legend::new(
            "disk",
            Swatch::Ring,
            if every == 1 {
                "error disk".to_string()
            } else {
                format!("error disk, every {every} steps")
            },
        ),
        Legend::new("start", Swatch::Dot, "P(0)"),
        Legend::new("goal", Swatch::Dot, "Q(0)"),
    ];
    if domain.is_some() {
        legend.push(Legend::new("blocked", Swatch::Area, "obstacles"));
    }
    c.finish(title, &legend, true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tall_narrow_drawing_is_as_wide_as_its_title() {
        // A domain ten times taller than wide (as a deep gadget tree is).
        let c = Canvas::new(Point::new(0.0, 0.0), Point::new(1.0, 10.0), 400.0);
        let title = "T7: gadget target vs ModifiedGreedy on the gadget tree, lambda 2";
        let doc = c.finish(title, &[], false);
        let width: f64 = doc
            .split("width=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .and_then(|w| w.parse().ok())
            .unwrap();
        assert!(
            width >= TITLE_CHAR * title.chars().count() as f64,
            "{width}"
        );
        assert_eq!(document_width(500.0, "short"), 500.0);
    }
}
