//! The binding between the generated [`Variable`] enum and the model's fields.
//!
//! [`read`] and [`write`] are exhaustive `match`es on `Variable`: a variable declared in the XML
//! without a binding here does not compile, and a binding to an undeclared variable does not
//! either. [`check_settable`] holds the rules of docs/fmi.md on which variables may be set when.

use crate::interface::{
    Causality, ENUMERATION_ITEMS, INPUT_LIMITS, Value, ValueType, Variability, Variable,
    VariableInfo, info_of,
};
use crate::model::{
    Derived, Input, Inputs, ModelError, Outputs, Parameter, Parameters, range_rule,
};

use super::state_machine::LifecycleState;

/// `rollerCount` set to this value panics inside `fmi2SetInteger` (feature `panic-test` only),
/// so tests can check that a panic is contained and poisons the instance.
#[cfg(feature = "panic-test")]
pub const PANIC_TEST_ROLLER_COUNT: i32 = -4242;

/// A communication step of this size panics half-way through `fmi2DoStep`, after the model has
/// advanced by half of it (feature `panic-test` only): the half-stepped model must be dropped.
#[cfg(feature = "panic-test")]
pub const PANIC_TEST_STEP: f64 = 4.242e-4;

/// What a getter reads from: the instance's parameters and inputs, and, for calculated
/// parameters and outputs, the model's derived quantities and outputs.
pub struct View<'a> {
    pub parameters: &'a Parameters,
    pub inputs: &'a Inputs,
    pub computed: Option<(&'a Derived, &'a Outputs)>,
}

/// Whether reading this variable needs a model (calculated parameters and outputs do).
pub fn needs_model(info: &VariableInfo) -> bool {
    matches!(
        info.causality,
        Causality::Output | Causality::CalculatedParameter
    )
}

/// Checks the rules of docs/fmi.md for setting `info` in `state`. `Err` is the log message.
pub fn check_settable(info: &VariableInfo, state: LifecycleState) -> Result<(), String> {
    let name = info.name;
    let value_reference = info.value_reference;
    match (info.causality, info.variability) {
        (Causality::Input, _) => Ok(()),
        (Causality::Parameter, Variability::Fixed) => match state {
            LifecycleState::Instantiated | LifecycleState::InitializationMode => Ok(()),
            _ => Err(format!(
                "fixed parameter {name} (value reference {value_reference}) cannot be set in \
                 state {state}: only before fmi2ExitInitializationMode"
            )),
        },
        (Causality::Parameter, Variability::Tunable) => Ok(()),
        (causality, _) => Err(format!(
            "{name} (value reference {value_reference}) is a {causality:?} variable and cannot \
             be set"
        )),
    }
}

/// Reads one variable. `Err` only if a model value is asked for without a model.
pub fn read(variable: Variable, view: &View<'_>) -> Result<Value, String> {
    use Variable as V;
    let p = view.parameters;
    let i = view.inputs;
    let computed = || {
        view.computed
            .ok_or_else(|| "no model: it is built at fmi2ExitInitializationMode".to_string())
    };
    let derived = || computed().map(|(d, _)| d);
    let outputs = || computed().map(|(_, o)| o);
    // Per-roller values of rollers that do not exist are 0 (as declared).
    let roller = |values: &[f64], k: usize| {
        if k >= 1 && k <= p.roller_count {
            values.get(k - 1).copied().unwrap_or(0.0)
        } else {
            0.0
        }
    };
    let real = Value::Real;
    Ok(match variable {
        V::Parameter(parameter) | V::IntegerTwin(parameter) => read_parameter(p, parameter),

        V::RadialClearance => real(derived()?.radial_clearance),
        V::ContactStiffness => real(derived()?.contact_stiffness),
        V::WheelRailConstant => real(derived()?.wheel_rail_constant),
        V::StaticWheelLoad => real(derived()?.static_wheel_load),
        V::PitchDiameter => real(2.0 * derived()?.pitch_radius),
        V::StableSubstep => real(derived()?.stable_substep),
        V::AccuracyLimitSubstep => real(derived()?.accurate_substep),
        V::SensorAccelerationY => real(outputs()?.sensor_acceleration[0]),
        V::SensorAccelerationZ => real(outputs()?.sensor_acceleration[1]),
        V::OuterRaceDefectDepth => real(derived()?.outer_race_defect.depth),
        V::OuterRaceDefectAngularExtent => real(derived()?.outer_race_defect.extent),
        V::InnerRaceDefectDepth => real(derived()?.inner_race_defect.depth),
        V::InnerRaceDefectAngularExtent => real(derived()?.inner_race_defect.extent),
        V::RollerDefectDepthOuter => real(derived()?.roller_defect_outer.depth),
        V::RollerDefectDepthInner => real(derived()?.roller_defect_inner.depth),
        V::RollerDefectAngularExtent => real(derived()?.roller_defect_outer.extent),
        V::TrackStandardDeviation => real(derived()?.track_standard_deviation),
        V::WheelRailCreepCoefficient => real(derived()?.creep_coefficient),
        V::WheelFlatDepth => real(derived()?.wheel.map_or(0.0, |w| w.flat_depth())),
        V::WheelRadiusReduction => real(outputs()?.wheel_radius_reduction),
        V::TrackStaticStiffness => {
            real(derived()?.flexible_track.map_or(0.0, |t| t.mean_stiffness))
        }
        V::TrackStiffnessVariation => real(derived()?.flexible_track.map_or(0.0, |t| t.variation)),
        V::TrackRailDeflection => real(outputs()?.rail_deflection),

        V::ShaftSpeed => real(i.shaft_speed),
        V::CarBodyLoad => real(i.car_body_load),
        V::FrameDisplacementY => real(i.frame_displacement[0]),
        V::FrameDisplacementZ => real(i.frame_displacement[1]),
        V::FrameVelocityY => real(i.frame_velocity[0]),
        V::FrameVelocityZ => real(i.frame_velocity[1]),
        V::TrackIrregularity => real(i.track_irregularity),
        V::TrackIrregularityRate => real(i.track_irregularity_rate),
        V::WheelRailForceInput => real(i.wheel_rail_force),

        V::OuterRingDisplacementY => real(outputs()?.outer_ring.displacement[0]),
        V::OuterRingDisplacementZ => real(outputs()?.outer_ring.displacement[1]),
        V::OuterRingVelocityY => real(outputs()?.outer_ring.velocity[0]),
        V::OuterRingVelocityZ => real(outputs()?.outer_ring.velocity[1]),
        V::OuterRingAccelerationY => real(outputs()?.outer_ring.acceleration[0]),
        V::OuterRingAccelerationZ => real(outputs()?.outer_ring.acceleration[1]),
        V::InnerRingDisplacementY => real(outputs()?.inner_ring.displacement[0]),
        V::InnerRingDisplacementZ => real(outputs()?.inner_ring.displacement[1]),
        V::InnerRingVelocityY => real(outputs()?.inner_ring.velocity[0]),
        V::InnerRingVelocityZ => real(outputs()?.inner_ring.velocity[1]),
        V::InnerRingAccelerationY => real(outputs()?.inner_ring.acceleration[0]),
        V::InnerRingAccelerationZ => real(outputs()?.inner_ring.acceleration[1]),
        V::WheelRailForce => real(outputs()?.wheel_rail_force),
        V::SupportForceY => real(outputs()?.support_force[0]),
        V::SupportForceZ => real(outputs()?.support_force[1]),
        V::CageSpeed => real(outputs()?.cage_speed),
        V::FrictionTorque => real(outputs()?.friction_torque),
        V::MinimumRollerGap => real(outputs()?.minimum_roller_gap),
        V::BearingRadialLoad => real(outputs()?.bearing_radial_load),
        V::BearingFrictionTorque => real(outputs()?.bearing_friction.total()),
        V::BearingFrictionPower => real(outputs()?.bearing_friction.total() * i.shaft_speed.abs()),
        V::WheelRailContactLost => Value::Boolean(outputs()?.wheel_rail_contact_lost),
        V::FrequencyShaft => real(outputs()?.frequencies.shaft),
        V::FrequencyCage => real(outputs()?.frequencies.cage),
        V::FrequencyVaryingCompliance => real(outputs()?.frequencies.varying_compliance),
        V::FrequencyOuterRacePass => real(outputs()?.frequencies.outer_race_pass),
        V::FrequencyInnerRacePass => real(outputs()?.frequencies.inner_race_pass),
        V::FrequencyRollerSpin => real(outputs()?.frequencies.roller_spin),
        V::RollerInnerLoad(k) => real(roller(&outputs()?.roller_inner_load, k)),
        V::RollerOuterLoad(k) => real(roller(&outputs()?.roller_outer_load, k)),
        V::RollerAzimuth(k) => real(roller(&outputs()?.roller_azimuth, k)),
        V::TrackIrregularityAtWheel => real(outputs()?.track_irregularity_at_wheel),
        V::VehicleSpeed => real(outputs()?.vehicle_speed),
        V::Distance => real(outputs()?.distance),
    })
}

/// Why a value was not written (the old value is kept in every case).
#[derive(Debug, Clone, PartialEq)]
pub enum WriteError {
    /// Calculated parameters and outputs have no setter.
    NotSettable,
    /// The value's type is not the variable's (the caller checks this first).
    WrongType,
    /// An input value breaks its declared range: the message (fmi2Discard).
    RefusedInput(String),
    /// A parameter value can never be valid (a negative count, an undeclared enumeration
    /// item): the message (fmi2Error).
    Refused(String),
}

fn as_real(value: Value) -> Result<f64, WriteError> {
    match value {
        Value::Real(x) => Ok(x),
        _ => Err(WriteError::WrongType),
    }
}

fn as_boolean(value: Value) -> Result<bool, WriteError> {
    match value {
        Value::Boolean(b) => Ok(b),
        _ => Err(WriteError::WrongType),
    }
}

fn as_count(name: &'static str, value: Value) -> Result<usize, WriteError> {
    let Value::Integer(n) = value else {
        return Err(WriteError::WrongType);
    };
    #[cfg(feature = "panic-test")]
    if n == PANIC_TEST_ROLLER_COUNT {
        panic!("panic-test: {name} = {n} provokes a panic inside an FMI call");
    }
    usize::try_from(n)
        .map_err(|_| WriteError::Refused(invalid_parameter(name, n, "must not be negative")))
}

fn as_string(value: Value) -> Result<String, WriteError> {
    match value {
        Value::String(text) => Ok(text.into_owned()),
        _ => Err(WriteError::WrongType),
    }
}

fn as_integer(value: Value) -> Result<i32, WriteError> {
    match value {
        Value::Integer(n) => Ok(n),
        _ => Err(WriteError::WrongType),
    }
}

/// The items of the enumeration type `type_name` as the XML declares them, e.g.
/// "1 (hertz), 2 (external)".
fn items(type_name: &str) -> String {
    ENUMERATION_ITEMS
        .iter()
        .filter(|(t, _, _)| *t == type_name)
        .map(|(_, item, value)| format!("{value} ({item})"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// An enumeration item of the type `type_name` by its FMI value.
fn as_enumeration<T>(
    name: &'static str,
    value: Value,
    from_index: fn(i64) -> Option<T>,
    type_name: &str,
) -> Result<T, WriteError> {
    let n = as_integer(value)?;
    from_index(i64::from(n)).ok_or_else(|| {
        WriteError::Refused(invalid_parameter(
            name,
            n,
            &format!("must be one of {}", items(type_name)),
        ))
    })
}

/// An input value, checked against the `min` and `max` the model description declares for it
/// (the generated `INPUT_LIMITS`; the one check of input values at the interface).
fn as_input(name: &'static str, value: Value) -> Result<f64, WriteError> {
    let x = as_real(value)?;
    let limit = INPUT_LIMITS
        .iter()
        .find(|limit| limit.name == name)
        .ok_or_else(|| WriteError::Refused(format!("{name} has no declared min and max")))?;
    match range_rule(x, (limit.min, limit.max), limit.unit) {
        None => Ok(x),
        Some(rule) => Err(WriteError::RefusedInput(invalid_input(name, x, &rule))),
    }
}

/// The FMI variable of each model parameter (the one that stores in its field; an Integer twin
/// stores there too).
pub fn parameter_variable(parameter: Parameter) -> Variable {
    Variable::Parameter(parameter)
}

/// The FMI variable of each model input.
pub fn input_variable(input: Input) -> Variable {
    use Variable as V;
    match input {
        Input::ShaftSpeed => V::ShaftSpeed,
        Input::CarBodyLoad => V::CarBodyLoad,
        Input::FrameDisplacementY => V::FrameDisplacementY,
        Input::FrameDisplacementZ => V::FrameDisplacementZ,
        Input::FrameVelocityY => V::FrameVelocityY,
        Input::FrameVelocityZ => V::FrameVelocityZ,
        Input::TrackIrregularity => V::TrackIrregularity,
        Input::TrackIrregularityRate => V::TrackIrregularityRate,
        Input::WheelRailForce => V::WheelRailForceInput,
    }
}

/// The model input an FMI variable is, if it is one.
pub fn input_of(variable: Variable) -> Option<Input> {
    Input::ALL
        .into_iter()
        .find(|&input| input_variable(input) == variable)
}

/// A model error as the FMI layer logs it: parameters and inputs named by their FMI names.
pub fn describe(error: &ModelError) -> String {
    match error {
        ModelError::InvalidParameter {
            parameter,
            value,
            rule,
        } => invalid_parameter(parameter.name(), value, rule),
        ModelError::InvalidInput { input, value, rule } => {
            invalid_input(info_of(input_variable(*input)).name, value, rule)
        }
        other => other.to_string(),
    }
}

/// The one wording of a refused parameter value, whether the FMI layer or the model refused it.
fn invalid_parameter(name: &str, value: impl std::fmt::Display, rule: &str) -> String {
    format!("invalid parameter {name} = {value}: {rule}")
}

/// The one wording of a refused input value.
fn invalid_input(name: &str, value: impl std::fmt::Display, rule: &str) -> String {
    format!("invalid input {name} = {value}: {rule}")
}

// `read_parameter` and `write_parameter`: the get and set arm of every parameter, generated from
// the XML by build.rs with the conversions above.
include!(concat!(env!("OUT_DIR"), "/parameter_bindings.rs"));

/// A count or a 1-based number as an FMI Integer.
fn count_value(n: usize) -> Value {
    Value::Integer(i32::try_from(n).unwrap_or(i32::MAX))
}

/// Writes one variable into the instance's parameters or inputs. Parameters are checked as a
/// whole when the model is built ([`Parameters::derive`]); inputs here, one by one.
pub fn write(
    info: &VariableInfo,
    value: Value,
    parameters: &mut Parameters,
    inputs: &mut Inputs,
) -> Result<(), WriteError> {
    use Variable as V;
    let p = parameters;
    let name = info.name;
    match info.variable {
        V::Parameter(parameter) | V::IntegerTwin(parameter) => {
            write_parameter(p, parameter, name, value)?
        }

        V::ShaftSpeed => inputs.shaft_speed = as_input(name, value)?,
        V::CarBodyLoad => inputs.car_body_load = as_input(name, value)?,
        V::FrameDisplacementY => inputs.frame_displacement[0] = as_input(name, value)?,
        V::FrameDisplacementZ => inputs.frame_displacement[1] = as_input(name, value)?,
        V::FrameVelocityY => inputs.frame_velocity[0] = as_input(name, value)?,
        V::FrameVelocityZ => inputs.frame_velocity[1] = as_input(name, value)?,
        V::TrackIrregularity => inputs.track_irregularity = as_input(name, value)?,
        V::TrackIrregularityRate => inputs.track_irregularity_rate = as_input(name, value)?,
        V::WheelRailForceInput => inputs.wheel_rail_force = as_input(name, value)?,

        V::RadialClearance
        | V::ContactStiffness
        | V::WheelRailConstant
        | V::StaticWheelLoad
        | V::PitchDiameter
        | V::StableSubstep
        | V::AccuracyLimitSubstep
        | V::SensorAccelerationY
        | V::SensorAccelerationZ
        | V::OuterRingDisplacementY
        | V::OuterRingDisplacementZ
        | V::OuterRingVelocityY
        | V::OuterRingVelocityZ
        | V::OuterRingAccelerationY
        | V::OuterRingAccelerationZ
        | V::InnerRingDisplacementY
        | V::InnerRingDisplacementZ
        | V::InnerRingVelocityY
        | V::InnerRingVelocityZ
        | V::InnerRingAccelerationY
        | V::InnerRingAccelerationZ
        | V::WheelRailForce
        | V::SupportForceY
        | V::SupportForceZ
        | V::CageSpeed
        | V::FrictionTorque
        | V::MinimumRollerGap
        | V::BearingRadialLoad
        | V::BearingFrictionTorque
        | V::BearingFrictionPower
        | V::WheelRailContactLost
        | V::FrequencyShaft
        | V::FrequencyCage
        | V::FrequencyVaryingCompliance
        | V::FrequencyOuterRacePass
        | V::FrequencyInnerRacePass
        | V::FrequencyRollerSpin
        | V::RollerInnerLoad(_)
        | V::RollerOuterLoad(_)
        | V::RollerAzimuth(_)
        | V::OuterRaceDefectDepth
        | V::OuterRaceDefectAngularExtent
        | V::InnerRaceDefectDepth
        | V::InnerRaceDefectAngularExtent
        | V::RollerDefectDepthOuter
        | V::RollerDefectDepthInner
        | V::RollerDefectAngularExtent
        | V::TrackStandardDeviation
        | V::WheelRailCreepCoefficient
        | V::WheelFlatDepth
        | V::WheelRadiusReduction
        | V::TrackStaticStiffness
        | V::TrackStiffnessVariation
        | V::TrackRailDeflection
        | V::TrackIrregularityAtWheel
        | V::VehicleSpeed
        | V::Distance => return Err(WriteError::NotSettable),
    }
    Ok(())
}

/// What a variable that needs the model reads as while the settings of Initialization Mode do
/// not yet give one: NaN, false or 0.
pub fn not_computable(value_type: ValueType) -> Value {
    match value_type {
        ValueType::Real => Value::Real(f64::NAN),
        ValueType::Integer => Value::Integer(0),
        ValueType::Boolean => Value::Boolean(false),
        ValueType::String => Value::String(std::borrow::Cow::Borrowed("")),
    }
}

/// The FMI type name, for messages.
pub fn type_name(value_type: ValueType) -> &'static str {
    match value_type {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::String => "String",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ContactDampingModel, TrackSource, WheelFlatShape, WheelRailMode};

    /// The model description, read by the tests themselves to check what was generated from it.
    fn declared_xml() -> model_description::ModelDescription {
        model_description::parse(include_str!("../../modelDescription/modelDescription.xml"))
            .unwrap()
    }

    /// Each model enumeration accepts exactly the item values the XML declares for its type.
    #[test]
    fn model_enumerations_accept_exactly_the_declared_items() {
        type Accepts = fn(i64) -> bool;
        let accepts: [(&str, Accepts); 4] = [
            ("WheelFlatShape", |v| {
                WheelFlatShape::from_index(v).is_some()
            }),
            ("TrackSource", |v| TrackSource::from_index(v).is_some()),
            ("WheelRailMode", |v| WheelRailMode::from_index(v).is_some()),
            ("ContactDampingModel", |v| {
                ContactDampingModel::from_index(v).is_some()
            }),
        ];
        for (type_name, accepted) in accepts {
            let declared: Vec<i64> = ENUMERATION_ITEMS
                .iter()
                .filter(|(t, _, _)| *t == type_name)
                .map(|&(_, _, v)| i64::from(v))
                .collect();
            assert!(!declared.is_empty(), "{type_name} is declared");
            for value in -2..10 {
                assert_eq!(
                    accepted(value),
                    declared.contains(&value),
                    "{type_name} {value}"
                );
            }
        }
        assert_eq!(items("WheelRailMode"), "1 (hertz), 2 (external)");
    }

    /// Every model input is a distinct continuous FMI input with a declared range, and every
    /// declared input is a model input.
    #[test]
    fn model_inputs_are_the_declared_inputs() {
        for input in Input::ALL {
            let info = info_of(input_variable(input));
            assert_eq!(info.causality, Causality::Input, "{input}");
            assert_eq!(info.variability, Variability::Continuous, "{input}");
            assert_eq!(input_of(info.variable), Some(input));
            assert!(INPUT_LIMITS.iter().any(|limit| limit.name == info.name));
        }
        for limit in INPUT_LIMITS {
            let info = crate::interface::VARIABLES
                .iter()
                .find(|info| info.name == limit.name)
                .unwrap();
            assert!(input_of(info.variable).is_some(), "{}", limit.name);
        }
    }

    /// The model's own defaults (`Parameters::default()`, `Inputs::default()`, what a Rust user
    /// of `Model` gets) are the XML's start values, every one of them, bit for bit; and every
    /// parameter and input the FMU reads has a start value.
    #[test]
    fn every_start_value_of_the_xml_is_the_model_default() {
        let (parameters, inputs) = (Parameters::default(), Inputs::default());
        let view = View {
            parameters: &parameters,
            inputs: &inputs,
            computed: None,
        };
        let mut checked = 0;
        for info in crate::interface::VARIABLES {
            let settable = matches!(info.causality, Causality::Parameter | Causality::Input);
            assert_eq!(info.start.is_some(), settable, "{}: start value", info.name);
            let Some(start) = &info.start else { continue };
            let default =
                read(info.variable, &view).unwrap_or_else(|e| panic!("{}: {e}", info.name));
            let same = match (&default, start) {
                (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
                (a, b) => a == b,
            };
            assert!(
                same,
                "{}: the model's default {default:?}, the XML's start {start:?}",
                info.name
            );
            checked += 1;
        }
        // Every parameter, the Integer twin of every Enumeration parameter and every input.
        let twins = crate::interface::VARIABLES
            .iter()
            .filter(|info| matches!(info.variable, Variable::IntegerTwin(_)))
            .count();
        // Each Enumeration parameter has its twin, for libcosim and Ecos.
        let enumerations = declared_xml()
            .variables
            .iter()
            .filter(|v| v.causality == "parameter" && v.type_name == "Enumeration")
            .count();
        assert!(enumerations >= 4);
        assert_eq!(twins, enumerations);
        assert_eq!(checked, Parameter::ALL.len() + twins + Input::ALL.len());
    }

    /// Every declared `min` and `max` of a parameter is what the model checks: a value just
    /// beyond either bound, set through the FMI layer, is refused by `Parameters::derive` naming
    /// that parameter, and the start values keep their bounds. The largest roller count the
    /// model's arrays hold is the declared max of rollerCount and of the `roller[k]` outputs.
    #[test]
    fn every_declared_bound_is_the_models_check() {
        let mut bounds_checked = 0;
        for parameter in Parameter::ALL {
            let info = info_of(parameter_variable(parameter));
            let bounds = parameter.bounds();
            let beyond = [
                bounds.min.map(|b| match info.value_type {
                    ValueType::Integer => b.value - 1.0,
                    _ if b.exclusive => b.value,
                    _ => b.value.next_down(),
                }),
                bounds.max.map(|b| match info.value_type {
                    ValueType::Integer => b.value + 1.0,
                    _ if b.exclusive => b.value,
                    _ => b.value.next_up(),
                }),
            ];
            for x in beyond.into_iter().flatten() {
                let value = match info.value_type {
                    ValueType::Integer => Value::Integer(x as i32),
                    _ => Value::Real(x),
                };
                let mut p = Parameters::default();
                match write_parameter(&mut p, parameter, info.name, value) {
                    // A negative count cannot even be stored: refused when set.
                    Err(WriteError::Refused(message)) if x < 0.0 => {
                        assert!(message.contains(info.name), "{message}");
                        bounds_checked += 1;
                        continue;
                    }
                    other => other.unwrap(),
                }
                match p.derive(21_250.0) {
                    Err(ModelError::InvalidParameter {
                        parameter: named, ..
                    }) => {
                        assert_eq!(named, parameter, "{} = {x}", info.name)
                    }
                    other => panic!("{} = {x}: expected a refusal, got {other:?}", info.name),
                }
                bounds_checked += 1;
            }
            let start = Parameters::default().number(parameter);
            if let Some(start) = start {
                assert_eq!(bounds.rule(start), None, "{}: start value", info.name);
            }
        }
        // Each min and max the XML declares on a parameter (not its Integer twin) was tried.
        let declared = declared_xml()
            .variables
            .iter()
            .filter(|v| v.causality == "parameter" && !v.annotation.contains_key("sameAs"))
            .map(|v| usize::from(!v.min.is_empty()) + usize::from(!v.max.is_empty()))
            .sum::<usize>();
        assert!(declared >= 39, "{declared}");
        assert_eq!(bounds_checked, declared);
        let declared_max = Parameter::RollerCount.bounds().max.map(|b| b.value);
        assert_eq!(declared_max, Some(crate::model::MAX_ROLLERS as f64));
        let roller_outputs = crate::interface::VARIABLES
            .iter()
            .filter(|info| matches!(info.variable, Variable::RollerInnerLoad(_)))
            .count();
        assert_eq!(roller_outputs, crate::model::MAX_ROLLERS);
    }

    /// Model errors are logged with the FMI names of what they are about.
    #[test]
    fn model_errors_are_described_with_fmi_names() {
        let error = Parameters {
            outer_race_defect_angular_position: f64::NAN,
            ..Parameters::default()
        }
        .derive(21_250.0)
        .unwrap_err();
        assert_eq!(
            describe(&error),
            "invalid parameter outerRaceDefect.angularPosition = NaN: must be finite"
        );
        let error = Inputs::check(Input::WheelRailForce, -1.0).unwrap_err();
        assert_eq!(
            describe(&error),
            "invalid input wheelRailForce.input = -1: must lie in [0, 10000000] N"
        );
        // The FMI layer's own check gives the same words from the declared range.
        let info = info_of(Variable::WheelRailForceInput);
        assert_eq!(
            as_input(info.name, Value::Real(-1.0)),
            Err(WriteError::RefusedInput(describe(&error)))
        );
    }
}
