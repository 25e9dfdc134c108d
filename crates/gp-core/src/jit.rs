//! Native code for a group of trees (cargo feature `jit`): [`Kernel::Native`](crate::tape::Kernel)
//! compiles the group with Cranelift into one machine-code function and calls it.
//!
//! The function is `fn(inputs: *const f64, out: *mut f64, consts: *const Pair)`. Every tree is
//! emitted in the Sethi-Ullman order the sequential kernel uses (the child needing more
//! registers first), so intermediate values stay in registers; a leaf is a load from `inputs`
//! or from the group's constant table, and the root's value is stored to `out[k]`.
//!
//! **Bit-identical to [`Tree::eval`] on every value but a NaN's payload**: each function node
//! becomes the IEEE 754 operation [`Func::apply`] performs on the same operands, and Cranelift
//! never reassociates or fuses a multiply and an add. `+ - * /` are `fadd fsub fmul fdiv`; `H`,
//! `K` and the protected division's zero test are a vector comparison whose mask selects the
//! result (NaN compares false, as in Rust), with no branch (a scalar `select` of floats is a
//! jump on x86, mispredicted whenever an `H`'s input changes sign); `sin` and `cos` call the
//! Rust functions [`Tree::eval`] calls. Constant subtrees are folded by the tape's analysis
//! with [`Func::apply`], as for the other kernels. The one difference: Cranelift may swap the
//! operands of `+` and `*` (to take one from memory), and when both are NaNs x86 returns the
//! first one's payload, so a NaN result may carry another NaN's bits. No consumer reads a NaN's
//! payload (comparisons, `H`, `K` and the simulator's sigmoid treat every NaN alike), so no walk
//! can differ. `tests/it/tape_equivalence.rs` checks it against the interpreter.
//!
//! **Code quality versus compile time** (`cargo bench -p gp-core --features jit --bench
//! group_eval`, `evobiped bench`): Cranelift's optimiser (`opt_level = "speed"`) merged every
//! use of a constant or of an input into one value live across the whole function, which the
//! register allocator then spilled to the stack and reloaded at each use (1 000 spill moves in
//! the 1 000-node group), and it compiled 60 % slower. Without it (`"none"`), with constants
//! loaded from a table at each use and one zero vector for every comparison, the 1 000-node
//! group of `evobiped bench` runs at about 2.5 instructions per node, with no spills: 0.26 ns per
//! node against the batched kernel's 0.72 on this 2.45 GHz machine.
//!
//! **Cost:** compiling takes far longer than for the other kernels (about 3.5 us per function
//! node against 30 ns; `evobiped bench` reports it), so it pays only for walks long enough to
//! repay it: [`NATIVE_AFTER_CALLS`] is the rule the walker uses.
//!
//! **Safety.** This is the one module of the workspace with `unsafe` code, in two places: the
//! call of the compiled function, and the `Send`/`Sync` claim of the code object. The function
//! reads `inputs[0..num_inputs]` and the constant table, which the code object owns, and writes
//! `out[0..num_outputs]`; [`NativeCode::run`] checks both lengths before every call. The code
//! memory is written once, made read-only and executable by `finalize_definitions`, never
//! changed afterwards and freed only on drop, so sharing it between threads is sound.
#![allow(unsafe_code)]

use crate::primitives::Func;
use crate::tape::{Analysis, Operand};
use crate::tree::{NodeKind, Tree};
use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{
    types, AbiParam, Endianness, FuncRef, InstBuilder, MemFlags, Signature, Value,
};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{default_libcall_names, Linkage, Module};
use std::fmt;

/// `sin`, exactly as [`Func::apply`] computes it, callable from the native code.
extern "C" fn gp_sin(x: f64) -> f64 {
    Func::Sin.apply(x, 0.0)
}

/// `cos`, exactly as [`Func::apply`] computes it.
extern "C" fn gp_cos(x: f64) -> f64 {
    Func::Cos.apply(x, 0.0)
}

type Entry = unsafe extern "C" fn(*const f64, *mut f64, *const Pair);

/// One 16-byte entry of the constant table: a constant in both lanes, so that one load serves
/// a scalar operation (lane 0) and a vector one (`H`'s `1`, the division's `1`).
#[derive(Clone, Copy, Debug)]
#[repr(C, align(16))]
pub(crate) struct Pair([f64; 2]);

/// Compiled native code of a group (module doc).
pub(crate) struct NativeCode {
    entry: Entry,
    /// The constants the code loads (the trees' and `1`), read through the third argument.
    consts: Vec<Pair>,
    /// Owns the code memory; `None` only while dropping.
    module: Option<JITModule>,
    /// Bytes of machine code.
    pub(crate) code_bytes: usize,
    /// The input vector's length at least (the largest variable index read, plus one).
    num_inputs: usize,
    /// The number of trees: outputs written.
    num_outputs: usize,
}

// SAFETY: the module doc's last paragraph: the code memory is immutable once finalized and the
// module is touched again only by `Drop`, which has exclusive access.
unsafe impl Send for NativeCode {}
// SAFETY: as above; `run` only reads the code.
unsafe impl Sync for NativeCode {}

impl fmt::Debug for NativeCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "NativeCode({} bytes)", self.code_bytes)
    }
}

impl Drop for NativeCode {
    fn drop(&mut self) {
        if let Some(module) = self.module.take() {
            // SAFETY: `self` is being dropped, so no caller holds `entry` any more (it is
            // private and never handed out).
            unsafe { module.free_memory() };
        }
    }
}

impl NativeCode {
    /// Run the code: tree `k`'s value to `out[k]`. Panics if `inputs` is shorter than the trees
    /// need or `out` has not one entry per tree ([`GroupTape::eval`] checks both first and
    /// returns an error instead, so this never panics there).
    pub(crate) fn run(&self, inputs: &[f64], out: &mut [f64]) {
        assert!(inputs.len() >= self.num_inputs && out.len() == self.num_outputs);
        // SAFETY: the function reads only `inputs[..num_inputs]` and the constant table and
        // writes only `out[..num_outputs]`, all in bounds by the check above.
        unsafe { (self.entry)(inputs.as_ptr(), out.as_mut_ptr(), self.consts.as_ptr()) }
    }
}

/// Why native compilation failed (the host is not supported, or Cranelift refused the code).
#[derive(Debug, thiserror::Error)]
#[error("native compilation of a feedback group failed: {0}")]
pub(crate) struct JitError(String);

fn err(e: impl fmt::Display) -> JitError {
    JitError(e.to_string())
}

/// Calls (walk steps) after which a walk's feedback switches to native code
/// (`controller::TapeFeedback`): compiling costs about 3.5 us per function node, the batched
/// kernel 0.7-1.5 ns per function node and call, so after 2 400-5 000 calls the walk has spent
/// on the batched kernel about what compiling costs. Switching then (the ski-rental rule) costs
/// a walk at most about twice the better of the two choices made in hindsight, whatever its
/// length: walks that fall sooner never compile, and a 20 s walk (40 000 steps at 0.5 ms) runs
/// nine tenths of its steps natively. 4 000 steps are 2 s at 0.5 ms. `evobiped bench` measures
/// both costs (`native_compile_us_1000_nodes`, `feedback_ns_per_node_batched`).
pub const NATIVE_AFTER_CALLS: usize = 4000;

/// Largest group compiled natively, in function nodes after folding (about 0.4 s of compiling);
/// larger groups stay on the batched kernel.
pub const MAX_NATIVE_NODES: usize = 100_000;

/// Compile `trees` (with their analyses, `func_nodes` function nodes in all, reading inputs
/// below `num_inputs`) into native code.
/// Never panics: a group over [`MAX_NATIVE_NODES`], an error of Cranelift, or a panic inside it
/// (an implementation limit the code generator may hit) is a [`JitError`], and the caller stays
/// on the batched kernel, which gives the same values.
pub(crate) fn compile(
    trees: &[&Tree],
    analyses: &[Analysis],
    func_nodes: usize,
    num_inputs: usize,
) -> Result<NativeCode, JitError> {
    if func_nodes > MAX_NATIVE_NODES {
        return Err(JitError(format!(
            "{func_nodes} function nodes, more than the {MAX_NATIVE_NODES} compiled natively"
        )));
    }
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        compile_unchecked(trees, analyses, num_inputs)
    }))
    .unwrap_or_else(|_| Err(JitError("the code generator panicked".into())))
}

fn compile_unchecked(
    trees: &[&Tree],
    analyses: &[Analysis],
    num_inputs: usize,
) -> Result<NativeCode, JitError> {
    let mut flags = settings::builder();
    // No optimiser: module doc, "code quality versus compile time".
    flags.set("opt_level", "none").map_err(err)?;
    flags.set("enable_verifier", "false").map_err(err)?;
    flags.set("is_pic", "false").map_err(err)?;
    flags.set("use_colocated_libcalls", "false").map_err(err)?;
    let isa = cranelift_native::builder()
        .map_err(err)?
        .finish(settings::Flags::new(flags))
        .map_err(err)?;
    let mut jb = JITBuilder::with_isa(isa, default_libcall_names());
    jb.symbol("gp_sin", gp_sin as *const u8);
    jb.symbol("gp_cos", gp_cos as *const u8);
    let mut module = JITModule::new(jb);
    let ptr = module.target_config().pointer_type();
    let call_conv = module.target_config().default_call_conv;

    let mut unary = Signature::new(call_conv);
    unary.params.push(AbiParam::new(types::F64));
    unary.returns.push(AbiParam::new(types::F64));
    let sin_id = module
        .declare_function("gp_sin", Linkage::Import, &unary)
        .map_err(err)?;
    let cos_id = module
        .declare_function("gp_cos", Linkage::Import, &unary)
        .map_err(err)?;

    let mut ctx = module.make_context();
    ctx.func.signature.params.push(AbiParam::new(ptr));
    ctx.func.signature.params.push(AbiParam::new(ptr));
    ctx.func.signature.params.push(AbiParam::new(ptr));
    let mut table = ConstTable::default();
    let mut fbc = FunctionBuilderContext::new();
    {
        let mut b = FunctionBuilder::new(&mut ctx.func, &mut fbc);
        let block = b.create_block();
        b.append_block_params_for_function_params(block);
        b.switch_to_block(block);
        b.seal_block(block);
        let inputs = b.block_params(block)[0];
        let out = b.block_params(block)[1];
        let consts = b.block_params(block)[2];
        let zero = b.func.dfg.constants.insert(vec![0u8; 16].into());
        let zero = b.ins().vconst(types::F64X2, zero);
        let mut em = Emitter {
            sin: module.declare_func_in_func(sin_id, b.func),
            cos: module.declare_func_in_func(cos_id, b.func),
            b,
            inputs,
            consts,
            table: &mut table,
            zero,
            values: Vec::new(),
            stack: Vec::new(),
        };
        for (k, (tree, an)) in trees.iter().zip(analyses).enumerate() {
            let v = em.tree(tree, an);
            let off = i32::try_from(k * 8).map_err(err)?;
            em.b.ins().store(MemFlags::trusted(), v, out, off);
        }
        em.b.ins().return_(&[]);
        em.b.finalize();
    }
    let id = module
        .declare_function("group", Linkage::Local, &ctx.func.signature)
        .map_err(err)?;
    module.define_function(id, &mut ctx).map_err(err)?;
    let code_bytes = ctx
        .compiled_code()
        .map(|c| c.code_buffer().len())
        .unwrap_or(0);
    module.clear_context(&mut ctx);
    module.finalize_definitions().map_err(err)?;
    let raw = module.get_finalized_function(id);
    // SAFETY: `raw` is the finalized code of a function with signature
    // `(ptr, ptr, ptr) -> ()` in the platform's default calling convention, which is `Entry`'s.
    let entry: Entry = unsafe { std::mem::transmute::<*const u8, Entry>(raw) };
    Ok(NativeCode {
        entry,
        consts: table.pairs,
        module: Some(module),
        code_bytes,
        num_inputs,
        num_outputs: trees.len(),
    })
}

/// The constants of a group, deduplicated by bit pattern.
#[derive(Default)]
struct ConstTable {
    pairs: Vec<Pair>,
    index: std::collections::HashMap<u64, usize>,
}

impl ConstTable {
    /// Byte offset of `c`'s entry, added if new.
    fn intern(&mut self, c: f64) -> i32 {
        let k = *self.index.entry(c.to_bits()).or_insert_with(|| {
            self.pairs.push(Pair([c, c]));
            self.pairs.len() - 1
        });
        i32::try_from(k * std::mem::size_of::<Pair>()).expect("fewer than 2^27 constants")
    }
}

/// What the code generator walks: visit a node (emit its children first) or emit it.
enum Step {
    Visit(usize),
    Emit(usize),
}

struct Emitter<'a> {
    b: FunctionBuilder<'a>,
    inputs: Value,
    /// The constant table's address and contents.
    consts: Value,
    table: &'a mut ConstTable,
    /// A zero vector, made once at the entry (one register-clearing instruction).
    zero: Value,
    sin: FuncRef,
    cos: FuncRef,
    /// The value of each node of the current tree, once emitted.
    values: Vec<Option<Value>>,
    stack: Vec<Step>,
}

impl Emitter<'_> {
    /// Flags of the inputs' and constants' loads: in bounds, aligned, and of memory that does not
    /// change during the call (the code writes only `out`, which borrows no input), so that the
    /// instruction selector may fold any of them into the operation that reads it.
    fn readonly() -> MemFlags {
        MemFlags::trusted().with_readonly()
    }

    /// An operand's value: a load of the input or of the constant.
    fn operand(&mut self, o: Operand) -> Value {
        match o {
            Operand::Input(v) => {
                self.b
                    .ins()
                    .load(types::F64, Self::readonly(), self.inputs, i32::from(v) * 8)
            }
            Operand::Const(c) => {
                let at = self.table.intern(c);
                self.b
                    .ins()
                    .load(types::F64, Self::readonly(), self.consts, at)
            }
            Operand::Slot(_) => unreachable!("the analysis never marks a slot"),
        }
    }

    /// The value of node `i`, which the post-order walk has emitted (or an operand).
    fn value(&mut self, an: &Analysis, i: usize) -> Value {
        match an.operand[i] {
            Some(o) => self.operand(o),
            None => self.values[i].expect("children are emitted before their parent"),
        }
    }

    /// Emit `tree` and return its root's value; children in Sethi-Ullman order (the one
    /// needing more registers first), iteratively, so deep trees cannot overflow the stack.
    fn tree(&mut self, tree: &Tree, an: &Analysis) -> Value {
        let nodes = tree.nodes();
        if let Some(o) = an.operand[0] {
            return self.operand(o);
        }
        self.values.clear();
        self.values.resize(nodes.len(), None);
        self.stack.push(Step::Visit(0));
        while let Some(step) = self.stack.pop() {
            match step {
                Step::Visit(i) => {
                    let NodeKind::Func(f) = nodes[i].kind else {
                        continue;
                    };
                    self.stack.push(Step::Emit(i));
                    let a = i + 1;
                    let mut kids = [Some(a), None];
                    if f.arity() == 2 {
                        let c = a + nodes[a].size as usize;
                        // Pushed last is visited first: the child needing more registers.
                        kids = if an.need[c] > an.need[a] {
                            [Some(a), Some(c)]
                        } else {
                            [Some(c), Some(a)]
                        };
                    }
                    for k in kids.into_iter().flatten() {
                        if an.operand[k].is_none() {
                            self.stack.push(Step::Visit(k));
                        }
                    }
                }
                Step::Emit(i) => {
                    let NodeKind::Func(f) = nodes[i].kind else {
                        unreachable!("only function nodes are emitted");
                    };
                    let a = i + 1;
                    let x = self.value(an, a);
                    let v = if f.arity() == 2 {
                        let y = self.value(an, a + nodes[a].size as usize);
                        self.binary(f, x, y)
                    } else {
                        self.unary(f, x)
                    };
                    self.values[i] = Some(v);
                }
            }
        }
        self.values[0].expect("the root is a function node")
    }

    fn binary(&mut self, f: Func, x: Value, y: Value) -> Value {
        match f {
            Func::Add => self.b.ins().fadd(x, y),
            Func::Sub => self.b.ins().fsub(x, y),
            Func::Mul => self.b.ins().fmul(x, y),
            Func::Div => {
                // `1` where `y == 0` (either sign), else `x / y`; branch-free.
                let q = self.b.ins().fdiv(x, y);
                let is_zero = self.mask(FloatCC::Equal, y);
                let one = self.splat(1.0);
                let q = self.b.ins().scalar_to_vector(types::F64X2, q);
                let r = self.b.ins().bitselect(is_zero, one, q);
                self.b.ins().extractlane(r, 0)
            }
            _ => unreachable!("only binary functions have two operands"),
        }
    }

    /// A vector constant with `c` in both lanes, loaded from the table (an immediate would be
    /// shared by every use and kept in a register or spilled across the whole function).
    fn splat(&mut self, c: f64) -> Value {
        let at = self.table.intern(c);
        self.b
            .ins()
            .load(types::F64X2, Self::readonly(), self.consts, at)
    }

    /// All ones in lane 0 where `x cc 0` holds (false for NaN, as in Rust), else all zeros:
    /// a vector comparison, so `H`, `K` and the division's zero test need no branch (a scalar
    /// `select` of floats becomes a jump on x86, mispredicted on half the calls of a `H` whose
    /// input changes sign).
    fn mask(&mut self, cc: FloatCC, x: Value) -> Value {
        let xv = self.b.ins().scalar_to_vector(types::F64X2, x);
        let m = self.b.ins().fcmp(cc, xv, self.zero);
        let flags = MemFlags::new().with_endianness(Endianness::Little);
        self.b.ins().bitcast(types::F64X2, flags, m)
    }

    fn unary(&mut self, f: Func, x: Value) -> Value {
        match f {
            Func::H | Func::K => {
                // `1` (H) or `x` (K) where `x >= 0`, else `+0`: the mask ANDed with them.
                let ge = self.mask(FloatCC::GreaterThanOrEqual, x);
                let then = if f == Func::H {
                    self.splat(1.0)
                } else {
                    self.b.ins().scalar_to_vector(types::F64X2, x)
                };
                let r = self.b.ins().band(ge, then);
                self.b.ins().extractlane(r, 0)
            }
            Func::Sin | Func::Cos => {
                let callee = if f == Func::Sin { self.sin } else { self.cos };
                let call = self.b.ins().call(callee, &[x]);
                self.b.inst_results(call)[0]
            }
            _ => unreachable!("only unary functions have one operand"),
        }
    }
}
