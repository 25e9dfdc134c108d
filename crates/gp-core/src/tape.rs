//! A compiled form of a group of trees for fast repeated evaluation against one input vector.
//!
//! The walker evaluates all 12 trees of a group every 0.5 ms simulation step, 10^4-10^5 times per
//! individual, so evaluation must be cheap and must not allocate. [`GroupTape::compile`] turns
//! the trees into one flat list of register-machine instructions; [`GroupTape::eval`] runs it
//! with caller-owned scratch ([`TapeScratch`], allocated once per thread).
//!
//! Design:
//! - **Leaves are fused into their parent.** Every instruction is a whole function application
//!   whose operands are a slot (an intermediate result), an input variable or a constant, each
//!   encoded in the opcode (`MulIC` = input times constant). Leaves cost no dispatch of their
//!   own, so a tape has one instruction per function node, not per node.
//! - **Constant subtrees are folded at compile time** with [`Func::apply`], the same function
//!   [`Tree::eval`] calls, so folding cannot change a result.
//! - **Slots are allocated by Sethi-Ullman numbering**: the child needing more slots is computed
//!   first. A tree needs at most `log2(len) + 1` slots (33 for the largest possible `u32`-sized
//!   tree), so the slots are a fixed `[f64; 64]` indexed with a mask, and the compiler drops
//!   their bounds checks. Input reads keep a (never taken) bounds check; the input length is
//!   checked once per call so a short input is an error, not a panic.
//! - **Bit-identical to [`Tree::eval`]** for every input, NaN, infinities and signed zeros
//!   included: each function node becomes exactly one [`Func::apply`] call on the same operand
//!   values in the same operand order; only the order in which independent subtrees are
//!   computed changes, which cannot change a value because evaluation has no side effects.
//!   Nothing is reassociated or fused (no FMA). (IEEE 754 leaves open which payload an
//!   operation on two NaNs returns; both evaluators compile `a + b` with the same operand order
//!   in every build tested, and `tests/tape_equivalence.rs` checks NaN bits too.)

use crate::primitives::Func;
use crate::tree::{NodeKind, Tree};
use std::borrow::Borrow;

/// Number of intermediate-result slots in a [`TapeScratch`]; a power of two, used as a mask.
const SLOTS: usize = 64;
const MASK: usize = SLOTS - 1;

/// Why a tape could not be evaluated.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TapeError {
    /// The input vector is shorter than the largest variable index the trees read.
    #[error("expected at least {needed} inputs but found {got}")]
    InputTooShort {
        /// Inputs the trees read (largest variable index + 1).
        needed: usize,
        /// Length of the given input vector.
        got: usize,
    },
    /// The output slice does not have one entry per tree.
    #[error("expected an output slice of length {expected} (one per tree) but found {got}")]
    OutputLength {
        /// Number of trees.
        expected: usize,
        /// Length of the given output slice.
        got: usize,
    },
}

/// Scratch memory for evaluating tapes: intermediate results. Allocate one per thread and reuse
/// it for every tape and call; its contents between calls mean nothing.
#[derive(Clone, Debug)]
pub struct TapeScratch {
    slots: [f64; SLOTS],
}

impl TapeScratch {
    /// Fresh scratch (512 bytes).
    pub fn new() -> Self {
        TapeScratch {
            slots: [0.0; SLOTS],
        }
    }
}

impl Default for TapeScratch {
    fn default() -> Self {
        Self::new()
    }
}

/// Opcodes: the function and where each operand comes from (`S` slot, `I` input, `C` the
/// instruction's constant). Binary opcodes read the first operand from field `a` (or `c`) and
/// the second from field `b` (or `c`); unary ones read field `a`. Both operands constant never
/// occurs: such nodes are folded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[rustfmt::skip]
enum Op {
    AddSS, AddSI, AddSC, AddIS, AddII, AddIC, AddCS, AddCI,
    SubSS, SubSI, SubSC, SubIS, SubII, SubIC, SubCS, SubCI,
    MulSS, MulSI, MulSC, MulIS, MulII, MulIC, MulCS, MulCI,
    DivSS, DivSI, DivSC, DivIS, DivII, DivIC, DivCS, DivCI,
    HS, HI,
    KS, KI,
    SinS, SinI,
    CosS, CosI,
    /// `out[b] = slot[a]`.
    StoreS,
    /// `out[b] = inputs[a]`.
    StoreI,
    /// `out[b] = c`.
    StoreC,
}

use Op::*;

/// Binary opcodes by function (Add, Sub, Mul, Div) and operand modes (SS, SI, SC, IS, II, IC,
/// CS, CI).
#[rustfmt::skip]
const BINARY: [[Op; 8]; 4] = [
    [AddSS, AddSI, AddSC, AddIS, AddII, AddIC, AddCS, AddCI],
    [SubSS, SubSI, SubSC, SubIS, SubII, SubIC, SubCS, SubCI],
    [MulSS, MulSI, MulSC, MulIS, MulII, MulIC, MulCS, MulCI],
    [DivSS, DivSI, DivSC, DivIS, DivII, DivIC, DivCS, DivCI],
];

/// One instruction: 16 bytes.
#[derive(Clone, Copy, Debug)]
struct Instr {
    op: Op,
    /// Destination slot.
    dst: u8,
    /// First operand: a slot or an input index; for stores, the source.
    a: u16,
    /// Second operand: a slot or an input index; for stores, the output index.
    b: u32,
    /// The constant operand, if any.
    c: f64,
}

/// Where an operand comes from.
#[derive(Clone, Copy, Debug)]
enum Operand {
    Slot(u8),
    Input(u16),
    Const(f64),
}

impl Operand {
    /// Mode index: 0 slot, 1 input, 2 constant.
    fn mode(self) -> usize {
        match self {
            Operand::Slot(_) => 0,
            Operand::Input(_) => 1,
            Operand::Const(_) => 2,
        }
    }
}

fn binary_instr(f: Func, dst: u8, x: Operand, y: Operand) -> Instr {
    let row = match f {
        Func::Add => 0,
        Func::Sub => 1,
        Func::Mul => 2,
        Func::Div => 3,
        _ => unreachable!("only binary functions reach binary_instr"),
    };
    let col = match (x.mode(), y.mode()) {
        (0, 0) => 0,
        (0, 1) => 1,
        (0, 2) => 2,
        (1, 0) => 3,
        (1, 1) => 4,
        (1, 2) => 5,
        (2, 0) => 6,
        (2, 1) => 7,
        _ => unreachable!("constant-constant nodes are folded"),
    };
    let mut ins = Instr {
        op: BINARY[row][col],
        dst,
        a: 0,
        b: 0,
        c: 0.0,
    };
    match x {
        Operand::Slot(s) => ins.a = u16::from(s),
        Operand::Input(v) => ins.a = v,
        Operand::Const(c) => ins.c = c,
    }
    match y {
        Operand::Slot(s) => ins.b = u32::from(s),
        Operand::Input(v) => ins.b = u32::from(v),
        Operand::Const(c) => ins.c = c,
    }
    ins
}

fn unary_instr(f: Func, dst: u8, x: Operand) -> Instr {
    let (op, a) = match (f, x) {
        (Func::H, Operand::Slot(s)) => (HS, u16::from(s)),
        (Func::H, Operand::Input(v)) => (HI, v),
        (Func::K, Operand::Slot(s)) => (KS, u16::from(s)),
        (Func::K, Operand::Input(v)) => (KI, v),
        (Func::Sin, Operand::Slot(s)) => (SinS, u16::from(s)),
        (Func::Sin, Operand::Input(v)) => (SinI, v),
        (Func::Cos, Operand::Slot(s)) => (CosS, u16::from(s)),
        (Func::Cos, Operand::Input(v)) => (CosI, v),
        _ => unreachable!("constant operands of unary functions are folded"),
    };
    Instr {
        op,
        dst,
        a,
        b: 0,
        c: 0.0,
    }
}

/// Per-node facts the code generator needs.
struct Analysis {
    /// The node as a fused operand (a leaf or a folded constant subtree), if it is one.
    operand: Vec<Option<Operand>>,
    /// Slots needed to compute the node into a slot (0 for operands).
    need: Vec<usize>,
}

fn analyse(tree: &Tree) -> Analysis {
    let nodes = tree.nodes();
    let n = nodes.len();
    let mut operand: Vec<Option<Operand>> = vec![None; n];
    let mut need = vec![0usize; n];
    // Back to front: children before parents.
    for i in (0..n).rev() {
        match nodes[i].kind {
            NodeKind::Var(v) => operand[i] = Some(Operand::Input(v)),
            NodeKind::Const(c) => operand[i] = Some(Operand::Const(c)),
            NodeKind::Func(f) => {
                let a = i + 1;
                if f.arity() == 1 {
                    if let Some(Operand::Const(c)) = operand[a] {
                        operand[i] = Some(Operand::Const(f.apply(c, 0.0)));
                    } else {
                        need[i] = need[a].max(1);
                    }
                } else {
                    let b = a + nodes[a].size as usize;
                    if let (Some(Operand::Const(x)), Some(Operand::Const(y))) =
                        (operand[a], operand[b])
                    {
                        operand[i] = Some(Operand::Const(f.apply(x, y)));
                    } else {
                        let (x, y) = (need[a], need[b]);
                        need[i] = match (x, y) {
                            (0, 0) => 1,
                            _ if x == y => x + 1,
                            _ => x.max(y),
                        };
                    }
                }
            }
        }
    }
    Analysis { operand, need }
}

enum Task {
    /// Compute node `node` into slot `base`, using slots `base..`.
    Gen {
        node: usize,
        base: usize,
    },
    Emit(Instr),
}

/// A group of trees compiled for evaluation against one input vector; see the module doc.
///
/// The tape is immutable once compiled and can be shared between threads; each thread brings
/// its own [`TapeScratch`].
#[derive(Clone, Debug)]
pub struct GroupTape {
    code: Vec<Instr>,
    num_inputs: usize,
    num_outputs: usize,
    slots: usize,
}

impl GroupTape {
    /// Compile trees (a `&[Tree]` or a `&[&Tree]`); output `k` of [`GroupTape::eval`] is the
    /// value of `trees[k]`.
    pub fn compile<T: Borrow<Tree>>(trees: &[T]) -> GroupTape {
        let mut code = Vec::new();
        let mut num_inputs = 0;
        let mut slots = 0;
        let mut tasks: Vec<Task> = Vec::new();
        for (k, tree) in trees.iter().enumerate() {
            let tree: &Tree = tree.borrow();
            for node in tree.nodes() {
                if let NodeKind::Var(v) = node.kind {
                    num_inputs = num_inputs.max(usize::from(v) + 1);
                }
            }
            let out = u32::try_from(k).expect("fewer than 2^32 trees in a group");
            let an = analyse(tree);
            let root_store = match an.operand[0] {
                Some(Operand::Input(v)) => Instr {
                    op: StoreI,
                    dst: 0,
                    a: v,
                    b: out,
                    c: 0.0,
                },
                Some(Operand::Const(c)) => Instr {
                    op: StoreC,
                    dst: 0,
                    a: 0,
                    b: out,
                    c,
                },
                Some(Operand::Slot(_)) => unreachable!("analysis never marks a node as a slot"),
                None => {
                    tasks.push(Task::Gen { node: 0, base: 0 });
                    Instr {
                        op: StoreS,
                        dst: 0,
                        a: 0,
                        b: out,
                        c: 0.0,
                    }
                }
            };
            // Tree sizes are u32, so need <= 33 (see the module doc); 64 slots always suffice.
            assert!(
                an.need[0] <= SLOTS,
                "slot need {} exceeds {SLOTS}",
                an.need[0]
            );
            slots = slots.max(an.need[0]);
            generate(tree, &an, &mut tasks, &mut code);
            code.push(root_store);
        }
        GroupTape {
            code,
            num_inputs,
            num_outputs: trees.len(),
            slots,
        }
    }

    /// Evaluate every tree against `inputs`, writing tree `k`'s value to `out[k]`.
    ///
    /// `inputs` may be longer than needed; `out` must have exactly one entry per tree. Nothing
    /// allocates. The results are bit-identical to [`Tree::eval`] of each tree.
    pub fn eval(
        &self,
        inputs: &[f64],
        out: &mut [f64],
        scratch: &mut TapeScratch,
    ) -> Result<(), TapeError> {
        if inputs.len() < self.num_inputs {
            return Err(TapeError::InputTooShort {
                needed: self.num_inputs,
                got: inputs.len(),
            });
        }
        if out.len() != self.num_outputs {
            return Err(TapeError::OutputLength {
                expected: self.num_outputs,
                got: out.len(),
            });
        }
        run(&self.code, inputs, out, &mut scratch.slots);
        Ok(())
    }

    /// Number of trees (outputs).
    pub fn num_outputs(&self) -> usize {
        self.num_outputs
    }

    /// Length the input vector must have at least: the largest variable index read, plus one.
    pub fn num_inputs(&self) -> usize {
        self.num_inputs
    }

    /// Number of instructions (function nodes after folding, plus one store per tree).
    pub fn len(&self) -> usize {
        self.code.len()
    }

    /// True when the tape has no instructions (a group of no trees).
    pub fn is_empty(&self) -> bool {
        self.code.is_empty()
    }

    /// Largest number of intermediate slots any tree uses.
    pub fn slots_used(&self) -> usize {
        self.slots
    }
}

/// Emit the instructions computing `tree` (whose root is not an operand) into slot 0.
fn generate(tree: &Tree, an: &Analysis, tasks: &mut Vec<Task>, code: &mut Vec<Instr>) {
    let nodes = tree.nodes();
    let slot = |s: usize| u8::try_from(s).expect("slot need is at most 64");
    while let Some(task) = tasks.pop() {
        let (i, base) = match task {
            Task::Emit(ins) => {
                code.push(ins);
                continue;
            }
            Task::Gen { node, base } => (node, base),
        };
        let NodeKind::Func(f) = nodes[i].kind else {
            unreachable!("leaves are operands and never generated on their own");
        };
        let dst = slot(base);
        let a = i + 1;
        if f.arity() == 1 {
            match an.operand[a] {
                Some(x) => code.push(unary_instr(f, dst, x)),
                None => {
                    tasks.push(Task::Emit(unary_instr(f, dst, Operand::Slot(dst))));
                    tasks.push(Task::Gen { node: a, base });
                }
            }
            continue;
        }
        let b = a + nodes[a].size as usize;
        // Tasks run last-pushed first: push the final instruction, then the children in reverse
        // order of computation.
        match (an.operand[a], an.operand[b]) {
            (Some(x), Some(y)) => code.push(binary_instr(f, dst, x, y)),
            (Some(x), None) => {
                tasks.push(Task::Emit(binary_instr(f, dst, x, Operand::Slot(dst))));
                tasks.push(Task::Gen { node: b, base });
            }
            (None, Some(y)) => {
                tasks.push(Task::Emit(binary_instr(f, dst, Operand::Slot(dst), y)));
                tasks.push(Task::Gen { node: a, base });
            }
            (None, None) => {
                let next = slot(base + 1);
                if an.need[a] >= an.need[b] {
                    // First operand first, into `base`; second into `base + 1`.
                    let ins = binary_instr(f, dst, Operand::Slot(dst), Operand::Slot(next));
                    tasks.push(Task::Emit(ins));
                    tasks.push(Task::Gen {
                        node: b,
                        base: base + 1,
                    });
                    tasks.push(Task::Gen { node: a, base });
                } else {
                    // The second operand needs more slots: compute it first, into `base`.
                    let ins = binary_instr(f, dst, Operand::Slot(next), Operand::Slot(dst));
                    tasks.push(Task::Emit(ins));
                    tasks.push(Task::Gen {
                        node: a,
                        base: base + 1,
                    });
                    tasks.push(Task::Gen { node: b, base });
                }
            }
        }
    }
}

/// The interpreter loop: one `match` per instruction, compiled to a jump table.
#[inline(never)]
fn run(code: &[Instr], inputs: &[f64], out: &mut [f64], s: &mut [f64; SLOTS]) {
    for ins in code {
        // Masking proves every slot index in range, so slot accesses carry no bounds check.
        let d = usize::from(ins.dst) & MASK;
        let sa = usize::from(ins.a) & MASK;
        let sb = ins.b as usize & MASK;
        let ia = usize::from(ins.a);
        let ib = ins.b as usize;
        match ins.op {
            AddSS => s[d] = Func::Add.apply(s[sa], s[sb]),
            AddSI => s[d] = Func::Add.apply(s[sa], inputs[ib]),
            AddSC => s[d] = Func::Add.apply(s[sa], ins.c),
            AddIS => s[d] = Func::Add.apply(inputs[ia], s[sb]),
            AddII => s[d] = Func::Add.apply(inputs[ia], inputs[ib]),
            AddIC => s[d] = Func::Add.apply(inputs[ia], ins.c),
            AddCS => s[d] = Func::Add.apply(ins.c, s[sb]),
            AddCI => s[d] = Func::Add.apply(ins.c, inputs[ib]),
            SubSS => s[d] = Func::Sub.apply(s[sa], s[sb]),
            SubSI => s[d] = Func::Sub.apply(s[sa], inputs[ib]),
            SubSC => s[d] = Func::Sub.apply(s[sa], ins.c),
            SubIS => s[d] = Func::Sub.apply(inputs[ia], s[sb]),
            SubII => s[d] = Func::Sub.apply(inputs[ia], inputs[ib]),
            SubIC => s[d] = Func::Sub.apply(inputs[ia], ins.c),
            SubCS => s[d] = Func::Sub.apply(ins.c, s[sb]),
            SubCI => s[d] = Func::Sub.apply(ins.c, inputs[ib]),
            MulSS => s[d] = Func::Mul.apply(s[sa], s[sb]),
            MulSI => s[d] = Func::Mul.apply(s[sa], inputs[ib]),
            MulSC => s[d] = Func::Mul.apply(s[sa], ins.c),
            MulIS => s[d] = Func::Mul.apply(inputs[ia], s[sb]),
            MulII => s[d] = Func::Mul.apply(inputs[ia], inputs[ib]),
            MulIC => s[d] = Func::Mul.apply(inputs[ia], ins.c),
            MulCS => s[d] = Func::Mul.apply(ins.c, s[sb]),
            MulCI => s[d] = Func::Mul.apply(ins.c, inputs[ib]),
            DivSS => s[d] = Func::Div.apply(s[sa], s[sb]),
            DivSI => s[d] = Func::Div.apply(s[sa], inputs[ib]),
            DivSC => s[d] = Func::Div.apply(s[sa], ins.c),
            DivIS => s[d] = Func::Div.apply(inputs[ia], s[sb]),
            DivII => s[d] = Func::Div.apply(inputs[ia], inputs[ib]),
            DivIC => s[d] = Func::Div.apply(inputs[ia], ins.c),
            DivCS => s[d] = Func::Div.apply(ins.c, s[sb]),
            DivCI => s[d] = Func::Div.apply(ins.c, inputs[ib]),
            HS => s[d] = Func::H.apply(s[sa], 0.0),
            HI => s[d] = Func::H.apply(inputs[ia], 0.0),
            KS => s[d] = Func::K.apply(s[sa], 0.0),
            KI => s[d] = Func::K.apply(inputs[ia], 0.0),
            SinS => s[d] = Func::Sin.apply(s[sa], 0.0),
            SinI => s[d] = Func::Sin.apply(inputs[ia], 0.0),
            CosS => s[d] = Func::Cos.apply(s[sa], 0.0),
            CosI => s[d] = Func::Cos.apply(inputs[ia], 0.0),
            StoreS => out[ib] = s[sa],
            StoreI => out[ib] = inputs[ia],
            StoreC => out[ib] = ins.c,
        }
    }
}

/// A single tree compiled as a one-output [`GroupTape`].
#[derive(Clone, Debug)]
pub struct Tape {
    group: GroupTape,
}

impl Tape {
    /// Compile one tree.
    pub fn compile(tree: &Tree) -> Tape {
        Tape {
            group: GroupTape::compile(&[tree]),
        }
    }

    /// Evaluate against `inputs`; bit-identical to [`Tree::eval`].
    pub fn eval(&self, inputs: &[f64], scratch: &mut TapeScratch) -> Result<f64, TapeError> {
        let mut out = [0.0];
        self.group.eval(inputs, &mut out, scratch)?;
        Ok(out[0])
    }

    /// The underlying one-tree group tape.
    pub fn as_group(&self) -> &GroupTape {
        &self.group
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::primitives::PrimitiveSet;
    use crate::sexpr::{parse_with, ParseOptions};

    fn tree(src: &str) -> Tree {
        let p = PrimitiveSet::new(
            vec!["x".into(), "y".into(), "z".into()],
            Func::ALL.to_vec(),
            None,
        );
        parse_with(src, &p, &ParseOptions::default()).unwrap()
    }

    /// Compile `srcs` as one group and compare with `Tree::eval` bit for bit on `inputs`.
    fn check(srcs: &[&str], inputs: &[f64]) {
        let trees: Vec<Tree> = srcs.iter().map(|s| tree(s)).collect();
        let tape = GroupTape::compile(&trees);
        let mut out = vec![0.0; trees.len()];
        tape.eval(inputs, &mut out, &mut TapeScratch::new())
            .unwrap();
        for (t, (src, got)) in trees.iter().zip(srcs.iter().zip(&out)) {
            let want = t.eval(inputs);
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "{src} at {inputs:?}: {got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn every_operand_mode_matches_the_interpreter() {
        let srcs = [
            "x",
            "2.5",
            "(+ x y)",
            "(- x 3.0)",
            "(* 3.0 y)",
            "(% x (H y))",
            "(% (H y) x)",
            "(- (K x) y)",
            "(- (K x) 0.5)",
            "(- 0.5 (K x))",
            "(- x (K y))",
            "(- (* x y) (+ y z))",
            "(- (* x (* y z)) (+ y z))",
            "(- (+ y z) (* x (* y z)))",
            "(sin (cos (H (K x))))",
            "(+ (sin 1.0) (cos (* 2.0 3.0)))",
            "(* x (- inf inf))",
            "(% 1.0 0.0)",
        ];
        for inputs in [
            [1.5, -2.0, 0.25],
            [0.0, -0.0, 0.0],
            [-0.0, 0.0, -0.0],
            [f64::NAN, 1.0, f64::INFINITY],
            [f64::NEG_INFINITY, f64::NAN, -1e-300],
        ] {
            check(&srcs, &inputs);
        }
    }

    #[test]
    fn constant_subtrees_are_folded_and_leaves_fused() {
        let t = tree("(+ (* 2.0 (H -1.0)) (- x y))");
        let tape = Tape::compile(&t);
        // One instruction for `(- x y)`, one for `+` with the folded constant, one store.
        assert_eq!(tape.as_group().len(), 3);
        assert_eq!(tape.eval(&[3.0, 1.0], &mut TapeScratch::new()), Ok(2.0));
    }

    #[test]
    fn slot_need_grows_logarithmically() {
        // A perfect binary tree of depth d with distinct subtrees needs d slots.
        let mut src = "(+ x y)".to_string();
        for _ in 0..9 {
            src = format!("(* {src} (- {src} z))");
        }
        let t = tree(&src);
        let tape = Tape::compile(&t);
        assert!(
            tape.as_group().slots_used() <= 11,
            "{}",
            tape.as_group().slots_used()
        );
        let inputs = [1.0001, 0.9999, 0.5];
        let got = tape.eval(&inputs, &mut TapeScratch::new()).unwrap();
        assert_eq!(got.to_bits(), t.eval(&inputs).to_bits());
    }

    #[test]
    fn bad_lengths_are_errors() {
        let tape = GroupTape::compile(&[tree("(+ x z)"), tree("y")]);
        assert_eq!(tape.num_inputs(), 3);
        let mut s = TapeScratch::new();
        let mut out = [0.0; 2];
        assert_eq!(
            tape.eval(&[1.0, 2.0], &mut out, &mut s),
            Err(TapeError::InputTooShort { needed: 3, got: 2 })
        );
        assert_eq!(
            tape.eval(&[1.0, 2.0, 3.0], &mut out[..1], &mut s),
            Err(TapeError::OutputLength {
                expected: 2,
                got: 1
            })
        );
        assert!(tape.eval(&[1.0, 2.0, 3.0, 4.0], &mut out, &mut s).is_ok());
        assert_eq!(out, [4.0, 2.0]);
        let empty = GroupTape::compile::<Tree>(&[]);
        assert!(empty.is_empty());
        assert!(empty.eval(&[], &mut [], &mut s).is_ok());
    }
}
