//! No import circles in `src/`: the modules of the library (each top-level module of
//! `src/` one node, and each file inside `src/io` a node of its own) import each other
//! along a graph without cycles, so that every module can be read, tested and changed
//! with only what is below it in mind.
//!
//! The graph is read from the source text: every `crate::…` and `super::…` path outside
//! comments and `#[cfg(test)]` items (in `use` lines, grouped or not, and inline),
//! followed through the `pub use` re-exports of the modules' index files to the module
//! that defines the item.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module path below the crate root, e.g. `["io", "mcap", "writer"]`.
type ModPath = Vec<String>;

/// The source files of the library (not `src/bin`), by module path.
fn library_files(src: &Path) -> BTreeMap<ModPath, PathBuf> {
    fn walk(dir: &Path, prefix: &[String], out: &mut BTreeMap<ModPath, PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.expect("readable entry").path())
            .collect();
        entries.sort();
        for path in entries {
            let Some(name) = path.file_name().and_then(|n| n.to_str()).map(String::from) else {
                continue;
            };
            if path.is_dir() {
                if prefix.is_empty() && name == "bin" {
                    continue;
                }
                let mut next = prefix.to_vec();
                next.push(name);
                walk(&path, &next, out);
            } else if let Some(stem) = name.strip_suffix(".rs") {
                let mut module = prefix.to_vec();
                if !(stem == "mod" || (prefix.is_empty() && stem == "lib")) {
                    module.push(stem.to_string());
                }
                if prefix.is_empty() && stem == "main" {
                    continue;
                }
                out.insert(module, path);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, &[], &mut out);
    out
}

/// The text of a file without comments, string contents and `#[cfg(test)]` items.
fn code_of(text: &str) -> String {
    // Drop comments and the contents of string and char literals (which may hold `//`,
    // `{` or `crate::` as text).
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i + 1 < chars.len() && !(chars[i] == '*' && chars[i + 1] == '/') {
                i += 1;
            }
            i += 2;
        } else if c == '"' {
            out.push('"');
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            out.push('"');
            i += 1;
        } else if c == 'r' && next == Some('#') && chars.get(i + 2) == Some(&'"') {
            // r#"…"# (the raw strings of doc tests and fixtures).
            i += 3;
            while i + 1 < chars.len() && !(chars[i] == '"' && chars[i + 1] == '#') {
                i += 1;
            }
            out.push_str("\"\"");
            i += 2;
        } else if c == '\'' && chars.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
        } else if c == '\'' && next == Some('\\') {
            // An escaped char literal: skip the quote, the backslash and the escaped
            // character (itself perhaps a quote), then up to the closing quote.
            i += 3;
            while i < chars.len() && chars[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else {
            out.push(c);
            i += 1;
        }
    }
    strip_test_items(&out)
}

/// `code` without the items marked `#[cfg(test)]` (test modules may import anything).
fn strip_test_items(code: &str) -> String {
    let mut out = String::with_capacity(code.len());
    let mut rest = code;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let item = &rest[at..];
        // The item ends at its `;` (a `mod x;` or a `use`) or its closing brace.
        let mut depth = 0usize;
        let mut end = item.len();
        for (k, ch) in item.char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        end = k + 1;
                        break;
                    }
                }
                ';' if depth == 0 => {
                    end = k + 1;
                    break;
                }
                _ => {}
            }
        }
        rest = &item[end..];
    }
    out.push_str(rest);
    out
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The paths of a path tree starting at `s` (after `crate::` or `super::`): `a::b`,
/// `a::{b, c::{d, e}}`, `a::*`; each as its segments (a group's `self` is its prefix).
fn path_tree(s: &str) -> (Vec<Vec<String>>, usize) {
    let mut paths = Vec::new();
    let mut prefix: Vec<String> = Vec::new();
    let bytes: Vec<char> = s.chars().collect();
    let mut i = 0;
    loop {
        while i < bytes.len() && bytes[i].is_whitespace() {
            i += 1;
        }
        if i < bytes.len() && bytes[i] == '{' {
            i += 1;
            loop {
                let rest: String = bytes[i..].iter().collect();
                let (sub, used) = path_tree(&rest);
                for p in sub {
                    let mut full = prefix.clone();
                    full.extend(p.into_iter().filter(|seg| seg != "self"));
                    paths.push(full);
                }
                i += used;
                while i < bytes.len() && bytes[i].is_whitespace() {
                    i += 1;
                }
                match bytes.get(i) {
                    Some(',') => i += 1,
                    _ => break,
                }
                while i < bytes.len() && bytes[i].is_whitespace() {
                    i += 1;
                }
                if bytes.get(i) == Some(&'}') {
                    break;
                }
            }
            if bytes.get(i) == Some(&'}') {
                i += 1;
            }
            return (paths, i);
        }
        let start = i;
        while i < bytes.len() && (is_ident(bytes[i]) || bytes[i] == '*') {
            i += 1;
        }
        if i > start {
            prefix.push(bytes[start..i].iter().collect());
        }
        if bytes.get(i) == Some(&':') && bytes.get(i + 1) == Some(&':') {
            i += 2;
        } else {
            paths.push(prefix);
            return (paths, i);
        }
    }
}

/// Every `crate::…` / `super::…` path in `code`, as an absolute module path of the
/// crate (`super` resolved against `module`, the path of the file's module).
fn paths_in(code: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    for (root, base) in [("crate::", Vec::new()), ("super::", parent(module))] {
        let mut from = 0;
        while let Some(k) = code[from..].find(root) {
            let at = from + k;
            from = at + root.len();
            let before = code[..at].chars().next_back();
            if before.is_some_and(|c| is_ident(c) || c == '$' || c == ':') {
                continue;
            }
            let (tree, _) = path_tree(&code[from..]);
            for p in tree {
                let mut full = base.clone();
                full.extend(p);
                found.push(full);
            }
        }
    }
    found
}

fn parent(module: &[String]) -> Vec<String> {
    module[..module.len().saturating_sub(1)].to_vec()
}

/// The graph's node of a module: its top-level module, or under `io` the module itself.
fn node_of(module: &[String]) -> Option<String> {
    match module.first().map(String::as_str) {
        None => None,
        Some("io") => Some(module.join("::")),
        Some(top) => Some(top.to_string()),
    }
}

struct Crate {
    modules: BTreeSet<ModPath>,
    /// Per module: the items it re-exports (`pub use`), to the path they come from.
    reexports: BTreeMap<ModPath, BTreeMap<String, Vec<String>>>,
}

impl Crate {
    /// The module that defines what `path` names: modules are followed as deep as they
    /// go, re-exported items to where they come from.
    fn resolve(&self, path: &[String], depth: usize) -> ModPath {
        let mut module: ModPath = Vec::new();
        for (i, seg) in path.iter().enumerate() {
            let mut next = module.clone();
            next.push(seg.clone());
            if self.modules.contains(&next) {
                module = next;
                continue;
            }
            if depth < 16
                && let Some(target) = self.reexports.get(&module).and_then(|r| r.get(seg))
            {
                let mut full = target.clone();
                full.extend(path[i + 1..].iter().cloned());
                return self.resolve(&full, depth + 1);
            }
            break;
        }
        module
    }
}

fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let files = library_files(src);
    let code: BTreeMap<ModPath, String> = files
        .iter()
        .map(|(m, path)| {
            let text =
                std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            (m.clone(), code_of(&text))
        })
        .collect();
    let modules: BTreeSet<ModPath> = files.keys().cloned().collect();
    let mut reexports: BTreeMap<ModPath, BTreeMap<String, Vec<String>>> = BTreeMap::new();
    for (module, text) in &code {
        for statement in text.split(';') {
            let s = statement.trim_start();
            let Some(rest) = ["pub use ", "pub(crate) use ", "pub(super) use "]
                .iter()
                .find_map(|p| s.strip_prefix(p))
            else {
                continue;
            };
            let (root, rest) = if let Some(r) = rest.strip_prefix("crate::") {
                (Vec::new(), r)
            } else if let Some(r) = rest.strip_prefix("super::") {
                (parent(module), r)
            } else {
                (module.clone(), rest.strip_prefix("self::").unwrap_or(rest))
            };
            for p in path_tree(rest).0 {
                let Some(name) = p.last().cloned() else {
                    continue;
                };
                let mut full = root.clone();
                full.extend(p);
                reexports
                    .entry(module.clone())
                    .or_default()
                    .insert(name, full);
            }
        }
    }
    let krate = Crate { modules, reexports };
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (module, text) in &code {
        let Some(from) = node_of(module) else {
            continue;
        };
        let edges = graph.entry(from.clone()).or_default();
        for path in paths_in(text, module) {
            if let Some(to) = node_of(&krate.resolve(&path, 0))
                && to != from
            {
                edges.insert(to);
            }
        }
    }
    graph
}

/// One cycle of `graph`, as the nodes along it (the first repeated at the end).
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(node.to_string(), 1);
        stack.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            match state.get(next.as_str()).copied().unwrap_or(0) {
                1 => {
                    let start = stack.iter().position(|n| n == next).unwrap_or(0);
                    let mut cycle = stack[start..].to_vec();
                    cycle.push(next.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(next, graph, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(node.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for node in graph.keys() {
        if state.get(node).copied().unwrap_or(0) == 0
            && let Some(c) = visit(node, graph, &mut state, &mut Vec::new())
        {
            return Some(c);
        }
    }
    None
}

#[test]
fn no_import_cycles_in_src() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = module_graph(&src);
    assert!(
        graph.contains_key("modes") && graph.keys().any(|k| k.starts_with("io::")),
        "the graph misses modules: {graph:?}"
    );
    let listing: Vec<String> = graph
        .iter()
        .map(|(k, v)| {
            format!(
                "{k} -> {}",
                v.iter().cloned().collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    if let Some(cycle) = find_cycle(&graph) {
        panic!(
            "import cycle in src/: {}\n\nthe module graph:\n{}",
            cycle.join(" -> "),
            listing.join("\n")
        );
    }
}

#[test]
fn the_check_sees_a_cycle() {
    let graph: BTreeMap<String, BTreeSet<String>> = [
        ("a", vec!["b"]),
        ("b", vec!["c"]),
        ("c", vec!["a"]),
        ("d", vec!["a"]),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.into_iter().map(String::from).collect()))
    .collect();
    let cycle = find_cycle(&graph).expect("a cycle");
    assert_eq!(cycle.first(), cycle.last());
    assert_eq!(cycle.len(), 4);
}

#[test]
fn paths_are_read_from_grouped_uses() {
    let module: Vec<String> = vec!["io".into(), "mcap".into(), "writer".into()];
    let code = code_of(
        "use crate::{a::{B, c::D}, e};\nuse super::foxglove::X; // crate::z\nlet s = \"crate::q\";\n\
         #[cfg(test)]\nmod tests { use crate::t::T; }\nfn f() { crate::g::h(); $crate::m::n }",
    );
    let paths: Vec<String> = paths_in(&code, &module)
        .iter()
        .map(|p| p.join("::"))
        .collect();
    assert_eq!(
        paths,
        ["a::B", "a::c::D", "e", "g::h", "io::mcap::foxglove::X"],
        "{code}"
    );
}
