//! The 34 exported fmi2 functions. Each is short: check the pointers it receives, build safe
//! Rust values from them, make one call into [`Instance`] (which checks the lifecycle table and
//! catches panics), and return the status.
//!
//! Common safety contract (FMI 2.0): `c` is NULL or a pointer returned by `fmi2Instantiate` and
//! not yet freed, used by one thread at a time; every pointer with a length points to at least
//! that many valid elements (NULL is accepted only with length 0); strings are NUL-terminated;
//! an `fmi2FMUstate` is NULL or one this FMU returned and did not free.
//!
//! Re-entrancy: the host's logger runs while the instance is in use. If it calls back into the
//! same instance (on the same thread), that nested call is refused: it returns fmi2Error with
//! a log message and touches nothing, and the outer call goes on and returns normally. The
//! component is a [`Slot`]: the instance lives in an `UnsafeCell` and a `busy` flag, read
//! through a shared reference, tells whether a `&mut Instance` is out; no second one is ever
//! made. `fmi2FreeInstance` from inside the logger is refused the same way (the instance is
//! not freed under its own call).

use std::cell::{Cell, UnsafeCell};
use std::ffi::{CStr, CString, c_char, c_int};
use std::mem::MaybeUninit;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::interface::{Value, ValueType};

use super::callbacks_unsafe::HostLogger;
use super::fmu_state::FmuState;
use super::instance::{
    Instance, InstantiateArguments, Outcome, instantiate, null_argument, refuse,
};
use super::logging::Logger;
use super::state_machine::Function as F;
use super::types::{
    FMI2_FALSE, FMI2_TRUE, Fmi2Boolean, Fmi2Byte, Fmi2CallbackFunctions, Fmi2Component,
    Fmi2FmuState, Fmi2Integer, Fmi2Real, Fmi2Status, Fmi2String, Fmi2ValueReference,
};

/// What `fmi2Instantiate` returns as the component (module documentation, "Re-entrancy").
pub struct Slot {
    /// True while a call holds the `&mut Instance`.
    busy: Cell<bool>,
    /// A copy of the instance's logger, for the refusal of a nested call.
    logger: Logger,
    instance: UnsafeCell<Instance>,
}

/// Clears the busy flag when the call that set it ends, however it ends.
struct Release<'a>(&'a Cell<bool>);

impl Drop for Release<'_> {
    fn drop(&mut self) {
        self.0.set(false);
    }
}

/// The slot behind `c`, or `None` for NULL.
///
/// # Safety
/// `c` is NULL or a live pointer from `fmi2Instantiate`.
unsafe fn slot<'a>(c: Fmi2Component) -> Option<&'a Slot> {
    // SAFETY: by the contract above; only a shared reference is made, which a nested call may
    // hold alongside the outer one (all mutation goes through `Cell` and `UnsafeCell`).
    unsafe { c.cast::<Slot>().as_ref() }
}

/// Runs `body` on the instance behind `c` through [`Instance::call`]; NULL is an Error, and so
/// is a nested call while the instance is busy (logged, nothing touched).
///
/// # Safety
/// As [`slot`].
unsafe fn guard(
    c: Fmi2Component,
    function: F,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let Some(slot) = (unsafe { slot(c) }) else {
        return Fmi2Status::Error;
    };
    if slot.busy.replace(true) {
        slot.logger.log(
            Fmi2Status::Error,
            &format!(
                "{}: refused, called while this instance is still inside another fmi2 call \
                 (from its logger callback?); nothing was changed and the outer call goes on",
                function.c_name()
            ),
        );
        return Fmi2Status::Error;
    }
    let _release = Release(&slot.busy);
    // SAFETY: `busy` was false, so no other reference to the instance exists (FMI: one thread
    // per instance at a time), and none can be made while `busy` is true.
    let instance = unsafe { &mut *slot.instance.get() };
    instance.call(function, body)
}

/// A slice from a pointer and a length: `Some(&[])` for length 0 (whatever the pointer),
/// `None` for NULL with a length > 0.
///
/// # Safety
/// A non-NULL `pointer` points to `length` valid, initialised elements.
unsafe fn slice<'a, T>(pointer: *const T, length: usize) -> Option<&'a [T]> {
    if length == 0 {
        Some(&[])
    } else if pointer.is_null() {
        None
    } else {
        // SAFETY: by the contract above.
        Some(unsafe { std::slice::from_raw_parts(pointer, length) })
    }
}

/// A host's output buffer from a pointer and a length, as slots to write (the host may pass
/// uninitialised memory, so no `&mut [T]` is made of it): `Some(&mut [])` for length 0
/// (whatever the pointer), `None` for NULL with a length > 0.
///
/// # Safety
/// A non-NULL `pointer` points to `length` writable elements (initialised or not), not aliased
/// during the call.
unsafe fn out_slice<'a, T>(pointer: *mut T, length: usize) -> Option<&'a mut [MaybeUninit<T>]> {
    if length == 0 {
        Some(&mut [])
    } else if pointer.is_null() {
        None
    } else {
        // SAFETY: by the contract above; `MaybeUninit<T>` has the layout of `T` and makes no
        // claim about the bytes.
        Some(unsafe { std::slice::from_raw_parts_mut(pointer.cast::<MaybeUninit<T>>(), length) })
    }
}

/// One output slot of the host (an `fmi2Status*`, `fmi2Real*`, `size_t*`, ...): `None` for NULL.
///
/// # Safety
/// A non-NULL `pointer` points to one writable element (initialised or not), not aliased during
/// the call.
unsafe fn out_slot<'a, T>(pointer: *mut T) -> Option<&'a mut MaybeUninit<T>> {
    // SAFETY: by the contract above.
    unsafe { pointer.cast::<MaybeUninit<T>>().as_mut() }
}

/// A copy of a C string; `None` for NULL or invalid UTF-8.
///
/// # Safety
/// A non-NULL `pointer` is NUL-terminated.
unsafe fn string(pointer: Fmi2String) -> Option<String> {
    if pointer.is_null() {
        return None;
    }
    // SAFETY: by the contract above.
    let text = unsafe { CStr::from_ptr(pointer) };
    text.to_str().ok().map(str::to_owned)
}

/// # Safety
/// None: returns a pointer to a static string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// # Safety
/// None: returns a pointer to a static string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// See the module's contract; `categories` holds `n_categories` C strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `categories` holds `n_categories` C strings.
        let Some(pointers) = (unsafe { slice(categories, n_categories) }) else {
            return Err(null_argument(F::SetDebugLogging, "categories"));
        };
        let mut names = Vec::with_capacity(pointers.len());
        for &pointer in pointers {
            // SAFETY: module contract: each category is NULL or NUL-terminated.
            match unsafe { string(pointer) } {
                Some(name) => names.push(name),
                None => return Err(null_argument(F::SetDebugLogging, "a category")),
            }
        }
        instance.set_debug_logging(logging_on != FMI2_FALSE, &names)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::SetDebugLogging, body) }
}

/// Returns NULL (after logging, if a logger exists) for NULL callbacks or logger, an empty or
/// NULL name, a foreign GUID or ModelExchange.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `functions` is NULL or points to an
/// `fmi2CallbackFunctions`, copied at once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(|| {
        let arguments = InstantiateArguments {
            // SAFETY: by the contract above, each string is NULL or NUL-terminated.
            instance_name: unsafe { string(instance_name) },
            fmu_type,
            // SAFETY: as above.
            guid: unsafe { string(guid) },
            // SAFETY: as above.
            resource_location: unsafe { string(resource_location) },
            // SAFETY: by the contract above.
            logger: unsafe { host_logger(functions) },
            logging_on: logging_on != FMI2_FALSE,
        };
        instantiate(arguments)
    });
    match result {
        Ok(Some(instance)) => Box::into_raw(Box::new(Slot {
            busy: Cell::new(false),
            logger: instance.logger_copy(),
            instance: UnsafeCell::new(*instance),
        }))
        .cast(),
        _ => std::ptr::null_mut(),
    }
}

/// The host's logger from the callbacks of fmi2Instantiate; `None` if they or it are NULL.
///
/// # Safety
/// `functions` is NULL or points to an `fmi2CallbackFunctions` (copied at once).
unsafe fn host_logger(functions: *const Fmi2CallbackFunctions) -> Option<HostLogger> {
    // SAFETY: by the contract above.
    let callbacks = unsafe { functions.as_ref() }.copied()?;
    let callback = callbacks.logger?;
    // SAFETY: FMI 2.0 §2.1.5: the host keeps the logger callable with its componentEnvironment
    // until fmi2FreeInstance, and the instance's logger lives no longer than the instance.
    Some(unsafe { HostLogger::new(callback, callbacks.component_environment) })
}

/// Frees the instance; NULL does nothing.
///
/// # Safety
/// `c` is NULL or from `fmi2Instantiate` and not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    // SAFETY: by the contract above.
    let Some(shared) = (unsafe { slot(c) }) else {
        return;
    };
    if shared.busy.get() {
        shared.logger.log(
            Fmi2Status::Error,
            "fmi2FreeInstance: refused, called while this instance is still inside another fmi2 \
             call (from its logger callback?); the instance was not freed",
        );
        return;
    }
    // SAFETY: `c` came from `Box::into_raw` in fmi2Instantiate, is not in use (`busy` is false)
    // and, by the contract, not used afterwards.
    let owned = unsafe { Box::from_raw(c.cast::<Slot>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(owned)));
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
    // SAFETY: module contract.
    unsafe {
        guard(c, F::SetupExperiment, |i| {
            i.setup_experiment(start_time, stop)
        })
    }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe {
        guard(
            c,
            F::EnterInitializationMode,
            Instance::enter_initialization_mode,
        )
    }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe {
        guard(
            c,
            F::ExitInitializationMode,
            Instance::exit_initialization_mode,
        )
    }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe { guard(c, F::Terminate, Instance::terminate) }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe { guard(c, F::Reset, Instance::reset) }
}

/// A C value type of `fmi2Get*`/`fmi2Set*`: its FMI type and its conversion to and from
/// [`Value`]. The instance hands a getter only values of the type it checked, so a value of
/// another variant is a bug, not a host error.
trait HostValue: Copy {
    const TYPE: ValueType;
    /// The host's form of `value`. A C string is made here and pushed on `kept`, which the
    /// instance holds until its next `fmi2GetString` (the returned pointer points into it).
    fn from_value(value: Value, kept: &mut Vec<CString>) -> Self;
    /// The value the host passed, or what is wrong with it (a NULL or non-UTF-8 string).
    ///
    /// # Safety
    /// A C string is NULL or NUL-terminated (the module's contract).
    unsafe fn to_value(self) -> Result<Value, &'static str>;
}

impl HostValue for Fmi2Real {
    const TYPE: ValueType = ValueType::Real;
    fn from_value(value: Value, _: &mut Vec<CString>) -> Self {
        match value {
            Value::Real(x) => x,
            other => unreachable!("a Real getter was handed {other:?}"),
        }
    }
    unsafe fn to_value(self) -> Result<Value, &'static str> {
        Ok(Value::Real(self))
    }
}

impl HostValue for Fmi2Integer {
    const TYPE: ValueType = ValueType::Integer;
    fn from_value(value: Value, _: &mut Vec<CString>) -> Self {
        match value {
            Value::Integer(n) => n,
            other => unreachable!("an Integer getter was handed {other:?}"),
        }
    }
    unsafe fn to_value(self) -> Result<Value, &'static str> {
        Ok(Value::Integer(self))
    }
}

/// `fmi2Boolean` is an `int`: any non-zero value is true.
#[derive(Clone, Copy)]
#[repr(transparent)]
struct HostBoolean(Fmi2Boolean);

impl HostValue for HostBoolean {
    const TYPE: ValueType = ValueType::Boolean;
    fn from_value(value: Value, _: &mut Vec<CString>) -> Self {
        match value {
            Value::Boolean(b) => HostBoolean(if b { FMI2_TRUE } else { FMI2_FALSE }),
            other => unreachable!("a Boolean getter was handed {other:?}"),
        }
    }
    unsafe fn to_value(self) -> Result<Value, &'static str> {
        Ok(Value::Boolean(self.0 != FMI2_FALSE))
    }
}

/// A String parameter (`track.file`): fmi2SetString copies the host's string at once;
/// fmi2GetString returns pointers to C strings the instance owns, valid until its next
/// fmi2GetString or fmi2FreeInstance (FMI 2.0 §2.1.7 asks for validity until the next call).
impl HostValue for Fmi2String {
    const TYPE: ValueType = ValueType::String;
    fn from_value(value: Value, kept: &mut Vec<CString>) -> Self {
        let Value::String(text) = value else {
            unreachable!("a String getter was handed {value:?}")
        };
        // A value set through fmi2SetString holds no NUL; one restored from a crafted FMU
        // state might: it is cut there rather than refused.
        let c_string = CString::new(text.into_owned()).unwrap_or_else(|error| {
            let end = error.nul_position();
            let mut bytes = error.into_vec();
            bytes.truncate(end);
            CString::new(bytes).expect("no NUL before the first NUL")
        });
        // The heap buffer does not move when the CString is moved into `kept`.
        let pointer = c_string.as_ptr();
        kept.push(c_string);
        pointer
    }
    unsafe fn to_value(self) -> Result<Value, &'static str> {
        if self.is_null() {
            return Err("is NULL (a String value must be a NUL-terminated string)");
        }
        // SAFETY: by the contract above, a non-NULL pointer is NUL-terminated.
        let text = unsafe { CStr::from_ptr(self) };
        match text.to_str() {
            Ok(text) => Ok(Value::String(text.to_owned().into())),
            Err(_) => Err("is not UTF-8 text"),
        }
    }
}

/// `fmi2Get*` of `T`, written once: the host's `nvr` value references and output slots.
///
/// # Safety
/// The module's contract; `vr` and `value` hold `nvr` elements (`value` may be uninitialised).
unsafe fn get_values<T: HostValue>(
    c: Fmi2Component,
    function: F,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `vr` holds `nvr` value references.
        let vr = unsafe { slice(vr, nvr) };
        // SAFETY: module contract: `value` holds `nvr` writable elements.
        let out = unsafe { out_slice(value, nvr) };
        let (Some(vr), Some(out)) = (vr, out) else {
            return Err(null_argument(function, "vr or value"));
        };
        let mut kept = Vec::new();
        let result = instance.get(function, T::TYPE, vr, |k, v| {
            out[k].write(T::from_value(v, &mut kept));
        });
        if T::TYPE == ValueType::String {
            // Also after a refusal: the slots written before it point into `kept`.
            instance.keep_returned_strings(kept);
        }
        result
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// `fmi2Set*` of `T`, written once (all or nothing: see `Instance::set`).
///
/// # Safety
/// The module's contract; `vr` and `value` hold `nvr` elements.
unsafe fn set_values<T: HostValue>(
    c: Fmi2Component,
    function: F,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `vr` holds `nvr` value references.
        let vr = unsafe { slice(vr, nvr) };
        // SAFETY: module contract: `value` holds `nvr` values.
        let values = unsafe { slice(value, nvr) };
        let (Some(vr), Some(values)) = (vr, values) else {
            return Err(null_argument(function, "vr or value"));
        };
        let mut converted = Vec::with_capacity(values.len());
        for (k, v) in values.iter().enumerate() {
            // SAFETY: module contract: a string is NULL or NUL-terminated.
            match unsafe { v.to_value() } {
                Ok(value) => converted.push(value),
                Err(what) => {
                    return refuse(format!(
                        "{}: refused, no value of this call is set: value[{k}] (value \
                         reference {}) {what}",
                        function.c_name(),
                        vr[k]
                    ));
                }
            }
        }
        instance.set(function, T::TYPE, vr, |k| converted[k].clone())
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// The eight `fmi2Get*`/`fmi2Set*` exports, each one call of [`get_values`] or [`set_values`].
macro_rules! get_set_exports {
    ($($get:ident / $set:ident: $c_type:ty as $host:ty, $get_fn:ident / $set_fn:ident;)*) => {$(
        /// # Safety
        /// See the module's contract; `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> Fmi2Status {
            // SAFETY: forwarded contract; `$host` has the layout of `$c_type`.
            unsafe { get_values::<$host>(c, F::$get_fn, vr, nvr, value.cast()) }
        }

        /// # Safety
        /// See the module's contract; `vr` and `value` hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $c_type,
        ) -> Fmi2Status {
            // SAFETY: forwarded contract; `$host` has the layout of `$c_type`.
            unsafe { set_values::<$host>(c, F::$set_fn, vr, nvr, value.cast()) }
        }
    )*};
}

get_set_exports! {
    fmi2GetReal / fmi2SetReal: Fmi2Real as Fmi2Real, GetReal / SetReal;
    fmi2GetInteger / fmi2SetInteger: Fmi2Integer as Fmi2Integer, GetInteger / SetInteger;
    fmi2GetBoolean / fmi2SetBoolean: Fmi2Boolean as HostBoolean, GetBoolean / SetBoolean;
    fmi2GetString / fmi2SetString: Fmi2String as Fmi2String, GetString / SetString;
}

/// Stores a copy of the instance in `*state`: a new FMU state if `*state` is NULL, else the one
/// `*state` points to is overwritten.
///
/// # Safety
/// See the module's contract; `state` points to an `fmi2FMUstate` (NULL or this FMU's).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `state` is NULL or points to an `fmi2FMUstate`.
        let Some(slot) = (unsafe { state.as_mut() }) else {
            return Err(null_argument(F::GetFmuState, "FMUstate"));
        };
        let copy = instance.fmu_state()?;
        // SAFETY: module contract: `*slot` is NULL or an FMU state of this FMU.
        Ok(unsafe { store_state(slot, copy) })
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetFmuState, body) }
}

/// Puts `copy` into `*slot`: a new allocation if NULL, else in place.
///
/// # Safety
/// `*slot` is NULL or an FMU state of this FMU.
unsafe fn store_state(slot: &mut Fmi2FmuState, copy: FmuState) -> Fmi2Status {
    // SAFETY: by the contract above, a non-NULL `*slot` is a live FMU state of this FMU.
    match unsafe { slot.cast::<FmuState>().as_mut() } {
        Some(existing) => *existing = copy,
        None => *slot = Box::into_raw(Box::new(copy)).cast(),
    }
    Fmi2Status::Ok
}

/// The FMU state behind `state`, if not NULL.
///
/// # Safety
/// `state` is NULL or an FMU state of this FMU, not freed.
unsafe fn state_ref<'a>(state: Fmi2FmuState) -> Option<&'a FmuState> {
    // SAFETY: by the contract above.
    unsafe { state.cast::<FmuState>().as_ref() }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    // SAFETY: module contract: `state` is NULL or an FMU state of this FMU, not freed.
    let state = unsafe { state_ref(state) };
    let body = |instance: &mut Instance| match state {
        Some(state) => instance.set_fmu_state(state),
        None => refuse("fmi2SetFMUstate: FMUstate is NULL"),
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::SetFmuState, body) }
}

/// Frees `*state` and sets it to NULL; NULL does nothing.
///
/// # Safety
/// See the module's contract; `state` is NULL or points to an `fmi2FMUstate`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    let body = |_: &mut Instance| {
        // SAFETY: module contract: `state` is NULL or points to an `fmi2FMUstate`.
        if let Some(slot) = unsafe { state.as_mut() }
            && !slot.is_null()
        {
            // SAFETY: a non-NULL `*slot` came from `Box::into_raw` in `store_state` and is not
            // freed (module contract); it is set to NULL at once.
            drop(unsafe { Box::from_raw(slot.cast::<FmuState>()) });
            *slot = std::ptr::null_mut();
        }
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::FreeFmuState, body) }
}

/// # Safety
/// See the module's contract; `size` points to a `size_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    let function = F::SerializedFmuStateSize;
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `state` is NULL or an FMU state of this FMU.
        let state = unsafe { state_ref(state) };
        // SAFETY: module contract: `size` is NULL or points to a writable `size_t`.
        let size = unsafe { out_slot(size) };
        let (Some(state), Some(size)) = (state, size) else {
            return Err(null_argument(function, "FMUstate or size"));
        };
        let blob = instance.serialize_fmu_state(function, state)?;
        size.write(blob.len());
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// # Safety
/// See the module's contract; `bytes` holds `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    let function = F::SerializeFmuState;
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `state` is NULL or an FMU state of this FMU.
        let state = unsafe { state_ref(state) };
        // SAFETY: module contract: `bytes` holds `size` writable bytes.
        let out = unsafe { out_slice(bytes.cast::<u8>(), size) };
        let (Some(state), Some(out)) = (state, out) else {
            return Err(null_argument(function, "FMUstate or serializedState"));
        };
        let blob = instance.serialize_fmu_state(function, state)?;
        if blob.len() > out.len() {
            return refuse(format!(
                "fmi2SerializeFMUstate: size {size} is smaller than the {} bytes needed \
                 (fmi2SerializedFMUstateSize)",
                blob.len()
            ));
        }
        for (slot, &byte) in out.iter_mut().zip(&blob) {
            slot.write(byte);
        }
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// Makes an FMU state from a blob; a truncated, corrupted, empty or foreign blob is an Error
/// and changes nothing.
///
/// # Safety
/// See the module's contract; `bytes` holds `size` bytes; `state` points to an
/// `fmi2FMUstate` (NULL or this FMU's).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    let function = F::DeSerializeFmuState;
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `bytes` holds `size` bytes.
        let blob = unsafe { slice(bytes.cast::<u8>(), size) };
        // SAFETY: module contract: `state` is NULL or points to an `fmi2FMUstate`.
        let slot = unsafe { state.as_mut() };
        let (Some(blob), Some(slot)) = (blob, slot) else {
            return Err(null_argument(function, "serializedState or FMUstate"));
        };
        let copy = instance.deserialize_fmu_state(blob)?;
        // SAFETY: module contract: `*slot` is NULL or an FMU state of this FMU.
        Ok(unsafe { store_state(slot, copy) })
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// Not supported (`providesDirectionalDerivative="false"`): logs and returns fmi2Error.
///
/// # Safety
/// See the module's contract; no array is read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _v_unknown_ref: *const Fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    let function = F::GetDirectionalDerivative;
    // SAFETY: module contract.
    unsafe { guard(c, function, |i| i.unsupported(function)) }
}

/// Derivatives of order 1 and 2 of continuous Real inputs for the next step
/// (`canInterpolateInputs="true"`).
///
/// # Safety
/// See the module's contract; `vr`, `order` and `value` hold `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    let function = F::SetRealInputDerivatives;
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `vr`, `order` and `value` hold `nvr` elements each.
        let vr = unsafe { slice(vr, nvr) };
        // SAFETY: as above.
        let orders = unsafe { slice(order, nvr) };
        // SAFETY: as above.
        let values = unsafe { slice(value, nvr) };
        let (Some(vr), Some(orders), Some(values)) = (vr, orders, values) else {
            return Err(null_argument(function, "vr, order or value"));
        };
        instance.set_real_input_derivatives(vr, orders, values)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, function, body) }
}

/// Not supported (`maxOutputDerivativeOrder="0"`): logs and returns fmi2Error.
///
/// # Safety
/// See the module's contract; no array is read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    let function = F::GetRealOutputDerivatives;
    // SAFETY: module contract.
    unsafe { guard(c, function, |i| i.unsupported(function)) }
}

/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe {
        guard(c, F::DoStep, |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// Not supported (doStep is synchronous): logs and returns fmi2Error.
///
/// # Safety
/// See the module's contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    // SAFETY: module contract.
    unsafe { guard(c, F::CancelStep, Instance::cancel_step) }
}

/// # Safety
/// See the module's contract; `value` points to an `fmi2Status`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `value` is NULL or points to one writable element.
        let Some(out) = (unsafe { out_slot(value) }) else {
            return Err(null_argument(F::GetStatus, "value"));
        };
        out.write(instance.get_status(kind)?);
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetStatus, body) }
}

/// `fmi2LastSuccessfulTime`: the time of the last successful step.
///
/// # Safety
/// See the module's contract; `value` points to an `fmi2Real`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `value` is NULL or points to one writable element.
        let Some(out) = (unsafe { out_slot(value) }) else {
            return Err(null_argument(F::GetRealStatus, "value"));
        };
        out.write(instance.get_real_status(kind)?);
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetRealStatus, body) }
}

/// No integer status exists: logs and returns fmi2Error.
///
/// # Safety
/// See the module's contract; `value` points to an `fmi2Integer`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `value` is NULL or points to one writable element.
        let Some(out) = (unsafe { out_slot(value) }) else {
            return Err(null_argument(F::GetIntegerStatus, "value"));
        };
        out.write(instance.get_integer_status(kind)?);
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetIntegerStatus, body) }
}

/// `fmi2Terminated`: true after a diverged step (the simulation must end).
///
/// # Safety
/// See the module's contract; `value` points to an `fmi2Boolean`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        // SAFETY: module contract: `value` is NULL or points to one writable element.
        let Some(out) = (unsafe { out_slot(value) }) else {
            return Err(null_argument(F::GetBooleanStatus, "value"));
        };
        let terminated = instance.get_boolean_status(kind)?;
        out.write(if terminated { FMI2_TRUE } else { FMI2_FALSE });
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetBooleanStatus, body) }
}

/// `fmi2PendingStatus` never applies (no asynchronous step): logs and returns fmi2Error.
///
/// # Safety
/// See the module's contract; `value` is not written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    let body = |instance: &mut Instance| {
        instance.get_string_status(kind)?;
        Ok(Fmi2Status::Ok)
    };
    // SAFETY: `c` is NULL or a live instance (module contract).
    unsafe { guard(c, F::GetStringStatus, body) }
}

/// Each export has exactly the function type that include/fmi2_interface.h declares for it
/// (generated into `types`): a signature that drifts from the header does not compile.
mod signatures {
    use super::*;
    use crate::fmi2::types as t;
    const _: t::fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
    const _: t::fmi2GetVersionTYPE = fmi2GetVersion;
    const _: t::fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
    const _: t::fmi2InstantiateTYPE = fmi2Instantiate;
    const _: t::fmi2FreeInstanceTYPE = fmi2FreeInstance;
    const _: t::fmi2SetupExperimentTYPE = fmi2SetupExperiment;
    const _: t::fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
    const _: t::fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
    const _: t::fmi2TerminateTYPE = fmi2Terminate;
    const _: t::fmi2ResetTYPE = fmi2Reset;
    const _: t::fmi2GetRealTYPE = fmi2GetReal;
    const _: t::fmi2GetIntegerTYPE = fmi2GetInteger;
    const _: t::fmi2GetBooleanTYPE = fmi2GetBoolean;
    const _: t::fmi2GetStringTYPE = fmi2GetString;
    const _: t::fmi2SetRealTYPE = fmi2SetReal;
    const _: t::fmi2SetIntegerTYPE = fmi2SetInteger;
    const _: t::fmi2SetBooleanTYPE = fmi2SetBoolean;
    const _: t::fmi2SetStringTYPE = fmi2SetString;
    const _: t::fmi2GetFMUstateTYPE = fmi2GetFMUstate;
    const _: t::fmi2SetFMUstateTYPE = fmi2SetFMUstate;
    const _: t::fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
    const _: t::fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
    const _: t::fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
    const _: t::fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
    const _: t::fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
    const _: t::fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
    const _: t::fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
    const _: t::fmi2DoStepTYPE = fmi2DoStep;
    const _: t::fmi2CancelStepTYPE = fmi2CancelStep;
    const _: t::fmi2GetStatusTYPE = fmi2GetStatus;
    const _: t::fmi2GetRealStatusTYPE = fmi2GetRealStatus;
    const _: t::fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
    const _: t::fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
    const _: t::fmi2GetStringStatusTYPE = fmi2GetStringStatus;
}
