//! End-to-end tests of `evobiped ctl`: the edits `scripts/tune_reference.sh` makes between its
//! stages reproduce the committed stage files byte for byte (they were made with `sed` before
//! `ctl` existed), a link is written through, and a bad edit (a bad key, type or value) is an
//! error naming the file that writes nothing.

use crate::common::{configs, evobiped, scratch, stderr};

fn stage(name: &str) -> String {
    configs()
        .join("reference-tuning")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

/// `evobiped ctl ARGS... --out OUT`; OUT's text.
fn edit(args: &[&str], out: &std::path::Path) -> String {
    let mut all = vec!["ctl"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = evobiped(&all);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn the_reference_scripts_edits_reproduce_the_committed_stage_files() {
    let dir = scratch("ctl-stages");
    let read = |name: &str| std::fs::read_to_string(stage(name)).unwrap();
    let out = dir.join("out.ctl");
    let cases: [(&[&str], &str, &str); 4] = [
        (
            &["set", "initial.forward_speed", "1.2"],
            "planar3.ctl",
            "planar3-slow-start.ctl",
        ),
        (
            &["rotate", "--to", "world"],
            "planar4.ctl",
            "planar4-world.ctl",
        ),
        (&["rotate", "--to", "heading"], "3d1-world.ctl", "3d1.ctl"),
        (
            &["switch-on", "--terms", "r1z,dr1z", "--value", "1e-06"],
            "3d5.ctl",
            "3d5-heading-on.ctl",
        ),
    ];
    for (args, from, expected) in cases {
        let mut a = vec![args[0]];
        let from = stage(from);
        a.push(&from);
        a.extend_from_slice(&args[1..]);
        assert_eq!(edit(&a, &out), read(expected), "ctl {args:?} on {from}");
    }
}

#[test]
fn ctl_writes_through_a_link_and_refuses_bad_edits() {
    let dir = scratch("ctl-bad");
    let file = dir.join("real.ctl");
    std::fs::copy(stage("planar3.ctl"), &file).unwrap();
    let before = std::fs::read_to_string(&file).unwrap();
    #[cfg(unix)]
    {
        let link = dir.join("link.ctl");
        std::os::unix::fs::symlink("real.ctl", &link).unwrap();
        let o = evobiped(&["ctl", "set", link.to_str().unwrap(), "walk.seconds", "5.0"]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        let after = std::fs::read_to_string(&file).unwrap();
        // One line more, in the file's own [walk] table (planar3.ctl has one, at the end).
        let walk = before
            .rfind("[walk]\n")
            .expect("planar3.ctl has a [walk] table");
        assert!(
            after.starts_with(&before) && after[walk..].ends_with("seconds = 5.0\n"),
            "{after}"
        );
        assert_eq!(after.lines().count(), before.lines().count() + 1);
        std::fs::copy(stage("planar3.ctl"), &file).unwrap();
    }
    for (key, value, needle) in [
        ("initial.sideways", "1.0", "sideways"),
        ("walk.seconds", "\"long\"", "invalid type"),
        ("initial.forward_speed", "x y", "not a TOML value"),
        // Right key and type, a value `simulate` would refuse: refused by the edit too.
        (
            "walk.fall.max_trunk_tilt",
            "0",
            "max_trunk_tilt: must be positive",
        ),
        (
            "initial.alternate",
            "2.0",
            "initial.alternate: must be in 0-1",
        ),
    ] {
        let o = evobiped(&["ctl", "set", file.to_str().unwrap(), key, value]);
        let err = stderr(&o);
        assert!(
            !o.status.success() && err.contains("real.ctl") && err.contains(needle),
            "{err}"
        );
        assert_eq!(
            std::fs::read_to_string(&file).unwrap(),
            before,
            "nothing written"
        );
    }
}
