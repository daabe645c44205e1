//! Named views of a component's flat input, output and residual vectors.

use std::ops::{Index, IndexMut};

/// The names and offsets of a component's variables of one kind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VarLayout {
    pub(crate) names: Vec<String>,
    /// `offsets[k]..offsets[k + 1]` is variable `k`; length `names.len() + 1`.
    pub(crate) offsets: Vec<usize>,
}

impl VarLayout {
    pub(crate) fn new(names: Vec<String>, sizes: &[usize]) -> Self {
        let mut offsets = Vec::with_capacity(sizes.len() + 1);
        offsets.push(0);
        for s in sizes {
            offsets.push(offsets.last().copied().unwrap_or(0) + s);
        }
        VarLayout { names, offsets }
    }
    /// Index of a variable by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        // Hot in per-node functions: reject on length and first byte before comparing.
        let b = name.as_bytes();
        self.names.iter().position(|n| {
            let a = n.as_bytes();
            a.len() == b.len() && a.first() == b.first() && a == b
        })
    }
    /// Range of a variable in the flat vector.
    pub fn range(&self, k: usize) -> std::ops::Range<usize> {
        self.offsets[k]..self.offsets[k + 1]
    }
    /// Total flat size.
    pub fn size(&self) -> usize {
        self.offsets.last().copied().unwrap_or(0)
    }
    /// The variable names in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }
    fn lookup(&self, name: &str) -> std::ops::Range<usize> {
        match self.index_of(name) {
            Some(k) => self.range(k),
            None => panic!(
                "no variable '{name}' in this component (it has: {}); declare it in setup",
                self.names.join(", ")
            ),
        }
    }
}

/// Read-only named access to a flat vector: `vals["x"]` is the slice of variable `x`.
#[derive(Debug, Clone, Copy)]
pub struct Vals<'a> {
    layout: &'a VarLayout,
    data: &'a [f64],
}

impl<'a> Vals<'a> {
    /// Wrap a flat vector with its layout.
    pub fn new(layout: &'a VarLayout, data: &'a [f64]) -> Self {
        Vals { layout, data }
    }
    /// The slice of a variable, or `None` when there is no such variable.
    pub fn get(&self, name: &str) -> Option<&'a [f64]> {
        self.layout
            .index_of(name)
            .map(|k| &self.data[self.layout.range(k)])
    }
    /// The first (or only) value of a variable; panics with a clear message if unknown.
    pub fn scalar(&self, name: &str) -> f64 {
        self[name][0]
    }
    /// The whole flat vector.
    pub fn as_slice(&self) -> &'a [f64] {
        self.data
    }
}

impl Index<&str> for Vals<'_> {
    type Output = [f64];
    fn index(&self, name: &str) -> &[f64] {
        &self.data[self.layout.lookup(name)]
    }
}

/// Mutable named access to a flat vector: `vals["y"][0] = 1.0`.
#[derive(Debug)]
pub struct ValsMut<'a> {
    layout: &'a VarLayout,
    data: &'a mut [f64],
}

impl<'a> ValsMut<'a> {
    /// Wrap a flat vector with its layout.
    pub fn new(layout: &'a VarLayout, data: &'a mut [f64]) -> Self {
        ValsMut { layout, data }
    }
    /// Set a variable from a slice of its size.
    pub fn set(&mut self, name: &str, values: &[f64]) {
        self[name].copy_from_slice(values);
    }
    /// The whole flat vector.
    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        self.data
    }
    /// A read-only view.
    pub fn as_vals(&self) -> Vals<'_> {
        Vals::new(self.layout, self.data)
    }
}

impl Index<&str> for ValsMut<'_> {
    type Output = [f64];
    fn index(&self, name: &str) -> &[f64] {
        &self.data[self.layout.lookup(name)]
    }
}

impl IndexMut<&str> for ValsMut<'_> {
    fn index_mut(&mut self, name: &str) -> &mut [f64] {
        let r = self.layout.lookup(name);
        &mut self.data[r]
    }
}
