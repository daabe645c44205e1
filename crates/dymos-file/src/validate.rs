//! Checks of what the file means, before anything is posed, where the file can say it
//! better than the phase API: phase names, grids, rate sources and constraint names with
//! the nearest valid name, names declared twice, guesses of the wrong size, linkages and
//! parameters naming phases that do not exist, and the objective's name.

use crate::error::{FileError, choices};
use crate::locate::KeyPath;
use crate::parse::Parsed;
use crate::path;
use crate::schema::{ConstraintSpec, GuessSpec, PhaseSpec};
use crate::{flex::OrTable, options::size_of};

/// A check's failure: the key path and what is wrong.
type Fail = (KeyPath, String);

/// Every check of the file; the first failure as an error.
pub(crate) fn validate(p: &Parsed) -> Result<(), FileError> {
    check(p).map_err(|(path, message)| FileError::Invalid {
        at: p.at(&path),
        key: p.key(&path),
        message,
    })
}

fn check(p: &Parsed) -> Result<(), Fail> {
    let s = &p.spec;
    if s.phase.is_empty() {
        return Err((
            path![],
            "the file has no phase; add one with [[phase]] (name, ode, states, ...)".into(),
        ));
    }
    let names: Vec<&str> = s.phase.iter().map(|ph| ph.name.as_str()).collect();
    for (i, ph) in s.phase.iter().enumerate() {
        let n = &ph.name;
        if n.is_empty() || n.contains(['.', '@', ' ', '\t', '=']) {
            return Err((
                path!["phase", i, "name"],
                format!("'{n}' is not a usable phase name; use letters, digits, '_' and '-'"),
            ));
        }
        if names[..i].contains(&n.as_str()) {
            return Err((
                path!["phase", i, "name"],
                format!("phase '{n}' is declared twice; give each phase its own name"),
            ));
        }
        check_phase(i, ph)?;
    }
    for (i, l) in s.linkage.iter().enumerate() {
        check_linkage(i, l, &names)?;
    }
    let design_outputs: Vec<&str> = s
        .design
        .iter()
        .flat_map(|d| d.outputs.iter().map(|o| o.name.as_str()))
        .collect();
    for (n, t) in s.trajectory.parameters.iter() {
        if let Some(OrTable::Table(per)) = &t.targets {
            for (ph, _) in per.iter() {
                if !names.contains(&ph.as_str()) {
                    return Err((
                        path!["trajectory", "parameters", n, "targets", ph],
                        format!(
                            "names phase '{ph}', which the file does not have; {}",
                            choices(ph, &names)
                        ),
                    ));
                }
            }
        }
        if let Some(src) = &t.source
            && !design_outputs.contains(&src.as_str())
        {
            return Err((
                path!["trajectory", "parameters", n, "source"],
                format!(
                    "'{src}' is not an output of [design]; {}",
                    choices(src, &design_outputs)
                ),
            ));
        }
    }
    for (i, ph) in s.phase.iter().enumerate() {
        for (n, par) in ph.parameters.iter() {
            if let Some(OrTable::Table(_)) = &par.targets {
                return Err((
                    path!["phase", i, "parameters", n, "targets"],
                    "targets per phase belong to a trajectory parameter; a phase parameter takes a list of ODE inputs, targets = [\"m\"]".into(),
                ));
            }
            if let Some(src) = &par.source
                && !design_outputs.contains(&src.as_str())
            {
                return Err((
                    path!["phase", i, "parameters", n, "source"],
                    format!(
                        "'{src}' is not an output of [design]; {}",
                        choices(src, &design_outputs)
                    ),
                ));
            }
        }
    }
    if let Some(o) = &s.objective {
        let (ph, var) = o.name.split_once('.').unwrap_or(("", &o.name));
        if ph != "design" && !names.contains(&ph) {
            return Err((
                path!["objective", "name"],
                format!(
                    "'{}' does not name a phase's variable: write PHASE.VARIABLE (e.g. '{}.time'), or design.OUTPUT; phases: {}",
                    o.name,
                    names[0],
                    names.join(", ")
                ),
            ));
        }
        if var.is_empty() {
            return Err((
                path!["objective", "name"],
                "names no variable after the '.'".into(),
            ));
        }
    } else {
        return Err((
            path![],
            "the file has no [objective]; add one, e.g. [objective] name = \"phase0.time\"".into(),
        ));
    }
    Ok(())
}

/// The names a phase declares (states, controls, polynomial controls, parameters) and
/// its time.
fn declared(ph: &PhaseSpec) -> Vec<(&'static str, &str)> {
    let mut out: Vec<(&'static str, &str)> = Vec::new();
    out.extend(ph.states.names().into_iter().map(|n| ("states", n)));
    out.extend(ph.controls.names().into_iter().map(|n| ("controls", n)));
    out.extend(
        ph.polynomial_controls
            .names()
            .into_iter()
            .map(|n| ("polynomial_controls", n)),
    );
    out.extend(ph.parameters.names().into_iter().map(|n| ("parameters", n)));
    out
}

fn check_phase(i: usize, ph: &PhaseSpec) -> Result<(), Fail> {
    if ph.segments == Some(0) {
        return Err((
            path!["phase", i, "segments"],
            "is 0; a phase needs at least 1 segment".into(),
        ));
    }
    // Shooting's keys mean nothing to a collocation grid: refused, not ignored.
    let shooting = ph.transcription == Some(crate::schema::Method::ExplicitShooting);
    for (key, given) in [
        ("steps", ph.steps.is_some()),
        ("method", ph.method.is_some()),
    ] {
        if given && !shooting {
            return Err((
                path!["phase", i, key],
                "applies only to transcription = \"explicit-shooting\" (the Runge-Kutta integration of each segment); remove it or set that transcription".into(),
            ));
        }
    }
    // Birkhoff's and Picard shooting's keys likewise.
    use crate::schema::Method;
    let method = ph.transcription.unwrap_or_default();
    let (birkhoff, picard) = (method == Method::Birkhoff, method == Method::PicardShooting);
    for (key, given, applies, to) in [
        (
            "nodes",
            ph.nodes.is_some(),
            birkhoff,
            "transcription = \"birkhoff\" (the number of nodes of each of its segments)",
        ),
        (
            "grid_type",
            ph.grid_type.is_some(),
            birkhoff || picard,
            "transcription = \"birkhoff\" or \"picard-shooting\" (their node family, \"lgl\" or \"cgl\")",
        ),
        (
            "nodes_per_seg",
            ph.nodes_per_seg.is_some(),
            picard,
            "transcription = \"picard-shooting\" (the nodes of each segment)",
        ),
        (
            "solve_segments",
            ph.solve_segments.is_some(),
            picard || method == Method::Radau || method == Method::GaussLobatto,
            "transcription = \"radau\", \"gauss-lobatto\" (states solved by Newton inside each segment) or \"picard-shooting\" (its solve direction)",
        ),
    ] {
        if given && !applies {
            return Err((
                path!["phase", i, key],
                format!("applies only to {to}; remove it or set that transcription"),
            ));
        }
    }
    if picard && ph.solve_segments == Some(crate::schema::SolveSpec::Off) {
        return Err((
            path!["phase", i, "solve_segments"],
            "is \"off\", but Picard shooting always solves its segments: give \"forward\" or \"backward\"".into(),
        ));
    }
    for (key, given, instead) in [
        (
            "order",
            birkhoff && ph.order.is_some(),
            "a Birkhoff segment's order is its number of nodes: give nodes = N (per segment)",
        ),
        (
            "order",
            picard && ph.order.is_some(),
            "give the nodes of each Picard segment with nodes_per_seg = N",
        ),
    ] {
        if given {
            return Err((
                path!["phase", i, key],
                format!("does not apply here: {instead}"),
            ));
        }
    }
    if ph.steps == Some(0) {
        return Err((
            path!["phase", i, "steps"],
            "is 0; explicit shooting needs at least 1 Runge-Kutta step per segment".into(),
        ));
    }
    let Some(ode) = &ph.ode else {
        return Err((
            path!["phase", i],
            "has no [phase.ode]; give its outputs (state rates) as expressions".into(),
        ));
    };
    let decl = declared(ph);
    for (k, (kind, n)) in decl.iter().enumerate() {
        if let Some((other, _)) = decl[..k].iter().find(|(_, m)| m == n) {
            return Err((
                path!["phase", i, *kind, *n],
                format!("'{n}' is declared twice (in {other} and in {kind}); rename one"),
            ));
        }
    }
    let time = ph.time.name.as_deref().unwrap_or("time");
    let outputs: Vec<&str> = ode.outputs.iter().map(|o| o.name.as_str()).collect();
    for (k, o) in ode.outputs.iter().enumerate() {
        if outputs[..k].contains(&o.name.as_str()) {
            return Err((
                path!["phase", i, "ode", "outputs", k, "name"],
                format!("output '{}' is declared twice; rename one", o.name),
            ));
        }
    }
    let mut sources: Vec<&str> = outputs.clone();
    sources.extend(decl.iter().map(|(_, n)| *n));
    sources.push(time);
    for (n, st) in ph.states.iter() {
        if !sources.contains(&st.rate_source.as_str()) {
            return Err((
                path!["phase", i, "states", n, "rate_source"],
                format!(
                    "'{}' is not an ODE output, state, control, parameter or time of phase '{}'; {}",
                    st.rate_source,
                    ph.name,
                    choices(&st.rate_source, &sources)
                ),
            ));
        }
        check_guess(
            &st.guess,
            size_of(&st.shape),
            path!["phase", i, "states", n, "guess"],
        )?;
    }
    for (n, c) in ph.controls.iter() {
        check_guess(
            &c.guess,
            size_of(&c.shape),
            path!["phase", i, "controls", n, "guess"],
        )?;
    }
    for (n, c) in ph.polynomial_controls.iter() {
        let at = path!["phase", i, "polynomial_controls", n, "guess"];
        check_guess(&c.guess, size_of(&c.shape), at)?;
    }
    let mut known = sources.clone();
    let rates: Vec<String> = ph
        .controls
        .names()
        .iter()
        .flat_map(|c| [format!("{c}_rate"), format!("{c}_rate2")])
        .collect();
    known.extend(rates.iter().map(String::as_str));
    known.retain(|k| *k != time);
    known.push("time");
    for (kind, list) in [
        ("boundary_constraints", &ph.boundary_constraints),
        ("path_constraints", &ph.path_constraints),
    ] {
        for (k, c) in list.iter().enumerate() {
            check_constraint(i, kind, k, c, &known)?;
        }
    }
    Ok(())
}

fn check_constraint(
    i: usize,
    kind: &str,
    k: usize,
    c: &ConstraintSpec,
    known: &[&str],
) -> Result<(), Fail> {
    let at = |key: &str| path!["phase", i, kind, k, key];
    // An equation (`r = sqrt(x**2 + y**2)`) is checked by the phase, which names the
    // unknown names it reads; its refusal is mapped back to this key.
    if dymos::split_equation(&c.name).is_none() && !known.contains(&c.name.as_str()) {
        return Err((
            at("name"),
            format!(
                "'{}' is not a state, control, control rate, parameter, ODE output or time of this phase; {}",
                c.name,
                choices(&c.name, known)
            ),
        ));
    }
    let boundary = kind == "boundary_constraints";
    if boundary && c.loc.is_none() {
        return Err((
            path!["phase", i, kind, k],
            "missing key 'loc': say where the boundary constraint applies, loc = \"initial\" or \"final\"".into(),
        ));
    }
    if !boundary && c.loc.is_some() {
        return Err((
            at("loc"),
            "a path constraint applies at every node and takes no 'loc'; remove it, or make it a boundary constraint".into(),
        ));
    }
    if c.equals.is_some() && (c.lower.is_some() || c.upper.is_some()) {
        return Err((
            at("equals"),
            "is given with lower/upper; give either equals or lower/upper".into(),
        ));
    }
    if c.equals.is_none() && c.lower.is_none() && c.upper.is_none() {
        return Err((
            path!["phase", i, kind, k],
            "bounds nothing; give equals, lower or upper".into(),
        ));
    }
    Ok(())
}

/// A guess: two ends, or samples with as many values as times; each entry one number (a
/// scalar variable) or `size` numbers.
fn check_guess(g: &Option<GuessSpec>, size: usize, at: KeyPath) -> Result<(), Fail> {
    let entry_ok = |v: &crate::flex::NumOrVec| v.values(size).len() == size;
    match g {
        None => Ok(()),
        Some(OrTable::Plain(ends)) => {
            if ends.len() != 2 {
                return Err((
                    at,
                    format!(
                        "has {} entries; give the two end values [start, end] (or a table {{ time = [..], value = [..] }})",
                        ends.len()
                    ),
                ));
            }
            if !ends.iter().all(entry_ok) {
                return Err((
                    at,
                    format!("each end needs {size} values (the variable's size)"),
                ));
            }
            Ok(())
        }
        Some(OrTable::Table(s)) => {
            if s.time.len() != s.value.len() || s.time.len() < 2 {
                return Err((
                    at,
                    format!(
                        "has {} times and {} values; give at least 2 of each, as many values as times",
                        s.time.len(),
                        s.value.len()
                    ),
                ));
            }
            if !s.value.iter().all(entry_ok) {
                return Err((
                    at,
                    format!("each value needs {size} numbers (the variable's size)"),
                ));
            }
            Ok(())
        }
    }
}

/// `PHASE.VAR@LOC` (loc optional).
pub(crate) fn split_end(s: &str) -> Option<(&str, &str, Option<&str>)> {
    let (body, loc) = match s.split_once('@') {
        Some((b, l)) => (b, Some(l)),
        None => (s, None),
    };
    let (ph, var) = body.split_once('.')?;
    (!ph.is_empty() && !var.is_empty()).then_some((ph, var, loc))
}

fn check_linkage(i: usize, l: &crate::schema::LinkageSpec, names: &[&str]) -> Result<(), Fail> {
    let unknown = |key: KeyPath, ph: &str| {
        Err((
            key,
            format!(
                "names phase '{ph}', which the file does not have; {}",
                choices(ph, names)
            ),
        ))
    };
    if l.expr.is_some() {
        let other = [
            ("phases", l.phases.is_some()),
            ("vars", l.vars.is_some()),
            ("a", l.a.is_some()),
            ("b", l.b.is_some()),
            ("a_mult", l.a_mult.is_some()),
            ("b_mult", l.b_mult.is_some()),
            ("connected", l.connected.is_some()),
            ("linear", l.linear.is_some()),
        ];
        if let Some((key, _)) = other.iter().find(|(_, given)| *given) {
            return Err((
                path!["linkage", i, *key],
                format!(
                    "does not go with 'expr': a linkage expression names its phases' boundary values itself (PHASE.VARIABLE@initial, PHASE.VARIABLE@final) and takes equals, lower, upper, ref, ref0, scaler and adder; remove '{key}'"
                ),
            ));
        }
        if l.equals.is_some() && (l.lower.is_some() || l.upper.is_some()) {
            return Err((
                path!["linkage", i, "equals"],
                "is given with lower/upper; give either equals or lower/upper".into(),
            ));
        }
        return Ok(());
    }
    match (&l.phases, &l.a, &l.b) {
        (Some(phases), None, None) => {
            if phases.len() < 2 {
                return Err((path!["linkage", i, "phases"], "links fewer than 2 phases; give at least 2".into()));
            }
            for (k, ph) in phases.iter().enumerate() {
                if !names.contains(&ph.as_str()) {
                    return unknown(path!["linkage", i, "phases", k], ph);
                }
            }
            Ok(())
        }
        (None, Some(a), Some(b)) => {
            if l.vars.is_some() {
                return Err((path!["linkage", i, "vars"], "goes with 'phases'; with a and b each names its own variable".into()));
            }
            for (key, end) in [("a", a), ("b", b)] {
                let Some((ph, _, loc)) = split_end(end) else {
                    return Err((
                        path!["linkage", i, key],
                        format!("'{end}' is not PHASE.VARIABLE@LOC (e.g. \"ascent.h@final\")"),
                    ));
                };
                if !names.contains(&ph) {
                    return unknown(path!["linkage", i, key], ph);
                }
                if let Some(loc) = loc.filter(|l| *l != "initial" && *l != "final") {
                    return Err((
                        path!["linkage", i, key],
                        format!("unknown location '@{loc}'; {}", choices(loc, &["initial", "final"])),
                    ));
                }
            }
            Ok(())
        }
        _ => Err((
            path!["linkage", i],
            "give phases = [..] (with vars, default [\"*\"]), both a and b (\"PHASE.VARIABLE@LOC\"), or expr (\"descent.v@initial - ascent.v@final\")".into(),
        )),
    }
}
