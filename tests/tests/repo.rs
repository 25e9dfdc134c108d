//! The repository's own promises: CI runs exactly the README's test command, and the documents
//! the brief requires are present and name the crates they describe.

use evobiped_tests::workspace_root;

fn read(rel: &str) -> String {
    let path = workspace_root().join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn ci_runs_exactly_the_readme_test_command() {
    let ci = read(".ci/run");
    let last = ci
        .lines()
        .map(str::trim)
        .rfind(|l| !l.is_empty() && !l.starts_with('#'))
        .expect(".ci/run has a command");
    let readme = read("README.md");
    assert!(
        readme.contains(&format!("```sh\n{last}\n```")),
        "README.md must show the test command `{last}` in a sh block of its own"
    );
}

/// The workspace members, from the root Cargo.toml.
fn members() -> Vec<String> {
    let root: toml::Table = read("Cargo.toml").parse().expect("Cargo.toml parses");
    root["workspace"]["members"]
        .as_array()
        .expect("workspace.members")
        .iter()
        .map(|m| m.as_str().expect("a path").to_string())
        .collect()
}

/// ARCHITECTURE.md's code map section of `crates/NAME` (up to the next `### `).
fn section<'a>(arch: &'a str, dir: &str) -> Option<&'a str> {
    let start = arch.find(&format!("### `{dir}`"))?;
    let rest = &arch[start + 4..];
    Some(&rest[..rest.find("\n### ").unwrap_or(rest.len())])
}

/// Every workspace crate has its code map section in ARCHITECTURE.md, naming its crate name and
/// every source file and module folder under its `src/` (issue 11 item 7: the document cannot
/// silently fall behind the tree); the `tests` crate is described under "Elsewhere".
#[test]
fn architecture_names_every_workspace_crate() {
    let arch = read("ARCHITECTURE.md");
    let mut missing = Vec::new();
    for member in members() {
        if member == "tests" {
            assert!(
                arch.contains("- `tests/` (crate `evobiped-tests`)"),
                "ARCHITECTURE.md: the tests crate"
            );
            continue;
        }
        let Some(text) = section(&arch, &member) else {
            missing.push(format!("no section ### `{member}`"));
            continue;
        };
        let manifest: toml::Table = read(&format!("{member}/Cargo.toml")).parse().unwrap();
        let name = manifest["package"]["name"].as_str().unwrap().to_string();
        if !arch.contains(&format!("`{name}`")) && !text.contains(&name) {
            missing.push(format!("{member}: the crate name `{name}`"));
        }
        let src = workspace_root().join(&member).join("src");
        for entry in std::fs::read_dir(&src).unwrap().flatten() {
            let file = entry.file_name().to_string_lossy().into_owned();
            let shown = if entry.path().is_dir() {
                format!("{file}/")
            } else {
                file.clone()
            };
            if !text.contains(&shown) {
                missing.push(format!("{member}: src/{shown}"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md's code map lacks: {missing:#?}"
    );
    let changelog = read("CHANGELOG.md");
    assert!(changelog.contains("## "), "CHANGELOG.md has no sections");
}

/// Every `.rs` file under `dir`, recursively.
fn rust_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// No code is compiled only without the `mpi` feature, so `scripts/test.sh`'s one clippy run
/// (with the feature) lints every line of the workspace.
#[test]
fn no_code_is_compiled_only_without_mpi() {
    let root = workspace_root();
    let mut files = Vec::new();
    for member in members() {
        rust_files(&root.join(member), &mut files);
    }
    assert!(files.len() > 50, "found only {} source files", files.len());
    // Compared with the whitespace taken out, so forms written without spaces or over lines
    // count too (the pattern is split so that this file does not match itself).
    let pattern = ["not(feature", "=\"mpi\")"].concat();
    let offenders: Vec<_> = files
        .iter()
        .filter(|f| {
            let text = std::fs::read_to_string(f).unwrap();
            let squeezed: String = text.chars().filter(|c| !c.is_whitespace()).collect();
            squeezed.contains(&pattern)
        })
        .map(|f| f.display().to_string())
        .collect();
    assert!(
        offenders.is_empty(),
        "code compiled only without MPI escapes scripts/test.sh's clippy run: {offenders:?}"
    );
}

/// No unit test lives in code compiled only with the `mpi` feature (`#[cfg(feature = "mpi")]`
/// modules: `dist::master`, `dist::worker`), so `scripts/test.sh` runs the library's unit tests
/// once, without the feature, and only `tests/mpi.rs` with it.
#[test]
fn no_unit_test_is_compiled_only_with_mpi() {
    let root = workspace_root();
    let gated = ["cfg(feature", "=\"mpi\")]pubmod"].concat();
    let dist = root.join("crates/evobiped/src/dist");
    let mod_rs: String = std::fs::read_to_string(dist.join("mod.rs"))
        .unwrap()
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect();
    // The MPI-only modules, as `mod.rs` declares them.
    let modules: Vec<&str> = mod_rs
        .split(&gated)
        .skip(1)
        .map(|rest| rest.split(';').next().unwrap())
        .collect();
    assert_eq!(
        modules,
        ["master", "worker"],
        "dist/mod.rs's MPI-only modules"
    );
    let test_attr = ["#[cfg(", "test)]"].concat();
    for m in modules {
        let mut files = Vec::new();
        let dir = dist.join(m);
        if dir.is_dir() {
            rust_files(&dir, &mut files);
        }
        files.push(dist.join(format!("{m}.rs")));
        for f in files.iter().filter(|f| f.exists()) {
            let text = std::fs::read_to_string(f).unwrap();
            assert!(
                !text.contains(&test_attr) && !text.contains("#[test]"),
                "{}: a unit test in an MPI-only module runs in no CI phase (scripts/test.sh runs \
                 the library's unit tests without the feature); move it or add `--lib` to the \
                 MPI phase",
                f.display()
            );
        }
    }
}
