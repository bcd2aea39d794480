//! `fmu-packaging`: writes `AxleBoxBearing.fmu` from the release library and the model
//! description, with a documentation page generated from the same XML.
//!
//! ```text
//! cargo run --release -p fmu-packaging -- \
//!     --library target/release/libaxle_box_bearing.so \
//!     --model-description modelDescription/modelDescription.xml \
//!     --output target/fmu/AxleBoxBearing.fmu
//! ```
//!
//! All three options default to the paths above (relative to the working directory).

mod archive;
mod documentation;
mod error;
mod model_description;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use error::PackagingError;

const USAGE: &str =
    "usage: fmu-packaging [--library PATH] [--model-description PATH] [--output PATH]

  --library PATH            shared library built by cargo
                            (default: target/release/libaxle_box_bearing.so)
  --model-description PATH  FMI 2.0 model description
                            (default: modelDescription/modelDescription.xml)
  --output PATH             FMU to write (default: target/fmu/AxleBoxBearing.fmu)";

struct Options {
    library: PathBuf,
    model_description: PathBuf,
    output: PathBuf,
}

/// The options, or `None` when help was asked for.
fn parse_arguments(
    mut arguments: impl Iterator<Item = String>,
) -> Result<Option<Options>, PackagingError> {
    let mut options = Options {
        library: "target/release/libaxle_box_bearing.so".into(),
        model_description: "modelDescription/modelDescription.xml".into(),
        output: "target/fmu/AxleBoxBearing.fmu".into(),
    };
    while let Some(argument) = arguments.next() {
        let slot = match argument.as_str() {
            "--library" => &mut options.library,
            "--model-description" => &mut options.model_description,
            "--output" => &mut options.output,
            "-h" | "--help" => return Ok(None),
            other => {
                return Err(PackagingError::Usage(format!(
                    "unknown argument {other:?}\n{USAGE}"
                )));
            }
        };
        *slot = arguments
            .next()
            .ok_or_else(|| PackagingError::Usage(format!("{argument} needs a value\n{USAGE}")))?
            .into();
    }
    Ok(Some(options))
}

fn read_input(path: &Path, role: &'static str) -> Result<Vec<u8>, PackagingError> {
    if !path.is_file() {
        return Err(PackagingError::MissingInput {
            path: path.into(),
            role,
        });
    }
    std::fs::read(path).map_err(|source| PackagingError::Read {
        path: path.into(),
        source,
    })
}

fn run(options: &Options) -> Result<(), PackagingError> {
    let description_bytes = read_input(&options.model_description, "model description")?;
    let library = read_input(&options.library, "library")?;
    let description_error = |message: String| PackagingError::ModelDescription {
        path: options.model_description.clone(),
        message,
    };
    let text = std::str::from_utf8(&description_bytes)
        .map_err(|e| description_error(format!("not UTF-8: {e}")))?;
    let model = model_description::parse(text).map_err(description_error)?;
    let documentation = documentation::render(&model);

    let bytes = archive::build(&archive::Contents {
        model_identifier: &model.model_identifier,
        model_description: &description_bytes,
        library: &library,
        documentation: &documentation,
    })
    .map_err(|e| PackagingError::Write {
        path: options.output.clone(),
        message: e.to_string(),
    })?;

    // Write beside the target and rename, so an importer never sees a half-written FMU.
    let write_error = |e: std::io::Error| PackagingError::Write {
        path: options.output.clone(),
        message: e.to_string(),
    };
    if let Some(parent) = options
        .output
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
    {
        std::fs::create_dir_all(parent).map_err(write_error)?;
    }
    let mut partial = options.output.clone().into_os_string();
    partial.push(".partial");
    std::fs::write(&partial, &bytes).map_err(write_error)?;
    std::fs::rename(&partial, &options.output).map_err(write_error)?;

    println!(
        "wrote {} ({} bytes): modelDescription.xml, {}, documentation/index.html ({} variables)",
        options.output.display(),
        bytes.len(),
        archive::library_entry(&model.model_identifier),
        model.variables.len()
    );
    Ok(())
}

fn main() -> ExitCode {
    let result = parse_arguments(std::env::args().skip(1)).and_then(|options| match options {
        Some(options) => run(&options),
        None => {
            println!("{USAGE}");
            Ok(())
        }
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("fmu-packaging: error: {error}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_library_is_named_in_the_error() {
        let directory = std::env::temp_dir().join(format!("fmu-packaging-{}", std::process::id()));
        std::fs::create_dir_all(&directory).unwrap();
        let description = directory.join("modelDescription.xml");
        std::fs::write(&description, model_description::tests::SAMPLE).unwrap();
        let options = Options {
            library: directory.join("libmissing.so"),
            model_description: description,
            output: directory.join("out.fmu"),
        };
        let message = run(&options).unwrap_err().to_string();
        std::fs::remove_dir_all(&directory).unwrap();
        assert!(message.contains("library not found"), "{message}");
        assert!(message.contains("libmissing.so"), "{message}");
        assert!(!options.output.exists());
    }

    #[test]
    fn unknown_arguments_and_missing_values_are_usage_errors() {
        let args = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert!(parse_arguments(args(&["--bogus"]).into_iter()).is_err());
        assert!(parse_arguments(args(&["--output"]).into_iter()).is_err());
        let options = parse_arguments(args(&["--output", "x.fmu"]).into_iter());
        assert_eq!(options.unwrap().unwrap().output, PathBuf::from("x.fmu"));
        assert!(
            parse_arguments(args(&["--help"]).into_iter())
                .unwrap()
                .is_none()
        );
    }
}
