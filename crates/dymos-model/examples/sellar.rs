//! A coupled MDA under an optimizer: the Sellar problem with Newton on the coupled
//! disciplines, exact totals through the implicit function theorem and an exact Hessian.
//!
//! `cargo run -p dymos-model --example sellar`

use dymos_model::{HessianSource, NonlinearSolver};
use dymos_nlp::{NlpSettings, default_solver};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut p = dymos_problems::sellar::sellar(NonlinearSolver::newton(), true);
    p.setup()?;
    p.run_model()?;
    println!("{}", p.check_partials(1e-6)?);
    let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
    let exact = matches!(r.hessian, HessianSource::Exact);
    println!(
        "status {}, objective {:.5} (known 3.18339), exact Hessian: {exact}",
        r.status(),
        r.objective
    );
    println!("z = {:?}, x = {:?}", p.get_val("z")?, p.get_val("x")?);
    Ok(())
}
