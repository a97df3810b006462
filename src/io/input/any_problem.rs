//! [`AnyProblem`]: a typed problem for whichever space a description named.

use crate::problem::{PlannerParams, Problem};
use crate::space::{Arm, Klein, Mobius, Plane, Se2, Se3, Sphere, StateSpace, Torus};

/// A typed problem for whichever space the file named.
pub enum AnyProblem {
    /// On the plane.
    Plane(Problem<Plane>),
    /// On the sphere.
    Sphere(Problem<Sphere>),
    /// On the torus.
    Torus(Problem<Torus>),
    /// On the Möbius strip.
    Mobius(Problem<Mobius>),
    /// On the Klein bottle.
    Klein(Problem<Klein>),
    /// A rigid body in the plane.
    Se2(Problem<Se2>),
    /// A rigid body in space.
    Se3(Problem<Se3>),
    /// A URDF arm (joint space of a planning group), its paths compared by where the end
    /// effector goes.
    Arm(Problem<Arm>),
}

impl AnyProblem {
    /// The problem's parameters.
    pub fn params(&self) -> &PlannerParams {
        crate::with_problem!(self, p => &p.params)
    }

    /// The problem's parameters, to change them before a run.
    pub fn params_mut(&mut self) -> &mut PlannerParams {
        crate::with_problem!(self, p => &mut p.params)
    }

    /// The problem's name.
    pub fn name(&self) -> &str {
        crate::with_problem!(self, p => &p.name)
    }

    /// The space kind.
    pub fn kind(&self) -> &'static str {
        crate::with_problem!(self, p => p.space.kind())
    }

    /// For arms, the names of the joints a state's coordinates are positions of.
    pub fn joint_names(&self) -> Option<Vec<String>> {
        match self {
            AnyProblem::Arm(p) => Some(p.space.joint_names()),
            _ => None,
        }
    }
}
