//! Reads `modelDescription/modelDescription.xml` (the interface contract) and generates
//! `$OUT_DIR/interface.rs`: the GUID, the model identifier, one `Variable` variant per declared
//! variable and the value-reference table, the items of every enumeration type and the log
//! categories, so the XML and the binary cannot drift.
//!
//! The build fails with a message naming the variable on: a duplicate value reference, a
//! duplicate or unmappable name, a variable type other than Real/Integer/Boolean/String, an
//! unknown causality or variability, or a start value that does not parse.

use std::collections::{BTreeMap, HashSet};
use std::fmt::Write as _;
use std::path::Path;

use model_description::guid;

const XML_PATH: &str = "modelDescription/modelDescription.xml";

/// What the XML declares besides the variables.
#[derive(Default)]
struct Declarations {
    /// `<SimpleType name=..><Enumeration><Item name=.. value=../>`: (type, item, value).
    enumeration_items: Vec<(String, String, i32)>,
    /// `<LogCategories><Category name=../>`, in order.
    log_categories: Vec<String>,
    /// Inputs with their declared `min`, `max` and unit: (name, min, max, unit).
    input_limits: Vec<(String, f64, f64, String)>,
}

/// One `<ScalarVariable>` as read from the XML.
struct Declared {
    /// 1-based position in `<ModelVariables>` (what `<Unknown index>` refers to).
    index: usize,
    name: String,
    value_reference: u32,
    causality: String,
    variability: String,
    value_type: String,
    start: Option<String>,
}

fn main() {
    println!("cargo::rerun-if-changed={XML_PATH}");
    println!("cargo::rerun-if-changed=build.rs");
    let text = std::fs::read_to_string(XML_PATH)
        .unwrap_or_else(|e| fail(&format!("cannot read {XML_PATH}: {e}")));
    let (model, variables, declarations) = parse(&text);
    let bindings = parameter_code::bindings(&model);
    let mut code = generate(&model.guid, &model.model_identifier, &variables, &bindings);
    generate_declarations(&mut code, &declarations);
    check_guid(&text, &model.guid);
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo");
    let write = |file: &str, code: String| {
        let out = Path::new(&out_dir).join(file);
        std::fs::write(&out, code).unwrap_or_else(|e| fail(&format!("cannot write {out:?}: {e}")));
    };
    write("interface.rs", code);
    write("parameters.rs", parameter_code::model_side(&model));
    write("parameter_bindings.rs", parameter_code::fmi_side(&model));

    println!("cargo::rerun-if-changed={HEADER_PATH}");
    let header = std::fs::read_to_string(HEADER_PATH)
        .unwrap_or_else(|e| fail(&format!("cannot read {HEADER_PATH}: {e}")));
    let code =
        c_declarations::generate(&header).unwrap_or_else(|e| fail(&format!("{HEADER_PATH}: {e}")));
    write("fmi2_types.rs", code);

    build_logger_shim(Path::new(&out_dir));
}

/// The C-variadic logger of the Rust test drivers (tests/c/logger_shim.c; Rust cannot define a
/// C-variadic function on stable), compiled here so that `cargo test` needs no `make shim`
/// first: `$OUT_DIR/liblogger_shim.so`, named to the tests by `AXLEBOXBEARING_LOGGER_SHIM`
/// (tests/common/shim.rs). Only for a Linux target built on Linux (the tests run on the build
/// machine); without a C compiler the tests say what to install, the library builds anyway.
fn build_logger_shim(out_dir: &Path) {
    const SOURCE: &str = "tests/c/logger_shim.c";
    println!("cargo::rerun-if-changed={SOURCE}");
    let linux = |var: &str| std::env::var(var).is_ok_and(|v| v.contains("linux"));
    if !(linux("CARGO_CFG_TARGET_OS") && linux("HOST")) {
        return;
    }
    let shim = out_dir.join("liblogger_shim.so");
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let built = std::process::Command::new(&compiler)
        .args([
            "-std=c99", "-Wall", "-Wextra", "-Werror", "-O1", "-shared", "-fPIC", "-o",
        ])
        .arg(&shim)
        .arg(SOURCE)
        .status();
    match built {
        Ok(status) if status.success() => {
            println!(
                "cargo::rustc-env=AXLEBOXBEARING_LOGGER_SHIM={}",
                shim.display()
            );
        }
        other => println!(
            "cargo::warning={compiler} could not build {SOURCE} ({other:?}): the Rust tests need \
             a C compiler for their logger shim"
        ),
    }
}

/// The C declarations of the interface, read by [`c_declarations::generate`].
const HEADER_PATH: &str = "include/fmi2_interface.h";

/// A stale GUID fails the build: the guid attribute must be the one `model_description::guid`
/// derives from the rest of the file, so that no binary is built with a GUID its XML does not
/// carry after an edit. `cargo run -p model-description --bin guid -- update
/// modelDescription/modelDescription.xml` mends it.
fn check_guid(text: &str, guid: &str) {
    let expected = guid::derived(text).unwrap_or_else(|e| fail(&e));
    if guid != expected {
        fail(&format!(
            "the guid {guid} is stale: the file's content gives {expected}. Run \
             `cargo run -p model-description --bin guid -- update {XML_PATH}`"
        ));
    }
}

/// Rust declarations generated from include/fmi2_interface.h: the platform type aliases and the
/// function-pointer type of each `fmi2…TYPE`.
mod c_declarations {
    /// The Rust name of a C type name: `fmi2FMUstate` → `Fmi2FmuState`, `size_t` → `usize`.
    fn rust_name(c: &str) -> Result<String, String> {
        Ok(match c {
            "void" => "c_void".into(),
            "char" => "c_char".into(),
            "int" => "c_int".into(),
            "unsigned int" => "c_uint".into(),
            "double" => "f64".into(),
            "size_t" => "usize".into(),
            "fmi2FMUstate" => "Fmi2FmuState".into(),
            name if name.starts_with("fmi2") => format!("Fmi2{}", &name[4..]),
            other => return Err(format!("unknown C type {other:?}")),
        })
    }

    /// The Rust type of a C type as written in the header (`const fmi2Real*`, `size_t`, …).
    fn rust_type(c: &str) -> Result<String, String> {
        let c = c.trim();
        let (is_const, rest) = match c.strip_prefix("const ") {
            Some(rest) => (true, rest.trim()),
            None => (false, c),
        };
        if let Some(base) = rest.strip_suffix('*') {
            let mutability = if is_const { "const" } else { "mut" };
            return Ok(format!("*{mutability} {}", rust_name(base.trim())?));
        }
        if rest == "void" {
            return Ok("()".into());
        }
        // `const` on a parameter passed by value does not change the type.
        rust_name(rest)
    }

    pub fn generate(header: &str) -> Result<String, String> {
        let mut code =
            String::from("// Generated by build.rs from include/fmi2_interface.h; do not edit.\n");
        let mut functions = 0;
        let mut instance_functions: Vec<String> = Vec::new();
        // Member names of the one structure, fmi2CallbackFunctions, in order.
        let mut members: Option<Vec<String>> = None;
        for line in header.lines().map(str::trim) {
            if line == "typedef struct {" {
                members = Some(Vec::new());
                continue;
            }
            if let Some(list) = members.as_mut() {
                if let Some(name) = line.strip_prefix('}') {
                    if name.trim() != "fmi2CallbackFunctions;" {
                        return Err(format!("unexpected structure {line:?}"));
                    }
                    let quoted: Vec<String> = list.iter().map(|m| format!("{m:?}")).collect();
                    code.push_str(&format!(
                        "pub const CALLBACK_FUNCTIONS_MEMBERS: [&str; {}] = [{}];\n",
                        list.len(),
                        quoted.join(", ")
                    ));
                    members = None;
                } else {
                    let member = line
                        .strip_suffix(';')
                        .and_then(|l| l.rsplit(' ').next())
                        .ok_or(format!("bad structure member {line:?}"))?;
                    list.push(member.to_string());
                }
                continue;
            }
            let Some(declaration) = line
                .strip_prefix("typedef ")
                .and_then(|l| l.strip_suffix(';'))
            else {
                continue;
            };
            if let Some(open) = declaration.find("TYPE(") {
                // `typedef RET NAMETYPE(ARGS);`
                let head = &declaration[..open];
                let split = head
                    .rfind(' ')
                    .ok_or(format!("bad function type {line:?}"))?;
                let (ret, name) = (&head[..split], format!("{}TYPE", &head[split + 1..]));
                let args = declaration[open + 5..]
                    .strip_suffix(')')
                    .ok_or(format!("bad function type {line:?}"))?;
                let args: Vec<String> = if args.trim() == "void" {
                    Vec::new()
                } else {
                    args.split(',').map(rust_type).collect::<Result<_, _>>()?
                };
                let ret = match rust_type(ret)? {
                    unit if unit == "()" => String::new(),
                    other => format!(" -> {other}"),
                };
                code.push_str(&format!(
                    "pub type {name} = unsafe extern \"C\" fn({}){ret};\n",
                    args.join(", ")
                ));
                functions += 1;
                // The functions called on an instance (the lifecycle table's rows); freeing is
                // allowed in every state.
                let c_name = &head[split + 1..];
                if args.first().is_some_and(|a| a == "Fmi2Component")
                    && c_name != "fmi2FreeInstance"
                {
                    instance_functions.push(c_name.to_string());
                }
            } else if let Some(body) = declaration
                .strip_prefix("enum {")
                .and_then(|rest| rest.split_once('}'))
            {
                // `typedef enum { a, b, c } name;`: the values 0, 1, 2, … as C gives them.
                for (value, item) in body.0.split(',').map(str::trim).enumerate() {
                    if item.is_empty() || item.contains('=') {
                        return Err(format!("enumeration items must be plain names: {line:?}"));
                    }
                    code.push_str(&format!("pub const {item}: c_int = {value};\n"));
                }
            } else if !declaration.contains('(') && !declaration.contains('{') {
                // `typedef C-TYPE NAME;`: a platform type.
                let split = declaration
                    .rfind(' ')
                    .ok_or(format!("bad typedef {line:?}"))?;
                let (c_type, name) = (&declaration[..split], &declaration[split + 1..]);
                code.push_str(&format!(
                    "pub type {} = {};\n",
                    rust_name(name)?,
                    rust_type(c_type)?
                ));
            }
        }
        if functions != 34 {
            return Err(format!(
                "{functions} function types, expected the 34 of FMI 2.0 CS+ME common"
            ));
        }
        // `fmi2GetFMUstate` → `GetFmuState`: the Rust name of each, and the enum of them.
        let variants: Vec<String> = instance_functions
            .iter()
            .map(|c| c["fmi2".len()..].replace("FMUstate", "FmuState"))
            .collect();
        code.push_str(&format!(
            "/// The exported functions called on an instance (all but fmi2FreeInstance, which is \
             allowed in every state), in the header's order.\n\
             #[derive(Clone, Copy, Debug, PartialEq, Eq)]\n\
             pub enum Function {{ {} }}\n\
             impl Function {{\n\
             /// Every function, in the header's order.\n\
             pub const ALL: [Function; {}] = [{}];\n\
             /// The C name, for log messages.\n\
             pub fn c_name(self) -> &'static str {{ match self {{ {} }} }}\n}}\n",
            variants.join(", "),
            variants.len(),
            variants
                .iter()
                .map(|v| format!("Function::{v}"))
                .collect::<Vec<_>>()
                .join(", "),
            variants
                .iter()
                .zip(&instance_functions)
                .map(|(v, c)| format!("Function::{v} => {c:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        Ok(code)
    }
}

fn fail(message: &str) -> ! {
    eprintln!("error: {XML_PATH}: {message}");
    panic!("{XML_PATH}: {message}");
}

/// The variables and declarations build.rs needs, from the one parser of the XML
/// (fmu-packaging/src/model_description.rs).
fn parse(
    text: &str,
) -> (
    model_description::ModelDescription,
    Vec<Declared>,
    Declarations,
) {
    let model = model_description::parse(text).unwrap_or_else(|e| fail(&e));
    let mut variables = Vec::with_capacity(model.variables.len());
    for (position, v) in model.variables.iter().enumerate() {
        let value_reference = v.value_reference.parse().unwrap_or_else(|_| {
            fail(&format!(
                "variable {}: missing or bad valueReference {:?}",
                v.name, v.value_reference
            ))
        });
        // FMI 2.0: enumerations are read and written with fmi2Get/SetInteger.
        let value_type = match v.type_name.as_str() {
            "Real" | "Integer" | "Boolean" | "String" => v.type_name.clone(),
            "Enumeration" => "Integer".to_owned(),
            "" => fail(&format!("variable {} has no type element", v.name)),
            other => fail(&format!(
                "variable {} has type {other}: only Real, Integer, Boolean, String and \
                 Enumeration are supported",
                v.name
            )),
        };
        variables.push(Declared {
            index: position + 1,
            name: v.name.clone(),
            value_reference,
            causality: v.causality.clone(),
            variability: v.variability.clone(),
            value_type,
            // A String's start may be the empty string (`start=""`): a start value all the same.
            start: (!v.start.is_empty() || (v.type_name == "String" && v.causality == "parameter"))
                .then(|| v.start.clone()),
        });
    }
    let enumeration_items = model
        .enumeration_items
        .iter()
        .map(|item| {
            let value = item.value.parse().unwrap_or_else(|_| {
                fail(&format!(
                    "item {}.{}: bad value {:?}",
                    item.type_name, item.name, item.value
                ))
            });
            (item.type_name.clone(), item.name.clone(), value)
        })
        .collect();
    let input_limits = model
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| {
            let bound = |text: &str, which: &str| {
                text.parse().unwrap_or_else(|_| {
                    fail(&format!(
                        "input {}: missing or bad {which} {text:?}",
                        v.name
                    ))
                })
            };
            (
                v.name.clone(),
                bound(&v.min, "min"),
                bound(&v.max, "max"),
                v.unit.clone(),
            )
        })
        .collect();
    let declarations = Declarations {
        input_limits,
        enumeration_items,
        log_categories: model
            .log_categories
            .iter()
            .map(|(name, _)| name.clone())
            .collect(),
    };
    if model.guid.is_empty() {
        fail("no guid attribute");
    }
    (model, variables, declarations)
}

/// The enumeration items and the log categories: `ENUMERATION_ITEMS`, `LOG_CATEGORIES`.
fn generate_declarations(code: &mut String, declarations: &Declarations) {
    writeln!(
        code,
        "/// Items of the enumeration types of `<TypeDefinitions>`: (type, item, value)."
    )
    .unwrap();
    writeln!(
        code,
        "pub const ENUMERATION_ITEMS: &[(&str, &str, i32)] = &["
    )
    .unwrap();
    for (type_name, item, value) in &declarations.enumeration_items {
        writeln!(code, "    ({type_name:?}, {item:?}, {value}),").unwrap();
    }
    writeln!(code, "];").unwrap();
    if declarations.log_categories.is_empty() {
        fail("no LogCategories declared");
    }
    writeln!(code, "/// Every input with its declared range and unit.").unwrap();
    writeln!(code, "pub const INPUT_LIMITS: &[InputLimit] = &[").unwrap();
    for (name, min, max, unit) in &declarations.input_limits {
        writeln!(
            code,
            "    InputLimit {{ name: {name:?}, min: {min:?}, max: {max:?}, unit: {unit:?} }},"
        )
        .unwrap();
    }
    writeln!(code, "];").unwrap();
    writeln!(code, "/// The categories of `<LogCategories>`, in order.").unwrap();
    writeln!(code, "pub const LOG_CATEGORIES: &[&std::ffi::CStr] = &[").unwrap();
    for name in &declarations.log_categories {
        writeln!(code, "    c{name:?},").unwrap();
    }
    writeln!(code, "];").unwrap();
}

/// `outerRing.acceleration.z` → `OuterRingAccelerationZ`.
fn camel_case(name: &str) -> String {
    let mut out = String::new();
    for part in name.split('.') {
        let mut chars = part.chars();
        if let Some(first) = chars.next() {
            out.extend(first.to_uppercase());
            out.push_str(chars.as_str());
        }
    }
    if out.is_empty() || !out.chars().all(|c| c.is_ascii_alphanumeric()) {
        fail(&format!(
            "variable name {name:?} does not map to a Rust identifier"
        ));
    }
    out
}

/// `roller[3].innerLoad` → (`RollerInnerLoad`, 3); a scalar name → (`CamelCase`, none).
fn variant(name: &str) -> (String, Option<usize>) {
    if let Some(open) = name.find('[') {
        let close = name[open..]
            .find(']')
            .map(|c| open + c)
            .unwrap_or_else(|| fail(&format!("variable {name}: unbalanced [")));
        let index: usize = name[open + 1..close]
            .parse()
            .unwrap_or_else(|_| fail(&format!("variable {name}: array index is not a number")));
        if index == 0 {
            fail(&format!("variable {name}: array indices are 1-based"));
        }
        let rest = &name[close + 1..];
        let joined = format!("{}{}", &name[..open], rest);
        (camel_case(&joined), Some(index))
    } else {
        (camel_case(name), None)
    }
}

fn start_literal(declared: &Declared) -> String {
    let Some(start) = &declared.start else {
        return "None".into();
    };
    let bad = || -> ! { fail(&format!("variable {}: bad start {start:?}", declared.name)) };
    match declared.value_type.as_str() {
        "Real" => {
            let value: f64 = start.parse().unwrap_or_else(|_| bad());
            format!("Some(Value::Real({value:?}))")
        }
        "Integer" => {
            let value: i32 = start.parse().unwrap_or_else(|_| bad());
            format!("Some(Value::Integer({value}))")
        }
        "Boolean" => match start.as_str() {
            "true" | "1" => "Some(Value::Boolean(true))".into(),
            "false" | "0" => "Some(Value::Boolean(false))".into(),
            _ => bad(),
        },
        _ => format!("Some(Value::String(std::borrow::Cow::Borrowed({start:?})))"),
    }
}

fn enum_literal(kind: &str, value: &str, allowed: &[&str], name: &str) -> String {
    if !allowed.contains(&value) {
        fail(&format!("variable {name}: unknown {kind} {value:?}"));
    }
    camel_case(value)
}

fn generate(
    guid: &str,
    model_identifier: &str,
    variables: &[Declared],
    bindings: &[(String, parameter_code::Binding)],
) -> String {
    // A parameter is `Variable::Parameter(Parameter::X)` (its Integer twin
    // `Variable::IntegerTwin(Parameter::X)`): the model's name of the field it is stored in.
    let parameter_variant = |name: &str| {
        bindings
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, b)| match b {
                parameter_code::Binding::Field(v) => format!("Variable::Parameter(Parameter::{v})"),
                parameter_code::Binding::Twin(v) => {
                    format!("Variable::IntegerTwin(Parameter::{v})")
                }
            })
    };
    let mut seen_references = BTreeMap::new();
    let mut seen_names = HashSet::new();
    for v in variables {
        if let Some(other) = seen_references.insert(v.value_reference, &v.name) {
            fail(&format!(
                "duplicate valueReference {}: {other} and {}",
                v.value_reference, v.name
            ));
        }
        if !seen_names.insert(&v.name) {
            fail(&format!("duplicate variable name {}", v.name));
        }
    }

    let mut code = String::new();
    writeln!(
        code,
        "// Generated by build.rs from {XML_PATH}. Do not edit."
    )
    .unwrap();
    writeln!(
        code,
        "/// The GUID of the model description (also in the XML)."
    )
    .unwrap();
    writeln!(code, "pub const GUID: &str = {guid:?};").unwrap();
    writeln!(
        code,
        "/// The CoSimulation modelIdentifier (the library's base name)."
    )
    .unwrap();
    writeln!(
        code,
        "pub const MODEL_IDENTIFIER: &str = {model_identifier:?};"
    )
    .unwrap();

    // The enum: one variant per scalar, one per array field (carrying the 1-based index).
    let mut variants: Vec<(String, bool)> = Vec::new();
    for v in variables
        .iter()
        .filter(|v| parameter_variant(&v.name).is_none())
    {
        let (name, index) = variant(&v.name);
        match variants.iter().find(|(n, _)| *n == name) {
            Some((_, array)) if *array && index.is_some() => {}
            Some(_) => fail(&format!(
                "variable {} collides with another Rust variant {name}",
                v.name
            )),
            None => variants.push((name, index.is_some())),
        }
    }
    writeln!(
        code,
        "/// Every declared variable; array elements carry their 1-based index."
    )
    .unwrap();
    writeln!(code, "#[derive(Clone, Copy, Debug, PartialEq, Eq)]").unwrap();
    writeln!(code, "pub enum Variable {{").unwrap();
    writeln!(
        code,
        "    /// A parameter, by the model's name of the field it is stored in."
    )
    .unwrap();
    writeln!(code, "    Parameter(Parameter),").unwrap();
    writeln!(
        code,
        "    /// The Integer twin of an Enumeration parameter (`…AsInteger`): the same field."
    )
    .unwrap();
    writeln!(code, "    IntegerTwin(Parameter),").unwrap();
    for (name, array) in &variants {
        if *array {
            writeln!(code, "    {name}(usize),").unwrap();
        } else {
            writeln!(code, "    {name},").unwrap();
        }
    }
    writeln!(code, "}}").unwrap();

    // The table, sorted by value reference for binary search.
    let mut sorted: Vec<&Declared> = variables.iter().collect();
    sorted.sort_by_key(|v| v.value_reference);
    writeln!(code, "/// All variables, sorted by value reference.").unwrap();
    // Start values are the XML's digits (e.g. pi/2 written out), not named constants.
    writeln!(code, "#[allow(clippy::approx_constant)]").unwrap();
    writeln!(code, "pub static VARIABLES: &[VariableInfo] = &[").unwrap();
    for v in sorted {
        let (variant_name, index) = variant(&v.name);
        let variable = match (parameter_variant(&v.name), index) {
            (Some(parameter), _) => parameter,
            (None, Some(k)) => format!("Variable::{variant_name}({k})"),
            (None, None) => format!("Variable::{variant_name}"),
        };
        let causality = enum_literal(
            "causality",
            &v.causality,
            &[
                "parameter",
                "calculatedParameter",
                "input",
                "output",
                "local",
                "independent",
            ],
            &v.name,
        );
        let variability = enum_literal(
            "variability",
            &v.variability,
            &["constant", "fixed", "tunable", "discrete", "continuous"],
            &v.name,
        );
        writeln!(
            code,
            "    VariableInfo {{ name: {:?}, value_reference: {}, index: {}, value_type: ValueType::{}, \
             causality: Causality::{causality}, variability: Variability::{variability}, \
             start: {}, variable: {variable} }},",
            v.name,
            v.value_reference,
            v.index,
            v.value_type,
            start_literal(v),
        )
        .unwrap();
    }
    writeln!(code, "];").unwrap();
    code
}

/// The parameters as the XML declares them, generated on both sides of the interface:
/// `$OUT_DIR/parameters.rs` for the model (the storage `Parameters` with the start values as its
/// `Default`, the names `Parameter` with their descriptions and declared bounds, the Rust enums
/// of the Enumeration types) and `$OUT_DIR/parameter_bindings.rs` for the FMI layer (the get and
/// set arm of each parameter). Written by hand stay only the cross-field rules and the physics.
///
/// A parameter's Rust field is its FMI name in snake case (`outerRaceDefect.angularPosition` →
/// `outer_race_defect_angular_position`), its type follows its FMI type (Real → `f64`, Boolean →
/// `bool`, Enumeration → the enum generated from its `declaredType`, Integer → `i32`, String →
/// an owned `String`, whose start may be empty), and the
/// fields come in the XML's order: that order is the FMU state's, so a new parameter goes after
/// the last one. This project's annotation, `<Annotations><Tool name="AxleBoxBearing"><Field
/// .../></Tool></Annotations>`, says what the FMI attributes cannot:
/// - `type="usize"` (a count or a 1-based number: a negative value is refused when set) or
///   `type="u32"` (the bit pattern of the Integer) for an Integer;
/// - `sameAs="track.source"`: an Integer twin of an Enumeration parameter, stored in its field;
/// - `minExclusive="true"`, `maxExclusive="true"`: the declared bound itself is refused;
/// - `hint="..."`: words added to a refusal of a value outside the bounds.
mod parameter_code {
    use std::fmt::Write as _;

    use model_description::ModelDescription;

    use super::{camel_case, fail};

    /// `outerRaceDefect.angularPosition` → `outer_race_defect_angular_position`.
    pub fn snake_case(name: &str) -> String {
        let mut out = String::new();
        for part in name.split('.') {
            if !out.is_empty() {
                out.push('_');
            }
            for c in part.chars() {
                if c.is_ascii_uppercase() {
                    out.push('_');
                    out.push(c.to_ascii_lowercase());
                } else {
                    out.push(c);
                }
            }
        }
        out
    }

    enum Kind {
        Real,
        Boolean,
        /// `i32`, `usize` or `u32`.
        Integer(&'static str),
        /// The generated enum of this name.
        Enumeration(String),
        /// An owned `String` (FMI String).
        String,
    }

    struct Field {
        fmi_name: String,
        field: String,
        variant: String,
        kind: Kind,
        start: String,
        unit: String,
        description: String,
        min: String,
        max: String,
        min_exclusive: bool,
        max_exclusive: bool,
        hint: String,
    }

    /// A parameter variable: stored in its own field, or an Integer twin of one.
    pub enum Binding {
        Field(String),
        Twin(String),
    }

    fn flag(
        annotation: &std::collections::BTreeMap<String, String>,
        key: &str,
        name: &str,
    ) -> bool {
        match annotation.get(key).map(String::as_str) {
            None | Some("false") => false,
            Some("true") => true,
            Some(other) => fail(&format!(
                "parameter {name}: {key}={other:?}, expected true or false"
            )),
        }
    }

    /// The Rust variant of `Parameter` each parameter variable binds to, by FMI name.
    pub fn bindings(model: &ModelDescription) -> Vec<(String, Binding)> {
        model
            .variables
            .iter()
            .filter(|v| v.causality == "parameter")
            .map(|v| {
                let binding = match v.annotation.get("sameAs") {
                    Some(target) => Binding::Twin(camel_case(target)),
                    None => Binding::Field(camel_case(&v.name)),
                };
                (v.name.clone(), binding)
            })
            .collect()
    }

    fn fields(model: &ModelDescription) -> Vec<Field> {
        let mut fields: Vec<Field> = Vec::new();
        for v in model
            .variables
            .iter()
            .filter(|v| v.causality == "parameter")
        {
            let known = ["type", "sameAs", "minExclusive", "maxExclusive", "hint"];
            if let Some(key) = v.annotation.keys().find(|k| !known.contains(&k.as_str())) {
                fail(&format!(
                    "parameter {}: unknown annotation attribute {key:?}",
                    v.name
                ));
            }
            if let Some(target) = v.annotation.get("sameAs") {
                let ok = v.type_name == "Integer"
                    && model.variables.iter().any(|t| {
                        &t.name == target
                            && t.causality == "parameter"
                            && t.type_name == "Enumeration"
                    });
                if !ok {
                    fail(&format!(
                        "parameter {}: sameAs={target:?} must name an Enumeration parameter, and \
                         {} must be an Integer",
                        v.name, v.name
                    ));
                }
                continue;
            }
            let integer_type = v.annotation.get("type").map(String::as_str);
            let kind = match (v.type_name.as_str(), integer_type) {
                ("Real", None) => Kind::Real,
                ("Boolean", None) => Kind::Boolean,
                ("Integer", None | Some("i32")) => Kind::Integer("i32"),
                ("Integer", Some("usize")) => Kind::Integer("usize"),
                ("Integer", Some("u32")) => Kind::Integer("u32"),
                ("Enumeration", None) => Kind::Enumeration(v.declared_type.clone()),
                ("String", None) => Kind::String,
                (t, Some(r)) => fail(&format!(
                    "parameter {}: type={r:?} is not a Rust type for an FMI {t} (Integer takes \
                     i32, usize or u32)",
                    v.name
                )),
                (t, None) => fail(&format!("parameter {}: type {t} is not supported", v.name)),
            };
            // A String's start may be empty (the XML's `start=""`).
            if v.start.is_empty() && !matches!(kind, Kind::String) {
                fail(&format!("parameter {} has no start value", v.name));
            }
            for (bound, text) in [("min", &v.min), ("max", &v.max)] {
                if !text.is_empty() && text.parse::<f64>().is_err() {
                    fail(&format!("parameter {}: bad {bound} {text:?}", v.name));
                }
            }
            fields.push(Field {
                fmi_name: v.name.clone(),
                field: snake_case(&v.name),
                variant: camel_case(&v.name),
                kind,
                start: v.start.clone(),
                unit: v.unit.clone(),
                description: v.description.clone(),
                min: v.min.clone(),
                max: v.max.clone(),
                min_exclusive: flag(&v.annotation, "minExclusive", &v.name),
                max_exclusive: flag(&v.annotation, "maxExclusive", &v.name),
                hint: v.annotation.get("hint").cloned().unwrap_or_default(),
            });
        }
        fields
    }

    fn rust_type(kind: &Kind) -> String {
        match kind {
            Kind::Real => "f64".into(),
            Kind::Boolean => "bool".into(),
            Kind::Integer(t) => (*t).into(),
            Kind::Enumeration(name) => name.clone(),
            Kind::String => "String".into(),
        }
    }

    /// The start value as a Rust expression of the field's type.
    fn start(field: &Field, model: &ModelDescription) -> String {
        let bad = || -> ! {
            fail(&format!(
                "parameter {}: start {:?} is not a value of its type",
                field.fmi_name, field.start
            ))
        };
        match &field.kind {
            Kind::Real => format!("{:?}", field.start.parse::<f64>().unwrap_or_else(|_| bad())),
            Kind::Boolean => match field.start.as_str() {
                "true" | "1" => "true".into(),
                "false" | "0" => "false".into(),
                _ => bad(),
            },
            Kind::Integer("usize") => {
                format!("{}", field.start.parse::<usize>().unwrap_or_else(|_| bad()))
            }
            Kind::Integer("u32") => {
                format!("{}", field.start.parse::<u32>().unwrap_or_else(|_| bad()))
            }
            Kind::Integer(_) => format!("{}", field.start.parse::<i32>().unwrap_or_else(|_| bad())),
            Kind::Enumeration(type_name) => {
                let item = model
                    .enumeration_items
                    .iter()
                    .find(|item| &item.type_name == type_name && item.value == field.start)
                    .unwrap_or_else(|| bad());
                format!("{type_name}::{}", camel_case(&item.name))
            }
            Kind::String if field.start.is_empty() => "String::new()".into(),
            Kind::String => format!("String::from({:?})", field.start),
        }
    }

    fn doc(code: &mut String, indent: &str, text: &str) {
        for line in text.lines() {
            writeln!(code, "{indent}/// {line}").unwrap();
        }
    }

    /// `$OUT_DIR/parameters.rs`, included by src/model/declared.rs.
    pub fn model_side(model: &ModelDescription) -> String {
        let fields = fields(model);
        let mut code = String::from(
            "// Generated by build.rs from modelDescription/modelDescription.xml. Do not edit.\n",
        );
        // The enumeration types used by parameters.
        let mut enums: Vec<&str> = Vec::new();
        for f in &fields {
            if let Kind::Enumeration(name) = &f.kind
                && !enums.contains(&name.as_str())
            {
                enums.push(name);
            }
        }
        for name in &enums {
            let items: Vec<_> = model
                .enumeration_items
                .iter()
                .filter(|item| item.type_name == *name)
                .collect();
            if items.is_empty() {
                fail(&format!("enumeration type {name} has no items"));
            }
            writeln!(
                code,
                "/// The FMI enumeration `{name}`; the discriminants are its item values. The \
                 variants come in the XML's order (the FMU state stores their position)."
            )
            .unwrap();
            writeln!(
                code,
                "#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]"
            )
            .unwrap();
            writeln!(code, "pub enum {name} {{").unwrap();
            for item in &items {
                let value: i32 = item.value.parse().unwrap_or_else(|_| {
                    fail(&format!(
                        "item {name}.{}: bad value {:?}",
                        item.name, item.value
                    ))
                });
                doc(
                    &mut code,
                    "    ",
                    &format!("`{}`: {}", item.name, item.description),
                );
                writeln!(code, "    {} = {value},", camel_case(&item.name)).unwrap();
            }
            writeln!(code, "}}").unwrap();
            writeln!(code, "impl {name} {{").unwrap();
            writeln!(
                code,
                "    /// The item of an FMI integer value, if one is declared."
            )
            .unwrap();
            writeln!(
                code,
                "    pub fn from_index(value: i64) -> Option<{name}> {{"
            )
            .unwrap();
            writeln!(code, "        match value {{").unwrap();
            for item in &items {
                writeln!(
                    code,
                    "            {} => Some({name}::{}),",
                    item.value,
                    camel_case(&item.name)
                )
                .unwrap();
            }
            writeln!(code, "            _ => None,\n        }}\n    }}\n}}").unwrap();
        }

        writeln!(
            code,
            "/// Every parameter of the model description, as the model stores it, in the XML's \
             order (the FMU state's). `Default` gives the start values."
        )
        .unwrap();
        writeln!(
            code,
            "#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]\npub struct Parameters {{"
        )
        .unwrap();
        for f in &fields {
            let unit = if f.unit.is_empty() {
                String::new()
            } else {
                format!(" [{}]", f.unit)
            };
            doc(
                &mut code,
                "    ",
                &format!("`{}`{unit}: {}", f.fmi_name, f.description),
            );
            writeln!(code, "    pub {}: {},", f.field, rust_type(&f.kind)).unwrap();
        }
        writeln!(code, "}}").unwrap();
        writeln!(
            code,
            "#[allow(clippy::approx_constant)]\nimpl Default for Parameters {{"
        )
        .unwrap();
        writeln!(code, "    /// The start values of the model description.").unwrap();
        writeln!(code, "    fn default() -> Self {{\n        Parameters {{").unwrap();
        for f in &fields {
            writeln!(code, "            {}: {},", f.field, start(f, model)).unwrap();
        }
        writeln!(code, "        }}\n    }}\n}}").unwrap();

        writeln!(
            code,
            "/// The name of each parameter (each field of [`Parameters`]), as the model's refusals \
             carry it."
        )
        .unwrap();
        writeln!(
            code,
            "#[derive(Debug, Clone, Copy, PartialEq, Eq)]\npub enum Parameter {{"
        )
        .unwrap();
        for f in &fields {
            writeln!(code, "    /// `{}`", f.fmi_name).unwrap();
            writeln!(code, "    {},", f.variant).unwrap();
        }
        writeln!(code, "}}").unwrap();
        let list = |f: &dyn Fn(&Field) -> String| {
            fields
                .iter()
                .map(|field| format!("            Parameter::{} => {},", field.variant, f(field)))
                .collect::<Vec<_>>()
                .join("\n")
        };
        let bound = |text: &str, exclusive: bool| {
            if text.is_empty() {
                "None".to_string()
            } else {
                let value: f64 = text.parse().unwrap();
                format!(
                    "Some(Bound {{ value: {value:?}, text: {text:?}, exclusive: {exclusive} }})"
                )
            }
        };
        writeln!(
            code,
            "impl Parameter {{\n    /// Every parameter, in the XML's order.\n    pub const ALL: [Parameter; {}] = [{}];",
            fields.len(),
            fields.iter().map(|f| format!("Parameter::{}", f.variant)).collect::<Vec<_>>().join(", ")
        )
        .unwrap();
        writeln!(
            code,
            "    /// The name the model description gives it.\n    pub fn name(self) -> &'static str {{\n        match self {{\n{}\n        }}\n    }}",
            list(&|f| format!("{:?}", f.fmi_name))
        )
        .unwrap();
        writeln!(
            code,
            "    /// What it is, as the model description says.\n    pub fn describe(self) -> &'static str {{\n        match self {{\n{}\n        }}\n    }}",
            list(&|f| format!("{:?}", f.description))
        )
        .unwrap();
        writeln!(
            code,
            "    /// The bounds the model description declares for its value.\n    #[allow(clippy::approx_constant)]\n    pub fn bounds(self) -> Bounds {{\n        match self {{\n{}\n        }}\n    }}",
            list(&|f| format!(
                "Bounds {{ min: {}, max: {}, unit: {:?}, hint: {:?} }}",
                bound(&f.min, f.min_exclusive),
                bound(&f.max, f.max_exclusive),
                f.unit,
                f.hint
            ))
        )
        .unwrap();
        writeln!(code, "}}").unwrap();
        writeln!(
            code,
            "impl Parameters {{\n    /// The value of a numeric parameter as a number (a Real, or an Integer that is not an \
             enumeration), for the check against its bounds; `None` for the others.\n    \
             pub fn number(&self, parameter: Parameter) -> Option<f64> {{\n        match parameter {{"
        )
        .unwrap();
        for f in &fields {
            let value = match &f.kind {
                Kind::Real => format!("Some(self.{})", f.field),
                Kind::Integer("usize") => format!("Some(self.{} as f64)", f.field),
                Kind::Integer(_) => format!("Some(f64::from(self.{}))", f.field),
                Kind::Boolean | Kind::Enumeration(_) | Kind::String => "None".into(),
            };
            writeln!(code, "            Parameter::{} => {value},", f.variant).unwrap();
        }
        writeln!(code, "        }}\n    }}\n}}").unwrap();
        code
    }

    /// `$OUT_DIR/parameter_bindings.rs`, included by src/fmi2/variables.rs: the get and the set
    /// arm of every parameter, with the conversions of variables.rs.
    pub fn fmi_side(model: &ModelDescription) -> String {
        let fields = fields(model);
        let mut code = String::from(
            "// Generated by build.rs from modelDescription/modelDescription.xml. Do not edit.\n",
        );
        writeln!(
            code,
            "/// The value of a parameter as the FMI functions return it.\n\
             pub fn read_parameter(p: &Parameters, parameter: Parameter) -> Value {{\n    match parameter {{"
        )
        .unwrap();
        for f in &fields {
            let value = match &f.kind {
                Kind::Real => format!("Value::Real(p.{})", f.field),
                Kind::Boolean => format!("Value::Boolean(p.{})", f.field),
                Kind::Integer("usize") => format!("count_value(p.{})", f.field),
                Kind::Integer("u32") => format!("Value::Integer(p.{} as i32)", f.field),
                Kind::Integer(_) => format!("Value::Integer(p.{})", f.field),
                Kind::Enumeration(_) => format!("Value::Integer(p.{} as i32)", f.field),
                Kind::String => format!(
                    "Value::String(std::borrow::Cow::Owned(p.{}.clone()))",
                    f.field
                ),
            };
            writeln!(code, "        Parameter::{} => {value},", f.variant).unwrap();
        }
        writeln!(code, "    }}\n}}").unwrap();
        writeln!(
            code,
            "/// Stores a value the host set (`name`: the variable it was set through, for refusals).\n\
             pub fn write_parameter(p: &mut Parameters, parameter: Parameter, name: &'static str, value: Value) \
             -> Result<(), WriteError> {{\n    match parameter {{"
        )
        .unwrap();
        for f in &fields {
            let value = match &f.kind {
                Kind::Real => "as_real(value)?".to_string(),
                Kind::Boolean => "as_boolean(value)?".to_string(),
                Kind::Integer("usize") => "as_count(name, value)?".to_string(),
                Kind::Integer("u32") => "as_integer(value)? as u32".to_string(),
                Kind::Integer(_) => "as_integer(value)?".to_string(),
                Kind::Enumeration(t) => {
                    format!("as_enumeration(name, value, crate::model::{t}::from_index, {t:?})?")
                }
                Kind::String => "as_string(value)?".to_string(),
            };
            writeln!(
                code,
                "        Parameter::{} => p.{} = {value},",
                f.variant, f.field
            )
            .unwrap();
        }
        writeln!(code, "    }}\n    Ok(())\n}}").unwrap();
        code
    }
}
