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

#[test]
fn architecture_names_every_workspace_crate() {
    let arch = read("ARCHITECTURE.md");
    for krate in ["gp-core", "biped-sim", "evobiped"] {
        assert!(
            arch.contains(krate),
            "ARCHITECTURE.md does not mention {krate}"
        );
    }
    let changelog = read("CHANGELOG.md");
    assert!(changelog.contains("## "), "CHANGELOG.md has no sections");
}
