//! `guid check|update FILE`: whether the guid attribute of a model description is the one its
//! content gives (exit status 1 if not), or set it so. The one derivation is the library's
//! `guid::derived`; build.rs refuses to build with a stale GUID.

use std::process::ExitCode;

use model_description::guid;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [command, path] = args.as_slice() else {
        eprintln!("usage: guid check|update modelDescription/modelDescription.xml");
        return ExitCode::from(2);
    };
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(error) => {
            eprintln!("{path}: {error}");
            return ExitCode::FAILURE;
        }
    };
    let result = match command.as_str() {
        "check" => guid::written(&text).and_then(|written| {
            let derived = guid::derived(&text)?;
            if written == derived {
                println!("{path}: guid {written} is current");
                Ok(())
            } else {
                Err(format!(
                    "guid {written} is stale: the content gives {derived}"
                ))
            }
        }),
        "update" => guid::refreshed(&text).and_then(|fresh| {
            std::fs::write(path, &fresh).map_err(|e| e.to_string())?;
            println!("{path}: guid set to {}", guid::written(&fresh)?);
            Ok(())
        }),
        other => Err(format!("unknown command {other:?}: check or update")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("{path}: {message}");
            ExitCode::FAILURE
        }
    }
}
