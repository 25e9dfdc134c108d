//! Printing and parsing trees in lil-gp's Lisp form, e.g. `(+ (* 3.2 r5y) (H n14))`.
//!
//! This is the exchange format for trees that people read and edit (controller files, logs,
//! hand-tuned networks), so it must round-trip exactly and report bad input precisely.
//!
//! Grammar: `expr := leaf | '(' function expr* ')'`, where atoms are separated by any Unicode
//! whitespace (newlines included) or parentheses. A lone leaf prints without parentheses (`x`,
//! `1.5`); a function always has them, even when unary (`(H x)`).
//!
//! Number format (decided once, here):
//! - Finite constants print with Rust's `{:?}` for `f64`, the shortest decimal string that
//!   parses back to the same bits: `3.2`, `100.0`, `1e-300`, `1.5e300`, `-0.0`.
//! - Infinities print as `inf` and `-inf` (`+inf` is accepted on input).
//! - The canonical quiet NaN ([`f64::NAN`], bits `0x7ff8000000000000`) prints as `NaN`; any
//!   other NaN (another sign or payload, as produced by e.g. `inf - inf` on x86) prints as
//!   `NaN:0x` followed by its 16 hex digits, so even NaN constants round-trip bit for bit.
//! - On input a number is `[+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?`, read with
//!   correct rounding; an atom that starts like a number (a digit, or a sign or `.` followed by
//!   a digit or `.`) but does not match is a bad number (`1.2.3`, `1e`, `0x10`). A literal too
//!   large for `f64` (`1e400`) reads as infinity, as IEEE 754 rounding prescribes. `-` alone is
//!   the subtraction symbol.
//!
//! Symbols in leaf position are variables of the primitive set; the special words `inf`,
//! `+inf`, `-inf`, `NaN` and `NaN:0x...` are constants unless the set has a variable of that
//! name, which then wins (such a set cannot round-trip non-finite constants; names like
//! `r5y` or `n14` never collide). Variable names containing whitespace or parentheses cannot be written
//! in this format at all.
//!
//! The parser is iterative (an explicit stack), so deeply nested input cannot overflow the call
//! stack, and it never panics on any input.

use crate::primitives::{Func, PrimitiveSet};
use crate::tree::{NodeKind, Tree};
use std::collections::HashMap;
use std::fmt::Write as _;

/// Limits and policies for [`parse_with`]. The default accepts any depth and size but only the
/// functions of the primitive set.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ParseOptions {
    /// Largest accepted depth, counted as lil-gp does (a single node has depth 0). `None`
    /// (default): unlimited.
    pub max_depth: Option<usize>,
    /// Largest accepted number of nodes. `None` (default): unlimited.
    pub max_nodes: Option<usize>,
    /// Accept every function this crate knows ([`Func::ALL`]), not only those listed in
    /// `prims.functions`. Default `false`.
    pub allow_unlisted_functions: bool,
}

/// Why an s-expression could not be read, and where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("line {line}, column {column}: {kind}")]
pub struct ParseError {
    /// Byte offset into the source where the problem was found.
    pub offset: usize,
    /// 1-based line of `offset`.
    pub line: usize,
    /// 1-based column of `offset`, counted in characters.
    pub column: usize,
    /// What went wrong.
    pub kind: ParseErrorKind,
}

/// The kinds of [`ParseError`]. Each message says what was expected and what was found.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseErrorKind {
    /// The source holds no expression (empty or only whitespace).
    #[error("expected an expression but found end of input")]
    Empty,
    /// Input ended inside an open parenthesis.
    #[error("expected ')' but found end of input (to close the '(' at line {open_line}, column {open_column})")]
    UnclosedParen {
        /// 1-based line of the unclosed `(`.
        open_line: usize,
        /// 1-based column of the unclosed `(`.
        open_column: usize,
    },
    /// A `)` with no open parenthesis to close.
    #[error("expected {expected} but found unmatched ')'")]
    UnmatchedCloseParen {
        /// What could have come here instead (`an expression` or `end of input`).
        expected: &'static str,
    },
    /// Something other than a function symbol directly after `(`.
    #[error("expected a function symbol after '(' but found {found}")]
    NotAFunction {
        /// Description of what was found.
        found: String,
    },
    /// A symbol after `(` that names no function (or one not allowed in this set).
    #[error(
        "expected a function symbol but found unknown function `{name}`{}",
        hint_text(hint)
    )]
    UnknownFunction {
        /// The symbol as written (cut to [`SHOWN_ATOM`] characters).
        name: String,
        /// The nearest allowed function symbol, if one is close.
        hint: Option<String>,
    },
    /// A function this crate knows but the primitive set does not list.
    #[error("expected one of the set's functions ({allowed}) but found `{name}`")]
    FunctionNotInSet {
        /// The symbol as written (cut to [`SHOWN_ATOM`] characters).
        name: String,
        /// The allowed symbols, space-separated.
        allowed: String,
    },
    /// A symbol in leaf position that is no variable of the set.
    #[error(
        "expected a variable or a number but found unknown symbol `{name}`{}",
        hint_text(hint)
    )]
    UnknownVariable {
        /// The symbol as written (cut to [`SHOWN_ATOM`] characters).
        name: String,
        /// The nearest variable name, if one is close.
        hint: Option<String>,
    },
    /// A function symbol in leaf position, without parentheses.
    #[error("expected a variable or a number but found function `{name}` without parentheses (write `({name} ...)`)")]
    BareFunction {
        /// The symbol as written.
        name: String,
    },
    /// A function applied to the wrong number of arguments.
    #[error("expected {expected} argument{} for `{name}` but found {found}", if *expected == 1 { "" } else { "s" })]
    WrongArity {
        /// The function symbol as written.
        name: String,
        /// Its arity.
        expected: usize,
        /// Arguments given.
        found: usize,
    },
    /// An atom shaped like a number that is not one.
    #[error("expected a number ([+-]digits[.digits][e[+-]digits]) but found `{text}`")]
    BadNumber {
        /// The atom as written (cut to [`SHOWN_ATOM`] characters).
        text: String,
    },
    /// A node deeper than [`ParseOptions::max_depth`].
    #[error("expected depth at most {max_depth} but found a node at depth {depth}")]
    TooDeep {
        /// The limit.
        max_depth: usize,
        /// Depth of the offending node.
        depth: usize,
    },
    /// More nodes than [`ParseOptions::max_nodes`].
    #[error("expected at most {max_nodes} nodes but found more")]
    TooManyNodes {
        /// The limit.
        max_nodes: usize,
    },
    /// More input after one complete expression.
    #[error("expected end of input but found {found}")]
    TrailingInput {
        /// Description of what was found.
        found: String,
    },
}

/// Longest atom an error shows, in characters; a longer one is cut, `...` marking the cut, so a
/// garbage atom of 100 KB does not make a 100 KB message.
pub const SHOWN_ATOM: usize = 60;

/// `atom` as an error shows it (see [`SHOWN_ATOM`]).
fn shown(atom: &str) -> String {
    match atom.char_indices().nth(SHOWN_ATOM) {
        Some((i, _)) => format!("{}...", &atom[..i]),
        None => atom.to_string(),
    }
}

fn hint_text(hint: &Option<String>) -> String {
    match hint {
        Some(h) => format!(" (did you mean `{h}`?)"),
        None => String::new(),
    }
}

/// Print a tree in lil-gp's Lisp form. Parsing the result with the same primitive set gives a
/// tree that is [`Tree::bit_eq`] to this one.
///
/// A variable index outside `prims.var_names` (a tree that does not belong to this set) prints
/// as `?var<i>`, which will not parse back.
pub fn to_sexpr(tree: &Tree, prims: &PrimitiveSet) -> String {
    let mut out = String::with_capacity(tree.len() * 6);
    // Remaining arguments of each open function; iterative, so no depth limit.
    let mut pending: Vec<usize> = Vec::with_capacity(32);
    for (i, node) in tree.nodes().iter().enumerate() {
        if i > 0 {
            out.push(' ');
        }
        match node.kind {
            NodeKind::Func(f) => {
                out.push('(');
                out.push_str(f.symbol());
                pending.push(f.arity());
                continue;
            }
            NodeKind::Var(v) => match prims.var_names.get(v as usize) {
                Some(name) => out.push_str(name),
                None => {
                    let _ = write!(out, "?var{v}");
                }
            },
            NodeKind::Const(c) => write_const(&mut out, c),
        }
        // A leaf completes the innermost function when it was its last argument, and so on up.
        while let Some(top) = pending.last_mut() {
            *top -= 1;
            if *top == 0 {
                pending.pop();
                out.push(')');
            } else {
                break;
            }
        }
    }
    out
}

/// Format a constant so that [`parse`] reads back the same bits (see the module doc).
pub fn format_const(c: f64) -> String {
    let mut s = String::new();
    write_const(&mut s, c);
    s
}

fn write_const(out: &mut String, c: f64) {
    if c.is_nan() {
        if c.to_bits() == f64::NAN.to_bits() {
            out.push_str("NaN");
        } else {
            let _ = write!(out, "NaN:0x{:016x}", c.to_bits());
        }
    } else {
        // `{:?}` prints `inf`/`-inf` for infinities and the shortest round-trip form otherwise.
        let _ = write!(out, "{c:?}");
    }
}

/// Parse one s-expression with default [`ParseOptions`].
pub fn parse(src: &str, prims: &PrimitiveSet) -> Result<Tree, ParseError> {
    parse_with(src, prims, &ParseOptions::default())
}

/// A lexical token (the lexer returns its byte offset alongside).
#[derive(Clone, Copy, Debug)]
enum Tok<'a> {
    Open,
    Close,
    Atom(&'a str),
}

struct Lexer<'a> {
    src: &'a str,
    pos: usize,
}

impl<'a> Lexer<'a> {
    /// Next token and its start offset, or `None` at end of input.
    fn next(&mut self) -> Option<(Tok<'a>, usize)> {
        let rest = &self.src[self.pos..];
        let trimmed = rest.trim_start();
        let start = self.pos + (rest.len() - trimmed.len());
        let tok = match trimmed.chars().next()? {
            '(' => {
                self.pos = start + 1;
                Tok::Open
            }
            ')' => {
                self.pos = start + 1;
                Tok::Close
            }
            _ => {
                let len = trimmed
                    .find(|ch: char| ch.is_whitespace() || ch == '(' || ch == ')')
                    .unwrap_or(trimmed.len());
                self.pos = start + len;
                Tok::Atom(&trimmed[..len])
            }
        };
        Some((tok, start))
    }
}

fn describe(tok: Option<Tok<'_>>, prims: &PrimitiveSet) -> String {
    match tok {
        None => "end of input".to_string(),
        Some(Tok::Open) => "'('".to_string(),
        Some(Tok::Close) => "')'".to_string(),
        Some(Tok::Atom(a)) => {
            if prims.var_index(a).is_some() {
                format!("variable `{}`", shown(a))
            } else if looks_numeric(a) {
                format!("number `{}`", shown(a))
            } else {
                format!("`{}`", shown(a))
            }
        }
    }
}

/// An open function while parsing.
struct Frame {
    func: Func,
    /// The symbol as written (for messages).
    name_offset: usize,
    name_len: usize,
    args: usize,
}

/// Parse one s-expression, enforcing `opts`.
pub fn parse_with(
    src: &str,
    prims: &PrimitiveSet,
    opts: &ParseOptions,
) -> Result<Tree, ParseError> {
    let err = |offset: usize, kind: ParseErrorKind| error_at(src, offset, kind);
    let vars: HashMap<&str, u16> = prims
        .var_names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), i as u16))
        .collect();
    let allowed: &[Func] = if opts.allow_unlisted_functions {
        &Func::ALL
    } else {
        &prims.functions
    };

    let mut lex = Lexer { src, pos: 0 };
    let mut kinds: Vec<NodeKind> = Vec::new();
    let mut frames: Vec<Frame> = Vec::new();
    // Byte offsets of the open parentheses, parallel to `frames`.
    let mut opens: Vec<usize> = Vec::new();

    loop {
        let Some((tok, at)) = lex.next() else {
            return Err(match opens.last() {
                None => err(src.len(), ParseErrorKind::Empty),
                Some(&open) => {
                    let (open_line, open_column) = line_col(src, open);
                    err(
                        src.len(),
                        ParseErrorKind::UnclosedParen {
                            open_line,
                            open_column,
                        },
                    )
                }
            });
        };
        // The depth of a node is the number of functions open around it.
        let depth = frames.len();
        let check_limits = |kinds: &Vec<NodeKind>| -> Result<(), ParseError> {
            if let Some(max_depth) = opts.max_depth {
                if depth > max_depth {
                    return Err(err(at, ParseErrorKind::TooDeep { max_depth, depth }));
                }
            }
            if let Some(max_nodes) = opts.max_nodes {
                if kinds.len() >= max_nodes {
                    return Err(err(at, ParseErrorKind::TooManyNodes { max_nodes }));
                }
            }
            Ok(())
        };
        match tok {
            Tok::Open => {
                let (ftok, fat) = match lex.next() {
                    Some(t) => (Some(t.0), t.1),
                    None => (None, src.len()),
                };
                let (func, name) = function_after_open(src, at, ftok, fat, prims, &vars, allowed)?;
                check_limits(&kinds)?;
                kinds.push(NodeKind::Func(func));
                frames.push(Frame {
                    func,
                    name_offset: fat,
                    name_len: name.len(),
                    args: 0,
                });
                opens.push(at);
                continue;
            }
            Tok::Close => {
                let Some(frame) = frames.pop() else {
                    let expected = if kinds.is_empty() {
                        "an expression"
                    } else {
                        "end of input"
                    };
                    return Err(err(at, ParseErrorKind::UnmatchedCloseParen { expected }));
                };
                opens.pop();
                if frame.args != frame.func.arity() {
                    let name = &src[frame.name_offset..frame.name_offset + frame.name_len];
                    // Too few: report at the ')'; too many: at the function symbol.
                    let pos = if frame.args < frame.func.arity() {
                        at
                    } else {
                        frame.name_offset
                    };
                    return Err(err(
                        pos,
                        ParseErrorKind::WrongArity {
                            name: name.to_string(),
                            expected: frame.func.arity(),
                            found: frame.args,
                        },
                    ));
                }
            }
            Tok::Atom(a) => {
                let kind = leaf(a, &vars).map_err(|k| err(at, k))?;
                check_limits(&kinds)?;
                kinds.push(kind);
            }
        }
        // A complete argument was read (a leaf or a closed function).
        match frames.last_mut() {
            Some(parent) => parent.args += 1,
            None => {
                // One complete expression: only whitespace may follow.
                if let Some((t, tat)) = lex.next() {
                    let kind = match t {
                        Tok::Close => ParseErrorKind::UnmatchedCloseParen {
                            expected: "end of input",
                        },
                        _ => ParseErrorKind::TrailingInput {
                            found: describe(Some(t), prims),
                        },
                    };
                    return Err(err(tat, kind));
                }
                break;
            }
        }
    }
    // The loop only ends after one complete prefix expression, so this cannot fail.
    Ok(Tree::from_prefix(&kinds).expect("the parser emits one complete prefix expression"))
}

/// A [`ParseError`] at byte `offset` of `src`, with its line and column.
fn error_at(src: &str, offset: usize, kind: ParseErrorKind) -> ParseError {
    let (line, column) = line_col(src, offset);
    ParseError {
        offset,
        line,
        column,
        kind,
    }
}

/// The function named by the token `ftok` (at byte `fat`) after the '(' at byte `at`, and its
/// name as written: it must be a function symbol of `allowed`. A function symbol wins over a
/// variable of the same name here: after '(' only a function can stand.
fn function_after_open<'s>(
    src: &str,
    at: usize,
    ftok: Option<Tok<'s>>,
    fat: usize,
    prims: &PrimitiveSet,
    vars: &HashMap<&str, u16>,
    allowed: &[Func],
) -> Result<(Func, &'s str), ParseError> {
    let err = |offset: usize, kind: ParseErrorKind| error_at(src, offset, kind);
    let name = match ftok {
        Some(Tok::Atom(a))
            if Func::from_symbol(a).is_some() || !(looks_numeric(a) || vars.contains_key(a)) =>
        {
            a
        }
        None => {
            let (open_line, open_column) = line_col(src, at);
            return Err(err(
                fat,
                ParseErrorKind::UnclosedParen {
                    open_line,
                    open_column,
                },
            ));
        }
        other => {
            return Err(err(
                fat,
                ParseErrorKind::NotAFunction {
                    found: describe(other, prims),
                },
            ))
        }
    };
    match Func::from_symbol(name) {
        Some(f) if allowed.contains(&f) => Ok((f, name)),
        Some(_) => {
            let allowed = allowed
                .iter()
                .map(|f| f.symbol())
                .collect::<Vec<_>>()
                .join(" ");
            Err(err(
                fat,
                ParseErrorKind::FunctionNotInSet {
                    name: shown(name),
                    allowed,
                },
            ))
        }
        None => {
            let hint = nearest(name, allowed.iter().map(|f| f.symbol()));
            Err(err(
                fat,
                ParseErrorKind::UnknownFunction {
                    name: shown(name),
                    hint,
                },
            ))
        }
    }
}

/// Classify an atom in leaf position.
fn leaf(a: &str, vars: &HashMap<&str, u16>) -> Result<NodeKind, ParseErrorKind> {
    if let Some(&v) = vars.get(a) {
        return Ok(NodeKind::Var(v));
    }
    if let Some(c) = special_const(a) {
        return c.map(NodeKind::Const);
    }
    if looks_numeric(a) {
        return parse_number(a)
            .map(NodeKind::Const)
            .ok_or_else(|| ParseErrorKind::BadNumber { text: shown(a) });
    }
    if Func::from_symbol(a).is_some() {
        return Err(ParseErrorKind::BareFunction {
            name: a.to_string(),
        });
    }
    // Only compare against names when needed: the hint is for people, not the hot path.
    let hint = nearest(a, vars.keys().copied());
    Err(ParseErrorKind::UnknownVariable {
        name: shown(a),
        hint,
    })
}

/// `inf`, `+inf`, `-inf`, `NaN`, `NaN:0x<16 hex digits>`; `Some(Err)` for a malformed NaN form.
fn special_const(a: &str) -> Option<Result<f64, ParseErrorKind>> {
    match a {
        "inf" | "+inf" => return Some(Ok(f64::INFINITY)),
        "-inf" => return Some(Ok(f64::NEG_INFINITY)),
        "NaN" => return Some(Ok(f64::NAN)),
        _ => {}
    }
    let hex = a.strip_prefix("NaN:0x")?;
    let bad = || ParseErrorKind::BadNumber { text: shown(a) };
    if hex.len() != 16 || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
        return Some(Err(bad()));
    }
    Some(match u64::from_str_radix(hex, 16) {
        Ok(bits) if f64::from_bits(bits).is_nan() => Ok(f64::from_bits(bits)),
        _ => Err(bad()),
    })
}

/// Does the atom start like a number: a digit, or a sign or `.` followed by a digit or `.`?
fn looks_numeric(a: &str) -> bool {
    let b = a.as_bytes();
    let digit_or_dot = |i: usize| b.get(i).is_some_and(|c| c.is_ascii_digit() || *c == b'.');
    match b.first() {
        Some(c) if c.is_ascii_digit() => true,
        Some(b'+' | b'-') => digit_or_dot(1),
        Some(b'.') => b.get(1).is_some_and(|c| c.is_ascii_digit()),
        _ => false,
    }
}

/// Check the number grammar, then read with correct rounding.
fn parse_number(a: &str) -> Option<f64> {
    let b = a.as_bytes();
    let mut i = 0;
    if matches!(b.first(), Some(b'+' | b'-')) {
        i += 1;
    }
    let digits = |i: &mut usize| {
        let s = *i;
        while b.get(*i).is_some_and(|c| c.is_ascii_digit()) {
            *i += 1;
        }
        *i - s
    };
    let int = digits(&mut i);
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        i += 1;
        frac = digits(&mut i);
    }
    if int == 0 && frac == 0 {
        return None;
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        if digits(&mut i) == 0 {
            return None;
        }
    }
    if i != b.len() {
        return None;
    }
    a.parse::<f64>().ok()
}

/// 1-based line and character column of a byte offset.
fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src.as_bytes()[..offset];
    let line = 1 + before.iter().filter(|&&c| c == b'\n').count();
    let line_start = before
        .iter()
        .rposition(|&c| c == b'\n')
        .map_or(0, |p| p + 1);
    // Offsets from the lexer are always on character boundaries.
    let column = 1 + src
        .get(line_start..offset)
        .map_or(offset - line_start, |s| s.chars().count());
    (line, column)
}

/// The candidate closest to `name` by edit distance, if close enough to be a plausible typo.
fn nearest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Option<String> {
    // Long garbage atoms are not typos; skip the quadratic distance for them.
    if name.len() > 64 {
        return None;
    }
    let limit = (name.chars().count() / 3).max(1);
    candidates
        .map(|c| (edit_distance(name, c), c))
        .filter(|&(d, _)| d <= limit)
        .min()
        .map(|(_, c)| c.to_string())
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        cur[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prims() -> PrimitiveSet {
        PrimitiveSet::new(
            vec!["x".into(), "y".into(), "r5y".into(), "n14".into()],
            PrimitiveSet::paper_functions(),
            Some((-1.0, 1.0)),
        )
    }

    /// Parse `src`, print it back, and check the printed form.
    fn check(src: &str, printed: &str) {
        let p = prims();
        let t = parse(src, &p).unwrap_or_else(|e| panic!("{src:?}: {e}"));
        assert_eq!(to_sexpr(&t, &p), printed, "source {src:?}");
        let again = parse(printed, &p).unwrap();
        assert!(again.bit_eq(&t));
    }

    /// Parse `src` expecting an error at (line, column) whose message contains `msg`.
    fn check_err(src: &str, opts: &ParseOptions, line: usize, column: usize, msg: &str) {
        let e = parse_with(src, &prims(), opts).expect_err(src);
        let shown = e.to_string();
        assert_eq!((e.line, e.column), (line, column), "{src:?}: {shown}");
        assert!(shown.contains(msg), "{src:?}: {shown:?} lacks {msg:?}");
        assert!(shown.starts_with(&format!("line {line}, column {column}: ")));
    }

    #[test]
    fn prints_and_parses_paper_style_forms() {
        check("(+ (* 3.2 r5y) (H n14))", "(+ (* 3.2 r5y) (H n14))");
        check("x", "x");
        check("  1.5\n", "1.5");
        check("(-\t x\r\n  -3.2)", "(- x -3.2)");
        check("(- -.5 +2)", "(- -0.5 2.0)");
        check("(K (K (H 1e-300)))", "(K (K (H 1e-300)))");
        check("(* -0.0 1E3)", "(* -0.0 1000.0)");
        check("(+ inf (- -inf NaN))", "(+ inf (- -inf NaN))");
        check("1e400", "inf");
        // Unicode whitespace (no-break space, em space) separates atoms too.
        check("(+\u{a0}x\u{2003}y)", "(+ x y)");
    }

    #[test]
    fn constants_round_trip_bit_for_bit() {
        let p = prims();
        let odd_nan = f64::from_bits(0xfff8_0000_0000_0000);
        for c in [
            0.0,
            -0.0,
            3.2,
            -3.2,
            0.1 + 0.2,
            1e-300,
            5e-324,
            -5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            1e16,
            123456789012345680.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            odd_nan,
            f64::from_bits(0x7ff0_0000_0000_0001),
        ] {
            let t = Tree::leaf(NodeKind::Const(c));
            let s = to_sexpr(&t, &p);
            let back = parse(&s, &p).unwrap_or_else(|e| panic!("{s}: {e}"));
            assert!(back.bit_eq(&t), "{c:?} printed as {s}");
        }
        assert_eq!(format_const(odd_nan), "NaN:0xfff8000000000000");
    }

    #[test]
    fn every_error_kind_has_its_position() {
        let d = ParseOptions::default();
        check_err(
            "",
            &d,
            1,
            1,
            "expected an expression but found end of input",
        );
        check_err(
            " \n\t",
            &d,
            2,
            2,
            "expected an expression but found end of input",
        );
        check_err(
            "(+ x (H y)",
            &d,
            1,
            11,
            "expected ')' but found end of input (to close the '(' at line 1, column 1)",
        );
        check_err(
            "(+ x\n  (H y",
            &d,
            2,
            7,
            "to close the '(' at line 2, column 3",
        );
        check_err("(", &d, 1, 2, "expected ')' but found end of input");
        check_err(
            ")",
            &d,
            1,
            1,
            "expected an expression but found unmatched ')'",
        );
        check_err(
            "(H x))",
            &d,
            1,
            6,
            "expected end of input but found unmatched ')'",
        );
        check_err(
            "x y",
            &d,
            1,
            3,
            "expected end of input but found variable `y`",
        );
        check_err(
            "(H x) (H y)",
            &d,
            1,
            7,
            "expected end of input but found '('",
        );
        check_err(
            "()",
            &d,
            1,
            2,
            "expected a function symbol after '(' but found ')'",
        );
        check_err("(x y)", &d, 1, 2, "found variable `x`");
        check_err("(1.5 y)", &d, 1, 2, "found number `1.5`");
        check_err("((H x))", &d, 1, 2, "found '('");
        check_err("(foo x)", &d, 1, 2, "unknown function `foo`");
        check_err("(HH x)", &d, 1, 2, "(did you mean `H`?)");
        check_err(
            "(sin x)",
            &d,
            1,
            2,
            "expected one of the set's functions (+ - * H K)",
        );
        check_err(
            "(+ x r5q)",
            &d,
            1,
            6,
            "unknown symbol `r5q` (did you mean `r5y`?)",
        );
        check_err("(+ x zzzzzz)", &d, 1, 6, "unknown symbol `zzzzzz`");
        check_err("(H +)", &d, 1, 4, "found function `+` without parentheses");
        check_err(
            "(+ x)",
            &d,
            1,
            5,
            "expected 2 arguments for `+` but found 1",
        );
        check_err(
            "(H x y)",
            &d,
            1,
            2,
            "expected 1 argument for `H` but found 2",
        );
        check_err("(+ x 1.2.3)", &d, 1, 6, "found `1.2.3`");
        check_err("1e", &d, 1, 1, "expected a number");
        check_err("(- x -1e+)", &d, 1, 6, "found `-1e+`");
        check_err("NaN:0x12", &d, 1, 1, "expected a number");
        check_err("NaN:0x3ff0000000000000", &d, 1, 1, "expected a number");
        check_err("(H 0x10)", &d, 1, 4, "found `0x10`");
        let shallow = ParseOptions {
            max_depth: Some(1),
            ..ParseOptions::default()
        };
        check_err(
            "(+ x (H (K y)))",
            &shallow,
            1,
            9,
            "expected depth at most 1 but found a node at depth 2",
        );
        let small = ParseOptions {
            max_nodes: Some(3),
            ..ParseOptions::default()
        };
        check_err("(+ x\n (H y))", &small, 2, 5, "expected at most 3 nodes");
        // The error message as a whole reads as the brief asks.
        let e = parse("(+ x (H y)", &prims()).unwrap_err();
        assert_eq!(e.offset, 10);
        assert!(e
            .to_string()
            .starts_with("line 1, column 11: expected ')' but found end"));
    }

    #[test]
    fn limits_accept_trees_exactly_at_the_limit() {
        let p = prims();
        let opts = ParseOptions {
            max_depth: Some(2),
            max_nodes: Some(4),
            ..ParseOptions::default()
        };
        let t = parse_with("(+ x (H y))", &p, &opts).unwrap();
        assert_eq!((t.depth(), t.len()), (2, 4));
        let zero = ParseOptions {
            max_depth: Some(0),
            ..ParseOptions::default()
        };
        assert!(parse_with("x", &p, &zero).is_ok());
        assert!(parse_with("(H x)", &p, &zero).is_err());
    }

    #[test]
    fn unlisted_functions_can_be_allowed() {
        let p = prims();
        let opts = ParseOptions {
            allow_unlisted_functions: true,
            ..ParseOptions::default()
        };
        let t = parse_with("(sin (% x (/ y (pdiv x y))))", &p, &opts).unwrap();
        assert_eq!(to_sexpr(&t, &p), "(sin (% x (% y (% x y))))");
    }

    #[test]
    fn deep_nesting_does_not_overflow_the_stack() {
        let p = prims();
        let n = 200_000;
        let src = format!("{}x{}", "(H ".repeat(n), ")".repeat(n));
        let t = parse(&src, &p).unwrap();
        assert_eq!(t.len(), n + 1);
        assert_eq!(to_sexpr(&t, &p), src);
        let open = "(".repeat(n);
        assert!(parse(&open, &p).is_err());
    }

    #[test]
    fn a_variable_may_share_a_function_symbol() {
        let p = PrimitiveSet::new(
            vec!["H".into(), "x".into()],
            PrimitiveSet::paper_functions(),
            None,
        );
        let t = parse("(H (* H x))", &p).unwrap();
        assert_eq!(
            t.nodes().iter().map(|n| n.kind).collect::<Vec<_>>(),
            vec![
                NodeKind::Func(Func::H),
                NodeKind::Func(Func::Mul),
                NodeKind::Var(0),
                NodeKind::Var(1)
            ]
        );
        assert_eq!(to_sexpr(&t, &p), "(H (* H x))");
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        let e = parse("(+ \u{e9}\u{e9} x)", &prims()).unwrap_err();
        assert_eq!((e.offset, e.column), (3, 4));
        let e = parse("(+ x\u{2003}y", &prims()).unwrap_err();
        assert_eq!((e.offset, e.column), (8, 7));
    }

    /// Found by fuzzing (fuzz/, target sexpr): an error echoed a garbage atom whole, so a
    /// 260 KB atom made a 260 KB message.
    #[test]
    fn long_atoms_are_cut_in_messages() {
        let long = "q".repeat(100_000);
        for src in [
            format!("({long} x)"),
            format!("(+ x {long})"),
            format!("(+ x 1{long})"),
            format!("(+ x NaN:0x{long})"),
            format!("x 1{long}"),
            format!("({long}"),
            format!("(+ x y) {long}"),
        ] {
            let e = parse(&src, &prims()).unwrap_err().to_string();
            assert!(e.len() < 300, "{} characters: {}", e.len(), &e[..200]);
            assert!(e.contains("qqq..."), "{e}");
        }
        let e = parse("(sin x)", &prims()).unwrap_err().to_string();
        assert!(e.contains("`sin`"), "short names are shown whole: {e}");
    }
}
