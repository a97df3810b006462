//! `pipeline!`: declares the simplifier's passes, in the order they run, in one list.
//!
//! Each entry is one line, `mod file: Type,` for a pass in its own file (the module is
//! declared, its public items re-exported) or `field: Type,` to run a pass of an already
//! declared file once more. The list becomes `passes::Pipeline`: one
//! public field of options per entry, named after the file (or `field`), its `Default`
//! the passes' defaults, and `run`, which runs the passes in the list's order. Doc comments
//! on an entry go to its field.

/// Declares the passes and the `Pipeline` of their options (see the module documentation).
macro_rules! pipeline {
    (@collect [$($done:tt)*] $(#[$doc:meta])* mod $module:ident: $ty:ident, $($rest:tt)*) => {
        mod $module;
        pub use $module::*;
        $crate::optimize::pipeline::pipeline!(
            @collect [$($done)* [$(#[$doc])*] $module $ty,] $($rest)*
        );
    };
    (@collect [$($done:tt)*] $(#[$doc:meta])* $field:ident: $ty:ident, $($rest:tt)*) => {
        $crate::optimize::pipeline::pipeline!(
            @collect [$($done)* [$(#[$doc])*] $field $ty,] $($rest)*
        );
    };
    (@collect [$([$(#[$doc:meta])*] $field:ident $ty:ident,)*]) => {
        /// The simplifier's passes, in the order they run, each with its options.
        #[derive(Clone, Debug, Default, PartialEq)]
        pub struct Pipeline {
            $(
                #[doc = concat!("The [`", stringify!($ty), "`] pass.")]
                $(#[$doc])*
                pub $field: $ty,
            )*
        }

        impl Pipeline {
            /// Run every pass once, in order; returns the number of edits made.
            pub fn run<S: $crate::space::StateSpace>(
                &self,
                cx: &mut $crate::optimize::PassContext<'_, S>,
                path: &mut $crate::problem::Path<S>,
            ) -> usize {
                let mut edits = 0;
                $(edits += $crate::optimize::Pass::run(&self.$field, cx, path);)*
                edits
            }
        }
    };
    (@collect $($bad:tt)*) => {
        compile_error!("pipeline!: each entry is `mod file: Type,` or `field: Type,`");
    };
    ($($entries:tt)*) => {
        $crate::optimize::pipeline::pipeline!(@collect [] $($entries)*);
    };
}

pub(crate) use pipeline;
