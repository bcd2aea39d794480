//! Errors of the model, carrying the data a user needs to fix the input.

use std::fmt;

use super::declared::Parameter;
use super::inputs::Input;

/// Everything the model can refuse or report. One function in the FMI layer maps these to FMI
/// statuses and log lines; `Display` gives the message.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter breaks a rule.
    InvalidParameter {
        parameter: Parameter,
        value: f64,
        rule: String,
    },
    /// An input value is refused (the previous value is kept by the caller).
    InvalidInput {
        input: Input,
        value: f64,
        rule: String,
    },
    /// The measured-track file a String parameter names (`track.file`) cannot be used: its name
    /// as given, the 1-based line (none for the file as a whole) and the reason.
    InvalidFile {
        parameter: Parameter,
        name: String,
        line: Option<usize>,
        reason: String,
    },
    /// A saved model state does not fit the parameters it is restored with.
    InvalidSnapshot { rule: String },
    /// The quasi-static equilibrium solve at the end of initialization did not converge.
    EquilibriumFailed { iterations: usize, residual: f64 },
    /// The state became non-finite or left the range the contact law is valid for during a step.
    /// The state of the start of the step has been restored.
    Diverged { time: f64, cause: String },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidParameter {
                parameter,
                value,
                rule,
            } => write!(f, "invalid parameter ({parameter}) = {value}: {rule}"),
            ModelError::InvalidInput { input, value, rule } => {
                write!(f, "invalid input ({input}) = {value}: {rule}")
            }
            ModelError::InvalidFile {
                parameter,
                name,
                line: Some(line),
                reason,
            } => write!(f, "{parameter} {name:?}, line {line}: {reason}"),
            ModelError::InvalidFile {
                parameter,
                name,
                line: None,
                reason,
            } => write!(f, "{parameter} {name:?} {reason}"),
            ModelError::InvalidSnapshot { rule } => write!(f, "invalid model state: {rule}"),
            ModelError::EquilibriumFailed {
                iterations,
                residual,
            } => write!(
                f,
                "quasi-static equilibrium did not converge in {iterations} iterations \
                 (force residual {residual:.3e} N)"
            ),
            ModelError::Diverged { time, cause } => {
                write!(f, "model diverged at t = {time:.9} s: {cause}")
            }
        }
    }
}

impl std::error::Error for ModelError {}
