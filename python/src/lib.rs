//! The `coresim` Python package's native module, `coresim._coresim`: a scenario loaded, stepped and
//! read as numpy arrays ([`sim::Sim`]), and the experiments the command line runs ([`experiments`]).
//! Errors are Python exceptions carrying the command line's messages ([`errors`]).

mod convert;
mod errors;
mod experiments;
mod held;
mod record;
mod sim;
mod snapshot;

use pyo3::prelude::*;

#[pymodule]
fn _coresim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<sim::Sim>()?;
    m.add_function(wrap_pyfunction!(experiments::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::min_mass, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::study, m)?)?;
    Ok(())
}
