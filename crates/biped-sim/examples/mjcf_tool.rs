//! Helper for scripts/compare_mujoco.py, usable before the `evobiped` CLI exists.
//!
//! - `mjcf_tool mjcf FILE [--planar]`: writes the default body (or its planar variant) as MJCF.
//! - `mjcf_tool forward [--planar] [--contact] [--passive]`: reads JSON lines
//!   `{"qpos": [...], "qvel": [...], "qfrc": [...]}` on stdin, writes `{"qacc": [...]}` lines.

use biped_sim::{forward_batch_json, to_mjcf, BodyModel, ForwardOptions};
use std::io::{stdin, stdout, BufWriter};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let has = |f: &str| args.iter().any(|a| a == f);
    let model = if has("--planar") {
        BodyModel::planar()
    } else {
        BodyModel::default_3d()
    };
    match args.first().map(String::as_str) {
        Some("mjcf") => {
            let Some(path) = args.get(1) else {
                eprintln!("usage: mjcf_tool mjcf FILE [--planar]");
                return ExitCode::FAILURE;
            };
            if let Err(e) = std::fs::write(path, to_mjcf(&model)) {
                eprintln!("{path}: {e}");
                return ExitCode::FAILURE;
            }
            ExitCode::SUCCESS
        }
        Some("forward") => {
            let opts = ForwardOptions {
                contact: has("--contact"),
                passive: has("--passive"),
            };
            match forward_batch_json(
                &model,
                stdin().lock(),
                BufWriter::new(stdout().lock()),
                opts,
            ) {
                Ok(_) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("forward: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        _ => {
            eprintln!("usage: mjcf_tool mjcf FILE [--planar] | mjcf_tool forward [--planar] [--contact] [--passive]");
            ExitCode::FAILURE
        }
    }
}
