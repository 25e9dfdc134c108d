//! Local evaluation on a thread pool, each walk under a panic guard, and the per-walk records
//! both evaluators keep for `walks.jsonl`.

use super::*;
use std::sync::Mutex;

/// The evaluation of a group that could not be scored (its simulation panicked): NaN fitness,
/// which ranks below every other, and the score `failed = 1`.
pub fn failed_evaluation() -> Evaluation {
    Evaluation::new(f64::NAN).with_score(score::FAILED, 1.0)
}

/// Evaluate one group with the batch's horizon, turning a panic into [`failed_evaluation`]
/// and its message.
pub fn guarded_evaluate(
    problem: &WalkProblem,
    group: &Group,
    horizon: Option<f64>,
    case: u32,
) -> (Evaluation, Option<String>) {
    guarded(|| problem.evaluate_case(group, horizon, case))
}

/// Run an evaluation, turning a panic into [`failed_evaluation`] and the panic's message.
pub fn guarded(evaluate: impl FnOnce() -> Evaluation) -> (Evaluation, Option<String>) {
    match catch_unwind(AssertUnwindSafe(evaluate)) {
        Ok(e) => (e, None),
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "non-string panic".to_string());
            (failed_evaluation(), Some(msg))
        }
    }
}

/// An evaluator that also reports wall-clock figures for `timings.jsonl`.
pub trait RunEvaluator: Evaluator {
    /// `local` or `mpi`.
    fn mode(&self) -> &'static str;
    /// Threads (local) or worker ranks (MPI).
    fn parallelism(&self) -> usize;
    /// Figures gathered since the last call (e.g. the master's busy time), as JSON fields.
    fn take_timing(&mut self) -> serde_json::Map<String, serde_json::Value>;
    /// The batches evaluated since the last call, each walk's duration and who ran it.
    fn take_walks(&mut self) -> Vec<BatchWalks>;
}

/// One evaluated batch as `walks.jsonl` records it: when it started and ended on the
/// evaluator's clock (which starts again in a resumed process: `pid` tells the processes
/// apart) and, per job in batch order, the group's size (the MPI master's dispatch
/// key: longest-expected first, by total node count, ties in batch order), the walk's wall
/// duration and the worker that ran it. Wall-clock only: never part of a result.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BatchWalks {
    /// Generation the batch belongs to.
    pub generation: u64,
    /// When `evaluate` was called, s since the evaluator was made.
    pub start: f64,
    /// When the first job went out, s (MPI: after encoding the first jobs; local: `start`).
    pub dispatch: f64,
    /// When the last result came in, s.
    pub end: f64,
    /// Total node count of each job's group.
    pub nodes: Vec<u32>,
    /// Wall duration of each job's walk, us (measured where it ran).
    pub micros: Vec<u64>,
    /// Who ran each job: the worker's MPI rank, or the local pool's thread index.
    pub worker: Vec<u32>,
    /// The master's dispatch order ([`dispatch_order`]; in local mode the order the master would
    /// have used), job indices.
    pub order: Vec<u32>,
}

impl BatchWalks {
    /// The record of `batch`, started at `start`: each group's size and the dispatch order
    /// ([`dispatch_order`]) filled in, durations and workers zero until the walks come back.
    pub fn for_batch(batch: &Batch<'_>, start: f64) -> BatchWalks {
        let n = batch.groups.len();
        let nodes: Vec<u32> = batch
            .groups
            .iter()
            .map(|g| g.total_nodes() as u32)
            .collect();
        let order = dispatch_order(&nodes)
            .into_iter()
            .map(|i| i as u32)
            .collect();
        BatchWalks {
            generation: batch.generation,
            start,
            dispatch: start,
            end: start,
            nodes,
            micros: vec![0; n],
            worker: vec![0; n],
            order,
        }
    }

    /// The `walks.jsonl` line of the `batch`-th batch of its generation (times rounded to
    /// microseconds).
    pub fn to_json(&self, batch: usize) -> serde_json::Value {
        let us = |s: f64| (s * 1e6).round() / 1e6;
        serde_json::json!({
            "generation": self.generation,
            "batch": batch,
            "pid": std::process::id(),
            "start": us(self.start),
            "dispatch": us(self.dispatch),
            "end": us(self.end),
            "nodes": self.nodes,
            "us": self.micros,
            "worker": self.worker,
            "order": self.order,
        })
    }
}

/// The `walks.jsonl` lines of a generation's batches, numbered from 0.
pub fn walks_lines(batches: &[BatchWalks]) -> Vec<serde_json::Value> {
    batches
        .iter()
        .enumerate()
        .map(|(i, b)| b.to_json(i))
        .collect()
}

/// The order the MPI master hands a batch's jobs out in: longest-expected first, the expected
/// cost of a group being its total node count (the compiled feedback networks run every 0.5 ms
/// step); a stable sort, so equal sizes keep batch order and the schedule is reproducible. The
/// order changes only how long a generation takes, never its results (they are placed by batch
/// index). The local evaluator records it too, so `scripts/replay_utilisation.py` replays a
/// local run with the master's schedule. (Ordering by the parent's measured walk time instead
/// was tried for issue 19: better by 1-2 points on early generations, worse by 6 on the late
/// ones, see cluster/README.md.)
pub fn dispatch_order(nodes: &[u32]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..nodes.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(nodes[i]));
    order
}

/// Microseconds in `d`, saturating.
pub(crate) fn micros(d: std::time::Duration) -> u64 {
    d.as_micros().min(u64::MAX as u128) as u64
}

/// The per-job function of [`LocalEvaluator`].
type GuardedJob = Box<dyn Fn(&Batch<'_>, usize) -> Evaluation + Send + Sync>;

/// Local evaluation: gp-core's [`gp_core::RayonEvaluator`] on a pool of its own, each group
/// under [`guarded_evaluate`].
pub struct LocalEvaluator {
    inner: gp_core::RayonEvaluator<GuardedJob>,
    threads: usize,
    /// The clock `walks.jsonl` times are measured on.
    origin: Instant,
    /// (job, duration us, thread) of each walk of the batch being evaluated.
    current: Arc<Mutex<Vec<(usize, u64, u32)>>>,
    /// Batches evaluated since the last [`RunEvaluator::take_walks`].
    walks: Vec<BatchWalks>,
}

impl LocalEvaluator {
    /// A pool of `threads` threads (default: all cores).
    pub fn new(problem: Arc<WalkProblem>, threads: Option<usize>) -> Result<LocalEvaluator> {
        let threads = threads.unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        });
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("eval-{i}"))
            .build()
            .context("cannot start the evaluation thread pool")?;
        let current = Arc::new(Mutex::new(Vec::new()));
        let record = Arc::clone(&current);
        let job: GuardedJob = Box::new(move |batch: &Batch<'_>, i: usize| {
            let t = Instant::now();
            let (e, failure) =
                guarded_evaluate(&problem, batch.groups[i], batch.horizon, batch.case(i));
            let thread = rayon::current_thread_index().unwrap_or(0) as u32;
            record
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .push((i, micros(t.elapsed()), thread));
            if let Some(msg) = failure {
                tracing::warn!(
                    "generation {} group {}: simulation panicked ({msg}); scored as failed",
                    batch.generation,
                    batch.indices[i]
                );
            }
            e
        });
        Ok(LocalEvaluator {
            inner: gp_core::RayonEvaluator::per_job(job, Some(Arc::new(pool))),
            threads,
            origin: Instant::now(),
            current,
            walks: Vec::new(),
        })
    }
}

impl Evaluator for LocalEvaluator {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        // The record carries the order the MPI master would have used (the pool takes jobs in
        // its own).
        let mut record = BatchWalks::for_batch(batch, self.origin.elapsed().as_secs_f64());
        let out = self.inner.evaluate(batch);
        record.end = self.origin.elapsed().as_secs_f64();
        let mut current = self.current.lock().unwrap_or_else(|p| p.into_inner());
        for (i, us, thread) in current.drain(..) {
            record.micros[i] = us;
            record.worker[i] = thread;
        }
        drop(current);
        self.walks.push(record);
        out
    }
}

impl RunEvaluator for LocalEvaluator {
    fn mode(&self) -> &'static str {
        "local"
    }
    fn parallelism(&self) -> usize {
        self.threads
    }
    fn take_timing(&mut self) -> serde_json::Map<String, serde_json::Value> {
        serde_json::Map::new()
    }
    fn take_walks(&mut self) -> Vec<BatchWalks> {
        std::mem::take(&mut self.walks)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panicking_evaluation_is_scored_as_failed() {
        let (e, failure) = guarded(|| Evaluation::new(3.0));
        assert_eq!((e.fitness, failure), (3.0, None));
        let (e, failure) = guarded(|| panic!("simulation blew up at step {}", 7));
        assert!(e.fitness.is_nan());
        assert_eq!(e.scores["failed"], 1.0);
        assert_eq!(failure.as_deref(), Some("simulation blew up at step 7"));
        let (_, failure) = guarded(|| std::panic::panic_any(5u8));
        assert_eq!(failure.as_deref(), Some("non-string panic"));
    }

    /// A group of `k` one-node trees (total node count `k`).
    fn group(k: usize) -> Group {
        Group::new(vec![gp_core::Tree::leaf(gp_core::NodeKind::Const(1.0)); k])
    }

    #[test]
    fn jobs_go_out_largest_first_ties_in_batch_order() {
        let (a, b, c, d) = (group(1), group(3), group(2), group(3));
        let groups = [&a, &b, &c, &d];
        let batch = Batch {
            seed: 1,
            generation: 0,
            indices: &[0, 1, 2, 3],
            groups: &groups,
            horizon: None,
            cases: &[],
        };
        let record = BatchWalks::for_batch(&batch, 0.0);
        assert_eq!(record.nodes, [1, 3, 2, 3]);
        assert_eq!(record.order, [1, 3, 2, 0]);
        assert_eq!(dispatch_order(&record.nodes), [1, 3, 2, 0]);
    }
}
