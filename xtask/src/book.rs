//! The book (book/): mdBook, pinned and installed into the tools' cache when missing, builds it into
//! target/book; then every internal link of the built pages must reach a file, and its `#fragment` an id there.

use crate::{root, run, target_dir};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The mdBook release the book is built with.
const MDBOOK_VERSION: &str = "0.5.4";

/// The mdBook program in the tools' cache, installed with cargo (`--locked`, without its server and watcher)
/// the first time.
fn mdbook(cargo: &str) -> Result<PathBuf, String> {
    let prefix = crate::tools::cache().join(format!("mdbook-{MDBOOK_VERSION}"));
    let program = prefix.join("bin/mdbook");
    if !program.exists() {
        eprintln!("xtask: installing mdBook {MDBOOK_VERSION} into {}", prefix.display());
        run(Command::new(cargo)
            .args(["install", "mdbook", "--quiet", "--locked", "--no-default-features", "--features", "search"])
            .args(["--version", MDBOOK_VERSION, "--root"])
            .arg(&prefix))?;
    }
    Ok(program)
}

/// Builds the book into target/book and fails on a broken internal link.
pub fn build(cargo: &str) -> Result<(), String> {
    let out = target_dir().join("book");
    run(Command::new(mdbook(cargo)?).arg("build").arg(root().join("book")).arg("--dest-dir").arg(&out))?;
    let broken = broken_links(&out)?;
    if broken.is_empty() {
        return Ok(());
    }
    Err(format!("the book has {} broken links:\n  {}", broken.len(), broken.join("\n  ")))
}

/// Every `.html` file under `dir`.
fn pages(dir: &Path, found: &mut Vec<PathBuf>) -> Result<(), String> {
    for entry in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.is_dir() {
            pages(&path, found)?;
        } else if path.extension().is_some_and(|e| e == "html") {
            found.push(path);
        }
    }
    Ok(())
}

/// The values of every `attribute="..."` in `html`.
fn attribute_values<'a>(html: &'a str, attribute: &str) -> Vec<&'a str> {
    let needle = format!(" {attribute}=\"");
    let mut values = Vec::new();
    let mut rest = html;
    while let Some(at) = rest.find(&needle) {
        rest = &rest[at + needle.len()..];
        let end = rest.find('"').unwrap_or(rest.len());
        values.push(&rest[..end]);
        rest = &rest[end..];
    }
    values
}

/// True for a link that leaves the book (another site, mail) and is not checked here.
fn is_external(link: &str) -> bool {
    link.contains("://") || link.starts_with("mailto:") || link.starts_with("javascript:")
}

/// The links of the built book under `dir` that reach no file, or no id in it, as `page: link`.
fn broken_links(dir: &Path) -> Result<Vec<String>, String> {
    let mut files = Vec::new();
    pages(dir, &mut files)?;
    let mut ids: BTreeMap<PathBuf, BTreeSet<String>> = BTreeMap::new();
    let mut texts = BTreeMap::new();
    for file in &files {
        let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
        ids.insert(file.clone(), attribute_values(&text, "id").into_iter().map(str::to_string).collect());
        texts.insert(file.clone(), text);
    }
    let mut broken = Vec::new();
    for (file, text) in &texts {
        for link in attribute_values(text, "href").into_iter().chain(attribute_values(text, "src")) {
            if is_external(link) {
                continue;
            }
            let (path, fragment) = link.split_once('#').unwrap_or((link, ""));
            let target = if path.is_empty() { file.clone() } else { file.parent().unwrap_or(dir).join(path) };
            let target = normalise(&target);
            let reached = if fragment.is_empty() {
                target.exists()
            } else {
                ids.get(&target).is_some_and(|set| set.contains(fragment))
            };
            if !reached {
                let page = file.strip_prefix(dir).unwrap_or(file);
                broken.push(format!("{}: {link}", page.display()));
            }
        }
    }
    Ok(broken)
}

/// `path` with its `.` and `..` parts resolved, so that it matches the listed files.
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A link to a missing page and one to a missing id are caught; good links, external ones and an
    /// anchor on the same page are not.
    #[test]
    fn broken_links_are_found() {
        let dir = std::env::temp_dir().join(format!("xtask-book-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("part")).unwrap();
        let index = "<a href=\"part/a.html#here\">a</a> <a href=\"https://example.org/x\">x</a> \
                     <a href=\"#top\">top</a> <h1 id=\"top\">T</h1> <a href=\"missing.html\">m</a>";
        std::fs::write(dir.join("index.html"), index).unwrap();
        std::fs::write(dir.join("part/a.html"), "<h2 id=\"here\">h</h2> <a href=\"../index.html#nowhere\">n</a>")
            .unwrap();
        let broken = broken_links(&dir).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(broken, vec!["index.html: missing.html".to_string(), "part/a.html: ../index.html#nowhere".into()]);
    }
}
