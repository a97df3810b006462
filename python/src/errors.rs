//! The library's errors as Python exceptions, with the messages the command line prints.

use pyo3::PyErr;
use pyo3::exceptions::{
    PyFileNotFoundError, PyOSError, PyPermissionError, PyRuntimeError, PyValueError,
};

/// The Python exception for a library error: the class follows the command line's exit
/// code (3, bad input → `ValueError`; 4, a file that cannot be read or written →
/// `OSError`, or its subclasses `FileNotFoundError` and `PermissionError`; anything else →
/// `RuntimeError`), the message is what `pathmodes` prints after `Error: `.
pub(crate) fn to_py_err(error: pathmodes::Error) -> PyErr {
    let code = error.exit_code();
    let io_kind = match &error {
        pathmodes::Error::Io { source, .. } => Some(source.kind()),
        _ => None,
    };
    // The binary prints `Error: {e:#}` of an `anyhow::Error`: the message and its causes.
    let message = format!("{:#}", anyhow::Error::from(error));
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
