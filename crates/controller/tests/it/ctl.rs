//! Controller file tests: every error kind with its line and column, and the write/parse round
//! trip. They use a small hand-made sensor list so they test the format, not one body.

use controller::ctl::{ctl_primitives, parse_ctl, write_ctl, CtlError, CtlErrorKind};
use gp_core::sexpr::parse;
use gp_core::{NodeKind, Tree};
use rand::{Rng, SeedableRng};

const OSC: usize = 3;

fn names() -> Vec<String> {
    ["n0", "n1", "r5y", "dr5y", "s_r", "s_l", "gx", "dgx"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

fn parse_src(src: &str) -> Result<controller::ctl::Controller, CtlError> {
    parse_ctl(src, "test.ctl", &names(), OSC)
}

/// Parse `src`, expecting an error at `line` (and `column`, when given) whose message contains
/// `needle`.
fn check_err(src: &str, line: usize, column: Option<usize>, needle: &str) -> CtlErrorKind {
    let err = parse_src(src).expect_err("expected an error");
    let msg = err.to_string();
    assert_eq!(err.line, line, "line of {msg}");
    if column.is_some() {
        assert_eq!(err.column, column, "column of {msg}");
    }
    assert!(msg.starts_with(&format!("test.ctl:{line}")), "{msg}");
    assert!(msg.contains(needle), "`{msg}` lacks `{needle}`");
    err.kind
}

#[test]
fn parses_networks_in_any_order_with_comments_and_continuations() {
    let src = "# a comment\n\
               f4 = (+ gx   # trailing comment\n\
               \x20     (* 2.5 dgx))\n\
               f0 = 0\n\
               \n\
               f2 = (H n1) # last\n";
    let c = parse_src(src).unwrap();
    let prims = ctl_primitives(&names());
    assert_eq!(c.networks.len(), OSC);
    assert!(c.networks[0].bit_eq(&Tree::leaf(NodeKind::Const(0.0))));
    assert!(c.networks[1].bit_eq(&parse("(H n1)", &prims).unwrap()));
    assert!(c.networks[2].bit_eq(&parse("(+ gx (* 2.5 dgx))", &prims).unwrap()));
    assert!(c.tail.is_none());
}

#[test]
fn finds_the_toml_tail_and_its_line() {
    let src = "f0 = 0\nf2 = 1\nf4 = s_r\n\n[walk]\nseconds = 3.0\n";
    let c = parse_src(src).unwrap();
    let p = c.tail.unwrap();
    assert_eq!(p.first_line(), 5);
    assert_eq!(p.line_of("walk"), Some(5));
    assert_eq!(p.line_of("neural"), None);
    assert_eq!(p.line_of("walk.seconds"), Some(6));
    assert_eq!(p.number("walk.seconds"), Some(3.0));
}

#[test]
fn empty_file_is_an_error() {
    check_err("", 1, None, "empty controller file");
    check_err(
        "# only\n\n   # comments\n",
        4,
        None,
        "empty controller file",
    );
}

#[test]
fn unknown_terminal_names_line_column_and_hint() {
    let kind = check_err(
        "f0 = 0\nf2 = (+ gx\n   (* 2 dgxx))\nf4 = 1\n",
        3,
        Some(9),
        "unknown terminal `dgxx` (did you mean `dgx`?)",
    );
    assert!(matches!(
        kind,
        CtlErrorKind::UnknownTerminal { number: 2, .. }
    ));
    // On the first line the column counts from the start of the line, not of the expression.
    check_err("f0 = 0\nf2 = 1\nf4 = (H r5yy)\n", 3, Some(9), "`r5yy`");
}

#[test]
fn missing_networks_are_named() {
    let kind = check_err("f0 = 0\n", 2, None, "missing networks f2, f4");
    assert_eq!(
        kind,
        CtlErrorKind::MissingNetworks {
            missing: vec![2, 4]
        }
    );
    check_err("f0 = 0\nf4 = 0\n[walk]\n", 3, None, "missing network f2");
}

#[test]
fn duplicate_network_names_both_lines() {
    check_err(
        "f0 = 0\nf2 = 1\nf0 = 2\nf4 = 0\n",
        3,
        None,
        "network f0 given twice (first at line 1)",
    );
}

#[test]
fn odd_or_out_of_range_network_numbers() {
    check_err("f0 = 0\nf3 = 1\n", 2, None, "f3: number is odd");
    check_err(
        "f0 = 0\nf6 = 1\n",
        2,
        None,
        "f6: out of range; this walker has 3",
    );
    check_err("f99999999999999999999999 = 1\n", 1, None, "out of range");
}

#[test]
fn malformed_expressions_point_at_the_problem() {
    // Arity.
    check_err(
        "f0 = (H gx dgx)\nf2 = 0\nf4 = 0\n",
        1,
        None,
        "f0: expected 1 argument",
    );
    // A forgotten ')' is reported at its network even though the next network follows.
    check_err(
        "f0 = (+ gx\n  (H dgx)\nf2 = 0\nf4 = 0\n",
        2,
        None,
        "f0: expected ')' but found the end of the expression (to close the '(' at line 1, column 6)",
    );
    check_err(
        "f0 = (+ gx 1))\nf2 = 0\nf4 = 0\n",
        1,
        Some(14),
        "unmatched ')'",
    );
    check_err(
        "f0 =\nf2 = 0\nf4 = 0\n",
        1,
        None,
        "f0: expected an expression",
    );
    check_err(
        "f0 = 1.2.3\nf2 = 0\nf4 = 0\n",
        1,
        Some(6),
        "expected a number",
    );
    check_err(
        "f0 = (frob 1)\nf2 = 0\nf4 = 0\n",
        1,
        Some(7),
        "unknown function `frob`",
    );
    // A line that is no network at all.
    check_err("f0 = 0\n  gx = 1\n", 2, Some(3), "expected `fN = (...)`");
}

#[test]
fn crlf_line_endings_are_accepted() {
    let c = parse_src("f0 = 0\r\nf2 = (+ gx\r\n 1)\r\nf4 = 1\r\n").unwrap();
    assert_eq!(c.networks[1].len(), 3);
}

/// A random tree over the test names with awkward constants (signed zero, NaN payloads,
/// infinities, subnormals) to exercise the exact round trip.
fn random_tree(rng: &mut rand::rngs::StdRng, depth: usize) -> Vec<NodeKind> {
    use gp_core::Func;
    if depth == 0 || rng.random_bool(0.3) {
        return vec![match rng.random_range(0..8) {
            0 => NodeKind::Const(-0.0),
            1 => NodeKind::Const(f64::from_bits(0x7ff8_0000_dead_beef)),
            2 => NodeKind::Const(f64::NEG_INFINITY),
            3 => NodeKind::Const(5e-324),
            4 => NodeKind::Const(rng.random_range(-1e3..1e3)),
            _ => NodeKind::Var(rng.random_range(0..names().len() as u16)),
        }];
    }
    let f = Func::ALL[rng.random_range(0..Func::ALL.len())];
    let mut out = vec![NodeKind::Func(f)];
    for _ in 0..f.arity() {
        out.extend(random_tree(rng, depth - 1));
    }
    out
}

#[test]
fn write_then_parse_is_bit_identical() {
    let prims = ctl_primitives(&names());
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    for _ in 0..50 {
        let trees: Vec<Tree> = (0..OSC)
            .map(|_| Tree::from_prefix(&random_tree(&mut rng, 6)).unwrap())
            .collect();
        let text = write_ctl(
            &trees,
            &prims,
            &["test run".to_string(), "two\nlines".to_string()],
            Some("[walk]\nseconds = 2.0"),
        );
        assert!(text.starts_with("# evobiped controller v1\n# test run\n# two\n# lines\n"));
        let c = parse_src(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        for (a, b) in trees.iter().zip(&c.networks) {
            assert!(a.bit_eq(b), "{text}");
        }
        assert_eq!(c.tail.unwrap().text(), "[walk]\nseconds = 2.0\n");
    }
}
