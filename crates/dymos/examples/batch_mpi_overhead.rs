//! MPI's own cost per case in [`Batch::run_mpi_with`]: a batch of trivial cases (the
//! "solve" returns at once a result the size of a brachistochrone's: status, message and
//! ten named outputs), so the wall time is all dispatch: a case to a rank, its result back,
//! decoding it and handing it to a sink on rank 0. With one rank the same batch runs on
//! one thread (`run_with`), the threads' own cost per case, for comparison.
//!
//! ```sh
//! cargo build --release --workspace --features dymos/mpi --example batch_mpi_overhead
//! mpirun -n 2 target/release/examples/batch_mpi_overhead 20000
//! ```

use dymos::batch::mpi::rsmpi;
use dymos::batch::mpi::rsmpi::topology::Communicator;
use dymos::batch::{Batch, Case, CaseResult, SinkError};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args().nth(1).map_or(Ok(20_000), |s| s.parse())?;
    let universe = rsmpi::initialize().ok_or("MPI initialized twice")?;
    let world = universe.world();
    let cases = match world.rank() {
        0 => (0..n)
            .map(|i| Case::new(i, [("x_f", 5.0 + i as f64 * 1e-3)]))
            .collect(),
        _ => Vec::new(),
    };
    let batch = Batch::new(cases).jobs(1);
    let solve = |case: &Case, _: Option<dymos::batch::Neighbour>| CaseResult {
        index: case.index(),
        status: "optimal".into(),
        success: true,
        objective: Some(case.index() as f64),
        iterations: Some(13),
        seconds: 0.0,
        message: "Optimal Solution Found.".into(),
        outputs: (0..10)
            .map(|k| (format!("phase0.output{k}"), k as f64))
            .collect(),
        timeseries: Vec::new(),
        warm_from: None,
    };
    let mut received = 0usize;
    let mut sink = |_: CaseResult| -> Result<(), SinkError> {
        received += 1;
        Ok(())
    };
    let s = batch.run_mpi_with(&world, solve, &mut sink)?;
    if world.rank() == 0 {
        println!(
            "{} ranks ({}): {} cases in {:.3} s, {:.1} us per case",
            world.size(),
            match world.size() {
                1 => "one thread, run_with",
                _ => "rank 0 dispatching",
            },
            s.cases,
            s.seconds,
            s.seconds / s.cases as f64 * 1e6
        );
        assert_eq!(received, n);
    }
    Ok(())
}
