//! One generation's breeding (selection + operators, no evaluation) at the paper's scale:
//! 1 000 groups of 12 trees over a 121-variable primitive set with `+ - * H K` and an ERC.
//!
//! Run: `cargo bench -p gp-core --bench breeding` (short measurement: the machine is shared).
//! Measured 2026-12-13 on the shared 2-core dev machine: 2.7-3.4 ms per generation
//! (population after 3 generations, about 143 000 nodes).

// `criterion_group!` generates an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use gp_core::engine::breed;
use gp_core::group::group_hash;
use gp_core::{Engine, Evaluation, GpConfig, Group, PrimitiveSet, SerialEvaluator};
use std::hint::black_box;
use std::time::Duration;

fn setup() -> (GpConfig, Vec<PrimitiveSet>, Vec<Group>, Vec<f64>) {
    let names: Vec<String> = (0..121).map(|i| format!("v{i}")).collect();
    let prims = PrimitiveSet::new(names, PrimitiveSet::paper_functions(), Some((-1.0, 1.0)));
    let prims = vec![prims; 12];
    let config = GpConfig::default();
    // Pseudo-random but deterministic fitness, so selection has a spread of values to work on.
    let fitness_of = |g: &Group| Evaluation::new((group_hash(g) % 10_000) as f64 - 2_000.0);
    let mut engine = Engine::new(config.clone(), prims.clone(), 1).expect("valid set-up");
    let mut ev = SerialEvaluator(fitness_of);
    engine.init(&mut ev).expect("init");
    // A few generations so tree shapes are those of a running population, not only the ramp.
    for _ in 0..3 {
        engine.step(&mut ev).expect("step");
    }
    let state = engine.state();
    let fitness = state.evaluations.iter().map(|e| e.fitness).collect();
    (config, prims, state.population.clone(), fitness)
}

fn breeding(c: &mut Criterion) {
    let (config, prims, population, fitness) = setup();
    let frozen = vec![false; 12];
    let nodes: usize = population.iter().map(Group::total_nodes).sum();
    eprintln!("population: 1000 groups x 12 trees, {nodes} nodes in all");
    c.bench_function("breed 1000 groups x 12 trees (121 vars)", |b| {
        let mut generation = 4;
        b.iter(|| {
            generation += 1;
            black_box(breed(
                &config,
                &prims,
                &frozen,
                &population,
                &fitness,
                1,
                generation,
            ))
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = breeding
}
criterion_main!(benches);
