//! [`AnyProblem`]: a typed problem for whichever space a description named; the enum and
//! the building of a problem file's problem are generated from the registry of kinds.

use crate::error::Result;
use crate::problem::{PlannerParams, Problem};
use crate::space::StateSpace;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceSpec, kinds};

/// [`AnyProblem`] and [`AnyProblem::build`], from the registry's list of kinds.
macro_rules! any_problem {
    ([] $($variant:ident($module:ident::$space:ident) = $name:literal),* $(,)?) => {
        /// A typed problem for whichever space the file named: one variant per space kind
        /// (`Plane`, `Sphere`, `Torus`, `Mobius`, `Klein`, `Se2`, `Se3`, `Arm` — an arm's
        /// paths are compared by where its end effector goes).
        pub enum AnyProblem {
            $(
                #[doc = concat!("In a `", $name, "` space.")]
                $variant(Problem<kinds::$module::$space>),
            )*
        }

        impl AnyProblem {
            /// The problem of `file`, whose `[space]` is `space` and whose robot has been
            /// checked against its kind's rule: the kind's
            /// [`build`](SpaceKind::build).
            pub(crate) fn build(
                space: &SpaceSpec,
                file: ProblemFile,
                cx: &mut BuildContext,
            ) -> Result<Self> {
                match space {
                    $(SpaceSpec::$variant(spec) => {
                        <kinds::$module::$space as SpaceKind>::build(spec, file, cx)
                            .map(AnyProblem::$variant)
                    })*
                }
            }
        }
    };
}

crate::for_each_space_kind!(any_problem!());

impl AnyProblem {
    /// The problem's parameters.
    pub fn params(&self) -> &PlannerParams {
        crate::with_problem!(self, p => &p.params)
    }

    /// The problem's parameters, to change them before a run.
    pub fn params_mut(&mut self) -> &mut PlannerParams {
        crate::with_problem!(self, p => &mut p.params)
    }

    /// M ([`Problem::max_failures`]: the file's value, or the space's default).
    pub fn max_failures(&self) -> u64 {
        crate::with_problem!(self, p => p.max_failures())
    }

    /// ε in absolute units ([`Problem::epsilon`]: the file's value, or the fraction of
    /// the world it resolves to).
    pub fn epsilon(&self) -> f64 {
        crate::with_problem!(self, p => p.epsilon())
    }

    /// The parameters with ε and ε_E resolved ([`Problem::resolved_params`]), as results
    /// record them.
    pub fn resolved_params(&self) -> PlannerParams {
        crate::with_problem!(self, p => p.resolved_params())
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
