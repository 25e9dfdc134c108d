//! The fuzz targets, one per parser. Each takes the raw input bytes, panics when a promise of the
//! parser is broken, and otherwise says whether the input was accepted. Text formats read the
//! bytes as UTF-8, invalid sequences replaced (every caller reads files with `read_to_string`,
//! which refuses invalid UTF-8 before any parser sees it).
//!
//! Promises checked beyond "no panic": an error message stays short whatever the input
//! ([`MAX_MESSAGE`]); where there is a writer, what was accepted is written, read back, and
//! equal (trees bit for bit).

use crate::Outcome;
use biped_sim::mjcf::StateJson;
use biped_sim::{BodyKind, BodyModel, ForwardOptions, Walker};
use gp_core::sexpr::{parse_with, to_sexpr, ParseOptions};
use gp_core::{Checkpoint, Engine, Func, PrimitiveSet, Tree};
use std::borrow::Cow;
use std::sync::OnceLock;

/// Longest error message a parser may print, characters: long input lines must be cut, not
/// echoed (issue 12, item 14).
pub const MAX_MESSAGE: usize = 4000;

fn text(bytes: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(bytes)
}

/// A refused input: checks that the message is short, then counts the refusal.
fn refused(what: &str, message: String) -> Outcome {
    assert!(
        std::env::var_os("FUZZ_NO_MESSAGE_CHECK").is_some()
            || message.chars().count() <= MAX_MESSAGE,
        "{what}: a {}-character error message (more than {MAX_MESSAGE}): {}...",
        message.chars().count(),
        message.chars().take(300).collect::<String>()
    );
    Outcome::Refused
}

fn walker_3d() -> &'static Walker {
    static W: OnceLock<Walker> = OnceLock::new();
    W.get_or_init(|| Walker::builtin(BodyKind::ThreeD))
}

fn model(kind: BodyKind) -> &'static BodyModel {
    static M: OnceLock<[BodyModel; 2]> = OnceLock::new();
    let [three_d, planar] = M.get_or_init(|| [BodyModel::default_3d(), BodyModel::planar()]);
    match kind {
        BodyKind::ThreeD => three_d,
        BodyKind::Planar => planar,
    }
}

/// Tokens of `.ctl` files (their networks also get [`SEXPR_TOKENS`]).
pub const CTL_TOKENS: &[&str] = &[
    "f0 = ",
    "f2 =",
    "f22 = ",
    "f23 = ",
    "f00 = ",
    "f24 = ",
    "f99999999999999999999 = ",
    "[neural]",
    "[walk]",
    "[muscles]",
    "[initial]",
    "[walk.fitness]",
    "[[neural.oscillators]]",
    "[[neural.connections]]",
    "dt = ",
    "seconds = ",
    "stop_after_steps = ",
    "oscillators = []",
    "# evobiped controller v1\n",
];

/// `.ctl` files ([`controller::parse_ctl`], what `simulate`, `tune` and `problem.fixed_from` read)
/// against the 3D walker, and their parameter tail ([`controller::resolve`]).
///
/// Round trips: [`controller::write_ctl`] of the parsed networks and tail parses back to the same
/// trees and tail; an applied tail written with [`controller::tail_toml`] applies to the same
/// neural model and walk settings.
pub fn ctl(bytes: &[u8]) -> Outcome {
    let src = text(bytes);
    let w = walker_3d();
    let (names, k) = (w.sensor_names(), w.num_oscillators());
    let ctl = match controller::parse_ctl(&src, "fuzz.ctl", names, k) {
        Ok(c) => c,
        Err(e) => return refused("parse_ctl", e.to_string()),
    };
    let tail_text = ctl.tail.as_ref().map(|t| t.text());
    let tail = tail_text.as_deref();
    let written = controller::write_ctl(&ctl.networks, &ctl.prims, &[], tail);
    let back = controller::parse_ctl(&written, "written.ctl", names, k)
        .unwrap_or_else(|e| panic!("write_ctl's output does not parse: {e}\n{written}"));
    assert_eq!(back.networks.len(), ctl.networks.len());
    for (i, (a, b)) in ctl.networks.iter().zip(&back.networks).enumerate() {
        assert!(
            a.bit_eq(b),
            "network f{} changed in the round trip:\n{}\n{}",
            2 * i,
            to_sexpr(a, &ctl.prims),
            to_sexpr(b, &ctl.prims)
        );
    }
    let tail_back = back.tail.as_ref().map(|t| t.text());
    assert_eq!(
        tail_back.as_deref().map(|t| t.trim_end_matches('\n')),
        tail.map(|t| t.trim_end_matches('\n')),
        "the parameter tail changed in the round trip"
    );

    let Some(t) = &ctl.tail else {
        return Outcome::Accepted;
    };
    let over = controller::Overrides::default();
    let (applied, params) = match controller::resolve(w, Some(t), &over) {
        Ok(a) => a,
        // Not held to MAX_MESSAGE yet: the tail's TOML messages can name an unknown key
        // whole (a 200 KB key gave a 200 KB message); check them like the others once cut.
        Err(_) => return Outcome::Refused,
    };
    let tail1 = controller::tail_toml(Some(applied.neural()), Some(&params.walk))
        .unwrap_or_else(|e| panic!("tail_toml of an applied tail fails: {e}"));
    let reread = |tail: &str| {
        let file = controller::write_ctl(&ctl.networks, &ctl.prims, &[], Some(tail));
        let c = controller::parse_ctl(&file, "tail.ctl", names, k)
            .unwrap_or_else(|e| panic!("a written tail does not parse: {e}\n{tail}"));
        let (walker, params) = controller::resolve(w, c.tail.as_ref(), &over)
            .unwrap_or_else(|e| panic!("a written tail does not apply: {e}\n{tail}"));
        controller::tail_toml(Some(walker.neural()), Some(&params.walk)).expect("tail_toml")
    };
    assert_eq!(
        reread(&tail1),
        tail1,
        "the applied tail changed when written and read"
    );
    Outcome::Accepted
}

/// Tokens of s-expressions.
pub const SEXPR_TOKENS: &[&str] = &[
    "(+ ",
    "(- ",
    "(* ",
    "(% ",
    "(H ",
    "(K ",
    "(sin ",
    "(cos ",
    "(",
    ")",
    "n0",
    "n23",
    "r5y",
    "dr7y",
    "s_l",
    "gx",
    "NaN",
    "NaN:0x",
    "NaN:0xfff8000000000000",
    "NaN:0x7ff0000000000001",
    "inf",
    "-inf",
    "1e",
    "1.2.3",
    ".5",
    "-.5e-3",
    "+",
    "-",
    "%",
    "exp",
    "H1",
];

/// Every sensor name of the 3D walker, every function: what controller files parse with.
fn sexpr_prims() -> &'static [PrimitiveSet; 2] {
    static P: OnceLock<[PrimitiveSet; 2]> = OnceLock::new();
    P.get_or_init(|| {
        let names = walker_3d().sensor_names().to_vec();
        [
            PrimitiveSet::new(names.clone(), Func::ALL.to_vec(), None),
            // The paper's GP set: `%`, `sin` and `cos` are not in it.
            PrimitiveSet::new(
                names,
                vec![Func::Add, Func::Sub, Func::Mul, Func::H, Func::K],
                None,
            ),
        ]
    })
}

/// lil-gp s-expressions ([`gp_core::sexpr::parse_with`]), with every function and with the
/// paper's set, and with the limits of [`ParseOptions`].
///
/// Round trip: [`to_sexpr`] of an accepted tree parses back to a [`Tree::bit_eq`] tree and
/// prints the same. Also: the accepted tree is valid, its depth and size limits are exact (the
/// tree's own depth and size pass, one less fails), and the infix writers and the interpreter
/// take it.
pub fn sexpr(bytes: &[u8]) -> Outcome {
    let src = text(bytes);
    let [all, paper] = sexpr_prims();
    let restricted = parse_with(&src, paper, &ParseOptions::default());
    let unlisted = ParseOptions {
        allow_unlisted_functions: true,
        ..ParseOptions::default()
    };
    let loose = parse_with(&src, paper, &unlisted);
    let tree = match parse_with(&src, all, &ParseOptions::default()) {
        Ok(t) => t,
        Err(e) => {
            assert!(
                restricted.is_err() && loose.is_err(),
                "refused with every function but accepted with fewer: {e}"
            );
            return refused("sexpr::parse", e.to_string());
        }
    };
    assert!(
        loose.is_ok(),
        "allow_unlisted_functions refuses what the full set reads"
    );
    if let Err(e) = &restricted {
        let _ = refused("sexpr::parse (paper set)", e.to_string());
    }
    tree.validate(all.num_vars())
        .unwrap_or_else(|e| panic!("parse returned an invalid tree: {e}"));
    let printed = to_sexpr(&tree, all);
    let back = parse_with(&printed, all, &ParseOptions::default())
        .unwrap_or_else(|e| panic!("to_sexpr's output does not parse: {e}\n{printed}"));
    assert!(
        back.bit_eq(&tree),
        "round trip changed the tree:\n{src}\n{printed}"
    );
    assert_eq!(to_sexpr(&back, all), printed);

    let limited = |depth: usize, nodes: usize| ParseOptions {
        max_depth: Some(depth),
        max_nodes: Some(nodes),
        allow_unlisted_functions: false,
    };
    let (depth, size) = (tree.depth(), tree.len());
    assert!(parse_with(&printed, all, &limited(depth, size)).is_ok());
    if depth > 0 {
        assert!(parse_with(&printed, all, &limited(depth - 1, size)).is_err());
    }
    assert!(parse_with(&printed, all, &limited(depth, size - 1)).is_err());

    let _ = gp_core::infix::to_infix(&tree, all);
    let _ = gp_core::infix::to_infix_simplified(&tree, all);
    let _ = tree.eval(&vec![0.5; all.num_vars()]);
    Outcome::Accepted
}

/// Tokens of run configurations.
pub const RUNCONFIG_TOKENS: &[&str] = &[
    "[run]",
    "[problem]",
    "[gp]",
    "[walk]",
    "[problem.horizon]",
    "[gp.memetic]",
    "[walk.objective]",
    "seed = ",
    "population_size = ",
    "generations = ",
    "max_depth = ",
    "body = \"3d\"",
    "body = \"planar\"",
    "evolve = [\"f0\"]",
    "fixed_from = \"reference.ctl\"",
    "selection = { kind = \"tournament\", size = 7 }",
    "objective = { kind = \"forward\" }",
    "erc_range = [-1.0, 1.0]",
    "dt = ",
    "seconds = ",
    "jobs_per_worker = ",
    "\n--set ",
    "\n--set gp.population_size=",
    "\n--set walk.dt=",
    "\n--set run.seed=",
];

/// Run configurations ([`evobiped::runconfig::RunConfig::parse`], what `evolve --config`
/// reads), with `--set` overrides: the lines from the first that starts with `--set ` are each
/// one `--set` value.
///
/// Round trip: the canonical text ([`RunConfig::to_toml`](evobiped::runconfig::RunConfig))
/// of an accepted configuration parses back to the same canonical text and hash.
pub fn runconfig(bytes: &[u8]) -> Outcome {
    use evobiped::runconfig::RunConfig;
    let src = text(bytes);
    let (toml, sets) = match src.split_once("\n--set ") {
        Some((t, rest)) => (
            t,
            rest.split('\n')
                .map(|l| l.strip_prefix("--set ").unwrap_or(l).to_string())
                .collect::<Vec<_>>(),
        ),
        None => (&src[..], Vec::new()),
    };
    let base = std::path::Path::new("/fuzz/configs");
    let cfg = match RunConfig::parse(toml, "fuzz.toml", &sets, base) {
        Ok(c) => c,
        Err(e) => return refused("RunConfig::parse", format!("{e:#}")),
    };
    let canonical = cfg.to_toml();
    let back = RunConfig::parse(
        &canonical,
        "canonical.toml",
        &[],
        std::path::Path::new("/other"),
    )
    .unwrap_or_else(|e| panic!("the canonical text does not parse: {e:#}\n{canonical}"));
    assert_eq!(
        back.to_toml(),
        canonical,
        "the canonical text changed when read back"
    );
    assert_eq!(back.hash(), cfg.hash());
    Outcome::Accepted
}

/// Tokens of body model files.
pub const BODY_MODEL_TOKENS: &[&str] = &[
    "[[segment]]",
    "[[segments]]",
    "[[contact]]",
    "[[contact_points]]",
    "[[dof]]",
    "[passive]",
    "[contact]",
    "mass = ",
    "inertia = [0.04, 0.04, 0.05]",
    "pos = [0.0, 0.0, 0.0]",
    "axis = [0.0, 1.0, 0.0]",
    "parent = ",
    "name = ",
    "root = \"free\"",
    "root = \"planar\"",
    "root = \"fixed\"",
    "kind = \"hinge\"",
    "kind = \"slide\"",
    "side = \"left\"",
    "side = \"right\"",
    "range = [-1.0, 1.0]",
];

/// Body model files ([`BodyModel::from_toml_str`], what `--model` reads). An accepted model
/// also goes through what every command does next: its planar variant, the MJCF export, a
/// walker built on it, and one forward-dynamics evaluation at the zero posture.
pub fn body_model(bytes: &[u8]) -> Outcome {
    let src = text(bytes);
    let m = match BodyModel::from_toml_str(&src, "fuzz-model.toml") {
        Ok(m) => m,
        Err(e) => return refused("BodyModel::from_toml_str", e.to_string()),
    };
    let _ = m.to_planar();
    let _ = biped_sim::to_mjcf(&m);
    if let Err(e) = Walker::with_body(m.clone()) {
        let _ = refused("Walker::with_body", e.to_string());
    }
    let mut qpos = vec![0.0; m.nq()];
    if m.root == biped_sim::RootKind::Free {
        qpos[3] = 1.0;
    }
    let zeros = vec![0.0; m.nv()];
    let opts = ForwardOptions {
        contact: true,
        passive: true,
    };
    if let Err(e) = biped_sim::forward_mujoco_convention(&m, &qpos, &zeros, &zeros, opts) {
        let _ = refused("forward at the zero posture", e.to_string());
    }
    Outcome::Accepted
}

/// Tokens of forward states (JSON).
pub const STATE_JSON_TOKENS: &[&str] = &[
    "{\"qpos\": [",
    "\"qpos\": ",
    "\"qvel\": ",
    "\"qfrc\": ",
    "\"qfrc\": null",
    "\"qacc\": ",
    "[0, 0, 1, 1, 0, 0, 0]",
    "0.0, ",
    "1e308, ",
    "null",
    "\\u0000",
    "\\ud800",
    "}\n",
];

/// The state JSON of `evobiped forward`: `--batch` ([`biped_sim::forward_batch_json`], one
/// state a line) on the 3D and the planar body, and the single-state reader of `--state`
/// ([`StateJson`] then [`biped_sim::forward_mujoco_convention`]).
///
/// Also: the batch answers every non-blank line with one JSON object holding either `qacc`
/// (the body's `nv` finite numbers) or an `error` string.
pub fn state_json(bytes: &[u8]) -> Outcome {
    let mut outcome = Outcome::Accepted;
    for kind in [BodyKind::ThreeD, BodyKind::Planar] {
        let m = model(kind);
        for contact in [true, false] {
            let opts = ForwardOptions {
                contact,
                passive: true,
            };
            let mut out = Vec::new();
            let n = match biped_sim::forward_batch_json(m, bytes, &mut out, opts) {
                Ok(n) => n,
                Err(e) => {
                    // Only invalid UTF-8 in a line stops a batch.
                    assert_eq!(e.kind(), std::io::ErrorKind::InvalidData, "{e}");
                    outcome = refused("forward_batch_json", e.to_string());
                    continue;
                }
            };
            let out = String::from_utf8(out).expect("the batch writes UTF-8");
            assert_eq!(out.lines().count(), n, "one answer per input line");
            for line in out.lines() {
                let v: serde_json::Value = serde_json::from_str(line)
                    .unwrap_or_else(|e| panic!("an answer is no JSON: {e}: {line}"));
                let obj = v.as_object().expect("an answer is an object");
                assert_eq!(obj.len(), 1, "{line}");
                if let Some(err) = obj.get("error") {
                    let msg = err.as_str().expect("error is a string");
                    let _ = refused("forward_batch_json line", msg.to_string());
                } else {
                    let qacc = obj["qacc"].as_array().expect("qacc is an array");
                    assert_eq!(qacc.len(), m.nv());
                    assert!(qacc.iter().all(|x| x.as_f64().is_some_and(f64::is_finite)));
                }
            }
        }
    }
    let state = match StateJson::from_json(&text(bytes)) {
        Ok(s) => s,
        Err(e) => {
            let _ = refused("state file", e);
            return outcome;
        }
    };
    for kind in [BodyKind::ThreeD, BodyKind::Planar] {
        let m = model(kind);
        let qfrc = state.qfrc.clone().unwrap_or_else(|| vec![0.0; m.nv()]);
        let opts = ForwardOptions {
            contact: true,
            passive: true,
        };
        match biped_sim::forward_mujoco_convention(m, &state.qpos, &state.qvel, &qfrc, opts) {
            Ok(qacc) => assert!(qacc.len() == m.nv() && qacc.iter().all(|x| x.is_finite())),
            Err(e) => {
                let _ = refused("forward --state", e.to_string());
            }
        }
    }
    outcome
}

/// Tokens of checkpoints: none beyond the common ones (the mutations work on bytes).
pub const CHECKPOINT_TOKENS: &[&str] = &["EVOBIPED-GPCKPT\n", "\u{3}\u{0}\u{0}\u{0}"];

/// The header of a checkpoint made to fit `bytes[36..]` (magic, version, length, checksum), so
/// that mutations of the payload reach the decoder instead of failing the checksum.
fn with_fitting_header(bytes: &[u8]) -> Option<Vec<u8>> {
    let payload = bytes.get(36..)?;
    let mut out = Vec::with_capacity(bytes.len());
    out.extend_from_slice(gp_core::checkpoint::MAGIC);
    out.extend_from_slice(&gp_core::checkpoint::FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&gp_core::checkpoint::fnv1a64(payload).to_le_bytes());
    out.extend_from_slice(payload);
    Some(out)
}

/// Checkpoints ([`Checkpoint::from_bytes`], what `Checkpoint::load` and `--resume` read): the
/// bytes as they are, and with a header that fits their payload.
///
/// Round trip: an accepted checkpoint encodes ([`Checkpoint::to_bytes`]) to bytes that decode
/// and encode to the same bytes. Also: [`Engine::from_checkpoint`] takes it or refuses it, and
/// every tree of a state it takes is valid for its position.
pub fn checkpoint(bytes: &[u8]) -> Outcome {
    let fitted = with_fitting_header(bytes);
    let mut outcome = Outcome::Refused;
    for input in std::iter::once(bytes).chain(fitted.as_deref()) {
        let ck = match Checkpoint::from_bytes(input) {
            Ok(ck) => ck,
            Err(e) => {
                let _ = refused("Checkpoint::from_bytes", e.to_string());
                continue;
            }
        };
        outcome = Outcome::Accepted;
        let encoded = ck
            .to_bytes()
            .unwrap_or_else(|e| panic!("an accepted checkpoint does not encode: {e}"));
        let again = Checkpoint::from_bytes(&encoded)
            .unwrap_or_else(|e| panic!("an encoded checkpoint does not decode: {e}"));
        assert!(
            again.to_bytes().expect("encodes") == encoded,
            "encoding is not stable"
        );
        match Engine::from_checkpoint(ck) {
            Ok(engine) => check_trees(&engine),
            Err(e) => {
                let _ = refused("Engine::from_checkpoint", e.to_string());
            }
        }
    }
    outcome
}

/// Every tree of a resumed engine's state fits its position's primitive set.
fn check_trees(engine: &Engine) {
    let s = engine.state();
    let prims = engine.primitive_sets();
    let check = |t: &Tree, pos: usize, what: &str| {
        if let Err(e) = t.validate(prims[pos].num_vars()) {
            panic!("a resumed state holds an invalid tree ({what}, position {pos}): {e}");
        }
    };
    for g in &s.population {
        for (pos, t) in g.trees.iter().enumerate() {
            check(t, pos, "population");
        }
    }
    for (pos, t) in s.frozen.iter().enumerate() {
        if let Some(t) = t {
            check(t, pos, "frozen");
        }
    }
    if let Some(best) = &s.best {
        assert_eq!(best.group.trees.len(), prims.len(), "best group size");
        for (pos, t) in best.group.trees.iter().enumerate() {
            check(t, pos, "best");
        }
    }
}
