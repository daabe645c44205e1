//! Groups: the user-facing tree of systems, promotions and connections.

use crate::component::{
    AdComponent, AdFunction, ExplicitComponent, ImplicitComponent, IndepVarComp,
};
use crate::solvers::NonlinearSolver;

/// A node of the model tree.
pub enum System {
    /// An explicit component.
    Explicit(Box<dyn ExplicitComponent>),
    /// An implicit component.
    Implicit(Box<dyn ImplicitComponent>),
    /// Independent variables.
    Ivc(IndepVarComp),
    /// A group of systems.
    Group(Group),
}

impl From<Group> for System {
    fn from(g: Group) -> Self {
        System::Group(g)
    }
}
impl From<IndepVarComp> for System {
    fn from(c: IndepVarComp) -> Self {
        System::Ivc(c)
    }
}

/// A connection declared in a group, in that group's namespace.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Connection {
    pub src: String,
    pub tgt: String,
    pub src_indices: Option<Vec<usize>>,
}

/// One child of a group.
pub(crate) struct Child {
    pub name: String,
    pub system: System,
    pub promotes: Vec<String>,
}

/// A group of systems with promotions, connections and an optional nonlinear solver.
///
/// ```
/// use dymos_model::{Group, IndepVarComp};
/// let mut g = Group::new();
/// g.add_ivc("ivc", IndepVarComp::new().with_output("x", &[3.0], Some("m")), &["*"]);
/// ```
#[derive(Default)]
pub struct Group {
    pub(crate) children: Vec<Child>,
    pub(crate) connections: Vec<Connection>,
    pub(crate) solver: Option<NonlinearSolver>,
}

impl Group {
    /// An empty group.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a subsystem. `promotes` lists variable names or glob patterns (`*`, `?`) that
    /// keep their name in this group instead of being prefixed with `name.`.
    pub fn add_subsystem(
        &mut self,
        name: &str,
        system: impl Into<System>,
        promotes: &[&str],
    ) -> &mut Self {
        self.children.push(Child {
            name: name.to_string(),
            system: system.into(),
            promotes: promotes.iter().map(|s| s.to_string()).collect(),
        });
        self
    }

    /// Add an explicit component.
    pub fn add_explicit(
        &mut self,
        name: &str,
        comp: impl ExplicitComponent + 'static,
        promotes: &[&str],
    ) -> &mut Self {
        self.add_subsystem(name, System::Explicit(Box::new(comp)), promotes)
    }

    /// Add an implicit component.
    pub fn add_implicit(
        &mut self,
        name: &str,
        comp: impl ImplicitComponent + 'static,
        promotes: &[&str],
    ) -> &mut Self {
        self.add_subsystem(name, System::Implicit(Box::new(comp)), promotes)
    }

    /// Add a function differentiated automatically (see [`AdFunction`]).
    pub fn add_ad(&mut self, name: &str, f: impl AdFunction, promotes: &[&str]) -> &mut Self {
        self.add_explicit(name, AdComponent::new(f), promotes)
    }

    /// Add independent variables.
    pub fn add_ivc(&mut self, name: &str, ivc: IndepVarComp, promotes: &[&str]) -> &mut Self {
        self.add_subsystem(name, System::Ivc(ivc), promotes)
    }

    /// Add a sub-group.
    pub fn add_group(&mut self, name: &str, group: Group, promotes: &[&str]) -> &mut Self {
        self.add_subsystem(name, System::Group(group), promotes)
    }

    /// Connect an output to an input (names as seen from this group).
    pub fn connect(&mut self, src: &str, tgt: &str) -> &mut Self {
        self.connections.push(Connection {
            src: src.to_string(),
            tgt: tgt.to_string(),
            src_indices: None,
        });
        self
    }

    /// Connect selected entries (flat indices, repeats allowed) of an output to an input;
    /// `src_indices.len()` must equal the input's size.
    pub fn connect_indices(&mut self, src: &str, tgt: &str, src_indices: Vec<usize>) -> &mut Self {
        self.connections.push(Connection {
            src: src.to_string(),
            tgt: tgt.to_string(),
            src_indices: Some(src_indices),
        });
        self
    }

    /// Converge this group's children with a nonlinear solver (needed when they are coupled).
    pub fn nonlinear_solver(&mut self, solver: NonlinearSolver) -> &mut Self {
        self.solver = Some(solver);
        self
    }
}

/// Whether `name` matches a glob `pattern` with `*` (any run) and `?` (one character).
pub(crate) fn glob_match(pattern: &str, name: &str) -> bool {
    let (p, n): (Vec<char>, Vec<char>) = (pattern.chars().collect(), name.chars().collect());
    let (mut pi, mut ni, mut star, mut mark) = (0, 0, None, 0);
    while ni < n.len() {
        if pi < p.len() && (p[pi] == '?' || p[pi] == n[ni]) {
            pi += 1;
            ni += 1;
        } else if pi < p.len() && p[pi] == '*' {
            star = Some(pi);
            mark = ni;
            pi += 1;
        } else if let Some(s) = star {
            pi = s + 1;
            mark += 1;
            ni = mark;
        } else {
            return false;
        }
    }
    while pi < p.len() && p[pi] == '*' {
        pi += 1;
    }
    pi == p.len()
}

#[cfg(test)]
mod tests {
    use super::glob_match;
    #[test]
    fn globs() {
        assert!(glob_match("*", "x"));
        assert!(glob_match("x", "x"));
        assert!(!glob_match("x", "y"));
        assert!(glob_match("st*", "states:x"));
        assert!(glob_match("?y", "xy"));
        assert!(!glob_match("a*b", "acd"));
        assert!(glob_match("a*b*c", "aXXbYYc"));
    }
}
