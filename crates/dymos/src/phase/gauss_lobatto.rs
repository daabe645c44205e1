//! The Gauss-Lobatto transcription of a phase into model systems.
//!
//! Each segment of order `k` has the `k` LGL nodes. States are design values at the
//! discretization nodes (even local indices), where one ODE instance (`rhs_disc`) evaluates
//! the rates. The Hermite interpolant through those values and rates gives the states at the
//! collocation nodes (odd local indices), where a second ODE instance (`rhs_col`) evaluates the
//! rates that the defects `A_d x_d + (dt/dstau) (B_d f_d - f_c)` compare against. Controls
//! are design values at every node; when compressed, the boundary values are shared between
//! segments, so only rate continuity is constrained. Linear interleaving components put every
//! state (`state_all.<s>`) and every ODE output (`rhs.<o>`) at all nodes.

use super::{Loc, Phase, Transcribed};
use crate::error::DymosError;
use crate::grid::GridData;
use crate::ode::{Ode, OdeAtNodes, OdeSignature};
use crate::phase::PhaseLayout;
use crate::transcription::{
    ControlInterp, Difference, GlDefects, GlStateInterp, Interleave, SegmentMaps, TimeComp,
    gl_segments,
};
use dymos_model::{Constraint, DesignVar, Group, IndepVarComp, Objective};

fn rate_units(units: &Option<String>, time: &Option<String>) -> Option<String> {
    match (units, time) {
        (Some(u), Some(t)) => Some(format!("({u})/({t})")),
        (None, Some(t)) => Some(format!("1/({t})")),
        (Some(u), None) => Some(u.clone()),
        (None, None) => None,
    }
}

/// Flat source indices of a `size`-sized variable at the given positions.
fn flat(pos: impl IntoIterator<Item = usize>, size: usize) -> Vec<usize> {
    pos.into_iter()
        .flat_map(|p| (0..size).map(move |e| p * size + e))
        .collect()
}

pub(super) fn transcribe<O: Ode>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    let err = |variable: &str, reason: String| DymosError::Phase {
        phase: ph.name.clone(),
        variable: variable.into(),
        reason,
    };
    let grid_err = |e| DymosError::Grid {
        phase: ph.name.clone(),
        source: e,
    };
    let n = grid.num_nodes();
    let all: Vec<usize> = (0..n).collect();
    let disc = grid.state_disc_indices().to_vec();
    let col = grid.col_indices().to_vec();
    let (nd, nc) = (disc.len(), col.len());
    let smap = grid.state_input_map().to_vec();
    // State design value of every node; a collocation node takes its preceding
    // discretization node's (used only to place guesses, which visit the first node of each).
    let mut input_of_node = vec![0usize; n];
    for (k, &node) in disc.iter().enumerate() {
        input_of_node[node] = smap[k];
    }
    for &node in &col {
        input_of_node[node] = input_of_node[node - 1];
    }
    let n_si = grid.num_state_inputs();
    let (cdisc, cmap, n_ci) = (
        grid.control_disc_indices(),
        grid.control_input_map(),
        grid.num_control_inputs(),
    );
    let seg = grid.node_segment();
    let boundaries: Vec<(usize, usize)> = (1..n)
        .filter(|&k| seg[k] != seg[k - 1])
        .map(|k| (k - 1, k))
        .collect();
    let compressed = grid.compressed();
    let tu = ph.time.units.clone();
    let t = &ph.time;
    let segs = || gl_segments(&grid).map_err(grid_err);

    let mut g = Group::new();
    let mut ivc = IndepVarComp::new();
    let with_units = |v: &mut dymos_model::VarSpec, u: &Option<String>| {
        if let Some(u) = u {
            v.units(u);
        }
    };
    with_units(ivc.add_output("t_initial", 1).val(&[t.initial]), &tu);
    with_units(ivc.add_output("t_duration", 1).val(&[t.duration]), &tu);
    for (s, o) in &ph.states {
        with_units(
            ivc.add_output(&format!("states:{s}"), n_si * o.size)
                .val(&[0.0]),
            &o.units,
        );
    }
    for (c, o) in &ph.controls {
        with_units(
            ivc.add_output(&format!("controls:{c}"), n_ci * o.size)
                .val(&[0.0]),
            &o.units,
        );
    }
    for (p, o) in &ph.params {
        with_units(
            ivc.add_output(&format!("parameters:{p}"), o.val.len())
                .val(&o.val),
            &o.units,
        );
    }
    g.add_ivc("indep", ivc, &["*"]);
    g.add_explicit(
        "time",
        TimeComp {
            ptau: grid.node_ptau().to_vec(),
            dptau_dstau: grid.node_dptau_dstau(),
            units: tu.clone(),
        },
        &["*"],
    );

    let mut cons: Vec<(String, Constraint)> = Vec::new();
    let mut dvs: Vec<(String, DesignVar)> = Vec::new();

    // Controls: values at every node (shared at boundaries when compressed), rates, continuity.
    for (c, o) in &ph.controls {
        let maps = SegmentMaps::new(&grid, cdisc, &all).map_err(grid_err)?;
        let ru = rate_units(&o.units, &tu);
        let name = format!("ci_{c}");
        g.add_explicit(
            &name,
            ControlInterp::new(
                maps,
                n_ci,
                n,
                cmap.to_vec(),
                o.size,
                o.units.clone(),
                ru.clone(),
            ),
            &[],
        );
        g.connect(&format!("controls:{c}"), &format!("{name}.u_in"));
        g.connect("dt_dstau", &format!("{name}.dt_dstau"));
        if !boundaries.is_empty() {
            if o.continuity && grid.num_control_value_continuity_constraints() > 0 {
                let d = Difference {
                    n,
                    size: o.size,
                    pairs: boundaries.clone(),
                    units: o.units.clone(),
                };
                g.add_explicit(&format!("cont_{c}"), d, &[]);
                g.connect(&format!("{name}.u"), &format!("cont_{c}.a"));
                cons.push((
                    format!("cont_{c}.diff"),
                    Constraint::equals(0.0).scaler(1.0 / o.ref_, 0.0),
                ));
            }
            if o.rate_continuity {
                let d = Difference {
                    n,
                    size: o.size,
                    pairs: boundaries.clone(),
                    units: ru.clone(),
                };
                g.add_explicit(&format!("rate_cont_{c}"), d, &[]);
                g.connect(&format!("{name}.u_rate"), &format!("rate_cont_{c}.a"));
                cons.push((
                    format!("rate_cont_{c}.diff"),
                    Constraint::equals(0.0).scaler(1.0 / o.ref_, 0.0),
                ));
            }
        }
        if o.opt {
            dvs.push((
                format!("controls:{c}"),
                DesignVar::new().bounds(o.lower, o.upper).refs(0.0, o.ref_),
            ));
        }
    }

    // Rates (`f`) of a state at the given nodes, from the ODE instance `ode` there, as
    // (source, src_indices); `interp` gives the collocation-node values of states.
    let rate_src = |o: &super::StateOptions, ode: &str, at_col: bool| -> (String, Vec<usize>) {
        let rs = &o.rate_source;
        let nodes: &[usize] = if at_col { &col } else { &disc };
        if sig.outputs.iter().any(|(out, _, _)| out == rs) {
            (format!("{ode}.{rs}"), (0..nodes.len() * o.size).collect())
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            if at_col {
                (format!("interp_{rs}.x_c"), (0..nc * o.size).collect())
            } else {
                (format!("states:{rs}"), flat(smap.iter().copied(), o.size))
            }
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            (format!("ci_{rs}.u"), flat(nodes.iter().copied(), o.size))
        } else {
            ("t".into(), nodes.to_vec())
        }
    };

    // The ODE at the discretization nodes and at the collocation nodes, fed by name.
    for (ode, nodes, at_col) in [("rhs_disc", &disc, false), ("rhs_col", &col, true)] {
        let m = nodes.len();
        g.add_ad(
            ode,
            OdeAtNodes {
                ode: ph.ode.clone(),
                n: m,
            },
            &[],
        );
        for (inp, _, _) in &sig.inputs {
            let tgt = format!("{ode}.{inp}");
            if let Some((s, o)) = ph
                .states
                .iter()
                .find(|(s, o)| o.targets.as_ref().map_or(s == inp, |t| t.contains(inp)))
            {
                if at_col {
                    g.connect(&format!("interp_{s}.x_c"), &tgt);
                } else {
                    g.connect_indices(
                        &format!("states:{s}"),
                        &tgt,
                        flat(smap.iter().copied(), o.size),
                    );
                }
            } else if let Some((c, o)) = ph
                .controls
                .iter()
                .find(|(c, o)| o.targets.as_ref().map_or(c == inp, |t| t.contains(inp)))
            {
                g.connect_indices(
                    &format!("ci_{c}.u"),
                    &tgt,
                    flat(nodes.iter().copied(), o.size),
                );
            } else if let Some((c, o)) = ph
                .controls
                .iter()
                .find(|(c, _)| inp == &format!("{c}_rate"))
            {
                g.connect_indices(
                    &format!("ci_{c}.u_rate"),
                    &tgt,
                    flat(nodes.iter().copied(), o.size),
                );
            } else if let Some((p, o)) = ph
                .params
                .iter()
                .find(|(p, o)| o.targets.as_ref().map_or(p == inp, |t| t.contains(inp)))
            {
                let sz = o.val.len();
                g.connect_indices(
                    &format!("parameters:{p}"),
                    &tgt,
                    (0..m).flat_map(|_| 0..sz).collect(),
                );
            } else if inp == &t.target {
                g.connect_indices("t", &tgt, nodes.to_vec());
            }
        }
        if !at_col {
            // State interpolation to the collocation nodes (needs the disc rates).
            for (s, o) in &ph.states {
                let ru = rate_units(&o.units, &tu);
                let name = format!("interp_{s}");
                g.add_explicit(
                    &name,
                    GlStateInterp::new(segs()?, nd, nc, o.size, o.units.clone(), ru),
                    &[],
                );
                g.connect_indices(
                    &format!("states:{s}"),
                    &format!("{name}.x_d"),
                    flat(smap.iter().copied(), o.size),
                );
                let (src, idx) = rate_src(o, "rhs_disc", false);
                g.connect_indices(&src, &format!("{name}.f_d"), idx);
                g.connect_indices("dt_dstau", &format!("{name}.dt_dstau"), col.clone());
            }
        }
    }

    // Defects per state, and state continuity when uncompressed.
    for (s, o) in &ph.states {
        let ru = rate_units(&o.units, &tu);
        let name = format!("collocation_{s}");
        g.add_explicit(
            &name,
            GlDefects::new(segs()?, nd, nc, o.size, o.units.clone(), ru),
            &[],
        );
        g.connect_indices(
            &format!("states:{s}"),
            &format!("{name}.x_d"),
            flat(smap.iter().copied(), o.size),
        );
        let (src, idx) = rate_src(o, "rhs_disc", false);
        g.connect_indices(&src, &format!("{name}.f_d"), idx);
        let (src, idx) = rate_src(o, "rhs_col", true);
        g.connect_indices(&src, &format!("{name}.f_c"), idx);
        g.connect_indices("dt_dstau", &format!("{name}.dt_dstau"), col.clone());
        let dref = o.defect_ref.unwrap_or(o.ref_);
        cons.push((
            format!("{name}.defect"),
            Constraint::equals(0.0).scaler(1.0 / dref, 0.0),
        ));
        if !compressed && !boundaries.is_empty() {
            let pairs = boundaries
                .iter()
                .map(|&(a, b)| (input_of_node[a], input_of_node[b]))
                .collect();
            g.add_explicit(
                &format!("state_cont_{s}"),
                Difference {
                    n: n_si,
                    size: o.size,
                    pairs,
                    units: o.units.clone(),
                },
                &[],
            );
            g.connect(&format!("states:{s}"), &format!("state_cont_{s}.a"));
            cons.push((
                format!("state_cont_{s}.diff"),
                Constraint::equals(0.0).scaler(1.0 / o.ref_, 0.0),
            ));
        }
        let last = input_of_node[n - 1];
        let idx: Vec<usize> = (0..n_si)
            .filter(|&k| !((o.fix_initial && k == 0) || (o.fix_final && k == last)))
            .flat_map(|k| (0..o.size).map(move |e| k * o.size + e))
            .collect();
        if !idx.is_empty() {
            dvs.push((
                format!("states:{s}"),
                DesignVar::new()
                    .bounds(o.lower, o.upper)
                    .refs(o.ref0, o.ref_)
                    .indices(idx),
            ));
        }
    }

    // Every state and every ODE output at all nodes (for path constraints and timeseries).
    if !ph.states.is_empty() {
        g.add_explicit(
            "state_all",
            Interleave {
                n,
                disc: disc.clone(),
                col: col.clone(),
                vars: ph
                    .states
                    .iter()
                    .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
                    .collect(),
            },
            &[],
        );
        for (s, o) in &ph.states {
            g.connect_indices(
                &format!("states:{s}"),
                &format!("state_all.disc:{s}"),
                flat(smap.iter().copied(), o.size),
            );
            g.connect(&format!("interp_{s}.x_c"), &format!("state_all.col:{s}"));
        }
    }
    if !sig.outputs.is_empty() {
        g.add_explicit(
            "rhs",
            Interleave {
                n,
                disc: disc.clone(),
                col: col.clone(),
                vars: sig.outputs.clone(),
            },
            &[],
        );
        for (out, _, _) in &sig.outputs {
            g.connect(&format!("rhs_disc.{out}"), &format!("rhs.disc:{out}"));
            g.connect(&format!("rhs_col.{out}"), &format!("rhs.col:{out}"));
        }
    }

    // Time and parameters as design variables.
    if !t.fix_initial {
        dvs.push((
            "t_initial".into(),
            DesignVar::new().bounds(t.initial_bounds.0, t.initial_bounds.1),
        ));
    }
    if !t.fix_duration {
        dvs.push((
            "t_duration".into(),
            DesignVar::new()
                .bounds(t.duration_bounds.0, t.duration_bounds.1)
                .refs(0.0, t.duration_ref),
        ));
    }
    for (p, o) in &ph.params {
        if o.opt {
            dvs.push((
                format!("parameters:{p}"),
                DesignVar::new().bounds(o.bounds.0, o.bounds.1),
            ));
        }
    }

    // Where a named quantity lives at a node: (path, flat indices). States are read from
    // their design values at discretization nodes and from `state_all` elsewhere.
    let locate = |name: &str,
                  node: usize,
                  index: Option<usize>|
     -> Result<(String, Vec<usize>), DymosError> {
        let pick = |size: usize, base: usize| -> Result<Vec<usize>, DymosError> {
            match index {
                Some(i) if i >= size => Err(err(
                    name,
                    format!("index {i} is out of range for size {size}"),
                )),
                Some(i) => Ok(vec![base * size + i]),
                None => Ok((0..size).map(|e| base * size + e).collect()),
            }
        };
        if name == "time" {
            return Ok(("t".into(), vec![node]));
        }
        if let Some((s, o)) = ph.states.iter().find(|(s, _)| s == name) {
            return Ok((format!("state_all.{s}"), pick(o.size, node)?));
        }
        if let Some((c, o)) = ph.controls.iter().find(|(c, _)| c == name) {
            return Ok((format!("ci_{c}.u"), pick(o.size, node)?));
        }
        if let Some((c, o)) = ph
            .controls
            .iter()
            .find(|(c, _)| name == format!("{c}_rate"))
        {
            return Ok((format!("ci_{c}.u_rate"), pick(o.size, node)?));
        }
        if let Some((out, size, _)) = sig.outputs.iter().find(|(o, _, _)| o == name) {
            return Ok((format!("rhs.{out}"), pick(*size, node)?));
        }
        Err(err(
            name,
            "is not a state, control, control rate, ODE output or 'time' of this phase".into(),
        ))
    };
    for b in &ph.boundary {
        let node = if b.loc == Loc::Initial { 0 } else { n - 1 };
        if let Some((_, o)) = ph.states.iter().find(|(s, _)| s == &b.name) {
            let fixed = if b.loc == Loc::Initial {
                o.fix_initial
            } else {
                o.fix_final
            };
            if fixed {
                return Err(err(
                    &b.name,
                    format!(
                        "has a {:?} boundary constraint but its value there is fixed; remove one of them",
                        b.loc
                    ),
                ));
            }
        }
        if b.bound.lower > b.bound.upper {
            return Err(err(
                &b.name,
                "boundary constraint has lower > upper; swap them".into(),
            ));
        }
        let (path, idx) = match ph.states.iter().find(|(s, _)| s == &b.name) {
            // The end nodes are discretization nodes: constrain the design value itself.
            Some((s, o)) => {
                let (_, i) = locate(&b.name, 0, b.index)?;
                let base = input_of_node[node] * o.size;
                (format!("states:{s}"), i.iter().map(|k| base + k).collect())
            }
            None => locate(&b.name, node, b.index)?,
        };
        let c = Constraint::new()
            .lower(b.bound.lower)
            .upper(b.bound.upper)
            .scaler(1.0 / b.bound.ref_, 0.0)
            .indices(idx);
        cons.push((path, c));
    }
    // Path constraints at every node; a compressed grid's shared boundary nodes only once.
    let path_nodes: Vec<usize> = (0..n)
        .filter(|&k| !(compressed && k > 0 && seg[k] != seg[k - 1]))
        .collect();
    for (name, bound) in &ph.path {
        let mut idx = Vec::new();
        let mut path = String::new();
        for &node in &path_nodes {
            let (p, i) = locate(name, node, None)?;
            path = p;
            idx.extend(i);
        }
        let c = Constraint::new()
            .lower(bound.lower)
            .upper(bound.upper)
            .scaler(1.0 / bound.ref_, 0.0)
            .indices(idx);
        cons.push((path, c));
    }
    let objective = match &ph.objective {
        None => None,
        Some((name, loc, scaler)) => {
            let node = if *loc == Loc::Initial { 0 } else { n - 1 };
            let (path, idx) = match ph.states.iter().find(|(s, _)| s == name) {
                Some((s, o)) => (format!("states:{s}"), vec![input_of_node[node] * o.size]),
                None => locate(name, node, Some(0))?,
            };
            Some((path, Objective::new().scaler(*scaler).index(idx[0])))
        }
    };
    let layout = PhaseLayout {
        name: ph.name.clone(),
        ptau: grid.node_ptau().to_vec(),
        state_input_of_node: input_of_node,
        n_state_inputs: n_si,
        control_input_node: (0..n_ci)
            .map(|k| {
                cdisc[cmap
                    .iter()
                    .position(|&m| m == k)
                    .expect("every input has a node")]
            })
            .collect(),
        states: ph
            .states
            .iter()
            .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
            .collect(),
        controls: ph
            .controls
            .iter()
            .map(|(c, o)| (c.clone(), o.size, o.units.clone()))
            .collect(),
        outputs: sig.outputs.clone(),
        params: ph
            .params
            .iter()
            .map(|(p, o)| (p.clone(), o.val.len()))
            .collect(),
    };
    Ok(Transcribed {
        group: g,
        dvs,
        cons,
        objective,
        layout,
    })
}
