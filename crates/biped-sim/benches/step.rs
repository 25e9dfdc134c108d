//! Criterion benchmark of one simulation step of the standing body (contact on and off) and of
//! plain forward dynamics. `cargo bench -p biped-sim --bench step`.

// criterion_group! generates an undocumented public function.
#![allow(missing_docs)]

use biped_sim::{forward, step, BodyModel, PostureController, SimState};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn settled(model: &BodyModel, pd: &PostureController) -> SimState {
    let mut st = SimState::new(model);
    let mut tau = vec![0.0; model.nv()];
    for _ in 0..2000 {
        pd.torques(model, &st, &mut tau);
        let _ = step(model, &mut st, &tau);
    }
    st
}

fn bench(c: &mut Criterion) {
    let model = BodyModel::default_3d();
    let pd = PostureController::new(&model, 2000.0, 20.0, 5e-4).balance(&model, 2000.0, 1000.0);
    let mut tau = vec![0.0; model.nv()];
    let mut g = c.benchmark_group("step");
    g.measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    let mut st = settled(&model, &pd);
    g.bench_function("standing_contact", |b| {
        b.iter(|| {
            pd.torques(&model, &st, &mut tau);
            step(&model, &mut st, &tau)
        })
    });
    let mut st = settled(&model, &pd);
    st.config.contact = false;
    g.bench_function("no_contact", |b| b.iter(|| step(&model, &mut st, &tau)));
    let mut st = settled(&model, &pd);
    st.config.contact = false;
    st.config.passive = false;
    g.bench_function("forward_dynamics", |b| {
        b.iter(|| {
            st.qvel[6] += 1e-12; // defeat the kinematics cache: recompute every time
            forward(&model, &mut st, false);
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
