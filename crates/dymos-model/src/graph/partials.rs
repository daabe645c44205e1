//! Validation and layout of declared partials.

use super::group::glob_match;
use crate::component::{BlockLayout, ComponentSetup, PartialDecl, VarLayout};
use crate::error::ModelError;
use crate::model::CompKind;

/// Expand glob patterns, check every declaration, and lay the blocks out in one flat vector
/// (constant values filled in).
pub(crate) fn layout_partials(
    path: &str,
    kind: &CompKind,
    setup: &mut ComponentSetup,
    ins: &VarLayout,
    outs: &VarLayout,
) -> Result<(Vec<BlockLayout>, Vec<f64>), ModelError> {
    let implicit = matches!(kind, CompKind::Implicit(_));
    let mut expanded: Vec<PartialDecl> = Vec::new();
    for d in std::mem::take(&mut setup.partials) {
        let bad = |reason: String| ModelError::BadPartials {
            component: path.to_string(),
            of: d.of.clone(),
            wrt: d.wrt.clone(),
            reason,
        };
        let ofs: Vec<&String> = outs
            .names()
            .iter()
            .filter(|n| glob_match(&d.of, n))
            .collect();
        if ofs.is_empty() {
            return Err(bad(format!(
                "no output matches '{}' (outputs: {})",
                d.of,
                outs.names().join(", ")
            )));
        }
        let mut wrts: Vec<&String> = ins
            .names()
            .iter()
            .filter(|n| glob_match(&d.wrt, n))
            .collect();
        if implicit {
            wrts.extend(outs.names().iter().filter(|n| glob_match(&d.wrt, n)));
        }
        if wrts.is_empty() {
            let what = if implicit { "input or output" } else { "input" };
            return Err(bad(format!(
                "no {what} matches '{}' (inputs: {})",
                d.wrt,
                ins.names().join(", ")
            )));
        }
        if d.structure.is_some() && (ofs.len() > 1 || wrts.len() > 1) {
            return Err(bad(
                "a sparse structure needs one 'of' and one 'wrt', not a pattern".into(),
            ));
        }
        // Each (of, wrt) pair's declaration; the last pair takes `d` itself (a sparse
        // block is one pair, and its `n^2` entries are not copied).
        let pairs: Vec<(String, String)> = ofs
            .iter()
            .flat_map(|of| wrts.iter().map(move |wrt| ((*of).clone(), (*wrt).clone())))
            .collect();
        let last = pairs.len() - 1;
        let mut d = Some(d);
        for (k, (of, wrt)) in pairs.into_iter().enumerate() {
            let mut e = if k == last {
                d.take().expect("taken once")
            } else {
                d.clone().expect("not taken yet")
            };
            e.of = of;
            e.wrt = wrt;
            if let Some(prev) = expanded.iter_mut().find(|p| p.of == e.of && p.wrt == e.wrt) {
                *prev = e; // a later declaration replaces an earlier one
            } else {
                expanded.push(e);
            }
        }
    }
    let mut blocks = Vec::with_capacity(expanded.len());
    let mut vals = Vec::new();
    for d in &expanded {
        let bad = |reason: String| ModelError::BadPartials {
            component: path.to_string(),
            of: d.of.clone(),
            wrt: d.wrt.clone(),
            reason,
        };
        let nof = outs.range(outs.index_of(&d.of).expect("matched")).len();
        let nwrt = match ins.index_of(&d.wrt) {
            Some(k) => ins.range(k).len(),
            None => outs.range(outs.index_of(&d.wrt).expect("matched")).len(),
        };
        let len = match &d.structure {
            None => nof * nwrt,
            Some((r, c)) => {
                if r.len() != c.len() {
                    return Err(bad(format!("{} rows but {} cols", r.len(), c.len())));
                }
                if let Some(k) = (0..r.len()).find(|&k| r[k] >= nof || c[k] >= nwrt) {
                    return Err(bad(format!(
                        "entry ({}, {}) is outside the {nof} x {nwrt} block",
                        r[k], c[k]
                    )));
                }
                r.len()
            }
        };
        if let Some(c) = &d.constant
            && c.len() != len
        {
            return Err(bad(format!(
                "{} constant values given for {len} entries",
                c.len()
            )));
        }
        blocks.push(BlockLayout {
            of: d.of.clone(),
            wrt: d.wrt.clone(),
            offset: vals.len(),
            len,
        });
        match &d.constant {
            Some(c) => vals.extend_from_slice(c),
            None => vals.extend(std::iter::repeat_n(0.0, len)),
        }
    }
    setup.partials = expanded;
    Ok((blocks, vals))
}
