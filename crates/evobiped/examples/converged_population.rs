//! Turn a run folder after generation 0 into a converged population for timing late
//! generations (issue 19): every group's evolved networks are replaced by the fixed
//! controller's (`problem.fixed_from`), so `evobiped evolve --resume DIR` breeds the next
//! generation from copies of that controller: crossover children and mutants of a walker, as a
//! population is once it has converged. The stale evaluations do not matter, as every parent
//! is the same group. For scripts/replay_utilisation.py's late-generation figures only; the
//! run folder is no longer a run of its configuration afterwards.
//!
//! `cargo run --release -p evobiped --example converged_population -- DIR`

use evobiped::evolve::{prepare, EvolveArgs};

fn main() -> anyhow::Result<()> {
    let dir = std::env::args()
        .nth(1)
        .ok_or_else(|| anyhow::anyhow!("usage: converged_population RUN_DIR"))?;
    let session = prepare(&EvolveArgs {
        resume: Some(dir.into()),
        ..Default::default()
    })?;
    let fixed = session
        .fixed
        .as_ref()
        .ok_or_else(|| anyhow::anyhow!("the run has no problem.fixed_from controller"))?;
    let mut ck = session.engine.checkpoint();
    ck.run_tag = session.run_tag;
    let evolved: Vec<usize> = (0..ck.state.frozen.len())
        .filter(|&k| ck.state.frozen[k].is_none())
        .collect();
    for g in &mut ck.state.population {
        for &k in &evolved {
            g.trees[k] = fixed.networks[k].clone();
        }
    }
    ck.save(&session.dir.checkpoint_path())?;
    println!(
        "{}: {} groups now carry the fixed controller's networks {:?}",
        session.dir.path.display(),
        ck.state.population.len(),
        evolved
    );
    Ok(())
}
