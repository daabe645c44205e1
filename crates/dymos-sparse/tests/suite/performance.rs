//! Scaling sanity checks (correctness only, no timing assertions).

use crate::common;

use common::{arrowhead, banded, round_trip, values_for};
use dymos_sparse::{Coloring, ColoringMode};

#[test]
fn large_banded_pattern() {
    let p = banded(20_000, 2, 2);
    let f = Coloring::forward(&p);
    assert_eq!(f.n_fwd(), 5);
    f.validate().unwrap();
    let values = values_for(&p, 3);
    assert_eq!(round_trip(&f, &values), values);
    let best = Coloring::best(&p);
    assert_eq!((best.mode(), best.n_total()), (ColoringMode::Forward, 5));
}

#[test]
fn large_arrowhead_best() {
    // best() must not pay for the n-color forward/reverse colorings of the dense lines.
    let p = arrowhead(6_000, 3);
    let best = Coloring::best(&p);
    assert_eq!(best.mode(), ColoringMode::Bidirectional);
    assert!(best.n_total() <= 5);
    best.validate().unwrap();
}
