//! The controller file (`.ctl`): the 12 feedback networks of a walker, and optionally the
//! oscillator and evaluation parameters they were evolved with, in one text file that the GP
//! writes and people read and edit.
//!
//! ## Format (version 1)
//!
//! ```text
//! # evobiped controller v1                       <- `#` starts a comment, anywhere on a line
//! # body: 3d; run seed 7, generation 120         <- provenance, free text
//! #
//! # f0 = 134.505*(r5y - r2y) - n2                <- the simplified infix formula, for people
//! f0 = (- (* 134.5054 (- r5y r2y))
//!         n2)                                    <- an expression may span several lines
//! f2 = 0.0
//! ...
//! f22 = (H n11)
//!
//! [neural]                                       <- optional TOML tail, see below
//! sigmoid = { gain = 1.0, range = 1.0 }
//! [walk]
//! seconds = 20.0
//! ```
//!
//! - The **network section** comes first. Each network is a line `fN = EXPR`, `N` even (the
//!   paper's numbering: `f_{2k}` is the feedback network of oscillator `k`; its extensor
//!   neuron receives `-f_{2k}`), `0 <= N < 2 * oscillators` (`f0` ... `f22` for 12 oscillators).
//!   Every network must be given exactly once, in any order.
//! - `EXPR` is a lil-gp s-expression ([`gp_core::sexpr`]) over the walker's sensor names
//!   (`n0`..`n23`, `ax_r`, `dr7y`, `s_l`, `gx`, ...) and numbers; functions `+ - * % H K sin
//!   cos`. When a line leaves parentheses open, the expression continues on the next lines until
//!   they balance. A continuation line that looks like a new network (`fN =`) or a section
//!   header ends the expression, so a forgotten `)` is reported at its network, not later.
//! - The **parameter tail** starts at the first line (outside an expression) whose first
//!   non-blank character is `[`; everything from there on is TOML. Recognised tables are
//!   `[neural]` (fields of `biped_sim::walk::NeuralModel`) and `[walk]` (fields of
//!   `biped_sim::walk::WalkConfig`); the keys given override the walker's and the run's values,
//!   keys not given keep them (tables merge key by key, arrays are replaced whole). Unknown
//!   tables and keys are errors, found when the file is parsed ([`crate::params::Tail`]);
//!   applying the tail is [`crate::params::resolve`]'s job.
//!
//! Errors ([`CtlError`]) name the file, the line (and column, where there is one) and the
//! reason. [`write_ctl`] followed by [`parse_ctl`] gives trees that are [`Tree::bit_eq`] to
//! the written ones (constants round-trip bit for bit, NaN and infinities included).

use crate::params::Tail;
use gp_core::sexpr::{parse_with, to_sexpr, ParseErrorKind, ParseOptions};
use gp_core::{Func, PrimitiveSet, Tree};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// The first line [`write_ctl`] writes; marks the format version for people and tools.
pub const CTL_MAGIC_COMMENT: &str = "# evobiped controller v1";

/// A parsed controller file: one tree per oscillator, plus the raw parameter tail.
#[derive(Clone, Debug)]
pub struct Controller {
    /// Network of oscillator `k` (the paper's `f_{2k}`) at index `k`; variables index the
    /// sensor names the file was parsed against.
    pub networks: Vec<Tree>,
    /// The primitive set the networks were parsed with (the sensor names; every function).
    pub prims: PrimitiveSet,
    /// The parameter tail, if the file has one: parsed and checked (tables, keys, types).
    pub tail: Option<Tail>,
    /// Byte range of network `k`'s expression in the parsed text (after a byte-order mark),
    /// comments inside a multi-line expression included: what [`crate::ctl_edit`] edits.
    pub spans: Vec<std::ops::Range<usize>>,
    /// Where the file came from (its path, or a name given by the caller), for messages.
    pub origin: String,
}

/// A controller file error: where, and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{origin}:{line}{}: {kind}", column.map(|c| format!(":{c}")).unwrap_or_default())]
pub struct CtlError {
    /// The file (or the name given for the source).
    pub origin: String,
    /// 1-based line in the file.
    pub line: usize,
    /// 1-based column in characters, where a position is known.
    pub column: Option<usize>,
    /// What is wrong.
    pub kind: CtlErrorKind,
}

/// The kinds of [`CtlError`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CtlErrorKind {
    /// The file could not be read.
    #[error("cannot read controller file: {0}")]
    Io(String),
    /// Nothing but blank lines and comments.
    #[error("empty controller file: expected {expected} networks `f0 = (...)` ... `f{last} = (...)`", last = 2 * (expected - 1))]
    Empty {
        /// Networks a controller needs.
        expected: usize,
    },
    /// A line in the network section that is no `fN = ...`, comment or section header.
    #[error("expected `fN = (...)`, a `#` comment or a `[section]` but found `{found}`")]
    BadLine {
        /// The line's text (trimmed, shortened).
        found: String,
    },
    /// `fN` with `N` odd (extensor networks are not written: `f_{2k+1} = -f_{2k}`).
    #[error("network f{number}: number is odd; only flexor networks f0, f2, ..., f{last} are written (the extensor gets -f_(2k))", last = 2 * (oscillators - 1))]
    OddNetwork {
        /// The number as written.
        number: String,
        /// Oscillators of the walker.
        oscillators: usize,
    },
    /// `fN` with `N` beyond the last oscillator.
    #[error("network f{number}: out of range; this walker has {oscillators} oscillators, networks f0 ... f{last}", last = 2 * (oscillators - 1))]
    NetworkOutOfRange {
        /// The number as written.
        number: String,
        /// Oscillators of the walker.
        oscillators: usize,
    },
    /// `fN` written with a leading zero (`f00`, `f02`): not read as another network's name.
    #[error("network `f{number}`: write network numbers without leading zeros (`f{}`)", number.trim_start_matches('0').parse::<u64>().unwrap_or(0))]
    LeadingZero {
        /// The number as written.
        number: String,
    },
    /// A network line after the TOML tail started.
    #[error("network f{number} after the parameter tail (which starts at line {tail_line}): networks must come before the first `[section]`")]
    NetworkAfterTail {
        /// The number as written.
        number: String,
        /// First line of the tail.
        tail_line: usize,
    },
    /// The same network twice.
    #[error("network f{number} given twice (first at line {first_line})")]
    DuplicateNetwork {
        /// The network number.
        number: usize,
        /// Line of the first definition.
        first_line: usize,
    },
    /// Networks not given (the line is where the network section ends).
    #[error("missing network{} {}", if missing.len() == 1 { "" } else { "s" }, missing.iter().map(|n| format!("f{n}")).collect::<Vec<_>>().join(", "))]
    MissingNetworks {
        /// Numbers of the missing networks.
        missing: Vec<usize>,
    },
    /// A symbol in leaf position that is no sensor name.
    #[error("network f{number}: unknown terminal `{name}`{}", hint.as_ref().map(|h| format!(" (did you mean `{h}`?)")).unwrap_or_default())]
    UnknownTerminal {
        /// The network number.
        number: usize,
        /// The symbol as written.
        name: String,
        /// The nearest sensor name, if one is close (gp-core's hint).
        hint: Option<String>,
    },
    /// Any other s-expression error (parentheses, arity, bad number, unknown function, ...).
    #[error("network f{number}: {reason}")]
    MalformedExpression {
        /// The network number.
        number: usize,
        /// gp-core's message.
        reason: String,
    },
    /// The parameter tail is not valid TOML, has unknown keys or wrong types, or fails
    /// validation.
    #[error("bad parameter: {0}")]
    BadParameter(String),
}

/// Read and parse a controller file against the walker's sensor names (see [`parse_ctl`]).
pub fn read_ctl(
    path: &Path,
    sensor_names: &[String],
    oscillators: usize,
) -> Result<Controller, CtlError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| CtlError {
        origin: origin.clone(),
        line: 1,
        column: None,
        kind: CtlErrorKind::Io(e.to_string()),
    })?;
    parse_ctl(&text, &origin, sensor_names, oscillators)
}

/// The primitive set controller files are parsed with: every sensor a variable, every function
/// gp-core knows (a hand-written network may use `%`, `sin` or `cos` even though the paper's GP
/// does not breed them). The ERC range is irrelevant for parsing and set to the default.
pub fn ctl_primitives(sensor_names: &[String]) -> PrimitiveSet {
    PrimitiveSet::new(sensor_names.to_vec(), Func::ALL.to_vec(), None)
}

/// One physical line of an expression: the file line and the character column where the
/// expression text taken from it starts, so gp-core's positions map back to the file.
#[derive(Clone, Copy, Debug)]
struct Piece {
    line: usize,
    column0: usize,
}

/// A network's text being collected.
struct Pending {
    number: usize,
    line: usize,
    span: std::ops::Range<usize>,
    text: String,
    pieces: Vec<Piece>,
    depth: i64,
}

/// Parse controller text. `origin` names the source in errors; networks are parsed against
/// `sensor_names`; `oscillators` is how many networks (`f0`, `f2`, ...) the file must hold.
pub fn parse_ctl(
    src: &str,
    origin: &str,
    sensor_names: &[String],
    oscillators: usize,
) -> Result<Controller, CtlError> {
    let prims = ctl_primitives(sensor_names);
    let fail = |line: usize, column: Option<usize>, kind: CtlErrorKind| CtlError {
        origin: origin.to_string(),
        line,
        column,
        kind,
    };

    // A UTF-8 byte-order mark is no content (as for config files); a file with only carriage
    // returns as line ends (classic Mac) has lines too.
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let cr_only;
    let src = if src.contains('\r') && !src.contains('\n') {
        cr_only = src.replace('\r', "\n");
        cr_only.as_str()
    } else {
        src
    };
    let mut found: Found = BTreeMap::new();
    let mut pending: Option<Pending> = None;
    let mut params = None;
    let mut last_line = 0;
    let mut saw_content = false;

    let finish = |p: Pending, found: &mut Found| finish_network(p, &prims, &fail, found);

    let mut next_line_start = 0;
    for (i, raw) in src.split('\n').enumerate() {
        let line_no = i + 1;
        let line_start = next_line_start;
        next_line_start += raw.len() + 1;
        last_line = line_no;
        let raw = raw.strip_suffix('\r').unwrap_or(raw);
        // `#` starts a comment: sensor names and numbers never contain it.
        let code = raw.split('#').next().unwrap_or("");
        let trimmed = code.trim();
        let header = parse_header(code);

        if let Some(p) = pending.as_mut() {
            // Inside an unbalanced expression: a new network or a section ends it (the parser
            // then reports the unclosed parenthesis at the network that left it open).
            if header.is_none() && !trimmed.starts_with('[') {
                p.text.push('\n');
                p.text.push_str(code);
                p.pieces.push(Piece {
                    line: line_no,
                    column0: 0,
                });
                p.depth += paren_balance(code);
                p.span.end = line_start + code.len();
                if p.depth <= 0 {
                    finish(pending.take().expect("pending"), &mut found)?;
                }
                continue;
            }
            finish(pending.take().expect("pending"), &mut found)?;
        }

        if trimmed.is_empty() {
            continue;
        }
        saw_content = true;
        if trimmed.starts_with('[') {
            params = Some(tail_from(src, i, line_start, &fail)?);
            break;
        }
        let Some((number, digits, expr_col)) = header else {
            let mut shown: String = trimmed.chars().take(60).collect();
            if trimmed.chars().count() > 60 {
                shown.push_str("...");
            }
            return Err(fail(
                line_no,
                Some(1 + code.chars().count() - code.trim_start().chars().count()),
                CtlErrorKind::BadLine { found: shown },
            ));
        };
        let number = check_network_number(number, digits, oscillators, &found, line_no, &fail)?;
        let expr: String = code.chars().skip(expr_col).collect();
        let p = Pending {
            number,
            line: line_no,
            span: line_start + code.len() - expr.len()..line_start + code.len(),
            depth: paren_balance(&expr),
            text: expr,
            pieces: vec![Piece {
                line: line_no,
                column0: expr_col,
            }],
        };
        if p.depth > 0 {
            pending = Some(p);
        } else {
            finish(p, &mut found)?;
        }
    }
    if let Some(p) = pending.take() {
        finish(p, &mut found)?;
    }
    if !saw_content {
        return Err(fail(
            last_line.max(1),
            None,
            CtlErrorKind::Empty {
                expected: oscillators,
            },
        ));
    }
    let missing: Vec<usize> = (0..oscillators)
        .filter(|k| !found.contains_key(k))
        .map(|k| 2 * k)
        .collect();
    if !missing.is_empty() {
        let line = params.as_ref().map_or(last_line, |p| p.1);
        return Err(fail(line, None, CtlErrorKind::MissingNetworks { missing }));
    }
    let tail = match params {
        Some((text, first_line)) => Some(Tail::parse(&text, origin, first_line)?),
        None => None,
    };
    let (networks, spans) = found.into_values().map(|(_, t, r)| (t, r)).unzip();
    Ok(Controller {
        networks,
        spans,
        prims,
        tail,
        origin: origin.to_string(),
    })
}

/// The networks parsed so far, by oscillator: the line each starts on, its tree, its byte span.
type Found = BTreeMap<usize, (usize, Tree, std::ops::Range<usize>)>;

/// Makes a [`CtlError`] at a line (and column) of the file being parsed.
type Fail<'a> = dyn Fn(usize, Option<usize>, CtlErrorKind) -> CtlError + 'a;

/// Parses a collected network expression into `found`, mapping gp-core's line and column
/// inside the collected text back to the file. Its line counts the pieces; a position past the
/// last piece (end of input) stays on it.
fn finish_network(
    p: Pending,
    prims: &PrimitiveSet,
    fail: &Fail<'_>,
    found: &mut Found,
) -> Result<(), CtlError> {
    let tree = parse_with(&p.text, prims, &ParseOptions::default()).map_err(|e| {
        let piece = p.pieces[(e.line - 1).min(p.pieces.len() - 1)];
        let kind = match e.kind {
            ParseErrorKind::UnknownVariable { name, hint } => CtlErrorKind::UnknownTerminal {
                number: p.number,
                name,
                hint,
            },
            ParseErrorKind::UnclosedParen {
                open_line,
                open_column,
            } => {
                let open = p.pieces[(open_line - 1).min(p.pieces.len() - 1)];
                CtlErrorKind::MalformedExpression {
                    number: p.number,
                    reason: format!(
                        "expected ')' but found the end of the expression (to close the '(' at line {}, column {})",
                        open.line,
                        open.column0 + open_column
                    ),
                }
            }
            other => CtlErrorKind::MalformedExpression {
                number: p.number,
                reason: other.to_string(),
            },
        };
        fail(piece.line, Some(piece.column0 + e.column), kind)
    })?;
    found.insert(p.number / 2, (p.line, tree, p.span));
    Ok(())
}

/// The TOML tail that starts at line index `i`, byte `start` (this line and every line after
/// it), and its line number. A network line in the tail is a network misplaced, not a TOML key
/// (no table of the tail has keys named like networks).
fn tail_from(
    src: &str,
    i: usize,
    start: usize,
    fail: &Fail<'_>,
) -> Result<(String, usize), CtlError> {
    let line_no = i + 1;
    for (j, later) in src.split('\n').enumerate().skip(i + 1) {
        let later = later.split('#').next().unwrap_or("");
        if let Some((_, digits, _)) = parse_header(later) {
            return Err(fail(
                j + 1,
                None,
                CtlErrorKind::NetworkAfterTail {
                    number: digits,
                    tail_line: line_no,
                },
            ));
        }
    }
    Ok((src[start.min(src.len())..].to_string(), line_no))
}

/// A network header's number, checked: no leading zero, in range (first: a huge number,
/// saturated, is out of range whatever its parity), even, not seen before.
fn check_network_number(
    number: u64,
    digits: String,
    oscillators: usize,
    found: &Found,
    line_no: usize,
    fail: &Fail<'_>,
) -> Result<usize, CtlError> {
    if digits.len() > 1 && digits.starts_with('0') {
        return Err(fail(
            line_no,
            None,
            CtlErrorKind::LeadingZero { number: digits },
        ));
    }
    if number >= 2 * oscillators as u64 {
        return Err(fail(
            line_no,
            None,
            CtlErrorKind::NetworkOutOfRange {
                number: digits,
                oscillators,
            },
        ));
    }
    if number % 2 == 1 {
        return Err(fail(
            line_no,
            None,
            CtlErrorKind::OddNetwork {
                number: digits,
                oscillators,
            },
        ));
    }
    let number = number as usize;
    if let Some((first_line, _, _)) = found.get(&(number / 2)) {
        return Err(fail(
            line_no,
            None,
            CtlErrorKind::DuplicateNetwork {
                number,
                first_line: *first_line,
            },
        ));
    }
    Ok(number)
}

/// `fN =` at the start of a line: the number `N`, its digits as written, and the character
/// column just after `=`.
/// Numbers too large for `u64` count as out of range through saturation.
fn parse_header(code: &str) -> Option<(u64, String, usize)> {
    let lead = code.chars().count() - code.trim_start().chars().count();
    let rest = code.trim_start().strip_prefix('f')?;
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    if digits.is_empty() {
        return None;
    }
    let after = rest[digits.len()..].trim_start();
    let after = after.strip_prefix('=')?;
    let number = digits.parse::<u64>().unwrap_or(u64::MAX);
    let col = code.chars().count() - after.chars().count();
    debug_assert!(col > lead);
    Some((number, digits, col))
}

/// `(` count minus `)` count.
fn paren_balance(s: &str) -> i64 {
    s.chars().fold(0, |d, c| match c {
        '(' => d + 1,
        ')' => d - 1,
        _ => d,
    })
}

/// Write a controller file: `header` lines as comments (provenance: who wrote it, from which
/// run; each line gets a `# ` prefix), then for each network its simplified infix formula as a
/// comment and its exact s-expression, then the optional TOML `params` tail verbatim.
///
/// `networks[k]` is oscillator `k`'s network, written as `f{2k}`; its variables index
/// `prims.var_names` (the walker's sensor names).
pub fn write_ctl(
    networks: &[Tree],
    prims: &PrimitiveSet,
    header: &[String],
    params: Option<&str>,
) -> String {
    let mut out = String::new();
    out.push_str(CTL_MAGIC_COMMENT);
    out.push('\n');
    for h in header {
        for l in h.lines() {
            let _ = writeln!(out, "# {l}");
        }
    }
    out.push_str("#\n# Networks: fN = lil-gp s-expression (exact); the comment above each is its simplified\n# infix formula, for reading only.\n");
    for (k, tree) in networks.iter().enumerate() {
        let _ = writeln!(
            out,
            "\n# f{} = {}",
            2 * k,
            gp_core::infix::to_infix_simplified(tree, prims)
        );
        let _ = writeln!(out, "f{} = {}", 2 * k, to_sexpr(tree, prims));
    }
    if let Some(p) = params {
        out.push('\n');
        out.push_str(p);
        if !p.ends_with('\n') {
            out.push('\n');
        }
    }
    out
}
