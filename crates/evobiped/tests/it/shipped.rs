//! Every shipped experiment config starts, and every README command that runs locally in under
//! half a minute works, in a quick variant (smaller population, shorter walks). The README's
//! cluster commands (`mpirun -np 64`, `sbatch`), `pip install` and the long scripts are left out;
//! the MPI tests cover the master and worker binaries.

use crate::common;
use crate::common::{evobiped, ok, scratch};
use std::path::{Path, PathBuf};

/// The repository's `configs/` folder.
fn configs() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs")
}

/// The repository root, as a string (commands below use paths relative to it, as the README
/// does).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The quick variant of an evolve command: one generation of 4 groups, 0.05 s walks.
const TINY: [&str; 6] = [
    "--set",
    "gp.population_size=4",
    "--set",
    "gp.generations=1",
    "--set",
    "walk.seconds=0.05",
];

/// One tiny generation of `evobiped evolve` on every `configs/*.toml`: the waist-only config
/// failed to start when its fixed networks used functions the GP does not breed (issue 12,
/// item 1), so a config that does not start must fail here, not in a user's hands.
#[test]
fn every_shipped_config_starts() {
    let dir = scratch("shipped_configs");
    let mut names: Vec<PathBuf> = std::fs::read_dir(configs())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 4, "configs/ holds {names:?}");
    for cfg in names {
        let stem = cfg.file_stem().unwrap().to_string_lossy().into_owned();
        let out = dir.join(&stem);
        let o = evobiped(
            &[
                &[
                    "evolve",
                    "--config",
                    cfg.to_str().unwrap(),
                    "--out",
                    out.to_str().unwrap(),
                ][..],
                &TINY,
            ]
            .concat(),
        );
        assert!(
            o.status.success(),
            "{stem}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(out.join("best.ctl").is_file(), "{stem}: no best.ctl");
        assert_eq!(
            std::fs::read_to_string(out.join("stats.jsonl"))
                .unwrap()
                .lines()
                .count(),
            2,
            "{stem}: generations 0 and 1"
        );
    }
}

/// The README's "Using it" commands, each in a quick variant, from the repository root.
#[test]
fn readme_commands_run() {
    let dir = scratch("readme_commands");
    let d = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let run = |args: &[&str]| {
        let o = std::process::Command::new(common::EVOBIPED)
            .args(args)
            .current_dir(root())
            .env("EVOBIPED_LOG", "warn")
            .output()
            .unwrap();
        ok(&o);
        o
    };
    let waist = d("waist3");
    run(&[
        &[
            "evolve",
            "--config",
            "configs/waist-only.toml",
            "--seed",
            "3",
            "--out",
            &waist,
        ][..],
        &TINY,
    ]
    .concat());
    run(&[
        &[
            "evolve",
            "--config",
            "configs/paper.toml",
            "--out",
            &d("paper"),
        ][..],
        &TINY,
    ]
    .concat());
    // --resume continues (here: nothing left to do, the generation limit is reached); with a
    // larger limit it goes on (the README's --generations / --max-evaluations).
    run(&["evolve", "--resume", &waist]);
    run(&[
        "evolve",
        "--resume",
        &waist,
        "--generations",
        "2",
        "--max-evaluations",
        "50000",
    ]);
    let stats = std::fs::read_to_string(dir.join("waist3").join("stats.jsonl")).unwrap();
    assert_eq!(stats.lines().count(), 3, "generations 0-2");
    let page = d("waist3.html");
    run(&["report", &waist, "--out", &page]);
    assert!(std::fs::read_to_string(&page)
        .unwrap()
        .contains("data-plot=\"fitness\""));
    let walk = d("walk.html");
    run(&[
        "simulate",
        "--controller",
        "configs/reference-3d.ctl",
        "--seconds",
        "0.5",
        "--html",
        &walk,
    ]);
    assert!(std::fs::read_to_string(&walk)
        .unwrap()
        .contains("id=\"walk-data\""));
    let svg = d("ref.svg");
    run(&[
        "simulate",
        "--controller",
        "configs/reference.ctl",
        "--body",
        "planar",
        "--seconds",
        "1",
        "--svg",
        &svg,
        // The README's pushed walk, in the same quick walk.
        "--push",
        "{ segment = \"pelvis\", direction = [1.0, 0.0, 0.0], magnitude_n = 50.0, duration_s = 0.1, start_s = 0.5 }",
    ]);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let o = run(&[
        "simulate",
        "--controller",
        &format!("{waist}/best.ctl"),
        "--body",
        "planar",
        "--seconds",
        "0.5",
        "--json",
    ]);
    let _: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    run(&[
        "simulate",
        "--controller",
        "configs/reference-3d.ctl",
        "--body",
        "3d",
        "--seconds",
        "0.5",
        "--csv",
        &d("ref3d.csv"),
        "--svg",
        &d("ref3d.svg"),
    ]);
    // The motion for other tools.
    run(&[
        "simulate",
        "--controller",
        "configs/reference-3d.ctl",
        "--seconds",
        "0.5",
        "--bvh",
        &d("walk.bvh"),
        "--qpos",
        &d("walk.qpos.csv"),
        "--positions",
        &d("walk.pos.csv"),
        "--fps",
        "100",
    ]);
    assert!(std::fs::read_to_string(d("walk.bvh"))
        .unwrap()
        .starts_with("HIERARCHY"));
    let my = d("my.ctl");
    run(&[
        "tune",
        "--controller",
        "configs/reference-structure.ctl",
        "--out",
        &my,
        "--body",
        "planar",
        "--generations",
        "1",
        "--population",
        "2",
        "--seconds",
        "0.2",
    ]);
    run(&[
        "tune",
        "--controller",
        &my,
        "--out",
        &d("my3d.ctl"),
        "--body",
        "3d",
        "--tie",
        "1:4,2:5,3:6,7:11,9:10",
        "--keep",
        "1",
        "--seconds",
        "0.2",
        "--generations",
        "1",
        "--population",
        "2",
    ]);
    run(&["model"]);
    let mjcf = d("body.xml");
    run(&["model", "--mjcf", &mjcf]);
    assert!(std::fs::read_to_string(&mjcf).unwrap().contains("<mujoco"));
    run(&["bench", "--json", "--steps", "200"]);
    // Robustness (a few cases), the stability count (few groups, short walks).
    let o = run(&[
        "robustness",
        "--controller",
        "configs/reference.ctl",
        "--body",
        "planar",
        "--magnitudes",
        "0,50",
        "--phases",
        "0",
        "--slopes",
        "0",
        "--json",
    ]);
    assert!(common::stdout(&o).contains("\"pushes\""));
    run(&[
        "stability",
        "--body",
        "3d",
        "--groups",
        "4",
        "--seconds",
        "1",
    ]);
}
