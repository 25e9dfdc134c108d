//! Distributed evaluation over MPI: the master breeds, workers simulate.
//!
//! Only this module touches MPI. [`wire`] (the message format) is always compiled, so its
//! round-trip test runs without an MPI library; [`master`] and [`worker`] need the `mpi`
//! feature.
//!
//! Protocol: rank 0 broadcasts a `Hello` (build version, resolved configuration, its hash);
//! every worker builds the walking problem from it and answers `Ready` (or the error that
//! stops it), and the master refuses to start unless all agree. Per generation the master sorts
//! the groups longest-expected first, keeps `run.jobs_per_worker` jobs in flight at every
//! worker and hands the next job to whichever worker answers first (`any_process`). Results
//! are placed by batch index, so they do not depend on which worker ran what. A worker
//! evaluates on its own thread while its main thread keeps talking to the master, so a job
//! sent while it is busy is taken at once and the master never waits on one worker.

pub mod wire;

/// Sleeps between polls for messages, doubling from 10 us to 500 us while nothing happens and
/// starting short again after each message. OpenMPI's blocking receive busy-polls a core, which
/// on a machine that also runs workers (or a worker's own evaluation thread) takes CPU from
/// the simulations; with two jobs in flight per worker the added latency is hidden behind the
/// queued job.
#[cfg(feature = "mpi")]
pub(crate) struct Backoff(u64);

#[cfg(feature = "mpi")]
impl Backoff {
    const MIN_US: u64 = 10;
    const MAX_US: u64 = 500;

    pub(crate) fn new() -> Backoff {
        Backoff(Self::MIN_US)
    }

    /// Something arrived: poll soon again.
    pub(crate) fn reset(&mut self) {
        self.0 = Self::MIN_US;
    }

    /// Nothing arrived: sleep, then wait longer next time.
    pub(crate) fn wait(&mut self) {
        std::thread::sleep(std::time::Duration::from_micros(self.0));
        self.0 = (self.0 * 2).min(Self::MAX_US);
    }
}

#[cfg(feature = "mpi")]
pub mod master;
#[cfg(feature = "mpi")]
pub mod worker;
