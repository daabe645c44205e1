//! Setup: turn the tree of groups into the flat [`Model`].
//!
//! 1. collect components depth first, resolving each group's connections in its namespace;
//! 2. connect inputs promoted to an output's name, and give unconnected inputs automatic
//!    independent variables;
//! 3. order each group's children by their data dependencies (cycles need a solver);
//! 4. lay the outputs out in one global vector in execution order.

use super::group::{Group, System, glob_match};
use super::order::order_children;
use crate::component::{ComponentSetup, VarLayout};
use crate::error::ModelError;
use crate::model::{ChildRef, CompKind, FlatComp, GroupRt, InVar, Model, OutVar};
use crate::solvers::NonlinearSolver;
use crate::units;
use crate::vars::{Shape, VarSpec};
use std::collections::HashMap;

/// Name of the automatic independent-variable component.
pub(crate) const AUTO_IVC: &str = "_auto_ivc";

struct TComp {
    path: String,
    kind: CompKind,
    setup: ComponentSetup,
    /// Temp group index of its parent.
    parent: usize,
}

struct TGroup {
    path: String,
    children: Vec<ChildRef>,
    solver: Option<NonlinearSolver>,
    parent: Option<usize>,
}

/// A temp variable id: (temp component, local index).
type TVar = (usize, usize);

struct Collector {
    comps: Vec<TComp>,
    groups: Vec<TGroup>,
    /// For each temp input: its source temp output and src_indices.
    sources: HashMap<TVar, (TVar, Option<Vec<usize>>)>,
}

/// Set up a model from its root group.
pub(crate) fn setup(root: Group) -> Result<Model, ModelError> {
    let mut col = Collector {
        comps: Vec::new(),
        groups: Vec::new(),
        sources: HashMap::new(),
    };
    let (outs, ins) = col.collect(root, String::new(), None)?;
    // Implicit connections through promotion at the root, then automatic IVCs.
    let out_by_name: HashMap<&str, TVar> = outs.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let mut auto: Vec<(String, TVar)> = Vec::new(); // promoted name -> first input
    let mut auto_of: HashMap<TVar, usize> = HashMap::new();
    for (name, tv) in &ins {
        if let Some(&o) = out_by_name.get(name.as_str()) {
            if let Some((prev, _)) = col.sources.get(tv)
                && *prev != o
            {
                return Err(ModelError::TwoSources {
                    input: col.abs_in(*tv),
                    first: col.abs_out(*prev),
                    second: col.abs_out(o),
                });
            }
            col.sources.insert(*tv, (o, None));
        } else if !col.sources.contains_key(tv) {
            let k = match auto.iter().position(|(n, _)| n == name) {
                Some(k) => k,
                None => {
                    auto.push((name.clone(), *tv));
                    auto.len() - 1
                }
            };
            auto_of.insert(*tv, k);
        }
    }
    // The automatic IVC is a temp component of its own, run first.
    let auto_idx = col.comps.len();
    let mut auto_setup = ComponentSetup::default();
    for (k, (name, first)) in auto.iter().enumerate() {
        let spec = &col.comps[first.0].setup.inputs[first.1];
        let mut o = VarSpec::new(&format!("v{k}"), spec.shape.clone());
        o.units = spec.units.clone();
        o.val = spec.val.clone();
        o.desc = name.clone();
        auto_setup.outputs.push(o);
    }
    col.comps.push(TComp {
        path: AUTO_IVC.to_string(),
        kind: CompKind::Ivc,
        setup: auto_setup,
        parent: 0,
    });
    for (tv, k) in &auto_of {
        col.sources.insert(*tv, ((auto_idx, *k), None));
    }
    let auto_prom: Vec<String> = auto.iter().map(|(n, _)| n.clone()).collect();
    finish(col, auto_idx, &outs, &ins, &auto_prom)
}

impl Collector {
    fn abs_out(&self, v: TVar) -> String {
        join(
            &self.comps[v.0].path,
            &self.comps[v.0].setup.outputs[v.1].name,
        )
    }
    fn abs_in(&self, v: TVar) -> String {
        join(
            &self.comps[v.0].path,
            &self.comps[v.0].setup.inputs[v.1].name,
        )
    }

    /// Collect a group; return its outputs and inputs under their names in its namespace.
    #[allow(clippy::type_complexity)]
    fn collect(
        &mut self,
        group: Group,
        path: String,
        parent: Option<usize>,
    ) -> Result<(Vec<(String, TVar)>, Vec<(String, TVar)>), ModelError> {
        let gidx = self.groups.len();
        self.groups.push(TGroup {
            path: path.clone(),
            children: Vec::new(),
            solver: group.solver,
            parent,
        });
        let mut outs: Vec<(String, TVar)> = Vec::new();
        let mut ins: Vec<(String, TVar)> = Vec::new();
        let mut seen: Vec<String> = Vec::new();
        for child in group.children {
            if child.name.is_empty() || child.name.contains('.') {
                return Err(ModelError::BadProblem(format!(
                    "subsystem name '{}' in group '{}' must be non-empty and contain no '.'",
                    child.name,
                    display_path(&path)
                )));
            }
            if seen.contains(&child.name) {
                return Err(ModelError::DuplicateSystem {
                    group: display_path(&path),
                    name: child.name,
                });
            }
            seen.push(child.name.clone());
            let cpath = join(&path, &child.name);
            let promote = |n: &str| {
                if child.promotes.iter().any(|p| glob_match(p, n)) {
                    n.to_string()
                } else {
                    format!("{}.{}", child.name, n)
                }
            };
            match child.system {
                System::Group(g) => {
                    let sub = self.groups.len();
                    self.groups[gidx].children.push(ChildRef::Group(sub));
                    let (co, ci) = self.collect(g, cpath, Some(gidx))?;
                    outs.extend(co.into_iter().map(|(n, v)| (promote(&n), v)));
                    ins.extend(ci.into_iter().map(|(n, v)| (promote(&n), v)));
                }
                sys => {
                    // User code: a panic in setup is an error naming the component.
                    let guard = |f: &mut dyn FnMut()| {
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|p| {
                            ModelError::ComponentSetup {
                                component: cpath.clone(),
                                reason: crate::model::panic_message(p),
                            }
                        })
                    };
                    let (kind, mut setup) = match sys {
                        System::Explicit(mut e) => {
                            let mut s = ComponentSetup::default();
                            guard(&mut || e.setup(&mut s))?;
                            (CompKind::Explicit(e), s)
                        }
                        System::Implicit(mut im) => {
                            let mut s = ComponentSetup::default();
                            guard(&mut || im.setup(&mut s))?;
                            (CompKind::Implicit(im), s)
                        }
                        System::Ivc(ivc) => {
                            let s = ComponentSetup {
                                outputs: ivc.outputs,
                                ..Default::default()
                            };
                            (CompKind::Ivc, s)
                        }
                        System::Group(_) => unreachable!("handled above"),
                    };
                    check_unique(&cpath, &mut setup)?;
                    let c = self.comps.len();
                    for (k, o) in setup.outputs.iter().enumerate() {
                        outs.push((promote(&o.name), (c, k)));
                    }
                    for (k, i) in setup.inputs.iter().enumerate() {
                        ins.push((promote(&i.name), (c, k)));
                    }
                    self.groups[gidx].children.push(ChildRef::Comp(c));
                    self.comps.push(TComp {
                        path: cpath,
                        kind,
                        setup,
                        parent: gidx,
                    });
                }
            }
        }
        // Two outputs promoted to one name.
        let mut by_name: HashMap<&str, TVar> = HashMap::new();
        for (n, v) in &outs {
            if let Some(prev) = by_name.insert(n.as_str(), *v) {
                return Err(ModelError::PromotedOutputClash {
                    group: display_path(&path),
                    name: n.clone(),
                    first: self.abs_out(prev),
                    second: self.abs_out(*v),
                });
            }
        }
        // Explicit connections, in this group's namespace.
        for conn in &group.connections {
            let bad = |reason: String| ModelError::BadConnection {
                group: display_path(&path),
                src: conn.src.clone(),
                tgt: conn.tgt.clone(),
                reason,
            };
            let src = match by_name.get(conn.src.as_str()) {
                Some(&s) => s,
                None => {
                    let reason = if ins.iter().any(|(n, _)| n == &conn.src) {
                        format!("'{}' is an input, not an output", conn.src)
                    } else {
                        format!(
                            "no output named '{}'{}",
                            conn.src,
                            suggest(&conn.src, outs.iter().map(|(n, _)| n.as_str()))
                        )
                    };
                    return Err(bad(reason));
                }
            };
            let tgts: Vec<TVar> = ins
                .iter()
                .filter(|(n, _)| n == &conn.tgt)
                .map(|(_, v)| *v)
                .collect();
            if tgts.is_empty() {
                let reason = if by_name.contains_key(conn.tgt.as_str()) {
                    format!("'{}' is an output, not an input", conn.tgt)
                } else {
                    format!(
                        "no input named '{}'{}",
                        conn.tgt,
                        suggest(&conn.tgt, ins.iter().map(|(n, _)| n.as_str()))
                    )
                };
                return Err(bad(reason));
            }
            for t in tgts {
                if let Some((prev, _)) = self.sources.get(&t) {
                    return Err(ModelError::TwoSources {
                        input: self.abs_in(t),
                        first: self.abs_out(*prev),
                        second: self.abs_out(src),
                    });
                }
                self.sources.insert(t, (src, conn.src_indices.clone()));
            }
        }
        Ok((outs, ins))
    }
}

fn check_unique(path: &str, s: &mut ComponentSetup) -> Result<(), ModelError> {
    let mut names: Vec<&str> = Vec::new();
    for v in s.inputs.iter().chain(s.outputs.iter()) {
        if names.contains(&v.name.as_str()) {
            return Err(ModelError::DuplicateVariable {
                component: path.to_string(),
                name: v.name.clone(),
            });
        }
        names.push(&v.name);
        if v.expanded_val().is_none() {
            return Err(ModelError::ShapeMismatch {
                name: join(path, &v.name),
                reason: format!(
                    "default value has {} entries but shape {} has {}",
                    v.val.len(),
                    v.shape,
                    v.size()
                ),
            });
        }
    }
    Ok(())
}

/// Order, lay out and convert units.
fn finish(
    col: Collector,
    auto_idx: usize,
    outs: &[(String, TVar)],
    ins: &[(String, TVar)],
    auto_prom: &[String],
) -> Result<Model, ModelError> {
    let Collector {
        comps: tcomps,
        groups: tgroups,
        sources,
    } = col;
    // Data edges between temp components: src comp -> tgt comp.
    let mut edges: Vec<(usize, usize)> = sources.iter().map(|(t, (s, _))| (s.0, t.0)).collect();
    edges.sort_unstable();
    edges.dedup();
    let comp_parent: Vec<usize> = tcomps.iter().map(|c| c.parent).collect();
    let group_parent: Vec<Option<usize>> = tgroups.iter().map(|g| g.parent).collect();
    let group_paths: Vec<String> = tgroups.iter().map(|g| display_path(&g.path)).collect();
    let comp_paths: Vec<String> = tcomps.iter().map(|c| c.path.clone()).collect();
    let mut sorted_children: Vec<Vec<ChildRef>> = Vec::with_capacity(tgroups.len());
    for (g, tg) in tgroups.iter().enumerate() {
        let (ch, cycle) = order_children(
            g,
            &tg.children,
            &edges,
            &comp_parent,
            &group_parent,
            auto_idx,
        );
        if let Some(cycle) = cycle.filter(|_| tg.solver.is_none()) {
            let names: Vec<String> = cycle
                .iter()
                .map(|c| match c {
                    ChildRef::Comp(k) => comp_paths[*k].clone(),
                    ChildRef::Group(k) => group_paths[*k].clone(),
                })
                .collect();
            return Err(ModelError::CycleWithoutSolver {
                group: group_paths[g].clone(),
                cycle: names.join(", "),
            });
        }
        sorted_children.push(ch);
    }
    // Final order: the automatic IVC first, then depth first over sorted children.
    let mut order: Vec<usize> = vec![auto_idx];
    let mut groups: Vec<GroupRt> = Vec::with_capacity(tgroups.len());
    let mut gmap = vec![usize::MAX; tgroups.len()];
    let mut tg_solvers: Vec<Option<NonlinearSolver>> =
        tgroups.into_iter().map(|g| g.solver).collect();
    lay_out(
        0,
        &sorted_children,
        &mut order,
        &mut groups,
        &mut gmap,
        &group_paths,
        &mut tg_solvers,
    );
    // Root group's children include the auto IVC first.
    groups[0].children.insert(0, ChildRef::Comp(usize::MAX));
    groups[0].comps.start = 0;
    let mut new_index = vec![0usize; tcomps.len()];
    for (k, &c) in order.iter().enumerate() {
        new_index[c] = k;
    }
    for g in &mut groups {
        for ch in &mut g.children {
            if let ChildRef::Comp(c) = ch {
                *c = if *c == usize::MAX { 0 } else { new_index[*c] };
            }
        }
    }
    build_model(
        tcomps, order, &new_index, groups, sources, outs, ins, auto_prom,
    )
}

fn lay_out(
    g: usize,
    sorted: &[Vec<ChildRef>],
    order: &mut Vec<usize>,
    groups: &mut Vec<GroupRt>,
    gmap: &mut [usize],
    paths: &[String],
    solvers: &mut [Option<NonlinearSolver>],
) {
    let gi = groups.len();
    gmap[g] = gi;
    let start = order.len();
    groups.push(GroupRt {
        path: paths[g].clone(),
        children: Vec::new(),
        comps: start..start,
        u_range: 0..0,
        solver: solvers[g].take(),
    });
    let mut children = Vec::new();
    for ch in &sorted[g] {
        match *ch {
            ChildRef::Comp(c) => {
                children.push(ChildRef::Comp(c));
                order.push(c);
            }
            ChildRef::Group(sub) => {
                lay_out(sub, sorted, order, groups, gmap, paths, solvers);
                children.push(ChildRef::Group(gmap[sub]));
            }
        }
    }
    groups[gi].children = children;
    groups[gi].comps = start..order.len();
}

#[allow(clippy::too_many_arguments)]
fn build_model(
    tcomps: Vec<TComp>,
    order: Vec<usize>,
    new_index: &[usize],
    mut groups: Vec<GroupRt>,
    sources: HashMap<TVar, (TVar, Option<Vec<usize>>)>,
    outs: &[(String, TVar)],
    ins: &[(String, TVar)],
    auto_prom: &[String],
) -> Result<Model, ModelError> {
    let prom_out: HashMap<TVar, &str> = outs.iter().map(|(n, v)| (*v, n.as_str())).collect();
    let prom_in: HashMap<TVar, &str> = ins.iter().map(|(n, v)| (*v, n.as_str())).collect();
    let mut slots: Vec<Option<TComp>> = tcomps.into_iter().map(Some).collect();
    let mut comps = Vec::with_capacity(order.len());
    let mut outputs: Vec<OutVar> = Vec::new();
    let mut inputs: Vec<InVar> = Vec::new();
    let mut u: Vec<f64> = Vec::new();
    let mut out_id: HashMap<TVar, usize> = HashMap::new();
    let mut in_tvar: Vec<TVar> = Vec::new();
    for (ci, &tc) in order.iter().enumerate() {
        let t = slots[tc].take().expect("each component once");
        let ustart = u.len();
        for (k, o) in t.setup.outputs.iter().enumerate() {
            let id = outputs.len();
            let abs = join(&t.path, &o.name);
            let prom = if tc == order[0] {
                auto_prom[k].clone()
            } else {
                prom_out
                    .get(&(tc, k))
                    .map_or(abs.clone(), |s| s.to_string())
            };
            outputs.push(OutVar {
                abs,
                prom,
                comp: ci,
                start: u.len(),
                size: o.size(),
                shape: o.shape.clone(),
                units: o.units.clone(),
                lower: o.lower,
                upper: o.upper,
            });
            if let Some(ref un) = o.units {
                units::parse_unit(un).map_err(|e| ModelError::Units {
                    name: outputs[id].abs.clone(),
                    source: e,
                })?;
            }
            u.extend(o.expanded_val().expect("checked"));
            out_id.insert((tc, k), id);
        }
        let mut in_ids = Vec::new();
        let mut local = 0;
        for (k, i) in t.setup.inputs.iter().enumerate() {
            let abs = join(&t.path, &i.name);
            in_ids.push(inputs.len());
            in_tvar.push((tc, k));
            inputs.push(InVar {
                prom: prom_in.get(&(tc, k)).map_or(abs.clone(), |s| s.to_string()),
                abs,
                local_start: local,
                size: i.size(),
                shape: i.shape.clone(),
                units: i.units.clone(),
                src: usize::MAX,
                src_indices: None,
                scale: 1.0,
                offset: 0.0,
            });
            local += i.size();
        }
        let in_names: Vec<String> = t.setup.inputs.iter().map(|v| v.name.clone()).collect();
        let in_sizes: Vec<usize> = t.setup.inputs.iter().map(VarSpec::size).collect();
        let out_names: Vec<String> = t.setup.outputs.iter().map(|v| v.name.clone()).collect();
        let out_sizes: Vec<usize> = t.setup.outputs.iter().map(VarSpec::size).collect();
        let in_layout = VarLayout::new(in_names, &in_sizes);
        let out_layout = VarLayout::new(out_names, &out_sizes);
        let mut t = t;
        let (blocks, partial_vals) = super::partials::layout_partials(
            &t.path,
            &t.kind,
            &mut t.setup,
            &in_layout,
            &out_layout,
        )?;
        let n_local_hess = in_layout.size()
            + if matches!(t.kind, CompKind::Implicit(_)) {
                out_layout.size()
            } else {
                0
            };
        if let Some(h) = &t.setup.hessian
            && let Some(&(a, b)) = h.iter().find(|&&(a, b)| a < b || a >= n_local_hess)
        {
            return Err(ModelError::BadPartials {
                component: t.path.clone(),
                of: "hessian".into(),
                wrt: format!("({a}, {b})"),
                reason: format!("entries must satisfy row >= col and row < {n_local_hess}"),
            });
        }
        comps.push(FlatComp {
            path: t.path,
            in_buf: vec![0.0; in_layout.size()],
            in_layout,
            out_layout,
            inputs: in_ids,
            u_range: ustart..u.len(),
            kind: t.kind,
            partials: t.setup.partials,
            blocks,
            partial_vals,
            hessian: t.setup.hessian,
        });
    }
    let _ = new_index;
    // Sources, indices and units.
    for (id, tv) in in_tvar.iter().enumerate() {
        let (src_tv, idx) = sources.get(tv).cloned().expect("every input has a source");
        let src = out_id[&src_tv];
        let (s, inp) = (&outputs[src], &mut inputs[id]);
        match &idx {
            Some(ix) => {
                if ix.len() != inp.size {
                    return Err(ModelError::ShapeMismatch {
                        name: inp.abs.clone(),
                        reason: format!(
                            "{} src_indices given for an input of size {} (shape {}) from '{}'",
                            ix.len(),
                            inp.size,
                            inp.shape,
                            s.abs
                        ),
                    });
                }
                if let Some(bad) = ix.iter().find(|&&k| k >= s.size) {
                    return Err(ModelError::ShapeMismatch {
                        name: inp.abs.clone(),
                        reason: format!(
                            "src index {bad} is out of range for '{}' of size {}",
                            s.abs, s.size
                        ),
                    });
                }
            }
            None if s.size != inp.size => {
                return Err(ModelError::ShapeMismatch {
                    name: inp.abs.clone(),
                    reason: format!(
                        "input of shape {} is connected to '{}' of shape {}; connect with src_indices or fix a shape",
                        inp.shape, s.abs, s.shape
                    ),
                });
            }
            None => {}
        }
        let (scale, offset) =
            units::conversion(s.units.as_deref(), inp.units.as_deref()).map_err(|e| {
                ModelError::Units {
                    name: format!("connection '{}' -> '{}'", s.abs, inp.abs),
                    source: e,
                }
            })?;
        inp.src = src;
        inp.src_indices = idx;
        inp.scale = scale;
        inp.offset = offset;
    }
    // Group ranges in u.
    for g in &mut groups {
        let (a, b) = (g.comps.start, g.comps.end);
        let start = if a < comps.len() {
            comps[a].u_range.start
        } else {
            u.len()
        };
        let end = if b > a {
            comps[b - 1].u_range.end
        } else {
            start
        };
        g.u_range = start..end;
    }
    let mut out_names = HashMap::new();
    for (k, o) in outputs.iter().enumerate() {
        out_names.insert(o.abs.clone(), k);
        out_names.insert(o.prom.clone(), k);
    }
    let mut in_names: HashMap<String, Vec<usize>> = HashMap::new();
    for (k, i) in inputs.iter().enumerate() {
        in_names.entry(i.abs.clone()).or_default().push(k);
        if i.prom != i.abs {
            in_names.entry(i.prom.clone()).or_default().push(k);
        }
    }
    Ok(Model {
        comps,
        outputs,
        inputs,
        groups,
        u,
        out_names,
        in_names,
        newton_cache: HashMap::new(),
        newton_last_good: HashMap::new(),
    })
}

pub(crate) fn join(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_string()
    } else {
        format!("{path}.{name}")
    }
}

fn display_path(path: &str) -> String {
    if path.is_empty() {
        "<root>".to_string()
    } else {
        path.to_string()
    }
}

/// ", did you mean 'x'?" for the closest name, or nothing.
pub(crate) fn suggest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let best = candidates
        .map(|c| (edit_distance(name, c), c))
        .filter(|(d, _)| *d <= 3.max(name.len() / 3))
        .min_by_key(|(d, _)| *d);
    match best {
        Some((_, c)) => format!("; did you mean '{c}'?"),
        None => String::new(),
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let sub = prev[j - 1] + usize::from(a[i - 1] != b[j - 1]);
            cur[j] = sub.min(prev[j] + 1).min(cur[j - 1] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

#[allow(dead_code)]
fn unused(_: Shape) {}
