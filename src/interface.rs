//! The FMI interface as declared in `modelDescription/modelDescription.xml`.
//!
//! `build.rs` reads the XML and generates [`GUID`], [`MODEL_IDENTIFIER`], the [`Variable`] enum
//! (one variant per declared variable; `roller[k].field` elements carry k, 1-based) and the
//! [`VARIABLES`] table sorted by value reference. Nothing here is written by hand except the
//! types the generated table is made of.

use crate::model::Parameter;

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// A value of one of the FMI base types (start values in the table, values read and set). A
/// String is borrowed in the static table (its start value) and owned when read from a
/// parameter.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(std::borrow::Cow<'static, str>),
}

/// One row of the generated variable table.
#[derive(Clone, Debug, PartialEq)]
pub struct VariableInfo {
    /// The FMI name, e.g. `outerRing.acceleration.z`.
    pub name: &'static str,
    pub value_reference: u32,
    /// 1-based position in `<ModelVariables>` (what `<Unknown index>` refers to).
    pub index: usize,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    /// The declared start value; `None` for `initial="calculated"`.
    pub start: Option<Value>,
    pub variable: Variable,
}

/// A continuous input with the range the XML declares for it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputLimit {
    pub name: &'static str,
    pub min: f64,
    pub max: f64,
    /// The unit of its declared type, e.g. `N`.
    pub unit: &'static str,
}

include!(concat!(env!("OUT_DIR"), "/interface.rs"));

/// The table row of a declared variable.
pub fn info_of(variable: Variable) -> &'static VariableInfo {
    VARIABLES
        .iter()
        .find(|info| info.variable == variable)
        .expect("every Variable is generated from a row of VARIABLES")
}

/// The table row of a value reference, if one is declared.
pub fn lookup(value_reference: u32) -> Option<&'static VariableInfo> {
    VARIABLES
        .binary_search_by_key(&value_reference, |info| info.value_reference)
        .ok()
        .map(|position| &VARIABLES[position])
}
