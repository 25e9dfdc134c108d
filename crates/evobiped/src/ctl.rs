//! `evobiped ctl`: edit a controller file through the project's own parser, not `sed`
//! (`scripts/tune_reference.sh`'s rewrites between tuning stages). Each edit changes only the
//! text it concerns (`controller::ctl_edit`), checks that the result reads back, and writes it
//! atomically: over the input, or to `--out`.

use crate::fsutil::write_atomic;
use crate::simulate::WalkerBody;
use anyhow::{Context, Result};
use biped_sim::Walker;
use clap::{Args, Subcommand, ValueEnum};
use controller::ctl_edit::{CtlDoc, Frame};
use std::path::PathBuf;

/// Arguments of `evobiped ctl`.
#[derive(Args, Debug)]
pub struct CtlArgs {
    #[command(subcommand)]
    edit: Edit,
}

/// The file, the walker it is read against and where the result goes (every edit has them).
#[derive(Args, Debug)]
struct Io {
    /// The controller file to edit.
    file: PathBuf,
    /// Write the result here (default: over FILE).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// The built-in walker whose sensor names the networks are read against.
    #[arg(long, value_enum, default_value = "3d")]
    body: WalkerBody,
}

#[derive(Subcommand, Debug)]
enum Edit {
    /// Set a key of the parameter tail (`initial.forward_speed 1.2`,
    /// `neural.oscillators.8.u0 2.0`); the value is TOML as written, the rest of the file is
    /// kept byte for byte; a missing key or table is added.
    Set {
        #[command(flatten)]
        io: Io,
        /// Dotted path of the key (array elements by index).
        key: String,
        /// The value, as TOML (`1.2`, `true`, `"text"`).
        #[arg(allow_hyphen_values = true)]
        value: String,
    },
    /// Rewrite the centre-of-mass velocity terms between the world frame (`dgx`, `dgy`) and
    /// the pelvis heading frame (`dgx cos r1z + dgy sin r1z`, `dgy cos r1z - dgx sin r1z`).
    Rotate {
        #[command(flatten)]
        io: Io,
        /// The frame to write the velocities in.
        #[arg(long, value_enum)]
        to: FrameArg,
    },
    /// Switch on the switched-off terms `(* 0 V)` of the sensors V: their weight becomes
    /// --value (negated where the zero is written -0.0, a mirror network's opposite sign).
    SwitchOn {
        #[command(flatten)]
        io: Io,
        /// The sensors whose zero-weighted terms are switched on, e.g. `r1z,dr1z`.
        #[arg(long, value_delimiter = ',', required = true, value_name = "NAME,...")]
        terms: Vec<String>,
        /// The weight they get, as written into the file (e.g. `1e-06`).
        #[arg(long, allow_hyphen_values = true)]
        value: String,
    },
}

/// `--to` of `ctl rotate`.
#[derive(Clone, Copy, Debug, ValueEnum)]
enum FrameArg {
    World,
    Heading,
}

/// Run `evobiped ctl`.
pub fn run(args: CtlArgs) -> Result<()> {
    let (io, what) = match &args.edit {
        Edit::Set { io, .. } => (io, "set"),
        Edit::Rotate { io, .. } => (io, "rotate"),
        Edit::SwitchOn { io, .. } => (io, "switch-on"),
    };
    let out = io.out.as_ref().unwrap_or(&io.file);
    crate::fsutil::check_writable(out, "--out")?;
    let text = std::fs::read_to_string(&io.file)
        .with_context(|| format!("{}: cannot read the controller file", io.file.display()))?;
    let walker = Walker::builtin(io.body);
    let origin = io.file.display().to_string();
    let mut doc = CtlDoc::parse(
        &text,
        &origin,
        walker.sensor_names(),
        walker.num_oscillators(),
    )?;
    let report = match &args.edit {
        Edit::Set { key, value, .. } => {
            doc.set(key, value)?;
            format!("{key} = {value}")
        }
        Edit::Rotate { to, .. } => {
            let frame = match to {
                FrameArg::World => Frame::World,
                FrameArg::Heading => Frame::Heading,
            };
            format!("{} velocity terms rotated", doc.rotate(frame)?)
        }
        Edit::SwitchOn { terms, value, .. } => {
            format!("{} terms switched on", doc.switch_on(terms, value)?)
        }
    };
    // The parse above checks the tail's keys and types; `simulate` also checks its values
    // together (the walk settings, the walker it builds). An edit that passes the one and not
    // the other (`walk.fall.max_trunk_tilt 0`) is refused here, before anything is written.
    controller::resolve(
        &walker,
        doc.controller().tail.as_ref(),
        &controller::Overrides::default(),
    )
    .with_context(|| format!("ctl {what}: the edited file would not load; nothing written"))?;
    write_atomic(out, doc.text().as_bytes())?;
    eprintln!("ctl {what}: {} <- {origin} ({report})", out.display());
    Ok(())
}
