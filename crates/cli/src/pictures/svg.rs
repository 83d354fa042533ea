//! Drawings in world coordinates, written as SVG (y up).

use std::fmt::Write as _;
use trackability_geometry::FaceClass;
use trackability_geometry::{Domain, Point, VisibilityGraph};

/// A world-to-picture transform for a bounding box.
pub(crate) struct Canvas {
    lo: Point,
    scale: f64,
    width: f64,
    height: f64,
    margin: f64,
    body: String,
}

impl Canvas {
    /// A canvas showing the box [lo, hi], about `size` pixels wide.
    pub(crate) fn new(lo: Point, hi: Point, size: f64) -> Self {
        let (w, h) = ((hi.x - lo.x).max(1e-12), (hi.y - lo.y).max(1e-12));
        let scale = size / w.max(h);
        let margin = 20.0;
        Self {
            lo,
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

    /// A domain: free space filled, holes darker.
    pub(crate) fn domain(&mut self, domain: &Domain) {
        for poly in domain.polygons() {
            let mut rings: Vec<&[Point]> = vec![&poly.outer];
            rings.extend(poly.holes.iter().map(|h| h.as_slice()));
            self.polygon(&rings, "free");
            for h in &poly.holes {
                self.polygon(&[h], "hole");
            }
        }
    }

    /// A label at a point.
    pub(crate) fn text(&mut self, at: Point, s: &str, class: &str) {
        let _ = writeln!(
            self.body,
            r#"<text class="{class}" x="{:.3}" y="{:.3}">{}</text>"#,
            self.x(at) + 4.0,
            self.y(at) - 4.0,
            escape(s)
        );
    }

    /// The finished document with a title and a legend line.
    pub(crate) fn finish(self, title: &str, legend: &str) -> String {
        format!(
            concat!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.3} {h:.3}">"#,
                "\n<title>{t}</title>\n<style>{style}</style>\n",
                r#"<rect class="bg" x="0" y="0" width="{w:.3}" height="{h:.3}"/>"#,
                "\n{body}",
                r#"<text class="legend" x="8" y="14">{l}</text>"#,
                "\n</svg>\n"
            ),
            w = self.width,
            h = self.height,
            t = escape(title),
            style = STYLE,
            body = self.body,
            l = escape(legend)
        )
    }
}

const STYLE: &str = ".bg{fill:#ffffff}.free{fill:#eef3f8;stroke:#333;stroke-width:1}.hole{fill:#9aa5b1;stroke:#333;stroke-width:1}\
.tri{stroke:#b0b8c0;stroke-width:0.4}.vis{stroke:#4a90d9;stroke-width:0.5;opacity:0.6}.path{stroke:#d0021b;stroke-width:2}\
.p{stroke:#1f5fbf;stroke-width:1.5}.q{stroke:#d0021b;stroke-width:1.5}.o{fill:#f5a623}.disk{fill:none;stroke:#f5a623;stroke-width:0.8;opacity:0.7}\
.start{fill:#2a7a2a}.goal{fill:#d0021b}.legend,.label{font:12px sans-serif;fill:#222}\
.path-a{stroke:#1f5fbf;stroke-width:1.2}.path-b{stroke:#2a7a2a;stroke-width:1.2}.path-c{stroke:#f5a623;stroke-width:1.2;stroke-dasharray:4 2}.mark{fill:#222}";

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
    let legend = format!(
        "{} vertices, {} holes{}{}{}",
        domain.num_vertices(),
        domain
            .polygons()
            .iter()
            .map(|p| p.holes.len())
            .sum::<usize>(),
        if triangulation {
            "; grey: triangulation"
        } else {
            ""
        },
        if graph.is_some() {
            "; blue: visibility graph"
        } else {
            ""
        },
        if paths.is_empty() {
            String::new()
        } else {
            format!("; red: {} shortest paths", paths.len())
        }
    );
    c.finish(title, &legend)
}

/// A generated environment: the domain, its named paths (each with its
/// class: `path-a`, `path-b`, `path-c` or `path`) and labelled points.
pub(crate) fn fixture_svg(
    domain: &Domain,
    paths: &[(Vec<Point>, &str)],
    points: &[(Point, String)],
    title: &str,
    legend: &str,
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
    c.finish(title, legend)
}

/// A game drawn over a domain (or alone): P, Q, the reports and the
/// error disks.
pub(crate) fn game_svg_in(
    domain: Option<&Domain>,
    ps: &[Point],
    qs: &[Point],
    os: &[Point],
    radii: &[f64],
    title: &str,
) -> String {
    let extra: Vec<Point> = domain
        .map(|d| {
            let (a, b) = d.bounding_box();
            vec![a, b]
        })
        .unwrap_or_default();
    let all = ps.iter().chain(qs).chain(os).chain(&extra);
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in all {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let pad = 0.05 * (hi.x - lo.x).max(hi.y - lo.y).max(1e-9);
    let mut c = Canvas::new(
        Point::new(lo.x - pad, lo.y - pad),
        Point::new(hi.x + pad, hi.y + pad),
        800.0,
    );
    if let Some(d) = domain {
        c.domain(d);
    }
    let every = (ps.len() / 12).max(1);
    for k in (0..qs.len()).step_by(every) {
        c.circle(qs[k], radii[k], false, "disk");
    }
    let odd = (os.len() / 400).max(1);
    for k in (0..os.len()).step_by(odd) {
        c.circle(os[k], 1.5, true, "o");
    }
    c.polyline(ps, "p");
    c.polyline(qs, "q");
    if let (Some(p), Some(q)) = (ps.first(), qs.first()) {
        c.circle(*p, 4.0, true, "start");
        c.circle(*q, 4.0, true, "goal");
        c.text(*p, "P(0)", "label");
        c.text(*q, "Q(0)", "label");
    }
    c.finish(
        title,
        "blue: tracker P; red: target Q; orange: reports Q~ and the error disk at intervals",
    )
}
