//! Compilation to a small stack machine, and its evaluation.

use std::sync::Arc;

use super::ast::{BinOp, Func, Kind, Node, SplineKind};
use super::error::{DomainError, ExprError, Span};
use super::functions;
use super::spline::{SplineTable, SplineTables};

/// One instruction. `u32` fields index the span table (for errors) or the spline
/// tables; `K` marks a constant operand folded into the instruction (`MulK(c)`:
/// `top = top * c`, `KSub(c)`: `top = c - top`).
#[derive(Debug, Clone, Copy)]
enum Op {
    Const(f64),
    Time,
    Add,
    Sub,
    Mul,
    Div(u32),
    Pow(u32),
    Neg,
    AddK(f64),
    SubK(f64),
    MulK(f64),
    /// Division by a non-zero constant.
    DivK(f64),
    PowK(f64, u32),
    PowI(i32, u32),
    KSub(f64),
    KDiv(f64, u32),
    KPow(f64, u32),
    Sin,
    Cos,
    F1(Func, u32),
    F2(Func, u32),
    /// A function of `argc` arguments.
    Call(Func, u16, u32),
    /// Spline of the given kind and derivative order over table `u32`.
    Spline(SplineKind, u8, u32),
    /// Pops the condition; falls through when negative, else jumps to the first target
    /// when zero and to the second when positive.
    Branch(u32, u32),
    Jump(u32),
}

/// Stack slots kept on the machine stack; deeper expressions use a heap buffer.
const INLINE_STACK: usize = 16;

/// An expression compiled for repeated evaluation: a flat instruction list with
/// constants folded and spline tables resolved. Evaluating allocates nothing (unless
/// the expression needs more than 14 stack slots, which takes deeply nested arguments) and never panics.
///
/// It is immutable, `Send` and `Sync`: threads can share one.
#[derive(Debug, Clone)]
pub struct CompiledExpr {
    ops: Vec<Op>,
    spans: Vec<Span>,
    /// The span of the node each instruction computes (for a non-finite result).
    op_spans: Vec<Span>,
    tables: Vec<Arc<SplineTable>>,
    stack_size: usize,
    /// The tree, to name the sub-expression of a non-finite result.
    tree: Arc<Node>,
}

struct Compiler<'t> {
    ops: Vec<Op>,
    spans: Vec<Span>,
    op_spans: Vec<Span>,
    /// The span of the node being compiled.
    cur: Span,
    available: &'t SplineTables,
    tables: Vec<Arc<SplineTable>>,
    names: Vec<String>,
    depth: usize,
    max_depth: usize,
}

/// Compiles `node`, resolving its spline tables in `tables`.
pub(crate) fn compile(node: &Node, tables: &SplineTables) -> Result<CompiledExpr, ExprError> {
    let mut c = Compiler {
        ops: Vec::new(),
        spans: Vec::new(),
        op_spans: Vec::new(),
        cur: node.span,
        available: tables,
        tables: Vec::new(),
        names: Vec::new(),
        depth: 0,
        max_depth: 0,
    };
    c.node(node)?;
    Ok(CompiledExpr {
        ops: c.ops,
        spans: c.spans,
        op_spans: c.op_spans,
        tables: c.tables,
        stack_size: c.max_depth + 2,
        tree: Arc::new(node.clone()),
    })
}

fn binop_value(op: BinOp, a: f64, b: f64) -> Result<f64, DomainError> {
    match op {
        BinOp::Add => Ok(a + b),
        BinOp::Sub => Ok(a - b),
        BinOp::Mul => Ok(a * b),
        BinOp::Div => functions::div(a, b),
        BinOp::Pow => functions::pow(a, b),
    }
}

impl Compiler<'_> {
    fn emit(&mut self, op: Op, delta: isize) {
        self.ops.push(op);
        self.op_spans.push(self.cur);
        self.depth = self.depth.saturating_add_signed(delta);
        self.max_depth = self.max_depth.max(self.depth);
    }

    fn span(&mut self, span: Span) -> u32 {
        self.spans.push(span);
        (self.spans.len() - 1) as u32
    }

    /// Emits a constant and reports it as such.
    fn constant(&mut self, v: f64) -> Option<f64> {
        self.emit(Op::Const(v), 1);
        Some(v)
    }

    /// Removes the last `n` instructions, which are constants.
    fn pop_consts(&mut self, n: usize) {
        self.ops.truncate(self.ops.len().saturating_sub(n));
        self.op_spans.truncate(self.ops.len());
        self.depth = self.depth.saturating_sub(n);
    }

    /// Emits code leaving the value of `n` on the stack; returns its value when that
    /// code is a single constant (the last instruction).
    fn node(&mut self, n: &Node) -> Result<Option<f64>, ExprError> {
        let outer = std::mem::replace(&mut self.cur, n.span);
        let result = self.node_here(n);
        self.cur = outer;
        result
    }

    fn node_here(&mut self, n: &Node) -> Result<Option<f64>, ExprError> {
        Ok(match &n.kind {
            Kind::Num { .. } => self.constant(n.num_value().unwrap_or(f64::NAN)),
            Kind::Const(c) => self.constant(c.value()),
            Kind::Time => {
                self.emit(Op::Time, 1);
                None
            }
            Kind::Neg(a) => match self.node(a)? {
                Some(v) => {
                    self.pop_consts(1);
                    self.constant(-v)
                }
                None => {
                    self.emit(Op::Neg, 0);
                    None
                }
            },
            Kind::Binary(op, l, r) => self.binary(*op, l, r, n.span)?,
            Kind::Call(Func::If, args) if args.len() == 4 => self.branch(args)?,
            Kind::Call(func, args) => self.call(*func, args, n.span)?,
            Kind::Spline {
                kind,
                x,
                table,
                order,
                ..
            } => {
                let index = self.table(table, n.span)?;
                match self.node(x)? {
                    Some(v) => {
                        self.pop_consts(1);
                        let value = self.tables[index as usize].eval(*kind, v, *order);
                        self.constant(value)
                    }
                    None => {
                        self.emit(Op::Spline(*kind, *order, index), 0);
                        None
                    }
                }
            }
        })
    }

    fn table(&mut self, name: &str, span: Span) -> Result<u32, ExprError> {
        let upper = name.to_ascii_uppercase();
        if let Some(i) = self.names.iter().position(|n| *n == upper) {
            return Ok(i as u32);
        }
        let table = self
            .available
            .get(name)
            .ok_or_else(|| ExprError::UnknownTable {
                name: name.to_string(),
                span,
            })?;
        self.tables.push(Arc::clone(table));
        self.names.push(upper);
        Ok((self.tables.len() - 1) as u32)
    }

    fn binary(
        &mut self,
        op: BinOp,
        l: &Node,
        r: &Node,
        span: Span,
    ) -> Result<Option<f64>, ExprError> {
        let lc = self.node(l)?;
        if lc.is_some() {
            self.pop_consts(1);
        }
        let rc = self.node(r)?;
        match (lc, rc) {
            (Some(a), Some(b)) => {
                self.pop_consts(1);
                if let Ok(v) = binop_value(op, a, b) {
                    if v.is_finite() {
                        return Ok(self.constant(v));
                    }
                }
                self.emit(Op::Const(a), 1);
                self.emit(Op::Const(b), 1);
                let s = self.span(span);
                self.emit(generic(op, s), -1);
            }
            (None, Some(b)) => {
                self.pop_consts(1);
                let s = self.span(span);
                let fused = match op {
                    BinOp::Add => Some(Op::AddK(b)),
                    BinOp::Sub => Some(Op::SubK(b)),
                    BinOp::Mul => Some(Op::MulK(b)),
                    BinOp::Div if b != 0.0 => Some(Op::DivK(b)),
                    BinOp::Div => None,
                    BinOp::Pow if b == b.trunc() && b.abs() <= f64::from(i32::MAX) => {
                        Some(Op::PowI(b as i32, s))
                    }
                    BinOp::Pow => Some(Op::PowK(b, s)),
                };
                match fused {
                    Some(op) => self.emit(op, 0),
                    None => {
                        self.emit(Op::Const(b), 1);
                        self.emit(generic(op, s), -1);
                    }
                }
            }
            (Some(a), None) => {
                let s = self.span(span);
                let fused = match op {
                    BinOp::Add => Op::AddK(a),
                    BinOp::Sub => Op::KSub(a),
                    BinOp::Mul => Op::MulK(a),
                    BinOp::Div => Op::KDiv(a, s),
                    BinOp::Pow => Op::KPow(a, s),
                };
                self.emit(fused, 0);
            }
            (None, None) => {
                let s = self.span(span);
                self.emit(generic(op, s), -1);
            }
        }
        Ok(None)
    }

    /// IF(e1: e2, e3, e4), evaluating only the branch taken.
    fn branch(&mut self, args: &[Node]) -> Result<Option<f64>, ExprError> {
        if let Some(c) = self.node(&args[0])? {
            self.pop_consts(1);
            let pick = if c < 0.0 {
                1
            } else if c == 0.0 {
                2
            } else {
                3
            };
            return self.node(&args[pick]);
        }
        let branch_at = self.ops.len();
        self.emit(Op::Branch(0, 0), -1);
        let base = self.depth;
        self.node(&args[1])?;
        let jump_neg = self.ops.len();
        self.emit(Op::Jump(0), 0);
        let zero_at = self.ops.len() as u32;
        self.depth = base;
        self.node(&args[2])?;
        let jump_zero = self.ops.len();
        self.emit(Op::Jump(0), 0);
        let pos_at = self.ops.len() as u32;
        self.depth = base;
        self.node(&args[3])?;
        let end = self.ops.len() as u32;
        self.ops[branch_at] = Op::Branch(zero_at, pos_at);
        self.ops[jump_neg] = Op::Jump(end);
        self.ops[jump_zero] = Op::Jump(end);
        self.depth = base + 1;
        Ok(None)
    }

    fn call(&mut self, func: Func, args: &[Node], span: Span) -> Result<Option<f64>, ExprError> {
        let mut all_const = true;
        for arg in args {
            all_const &= self.node(arg)?.is_some();
        }
        let argc = args.len();
        if all_const {
            let start = self.ops.len().saturating_sub(argc);
            let values: Vec<f64> = self.ops[start..]
                .iter()
                .map(|op| match op {
                    Op::Const(v) => *v,
                    _ => f64::NAN,
                })
                .collect();
            if let Ok(v) = functions::call(func, &values) {
                if v.is_finite() {
                    self.pop_consts(argc);
                    return Ok(self.constant(v));
                }
            }
        }
        let s = self.span(span);
        match (func, argc) {
            (Func::Sin, 1) => self.emit(Op::Sin, 0),
            (Func::Cos, 1) => self.emit(Op::Cos, 0),
            (_, 1) => self.emit(Op::F1(func, s), 0),
            (_, 2) => self.emit(Op::F2(func, s), -1),
            _ => self.emit(Op::Call(func, argc as u16, s), 1 - argc as isize),
        }
        Ok(None)
    }
}

fn generic(op: BinOp, span: u32) -> Op {
    match op {
        BinOp::Add => Op::Add,
        BinOp::Sub => Op::Sub,
        BinOp::Mul => Op::Mul,
        BinOp::Div => Op::Div(span),
        BinOp::Pow => Op::Pow(span),
    }
}

impl CompiledExpr {
    /// The value at `time`.
    #[inline]
    ///
    /// A result that is not finite (an overflow: `10**400`, `EXP(1000*TIME)` at 1 s) is
    /// [`ExprError::NotFinite`], naming the first sub-expression that overflowed.
    pub fn eval(&self, time: f64) -> Result<f64, ExprError> {
        let v = self.eval_with::<false>(time)?;
        if v.is_finite() {
            Ok(v)
        } else {
            self.diagnose(time, v)
        }
    }

    fn eval_with<const CHECK: bool>(&self, time: f64) -> Result<f64, ExprError> {
        if self.stack_size <= INLINE_STACK {
            let mut stack = [0.0; INLINE_STACK];
            self.run::<CHECK>(time, &mut stack)
        } else {
            let mut stack = vec![0.0; self.stack_size];
            self.run::<CHECK>(time, &mut stack)
        }
    }

    /// Runs again checking every instruction, for the first non-finite value.
    #[cold]
    fn diagnose(&self, time: f64, value: f64) -> Result<f64, ExprError> {
        match self.eval_with::<true>(time) {
            Err(e) => Err(e),
            Ok(_) => Err(self.not_finite(value, self.tree.span)),
        }
    }

    #[cold]
    fn not_finite(&self, value: f64, span: Span) -> ExprError {
        let expression = self
            .tree
            .find_span(span)
            .map_or_else(String::new, |n| super::print::node_text(n, 0));
        ExprError::NotFinite {
            value,
            expression: shorten(&expression),
            span,
        }
    }

    /// Number of instructions (a measure of evaluation cost).
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// True for an empty program (never produced by compilation).
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    #[cold]
    fn domain(&self, error: DomainError, span: u32) -> ExprError {
        ExprError::Domain {
            error,
            span: self.spans.get(span as usize).copied().unwrap_or_default(),
        }
    }

    /// Runs the program. `top` caches the top of the stack; `stack[..sp]` holds the
    /// values below it (the first slot is a dummy).
    // The interpreter kernel kept whole: one `match` over the opcodes with the stack pointer,
    // program counter and cached top in locals, so each drive function evaluated every
    // simulation step runs without calls, allocation or indirection per instruction.
    fn run<const CHECK: bool>(&self, time: f64, stack: &mut [f64]) -> Result<f64, ExprError> {
        let ops = &self.ops[..];
        let mut top: f64 = 0.0;
        let mut sp = 0;
        let mut pc = 0;
        while let Some(&op) = ops.get(pc) {
            if CHECK && pc > 0 && !top.is_finite() {
                let span = self.op_spans.get(pc - 1).copied().unwrap_or_default();
                return Err(self.not_finite(top, span));
            }
            pc += 1;
            match op {
                Op::Const(c) => {
                    stack[sp] = top;
                    sp += 1;
                    top = c;
                }
                Op::Time => {
                    stack[sp] = top;
                    sp += 1;
                    top = time;
                }
                Op::Add => {
                    sp -= 1;
                    top += stack[sp];
                }
                Op::Sub => {
                    sp -= 1;
                    top = stack[sp] - top;
                }
                Op::Mul => {
                    sp -= 1;
                    top *= stack[sp];
                }
                Op::Div(s) => {
                    sp -= 1;
                    top = functions::div(stack[sp], top).map_err(|e| self.domain(e, s))?;
                }
                Op::Pow(s) => {
                    sp -= 1;
                    top = functions::pow(stack[sp], top).map_err(|e| self.domain(e, s))?;
                }
                Op::Neg => top = -top,
                Op::AddK(k) => top += k,
                Op::SubK(k) => top -= k,
                Op::MulK(k) => top *= k,
                Op::DivK(k) => top /= k,
                Op::PowK(k, s) => top = functions::pow(top, k).map_err(|e| self.domain(e, s))?,
                Op::PowI(n, s) => top = functions::powi(top, n).map_err(|e| self.domain(e, s))?,
                Op::KSub(k) => top = k - top,
                Op::KDiv(k, s) => top = functions::div(k, top).map_err(|e| self.domain(e, s))?,
                Op::KPow(k, s) => top = functions::pow(k, top).map_err(|e| self.domain(e, s))?,
                Op::Sin => top = top.sin(),
                Op::Cos => top = top.cos(),
                Op::F1(f, s) => top = functions::call1(f, top).map_err(|e| self.domain(e, s))?,
                Op::F2(f, s) => {
                    sp -= 1;
                    top = functions::call2(f, stack[sp], top).map_err(|e| self.domain(e, s))?;
                }
                Op::Call(f, argc, s) => {
                    let argc = usize::from(argc);
                    stack[sp] = top;
                    let args = &stack[sp + 1 - argc..=sp];
                    top = functions::call(f, args).map_err(|e| self.domain(e, s))?;
                    sp -= argc - 1;
                }
                Op::Spline(kind, order, t) => {
                    if let Some(table) = self.tables.get(t as usize) {
                        top = table.eval(kind, top, order);
                    }
                }
                Op::Branch(zero, pos) => {
                    let c = top;
                    sp -= 1;
                    top = stack[sp];
                    if c < 0.0 {
                        // fall through to the negative branch
                    } else if c == 0.0 {
                        pc = zero as usize;
                    } else {
                        pc = pos as usize;
                    }
                }
                Op::Jump(target) => pc = target as usize,
            }
        }
        if CHECK && !top.is_finite() {
            let span = self
                .op_spans
                .get(pc.saturating_sub(1))
                .copied()
                .unwrap_or_default();
            return Err(self.not_finite(top, span));
        }
        Ok(top)
    }
}

/// At most 60 characters of `text`, with an ellipsis when cut.
fn shorten(text: &str) -> String {
    if text.chars().count() <= 60 {
        text.to_string()
    } else {
        let head: String = text.chars().take(57).collect();
        format!("{head}...")
    }
}

/// The time at which to evaluate, and the spline tables CUBSPL and AKISPL refer to.
#[derive(Debug, Clone, Copy)]
pub struct EvalContext<'a> {
    /// Simulation time, s.
    pub time: f64,
    /// Tables by name.
    pub tables: &'a SplineTables,
}

impl EvalContext<'static> {
    /// `time` with no spline tables.
    pub fn at(time: f64) -> Self {
        EvalContext {
            time,
            tables: SplineTables::empty(),
        }
    }
}

impl<'a> EvalContext<'a> {
    /// `time` with the given tables.
    pub fn new(time: f64, tables: &'a SplineTables) -> Self {
        EvalContext { time, tables }
    }
}
