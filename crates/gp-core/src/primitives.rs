//! The function set and terminal set a tree is built from.
//!
//! Functions are a closed enum so the tree interpreter, the tape and any later compiler share one
//! definition of each operation ([`Func::apply`]) and agree bit for bit. Adding a function means
//! adding a variant here; every consumer then fails to compile until it handles it.
//!
//! Conventions (fixed once, here): `H(x) = 1` when `x >= 0`, else `0`; `K(x) = x` when `x >= 0`,
//! else `0`. A NaN input compares false, so `H(NaN) = 0` and `K(NaN) = 0`. Protected division
//! returns `1` when the divisor is exactly zero (Koza's convention).

use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// A function (internal node) of a GP tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Func {
    /// `a + b`.
    Add,
    /// `a - b`.
    Sub,
    /// `a * b`.
    Mul,
    /// Protected division: `a / b`, or `1` when `b == 0`.
    Div,
    /// Heaviside step: `1` when `x >= 0`, else `0`.
    H,
    /// Ramp (rectifier): `x` when `x >= 0`, else `0`.
    K,
    /// `sin(x)`.
    Sin,
    /// `cos(x)`.
    Cos,
}

impl Func {
    /// Every function this crate knows, in a fixed order.
    pub const ALL: [Func; 8] = [
        Func::Add,
        Func::Sub,
        Func::Mul,
        Func::Div,
        Func::H,
        Func::K,
        Func::Sin,
        Func::Cos,
    ];

    /// Number of arguments.
    #[inline]
    pub const fn arity(self) -> usize {
        match self {
            Func::Add | Func::Sub | Func::Mul | Func::Div => 2,
            Func::H | Func::K | Func::Sin | Func::Cos => 1,
        }
    }

    /// The symbol used in s-expressions (lil-gp's Lisp form), e.g. `+` or `H`.
    pub const fn symbol(self) -> &'static str {
        match self {
            Func::Add => "+",
            Func::Sub => "-",
            Func::Mul => "*",
            Func::Div => "%",
            Func::H => "H",
            Func::K => "K",
            Func::Sin => "sin",
            Func::Cos => "cos",
        }
    }

    /// The function whose s-expression symbol is `s`, if any. Protected division also accepts
    /// `/` and `pdiv` on input.
    pub fn from_symbol(s: &str) -> Option<Func> {
        Some(match s {
            "+" => Func::Add,
            "-" => Func::Sub,
            "*" => Func::Mul,
            "%" | "/" | "pdiv" => Func::Div,
            "H" => Func::H,
            "K" => Func::K,
            "sin" => Func::Sin,
            "cos" => Func::Cos,
            _ => return None,
        })
    }

    /// Apply to arguments `a` (and `b` for binary functions; ignored for unary ones).
    ///
    /// This is the single definition of every function's meaning; all evaluators call it.
    #[inline(always)]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Func::Add => a + b,
            Func::Sub => a - b,
            Func::Mul => a * b,
            Func::Div => {
                if b == 0.0 {
                    1.0
                } else {
                    a / b
                }
            }
            Func::H => {
                if a >= 0.0 {
                    1.0
                } else {
                    0.0
                }
            }
            Func::K => {
                if a >= 0.0 {
                    a
                } else {
                    0.0
                }
            }
            Func::Sin => a.sin(),
            Func::Cos => a.cos(),
        }
    }
}

/// A terminal (leaf) that may be drawn when building trees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Terminal {
    /// The input variable at this index of the input vector.
    Var(u16),
    /// An ephemeral random constant, drawn uniformly from [`PrimitiveSet::erc_range`] when the
    /// leaf is created and fixed from then on.
    Erc,
}

/// The functions and terminals one sub-population's trees are built from.
///
/// `var_names` names every slot of the input vector that trees are evaluated against; it is
/// shared (via `Arc`) between the sub-populations of a group, while `terminals` (and their
/// weights) may differ per position, so one position can be restricted to a subset of inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrimitiveSet {
    /// Names of all input-vector slots; `Terminal::Var(i)` reads slot `i`.
    pub var_names: Arc<Vec<String>>,
    /// Functions that may appear in trees of this set.
    pub functions: Vec<Func>,
    /// Terminals that may be drawn.
    pub terminals: Vec<Terminal>,
    /// Relative weight of each entry of `terminals` when a terminal is drawn (same length;
    /// non-negative, not all zero). Uniform by default.
    pub terminal_weights: Vec<f64>,
    /// Range `[lo, hi)` of ephemeral random constants.
    pub erc_range: (f64, f64),
}

impl PrimitiveSet {
    /// A set over the named input variables with the given functions; every variable is a
    /// terminal, plus an ERC terminal when `erc_range` is `Some`. Weights are uniform.
    pub fn new(
        var_names: Vec<String>,
        functions: Vec<Func>,
        erc_range: Option<(f64, f64)>,
    ) -> Self {
        assert!(
            var_names.len() <= u16::MAX as usize,
            "too many input variables"
        );
        let mut terminals: Vec<Terminal> = (0..var_names.len() as u16).map(Terminal::Var).collect();
        if erc_range.is_some() {
            terminals.push(Terminal::Erc);
        }
        let terminal_weights = vec![1.0; terminals.len()];
        PrimitiveSet {
            var_names: Arc::new(var_names),
            functions,
            terminals,
            terminal_weights,
            erc_range: erc_range.unwrap_or((-1.0, 1.0)),
        }
    }

    /// The paper's function set `+ - * H K`.
    pub fn paper_functions() -> Vec<Func> {
        vec![Func::Add, Func::Sub, Func::Mul, Func::H, Func::K]
    }

    /// Number of input-vector slots.
    pub fn num_vars(&self) -> usize {
        self.var_names.len()
    }

    /// Index of the input variable called `name`.
    pub fn var_index(&self, name: &str) -> Option<u16> {
        self.var_names
            .iter()
            .position(|n| n == name)
            .map(|i| i as u16)
    }
}
