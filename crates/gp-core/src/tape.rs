//! A compiled form of a group of trees for fast repeated evaluation against one input vector.
//!
//! The walker evaluates all 12 trees of a group every 0.5 ms simulation step, 10^4-10^5 times per
//! individual, so evaluation must be cheap and must not allocate. [`GroupTape::compile`] turns
//! the trees into flat code once; [`GroupTape::eval`] runs it with caller-owned scratch
//! ([`TapeScratch`], one per thread, reused for every tape and call). The tape itself is
//! immutable and can be shared between threads.
//!
//! Common to both kernels ([`Kernel`]):
//! - **Constant subtrees are folded at compile time** with [`Func::apply`], the same function
//!   [`Tree::eval`] calls, so folding cannot change a result.
//! - **Leaves cost nothing of their own**: an instruction is a whole function application whose
//!   operands name an input, a constant or an intermediate result.
//! - **Bit-identical to [`Tree::eval`]** for every input, NaN, infinities and signed zeros
//!   included: each function node becomes exactly one [`Func::apply`] call on the same operand
//!   values in the same operand order; only the order in which independent subtrees are
//!   computed changes, which cannot change a value because evaluation has no side effects.
//!   Nothing is reassociated or fused (no FMA). (IEEE 754 leaves open which payload an
//!   operation on two NaNs returns; both evaluators compile `a + b` with the same operand order
//!   in every build tested, and `tests/it/tape_equivalence.rs` checks NaN bits too.)
//!
//! [`Kernel::Batched`] (the default): every function node gets its own memory cell in
//! `[inputs | constants | results]`; nodes are sorted by level (1 + the highest level among
//! their children, leaves being level 0) and then by function, so nodes of one level never
//! depend on each other and each run of equal functions is one tight loop over operand-index
//! pairs, with no dispatch per node. The per-call cost is copying the inputs into the scratch.
//! The memory is a `[f64; 65536]` indexed with masked cell numbers, so no read or write needs a
//! bounds check (safe code; tapes of more cells take a bounds-checked copy of the same loop).
//!
//! [`Kernel::Sequential`]: one instruction per function node with the operand kinds encoded
//! in the opcode (`MulIC` = input times constant), dispatched through one `match`; slots are
//! allocated by Sethi-Ullman numbering (the child needing more slots is computed first), so a
//! tree needs at most `log2(len) + 1` slots (33 for the largest `u32`-sized tree) and the slots
//! are a fixed `[f64; 64]` indexed with a mask, without bounds checks. Needs no heap scratch,
//! but once the tape is longer than the branch predictor can learn, almost every dispatch
//! mispredicts.
//!
//! Measured with `benches/group_eval.rs` (12 random trees over `+ - * H K`, 121 inputs; three
//! runs on a shared 2-core machine), in ns per node at 100 / 300 / 1000 / 3000 nodes: batched
//! 0.90-1.25 / 0.70-0.84 / 0.50-0.62 / 0.47-0.66, sequential 1.3-1.7 / 1.2-1.3 / 1.1-1.3 /
//! 3.6-4.3, `Tree::eval` 2.7-4.5 / 2.8-3.7 / 2.7-3.7 / 4.4-5.4. Compiling costs about 30 ns per
//! node (0.1 ms for 3000 nodes), less than a hundred evaluations.
//!
//! `Kernel::Native` (cargo feature `jit`, module `jit`): the group as native code compiled by
//! Cranelift, the same values as these two kernels except a NaN's payload, which nothing reads.
//!
//! Inputs are bounds-checked per read (safe code only); their length is checked once per call,
//! so a short input vector is an error, never a panic.

use crate::primitives::Func;
use crate::tree::{NodeKind, Tree};
use std::borrow::Borrow;

/// Number of intermediate-result slots in a [`TapeScratch`]; a power of two, used as a mask.
const SLOTS: usize = 64;
const MASK: usize = SLOTS - 1;

/// Memory cells of the batched kernel's fast path: a power of two, so that a cell index masked
/// with `CELLS - 1` indexes a `[f64; CELLS]` without a bounds check (the compiler sees it is in
/// range; masking never changes an index the compiler produced, all being below `mem_len`).
/// A tape with more cells (over 65 000 function nodes) takes the bounds-checked path.
const CELLS: usize = 1 << 16;
const CELL_MASK: usize = CELLS - 1;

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
    /// Intermediate results of the sequential kernel.
    slots: [f64; SLOTS],
    /// Memory of the batched kernel (inputs, constants, results), grown on demand.
    mem: Vec<f64>,
}

impl TapeScratch {
    /// Fresh scratch (512 bytes; the batched kernel's memory, 512 KiB, is allocated on first
    /// use; only the cells a tape uses are ever touched).
    pub fn new() -> Self {
        TapeScratch {
            slots: [0.0; SLOTS],
            mem: Vec::new(),
        }
    }

    /// Scratch already large enough for `tape`, so that even its first evaluation does not
    /// allocate.
    pub fn for_tape(tape: &GroupTape) -> Self {
        let mut s = Self::new();
        if let Code::Batched(b) = &tape.code {
            s.mem.resize(b.cells_needed(), 0.0);
        }
        s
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
pub(crate) enum Operand {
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

/// Per-node facts the code generators need.
pub(crate) struct Analysis {
    /// The node as a fused operand (a leaf or a folded constant subtree), if it is one.
    pub(crate) operand: Vec<Option<Operand>>,
    /// Slots needed to compute the node into a slot (0 for operands).
    pub(crate) need: Vec<usize>,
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

/// Which evaluation strategy a [`GroupTape`] uses; see the module doc. Both give bit-identical
/// results.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Kernel {
    /// One fused instruction per function node, dispatched one at a time, intermediate results
    /// in a few stack-like slots; needs no heap scratch. Slows down once the tape is too long
    /// for the branch predictor to learn its sequence of opcodes.
    Sequential,
    /// Function nodes sorted by level (height above the leaves) and then by function, so each
    /// run of equal functions is one tight loop with no dispatch per node; every intermediate
    /// result gets its own memory cell. Costs copying the inputs per call, yet was faster at
    /// every group size measured (24 to 3000 nodes), hence the default.
    #[default]
    Batched,
    /// Native machine code compiled with Cranelift (cargo feature `jit`, module
    /// [`crate::jit`]): intermediate values in registers, no dispatch, no memory traffic but
    /// the leaves' loads. About 2.8x faster per call than `Batched` on 1 000-node groups, but
    /// compiling costs about 3.5 us per node, so it pays only for long walks
    /// ([`crate::jit::NATIVE_AFTER_CALLS`]). The same values as the other kernels, except that
    /// a NaN result may carry another NaN's payload (module doc of [`crate::jit`]). Where the
    /// host is not supported, [`GroupTape::compile_with`] falls back to `Batched` (see
    /// [`GroupTape::kernel`]).
    #[cfg(feature = "jit")]
    Native,
}

/// A group of trees compiled for evaluation against one input vector; see the module doc.
///
/// The tape is immutable once compiled and can be shared between threads; each thread brings
/// its own [`TapeScratch`].
#[derive(Clone, Debug)]
pub struct GroupTape {
    num_inputs: usize,
    num_outputs: usize,
    /// Function nodes left after constant folding.
    func_nodes: usize,
    code: Code,
}

#[derive(Clone, Debug)]
enum Code {
    Sequential(Sequential),
    Batched(Batched),
    /// Shared: the code is immutable, so clones of the tape share one copy.
    #[cfg(feature = "jit")]
    Native(std::sync::Arc<crate::jit::NativeCode>),
}

impl GroupTape {
    /// Compile trees (a `&[Tree]` or a `&[&Tree]`) with the default [`Kernel::Batched`];
    /// output `k` of [`GroupTape::eval`] is the value of `trees[k]`.
    pub fn compile<T: Borrow<Tree>>(trees: &[T]) -> GroupTape {
        Self::compile_with(trees, Kernel::default())
    }

    /// Compile trees with a chosen kernel (all kernels give bit-identical results).
    pub fn compile_with<T: Borrow<Tree>>(trees: &[T], kernel: Kernel) -> GroupTape {
        let trees: Vec<&Tree> = trees.iter().map(Borrow::borrow).collect();
        let analyses: Vec<Analysis> = trees.iter().map(|t| analyse(t)).collect();
        let mut num_inputs = 0;
        for tree in &trees {
            for node in tree.nodes() {
                if let NodeKind::Var(v) = node.kind {
                    num_inputs = num_inputs.max(usize::from(v) + 1);
                }
            }
        }
        let func_nodes = analyses
            .iter()
            .map(|an| an.operand.iter().filter(|o| o.is_none()).count())
            .sum();
        let code = match kernel {
            Kernel::Batched => Code::Batched(Batched::compile(&trees, &analyses, num_inputs)),
            Kernel::Sequential => Code::Sequential(Sequential::compile(&trees, &analyses)),
            #[cfg(feature = "jit")]
            Kernel::Native => {
                match crate::jit::compile(&trees, &analyses, func_nodes, num_inputs) {
                    Ok(native) => Code::Native(std::sync::Arc::new(native)),
                    Err(_) => Code::Batched(Batched::compile(&trees, &analyses, num_inputs)),
                }
            }
        };
        GroupTape {
            num_inputs,
            num_outputs: trees.len(),
            func_nodes,
            code,
        }
    }

    /// Evaluate every tree against `inputs`, writing tree `k`'s value to `out[k]`.
    ///
    /// `inputs` may be longer than needed; `out` must have exactly one entry per tree. The
    /// results are bit-identical to [`Tree::eval`] of each tree. Nothing allocates, except that
    /// the batched kernel grows `scratch` the first time it meets a larger tape (see
    /// [`TapeScratch::for_tape`] to size it up front).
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
        match &self.code {
            Code::Sequential(s) => run_sequential(&s.code, inputs, out, &mut scratch.slots),
            Code::Batched(b) => b.run(&inputs[..self.num_inputs], out, &mut scratch.mem),
            #[cfg(feature = "jit")]
            Code::Native(n) => n.run(inputs, out),
        }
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

    /// Number of function nodes left after constant folding: the work per call.
    pub fn len(&self) -> usize {
        self.func_nodes
    }

    /// True when no tree has a function node left (every output is a leaf or a constant).
    pub fn is_empty(&self) -> bool {
        self.func_nodes == 0
    }

    /// The kernel in use.
    pub fn kernel(&self) -> Kernel {
        match self.code {
            Code::Sequential(_) => Kernel::Sequential,
            Code::Batched(_) => Kernel::Batched,
            #[cfg(feature = "jit")]
            Code::Native(_) => Kernel::Native,
        }
    }

    /// Largest number of intermediate slots any tree uses (sequential kernel), or the number of
    /// memory cells (batched kernel: inputs, constants and one per function node).
    pub fn slots_used(&self) -> usize {
        match &self.code {
            Code::Sequential(s) => s.slots,
            Code::Batched(b) => b.mem_len,
            #[cfg(feature = "jit")]
            Code::Native(_) => 0,
        }
    }
}

/// The sequential kernel's code.
#[derive(Clone, Debug)]
struct Sequential {
    code: Vec<Instr>,
    slots: usize,
}

impl Sequential {
    fn compile(trees: &[&Tree], analyses: &[Analysis]) -> Sequential {
        let mut code = Vec::new();
        let mut slots = 0;
        let mut tasks: Vec<Task> = Vec::new();
        for (k, (tree, an)) in trees.iter().zip(analyses).enumerate() {
            let out = u32::try_from(k).expect("fewer than 2^32 trees in a group");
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
            generate(tree, an, &mut tasks, &mut code);
            code.push(root_store);
        }
        Sequential { code, slots }
    }
}

/// The batched kernel's code. Memory layout per call: `[inputs | constants | results]`, one
/// result cell per function node in execution order.
#[derive(Clone, Debug)]
struct Batched {
    consts: Vec<f64>,
    /// Runs of equal functions within one level, in execution order.
    runs: Vec<(Func, u32)>,
    /// Memory cells of the operands of every function node, in execution order (the second is
    /// unused by unary functions).
    operands: Vec<[u32; 2]>,
    /// Memory cell of each tree's value.
    outputs: Vec<u32>,
    mem_len: usize,
}

impl Batched {
    fn compile(trees: &[&Tree], analyses: &[Analysis], num_inputs: usize) -> Batched {
        let cell = |i: usize| u32::try_from(i).expect("fewer than 2^32 memory cells");
        // Constants used as operands or outputs, deduplicated by bit pattern.
        let mut consts: Vec<f64> = Vec::new();
        let mut const_cells: std::collections::HashMap<u64, u32> = Default::default();
        let mut intern = |c: f64| -> u32 {
            *const_cells.entry(c.to_bits()).or_insert_with(|| {
                consts.push(c);
                cell(num_inputs + consts.len() - 1)
            })
        };
        // (level, function rank, tree, node) of every function node; level = 1 + the highest
        // level among its children, operands being level 0.
        let mut items: Vec<(u32, usize, usize, usize)> = Vec::new();
        let mut operand_cells: Vec<Vec<u32>> = Vec::with_capacity(trees.len());
        for (t, (tree, an)) in trees.iter().zip(analyses).enumerate() {
            let nodes = tree.nodes();
            let mut level = vec![0u32; nodes.len()];
            let mut cells = vec![u32::MAX; nodes.len()];
            for i in (0..nodes.len()).rev() {
                match an.operand[i] {
                    Some(Operand::Input(v)) => cells[i] = u32::from(v),
                    Some(Operand::Const(c)) => cells[i] = intern(c),
                    Some(Operand::Slot(_)) => unreachable!("analysis never marks a slot"),
                    None => {
                        let NodeKind::Func(f) = nodes[i].kind else {
                            unreachable!("leaves are always operands");
                        };
                        let a = i + 1;
                        let mut l = level[a];
                        if f.arity() == 2 {
                            l = l.max(level[a + nodes[a].size as usize]);
                        }
                        level[i] = l + 1;
                        let rank = Func::ALL.iter().position(|&g| g == f).unwrap_or(0);
                        items.push((l + 1, rank, t, i));
                    }
                }
            }
            operand_cells.push(cells);
        }
        // Stable: ties keep tree and node order, so compilation is deterministic.
        items.sort_by_key(|&(level, rank, _, _)| (level, rank));
        let base = num_inputs + consts.len();
        let mut operands = Vec::with_capacity(items.len());
        let mut runs: Vec<(Func, u32)> = Vec::new();
        let mut last_key = None;
        for (k, &(level, _, t, i)) in items.iter().enumerate() {
            let nodes = trees[t].nodes();
            let NodeKind::Func(f) = nodes[i].kind else {
                unreachable!("items are function nodes");
            };
            let cells = &mut operand_cells[t];
            let a = i + 1;
            // Children have lower levels, so their cells are assigned already.
            let b = if f.arity() == 2 {
                cells[a + nodes[a].size as usize]
            } else {
                0
            };
            operands.push([cells[a], b]);
            cells[i] = cell(base + k);
            if last_key == Some((level, f)) {
                if let Some(run) = runs.last_mut() {
                    run.1 += 1;
                }
            } else {
                runs.push((f, 1));
                last_key = Some((level, f));
            }
        }
        let outputs = operand_cells.iter().map(|cells| cells[0]).collect();
        Batched {
            consts,
            runs,
            operands,
            outputs,
            mem_len: base + items.len(),
        }
    }

    /// Length the scratch memory must have: [`CELLS`] for the fast path, else `mem_len`.
    fn cells_needed(&self) -> usize {
        if self.mem_len <= CELLS {
            CELLS
        } else {
            self.mem_len
        }
    }

    /// `inputs` has exactly the tape's number of inputs.
    fn run(&self, inputs: &[f64], out: &mut [f64], mem: &mut Vec<f64>) {
        if mem.len() < self.cells_needed() {
            mem.resize(self.cells_needed(), 0.0);
        }
        if self.mem_len <= CELLS {
            if let Some(cells) = mem.first_chunk_mut::<CELLS>() {
                return self.run_in(inputs, out, cells);
            }
        }
        self.run_in(inputs, out, &mut mem[..]);
    }

    /// The loop over the runs, for either memory ([`Cells`]): the masked `[f64; CELLS]` (no
    /// bounds checks) or a plain slice for larger tapes. The same [`Func::apply`] calls on the
    /// same operands in the same order either way.
    #[inline(always)]
    fn run_in<M: Cells + ?Sized>(&self, inputs: &[f64], out: &mut [f64], mem: &mut M) {
        let n_in = inputs.len();
        let all = mem.all();
        all[..n_in].copy_from_slice(inputs);
        all[n_in..n_in + self.consts.len()].copy_from_slice(&self.consts);
        let mut pos = n_in + self.consts.len();
        let mut ops = &self.operands[..];
        for &(f, len) in &self.runs {
            let len = len as usize;
            let (run_ops, tail) = ops.split_at(len);
            match f {
                Func::Add => binary_run(mem, pos, run_ops, |x, y| Func::Add.apply(x, y)),
                Func::Sub => binary_run(mem, pos, run_ops, |x, y| Func::Sub.apply(x, y)),
                Func::Mul => binary_run(mem, pos, run_ops, |x, y| Func::Mul.apply(x, y)),
                Func::Div => binary_run(mem, pos, run_ops, |x, y| Func::Div.apply(x, y)),
                Func::H => unary_run(mem, pos, run_ops, |x| Func::H.apply(x, 0.0)),
                Func::K => unary_run(mem, pos, run_ops, |x| Func::K.apply(x, 0.0)),
                Func::Sin => unary_run(mem, pos, run_ops, |x| Func::Sin.apply(x, 0.0)),
                Func::Cos => unary_run(mem, pos, run_ops, |x| Func::Cos.apply(x, 0.0)),
            }
            pos += len;
            ops = tail;
        }
        for (o, &c) in out.iter_mut().zip(&self.outputs) {
            *o = mem.get(c);
        }
    }
}

/// The batched kernel's memory cells: read cell `i`, write cell `i`, the whole memory.
trait Cells {
    fn get(&self, i: u32) -> f64;
    fn set(&mut self, i: usize, v: f64);
    fn all(&mut self) -> &mut [f64];
}

/// The fast path: indices masked into range, so the compiler drops every bounds check.
impl Cells for [f64; CELLS] {
    #[inline(always)]
    fn get(&self, i: u32) -> f64 {
        self[i as usize & CELL_MASK]
    }
    #[inline(always)]
    fn set(&mut self, i: usize, v: f64) {
        self[i & CELL_MASK] = v;
    }
    #[inline(always)]
    fn all(&mut self) -> &mut [f64] {
        self
    }
}

/// Tapes of more than [`CELLS`] cells: bounds-checked.
impl Cells for [f64] {
    #[inline(always)]
    fn get(&self, i: u32) -> f64 {
        self[i as usize]
    }
    #[inline(always)]
    fn set(&mut self, i: usize, v: f64) {
        self[i] = v;
    }
    #[inline(always)]
    fn all(&mut self) -> &mut [f64] {
        self
    }
}

/// One run of a binary function: the results go to cells `pos..pos + ops.len()`.
#[inline(always)]
fn binary_run<M: Cells + ?Sized>(
    mem: &mut M,
    pos: usize,
    ops: &[[u32; 2]],
    f: impl Fn(f64, f64) -> f64,
) {
    for (k, &[a, b]) in ops.iter().enumerate() {
        let v = f(mem.get(a), mem.get(b));
        mem.set(pos + k, v);
    }
}

/// One run of a unary function.
#[inline(always)]
fn unary_run<M: Cells + ?Sized>(mem: &mut M, pos: usize, ops: &[[u32; 2]], f: impl Fn(f64) -> f64) {
    for (k, &[a, _]) in ops.iter().enumerate() {
        let v = f(mem.get(a));
        mem.set(pos + k, v);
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
fn run_sequential(code: &[Instr], inputs: &[f64], out: &mut [f64], s: &mut [f64; SLOTS]) {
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
        for kernel in [Kernel::Sequential, Kernel::Batched] {
            let tape = GroupTape::compile_with(&trees, kernel);
            assert_eq!(tape.kernel(), kernel);
            let mut out = vec![0.0; trees.len()];
            tape.eval(inputs, &mut out, &mut TapeScratch::new())
                .unwrap();
            for (t, (src, got)) in trees.iter().zip(srcs.iter().zip(&out)) {
                let want = t.eval(inputs);
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{kernel:?}: {src} at {inputs:?}: {got:?} vs {want:?}"
                );
            }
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
        // `(- x y)` and `+` with the folded constant are left.
        assert_eq!(tape.as_group().len(), 2);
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
        let tape = GroupTape::compile_with(&[&t], Kernel::Sequential);
        assert!(tape.slots_used() <= 11, "{}", tape.slots_used());
        let inputs = [1.0001, 0.9999, 0.5];
        let mut out = [0.0];
        tape.eval(&inputs, &mut out, &mut TapeScratch::new())
            .unwrap();
        assert_eq!(out[0].to_bits(), t.eval(&inputs).to_bits());
        // The default kernel gives the same value.
        let auto = Tape::compile(&t);
        assert_eq!(auto.as_group().kernel(), Kernel::Batched);
        let got = auto.eval(&inputs, &mut TapeScratch::new()).unwrap();
        assert_eq!(got.to_bits(), out[0].to_bits());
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
        let batched = GroupTape::compile_with(&[tree("(+ x z)")], Kernel::Batched);
        assert_eq!(
            batched.eval(&[1.0], &mut out[..1], &mut s),
            Err(TapeError::InputTooShort { needed: 3, got: 1 })
        );
    }
}
