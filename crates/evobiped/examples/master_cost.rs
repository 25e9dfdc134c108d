//! The master's own work per generation, stage by stage, for a configuration (issue 19):
//! breeding with statistics (`Engine::step` with an instant evaluator that replays recorded
//! fitnesses), the checkpoint snapshot, `best.ctl`, encoding the checkpoint and the jobs.
//!
//! `cargo run --release -p evobiped --example master_cost -- configs/paper.toml [GENERATIONS]`
//!
//! The evaluator scores each group by a hash of its structure (deterministic, no walk), so the
//! population evolves like a real one in size but not in fitness; what is timed is the
//! master's bookkeeping, which does not depend on the fitness values.

use evobiped::evolve::{best_ctl, prepare, EvolveArgs};
use gp_core::{Batch, EvalError, Evaluation, Evaluator};
use std::time::Instant;

struct Instant0;

impl Evaluator for Instant0 {
    fn evaluate(&mut self, batch: &Batch<'_>) -> Result<Vec<Evaluation>, EvalError> {
        Ok(batch
            .groups
            .iter()
            .map(|g| {
                let h = g.total_nodes() as f64;
                Evaluation::new(h.sin() * 100.0)
                    .with_score("steps", 0.0)
                    .with_score("distance", 0.0)
            })
            .collect())
    }
}

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let config = args.next().unwrap_or_else(|| "configs/paper.toml".into());
    let gens: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(10);
    let out = std::env::temp_dir().join(format!("evobiped-master-cost-{}", std::process::id()));
    let mut session = prepare(&EvolveArgs {
        config: Some(config.into()),
        out: Some(out.clone()),
        ..Default::default()
    })?;
    let mut ev = Instant0;
    session
        .engine
        .init(&mut ev)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    println!("gen  breed_ms  stats_ms  step_ms  checkpoint_clone_ms  best_ctl_ms  checkpoint_bytes_ms  KB  jobs_encode_ms");
    for _ in 0..gens {
        let e = &session.engine;
        let s = e.state();
        let fitness: Vec<f64> = s.evaluations.iter().map(|e| e.fitness).collect();
        let frozen: Vec<bool> = s.frozen.iter().map(Option::is_some).collect();
        let t = Instant::now();
        let kids = gp_core::engine::breed(
            e.config(),
            e.primitive_sets(),
            &frozen,
            &s.population,
            &fitness,
            s.seed,
            s.generation + 1,
        );
        let breed = t.elapsed();
        let t = Instant::now();
        std::hint::black_box(gp_core::GenerationStats::compute(
            s.generation,
            &s.population,
            &s.evaluations,
            s.population.len(),
        ));
        let stats = t.elapsed();
        drop(kids);
        let t = Instant::now();
        session
            .engine
            .step(&mut ev)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        let step = t.elapsed();
        let t = Instant::now();
        let ck = session.engine.checkpoint();
        let clone = t.elapsed();
        let t = Instant::now();
        let best = best_ctl(&session);
        let bc = t.elapsed();
        let t = Instant::now();
        let bytes = ck.to_bytes().map_err(|e| anyhow::anyhow!("{e}"))?;
        let enc = t.elapsed();
        let t = Instant::now();
        let mut total = 0;
        for g in &session.engine.state().population {
            let v = bincode::serde::encode_to_vec(g, bincode::config::standard())?;
            total += v.len();
        }
        let jobs = t.elapsed();
        std::hint::black_box((best, total));
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        println!(
            "{:3} {:9.2} {:9.2} {:8.2} {:20.2} {:12.2} {:20.2} {:4} {:14.2}",
            session.engine.state().generation,
            ms(breed),
            ms(stats),
            ms(step),
            ms(clone),
            ms(bc),
            ms(enc),
            bytes.len() / 1024,
            ms(jobs)
        );
    }
    let _ = std::fs::remove_dir_all(&out);
    Ok(())
}
