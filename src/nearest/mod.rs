//! Nearest-neighbour search in a metric space, for planners whose cost would otherwise
//! be a scan of every state they hold.

mod gnat;

pub use gnat::Gnat;
