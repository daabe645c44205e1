//! An option dict of the Python layer, taken key by key: every key is consumed by the
//! code that understands it, and [`Opts::finish`] refuses one left over, so a mismatch
//! between the Python and Rust layers is an error naming the option, never ignored.

use pyo3::conversion::FromPyObjectOwned;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// An option dict whose keys are taken one by one; [`Opts::finish`] refuses what is left.
pub struct Opts<'py> {
    pub(crate) what: String,
    items: Vec<(String, Bound<'py, PyAny>)>,
}

impl<'py> Opts<'py> {
    /// The dict `obj`, described as `what` in errors.
    pub fn new(what: impl Into<String>, obj: &Bound<'py, PyAny>) -> PyResult<Self> {
        let what = what.into();
        let d = obj
            .cast::<PyDict>()
            .map_err(|_| PyTypeError::new_err(format!("{what}: options must be a dict")))?;
        let mut items = Vec::new();
        for (k, v) in d.iter() {
            items.push((k.extract::<String>()?, v));
        }
        Ok(Opts { what, items })
    }
    /// Take the key as `T` (`None` when absent); a value of another type is a `TypeError`
    /// naming the call and the option.
    pub fn take<T: FromPyObjectOwned<'py>>(&mut self, key: &str) -> PyResult<Option<T>> {
        match self.items.iter().position(|(k, _)| k == key) {
            None => Ok(None),
            Some(i) => {
                let (_, v) = self.items.remove(i);
                v.extract::<T>().map(Some).map_err(|e| {
                    let e: PyErr = e.into();
                    PyTypeError::new_err(format!("{}: option '{key}': {e}", self.what))
                })
            }
        }
    }
    /// The builder `b` with the key applied by `f` when present (`b` as it was when absent):
    /// one line per option, `s = o.apply(s, "scaler", StateOptions::scaler)?`.
    pub fn apply<T: FromPyObjectOwned<'py>, B>(
        &mut self,
        b: B,
        key: &str,
        f: impl FnOnce(B, T) -> B,
    ) -> PyResult<B> {
        Ok(match self.take::<T>(key)? {
            Some(v) => f(b, v),
            None => b,
        })
    }
    /// Take the key as a number.
    pub fn f64(&mut self, key: &str) -> PyResult<Option<f64>> {
        self.take(key)
    }
    /// Take the key as a flag.
    pub fn bool(&mut self, key: &str) -> PyResult<Option<bool>> {
        self.take(key)
    }
    /// Take the key as a string.
    pub fn string(&mut self, key: &str) -> PyResult<Option<String>> {
        self.take(key)
    }
    /// Take the key as a count.
    pub fn usize(&mut self, key: &str) -> PyResult<Option<usize>> {
        self.take(key)
    }
    /// Take a key that is a number or a list of numbers.
    pub fn num_or_list(&mut self, key: &str) -> PyResult<Option<Vec<f64>>> {
        if let Some(i) = self.items.iter().position(|(k, _)| k == key)
            && self.items[i].1.extract::<f64>().is_ok()
        {
            return Ok(self.f64(key)?.map(|v| vec![v]));
        }
        self.take(key)
    }
    /// Take a key that is a flag or a list of flags.
    pub fn flag_or_list(&mut self, key: &str) -> PyResult<Option<Result<bool, Vec<bool>>>> {
        if let Some(i) = self.items.iter().position(|(k, _)| k == key)
            && self.items[i].1.extract::<bool>().is_ok()
        {
            return Ok(self.bool(key)?.map(Ok));
        }
        Ok(self.take::<Vec<bool>>(key)?.map(Err))
    }
    /// Take a key that is a dict.
    pub fn take_dict(&mut self, key: &str) -> PyResult<Option<Bound<'py, PyDict>>> {
        match self.items.iter().position(|(k, _)| k == key) {
            None => Ok(None),
            Some(i) => {
                let (_, v) = self.items.remove(i);
                v.cast_into::<PyDict>().map(Some).map_err(|_| {
                    PyTypeError::new_err(format!("{}: option '{key}' must be a dict", self.what))
                })
            }
        }
    }
    /// Refuse the keys left.
    pub fn finish(self) -> PyResult<()> {
        match self.items.first() {
            None => Ok(()),
            Some((k, _)) => Err(PyTypeError::new_err(format!(
                "{}: unknown option '{k}'",
                self.what
            ))),
        }
    }
}
