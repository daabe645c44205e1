//! Recovery of Jacobian nonzeros from compressed products, and the validity check.

use super::mode::ColoringMode;
use super::partition::{Coloring, check_len};
use super::substitution::{Equations, recover_by_plan};
use crate::row_index::RowIndex;
use crate::{SparseError, compress};

impl Coloring {
    /// Recovers `J`'s nonzeros, in the pattern's CSC order, from the seed products.
    ///
    /// `fwd[c]` (length `nrows`) is `J` times the sum of `e_j` over `fwd_groups()[c]`;
    /// `rev[c]` (length `ncols`) is the sum of `e_i^T` over `rev_groups()[c]` times `J`.
    /// With direct recovery ([`Coloring::is_direct`]) each value is copied from one product
    /// entry, so recovery is exact. With substitution, some values are a product entry minus
    /// values recovered before; each carries a rounding error of about `f64::EPSILON` times
    /// the sum of the magnitudes subtracted along its chain ([`Coloring::validate`] checks
    /// `1e-12` relative on values of similar magnitude). Returns
    /// [`SparseError::LengthMismatch`] if a slice has the wrong length.
    pub fn recover(
        &self,
        fwd: &[Vec<f64>],
        rev: &[Vec<f64>],
        values: &mut [f64],
    ) -> Result<(), SparseError> {
        let p = &self.pattern;
        check_len("fwd", self.n_fwd(), fwd.len())?;
        check_len("rev", self.n_rev(), rev.len())?;
        // The names are formatted only for a mismatch: this runs at every evaluation.
        for (c, y) in fwd.iter().enumerate() {
            if y.len() != p.nrows() {
                check_len(&format!("fwd[{c}]"), p.nrows(), y.len())?;
            }
        }
        for (c, z) in rev.iter().enumerate() {
            if z.len() != p.ncols() {
                check_len(&format!("rev[{c}]"), p.ncols(), z.len())?;
            }
        }
        check_len("values", p.nnz(), values.len())?;
        if let Some(plan) = &self.subst {
            recover_by_plan(p, plan, &self.col_color, &self.row_color, fwd, rev, values);
            return Ok(());
        }
        for j in 0..p.ncols() {
            for k in p.col_range(j) {
                let i = p.row_idx()[k];
                values[k] = if self.fwd_entry[k] {
                    fwd[self.col_color[j].expect("forward entries have a colored column")][i]
                } else {
                    rev[self.row_color[i].expect("reverse entries have a colored row")][j]
                };
            }
        }
        Ok(())
    }

    /// Checks that the coloring gives exact direct recovery.
    ///
    /// Checks the shapes, that groups and colors agree, that the mode's constraints hold,
    /// and that every nonzero read from a forward product is the only nonzero of its row
    /// among the columns of its color (likewise for reverse). Finally it compresses
    /// pseudo-random values, recovers them and compares exactly.
    ///
    /// For substitution recovery it checks instead that every nonzero is recovered once,
    /// from one of its equations, after all the other members of that equation, and the
    /// simulated recovery to `1e-12` relative.
    pub fn validate(&self) -> Result<(), SparseError> {
        let p = &self.pattern;
        check_len("column colors", p.ncols(), self.col_color.len())?;
        check_len("row colors", p.nrows(), self.row_color.len())?;
        check_len("entry directions", p.nnz(), self.fwd_entry.len())?;
        check_groups(&self.fwd_groups, &self.col_color, "forward", "column")?;
        check_groups(&self.rev_groups, &self.row_color, "reverse", "row")?;
        self.check_mode()?;
        if self.subst.is_some() {
            self.check_plan()?;
            return self.check_by_simulation(1e-12);
        }
        self.check_forward_entries()?;
        self.check_reverse_entries()?;
        self.check_by_simulation(0.0)
    }

    fn check_plan(&self) -> Result<(), SparseError> {
        let p = &self.pattern;
        let plan = self.subst.as_ref().expect("a substitution plan");
        let invalid = |m: String| Err(SparseError::InvalidColoring(m));
        if self.mode != ColoringMode::Bidirectional {
            return invalid(format!("substitution recovery in mode {:?}", self.mode));
        }
        if plan.order.len() != p.nnz() || plan.ptr.len() != p.nnz() + 1 {
            return invalid("the substitution order does not cover every nonzero".into());
        }
        let eqs = Equations::new(p, &RowIndex::new(p), &self.col_color, &self.row_color);
        let mut done = vec![false; p.nnz()];
        for (s, &k) in plan.order.iter().enumerate() {
            if k >= p.nnz() || done[k] || plan.fwd[k] != self.fwd_entry[k] {
                return invalid(format!("step {s} recovers nonzero {k} twice or badly"));
            }
            let e = if plan.fwd[k] {
                eqs.eq_f[k]
            } else {
                eqs.eq_r[k]
            };
            if e == usize::MAX {
                return invalid(format!("nonzero {k} is read from a product it is not in"));
            }
            let mut expect: Vec<usize> =
                eqs.members(e).iter().copied().filter(|&m| m != k).collect();
            let mut got = plan.others[plan.ptr[s]..plan.ptr[s + 1]].to_vec();
            expect.sort_unstable();
            got.sort_unstable();
            if expect != got || got.iter().any(|&m| !done[m]) {
                return invalid(format!(
                    "step {s} (nonzero {k}) does not subtract exactly the other, already \
                     recovered, members of its product entry"
                ));
            }
            done[k] = true;
        }
        Ok(())
    }

    fn check_mode(&self) -> Result<(), SparseError> {
        let all_fwd = self.fwd_entry.iter().all(|&f| f);
        let all_rev = self.fwd_entry.iter().all(|&f| !f);
        let singletons = |g: &[Vec<usize>], n: usize| {
            g.len() == n && g.iter().enumerate().all(|(c, grp)| grp[..] == [c])
        };
        let ok = match self.mode {
            ColoringMode::Forward => all_fwd && self.rev_groups.is_empty(),
            ColoringMode::Reverse => all_rev && self.fwd_groups.is_empty(),
            ColoringMode::ForwardUncolored => {
                all_fwd
                    && self.rev_groups.is_empty()
                    && singletons(&self.fwd_groups, self.pattern.ncols())
            }
            ColoringMode::ReverseUncolored => {
                all_rev
                    && self.fwd_groups.is_empty()
                    && singletons(&self.rev_groups, self.pattern.nrows())
            }
            ColoringMode::Bidirectional => true,
        };
        if ok {
            Ok(())
        } else {
            Err(SparseError::InvalidColoring(format!(
                "the groups and entry directions do not fit mode {:?}",
                self.mode
            )))
        }
    }

    fn check_forward_entries(&self) -> Result<(), SparseError> {
        let p = &self.pattern;
        let mut hits = vec![0usize; p.nrows()];
        for (c, group) in self.fwd_groups.iter().enumerate() {
            for &j in group {
                for &i in p.col(j) {
                    hits[i] += 1;
                }
            }
            for &j in group {
                for k in p.col_range(j) {
                    let i = p.row_idx()[k];
                    if self.fwd_entry[k] && hits[i] != 1 {
                        return Err(SparseError::InvalidColoring(format!(
                            "nonzero ({i}, {j}) is read from forward color {c}, but {} columns \
                             of that color have a nonzero in row {i}",
                            hits[i]
                        )));
                    }
                }
            }
            for &j in group {
                for &i in p.col(j) {
                    hits[i] = 0;
                }
            }
        }
        let unseeded = p
            .entries()
            .enumerate()
            .find(|&(k, (_, j))| self.fwd_entry[k] && self.col_color[j].is_none());
        if let Some((_, (i, j))) = unseeded {
            return Err(SparseError::InvalidColoring(format!(
                "nonzero ({i}, {j}) is read forward but column {j} has no forward color"
            )));
        }
        Ok(())
    }

    fn check_reverse_entries(&self) -> Result<(), SparseError> {
        let p = &self.pattern;
        let rows = RowIndex::new(p);
        let mut hits = vec![0usize; p.ncols()];
        for (c, group) in self.rev_groups.iter().enumerate() {
            for &i in group {
                for q in rows.range(i) {
                    hits[rows.col[q]] += 1;
                }
            }
            for &i in group {
                for q in rows.range(i) {
                    let j = rows.col[q];
                    if !self.fwd_entry[rows.entry[q]] && hits[j] != 1 {
                        return Err(SparseError::InvalidColoring(format!(
                            "nonzero ({i}, {j}) is read from reverse color {c}, but {} rows \
                             of that color have a nonzero in column {j}",
                            hits[j]
                        )));
                    }
                }
            }
            for &i in group {
                for q in rows.range(i) {
                    hits[rows.col[q]] = 0;
                }
            }
        }
        let unseeded = p
            .entries()
            .enumerate()
            .find(|&(k, (i, _))| !self.fwd_entry[k] && self.row_color[i].is_none());
        if let Some((_, (i, j))) = unseeded {
            return Err(SparseError::InvalidColoring(format!(
                "nonzero ({i}, {j}) is read in reverse but row {i} has no reverse color"
            )));
        }
        Ok(())
    }

    fn check_by_simulation(&self, rel_tol: f64) -> Result<(), SparseError> {
        let mut state = 0x9E37_79B9_7F4A_7C15_u64 ^ self.pattern.nnz() as u64;
        let values: Vec<f64> = (0..self.pattern.nnz())
            .map(|_| {
                let bits = splitmix64(&mut state);
                let magnitude = 1.0 + (bits >> 11) as f64 / (1u64 << 53) as f64;
                if bits & 1 == 0 { magnitude } else { -magnitude }
            })
            .collect();
        let (fwd, rev) = compress(self, &values);
        let mut recovered = vec![0.0; values.len()];
        self.recover(&fwd, &rev, &mut recovered)?;
        let off = |k: usize| (recovered[k] - values[k]).abs() > rel_tol * values[k].abs();
        match (0..values.len()).find(|&k| off(k) || recovered[k].is_nan()) {
            None => Ok(()),
            Some(k) => Err(SparseError::InvalidColoring(format!(
                "simulated recovery of nonzero {k} gave {} instead of {}",
                recovered[k], values[k]
            ))),
        }
    }
}

/// Checks that `groups[c]` is exactly the set of indices colored `c`, with no group empty.
fn check_groups(
    groups: &[Vec<usize>],
    colors: &[Option<usize>],
    dir: &str,
    axis: &str,
) -> Result<(), SparseError> {
    let invalid = |msg: String| Err(SparseError::InvalidColoring(msg));
    let mut members = 0;
    for (c, group) in groups.iter().enumerate() {
        if group.is_empty() {
            return invalid(format!("{dir} color {c} is unused"));
        }
        if group.windows(2).any(|w| w[0] >= w[1]) {
            return invalid(format!("{dir} group {c} is not strictly increasing"));
        }
        for &v in group {
            if colors.get(v).copied().flatten() != Some(c) {
                return invalid(format!(
                    "{axis} {v} is in {dir} group {c} but not colored {c}"
                ));
            }
        }
        members += group.len();
    }
    let colored = colors.iter().flatten().count();
    if colored != members {
        return invalid(format!(
            "{colored} {axis}s have a {dir} color but the groups hold {members}"
        ));
    }
    Ok(())
}

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
