//! Local evaluation on a thread pool, each walk under a panic guard.

use super::*;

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
}

/// The per-job function of [`LocalEvaluator`].
type GuardedJob = Box<dyn Fn(&Batch<'_>, usize) -> Evaluation + Send + Sync>;

/// Local evaluation: gp-core's [`gp_core::RayonEvaluator`] on a pool of its own, each group
/// under [`guarded_evaluate`].
pub struct LocalEvaluator {
    inner: gp_core::RayonEvaluator<GuardedJob>,
    threads: usize,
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
        let job: GuardedJob = Box::new(move |batch: &Batch<'_>, i: usize| {
            let (e, failure) =
                guarded_evaluate(&problem, batch.groups[i], batch.horizon, batch.case(i));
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
        })
    }
}

impl Evaluator for LocalEvaluator {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        self.inner.evaluate(batch)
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
}
