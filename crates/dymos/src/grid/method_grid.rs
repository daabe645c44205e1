//! The builder shared by the grids whose method has options of its own (explicit and
//! Picard shooting): the segment layout is set as on any grid, the method's options only
//! on its own grid type, so they cannot be given to a grid where they would mean nothing.

use super::spec::{GridSpec, SegmentOrders, Transcription};

/// A grid of a method with options `T` being specified: made by
/// [`GridSpec::explicit_shooting`] ([`ShootingGrid`](super::ShootingGrid)) or
/// [`GridSpec::picard_shooting`] ([`PicardGrid`](super::PicardGrid)), finished into a
/// [`GridSpec`] by `into()` (a [`Phase`](crate::Phase) takes it as it is).
#[derive(Debug, Clone, PartialEq)]
pub struct MethodGrid<T> {
    pub(super) spec: GridSpec,
    pub(super) opts: T,
}

impl<T: Copy + Into<Transcription>> MethodGrid<T> {
    /// `segments` segments of `order` nodes with the method's default options.
    pub(super) fn new(segments: usize, order: usize, opts: T) -> Self {
        MethodGrid {
            spec: GridSpec::new(opts.into(), segments, order),
            opts,
        }
    }
}

impl<T> MethodGrid<T> {
    /// Sets the number of nodes of each segment (one value, or one per segment): the
    /// control nodes under explicit shooting, the state nodes under Picard shooting.
    pub fn with_orders(mut self, orders: impl Into<SegmentOrders>) -> Self {
        self.spec.orders = orders.into();
        self
    }
    /// Sets the segment ends in phase tau.
    pub fn with_segment_ends(mut self, ends: Vec<f64>) -> Self {
        self.spec.segment_ends = Some(ends);
        self
    }
    /// Sets whether the control values at segment boundaries are shared (the default, as
    /// Dymos' compressed Gauss-Lobatto control grid) or separate, tied by continuity
    /// constraints.
    pub fn with_compressed(mut self, compressed: bool) -> Self {
        self.spec.compressed = compressed;
        self
    }
}

impl<T: Into<Transcription>> From<MethodGrid<T>> for GridSpec {
    fn from(g: MethodGrid<T>) -> Self {
        GridSpec {
            transcription: g.opts.into(),
            ..g.spec
        }
    }
}
