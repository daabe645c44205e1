//! Batches over MPI ranks (cargo feature `mpi`): [`Batch::run_mpi`] and
//! [`Batch::run_mpi_with`] spread the cases of a batch over the ranks of a communicator
//! with dynamic load balancing, for batches larger than one machine.
//!
//! Rank 0 is the dispatcher: it hands one case to each other rank, and each time a rank
//! sends a result back it records that result (rank 0 is the only rank that calls the sink,
//! so no two ranks write a results file) and hands that rank the next case. A slow case
//! therefore holds up one rank only. The other ranks solve, one case at a time, each solve
//! single-threaded, so one rank per core keeps the cores busy. Rank 0 does not solve (it
//! waits for messages by polling with short sleeps, so it takes little of its core):
//! `mpirun -n N` solves on `N - 1` ranks. With one rank, the batch runs on threads as
//! [`Batch::run_with`] does.
//!
//! Every rank calls the same method with the same settings; the cases are rank 0's: a
//! case travels to the solving rank with its index and values, so rank 0 alone may filter
//! its table (for example, skip the cases a resumed batch has finished) and the other ranks
//! may pass an empty batch. A rank 0 that cannot run the batch at all (say its results
//! file does not open) runs an empty batch, which sends every other rank home.
//!
//! Nothing is lost when a case fails: an error or a panic in a solve is caught on the
//! solving rank and comes back as a result with status `error` or `panic`, like any
//! other. Results travel in a fixed binary layout with every number as its bit pattern,
//! so rank 0 records exactly what the solving rank computed: the results of a batch do not
//! depend on the number of ranks.
//!
//! Warm start is refused under MPI (a neighbour's solution may live on another rank):
//! every rank returns [`BatchError::Mpi`] before any message is sent, so none waits.

mod wire;

use super::{Batch, BatchError, BatchSummary, Case, CaseResult, Neighbour, ResultSink, panic_text};
use crate::problem::OptimalControlProblem;
use ::mpi::point_to_point::{Destination, Source, Status};
use ::mpi::topology::Communicator;
use std::time::{Duration, Instant};

/// Re-export of the MPI bindings (rsmpi) this feature is built on, so that a program can
/// initialize MPI (`dymos::batch::rsmpi::initialize()`) with the same version.
pub use ::mpi as rsmpi;

/// Rank 0 to a solving rank: a case to solve.
const TAG_CASE: i32 = 1;
/// Rank 0 to a solving rank: no further case, return.
const TAG_STOP: i32 = 2;
/// A solving rank to rank 0: the result of the case it was given.
const TAG_RESULT: i32 = 3;

impl Batch {
    /// [`run`](Self::run) over the ranks of `comm` (see the [module docs](self)): every
    /// rank calls it; rank 0 hands out its cases and hands each result to `sink`, the other
    /// ranks build and solve the cases they are given (their own cases and `sink` are not
    /// used). On rank 0 the summary is the whole batch's; on another rank it counts the
    /// cases that rank solved.
    pub fn run_mpi<C, B, E, K>(
        &self,
        comm: &C,
        build: B,
        sink: &mut K,
    ) -> Result<BatchSummary, BatchError>
    where
        C: Communicator,
        B: Fn(&Case) -> Result<OptimalControlProblem, E> + Sync,
        E: std::fmt::Display,
        K: ResultSink + ?Sized,
    {
        self.run_mpi_with(
            comm,
            |case, warm| self.solve_built(&build, case, warm),
            sink,
        )
    }

    /// [`run_with`](Self::run_with) over the ranks of `comm`: as [`run_mpi`](Self::run_mpi),
    /// with `solve` solving one case (always given `None` as the neighbour).
    pub fn run_mpi_with<C, S, K>(
        &self,
        comm: &C,
        solve: S,
        sink: &mut K,
    ) -> Result<BatchSummary, BatchError>
    where
        C: Communicator,
        S: Fn(&Case, Option<Neighbour>) -> CaseResult + Sync,
        K: ResultSink + ?Sized,
    {
        if self.warm_start {
            return Err(BatchError::Mpi {
                reason: "warm start is not supported over MPI ranks (a neighbour's solution \
                         may be on another rank); turn it off or run on threads"
                    .into(),
            });
        }
        match (comm.size(), comm.rank()) {
            (1, _) => self.run_with(solve, sink),
            (_, 0) => self.dispatch(comm, sink),
            _ => Ok(self.work(comm, solve)),
        }
    }

    /// Rank 0: hand out the cases, record the results, then stop every other rank.
    fn dispatch<C, K>(&self, comm: &C, sink: &mut K) -> Result<BatchSummary, BatchError>
    where
        C: Communicator,
        K: ResultSink + ?Sized,
    {
        let t0 = Instant::now();
        let mut seen = std::collections::BTreeSet::new();
        let duplicate = self.cases.iter().find(|c| !seen.insert(c.index()));
        // A batch that cannot start still sends every rank home before it returns.
        let mut next = match duplicate {
            Some(_) => self.cases[..0].iter(),
            None => self.cases.iter(),
        };
        // The case each rank holds (its index), so that a malformed result is still
        // recorded against the right case.
        let mut holding: Vec<Option<usize>> = vec![None; comm.size() as usize];
        let hand_out = |rank: i32, next: Option<&Case>, holding: &mut Vec<Option<usize>>| {
            let p = comm.process_at_rank(rank);
            match next {
                Some(c) => {
                    p.send_with_tag(&wire::encode_case(c)[..], TAG_CASE);
                    holding[rank as usize] = Some(c.index());
                }
                None => {
                    p.send_with_tag(&[0u8; 0][..], TAG_STOP);
                    holding[rank as usize] = None;
                }
            }
        };
        for rank in 1..comm.size() {
            hand_out(rank, next.next(), &mut holding);
        }
        let (mut ok, mut bad, mut error) = (0, 0, None);
        while holding.iter().any(Option::is_some) {
            let status = wait(|| comm.any_process().immediate_probe_with_tag(TAG_RESULT));
            let rank = status.source_rank();
            let (bytes, _) = comm
                .process_at_rank(rank)
                .receive_vec_with_tag::<u8>(TAG_RESULT);
            let held = holding[rank as usize].unwrap_or(usize::MAX);
            let r = match wire::decode_result(&bytes) {
                Ok(r) if r.index == held => r,
                Ok(r) => CaseResult::failed(
                    held,
                    "error",
                    r.seconds,
                    format!("rank {rank} could not solve it: {}", r.message),
                ),
                Err(e) => CaseResult::failed(
                    held,
                    "error",
                    0.0,
                    format!("rank {rank} sent a malformed result: {e}"),
                ),
            };
            match r.success {
                true => ok += 1,
                false => bad += 1,
            }
            if error.is_none() {
                let case = r.index;
                if let Err(source) = sink.record(r) {
                    error = Some(BatchError::Sink { case, source });
                }
            }
            let give = match error {
                None => next.next(),
                Some(_) => None,
            };
            hand_out(rank, give, &mut holding);
        }
        if let Some(c) = duplicate {
            return Err(BatchError::DuplicateIndex { index: c.index() });
        }
        if let Some(e) = error {
            return Err(e);
        }
        Ok(BatchSummary {
            cases: ok + bad,
            succeeded: ok,
            failed: bad,
            seconds: t0.elapsed().as_secs_f64(),
        })
    }

    /// A solving rank: solve the cases rank 0 sends until it says stop.
    fn work<C, S>(&self, comm: &C, solve: S) -> BatchSummary
    where
        C: Communicator,
        S: Fn(&Case, Option<Neighbour>) -> CaseResult,
    {
        let t0 = Instant::now();
        let root = comm.process_at_rank(0);
        let (mut ok, mut bad) = (0, 0);
        loop {
            let status = wait(|| root.immediate_probe());
            let (bytes, _) = root.receive_vec_with_tag::<u8>(status.tag());
            if status.tag() != TAG_CASE {
                break;
            }
            let t_case = Instant::now();
            let mut r = match wire::decode_case(&bytes) {
                Ok(case) => {
                    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| solve(&case, None)))
                        .unwrap_or_else(|p| {
                            CaseResult::failed(
                                case.index(),
                                "panic",
                                t_case.elapsed().as_secs_f64(),
                                panic_text(&p),
                            )
                        })
                }
                Err(e) => CaseResult::failed(
                    usize::MAX,
                    "error",
                    0.0,
                    format!("the case arrived malformed: {e}"),
                ),
            };
            if !self.keep_timeseries {
                r.timeseries = Vec::new();
            }
            match r.success {
                true => ok += 1,
                false => bad += 1,
            }
            root.send_with_tag(&wire::encode_result(&r)[..], TAG_RESULT);
        }
        BatchSummary {
            cases: ok + bad,
            succeeded: ok,
            failed: bad,
            seconds: t0.elapsed().as_secs_f64(),
        }
    }
}

/// Poll `probe` until a message is there: a few hundred quick polls first (a reply to a
/// request usually comes within microseconds), then polls between sleeps growing from 20 us
/// to 200 us, so that a waiting rank leaves its core to the solving ranks (a blocking MPI
/// receive spins at full speed, which on a shared or oversubscribed node slows the solves).
fn wait(mut probe: impl FnMut() -> Option<Status>) -> Status {
    for _ in 0..256 {
        if let Some(s) = probe() {
            return s;
        }
        std::hint::spin_loop();
    }
    let mut pause = Duration::from_micros(20);
    loop {
        if let Some(s) = probe() {
            return s;
        }
        std::thread::sleep(pause);
        pause = (pause * 2).min(Duration::from_micros(200));
    }
}
