//! Records the git commit the binaries are built from (`EVOBIPED_GIT_COMMIT`, written into a
//! run's `run.json`); nothing when not built from a git checkout or without git.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (!s.is_empty()).then_some(s)
}

fn main() {
    println!("cargo:rerun-if-env-changed=EVOBIPED_GIT_COMMIT");
    if let Some(commit) = git(&["rev-parse", "HEAD"]) {
        println!("cargo:rustc-env=EVOBIPED_GIT_COMMIT={commit}");
        // Rebuild when HEAD moves (a commit, a checkout): HEAD itself and the branch it names.
        for rel in ["HEAD".to_string()]
            .into_iter()
            .chain(git(&["symbolic-ref", "-q", "HEAD"]))
        {
            if let Some(p) = git(&["rev-parse", "--git-path", &rel]) {
                println!("cargo:rerun-if-changed={p}");
            }
        }
        if let Some(p) = git(&["rev-parse", "--git-path", "packed-refs"]) {
            println!("cargo:rerun-if-changed={p}");
        }
    } else {
        println!("cargo:rerun-if-changed=build.rs");
    }
}
