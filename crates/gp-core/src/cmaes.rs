//! A compact CMA-ES (Hansen 2016, "The CMA Evolution Strategy: A Tutorial": weighted
//! recombination, cumulative step-size adaptation, rank-one and rank-mu covariance update) that
//! maximises, independent of any problem: the controller tuner (`walker::tune`) and the engine's
//! memetic constant tuning ([`crate::memetic`]) both drive it through [`Cmaes::ask`] and
//! [`Cmaes::tell`], or through [`run`], the plain generation loop.
//!
//! ## Determinism
//! Candidate `i` of generation `g` is drawn from `rng::stream(seed, g, i, purpose)`, and all
//! updates run serially in candidate order (ties broken by index), so a search gives the same
//! bits for a seed whatever the order in which its batches were evaluated (tested).

use crate::rng::{stream, Purpose};
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rand::Rng;
use serde::Serialize;

/// The random-stream purpose of the controller tuner's samples (distinct from the GP
/// engine's); [`Cmaes::new`] samples from it.
pub const TUNE: Purpose = Purpose(7 << 32);

/// CMA-ES settings.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CmaesOptions {
    /// Run seed.
    pub seed: u64,
    /// Offspring per generation (lambda); 0 = `4 + floor(3 ln n)`.
    pub population: usize,
    /// Initial step size (in coded units: relative change of each number).
    pub sigma: f64,
    /// Generations.
    pub generations: usize,
}

/// CMA-ES state (maximising). Hansen's tutorial, default strategy parameters.
#[derive(Clone, Debug)]
pub struct Cmaes {
    n: usize,
    lambda: usize,
    mu: usize,
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chin: f64,
    seed: u64,
    purpose: Purpose,
    /// Current mean (coded units).
    pub mean: DVector<f64>,
    /// Current step size.
    pub sigma: f64,
    c: DMatrix<f64>,
    b: DMatrix<f64>,
    d: DVector<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
    /// Generations told so far.
    pub generation: u64,
    eigen_gen: u64,
}

impl Cmaes {
    /// A new search in `n` dimensions around `mean`, sampling from the streams of
    /// [`TUNE`] (the controller tuner's).
    pub fn new(mean: Vec<f64>, opts: &CmaesOptions) -> Cmaes {
        Cmaes::with_purpose(mean, opts, TUNE)
    }

    /// A new search whose samples come from `stream(opts.seed, generation, i, purpose)`, so
    /// two searches with the same seed but different purposes draw independent samples.
    pub fn with_purpose(mean: Vec<f64>, opts: &CmaesOptions, purpose: Purpose) -> Cmaes {
        let n = mean.len().max(1);
        let nf = n as f64;
        let lambda = if opts.population >= 2 {
            opts.population
        } else {
            4 + (3.0 * nf.ln()).floor() as usize
        };
        let mu = lambda / 2;
        let raw: Vec<f64> = (0..mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - ((i + 1) as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        let damps = 1.0 + 2.0 * (0.0f64).max(((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0) + cs;
        let chin = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let mut mean = mean;
        mean.resize(n, 0.0);
        Cmaes {
            n,
            lambda,
            mu,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chin,
            seed: opts.seed,
            purpose,
            mean: DVector::from_vec(mean),
            sigma: opts.sigma,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            pc: DVector::zeros(n),
            ps: DVector::zeros(n),
            generation: 0,
            eigen_gen: 0,
        }
    }

    /// Offspring per generation.
    pub fn lambda(&self) -> usize {
        self.lambda
    }

    /// The candidates of the current generation: `mean + sigma B D z`, `z` from the derived
    /// stream of (seed, generation, index).
    pub fn ask(&self) -> Vec<Vec<f64>> {
        (0..self.lambda)
            .map(|i| {
                let mut rng = stream(self.seed, self.generation, i as u64, self.purpose);
                let z = DVector::from_iterator(self.n, (0..self.n).map(|_| normal(&mut rng)));
                let y = &self.b * self.d.component_mul(&z);
                (&self.mean + y * self.sigma).iter().copied().collect()
            })
            .collect()
    }

    /// Update from the fitness of each candidate of [`Cmaes::ask`] (same order; higher is
    /// better, NaN worst).
    pub fn tell(&mut self, xs: &[Vec<f64>], fitness: &[f64]) {
        let n = self.n;
        let mut order: Vec<usize> = (0..xs.len()).collect();
        let key = |i: usize| {
            if fitness[i].is_nan() {
                f64::NEG_INFINITY
            } else {
                fitness[i]
            }
        };
        order.sort_by(|&a, &b| key(b).total_cmp(&key(a)).then(a.cmp(&b)));
        let old = self.mean.clone();
        let mut mean = DVector::zeros(n);
        for (w, &i) in self.weights.iter().zip(&order) {
            mean += DVector::from_column_slice(&xs[i]) * *w;
        }
        self.mean = mean;
        let step = (&self.mean - &old) / self.sigma;
        // C^(-1/2) step = B D^-1 B^T step.
        let inv_sqrt = {
            let bt = self.b.transpose() * &step;
            let scaled =
                DVector::from_iterator(n, bt.iter().zip(self.d.iter()).map(|(v, d)| v / d));
            &self.b * scaled
        };
        self.ps =
            &self.ps * (1.0 - self.cs) + inv_sqrt * (self.cs * (2.0 - self.cs) * self.mueff).sqrt();
        let g = (self.generation + 1) as f64;
        let ps_norm = self.ps.norm();
        let hsig = ps_norm / (1.0 - (1.0 - self.cs).powf(2.0 * g)).sqrt() / self.chin
            < 1.4 + 2.0 / (n as f64 + 1.0);
        let hs = if hsig { 1.0 } else { 0.0 };
        self.pc = &self.pc * (1.0 - self.cc)
            + &step * (hs * (self.cc * (2.0 - self.cc) * self.mueff).sqrt());
        let mut rank_mu = DMatrix::zeros(n, n);
        for (w, &i) in self.weights.iter().zip(&order).take(self.mu) {
            let y = (DVector::from_column_slice(&xs[i]) - &old) / self.sigma;
            rank_mu += &y * y.transpose() * *w;
        }
        let delta = (1.0 - hs) * self.cc * (2.0 - self.cc);
        self.c = &self.c * (1.0 - self.c1 - self.cmu)
            + (&self.pc * self.pc.transpose() + &self.c * delta) * self.c1
            + rank_mu * self.cmu;
        self.sigma *= ((self.cs / self.damps) * (ps_norm / self.chin - 1.0)).exp();
        self.sigma = self.sigma.min(1e6);
        self.generation += 1;
        // Eigendecomposition every few generations (the tutorial's lazy update).
        let every = (1.0 / ((self.c1 + self.cmu) * n as f64 * 10.0)).max(1.0) as u64;
        if self.generation - self.eigen_gen >= every {
            self.eigen_gen = self.generation;
            let sym = (&self.c + self.c.transpose()) * 0.5;
            let e = SymmetricEigen::new(sym);
            self.b = e.eigenvectors;
            self.d = e.eigenvalues.map(|v| v.max(1e-20).sqrt());
            self.c = &self.b * DMatrix::from_diagonal(&self.d.map(|d| d * d)) * self.b.transpose();
        }
    }
}

/// A standard normal number (Box-Muller; one draw of two uniforms per number, so the stream
/// position of every coordinate is fixed).
fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// One generation's log line.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GenerationLog {
    /// Generation, from 0.
    pub generation: usize,
    /// Evaluations so far (this generation included).
    pub evaluations: usize,
    /// Best fitness of this generation.
    pub best: f64,
    /// Mean fitness of this generation.
    pub mean: f64,
    /// Best fitness so far.
    pub best_so_far: f64,
    /// Step size after the update.
    pub sigma: f64,
}

/// The result of [`run`].
#[derive(Clone, Debug)]
pub struct TuneOutcome {
    /// The best coded vector found (the structure file itself, `y = 0`, counts: it is evaluated
    /// first).
    pub best_y: Vec<f64>,
    /// Its fitness.
    pub best_fitness: f64,
    /// Fitness of the structure file as given.
    pub start_fitness: f64,
    /// Evaluations, the start included.
    pub evaluations: usize,
    /// One entry per generation.
    pub log: Vec<GenerationLog>,
}

/// Run CMA-ES for `opts.generations` generations from `y = 0`. `eval` scores a batch of coded
/// vectors (in order; it may evaluate them in parallel); `on_generation` sees each log line as
/// it happens.
pub fn run(
    dim: usize,
    opts: &CmaesOptions,
    eval: &dyn Fn(&[Vec<f64>]) -> Vec<f64>,
    on_generation: &mut dyn FnMut(&GenerationLog),
) -> TuneOutcome {
    let start = vec![0.0; dim];
    let start_fitness = eval(std::slice::from_ref(&start))[0];
    let mut best_y = start;
    let mut best_fitness = start_fitness;
    let mut evaluations = 1;
    let mut es = Cmaes::new(vec![0.0; dim], opts);
    let mut log = Vec::with_capacity(opts.generations);
    for g in 0..opts.generations {
        let xs = es.ask();
        let fs = eval(&xs);
        evaluations += xs.len();
        let mut gen_best = f64::NEG_INFINITY;
        let mut sum = 0.0;
        for (x, &f) in xs.iter().zip(&fs) {
            sum += f;
            if f > gen_best {
                gen_best = f;
            }
            if f > best_fitness {
                best_fitness = f;
                best_y = x.clone();
            }
        }
        es.tell(&xs, &fs);
        let line = GenerationLog {
            generation: g,
            evaluations,
            best: gen_best,
            mean: sum / fs.len() as f64,
            best_so_far: best_fitness,
            sigma: es.sigma,
        };
        on_generation(&line);
        log.push(line);
    }
    TuneOutcome {
        best_y,
        best_fitness,
        start_fitness,
        evaluations,
        log,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(seed: u64, generations: usize) -> CmaesOptions {
        CmaesOptions {
            seed,
            population: 0,
            sigma: 0.5,
            generations,
        }
    }

    /// Maximising minus a function.
    fn batch(f: fn(&[f64]) -> f64) -> impl Fn(&[Vec<f64>]) -> Vec<f64> {
        move |xs: &[Vec<f64>]| xs.iter().map(|x| -f(x)).collect()
    }

    fn shifted_sphere(x: &[f64]) -> f64 {
        x.iter()
            .enumerate()
            .map(|(i, v)| (v - 1.0 - 0.1 * i as f64).powi(2))
            .sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum()
    }

    #[test]
    fn converges_on_a_shifted_sphere() {
        let out = run(8, &opts(1, 150), &batch(shifted_sphere), &mut |_| {});
        assert!(out.best_fitness > -1e-8, "best {}", out.best_fitness);
        for (i, v) in out.best_y.iter().enumerate() {
            assert!((v - 1.0 - 0.1 * i as f64).abs() < 1e-3, "x[{i}] = {v}");
        }
    }

    #[test]
    fn converges_on_rosenbrock() {
        let out = run(5, &opts(3, 600), &batch(rosenbrock), &mut |_| {});
        assert!(out.best_fitness > -1e-6, "best {}", out.best_fitness);
        for v in &out.best_y {
            assert!((v - 1.0).abs() < 1e-2, "{v}");
        }
    }

    #[test]
    fn same_seed_same_bits_whatever_the_evaluation_order() {
        let forward = batch(rosenbrock);
        // Evaluates the batch back to front, as another thread schedule might.
        let backward = |xs: &[Vec<f64>]| {
            let mut out = vec![0.0; xs.len()];
            for i in (0..xs.len()).rev() {
                out[i] = -rosenbrock(&xs[i]);
            }
            out
        };
        let a = run(4, &opts(9, 30), &forward, &mut |_| {});
        let b = run(4, &opts(9, 30), &backward, &mut |_| {});
        assert_eq!(a.best_y, b.best_y);
        assert_eq!(a.log, b.log);
        let c = run(4, &opts(10, 30), &forward, &mut |_| {});
        assert_ne!(a.best_y, c.best_y, "another seed explores differently");
    }
}
