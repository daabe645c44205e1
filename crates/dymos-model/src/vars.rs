//! Variable metadata: names, shapes, units, default values.

/// The shape of a variable. `[]` or `[1]` is a scalar, `[n]` a vector, `[n, m]` a matrix.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
pub struct Shape(pub Vec<usize>);

impl Shape {
    /// Number of scalar entries (the product of the dimensions; 1 for a scalar).
    pub fn size(&self) -> usize {
        self.0.iter().product()
    }
}

impl std::fmt::Display for Shape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let parts: Vec<String> = self.0.iter().map(|d| d.to_string()).collect();
        write!(f, "({})", parts.join(", "))
    }
}

impl From<usize> for Shape {
    fn from(n: usize) -> Self {
        Shape(vec![n])
    }
}
impl<const N: usize> From<[usize; N]> for Shape {
    fn from(d: [usize; N]) -> Self {
        Shape(d.to_vec())
    }
}
impl From<(usize, usize)> for Shape {
    fn from(d: (usize, usize)) -> Self {
        Shape(vec![d.0, d.1])
    }
}
impl From<Vec<usize>> for Shape {
    fn from(d: Vec<usize>) -> Self {
        Shape(d)
    }
}
impl From<&[usize]> for Shape {
    fn from(d: &[usize]) -> Self {
        Shape(d.to_vec())
    }
}

/// Metadata of one input or output of a component, built with chained setters:
///
/// ```
/// # use dymos_model::ComponentSetup;
/// let mut s = ComponentSetup::default();
/// s.add_input("h", 10).units("m").val(&[100.0]).desc("altitude");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct VarSpec {
    /// Local name within the component.
    pub name: String,
    /// Shape.
    pub shape: Shape,
    /// Units (`None`: unitless).
    pub units: Option<String>,
    /// Default value (length 1 is broadcast to the whole shape).
    pub val: Vec<f64>,
    /// Description.
    pub desc: String,
    /// Lower bound for implicit outputs (enforced by Newton's line search).
    pub lower: Option<f64>,
    /// Upper bound for implicit outputs (enforced by Newton's line search).
    pub upper: Option<f64>,
}

impl VarSpec {
    pub(crate) fn new(name: &str, shape: Shape) -> Self {
        VarSpec {
            name: name.to_string(),
            shape,
            units: None,
            val: vec![1.0],
            desc: String::new(),
            lower: None,
            upper: None,
        }
    }
    /// Set the units (for example `"m/s"`).
    pub fn units(&mut self, units: &str) -> &mut Self {
        self.units = Some(units.to_string());
        self
    }
    /// Set the default value (one value broadcasts to the whole shape).
    pub fn val(&mut self, val: &[f64]) -> &mut Self {
        self.val = val.to_vec();
        self
    }
    /// Set a description.
    pub fn desc(&mut self, desc: &str) -> &mut Self {
        self.desc = desc.to_string();
        self
    }
    /// Set a lower bound (implicit outputs only).
    pub fn lower(&mut self, lower: f64) -> &mut Self {
        self.lower = Some(lower);
        self
    }
    /// Set an upper bound (implicit outputs only).
    pub fn upper(&mut self, upper: f64) -> &mut Self {
        self.upper = Some(upper);
        self
    }
    /// Number of scalar entries.
    pub fn size(&self) -> usize {
        self.shape.size()
    }
    /// The default value expanded to the full size, or `None` when its length is wrong.
    pub(crate) fn expanded_val(&self) -> Option<Vec<f64>> {
        let n = self.size();
        match self.val.len() {
            1 => Some(vec![self.val[0]; n]),
            l if l == n => Some(self.val.clone()),
            _ => None,
        }
    }
}
