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
    let (guid, model_identifier, variables, declarations) = parse(&text);
    let mut code = generate(&guid, &model_identifier, &variables);
    generate_declarations(&mut code, &declarations);
    check_guid(&text, &guid);
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR is set by cargo");
    let out = Path::new(&out_dir).join("interface.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| fail(&format!("cannot write {out:?}: {e}")));

    println!("cargo::rerun-if-changed={HEADER_PATH}");
    let header = std::fs::read_to_string(HEADER_PATH)
        .unwrap_or_else(|e| fail(&format!("cannot read {HEADER_PATH}: {e}")));
    let out = Path::new(&out_dir).join("fmi2_types.rs");
    let code =
        c_declarations::generate(&header).unwrap_or_else(|e| fail(&format!("{HEADER_PATH}: {e}")));
    std::fs::write(&out, code).unwrap_or_else(|e| fail(&format!("cannot write {out:?}: {e}")));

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
fn parse(text: &str) -> (String, String, Vec<Declared>, Declarations) {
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
            start: (!v.start.is_empty()).then(|| v.start.clone()),
        });
    }
    let enumeration_items = model
        .enumeration_items
        .iter()
        .map(|(type_name, item, value)| {
            let value = value
                .parse()
                .unwrap_or_else(|_| fail(&format!("item {type_name}.{item}: bad value {value:?}")));
            (type_name.clone(), item.clone(), value)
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
    (model.guid, model.model_identifier, variables, declarations)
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
        _ => format!("Some(Value::String({start:?}))"),
    }
}

fn enum_literal(kind: &str, value: &str, allowed: &[&str], name: &str) -> String {
    if !allowed.contains(&value) {
        fail(&format!("variable {name}: unknown {kind} {value:?}"));
    }
    camel_case(value)
}

fn generate(guid: &str, model_identifier: &str, variables: &[Declared]) -> String {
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
    for v in variables {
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
        let variable = match index {
            Some(k) => format!("Variable::{variant_name}({k})"),
            None => format!("Variable::{variant_name}"),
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
