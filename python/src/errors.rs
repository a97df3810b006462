//! The library's errors as Python exceptions, with the messages the command line prints.

use pyo3::PyErr;
use pyo3::exceptions::{
    PyFileNotFoundError, PyOSError, PyPermissionError, PyRuntimeError, PyValueError,
};

pyo3::create_exception!(
    pathmodes,
    InvalidStateError,
    PyValueError,
    "A start or goal state out of bounds or in collision (a ValueError): a problem that \
     reads fine but cannot be planned, which benchmarks record as a result rather than \
     stop on."
);

/// The Python exception for a library error: the class follows the command line's exit
/// code (3, bad input → `ValueError`; 4, a file that cannot be read or written →
/// `OSError`, or its subclasses `FileNotFoundError` and `PermissionError`; anything else →
/// `RuntimeError`; a start or goal out of bounds or in collision → `InvalidStateError`, a
/// `ValueError`), the message is what `pathmodes` prints after `Error: `.
pub(crate) fn to_py_err(error: pathmodes::Error) -> PyErr {
    let code = error.exit_code();
    let io_kind = match &error {
        pathmodes::Error::Io { source, .. } => Some(source.kind()),
        _ => None,
    };
    // The binary prints `Error: {e:#}` of an `anyhow::Error`: the message and its causes.
    let invalid_state = matches!(
        error,
        pathmodes::Error::InCollision { .. } | pathmodes::Error::OutOfBounds { .. }
    );
    let message = format!("{:#}", anyhow::Error::from(error));
    if invalid_state {
        return InvalidStateError::new_err(message);
    }
    match (code, io_kind) {
        (_, Some(std::io::ErrorKind::NotFound)) => PyFileNotFoundError::new_err(message),
        (_, Some(std::io::ErrorKind::PermissionDenied)) => PyPermissionError::new_err(message),
        (4, _) => PyOSError::new_err(message),
        (3, _) => PyValueError::new_err(message),
        _ => PyRuntimeError::new_err(message),
    }
}

/// A `ValueError` for bad arguments that never reach the library.
pub(crate) fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}
