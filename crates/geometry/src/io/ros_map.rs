//! ROS occupancy grid maps: a YAML file (as `map_server` reads it) naming
//! a PGM image.
//!
//! ```text
//! image: lab.pgm
//! resolution: 0.05
//! origin: [-1.0, -2.0, 0.0]
//! negate: 0
//! occupied_thresh: 0.65
//! free_thresh: 0.196
//! mode: trinary
//! ```
//!
//! Each pixel `v` (of maxval `m`) has an occupancy `p = (m - v) / m`, or
//! `v / m` with `negate: 1`. In `trinary` mode (the default) and `scale`
//! mode a pixel is occupied when `p > occupied_thresh`, free when `p <
//! free_thresh`, and unknown otherwise (`scale` would keep the
//! in-between value as a cost; a domain is free or not, so it is unknown
//! here too). In `raw` mode the pixel is the occupancy in percent (0 to
//! 100, compared with the thresholds times 100) and 255 is unknown; other
//! values are an error. Unknown cells are blocked unless the options free
//! them. Pixel (col, row), row 0 the image's top, covers
//! `[x0 + col r, x0 + (col + 1) r] x [y0 + (H - 1 - row) r, y0 + (H - row) r]`
//! for origin `(x0, y0)`, resolution `r` and height `H`: the origin is the
//! lower-left corner of the bottom-left pixel. A non-zero yaw is an error
//! (a rotated map would need rotated coordinates, which are not exact).
//!
//! The free cells are merged into polygons exactly on the integer grid (as
//! `.map` files are, corner contacts closed), then scaled by the
//! resolution and moved to the origin: each vertex is rounded once, in a
//! way that keeps the order of coordinates, so no tracing tolerance
//! enters.

use super::grid_map::{domain_of_cells, Grid};
use super::{FormatError, Origins, ReadLimits};
use crate::{Domain, Point};

/// The most pixels an image may have: 2^28 (a 16384 x 16384 map), far
/// above the public maps and below what a cell grid fits in memory.
pub const MAX_IMAGE_PIXELS: usize = 1 << 28;

/// What unknown cells are.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UnknownCells {
    /// Blocked (the default: a robot does not plan through what it has not
    /// seen).
    #[default]
    Blocked,
    /// Free.
    Free,
}

/// How pixel values become occupancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Occupied, free or unknown by the thresholds.
    Trinary,
    /// As trinary (the in-between values, a cost in ROS, are unknown).
    Scale,
    /// The pixel is the occupancy in percent; 255 is unknown.
    Raw,
}

/// A ROS map's YAML, as read.
#[derive(Clone, Debug, PartialEq)]
pub struct MapYaml {
    /// The image's path, relative to the YAML file's folder.
    pub image: String,
    /// A cell's side.
    pub resolution: f64,
    /// The lower-left corner of the bottom-left pixel.
    pub origin: Point,
    /// Whether white is occupied.
    pub negate: bool,
    /// Above this occupancy a cell is occupied.
    pub occupied_thresh: f64,
    /// Below this occupancy a cell is free.
    pub free_thresh: f64,
    /// How pixels become occupancy.
    pub mode: Mode,
}

/// A grey image: width, height, maxval and the pixels row by row from the
/// top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Pixels per row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// The largest pixel value.
    pub maxval: u16,
    /// The pixels, row 0 first.
    pub pixels: Vec<u16>,
}

fn syntax(line: usize, message: impl Into<String>) -> FormatError {
    FormatError::Syntax {
        line,
        message: message.into(),
    }
}

/// A YAML scalar without its quotes.
fn unquote(v: &str) -> &str {
    let v = v.trim();
    for q in ['"', '\''] {
        if let Some(inner) = v.strip_prefix(q).and_then(|r| r.strip_suffix(q)) {
            return inner;
        }
    }
    v
}

/// The text before a comment (`#` outside quotes, at the start or after
/// whitespace).
fn before_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut prev = ' ';
    for (i, c) in line.char_indices() {
        match quote {
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '"' || c == '\'' => quote = Some(c),
            None if c == '#' && prev.is_whitespace() => return &line[..i],
            None => {}
        }
        prev = c;
    }
    line
}

fn number(line: usize, key: &str, v: &str) -> Result<f64, FormatError> {
    match unquote(v).parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(syntax(
            line,
            format!("{key}: expected a finite number, found {:?}", super::cut(v)),
        )),
    }
}

/// Parses a ROS map YAML (the flat subset `map_server` writes: `key:
/// value` lines, `#` comments, the origin as a `[x, y, yaw]` list).
/// Unknown keys are ignored; `image`, `resolution` and `origin` are
/// required.
///
/// ```
/// use trackability_geometry::io::ros_map::{parse_yaml, Mode};
/// let y = parse_yaml("image: a.pgm\nresolution: 0.5\norigin: [-1, 2, 0]\n").unwrap();
/// assert_eq!((y.resolution, y.origin.x, y.mode), (0.5, -1.0, Mode::Trinary));
/// assert!(parse_yaml("image: a.pgm\nresolution: 0.5\norigin: [0, 0, 0.3]\n").is_err());
/// ```
///
/// # Errors
/// A [`FormatError`] naming the line: a malformed line, a repeated key, a
/// value out of range, a missing key, a non-zero yaw.
pub fn parse_yaml(text: &str) -> Result<MapYaml, FormatError> {
    let text = super::strip_bom(text);
    let mut seen: Vec<(String, usize)> = Vec::new();
    let mut image = None;
    let mut resolution = None;
    let mut origin = None;
    let mut negate = false;
    let mut occupied_thresh = 0.65;
    let mut free_thresh = 0.196;
    let mut mode = Mode::Trinary;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let body = before_comment(raw).trim();
        if body.is_empty() || body == "---" {
            continue;
        }
        let (key, value) = body.split_once(':').ok_or_else(|| {
            syntax(
                line,
                format!("expected `key: value`, found {:?}", super::cut(body)),
            )
        })?;
        let (key, value) = (unquote(key), value.trim());
        if let Some((_, first)) = seen.iter().find(|(k, _)| k == key) {
            return Err(syntax(
                line,
                format!("{key} given twice (first on line {first})"),
            ));
        }
        seen.push((key.to_string(), line));
        match key {
            "image" => {
                let v = unquote(value);
                if v.is_empty() {
                    return Err(syntax(line, "image: empty file name"));
                }
                image = Some(v.to_string());
            }
            "resolution" => {
                let r = number(line, key, value)?;
                if r <= 0.0 {
                    return Err(syntax(line, format!("resolution must be > 0, got {r}")));
                }
                resolution = Some(r);
            }
            "origin" => {
                let list = value
                    .strip_prefix('[')
                    .and_then(|v| v.strip_suffix(']'))
                    .ok_or_else(|| syntax(line, "origin: expected [x, y, yaw]"))?;
                let xs = list
                    .split(',')
                    .map(|v| number(line, key, v))
                    .collect::<Result<Vec<f64>, _>>()?;
                let [x, y, yaw] = xs[..] else {
                    return Err(syntax(
                        line,
                        format!("origin: expected 3 numbers [x, y, yaw], found {}", xs.len()),
                    ));
                };
                if yaw != 0.0 {
                    return Err(syntax(
                        line,
                        format!("origin: a yaw of {yaw} rotates the map; only yaw 0 is read (rotated coordinates would not be exact)"),
                    ));
                }
                origin = Some(Point::new(x, y));
            }
            "negate" => {
                negate = match unquote(value) {
                    "0" | "false" | "False" => false,
                    "1" | "true" | "True" => true,
                    other => {
                        return Err(syntax(
                            line,
                            format!("negate: expected 0 or 1, found {:?}", super::cut(other)),
                        ))
                    }
                }
            }
            "occupied_thresh" | "free_thresh" => {
                let t = number(line, key, value)?;
                if !(0.0..=1.0).contains(&t) {
                    return Err(syntax(line, format!("{key} must be in [0, 1], got {t}")));
                }
                if key == "occupied_thresh" {
                    occupied_thresh = t;
                } else {
                    free_thresh = t;
                }
            }
            "mode" => {
                mode = match unquote(value) {
                    "trinary" => Mode::Trinary,
                    "scale" => Mode::Scale,
                    "raw" => Mode::Raw,
                    other => {
                        return Err(syntax(
                            line,
                            format!(
                                "mode: expected trinary, scale or raw, found {:?}",
                                super::cut(other)
                            ),
                        ))
                    }
                }
            }
            _ => {}
        }
    }
    let missing = |key: &str| FormatError::Content {
        place: "the map YAML".into(),
        message: format!("no `{key}:`"),
    };
    if free_thresh > occupied_thresh {
        return Err(FormatError::Content {
            place: "the map YAML".into(),
            message: format!(
                "free_thresh {free_thresh} is above occupied_thresh {occupied_thresh}"
            ),
        });
    }
    Ok(MapYaml {
        image: image.ok_or_else(|| missing("image"))?,
        resolution: resolution.ok_or_else(|| missing("resolution"))?,
        origin: origin.ok_or_else(|| missing("origin"))?,
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// Reads a PGM image: binary (`P5`, one byte per pixel, or two,
/// big-endian, for maxval above 255) or plain (`P2`), with `#` comments in
/// the header.
///
/// ```
/// use trackability_geometry::io::ros_map::parse_pgm;
/// let img = parse_pgm(b"P2\n# two by one\n2 1\n255\n0 254\n").unwrap();
/// assert_eq!((img.width, img.height, img.pixels), (2, 1, vec![0, 254]));
/// ```
///
/// # Errors
/// [`FormatError::Content`] naming the image's part: a wrong magic number,
/// a malformed header, more than [`MAX_IMAGE_PIXELS`] pixels, a pixel
/// above maxval, too few pixels.
pub fn parse_pgm(bytes: &[u8]) -> Result<Image, FormatError> {
    let bad = |message: String| FormatError::Content {
        place: "the PGM image".into(),
        message,
    };
    let mut at = 0usize;
    // Header tokens: whitespace separated, `#` to the end of the line.
    let mut token = |bytes: &[u8]| -> Option<String> {
        loop {
            while at < bytes.len() && bytes[at].is_ascii_whitespace() {
                at += 1;
            }
            if at < bytes.len() && bytes[at] == b'#' {
                while at < bytes.len() && bytes[at] != b'\n' {
                    at += 1;
                }
                continue;
            }
            break;
        }
        let start = at;
        while at < bytes.len() && !bytes[at].is_ascii_whitespace() && bytes[at] != b'#' {
            at += 1;
        }
        (at > start).then(|| String::from_utf8_lossy(&bytes[start..at]).into_owned())
    };
    let magic = token(bytes).unwrap_or_default();
    let binary = match magic.as_str() {
        "P5" => true,
        "P2" => false,
        other => {
            return Err(bad(format!(
                "expected a grey PGM (P5 or P2), found {:?}",
                super::cut(other)
            )))
        }
    };
    let mut header = |what: &str| -> Result<usize, FormatError> {
        let t = token(bytes).ok_or_else(|| bad(format!("the header ends before the {what}")))?;
        t.parse::<usize>().map_err(|_| {
            bad(format!(
                "{what}: expected a whole number, found {:?}",
                super::cut(&t)
            ))
        })
    };
    let width = header("width")?;
    let height = header("height")?;
    let maxval = header("maxval")?;
    if width == 0 || height == 0 {
        return Err(bad(format!("an image of {width} x {height} pixels")));
    }
    if !(1..=65535).contains(&maxval) {
        return Err(bad(format!("maxval must be 1 to 65535, got {maxval}")));
    }
    let pixels_count = width
        .checked_mul(height)
        .filter(|&n| n <= MAX_IMAGE_PIXELS)
        .ok_or_else(|| {
            bad(format!(
                "{width} x {height} pixels: more than the cap of {MAX_IMAGE_PIXELS}"
            ))
        })?;
    let maxval = maxval as u16;
    let mut pixels = Vec::with_capacity(pixels_count.min(bytes.len()));
    if binary {
        // Exactly one whitespace byte after maxval.
        let start = at + 1;
        let wide = maxval > 255;
        let need = pixels_count * if wide { 2 } else { 1 };
        let data = bytes
            .get(start..)
            .filter(|d| d.len() >= need)
            .ok_or_else(|| {
                bad(format!(
                    "{pixels_count} pixels expected, the data ends before"
                ))
            })?;
        if wide {
            pixels.extend(
                data[..need]
                    .chunks_exact(2)
                    .map(|c| u16::from_be_bytes([c[0], c[1]])),
            );
        } else {
            pixels.extend(data[..need].iter().map(|&b| u16::from(b)));
        }
    } else {
        for k in 0..pixels_count {
            let t = token(bytes)
                .ok_or_else(|| bad(format!("{pixels_count} pixels expected, found {k}")))?;
            let v = t.parse::<u16>().map_err(|_| {
                bad(format!(
                    "pixel {k}: expected a number, found {:?}",
                    super::cut(&t)
                ))
            })?;
            pixels.push(v);
        }
    }
    if let Some(k) = pixels.iter().position(|&v| v > maxval) {
        return Err(bad(format!(
            "pixel ({}, {}) is {}, above maxval {maxval}",
            k % width,
            k / width,
            pixels[k]
        )));
    }
    Ok(Image {
        width,
        height,
        maxval,
        pixels,
    })
}

/// Whether a pixel is free: `Ok(Some(true))` free, `Ok(Some(false))`
/// occupied, `Ok(None)` unknown.
fn classify(yaml: &MapYaml, maxval: u16, v: u16) -> Result<Option<bool>, String> {
    let p = match yaml.mode {
        Mode::Raw => {
            if v == 255 {
                return Ok(None);
            }
            if v > 100 {
                return Err(format!(
                    "{v} is no occupancy in raw mode (0 to 100, or 255 unknown)"
                ));
            }
            f64::from(v) / 100.0
        }
        Mode::Trinary | Mode::Scale => {
            let m = f64::from(maxval);
            if yaml.negate {
                f64::from(v) / m
            } else {
                (m - f64::from(v)) / m
            }
        }
    };
    Ok(if p > yaml.occupied_thresh {
        Some(false)
    } else if p < yaml.free_thresh {
        Some(true)
    } else {
        None
    })
}

/// A ROS map as a domain, with its cells as the obstacles' origins.
///
/// # Errors
/// A [`FormatError`]: a bad pixel value in raw mode (naming the pixel), a
/// map without free cells, the vertex cap, an invalid domain.
pub fn read(
    yaml: &MapYaml,
    image: &Image,
    unknown: UnknownCells,
    limits: &ReadLimits,
) -> Result<(Domain, Origins), FormatError> {
    let (w, h) = (image.width, image.height);
    let mut cells = vec![false; w * h];
    for row in 0..h {
        for col in 0..w {
            let v = image.pixels[row * w + col];
            let free = classify(yaml, image.maxval, v).map_err(|message| FormatError::Content {
                place: format!("pixel ({col}, {row}) of {}", yaml.image),
                message,
            })?;
            // Grid row index = y up: the image's bottom row is y = 0.
            cells[(h - 1 - row) * w + col] = free.unwrap_or(unknown == UnknownCells::Free);
        }
    }
    if !cells.iter().any(|&c| c) {
        return Err(FormatError::Content {
            place: yaml.image.clone(),
            message: "no free cell".into(),
        });
    }
    let grid = Grid {
        width: w,
        height: h,
        cells,
    };
    let (origin, r) = (yaml.origin, yaml.resolution);
    let domain = domain_of_cells(&grid, limits, |x, y| {
        Point::new(origin.x + x as f64 * r, origin.y + y as f64 * r)
    })?;
    let origins = Origins::Cells {
        origin,
        resolution: r,
        rows: h,
        rows_from_top: true,
    };
    Ok((domain, origins))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PointLocation;

    fn yaml(extra: &str) -> MapYaml {
        parse_yaml(&format!(
            "image: m.pgm\nresolution: 0.5\norigin: [-1.0, -2.0, 0.0]\n{extra}"
        ))
        .unwrap()
    }

    /// A 4 x 3 image: row 0 (top) white, row 1 a black pixel at col 1 and
    /// a grey (unknown) one at col 2, row 2 white.
    fn image() -> Image {
        parse_pgm(b"P2\n4 3\n255\n255 255 255 255\n255 0 128 255\n255 255 255 255\n").unwrap()
    }

    /// Cell truth: every cell's centre is blocked exactly where the image
    /// says occupied (or unknown, by default), and placed by the origin and
    /// the resolution, row 0 at the top.
    #[test]
    fn cells_land_where_the_yaml_places_them() {
        for unknown in [UnknownCells::Blocked, UnknownCells::Free] {
            let (d, origins) = read(&yaml(""), &image(), unknown, &ReadLimits::default()).unwrap();
            for row in 0..3 {
                for col in 0..4 {
                    let c = Point::new(
                        -1.0 + 0.5 * (col as f64 + 0.5),
                        -2.0 + 0.5 * ((2 - row) as f64 + 0.5),
                    );
                    let blocked = (row, col) == (1, 1)
                        || ((row, col) == (1, 2) && unknown == UnknownCells::Blocked);
                    let want = if blocked {
                        PointLocation::Blocked
                    } else {
                        PointLocation::Free
                    };
                    assert_eq!(d.locate(c), want, "pixel ({col}, {row})");
                    if blocked {
                        assert_eq!(origins.obstacle_at(c), Some(format!("cell ({col}, {row})")));
                    }
                }
            }
        }
    }

    #[test]
    fn negate_and_thresholds_change_what_is_occupied() {
        // Negated, white is occupied: only the black pixel is free.
        let (d, _) = read(
            &yaml("negate: 1\n"),
            &image(),
            UnknownCells::Blocked,
            &ReadLimits::default(),
        )
        .unwrap();
        assert_eq!(d.locate(Point::new(-0.25, -1.25)), PointLocation::Free);
        assert_eq!(d.polygons().len(), 1);
        // A free threshold above the grey's 0.498: the grey pixel is free.
        let (d, _) = read(
            &yaml("free_thresh: 0.6\n"),
            &image(),
            UnknownCells::Blocked,
            &ReadLimits::default(),
        )
        .unwrap();
        assert_eq!(d.locate(Point::new(0.25, -1.25)), PointLocation::Free);
    }

    #[test]
    fn raw_mode_reads_percentages_and_refuses_other_values() {
        let raw = parse_pgm(b"P2\n3 1\n255\n0 100 255\n").unwrap();
        let (d, _) = read(
            &yaml("mode: raw\n"),
            &raw,
            UnknownCells::Free,
            &ReadLimits::default(),
        )
        .unwrap();
        assert_eq!(d.locate(Point::new(-0.75, -1.75)), PointLocation::Free);
        // The occupied middle cell splits the strip in two components.
        assert_eq!(d.locate(Point::new(-0.25, -1.75)), PointLocation::Outside);
        assert_eq!(d.polygons().len(), 2);
        assert_eq!(d.locate(Point::new(0.25, -1.75)), PointLocation::Free);
        let bad = parse_pgm(b"P2\n2 1\n255\n0 150\n").unwrap();
        let e = read(
            &yaml("mode: raw\n"),
            &bad,
            UnknownCells::Free,
            &ReadLimits::default(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("pixel (1, 0) of m.pgm"), "{e}");
    }

    #[test]
    fn bad_yaml_and_images_are_named_errors() {
        let bad = |text: &str, needle: &str| {
            let e = parse_yaml(text).unwrap_err().to_string();
            assert!(e.contains(needle), "{e} lacks {needle}");
        };
        bad(
            "image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n",
            "line 2: resolution must be > 0",
        );
        bad(
            "image: a.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n",
            "line 3: origin: a yaw of 0.5",
        );
        bad(
            "image: a.pgm\nresolution: 1\norigin: [0, 0]\n",
            "expected 3 numbers",
        );
        bad("image: a.pgm\nresolution: 1\n", "no `origin:`");
        bad(
            "image: a.pgm\nimage: b.pgm\n",
            "line 2: image given twice (first on line 1)",
        );
        bad(
            "image: a.pgm\nresolution: 1\norigin: [0,0,0]\nmode: fancy\n",
            "line 4: mode",
        );
        bad(
            "image: a.pgm\nresolution: 1\norigin: [0,0,0]\nfree_thresh: 0.9\n",
            "above occupied_thresh",
        );
        bad("just words\n", "line 1: expected `key: value`");
        let img = |bytes: &[u8], needle: &str| {
            let e = parse_pgm(bytes).unwrap_err().to_string();
            assert!(e.contains(needle), "{e} lacks {needle}");
        };
        img(b"P6\n1 1\n255\n\0\0\0", "expected a grey PGM");
        img(b"P5\n4 4\n255\n\0\0", "16 pixels expected");
        img(
            b"P2\n2 1\n10\n3 11\n",
            "pixel (1, 0) is 11, above maxval 10",
        );
        img(b"P5\n100000 100000\n255\n", "more than the cap");
        // A comment and quotes are read as YAML reads them.
        let y = parse_yaml("image: 'my map.pgm' # the scan\nresolution: 1\norigin: [0, 0, 0]\n")
            .unwrap();
        assert_eq!(y.image, "my map.pgm");
    }

    #[test]
    fn binary_pgm_reads_one_or_two_bytes_per_pixel() {
        let img = parse_pgm(b"P5\n2 1\n255\n\x00\xfe").unwrap();
        assert_eq!(img.pixels, vec![0, 254]);
        let img = parse_pgm(b"P5 2 1 1000\n\x03\xe8\x00\x01").unwrap();
        assert_eq!(img.pixels, vec![1000, 1]);
    }
}
