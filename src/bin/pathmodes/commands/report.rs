//! Printing a result as a table.

use pathmodes::ModeSet;
use pathmodes::modes::CollisionCheck;

/// Which collision models searched and certified, and what certification did, e.g.
/// `searched on spheres, certified on convex-parts: 1 repaired, 0 dropped`.
pub fn collision_note(c: &CollisionCheck) -> String {
    match &c.certified {
        None => format!("searched on {}, not certified", c.searched),
        Some(model) => format!(
            "searched on {}, certified on {model}: {} repaired, {} dropped{}{}",
            c.searched,
            c.repaired,
            c.dropped,
            if c.merged > 0 {
                format!(", {} merged", c.merged)
            } else {
                String::new()
            },
            if c.replanned > 0 {
                format!(", {} planned on {model}", c.replanned)
            } else {
                String::new()
            }
        ),
    }
}

/// The modes as a table, and a summary line.
pub fn print_mode_table(set: &ModeSet) {
    println!(
        "{:>4}  {:>10}  {:>7}  {:>9}  class",
        "mode", "cost", "states", "converged"
    );
    for (i, m) in set.modes.iter().enumerate() {
        println!(
            "{:>4}  {:>10.4}  {:>7}  {:>9}  {}",
            i,
            m.cost,
            m.states.len(),
            if m.converged { "yes" } else { "no" },
            m.class.as_deref().unwrap_or("-")
        );
    }
    let converged = set.modes.iter().filter(|m| m.converged).count();
    println!(
        "{}: {} modes ({} converged) on the {} in {:.3} s; roadmap {} vertices, {} edges; stopped: {}{}",
        set.problem,
        set.modes.len(),
        converged,
        set.space,
        set.time_s,
        set.roadmap.vertices,
        set.roadmap.edges,
        set.termination,
        set.collision
            .as_ref()
            .map_or_else(String::new, |c| format!("; {}", collision_note(c)))
    );
    if let Some(c) = &set.classes {
        let shared: Vec<String> = c.shared.iter().map(|[i, j]| format!("{i}={j}")).collect();
        println!(
            "classes: {} distinct among {} labelled modes; shared: {}",
            c.distinct,
            set.modes.len() - c.unlabelled,
            if shared.is_empty() {
                "none".to_string()
            } else {
                shared.join(", ")
            }
        );
    }
}
