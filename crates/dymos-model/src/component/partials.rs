//! The values of a component's declared partial derivatives.

/// Where one declared block lives in the component's flat partials vector.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BlockLayout {
    pub of: String,
    pub wrt: String,
    pub offset: usize,
    pub len: usize,
}

/// Mutable access to the declared blocks of partials, in the order of their declared
/// structure (row-major for dense blocks): `partials.set("f", "x", &[2.0 * x - 6.0])`.
#[derive(Debug)]
pub struct Partials<'a> {
    blocks: &'a [BlockLayout],
    data: &'a mut [f64],
}

impl<'a> Partials<'a> {
    pub(crate) fn new(blocks: &'a [BlockLayout], data: &'a mut [f64]) -> Self {
        Partials { blocks, data }
    }
    /// The values of the block `d of / d wrt`, or `None` if it was not declared.
    pub fn get_mut(&mut self, of: &str, wrt: &str) -> Option<&mut [f64]> {
        let b = self.blocks.iter().find(|b| b.of == of && b.wrt == wrt)?;
        Some(&mut self.data[b.offset..b.offset + b.len])
    }
    /// Where the block `d of / d wrt` starts in [`Self::data_mut`], or `None` if it was
    /// not declared: a component that writes the same blocks at every node looks each one
    /// up once per evaluation instead of once per node (a name search each time).
    pub(crate) fn offset_of(&self, of: &str, wrt: &str) -> Option<usize> {
        self.blocks
            .iter()
            .find(|b| b.of == of && b.wrt == wrt)
            .map(|b| b.offset)
    }
    /// Every block's values, flat, at the offsets of [`Self::offset_of`].
    pub(crate) fn data_mut(&mut self) -> &mut [f64] {
        self.data
    }
    /// Set the block `d of / d wrt`; panics with a clear message if it was not declared
    /// or the length is wrong.
    pub fn set(&mut self, of: &str, wrt: &str, values: &[f64]) {
        match self.get_mut(of, wrt) {
            Some(dst) if dst.len() == values.len() => dst.copy_from_slice(values),
            Some(dst) => panic!(
                "partials of '{of}' wrt '{wrt}' have {} values, {} given",
                dst.len(),
                values.len()
            ),
            None => panic!("partials of '{of}' wrt '{wrt}' were not declared in setup"),
        }
    }
    /// Set one entry of a block.
    pub fn set_entry(&mut self, of: &str, wrt: &str, k: usize, value: f64) {
        match self.get_mut(of, wrt) {
            Some(dst) => dst[k] = value,
            None => panic!("partials of '{of}' wrt '{wrt}' were not declared in setup"),
        }
    }
}
