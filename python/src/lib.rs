//! The native part of the `trackability` Python package: a thin front on
//! the Rust crates. Domains are read and validated by the geometry crate,
//! queries answered by its engines (batches in parallel on rayon's
//! threads, with the GIL released), and every Rust error becomes one of
//! the package's exceptions with the message the command line prints.
//! The Python layer (`trackability/__init__.py`) adds shapely and
//! `__geo_interface__` input.

use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;

use trackability_geometry::io::{FormatError as RustFormatError, LoadError};
use trackability_geometry::{
    DomainError as RustDomainError, PointLocation, QueryError as RustQueryError, RingRole,
};

pyo3::create_exception!(
    _native,
    TrackabilityError,
    PyException,
    "The base of the package's errors."
);
pyo3::create_exception!(
    _native,
    DomainError,
    TrackabilityError,
    "Geometry that is not a valid domain; attributes ring, polygon, hole, vertex, edge and near \
     (x, y) say where, None where they do not apply."
);
pyo3::create_exception!(
    _native,
    FormatError,
    TrackabilityError,
    "A file or text that cannot be read as a domain."
);
pyo3::create_exception!(
    _native,
    GadgetError,
    TrackabilityError,
    "A gadget that cannot be built or certified (a parameter out of range, a layout that does not \
     fit, a property that does not hold), or an unknown fixture name."
);
pyo3::create_exception!(
    _native,
    QueryError,
    TrackabilityError,
    "A query endpoint outside free space or with a coordinate the predicates cannot handle."
);

/// A DomainError with its place as attributes.
fn domain_error(py: Python<'_>, e: &RustDomainError) -> PyErr {
    let err = DomainError::new_err(e.to_string());
    let (mut ring, mut vertex, mut edge, mut near) = (None, None, None, None);
    match e {
        RustDomainError::BadCoordinate {
            ring: r, vertex: v, ..
        } => {
            ring = Some(*r);
            vertex = Some(*v);
        }
        RustDomainError::TooFewVertices { ring: r, .. }
        | RustDomainError::ZeroArea { ring: r, .. }
        | RustDomainError::HoleOutside { ring: r, .. } => ring = Some(*r),
        RustDomainError::SelfIntersection {
            ring: r,
            edge_a,
            x,
            y,
            ..
        } => {
            ring = Some(*r);
            edge = Some(*edge_a);
            near = Some((*x, *y));
        }
        _ => {}
    }
    let value = err.value(py);
    // Each place an int, a str or (x, y), or None where it does not apply.
    fn opt<'py, T: IntoPyObject<'py>>(py: Python<'py>, v: Option<T>) -> PyObject {
        use pyo3::IntoPyObjectExt;
        v.and_then(|v| v.into_py_any(py).ok())
            .unwrap_or_else(|| py.None())
    }
    let hole = ring.and_then(|r| match r.role {
        RingRole::Hole(h) => Some(h),
        RingRole::Outer => None,
    });
    let ok = [
        ("ring", opt(py, ring.map(|r| r.to_string()))),
        ("polygon", opt(py, ring.map(|r| r.polygon))),
        ("hole", opt(py, hole)),
        ("vertex", opt(py, vertex)),
        ("edge", opt(py, edge)),
        ("near", opt(py, near)),
    ]
    .into_iter()
    .all(|(name, v)| value.setattr(name, v).is_ok());
    if ok {
        err
    } else {
        DomainError::new_err(e.to_string())
    }
}

/// A format error: a DomainError when the geometry was read but is not a
/// valid domain, else a FormatError.
fn format_error(py: Python<'_>, e: &RustFormatError, context: &str) -> PyErr {
    match e {
        RustFormatError::Domain(d) => domain_error(py, d),
        other => FormatError::new_err(format!("{context}{other}")),
    }
}

fn load_error(py: Python<'_>, e: &LoadError) -> PyErr {
    match e {
        LoadError::Format {
            path,
            source: RustFormatError::Domain(d),
        } => {
            let err = domain_error(py, d);
            let _ = err
                .value(py)
                .setattr("args", (format!("{}: {e}", path.display()),));
            err
        }
        other => FormatError::new_err(other.to_string()),
    }
}

/// A bad radius is a ValueError; no room left or a failed overlay, a
/// DomainError.
fn inflate_error(radius: f64, e: &trackability_geometry::InflateError) -> PyErr {
    match e {
        trackability_geometry::InflateError::BadRadius(_) => PyValueError::new_err(e.to_string()),
        other => DomainError::new_err(format!("radius {radius}: {other}")),
    }
}

fn query_error(e: &RustQueryError) -> PyErr {
    QueryError::new_err(e.to_string())
}

pub(crate) fn location_name(l: PointLocation) -> &'static str {
    match l {
        PointLocation::Free => "free",
        PointLocation::Boundary => "boundary",
        PointLocation::Blocked => "blocked",
        PointLocation::Outside => "outside",
    }
}

mod arrays;
mod domain;
mod gadgets;
mod game;
mod sweep;

use domain::{Domain, Path};
use game::{play_json, play_obstacle_json, reproduce_json};
use sweep::{sweep_error_row, sweep_finished, sweep_header, sweep_run, sweep_specs};

/// The crate version the package was built from.
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<Domain>()?;
    m.add_class::<Path>()?;
    m.add_class::<gadgets::Gadget>()?;
    m.add_class::<gadgets::Channel>()?;
    m.add_class::<gadgets::Intersection>()?;
    m.add_class::<gadgets::UTrap>()?;
    m.add_class::<gadgets::PhaseGadget>()?;
    m.add_class::<gadgets::GadgetTree>()?;
    m.add_class::<gadgets::DecoyComb>()?;
    m.add_function(wrap_pyfunction!(gadgets::fixture, m)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    m.add_function(wrap_pyfunction!(reproduce_json, m)?)?;
    m.add_function(wrap_pyfunction!(play_json, m)?)?;
    m.add_function(wrap_pyfunction!(play_obstacle_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_specs, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_error_row, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_header, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_finished, m)?)?;
    m.add("TrackabilityError", py.get_type::<TrackabilityError>())?;
    m.add("DomainError", py.get_type::<DomainError>())?;
    m.add("FormatError", py.get_type::<FormatError>())?;
    m.add("QueryError", py.get_type::<QueryError>())?;
    m.add("GadgetError", py.get_type::<GadgetError>())?;
    Ok(())
}
