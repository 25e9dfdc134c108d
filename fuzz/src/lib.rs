//! Fuzz targets for every parser of the workspace, on stable Rust with [bolero].
//!
//! Each target ([`targets`]) takes bytes and checks one parser's promise: it returns `Ok` or a
//! clean error (no panic, no abort, no allocation beyond [`MAX_ALLOCATION`], no input running
//! longer than the watchdog allows), and where the format has a writer, what parsed reads back
//! the same after writing. A target reports whether its input was accepted or refused.
//!
//! Inputs: first every file of the target's corpus (`fuzz/corpus/<target>/`, the shipped
//! files), then `N` mutants drawn by bolero: a [`Mutation`] picks a corpus file and applies a
//! few [`Edit`]s (tokens and interesting numbers of the format, random bytes, deletions,
//! copies, splices from other corpus files, repeats for depth and length, truncation). Under
//! `cargo test` the mutants come from a seeded stream ([`Harness::run_seeded`], `FUZZ_SEED`,
//! default 0), so CI runs the same inputs every time; with `FUZZ_RANDOM=1` bolero draws them at
//! random (stable Rust, no coverage feedback) and shrinks a failure, as `scripts/fuzz.sh` does.
//! The same tests run coverage-guided with `cargo bolero test` where a nightly toolchain exists.
//!
//! Every corpus file must be accepted as it is. The checkpoints come from tiny runs, so a new
//! checkpoint format needs them made again: `smoke-pop2.bin` is `checkpoint.bin` of `evobiped
//! evolve --config configs/smoke.toml --set gp.population_size=2 --set gp.generations=1 --set
//! gp.max_depth=3 --set gp.init_depth_max=2 --set gp.mutation_depth_max=2 --out DIR`, and
//! `smoke-search-pop4.bin` of `--config configs/smoke-search.toml --set gp.population_size=4
//! --set gp.generations=1` (whose `best.ctl` is `ctl/smoke-search-best.ctl`).
//!
//! `N` is `FUZZ_INPUTS` (default [`DEFAULT_INPUTS`], the bounded run of `cargo test`);
//! `scripts/fuzz.sh [N]` runs every target for `N` and prints the counts. Each input is written
//! to `target/fuzz/<target>/last-input` before it runs, so an abort (allocation over the cap, stack overflow)
//! or a hang (the watchdog aborts after `FUZZ_TIMEOUT_S`, default 60 s) leaves the input that
//! caused it; a panicking input is saved as `target/fuzz/<target>/crash-<hash>`, and bolero
//! prints the smallest mutation it found. `FUZZ_REPLAY=FILE` runs one saved input again
//! (`scripts/fuzz.sh 0 <target>` with it set).

pub mod targets;

use bolero::TypeGenerator;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Mutated inputs per target when `FUZZ_INPUTS` is not set: the short run of `cargo test`.
pub const DEFAULT_INPUTS: usize = 250;
/// Largest input a mutation builds, bytes.
pub const MAX_INPUT: usize = 256 * 1024;
/// Largest single allocation allowed while fuzzing; a larger request fails, which aborts the
/// process with "memory allocation of N bytes failed" (an input-controlled size).
pub const MAX_ALLOCATION: usize = 256 << 20;

/// How a target's input ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Parsed (and every check on the result held).
    Accepted,
    /// Refused with an error.
    Refused,
}

/// One mutant: corpus file `seed` (modulo their number) with `edits` applied in order.
#[derive(Clone, Debug, TypeGenerator)]
pub struct Mutation {
    /// Which corpus file to start from.
    pub seed: u16,
    /// The edits, applied in order.
    #[generator(bolero::produce::<Vec<Edit>>().with().len(1usize..=8))]
    pub edits: Vec<Edit>,
}

/// One edit of an input. Positions and lengths are taken modulo the current input's length.
#[derive(Clone, Debug, TypeGenerator)]
pub enum Edit {
    /// Insert a token of the format (or a common punctuation token).
    Token {
        /// Where.
        at: u32,
        /// Which token.
        token: u16,
    },
    /// Replace `len` bytes by an interesting number (`1e308`, `nan`, `2147483648`, ...).
    Number {
        /// Where.
        at: u32,
        /// Bytes replaced.
        len: u8,
        /// Which number.
        number: u8,
    },
    /// Insert random bytes.
    Bytes {
        /// Where.
        at: u32,
        /// What.
        #[generator(bolero::produce::<Vec<u8>>().with().len(1usize..=16))]
        bytes: Vec<u8>,
    },
    /// Overwrite one byte.
    Byte {
        /// Where.
        at: u32,
        /// The new byte.
        value: u8,
    },
    /// Delete a range.
    Delete {
        /// Where.
        at: u32,
        /// How many bytes.
        len: u16,
    },
    /// Copy a range of the input elsewhere into it.
    Copy {
        /// Start of the range.
        from: u32,
        /// Its length.
        len: u16,
        /// Where the copy goes.
        at: u32,
    },
    /// Insert a range of another corpus file.
    Splice {
        /// Which file.
        seed: u16,
        /// Start of the range in it.
        from: u32,
        /// Its length.
        len: u16,
        /// Where it goes.
        at: u32,
    },
    /// Repeat a short range many times (deep nesting, long lines, many tables).
    Repeat {
        /// Start of the range.
        from: u32,
        /// Its length.
        len: u8,
        /// Repetitions.
        times: u16,
    },
    /// Delete a whole line.
    DeleteLine {
        /// Which line.
        line: u16,
    },
    /// Cut the input here.
    Truncate {
        /// Where.
        at: u32,
    },
}

/// Tokens every text format gets: punctuation, line ends, the byte-order mark.
pub const COMMON_TOKENS: &[&str] = &[
    "\n",
    "\r\n",
    "\r",
    " ",
    "\t",
    "(",
    ")",
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    "\"",
    "'",
    "'''",
    "\"\"\"",
    "=",
    ",",
    ".",
    "-",
    "+",
    "#",
    ":",
    "\\",
    "\u{feff}",
    "\u{0}",
    "é",
    "\u{10ffff}",
];

/// Numbers at the edges of the types parsers convert to.
pub const NUMBERS: &[&str] = &[
    "0",
    "-0.0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "-1e308",
    "1e400",
    "1e-300",
    "5e-324",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "+inf",
    "2147483648",
    "4294967296",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551615",
    "18446744073709551616",
    "100000000",
    "65536",
    "1.7976931348623157e308",
    "0x10",
    "1_000",
    "true",
    "\"\"",
    "[]",
    "{}",
];

fn pos(at: u32, len: usize) -> usize {
    at as usize % (len + 1)
}

fn range(from: u32, len: usize, input_len: usize) -> std::ops::Range<usize> {
    let start = pos(from, input_len);
    start..(start + len).min(input_len)
}

impl Mutation {
    /// The mutant's bytes, built from `seeds` with `tokens` as the format's dictionary (after
    /// [`COMMON_TOKENS`]).
    pub fn apply(&self, seeds: &[Vec<u8>], tokens: &[&str]) -> Vec<u8> {
        let seed = |i: u16| -> &[u8] {
            if seeds.is_empty() {
                &[]
            } else {
                &seeds[i as usize % seeds.len()]
            }
        };
        let mut out = seed(self.seed).to_vec();
        for e in &self.edits {
            let n = out.len();
            match e {
                Edit::Token { at, token } => {
                    let i = *token as usize % (COMMON_TOKENS.len() + tokens.len());
                    let t = COMMON_TOKENS
                        .get(i)
                        .unwrap_or_else(|| &tokens[i - COMMON_TOKENS.len()]);
                    let p = pos(*at, n);
                    out.splice(p..p, t.bytes());
                }
                Edit::Number { at, len, number } => {
                    let r = range(*at, *len as usize, n);
                    let t = NUMBERS[*number as usize % NUMBERS.len()];
                    out.splice(r, t.bytes());
                }
                Edit::Bytes { at, bytes } => {
                    let p = pos(*at, n);
                    out.splice(p..p, bytes.iter().copied());
                }
                Edit::Byte { at, value } => {
                    if n > 0 {
                        out[*at as usize % n] = *value;
                    }
                }
                Edit::Delete { at, len } => {
                    out.drain(range(*at, *len as usize, n));
                }
                Edit::Copy { from, len, at } => {
                    let part = out[range(*from, *len as usize, n)].to_vec();
                    let p = pos(*at, n);
                    out.splice(p..p, part);
                }
                Edit::Splice {
                    seed: s,
                    from,
                    len,
                    at,
                } => {
                    let other = seed(*s);
                    let part = &other[range(*from, *len as usize, other.len())];
                    let p = pos(*at, n);
                    out.splice(p..p, part.iter().copied());
                }
                Edit::Repeat { from, len, times } => {
                    let r = range(*from, *len as usize, n);
                    let part = out[r.clone()].to_vec();
                    let room = MAX_INPUT.saturating_sub(n) / part.len().max(1);
                    let copies = (*times as usize).min(room);
                    out.splice(r.end..r.end, part.repeat(copies));
                }
                Edit::DeleteLine { line } => {
                    let lines = out.split(|b| *b == b'\n').count();
                    let k = *line as usize % lines;
                    let start: usize = out
                        .split(|b| *b == b'\n')
                        .take(k)
                        .map(|l| l.len() + 1)
                        .sum();
                    let end = out[start..]
                        .iter()
                        .position(|b| *b == b'\n')
                        .map_or(out.len(), |i| start + i + 1);
                    out.drain(start..end);
                }
                Edit::Truncate { at } => out.truncate(pos(*at, n)),
            }
            out.truncate(MAX_INPUT);
        }
        out
    }
}

/// The folder of a target's committed corpus.
pub fn corpus_dir(target: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus")
        .join(target)
}

/// The files of a target's corpus, sorted by name.
pub fn load_corpus(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let dir = corpus_dir(target);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("corpus entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (p, bytes)
        })
        .collect()
}

fn env_number(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => v
            .trim()
            .parse()
            .unwrap_or_else(|_| panic!("{name}={v}: expected a whole number")),
        Err(_) => default,
    }
}

/// Where a target's last input and crashes go: `target/fuzz/<target>/`.
fn work_dir(target: &str) -> PathBuf {
    let root = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    root.join("fuzz").join(target)
}

/// When the input now running started (`None` between inputs), for the watchdog.
struct Watch {
    running_since: Mutex<Option<Instant>>,
}

/// Runs one target's inputs and counts them; see the crate doc.
pub struct Harness {
    name: &'static str,
    target: fn(&[u8]) -> Outcome,
    tokens: Vec<&'static str>,
    corpus: Vec<(PathBuf, Vec<u8>)>,
    seeds: Vec<Vec<u8>>,
    dir: PathBuf,
    watch: Arc<Watch>,
    corpus_runs: AtomicUsize,
    mutant_runs: AtomicUsize,
    accepted: AtomicUsize,
    refused: AtomicUsize,
}

impl Harness {
    /// A harness for target `name` (its corpus folder's name), with the format's token lists.
    pub fn new(
        name: &'static str,
        target: fn(&[u8]) -> Outcome,
        tokens: &[&'static [&'static str]],
    ) -> Harness {
        let corpus = load_corpus(name);
        assert!(!corpus.is_empty(), "fuzz/corpus/{name}/ is empty");
        let dir = work_dir(name);
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let watch = Arc::new(Watch {
            running_since: Mutex::new(None),
        });
        let timeout = Duration::from_secs(env_number("FUZZ_TIMEOUT_S", 60));
        let weak = Arc::downgrade(&watch);
        let last = dir.join("last-input");
        std::thread::spawn(move || {
            while let Some(w) = weak.upgrade() {
                let since = *w.running_since.lock().unwrap_or_else(|e| e.into_inner());
                if since.is_some_and(|t| t.elapsed() > timeout) {
                    eprintln!(
                        "fuzz {name}: an input ran longer than {} s (a hang); it is in {}",
                        timeout.as_secs(),
                        last.display()
                    );
                    std::process::abort();
                }
                drop(w);
                std::thread::sleep(Duration::from_millis(200));
            }
        });
        Harness {
            name,
            target,
            tokens: tokens.concat(),
            seeds: corpus.iter().map(|(_, b)| b.clone()).collect(),
            corpus,
            dir,
            watch,
            corpus_runs: AtomicUsize::new(0),
            mutant_runs: AtomicUsize::new(0),
            accepted: AtomicUsize::new(0),
            refused: AtomicUsize::new(0),
        }
    }

    /// Mutants to run: `FUZZ_INPUTS`, else [`DEFAULT_INPUTS`].
    pub fn inputs(&self) -> usize {
        env_number("FUZZ_INPUTS", DEFAULT_INPUTS as u64) as usize
    }

    /// Run one input through the target, guarded.
    pub fn run(&self, input: &[u8]) -> Outcome {
        let last = self.dir.join("last-input");
        std::fs::write(&last, input).unwrap_or_else(|e| panic!("{}: {e}", last.display()));
        *self.watch.running_since.lock().expect("watch") = Some(Instant::now());
        let result = catch_unwind(AssertUnwindSafe(|| (self.target)(input)));
        *self.watch.running_since.lock().expect("watch") = None;
        match result {
            Ok(outcome) => {
                let count = match outcome {
                    Outcome::Accepted => &self.accepted,
                    Outcome::Refused => &self.refused,
                };
                count.fetch_add(1, Ordering::Relaxed);
                outcome
            }
            Err(panic) => {
                let hash = gp_core::checkpoint::fnv1a64(input);
                let path = self.dir.join(format!("crash-{hash:016x}"));
                let _ = std::fs::write(&path, input);
                eprintln!(
                    "fuzz {}: a {}-byte input failed; it is saved in {}",
                    self.name,
                    input.len(),
                    path.display()
                );
                resume_unwind(panic)
            }
        }
    }

    /// Run every corpus file as it is; each must be accepted (they are the shipped files).
    pub fn run_corpus(&self) {
        for (path, bytes) in &self.corpus {
            self.corpus_runs.fetch_add(1, Ordering::Relaxed);
            let outcome = self.run(bytes);
            assert_eq!(
                outcome,
                Outcome::Accepted,
                "corpus file {} is refused",
                path.display()
            );
        }
    }

    /// With `FUZZ_REPLAY=FILE`, run only that file (e.g. a saved `last-input` or `crash-...`)
    /// and return `true`.
    pub fn replay(&self) -> bool {
        let Some(path) = std::env::var_os("FUZZ_REPLAY") else {
            return false;
        };
        let bytes = std::fs::read(&path)
            .unwrap_or_else(|e| panic!("FUZZ_REPLAY={}: {e}", Path::new(&path).display()));
        let outcome = self.run(&bytes);
        println!(
            "fuzz {}: replayed {}: {outcome:?}",
            self.name,
            Path::new(&path).display()
        );
        true
    }

    /// Run the mutants of the seeded stream: mutant `i` is drawn from a ChaCha8 generator
    /// seeded with `FUZZ_SEED` (default 0) and `i`, so `cargo test` (and CI) runs the same
    /// inputs every time, and a failure names the mutant that replays it.
    pub fn run_seeded(&self) {
        use bolero::generator::bolero_generator::driver::{Options, Rng};
        use bolero::TypeGenerator as _;
        use rand_chacha::rand_core::SeedableRng as _;
        let seed = env_number("FUZZ_SEED", 0);
        let options = Options::default();
        for i in 0..self.inputs() as u64 {
            let rng = rand_chacha::ChaCha8Rng::seed_from_u64(
                seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ i,
            );
            let Some(m) = Mutation::generate(&mut Rng::new(rng, &options)) else {
                continue;
            };
            let result = catch_unwind(AssertUnwindSafe(|| self.run_mutation(&m)));
            if let Err(panic) = result {
                eprintln!(
                    "fuzz {}: mutant {i} of FUZZ_SEED={seed} failed (FUZZ_INPUTS={} FUZZ_SEED={seed} runs it again): {m:?}",
                    self.name,
                    i + 1
                );
                resume_unwind(panic)
            }
        }
    }

    /// Run one mutant.
    pub fn run_mutation(&self, m: &Mutation) {
        self.mutant_runs.fetch_add(1, Ordering::Relaxed);
        self.run(&m.apply(&self.seeds, &self.tokens));
    }

    /// The counts as one line (`scripts/fuzz.sh` collects these).
    pub fn report(&self) -> String {
        let corpus = self.corpus_runs.load(Ordering::Relaxed);
        let mutants = self.mutant_runs.load(Ordering::Relaxed);
        format!(
            "fuzz {}: {} inputs ({} corpus files, {} mutants): {} accepted, {} refused with an error, 0 failures",
            self.name,
            corpus + mutants,
            corpus,
            mutants,
            self.accepted.load(Ordering::Relaxed),
            self.refused.load(Ordering::Relaxed),
        )
    }
}

/// A `#[test]` running target `$name` (a function of [`targets`], with its corpus folder and
/// token lists, e.g. `targets::CTL_TOKENS`): the corpus, then the mutants, then the counts.
#[macro_export]
macro_rules! fuzz_test {
    ($name:ident, $($tokens:expr),+) => {
        #[test]
        fn $name() {
            let h = $crate::Harness::new(stringify!($name), $crate::targets::$name, &[$($tokens),+]);
            if h.replay() {
                return;
            }
            h.run_corpus();
            if std::env::var_os("FUZZ_RANDOM").is_some() {
                bolero::check!()
                    .with_iterations(h.inputs())
                    .with_type::<$crate::Mutation>()
                    .for_each(|m| h.run_mutation(m));
            } else {
                h.run_seeded();
            }
            println!("{}", h.report());
        }
    };
}

/// Allocation cap (see [`MAX_ALLOCATION`]): a thin wrapper
/// of the system allocator, as `GlobalAlloc` requires.
#[allow(unsafe_code)]
mod cap {
    use super::MAX_ALLOCATION;
    use std::alloc::{GlobalAlloc, Layout, System};

    struct Capped;

    // SAFETY: every call forwards to `System` unchanged, except requests over the cap, which
    // fail with a null pointer as the trait allows.
    unsafe impl GlobalAlloc for Capped {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            if layout.size() > MAX_ALLOCATION {
                return std::ptr::null_mut();
            }
            System.alloc(layout)
        }

        unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
            if layout.size() > MAX_ALLOCATION {
                return std::ptr::null_mut();
            }
            System.alloc_zeroed(layout)
        }

        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            System.dealloc(ptr, layout)
        }

        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            if new_size > MAX_ALLOCATION {
                return std::ptr::null_mut();
            }
            System.realloc(ptr, layout, new_size)
        }
    }

    #[global_allocator]
    static ALLOCATOR: Capped = Capped;
}
