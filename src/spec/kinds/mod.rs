//! The space kinds problem files can name: their registry
//! ([`for_each_space_kind!`](crate::for_each_space_kind), one line per kind, which also
//! declares the kind's module) and one file per kind, each with the kind's spec and its
//! [`SpaceKind`](super::SpaceKind) implementation; beside them, the pieces the kinds'
//! builds share.
//!
//! A new kind is one new file here (its spec, its `SpaceKind` implementation and, for a
//! new space, the space itself) and one line in the registry. `cargo fmt` does not
//! expand the registry, so it does not reach the kinds' files: format them with
//! `rustfmt --edition 2024 src/spec/kinds/*.rs` (CI checks them so).

mod finish;
mod obstacle_worlds;
mod rigid;
mod values;

pub(crate) use rigid::rigid_obstacles;

/// The registry of space kinds: one line per kind, `Variant(module::Space) = "name"`, in
/// the order [`SPACE_KINDS`](crate::spec::SPACE_KINDS) lists them. `module` is the kind's
/// file in `spec/kinds` (declared by its line here), `Space` the space type it names,
/// which implements [`SpaceKind`](crate::spec::SpaceKind); `Variant` names the kind in
/// [`SpaceSpec`](crate::spec::SpaceSpec) and [`AnyProblem`](crate::io::AnyProblem), and
/// `"name"` is how problem files write it.
///
/// `for_each_space_kind!(callback!(args))` expands to `callback! { [args] Plane(plane::Plane)
/// = "plane", … }`: every list of kinds in the crate (the enums, the kind table, the
/// dispatch of reading, writing and building, [`with_problem!`](crate::with_problem)) is
/// such a callback, so none of them is written out by hand.
#[doc(hidden)]
#[macro_export]
macro_rules! for_each_space_kind {
    ($($callback:ident)::+ ! ( $($args:tt)* )) => {
        $($callback)::+! { [$($args)*]
            Plane(plane::Plane) = "plane",
            Sphere(sphere::Sphere) = "sphere",
            Torus(torus::Torus) = "torus",
            Mobius(mobius::Mobius) = "mobius",
            Klein(klein::Klein) = "klein",
            Se2(se2::Se2) = "se2",
            Se3(se3::Se3) = "se3",
            R3(r3::R3) = "r3",
            Arm(arm::Arm) = "arm",
        }
    };
}

/// The kinds' modules, one per registry line.
macro_rules! kind_modules {
    ([] $($variant:ident($module:ident::$space:ident) = $name:literal),* $(,)?) => {
        $(pub(crate) mod $module;)*
    };
}

crate::for_each_space_kind!(kind_modules!());

#[cfg(test)]
mod tests {
    use crate::spec::SpaceSpec;

    /// Each registry line's name is the kind its space reports
    /// ([`StateSpace::kind`](crate::space::StateSpace::kind)), for every world of the
    /// repository, and no two lines share a name.
    #[test]
    fn registry_names_are_the_spaces_kinds() {
        for entry in std::fs::read_dir("worlds").expect("the worlds folder") {
            let path = entry.expect("a readable entry").path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let loaded = crate::io::load_problem(&path).expect("the world loads");
            let spec = loaded
                .scene
                .space
                .expect("a problem file's scene has its space");
            assert_eq!(loaded.problem.kind(), spec.kind(), "{}", path.display());
        }
        let mut names: Vec<&str> = SpaceSpec::KINDS.iter().map(|k| k.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SpaceSpec::KINDS.len());
    }
}
