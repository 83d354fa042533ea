//! numpy input checked at the door: an array of the wrong dtype or shape
//! is a ValueError naming the shape expected and what was given.

use numpy::PyReadonlyArray2;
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
