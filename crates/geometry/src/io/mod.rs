//! Reading and writing domain files, chosen by extension.
//!
//! | extension | format |
//! |---|---|
//! | `.geojson`, `.json` | a Polygon, MultiPolygon, Feature or FeatureCollection ([`geojson_format`]) |
//! | `.wkt` | `POLYGON` or `MULTIPOLYGON` ([`wkt_format`]) |
//! | `.poly` | outer boundary plus holes ([`poly`]) |
//! | `.mesh` | Polyanya navigation mesh, versions 2 and 3 ([`mesh`]) |
//!
//! Scenario files (`.scen`, Moving AI and Polyanya) are read by [`scenario`].
//! Every error names the place: a line, a feature, a ring or a vertex.

pub mod geojson_format;
pub mod mesh;
pub mod poly;
pub mod scenario;
mod tokens;
pub mod wkt_format;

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
    #[error("{}: unknown domain format (expected .geojson, .json, .wkt, .poly or .mesh)", path.display())]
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
    match format {
        Format::GeoJson => geojson_format::parse(text),
        Format::Wkt => wkt_format::parse(text),
        Format::Poly => poly::parse(text),
        Format::Mesh => mesh::parse(text),
    }
}

/// Loads a domain file, the format chosen by its extension.
///
/// # Errors
/// A [`LoadError`] naming the file and, inside, the place.
pub fn load_domain(path: impl AsRef<Path>) -> Result<Domain, LoadError> {
    let path = path.as_ref();
    let format = Format::from_path(path).ok_or_else(|| LoadError::UnknownFormat {
        path: path.to_path_buf(),
    })?;
    let text = std::fs::read_to_string(path).map_err(|source| LoadError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_domain(&text, format).map_err(|source| LoadError::Format {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests;
