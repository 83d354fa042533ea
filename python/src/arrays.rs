//! numpy input checked at the door: an array of the wrong dtype or shape
//! is a ValueError naming the shape expected and what was given.

use numpy::{IntoPyArray, PyArray1, PyFixedUnicode, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `obj` as an (n, `cols`) float64 array; `what` and `columns` (the
/// columns' names) say in the error what was expected.
pub(crate) fn float_rows<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    cols: usize,
    columns: &str,
) -> PyResult<PyReadonlyArray2<'py, f64>> {
    let expected = format!("{what}: expected an (n, {cols}) float64 array of {columns}");
    let Ok(a) = obj.extract::<PyReadonlyArray2<'py, f64>>() else {
        let given = match (obj.getattr("dtype"), obj.getattr("shape")) {
            (Ok(dtype), Ok(shape)) => format!("a {dtype} array of shape {shape}"),
            _ => format!("a {}", obj.get_type().name()?),
        };
        return Err(PyValueError::new_err(format!(
            "{expected}, got {given} (numpy.asarray(x, dtype=numpy.float64) converts)"
        )));
    };
    let ncols = a.as_array().ncols();
    if ncols != cols {
        return Err(PyValueError::new_err(format!(
            "{expected}, got {ncols} columns"
        )));
    }
    Ok(a)
}

/// The width of a word array's strings: the longest word the package
/// answers with, "unreachable".
const WORD: usize = 11;

/// A numpy string array of status or location words (dtype `<U11`).
pub(crate) type Words<'py> = Bound<'py, PyArray1<PyFixedUnicode<WORD>>>;

/// Status and location words as a numpy string array, so that
/// `statuses == "ok"` is one vectorised comparison.
pub(crate) fn word_array<'py>(
    py: Python<'py>,
    words: impl Iterator<Item = &'static str>,
) -> Words<'py> {
    let fixed = |w: &str| {
        debug_assert!(w.len() <= WORD, "{w:?} longer than {WORD}");
        let mut u = [0; WORD];
        for (c, b) in u.iter_mut().zip(w.bytes()) {
            *c = b.into();
        }
        PyFixedUnicode(u)
    };
    // The few distinct words encoded once each.
    let mut seen: Vec<(&'static str, PyFixedUnicode<WORD>)> = Vec::new();
    let rows: Vec<PyFixedUnicode<WORD>> = words
        .map(|w| match seen.iter().find(|(s, _)| std::ptr::eq(*s, w)) {
            Some(&(_, u)) => u,
            None => {
                let u = fixed(w);
                seen.push((w, u));
                u
            }
        })
        .collect();
    rows.into_pyarray(py)
}
