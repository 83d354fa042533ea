//! Reading and writing domain files, chosen by extension.
//!
//! | extension | format |
//! |---|---|
//! | `.geojson`, `.json` | a Polygon, MultiPolygon, Feature or FeatureCollection ([`geojson_format`]) |
//! | `.wkt` | `POLYGON` or `MULTIPOLYGON` ([`wkt_format`]) |
//! | `.poly` | outer boundary plus holes ([`poly`]) |
//! | `.mesh` | Polyanya navigation mesh, versions 2 and 3 ([`mesh`]) |
//! | `.map` | Moving AI grid map ([`grid_map`]) |
//!
//! Scenario files (`.scen`, Moving AI and Polyanya) are read by [`scenario`].
//! Every error names the place: a line, a feature, a ring or a vertex.

mod atomic;
pub mod geojson_format;
pub mod grid_map;
pub mod mesh;
mod origins;
pub mod points;
pub mod poly;
pub mod ros_map;
pub mod scenario;
mod tokens;
pub mod wkt_format;

pub use atomic::{sibling_path, write_atomically};
pub use origins::{ObstacleSource, Origins};

use crate::{Domain, DomainError};
use std::path::{Path, PathBuf};

/// A domain file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// GeoJSON.
    GeoJson,
    /// Well-known text.
    Wkt,
    /// The `.poly` format of the Nav-Mesh-OkNN experiments.
    Poly,
    /// A Polyanya `.mesh` file.
    Mesh,
    /// A Moving AI grid map.
    GridMap,
    /// A ROS map: a YAML file naming a PGM image.
    RosMap,
}

impl Format {
    /// The format for a file name's extension (case-insensitive).
    pub fn from_path(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "geojson" | "json" => Some(Self::GeoJson),
            "wkt" => Some(Self::Wkt),
            "poly" => Some(Self::Poly),
            "mesh" => Some(Self::Mesh),
            "map" => Some(Self::GridMap),
            "yaml" | "yml" => Some(Self::RosMap),
            _ => None,
        }
    }
}

/// What is wrong with a domain file's content.
#[derive(Debug, thiserror::Error)]
pub enum FormatError {
    /// Malformed text at a line.
    #[error("line {line}: {message}")]
    Syntax {
        /// 1-based line number.
        line: usize,
        /// What was expected.
        message: String,
    },
    /// Well-formed but unusable content at a named place.
    #[error("{place}: {message}")]
    Content {
        /// Where: a feature, a ring, a polygon, a face.
        place: String,
        /// What is wrong.
        message: String,
    },
    /// The geometry does not form a valid domain.
    #[error("invalid domain: {0}")]
    Domain(#[from] DomainError),
    /// More vertices than the cap allows (checked while reading, before
    /// anything is triangulated).
    #[error("more than {cap} vertices (the cap; raise it with --max-vertices)")]
    TooLarge {
        /// Vertices read when the cap was passed.
        vertices: usize,
        /// The cap.
        cap: usize,
    },
}

/// The default cap on a domain's vertices ([`ReadLimits::max_vertices`]):
/// room for the 1,000,000-vertex benchmark domains, and far below what
/// exhausts the memory of a laptop (a triangulated vertex costs about 1 KB
/// with both engines' structures).
pub const DEFAULT_MAX_VERTICES: usize = 2_000_000;

/// Work caps of the readers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ReadLimits {
    /// Most vertices a domain file may hold.
    pub max_vertices: usize,
}

impl Default for ReadLimits {
    fn default() -> Self {
        Self {
            max_vertices: DEFAULT_MAX_VERTICES,
        }
    }
}

impl ReadLimits {
    /// Checks a running vertex count against the cap.
    ///
    /// # Errors
    /// [`FormatError::TooLarge`] past the cap.
    pub fn check(&self, vertices: usize) -> Result<(), FormatError> {
        if vertices > self.max_vertices {
            Err(FormatError::TooLarge {
                vertices,
                cap: self.max_vertices,
            })
        } else {
            Ok(())
        }
    }
}

/// The longest excerpt of input text an error message quotes.
pub const MESSAGE_EXCERPT: usize = 40;

/// A token cut to [`MESSAGE_EXCERPT`] characters (with "..." when cut), so
/// that a 2 MB token does not make a 4 MB message.
///
/// ```
/// use trackability_geometry::io::cut;
/// assert_eq!(cut("short"), "short");
/// assert_eq!(cut(&"x".repeat(100)).len(), 43);
/// ```
pub fn cut(token: &str) -> String {
    match token.char_indices().nth(MESSAGE_EXCERPT) {
        None => token.to_string(),
        Some((i, _)) => format!("{}...", &token[..i]),
    }
}

/// The text without a leading UTF-8 byte-order mark (Windows editors and
/// some GIS exports write one).
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// A domain file that could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The extension names no known format.
    #[error("{}: unknown domain format (expected .geojson, .json, .wkt, .poly, .mesh, .map or .yaml)", path.display())]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The content is malformed or invalid.
    #[error("{}: {source}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong and where.
        #[source]
        source: FormatError,
    },
}

/// Parses a domain from text in the given format.
///
/// # Errors
/// A [`FormatError`] naming the place.
pub fn parse_domain(text: &str, format: Format) -> Result<Domain, FormatError> {
    parse_domain_with(text, format, &ReadLimits::default())
}

/// As [`parse_domain`], within `limits`. A leading byte-order mark is
/// skipped.
///
/// # Errors
/// A [`FormatError`] naming the place; [`FormatError::TooLarge`] past the
/// vertex cap.
pub fn parse_domain_with(
    text: &str,
    format: Format,
    limits: &ReadLimits,
) -> Result<Domain, FormatError> {
    let text = strip_bom(text);
    match format {
        Format::GeoJson => geojson_format::parse_with(text, limits),
        Format::Wkt => wkt_format::parse_with(text, limits),
        Format::Poly => poly::parse_with(text, limits),
        Format::Mesh => mesh::parse_with(text, limits),
        Format::GridMap => grid_map::parse_with(text, limits),
        Format::RosMap => Err(FormatError::Content {
            place: "the map YAML".into(),
            message: "a ROS map names its image file: load it from a path (load_domain), or read \
                      the YAML and the image with io::ros_map"
                .into(),
        }),
    }
}

/// Loads a domain file, the format chosen by its extension.
///
/// # Errors
/// A [`LoadError`] naming the file and, inside, the place.
pub fn load_domain(path: impl AsRef<Path>) -> Result<Domain, LoadError> {
    load_domain_with(path, &ReadOptions::default()).map(|l| l.domain)
}

/// How domain files are read: the work caps, the options of GeoJSON and
/// the pinch points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ReadOptions {
    /// Work caps.
    pub limits: ReadLimits,
    /// How GeoJSON files are read (other formats ignore it).
    pub geojson: geojson_format::GeoJsonOptions,
    /// Whether paths may pass pinch points; `None` keeps the format's own
    /// choice (passable for GeoJSON, WKT and `.poly`; closed for `.mesh`
    /// and `.map`, whose cells connect only through sides).
    pub pinch_points: Option<crate::PinchPoints>,
    /// What a ROS map's unknown cells are (other formats ignore it).
    pub unknown: ros_map::UnknownCells,
}

/// A domain read from a file, with what a GeoJSON file held.
#[derive(Debug)]
pub struct Loaded {
    /// The domain.
    pub domain: Domain,
    /// For GeoJSON files, the polygons and features read (for the loader's
    /// one-line summary); `None` for the other formats.
    pub summary: Option<geojson_format::Summary>,
    /// Where the obstacles came from (features, grid cells).
    pub origins: Origins,
}

/// As [`load_domain`], with options, and the GeoJSON summary.
///
/// # Errors
/// A [`LoadError`] naming the file and, inside, the place.
pub fn load_domain_with(
    path: impl AsRef<Path>,
    options: &ReadOptions,
) -> Result<Loaded, LoadError> {
    let path = path.as_ref();
    let format = Format::from_path(path).ok_or_else(|| LoadError::UnknownFormat {
        path: path.to_path_buf(),
    })?;
    let text = std::fs::read_to_string(path).map_err(|source| LoadError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let at = |source| LoadError::Format {
        path: path.to_path_buf(),
        source,
    };
    if format == Format::RosMap {
        // The image's errors name the image: the loader names its files.
        let loaded = load_ros_map(path, &text, options)?;
        return pinch_points_as_chosen(loaded, options).map_err(at);
    }
    let loaded = if format == Format::GeoJson {
        geojson_format::read(&text, &options.limits, &options.geojson).map(|(domain, summary)| {
            Loaded {
                domain,
                origins: Origins::Features(summary.obstacle_sources.clone()),
                summary: Some(summary),
            }
        })
    } else if format == Format::GridMap {
        grid_map::read(&text, &options.limits).map(|(domain, origins)| Loaded {
            domain,
            summary: None,
            origins,
        })
    } else {
        parse_domain_with(&text, format, &options.limits).map(|domain| Loaded {
            domain,
            summary: None,
            origins: Origins::Rings,
        })
    };
    loaded
        .and_then(|l| pinch_points_as_chosen(l, options))
        .map_err(at)
}

/// The loaded domain with the pinch points the options choose (the
/// format's own when they choose none).
fn pinch_points_as_chosen(l: Loaded, options: &ReadOptions) -> Result<Loaded, FormatError> {
    match options.pinch_points {
        Some(choice) => Ok(Loaded {
            domain: l.domain.with_pinch_points(choice)?,
            ..l
        }),
        None => Ok(l),
    }
}

/// A ROS map: the YAML at `path` (its text given), the image beside it
/// (the pinch points as the format has them; the caller applies the
/// options' choice).
fn load_ros_map(path: &Path, text: &str, options: &ReadOptions) -> Result<Loaded, LoadError> {
    let at = |path: &Path| {
        let path = path.to_path_buf();
        move |source| LoadError::Format { path, source }
    };
    let yaml = ros_map::parse_yaml(text).map_err(at(path))?;
    let image_path = path
        .parent()
        .unwrap_or_else(|| Path::new("."))
        .join(&yaml.image);
    let bytes = std::fs::read(&image_path).map_err(|source| LoadError::Io {
        path: image_path.clone(),
        source,
    })?;
    let image = ros_map::parse_pgm(&bytes).map_err(at(&image_path))?;
    let (domain, origins) =
        ros_map::read(&yaml, &image, options.unknown, &options.limits).map_err(at(path))?;
    Ok(Loaded {
        domain,
        summary: None,
        origins,
    })
}

#[cfg(test)]
mod tests;
