//! The worlds of a ball robot: `[[obstacles]]` tables read as circles and polygons on the
//! plane, as balls around a surface.

use super::values::positive;
use crate::error::{Error, Result, invalid};
use crate::space::StateSpace;
use crate::spec::ObstacleSpec;
use crate::validity::{PlaneObstacles, Polygon, SurfaceObstacles};

/// Read `[[obstacles]]` tables as `T` (the space kind decides which type).
pub(crate) fn obstacle_tables<T: serde::de::DeserializeOwned>(
    tables: &[toml::Table],
) -> Result<Vec<T>> {
    tables
        .iter()
        .enumerate()
        .map(|(i, t)| {
            T::deserialize(toml::Value::Table(t.clone()))
                .map_err(|e| invalid(format!("obstacles[{i}]: {}", e.to_string().trim_end())))
        })
        .collect()
}

fn one_shape(i: usize, o: &ObstacleSpec) -> Result<()> {
    let n = [o.circle.is_some(), o.polygon.is_some(), o.ball.is_some()]
        .iter()
        .filter(|&&b| b)
        .count();
    if n != 1 {
        return Err(invalid(format!(
            "obstacles[{i}] must have exactly one of: circle, polygon, ball (has {n})"
        )));
    }
    Ok(())
}

/// The discs and polygons of a plane's `[[obstacles]]`, for a disc robot of
/// `robot_radius`.
pub(crate) fn plane_world(tables: &[toml::Table], robot_radius: f64) -> Result<PlaneObstacles> {
    let obstacles: Vec<ObstacleSpec> = obstacle_tables(tables)?;
    let mut world = PlaneObstacles {
        robot_radius,
        ..Default::default()
    };
    let mut polygons = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        one_shape(i, o)?;
        if let Some(c) = o.circle {
            check_finite(i, &c.center)?;
            positive(&format!("obstacles[{i}].circle.radius"), c.radius)?;
            world.circles.push(c);
        } else if let Some(p) = &o.polygon {
            polygons.push(Polygon::new(p.clone()).map_err(|e| match e {
                Error::InvalidProblem { message } => invalid(format!("obstacles[{i}]: {message}")),
                other => other,
            })?);
        } else {
            return Err(invalid(format!(
                "obstacles[{i}]: a ball is a surface obstacle; the plane takes circle or polygon"
            )));
        }
    }
    world.polygons = polygons;
    Ok(world)
}

/// The balls of a surface's `[[obstacles]]`, for a ball robot of `robot_radius`.
pub(crate) fn surface_world<S: StateSpace>(
    tables: &[toml::Table],
    robot_radius: f64,
    space: S,
) -> Result<SurfaceObstacles<S>> {
    let obstacles: Vec<ObstacleSpec> = obstacle_tables(tables)?;
    let mut balls = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        one_shape(i, o)?;
        let Some(b) = o.ball else {
            return Err(invalid(format!(
                "obstacles[{i}]: a {} takes ball obstacles only",
                space.kind()
            )));
        };
        check_finite(i, &b.center)?;
        positive(&format!("obstacles[{i}].ball.radius"), b.radius)?;
        balls.push(b);
    }
    Ok(SurfaceObstacles {
        space,
        balls,
        robot_radius,
    })
}

/// An error unless the centre `c` of obstacle `i` is finite.
pub(crate) fn check_finite(i: usize, c: &[f64]) -> Result<()> {
    if c.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(invalid(format!(
            "obstacles[{i}] has a non-finite centre {c:?}"
        )))
    }
}
