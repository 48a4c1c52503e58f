//! The import graph of a crate's source files, read as text: which file names a
//! path into which other file (`use crate::…`, `use super::…`, or a path such as
//! `super::View` in the code), and the cycles in that graph.
//!
//! It reads what rustc would resolve, closely enough for a layout check: comments and
//! `#[cfg(test)]` modules are left out (a test may look anywhere), and a path is
//! charged to the deepest module file it reaches.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A crate's module files: module path (`["state", "world"]`) to its source text.
#[derive(Debug, Default)]
pub struct Crate {
    pub files: BTreeMap<Vec<String>, String>,
}

impl Crate {
    /// Reads every `.rs` file under `src` (a crate's `src/` folder), skipping `bin/`.
    ///
    /// # Errors
    /// A folder or file that cannot be read.
    pub fn read(src: &Path) -> std::io::Result<Self> {
        let mut files = BTreeMap::new();
        let mut stack = vec![src.to_path_buf()];
        while let Some(dir) = stack.pop() {
            for entry in std::fs::read_dir(&dir)? {
                let path = entry?.path();
                if path.is_dir() {
                    if path.file_name().is_some_and(|n| n != "bin") {
                        stack.push(path);
                    }
                } else if path.extension().is_some_and(|e| e == "rs") {
                    let module = module_path(src, &path);
                    files.insert(module, std::fs::read_to_string(&path)?);
                }
            }
        }
        Ok(Self { files })
    }

    /// The edges: each file's module path to the module files it names.
    #[must_use]
    pub fn edges(&self) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
        let mut edges = BTreeMap::new();
        for (module, text) in &self.files {
            let mut targets = BTreeSet::new();
            for path in paths(&code_of(text)) {
                if let Some(target) = self.resolve(module, &path)
                    && &target != module
                {
                    targets.insert(target);
                }
            }
            edges.insert(module.clone(), targets);
        }
        edges
    }

    /// The module file a path written in `from` lands in, if it is one of ours.
    fn resolve(&self, from: &[String], path: &[String]) -> Option<Vec<String>> {
        let (first, rest) = path.split_first()?;
        let mut base: Vec<String> = match first.as_str() {
            "crate" => Vec::new(),
            "self" => from.to_vec(),
            "super" => from[..from.len().checked_sub(1)?].to_vec(),
            _ => return None,
        };
        let mut rest = rest;
        // `super::super::x`
        while let Some((s, more)) = rest.split_first() {
            if s != "super" {
                break;
            }
            base.pop()?;
            rest = more;
        }
        let mut best = self.files.contains_key(&base).then(|| base.clone());
        for segment in rest {
            base.push(segment.clone());
            if self.files.contains_key(&base) {
                best = Some(base.clone());
            }
        }
        best
    }
}

/// The module path of a source file: `src/state/mod.rs` is `["state"]`, `src/lib.rs` is `[]`.
fn module_path(src: &Path, file: &Path) -> Vec<String> {
    let rel: PathBuf = file
        .strip_prefix(src)
        .map_or_else(|_| file.to_path_buf(), Path::to_path_buf);
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    if let Some(last) = parts.pop() {
        let stem = last.trim_end_matches(".rs");
        if !matches!(stem, "mod" | "lib" | "main") {
            parts.push(stem.to_owned());
        }
    }
    parts
}

/// The text with comments, string literals and `#[cfg(test)]` modules removed.
#[must_use]
pub fn code_of(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'/') => {
                for c in chars.by_ref() {
                    if c == '\n' {
                        out.push('\n');
                        break;
                    }
                }
            }
            '/' if chars.peek() == Some(&'*') => {
                let mut last = ' ';
                for c in chars.by_ref() {
                    if last == '*' && c == '/' {
                        break;
                    }
                    last = c;
                }
            }
            '"' => {
                let mut escaped = false;
                for c in chars.by_ref() {
                    if !escaped && c == '"' {
                        break;
                    }
                    escaped = !escaped && c == '\\';
                }
                out.push_str("\"\"");
            }
            _ => out.push(c),
        }
    }
    match out.find("#[cfg(test)]\nmod ") {
        Some(i) => out[..i].to_owned(),
        None => out,
    }
}

/// Every path starting at `crate`, `self` or `super` in code: `use` trees expanded
/// (`use crate::{a, b::c}` gives `crate::a` and `crate::b::c`) and paths in expressions.
#[must_use]
pub fn paths(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut rest = code;
    // The code without its `use` statements, for the paths written in it.
    let mut body = String::new();
    while let Some(i) = find_word(rest, "use") {
        body.push_str(&rest[..i]);
        let after = &rest[i + 3..];
        let end = after.find(';').unwrap_or(after.len());
        // `a as b` keeps `a`: mark the rename, then drop the whitespace.
        let words: Vec<&str> = after[..end].split_whitespace().collect();
        let tree = words.join(" ").replace(" as ", "@").replace(' ', "");
        expand(&tree, &[], &mut out);
        rest = &after[end..];
    }
    body.push_str(rest);
    // Paths written in the code itself, such as `super::View` or `crate::state::Tab`.
    let bytes: Vec<char> = body.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        let starts_word = i == 0
            || !(bytes[i - 1].is_alphanumeric() || bytes[i - 1] == '_' || bytes[i - 1] == ':');
        if starts_word {
            for head in ["crate::", "super::", "self::"] {
                let word: String = bytes[i..].iter().take(head.len()).collect();
                if word == head {
                    let mut j = i;
                    while j < bytes.len()
                        && (bytes[j].is_alphanumeric() || bytes[j] == '_' || bytes[j] == ':')
                    {
                        j += 1;
                    }
                    let path: String = bytes[i..j].iter().collect();
                    out.push(
                        path.split("::")
                            .filter(|s| !s.is_empty())
                            .map(str::to_owned)
                            .collect(),
                    );
                    i = j;
                    break;
                }
            }
        }
        i += 1;
    }
    out
}

fn find_word(text: &str, word: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(i) = text[from..].find(word) {
        let at = from + i;
        let before = text[..at].chars().next_back();
        let after = text[at + word.len()..].chars().next();
        let boundary = |c: Option<char>| c.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        if boundary(before) && after.is_some_and(char::is_whitespace) {
            return Some(at);
        }
        from = at + word.len();
    }
    None
}

/// Expands one `use` tree (whitespace removed, renames marked `@`) below `prefix`.
fn expand(tree: &str, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let tree = tree.trim_start_matches("::");
    let Some(open) = tree.find('{') else {
        let path = tree.split('@').next().unwrap_or(tree);
        let mut full = prefix.to_vec();
        full.extend(
            path.split("::")
                .filter(|s| !s.is_empty() && *s != "*")
                .map(str::to_owned),
        );
        out.push(full);
        return;
    };
    let mut full = prefix.to_vec();
    full.extend(
        tree[..open]
            .split("::")
            .filter(|s| !s.is_empty())
            .map(str::to_owned),
    );
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    let mut depth = 0;
    let mut start = 0;
    for (i, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                expand(&inner[start..i], &full, out);
                start = i + 1;
            }
            _ => {}
        }
    }
    if start < inner.len() {
        expand(&inner[start..], &full, out);
    }
}

/// The cycles of a graph, each as the files it runs through (strongly connected
/// components of more than one file).
#[must_use]
pub fn cycles(edges: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Vec<Vec<Vec<String>>> {
    // Tarjan's algorithm, iterative enough for a crate's few hundred files.
    struct Walk<'a> {
        edges: &'a BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        index: BTreeMap<&'a Vec<String>, usize>,
        low: BTreeMap<&'a Vec<String>, usize>,
        stack: Vec<&'a Vec<String>>,
        on_stack: BTreeSet<&'a Vec<String>>,
        next: usize,
        found: Vec<Vec<Vec<String>>>,
    }
    fn visit<'a>(w: &mut Walk<'a>, v: &'a Vec<String>) {
        w.index.insert(v, w.next);
        w.low.insert(v, w.next);
        w.next += 1;
        w.stack.push(v);
        w.on_stack.insert(v);
        if let Some(targets) = w.edges.get(v) {
            for t in targets {
                let Some((t, _)) = w.edges.get_key_value(t) else {
                    continue;
                };
                if !w.index.contains_key(t) {
                    visit(w, t);
                    let low = w.low[v].min(w.low[t]);
                    w.low.insert(v, low);
                } else if w.on_stack.contains(t) {
                    let low = w.low[v].min(w.index[t]);
                    w.low.insert(v, low);
                }
            }
        }
        if w.low[v] == w.index[v] {
            let mut component = Vec::new();
            while let Some(u) = w.stack.pop() {
                w.on_stack.remove(u);
                component.push(u.clone());
                if u == v {
                    break;
                }
            }
            if component.len() > 1 {
                component.sort();
                w.found.push(component);
            }
        }
    }
    let mut w = Walk {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        next: 0,
        found: Vec::new(),
    };
    for v in edges.keys() {
        if !w.index.contains_key(v) {
            visit(&mut w, v);
        }
    }
    w.found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn krate(files: &[(&str, &str)]) -> Crate {
        Crate {
            files: files
                .iter()
                .map(|(m, t)| {
                    let path = m
                        .split('/')
                        .filter(|s| !s.is_empty())
                        .map(str::to_owned)
                        .collect();
                    (path, (*t).to_owned())
                })
                .collect(),
        }
    }

    fn names(c: &[Vec<String>]) -> Vec<String> {
        c.iter().map(|m| m.join("/")).collect()
    }

    #[test]
    fn use_trees_and_inline_paths_are_read() {
        let code = code_of(
            "use crate::{a, b::{c, d as e}};\nuse super::*;\n// use crate::commented;\nfn f() { super::View::x(); let s = \"crate::in_a_string\"; }\n#[cfg(test)]\nmod tests { use crate::only_tests; }",
        );
        let p: Vec<String> = paths(&code).iter().map(|p| p.join("::")).collect();
        assert_eq!(
            p,
            [
                "crate::a",
                "crate::b::c",
                "crate::b::d",
                "super",
                "super::View::x"
            ]
        );
    }

    #[test]
    fn a_cycle_through_two_files_is_found_and_a_tree_has_none() {
        let tree = krate(&[
            ("", "mod a; mod b;"),
            ("a", "use crate::b::B;"),
            ("b", "pub struct B;"),
        ]);
        assert!(cycles(&tree.edges()).is_empty());
        let looped = krate(&[
            ("", "mod a; mod b;"),
            ("a", "use crate::b::B; pub struct A;"),
            ("b", "pub struct B; fn f(_: super::a::A) {}"),
        ]);
        let found = cycles(&looped.edges());
        assert_eq!(found.len(), 1);
        assert_eq!(names(&found[0]), ["a", "b"]);
    }

    #[test]
    fn a_parent_re_exporting_a_child_that_uses_it_is_a_cycle() {
        let looped = krate(&[
            (
                "state",
                "mod step; pub use self::step::Step; pub struct State;",
            ),
            ("state/step", "use super::State; pub struct Step;"),
        ]);
        assert_eq!(cycles(&looped.edges()).len(), 1);
    }
}
