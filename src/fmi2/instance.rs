//! One FMU instance: lifecycle, parameters and inputs, the model, time, and the safe
//! implementation of every fmi2 function. The exports in `exports_unsafe.rs` only check
//! pointers and call [`Instance::call`] with one of the methods here.
//!
//! Policy for refusals (FMI 2.0 §2.1.3, docs/fmi.md):
//! - an input value that is non-finite or out of range is refused with `fmi2Discard` (a status
//!   the standard allows for fmi2SetReal in co-simulation): the old value is kept, the reason
//!   logged, and the simulation can go on;
//! - every other refusal returns `fmi2Error` with a log line naming the function, and the
//!   instance enters state Error (as the standard says, "the simulation cannot be continued"):
//!   it then accepts only fmi2Get{Real,Integer,Boolean,String}, fmi2Terminate, fmi2Reset,
//!   fmi2FreeInstance, fmi2SetDebugLogging, and fmi2SetFMUstate of a state saved before (and
//!   freeing or (de)serializing such states); the table is `state_machine::allowed_states`.
//!   Nothing is changed by the refused call itself (fmi2Set* is all or nothing), so
//!   fmi2SetFMUstate or fmi2Reset bring the instance back;
//! - a caught panic is an Error like any other.

use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::dispatch_unsafe::Isa;
use crate::interface::{
    self, Causality, GUID, LOG_CATEGORIES, Value, ValueType, Variability, VariableInfo,
};
use crate::model::{
    InputDerivatives, InputHistory, Inputs, MAX_INPUT_DERIVATIVE_ORDER, Model, ModelError, Outputs,
    Parameters,
};

use super::callbacks_unsafe::HostLogger;
use super::fmu_state::{self, FmuState};
use super::logging::Logger;
use super::panic_guard::{install_quiet_panic_hook, panic_message};
use super::state_machine::{self, Function, LifecycleState};
use super::types::{
    FMI2_CO_SIMULATION, FMI2_DO_STEP_STATUS, FMI2_LAST_SUCCESSFUL_TIME, FMI2_PENDING_STATUS,
    FMI2_TERMINATED, Fmi2Status,
};
use super::variables::{self, View, WriteError, describe};

/// Relative tolerance on `currentCommunicationPoint` and `stopTime` [-], with 1 s as the
/// smallest reference (so t = 0 is not compared exactly).
const TIME_TOLERANCE: f64 = 1e-9;

/// The arguments of `fmi2Instantiate`, strings already copied.
pub struct InstantiateArguments {
    pub instance_name: Option<String>,
    pub fmu_type: i32,
    pub guid: Option<String>,
    pub resource_location: Option<String>,
    /// The host's logger, if the callbacks and their logger were not NULL.
    pub logger: Option<HostLogger>,
    pub logging_on: bool,
}

pub struct Instance {
    logger: Logger,
    #[allow(dead_code)] // kept for the model's resources (none today)
    resource_location: Option<String>,
    state: LifecycleState,
    start_time: f64,
    stop_time: Option<f64>,
    /// Current time [s]: `currentCommunicationPoint + h` after each doStep, never a sum.
    time: f64,
    /// `fmi2Terminated`: true after a diverged step.
    terminated: bool,
    /// Whether this run has said that the shaft speed is beyond the checked speeds.
    fast_noticed: bool,
    parameters: Parameters,
    inputs: Inputs,
    /// Derivatives of the inputs (`fmi2SetRealInputDerivatives`), each with respect to the
    /// start of the step it is used in; it stays until the master sets it again (a derivative
    /// never set is 0); cleared by fmi2Reset.
    input_derivatives: InputDerivatives,
    /// The inputs at the start of the last completed step and its length, for the second
    /// derivatives estimated from the rate inputs (`InputDerivatives::completed`).
    input_history: Option<InputHistory>,
    /// Built at ExitInitializationMode; in InitializationMode built on demand when a calculated
    /// parameter or output is read, dropped when a value is set.
    model: Option<Model>,
    /// `model.outputs()` at the current time and inputs; invalidated by every set and step.
    outputs: Option<Outputs>,
    /// Why the instance is in state Error: repeated by every call refused there.
    error_cause: Option<String>,
    /// The C strings the last fmi2GetString returned: the host may read them until the next
    /// fmi2GetString (or fmi2FreeInstance), so the instance owns them until then.
    returned_strings: Vec<std::ffi::CString>,
}

/// `fmi2Instantiate`: `None` (NULL) after logging, if a logger exists, for a missing logger,
/// an empty name, a foreign GUID or ModelExchange.
pub fn instantiate(arguments: InstantiateArguments) -> Option<Box<Instance>> {
    install_quiet_panic_hook();
    let host = arguments.logger?;
    let name = arguments.instance_name.unwrap_or_default();
    let logger = Logger::new(host, &name, arguments.logging_on);
    let refuse = |message: String| {
        logger.log(Fmi2Status::Error, &format!("fmi2Instantiate: {message}"));
        None
    };
    if name.is_empty() {
        return refuse("the instance name must not be empty".into());
    }
    if arguments.fmu_type != FMI2_CO_SIMULATION {
        return refuse(format!(
            "fmuType {} is not supported: this FMU offers CoSimulation (1) only",
            arguments.fmu_type
        ));
    }
    match arguments.guid.as_deref() {
        Some(guid) if guid == GUID => {}
        other => {
            return refuse(format!(
                "GUID {} does not match this FMU's {GUID}",
                other.unwrap_or("(null)")
            ));
        }
    }
    let mut instance = Instance {
        logger,
        resource_location: arguments.resource_location,
        state: LifecycleState::Instantiated,
        start_time: 0.0,
        stop_time: None,
        time: 0.0,
        terminated: false,
        fast_noticed: false,
        parameters: Parameters::default(),
        inputs: Inputs::default(),
        input_derivatives: InputDerivatives::default(),
        input_history: None,
        model: None,
        outputs: None,
        error_cause: None,
        returned_strings: Vec::new(),
    };
    instance.apply_start_values();
    let choice = Isa::of_process();
    if let Some(warning) = &choice.warning {
        instance
            .logger
            .log(Fmi2Status::Warning, &format!("fmi2Instantiate: {warning}"));
    }
    instance.log_event(&format!(
        "fmi2Instantiate: instantiated; the model steps on the {} instruction-set path, {} \
         (AXLEBOXBEARING_ISA = baseline, avx2 or avx512 forces one; all give the same bits)",
        choice.isa.name(),
        choice.reason()
    ));
    Some(Box::new(instance))
}

impl Instance {
    /// A copy of the instance's logger, for messages that must not touch the instance (a
    /// nested call refused while the instance is in use).
    pub fn logger_copy(&self) -> Logger {
        self.logger.clone()
    }

    /// The guard of every export: the state table, then `body` inside `catch_unwind`; the one
    /// place where a refusal is logged and where a call enters state Error (an [`Refusal::Error`]
    /// or a panic, which also poisons the instance).
    pub fn call(
        &mut self,
        function: Function,
        body: impl FnOnce(&mut Instance) -> Outcome,
    ) -> Fmi2Status {
        install_quiet_panic_hook();
        let result = catch_unwind(AssertUnwindSafe(|| {
            if let Err(message) = state_machine::check(function, self.state) {
                // In state Error every refusal repeats why the instance got there.
                return match (&self.error_cause, self.state) {
                    (Some(cause), LifecycleState::Error) => refuse(format!(
                        "{message}; the instance is in state Error because of: {cause}"
                    )),
                    _ => refuse(message),
                };
            }
            body(self)
        }));
        match result {
            Ok(Ok(status)) => {
                if self.state != LifecycleState::Error {
                    self.error_cause = None; // recovered (fmi2Reset, fmi2SetFMUstate)
                }
                status
            }
            Ok(Err(Refusal::Discard(message))) => {
                self.logger.log(Fmi2Status::Discard, &message);
                Fmi2Status::Discard
            }
            Ok(Err(Refusal::Error(message))) => {
                self.logger.log(Fmi2Status::Error, &message);
                if self.state != LifecycleState::Error {
                    self.error_cause = Some(message);
                }
                self.state = LifecycleState::Error;
                Fmi2Status::Error
            }
            Err(payload) => {
                self.state = LifecycleState::Error;
                // The panic may have left the model half-way through a step: drop it, so that
                // no torn value is ever read.
                let discarded = self.model.take().is_some();
                self.outputs = None;
                let message = format!(
                    "{}: internal error (panic: {}); {}the instance is unusable until fmi2Reset \
                     or fmi2SetFMUstate",
                    function.c_name(),
                    panic_message(payload.as_ref()),
                    if discarded {
                        "the model, possibly half-way through a step, was discarded: outputs and \
                         calculated parameters can no longer be read (fmi2Error), parameters \
                         and inputs keep their values; "
                    } else {
                        ""
                    }
                );
                self.error_cause = Some(message.clone());
                // The logger itself could be what panicked: contain that too.
                let _ = catch_unwind(AssertUnwindSafe(|| {
                    self.logger.log(Fmi2Status::Error, &message)
                }));
                Fmi2Status::Error
            }
        }
    }

    fn log_event(&self, message: &str) {
        self.logger.log(Fmi2Status::Ok, message);
    }

    /// Every declared start value, through the same binding as `fmi2Set*`.
    fn apply_start_values(&mut self) {
        self.parameters = Parameters::default();
        self.inputs = Inputs::default();
        self.input_derivatives = InputDerivatives::default();
        self.input_history = None;
        for info in interface::VARIABLES {
            if let Some(start) = &info.start {
                // Start values are part of the contract: a refusal here is a bug in the XML.
                variables::write(info, start.clone(), &mut self.parameters, &mut self.inputs)
                    .unwrap_or_else(|e| panic!("start value of {} refused: {e:?}", info.name));
            }
        }
    }

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Outcome {
        match self.logger.set_debug_logging(logging_on, categories) {
            Ok(()) => Ok(Fmi2Status::Ok),
            Err(unknown) => refuse(format!(
                "fmi2SetDebugLogging: unknown log category {unknown:?} (declared: {})",
                LOG_CATEGORIES
                    .iter()
                    .map(|c| c.to_string_lossy())
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        }
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return refuse(format!(
                "fmi2SetupExperiment: startTime = {start_time} must be finite"
            ));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return refuse(format!(
                "fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = \
                 {start_time}"
            ));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(Fmi2Status::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.time = self.start_time;
        self.state = LifecycleState::InitializationMode;
        self.log_event("fmi2EnterInitializationMode");
        Ok(Fmi2Status::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let accurate = match self.ensure_model() {
            Ok(model) => model.derived().accurate_substep,
            Err(error) => {
                let message = describe(&error);
                return refuse(format!("fmi2ExitInitializationMode: {message}"));
            }
        };
        self.state = LifecycleState::StepComplete;
        self.log_event("fmi2ExitInitializationMode: model built");
        self.notice_speed_beyond_checked("fmi2ExitInitializationMode");
        for (parameter, value, why) in self.parameters.outside_checked_range() {
            let name = interface::info_of(variables::parameter_variable(parameter)).name;
            self.logger.notice(&format!(
                "fmi2ExitInitializationMode: {name} = {value} is accepted but {why}"
            ));
        }
        let h = self.parameters.substep_size;
        if h > accurate {
            // Accepted (it is stable) and returned with fmi2OK: a deliberate choice of the user,
            // who should know what it costs (docs/fmi.md, "Status policy").
            self.logger.notice(&format!(
                "fmi2ExitInitializationMode: substepSize = {h:e} s exceeds {accurate:.3e} s, the \
                 largest substep whose error stays below about 1 % for this bearing \
                 (accuracyLimitSubstep); expect larger errors: docs/performance.md tabulates \
                 them against the substep"
            ));
        }
        Ok(Fmi2Status::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        if self.state != LifecycleState::Error {
            self.state = LifecycleState::Terminated;
        }
        self.log_event("fmi2Terminate");
        Ok(Fmi2Status::Ok)
    }

    /// Back to Instantiated with every start value; logging settings are kept.
    pub fn reset(&mut self) -> Outcome {
        self.state = LifecycleState::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.terminated = false;
        self.fast_noticed = false;
        self.model = None;
        self.outputs = None;
        self.apply_start_values();
        self.log_event("fmi2Reset: back to Instantiated with the start values");
        Ok(Fmi2Status::Ok)
    }

    /// Once per run: a notice when the shaft speed lies beyond the speeds the model was checked
    /// at (accepted: the declared range is wider).
    fn notice_speed_beyond_checked(&mut self, function: &str) {
        let speed = self.inputs.shaft_speed;
        if !self.fast_noticed && speed.abs() > CHECKED_SHAFT_SPEED {
            self.fast_noticed = true;
            let rpm = speed * 30.0 / std::f64::consts::PI;
            let kmh = speed.abs() * self.parameters.wheel_radius * 3.6;
            self.logger.notice(&format!(
                "{function}: shaftSpeed = {speed} rad/s ({rpm:.0} rpm, {kmh:.0} km/h on the \
                 {} m wheel) is accepted but beyond the speeds the model was checked at (up to \
                 2400 rpm)",
                self.parameters.wheel_radius
            ));
        }
    }

    /// Builds the model from the current parameters and inputs if there is none.
    fn ensure_model(&mut self) -> Result<&Model, ModelError> {
        if self.model.is_none() {
            self.outputs = None;
            self.model = Some(Model::new_with(
                self.parameters.clone(),
                self.inputs,
                &self.input_derivatives,
            )?);
        }
        Ok(self.model.as_ref().expect("just built"))
    }

    /// Whether the instance is at its start time after initialization, before any step: inputs
    /// set now are the inputs at t = 0, and the model starts on their equilibrium.
    fn at_start(&self) -> bool {
        self.state == LifecycleState::StepComplete && self.time == self.start_time
    }

    /// Hands new inputs and input derivatives to the model: at the start time the equilibrium
    /// is solved again for them (the bearing starts on the steady state of the inputs it has at
    /// t = 0, wherever they put it and however fast the rail moves), later they take effect
    /// from the current state. If no equilibrium is found for the new inputs at the start time,
    /// the model keeps the state of the earlier ones, takes the new inputs from there and says
    /// so with fmi2Warning. On error nothing changes.
    fn apply_inputs(
        &mut self,
        function: Function,
        inputs: Inputs,
        derivatives: InputDerivatives,
    ) -> Result<Fmi2Status, ModelError> {
        if self.at_start() {
            match Model::new_with(self.parameters.clone(), inputs, &derivatives) {
                Ok(model) => {
                    self.model = Some(model);
                    return Ok(Fmi2Status::Ok);
                }
                Err(error) => {
                    if let Some(model) = self.model.as_mut() {
                        model.set_inputs(inputs)?;
                    }
                    self.logger.log(
                        Fmi2Status::Warning,
                        &format!(
                            "{}: accepted, but the bearing keeps the start state of the earlier \
                             inputs: no equilibrium for the new ones ({}); the run starts \
                             from that state with the new inputs",
                            function.c_name(),
                            describe(&error)
                        ),
                    );
                    return Ok(Fmi2Status::Warning);
                }
            }
        }
        if let Some(model) = self.model.as_mut() {
            model.set_inputs(inputs)?;
        }
        Ok(Fmi2Status::Ok)
    }

    fn lookup(
        &self,
        function: Function,
        value_reference: u32,
    ) -> Result<&'static VariableInfo, String> {
        interface::lookup(value_reference).ok_or_else(|| {
            format!(
                "{}: unknown value reference {value_reference}",
                function.c_name()
            )
        })
    }

    fn check_type(
        function: Function,
        info: &VariableInfo,
        value_type: ValueType,
    ) -> Result<(), String> {
        if info.value_type == value_type {
            Ok(())
        } else {
            Err(format!(
                "{}: value reference {} ({}) is {}, not {}",
                function.c_name(),
                info.value_reference,
                info.name,
                variables::type_name(info.value_type),
                variables::type_name(value_type)
            ))
        }
    }

    /// `fmi2Get*`: `store(i, value)` receives the value of `value_references[i]`.
    pub fn get(
        &mut self,
        function: Function,
        value_type: ValueType,
        value_references: &[u32],
        mut store: impl FnMut(usize, Value),
    ) -> Outcome {
        // In Initialization Mode the settings may be incomplete while a master reads (libcosim
        // reads every variable between setting the Integers and the Reals): what cannot be
        // computed yet reads as NaN (false, 0) with one fmi2Warning, and the instance stays
        // usable; fmi2ExitInitializationMode checks the settings for good.
        let mut not_yet: Option<String> = None;
        for (position, &value_reference) in value_references.iter().enumerate() {
            let info = match self.lookup(function, value_reference) {
                Ok(info) => info,
                Err(message) => return refuse(message),
            };
            if let Err(message) = Self::check_type(function, info, value_type) {
                return refuse(message);
            }
            // The model is tried once per call: after a failure the other variables that need
            // it read as not computable too (building it can mean an equilibrium search).
            if variables::needs_model(info)
                && (not_yet.is_some()
                    || self.ensure_outputs_or_note(function, info, &mut not_yet)?)
            {
                store(position, variables::not_computable(info.value_type));
                continue;
            }
            let view = View {
                parameters: &self.parameters,
                inputs: &self.inputs,
                computed: self
                    .model
                    .as_ref()
                    .zip(self.outputs.as_ref())
                    .map(|(model, outputs)| (model.derived(), outputs)),
            };
            match variables::read(info.variable, &view) {
                Ok(value) => store(position, value),
                Err(message) => {
                    return refuse(format!("{}: {}: {message}", function.c_name(), info.name));
                }
            }
        }
        if let Some(message) = not_yet {
            self.logger.log(Fmi2Status::Warning, &message);
            return Ok(Fmi2Status::Warning);
        }
        Ok(Fmi2Status::Ok)
    }

    /// Holds the C strings an fmi2GetString returned, freeing those of the one before.
    pub fn keep_returned_strings(&mut self, strings: Vec<std::ffi::CString>) {
        self.returned_strings = strings;
    }

    /// [`Instance::ensure_outputs`] for `info` in a get: `Ok(false)` when the outputs are
    /// current; when they cannot be, a refusal outside Initialization Mode and, in it, the
    /// warning's text in `not_yet` and `Ok(true)` (the variable reads as not computable).
    fn ensure_outputs_or_note(
        &mut self,
        function: Function,
        info: &VariableInfo,
        not_yet: &mut Option<String>,
    ) -> Outcome<bool> {
        let Err(message) = self.ensure_outputs() else {
            return Ok(false);
        };
        if self.state != LifecycleState::InitializationMode {
            return refuse(format!(
                "{}: {} cannot be computed: {message}",
                function.c_name(),
                info.name
            ));
        }
        *not_yet = Some(format!(
            "{}: {} and what else needs the model read as NaN (false, 0): the settings so far \
             give no model ({message}); fmi2ExitInitializationMode checks them",
            function.c_name(),
            info.name
        ));
        Ok(true)
    }

    /// Makes `self.outputs` current: builds the model lazily in InitializationMode.
    fn ensure_outputs(&mut self) -> Result<(), String> {
        if self.model.is_none() {
            if self.state != LifecycleState::InitializationMode {
                return Err(format!("no model in state {}", self.state));
            }
            self.ensure_model().map_err(|e| describe(&e))?;
        }
        if self.outputs.is_none() {
            self.outputs = self.model.as_ref().map(Model::outputs);
        }
        Ok(())
    }

    /// `fmi2Set*`: `value(i)` is the value for `value_references[i]`. All or nothing: the
    /// values are written into copies of the parameters and inputs, and only if every one is
    /// accepted are the copies kept (a refused call changes nothing).
    pub fn set(
        &mut self,
        function: Function,
        value_type: ValueType,
        value_references: &[u32],
        value: impl Fn(usize) -> Value,
    ) -> Outcome {
        let mut parameters = self.parameters.clone();
        let mut inputs = self.inputs;
        for (position, &value_reference) in value_references.iter().enumerate() {
            let info = match self.lookup(function, value_reference) {
                Ok(info) => info,
                Err(message) => return refuse(message),
            };
            if let Err(message) = Self::check_type(function, info, value_type) {
                return refuse(message);
            }
            if let Err(message) = variables::check_settable(info, self.state) {
                return refuse(format!("{}: {message}", function.c_name()));
            }
            match variables::write(info, value(position), &mut parameters, &mut inputs) {
                Ok(()) => {}
                Err(WriteError::RefusedInput(message)) => {
                    return Err(Refusal::Discard(format!(
                        "{}: refused, no value of this call is set ({} keeps its value): \
                         {message}",
                        function.c_name(),
                        info.name
                    )));
                }
                Err(WriteError::Refused(message)) => {
                    return refuse(format!(
                        "{}: refused, {} keeps its value: {message}",
                        function.c_name(),
                        info.name
                    ));
                }
                Err(error) => {
                    return refuse(format!(
                        "{}: {} (value reference {value_reference}) cannot be set: {error:?}",
                        function.c_name(),
                        info.name
                    ));
                }
            }
        }
        if value_references.is_empty() {
            return Ok(Fmi2Status::Ok);
        }
        let mut status = Fmi2Status::Ok;
        if self.state == LifecycleState::StepComplete {
            // Only inputs get here (fixed parameters are refused above), and each was checked.
            match self.apply_inputs(function, inputs, self.input_derivatives) {
                Ok(applied) => status = applied,
                Err(error) => {
                    return refuse(format!("{}: {}", function.c_name(), describe(&error)));
                }
            }
        } else {
            self.model = None;
        }
        self.parameters = parameters;
        self.inputs = inputs;
        self.outputs = None;
        Ok(status)
    }

    /// `fmi2DoStep` from `communication_point` over `step` [s].
    pub fn do_step(&mut self, communication_point: f64, step: f64) -> Outcome {
        if !(step.is_finite() && step > 0.0) {
            return refuse(format!(
                "fmi2DoStep: communicationStepSize = {step} must be finite and > 0"
            ));
        }
        let tolerance = TIME_TOLERANCE * self.time.abs().max(1.0);
        // A NaN on either side must fail the check (a NaN comparison is false).
        let on_time = (communication_point - self.time).abs() <= tolerance;
        if !on_time {
            return refuse(format!(
                "fmi2DoStep: currentCommunicationPoint = {communication_point} is not the \
                 current time {} of the FMU",
                self.time
            ));
        }
        let end = communication_point + step;
        if let Some(stop) = self.stop_time
            && end > stop + TIME_TOLERANCE * stop.abs().max(1.0)
        {
            return refuse(format!(
                "fmi2DoStep: a step to t = {end} passes stopTime = {stop}"
            ));
        }
        self.notice_speed_beyond_checked("fmi2DoStep");
        let Some(model) = self.model.as_mut() else {
            return refuse("fmi2DoStep: no model (internal error)");
        };
        self.outputs = None;
        let losses_before = model.contact_loss_count();
        let derivatives = self
            .input_derivatives
            .completed(&self.inputs, self.input_history.as_ref());
        #[cfg(feature = "panic-test")]
        if step == super::variables::PANIC_TEST_STEP {
            let _ = model.advance_with(0.5 * step, &derivatives);
            panic!("panic-test: a panic half-way through fmi2DoStep");
        }
        match model.advance_with(step, &derivatives) {
            Ok(()) => {
                self.time = end;
                // The inputs now hold their values at the step's end. The derivatives stay
                // until the master sets them again, as values do (FMI 2.0's intent, stated in
                // the standard's design discussion, modelica/fmi-standard issue 622: "this also
                // applies to the function setRealInputDerivatives").
                self.input_history = Some(InputHistory {
                    step,
                    inputs: self.inputs.to_array(),
                });
                self.inputs = *model.inputs();
                if losses_before == 0 && model.contact_loss_count() > 0 {
                    // Once per run, with fmi2OK: the wheel leaving the rail is the physics
                    // working (docs/model.md §5), so a strict master runs on; the output
                    // wheelRailContactLost says it at every step where it happens.
                    self.logger.notice(&format!(
                        "fmi2DoStep: the wheel lost contact with the rail in the step \
                         {communication_point} s .. {end} s (wheel-rail force 0); \
                         wheelRailContactLost reports every further loss"
                    ));
                }
                Ok(Fmi2Status::Ok)
            }
            Err(ModelError::Diverged { time, cause }) => {
                self.state = LifecycleState::StepFailed;
                self.terminated = true;
                Err(Refusal::Discard(format!(
                    "fmi2DoStep: step from t = {communication_point} s discarded, the state of \
                     that time is kept: the model diverged at t = {:.9} s: {cause}",
                    communication_point + time
                )))
            }
            Err(error) => refuse(format!("fmi2DoStep: {}", describe(&error))),
        }
    }

    /// `fmi2SetRealInputDerivatives`: derivatives of order 1 or 2 of continuous Real inputs,
    /// used from the next step on until set again (`input_trajectory.rs` in the model says how they are used). All or
    /// nothing, like `fmi2Set*`: a non-finite value is refused with fmi2Discard, anything else
    /// wrong (not a continuous input, an order outside 1..=2) with fmi2Error.
    pub fn set_real_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Outcome {
        let function = Function::SetRealInputDerivatives;
        let name = function.c_name();
        let mut derivatives = self.input_derivatives;
        for (k, &value_reference) in value_references.iter().enumerate() {
            let info = match self.lookup(function, value_reference) {
                Ok(info) => info,
                Err(message) => return refuse(message),
            };
            let index = match variables::input_of(info.variable) {
                Some(input)
                    if info.causality == Causality::Input
                        && info.variability == Variability::Continuous =>
                {
                    input as usize
                }
                _ => {
                    return refuse(format!(
                        "{name}: {} (value reference {value_reference}) is not a continuous \
                         Real input; only inputs have derivatives",
                        info.name
                    ));
                }
            };
            let order = orders[k];
            if !(1..=MAX_INPUT_DERIVATIVE_ORDER).contains(&order) {
                return refuse(format!(
                    "{name}: order {order} of {} is not supported: this FMU takes derivatives \
                     of order 1 and 2 (the input follows u + u' tau + u'' tau^2/2 inside a step)",
                    info.name
                ));
            }
            let value = values[k];
            if !value.is_finite() {
                return Err(Refusal::Discard(format!(
                    "{name}: refused, no derivative of this call is set: the order-{order} \
                     derivative of {} must be finite, not {value}",
                    info.name
                )));
            }
            derivatives.set(index, order, value);
        }
        if value_references.is_empty() {
            return Ok(Fmi2Status::Ok);
        }
        let mut status = Fmi2Status::Ok;
        if self.state == LifecycleState::StepComplete {
            match self.apply_inputs(function, self.inputs, derivatives) {
                Ok(applied) => status = applied,
                Err(error) => return refuse(format!("{name}: {}", describe(&error))),
            }
        } else {
            self.model = None;
        }
        self.input_derivatives = derivatives;
        self.outputs = None;
        Ok(status)
    }

    pub fn cancel_step(&mut self) -> Outcome {
        refuse("fmi2CancelStep: not supported, fmi2DoStep is synchronous")
    }

    pub fn unsupported(&mut self, function: Function) -> Outcome {
        refuse(format!(
            "{}: not supported by this FMU (see the capability flags in modelDescription.xml)",
            function.c_name()
        ))
    }

    /// `fmi2GetStatus`: there is never an asynchronous step to ask about.
    pub fn get_status(&mut self, kind: i32) -> Outcome {
        match kind {
            FMI2_DO_STEP_STATUS => {
                refuse("fmi2GetStatus(fmi2DoStepStatus): fmi2DoStep never returns fmi2Pending")
            }
            other => wrong_status_kind("fmi2GetStatus", other),
        }
    }

    pub fn get_real_status(&mut self, kind: i32) -> Outcome<f64> {
        match kind {
            FMI2_LAST_SUCCESSFUL_TIME => Ok(self.time),
            other => wrong_status_kind("fmi2GetRealStatus", other),
        }
    }

    pub fn get_integer_status(&mut self, kind: i32) -> Outcome<i32> {
        wrong_status_kind("fmi2GetIntegerStatus", kind)
    }

    pub fn get_boolean_status(&mut self, kind: i32) -> Outcome<bool> {
        match kind {
            FMI2_TERMINATED => Ok(self.terminated),
            other => wrong_status_kind("fmi2GetBooleanStatus", other),
        }
    }

    pub fn get_string_status(&mut self, kind: i32) -> Outcome<()> {
        match kind {
            FMI2_PENDING_STATUS => refuse(
                "fmi2GetStringStatus(fmi2PendingStatus): fmi2DoStep never returns fmi2Pending",
            ),
            other => wrong_status_kind("fmi2GetStringStatus", other),
        }
    }

    /// `fmi2GetFMUstate`: a plain-data copy.
    pub fn fmu_state(&self) -> Outcome<FmuState> {
        Ok(FmuState {
            lifecycle: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            terminated: self.terminated,
            parameters: self.parameters.clone(),
            inputs: self.inputs,
            input_derivatives: self.input_derivatives,
            input_history: self.input_history,
            model: self.model.as_ref().map(Model::snapshot),
        })
    }

    /// `fmi2SetFMUstate`: everything is checked before anything is changed. Allowed in state
    /// Error too: restoring a state saved before is how the standard lets a master go on.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Outcome {
        if matches!(
            state.lifecycle,
            LifecycleState::Error | LifecycleState::Fatal
        ) {
            return refuse("fmi2SetFMUstate: the FMU state is of a failed instance");
        }
        if let Err(message) = state.check_times() {
            return refuse(format!("fmi2SetFMUstate: {message}"));
        }
        let model = match &state.model {
            Some(snapshot) => match Model::restore(state.parameters.clone(), snapshot.clone()) {
                Ok(model) => Some(model),
                Err(error) => {
                    return refuse(format!(
                        "fmi2SetFMUstate: the model state cannot be restored: {}",
                        describe(&error)
                    ));
                }
            },
            None => None,
        };
        // The state carries its parameters, so restoring replaces this instance's: say which.
        let replaced = replaced_parameters(&self.parameters, &state.parameters);
        if !replaced.is_empty() {
            self.logger.notice(&format!(
                "fmi2SetFMUstate: the FMU state was taken with other parameters, which replace \
                 this instance's: {}",
                replaced.join(", ")
            ));
        }
        self.state = state.lifecycle;
        self.time = state.time;
        self.start_time = state.start_time;
        self.stop_time = state.stop_time;
        self.terminated = state.terminated;
        self.parameters = state.parameters.clone();
        self.inputs = state.inputs;
        self.input_derivatives = state.input_derivatives;
        self.input_history = state.input_history;
        self.model = model;
        self.outputs = None;
        self.log_event(&format!("fmi2SetFMUstate: restored at t = {} s", self.time));
        Ok(Fmi2Status::Ok)
    }

    pub fn serialize_fmu_state(&self, function: Function, state: &FmuState) -> Outcome<Vec<u8>> {
        fmu_state::serialize(state)
            .map_err(|message| Refusal::Error(format!("{}: {message}", function.c_name())))
    }

    pub fn deserialize_fmu_state(&self, blob: &[u8]) -> Outcome<FmuState> {
        let state = fmu_state::deserialize(blob)
            .map_err(|message| Refusal::Error(format!("fmi2DeSerializeFMUstate: {message}")))?;
        // Check now that the model part restores, so a bad blob fails here, not at Set.
        if let Some(snapshot) = &state.model
            && let Err(error) = Model::restore(state.parameters.clone(), snapshot.clone())
        {
            return refuse(format!(
                "fmi2DeSerializeFMUstate: the model state does not restore: {}",
                describe(&error)
            ));
        }
        Ok(state)
    }
}

/// The fastest shaft speed the tests and studies ran the model at, 2400 rpm [rad/s] (the speed
/// sweep's last point; 389 km/h on Table 1's 0.43 m wheel).
const CHECKED_SHAFT_SPEED: f64 = 2400.0 * std::f64::consts::PI / 30.0;

/// Why a call is refused, with the message the host's logger gets. Returned by every
/// [`Instance`] method an export calls; [`Instance::call`] logs it and, for `Error`, puts the
/// instance in state Error with the message as the cause that later refusals repeat.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// fmi2Discard: nothing was changed and the instance stays usable (a refused input value, a
    /// diverged step whose start state is kept).
    Discard(String),
    /// fmi2Error: the call is illegal or its arguments wrong.
    Error(String),
}

/// What an [`Instance`] method returns: a value (the status fmi2OK or fmi2Warning for most), or
/// a refusal.
pub type Outcome<T = Fmi2Status> = Result<T, Refusal>;

/// An fmi2Error refusal with `message`.
pub fn refuse<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Refusal::Error(message.into()))
}

/// The refusal of an export whose pointer argument is NULL with a count > 0.
pub fn null_argument(function: Function, argument: &str) -> Refusal {
    Refusal::Error(format!(
        "{}: {argument} is NULL but its length is not 0",
        function.c_name()
    ))
}

fn wrong_status_kind<T>(function: &str, kind: i32) -> Outcome<T> {
    refuse(format!(
        "{function}: status kind {kind} is not available through this function"
    ))
}

/// "name old -> new" for every parameter (causality parameter, by its FMI name) whose value
/// differs between `current` and `restored`.
fn replaced_parameters(current: &Parameters, restored: &Parameters) -> Vec<String> {
    let inputs = Inputs::default();
    let view = |parameters| View {
        parameters,
        inputs: &inputs,
        computed: None,
    };
    interface::VARIABLES
        .iter()
        // The Integer twins of the Enumerations are the same settings: named once.
        .filter(|info| info.causality == Causality::Parameter && !info.name.ends_with("AsInteger"))
        .filter_map(|info| {
            let before = variables::read(info.variable, &view(current)).ok()?;
            let after = variables::read(info.variable, &view(restored)).ok()?;
            let differ = match (&before, &after) {
                (Value::Real(a), Value::Real(b)) => a.to_bits() != b.to_bits(),
                (a, b) => a != b,
            };
            differ.then(|| format!("{} {} -> {}", info.name, show(&before), show(&after)))
        })
        .collect()
}

fn show(value: &Value) -> String {
    match value {
        Value::Real(x) => format!("{x}"),
        Value::Integer(n) => format!("{n}"),
        Value::Boolean(b) => format!("{b}"),
        Value::String(text) => format!("{text:?}"),
    }
}
