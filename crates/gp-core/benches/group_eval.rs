//! Evaluating a group of 12 trees against one input vector, as the walker does every 0.5 ms
//! simulation step: the compiled [`GroupTape`] against the reference `Tree::eval`.
//!
//! Groups of 12 random trees over `+ - * H K` and 121 variables, with about 100, 300, 1000 and
//! 3000 nodes in all. Criterion's throughput is in nodes per second; ns per node is its inverse.
//! The inputs rotate through 64 random vectors so the predictor cannot learn one outcome of
//! every `H` and `K`. `compile_batched` measures compiling the group (its throughput figure is
//! nodes compiled per second). Run: `cargo bench -p gp-core --bench group_eval`; with
//! `--features jit` also the native kernel and its compile time (`native`, `compile_native`).

// `criterion_group!` generates undocumented public functions.
#![allow(missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::{random_inputs, random_tree_of_size, Gen};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use gp_core::tape::{GroupTape, Kernel, TapeScratch};
use gp_core::Tree;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

const NUM_VARS: u16 = 121;
const TREES: usize = 12;

/// 12 random trees whose sizes sum to `total`.
fn group(rng: &mut ChaCha8Rng, total: usize) -> Vec<Tree> {
    let g = Gen {
        const_prob: 0.15,
        ..Gen::paper(NUM_VARS)
    };
    // Random sizes around total / 12, adjusted so they sum to `total` exactly.
    let mean = total / TREES;
    let mut sizes: Vec<usize> = (0..TREES)
        .map(|_| rng.random_range(mean / 2..=mean * 3 / 2).max(1))
        .collect();
    let sum: usize = sizes.iter().sum();
    if sum < total {
        sizes[0] += total - sum;
    } else {
        let mut excess = sum - total;
        for s in sizes.iter_mut() {
            let cut = excess.min(*s - 1);
            *s -= cut;
            excess -= cut;
        }
    }
    sizes
        .iter()
        .map(|&n| random_tree_of_size(rng, &g, n))
        .collect()
}

fn bench_group_eval(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let inputs: Vec<Vec<f64>> = (0..64)
        .map(|_| random_inputs(&mut rng, NUM_VARS as usize, false))
        .collect();
    let mut bench = c.benchmark_group("group_eval");
    for total in [100, 300, 1000, 3000] {
        let trees = group(&mut rng, total);
        let nodes: usize = trees.iter().map(Tree::len).sum();
        let depth = trees.iter().map(Tree::depth).max().unwrap_or(0);
        bench.throughput(Throughput::Elements(nodes as u64));
        let mut out = vec![0.0; TREES];
        let mut step = 0usize;
        #[allow(unused_mut)]
        let mut kernels = vec![
            ("sequential", Kernel::Sequential),
            ("batched", Kernel::Batched),
        ];
        #[cfg(feature = "jit")]
        kernels.push(("native", Kernel::Native));
        for (name, kernel) in kernels {
            let tape = GroupTape::compile_with(&trees, kernel);
            let mut scratch = TapeScratch::for_tape(&tape);
            eprintln!(
                "{name}: group of {nodes} nodes, max depth {depth}: {} function nodes, {} slots",
                tape.len(),
                tape.slots_used()
            );
            bench.bench_function(BenchmarkId::new(name, nodes), |b| {
                b.iter(|| {
                    step = step.wrapping_add(1);
                    let x = &inputs[step % inputs.len()];
                    tape.eval(black_box(x), &mut out, &mut scratch)
                        .expect("inputs cover every variable");
                    black_box(&out);
                })
            });
        }
        // Compilation cost (per individual, amortised over 10^4-10^5 steps).
        bench.bench_function(BenchmarkId::new("compile_batched", nodes), |b| {
            b.iter(|| GroupTape::compile_with(black_box(&trees), Kernel::Batched))
        });
        #[cfg(feature = "jit")]
        bench.bench_function(BenchmarkId::new("compile_native", nodes), |b| {
            b.iter(|| GroupTape::compile_with(black_box(&trees), Kernel::Native))
        });
        bench.bench_function(BenchmarkId::new("tree_eval", nodes), |b| {
            b.iter(|| {
                step = step.wrapping_add(1);
                let x = &inputs[step % inputs.len()];
                for (o, t) in out.iter_mut().zip(&trees) {
                    *o = t.eval(black_box(x));
                }
                black_box(&out);
            })
        });
    }
    bench.finish();
}

criterion_group! {
    name = benches;
    // Short: the machine's two cores are shared with other engineers.
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = bench_group_eval
}
criterion_main!(benches);
