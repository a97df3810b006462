//! Checks of the numbers a `[space]` table gives, shared by the kinds.

use crate::error::{Result, invalid};

/// `v` if it is a positive finite number, else an error naming `name`.
pub(crate) fn positive(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(format!(
            "{name} must be a positive finite number, got {v}"
        )))
    }
}

/// The `space.bounds` of a `kind` space with `axes` axes.
pub(super) fn bounds_of<const AXES: usize>(
    kind: &str,
    bounds: Option<&[[f64; 2]]>,
) -> Result<[[f64; 2]; AXES]> {
    let example = if AXES == 2 {
        "[[x_min, x_max], [y_min, y_max]]"
    } else {
        "[[x_min, x_max], [y_min, y_max], [z_min, z_max]]"
    };
    match bounds {
        None => Err(invalid(format!(
            "a {kind} space needs space.bounds = {example}"
        ))),
        Some(b) => <[[f64; 2]; AXES]>::try_from(b).map_err(|_| {
            invalid(format!(
                "space.bounds of a {kind} space has {} axes, need {AXES}: {example}",
                b.len()
            ))
        }),
    }
}
