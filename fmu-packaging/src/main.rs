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
//! These options default to the paths above (relative to the working directory). The page also
//! shows `docs/validation.md` (a pipe table and paragraphs, see [`markdown`]) and every
//! `docs/*.png` (sorted by name, shipped as `documentation/<name>`, captioned by
//! `docs/<name>.txt`) when they exist; `--validation` and `--figure` name other files.

mod archive;
mod documentation;
mod error;
mod figures;
mod markdown;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use error::PackagingError;

const USAGE: &str =
    "usage: fmu-packaging [--library PATH] [--windows-library PATH] [--model-description PATH]
                     [--output PATH] [--validation PATH] [--figure PATH]...

  --library PATH            shared library built by cargo
                            (default: target/release/libaxle_box_bearing.so)
  --windows-library PATH    win64 DLL, shipped as binaries/win64/<id>.dll (default: none)
  --model-description PATH  FMI 2.0 model description
                            (default: modelDescription/modelDescription.xml)
  --output PATH             FMU to write (default: target/fmu/AxleBoxBearing.fmu)
  --validation PATH         validation table: a Markdown pipe table and plain paragraphs
                            (default: docs/validation.md if it exists)
  --figure PATH             PNG figure shipped as documentation/<file name>, captioned by
                            PATH.txt if present; repeatable; names must be [A-Za-z0-9._-]+.png
                            (default: every docs/*.png, sorted by name)";

/// Where the defaults of `--validation` and `--figure` are looked for.
const DOCS: &str = "docs";

struct Options {
    library: PathBuf,
    /// The win64 DLL, if any.
    windows_library: Option<PathBuf>,
    model_description: PathBuf,
    output: PathBuf,
    /// `None`: `<docs>/validation.md` if it exists.
    validation: Option<PathBuf>,
    /// Empty: every `<docs>/*.png`.
    figures: Vec<PathBuf>,
    docs: PathBuf,
}

impl Options {
    fn new() -> Self {
        Self {
            library: "target/release/libaxle_box_bearing.so".into(),
            windows_library: None,
            model_description: "modelDescription/modelDescription.xml".into(),
            output: "target/fmu/AxleBoxBearing.fmu".into(),
            validation: None,
            figures: Vec::new(),
            docs: DOCS.into(),
        }
    }
}

/// The options, or `None` when help was asked for.
fn parse_arguments(
    mut arguments: impl Iterator<Item = String>,
) -> Result<Option<Options>, PackagingError> {
    let mut options = Options::new();
    while let Some(argument) = arguments.next() {
        if matches!(argument.as_str(), "-h" | "--help") {
            return Ok(None);
        }
        if !matches!(
            argument.as_str(),
            "--library"
                | "--windows-library"
                | "--model-description"
                | "--output"
                | "--validation"
                | "--figure"
        ) {
            return Err(PackagingError::Usage(format!(
                "unknown argument {argument:?}\n{USAGE}"
            )));
        }
        let value: PathBuf = arguments
            .next()
            .ok_or_else(|| PackagingError::Usage(format!("{argument} needs a value\n{USAGE}")))?
            .into();
        match argument.as_str() {
            "--library" => options.library = value,
            "--windows-library" => options.windows_library = Some(value),
            "--model-description" => options.model_description = value,
            "--output" => options.output = value,
            "--validation" => options.validation = Some(value),
            _ => options.figures.push(value),
        }
    }
    Ok(Some(options))
}

/// The validation section as HTML: from `--validation`, else `<docs>/validation.md` if present.
fn load_validation(options: &Options) -> Result<Option<String>, PackagingError> {
    let path = match &options.validation {
        Some(path) => path.clone(),
        None => {
            let path = options.docs.join("validation.md");
            if !path.is_file() {
                return Ok(None);
            }
            path
        }
    };
    let bytes = read_input(&path, "validation table")?;
    let invalid = |message: String| PackagingError::Invalid {
        path: path.clone(),
        message,
    };
    let text = String::from_utf8(bytes).map_err(|e| invalid(format!("not UTF-8: {e}")))?;
    markdown::to_html(&text).map(Some).map_err(invalid)
}

pub(crate) fn read_input(path: &Path, role: &'static str) -> Result<Vec<u8>, PackagingError> {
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
    let windows_library = match &options.windows_library {
        Some(path) => Some(read_input(path, "Windows library")?),
        None => None,
    };
    let description_error = |message: String| PackagingError::ModelDescription {
        path: options.model_description.clone(),
        message,
    };
    let text = std::str::from_utf8(&description_bytes)
        .map_err(|e| description_error(format!("not UTF-8: {e}")))?;
    let model = model_description::parse(text).map_err(description_error)?;
    let validation = load_validation(options)?;
    let figure_paths = if options.figures.is_empty() {
        figures::discover(&options.docs)?
    } else {
        options.figures.clone()
    };
    let figures = figures::load_all(&figure_paths)?;
    let documentation = documentation::render(&model, validation.as_deref(), &figures);

    let bytes = archive::build(&archive::Contents {
        model_identifier: &model.model_identifier,
        model_description: &description_bytes,
        library: &library,
        windows_library: windows_library.as_deref(),
        documentation: &documentation,
        figures: &figures,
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

    let mut extras = String::new();
    if validation.is_some() {
        extras.push_str(", validation table");
    }
    for figure in &figures {
        extras.push_str(&format!(", documentation/{}", figure.name));
    }
    say(&format!(
        "wrote {} ({} bytes): modelDescription.xml, {}, documentation/index.html ({} variables{})",
        options.output.display(),
        bytes.len(),
        match windows_library {
            Some(_) => format!(
                "{}, {}",
                archive::library_entry(&model.model_identifier),
                archive::windows_library_entry(&model.model_identifier)
            ),
            None => archive::library_entry(&model.model_identifier),
        },
        model.variables.len(),
        extras
    ));
    Ok(())
}

/// Prints a line on stdout; a closed stdout (`fmu-packaging --help | head`) is not an error of
/// the packaging, so a failed write is ignored instead of panicking like `println!`.
fn say(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout(), "{line}");
}

fn main() -> ExitCode {
    let result = parse_arguments(std::env::args().skip(1)).and_then(|options| match options {
        Some(options) => run(&options),
        None => {
            say(USAGE);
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
    use std::io::Read;

    const PNG: &[u8] = b"\x89PNG\r\n\x1a\nnot a real image";

    /// A fresh directory with a model description and a library, and options pointing at them
    /// (and at `<directory>/docs`, not created).
    fn workspace(test: &str) -> (PathBuf, Options) {
        let directory =
            std::env::temp_dir().join(format!("fmu-packaging-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&directory);
        std::fs::create_dir_all(&directory).unwrap();
        let description = directory.join("modelDescription.xml");
        std::fs::write(&description, model_description::sample::SAMPLE).unwrap();
        let library = directory.join("libsample.so");
        std::fs::write(&library, b"\x7fELF not really").unwrap();
        let options = Options {
            library,
            model_description: description,
            output: directory.join("out.fmu"),
            docs: directory.join("docs"),
            ..Options::new()
        };
        (directory, options)
    }

    fn write_docs(options: &Options, files: &[(&str, &[u8])]) {
        std::fs::create_dir_all(&options.docs).unwrap();
        for (name, bytes) in files {
            std::fs::write(options.docs.join(name), bytes).unwrap();
        }
    }

    fn entries(fmu: &Path) -> Vec<(String, Vec<u8>)> {
        let file = std::fs::File::open(fmu).unwrap();
        let mut archive = zip::ZipArchive::new(file).unwrap();
        (0..archive.len())
            .map(|i| {
                let mut entry = archive.by_index(i).unwrap();
                let mut bytes = Vec::new();
                entry.read_to_end(&mut bytes).unwrap();
                (entry.name().unwrap().into_owned(), bytes)
            })
            .collect()
    }

    fn page(entries: &[(String, Vec<u8>)]) -> String {
        let (_, bytes) = entries
            .iter()
            .find(|(name, _)| name == "documentation/index.html")
            .unwrap();
        String::from_utf8(bytes.clone()).unwrap()
    }

    #[test]
    fn a_missing_library_is_named_in_the_error() {
        let (directory, mut options) = workspace("missing-library");
        options.library = directory.join("libmissing.so");
        let message = run(&options).unwrap_err().to_string();
        std::fs::remove_dir_all(&directory).unwrap();
        assert!(message.contains("library not found"), "{message}");
        assert!(message.contains("libmissing.so"), "{message}");
        assert!(!options.output.exists());
    }

    #[test]
    fn docs_figures_and_validation_land_in_the_fmu_and_on_the_page() {
        let (directory, options) = workspace("docs");
        let b_png = [PNG, b" b"].concat();
        write_docs(
            &options,
            &[
                ("b.png", &b_png),
                ("a.png", PNG),
                ("a.png.txt", b"  Outer race <defect> &\n 194.5 Hz\n"),
                ("notes.txt", b"not a figure"),
                (
                    "validation.md",
                    "| quantity | f <Hz> |\n|---|---|\n| f_o | 194.5 & \"x\" |\n\nMade by <script>.\n"
                        .as_bytes(),
                ),
            ],
        );
        run(&options).unwrap();
        let entries = entries(&options.output);
        std::fs::remove_dir_all(&directory).unwrap();
        let names: Vec<&str> = entries.iter().map(|(name, _)| name.as_str()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Sample_1.so",
                "documentation/index.html",
                "documentation/a.png",
                "documentation/b.png"
            ]
        );
        assert_eq!(entries[3].1, PNG);
        assert_eq!(entries[4].1, b_png);
        let html = page(&entries);
        let caption = "Outer race &lt;defect&gt; &amp; 194.5 Hz";
        for needle in [
            "<h2>Validation</h2>\n<table class=\"validation\">\n\
             <tr><th>quantity</th><th>f &lt;Hz&gt;</th></tr>\n\
             <tr><td>f_o</td><td>194.5 &amp; &quot;x&quot;</td></tr>\n</table>\n\
             <p>Made by &lt;script&gt;.</p>\n",
            &format!("<img src=\"a.png\" alt=\"{caption}\">\n<figcaption>{caption}</figcaption>"),
            "<img src=\"b.png\" alt=\"b.png\">\n<figcaption>b.png</figcaption>",
        ] {
            assert!(html.contains(needle), "{needle}\n{html}");
        }
        assert!(html.find("a.png") < html.find("b.png"));
        assert!(!html.contains("<script>"));
    }

    #[test]
    fn explicit_figures_and_validation_replace_the_defaults() {
        let (directory, mut options) = workspace("explicit");
        write_docs(
            &options,
            &[("ignored.png", PNG), ("validation.md", b"ignored\n")],
        );
        let other = directory.join("other");
        std::fs::create_dir_all(&other).unwrap();
        std::fs::write(other.join("z.png"), PNG).unwrap();
        std::fs::write(other.join("table.md"), b"Only a paragraph.\n").unwrap();
        options.figures = vec![other.join("z.png")];
        options.validation = Some(other.join("table.md"));
        run(&options).unwrap();
        let entries = entries(&options.output);
        std::fs::remove_dir_all(&directory).unwrap();
        let names: Vec<&str> = entries.iter().map(|(name, _)| name.as_str()).collect();
        assert_eq!(names[3..], ["documentation/z.png"]);
        let html = page(&entries);
        assert!(html.contains("<h2>Validation</h2>\n<p>Only a paragraph.</p>\n"));
        assert!(!html.contains("ignored"));
    }

    #[test]
    fn a_badly_named_figure_is_refused_naming_it() {
        let (directory, mut options) = workspace("bad-name");
        write_docs(&options, &[("good.png", PNG), ("bad name.png", PNG)]);
        let from_docs = run(&options).unwrap_err().to_string();
        options.figures = vec![options.docs.join("good.png"), directory.join("x&y.png")];
        std::fs::write(directory.join("x&y.png"), PNG).unwrap();
        let explicit = run(&options).unwrap_err().to_string();
        std::fs::remove_dir_all(&directory).unwrap();
        assert!(from_docs.contains("bad name.png"), "{from_docs}");
        assert!(explicit.contains("x&y.png"), "{explicit}");
        for message in [&from_docs, &explicit] {
            assert!(message.contains("[A-Za-z0-9._-]+.png"), "{message}");
        }
        assert!(!options.output.exists());
    }

    #[test]
    fn broken_inputs_of_the_page_are_errors_naming_the_file() {
        let (directory, mut options) = workspace("broken");
        write_docs(
            &options,
            &[
                ("validation.md", b"| a | b |\n| 1 | 2 |\n"),
                ("fake.png", b"GIF89a"),
            ],
        );
        let table = run(&options).unwrap_err().to_string();
        std::fs::remove_file(options.docs.join("validation.md")).unwrap();
        let not_png = run(&options).unwrap_err().to_string();
        options.validation = Some(directory.join("missing.md"));
        let missing = run(&options).unwrap_err().to_string();
        std::fs::remove_dir_all(&directory).unwrap();
        assert!(
            table.contains("validation.md: line 2: the second row"),
            "{table}"
        );
        assert!(not_png.contains("fake.png: not a PNG file"), "{not_png}");
        assert!(missing.contains("validation table not found"), "{missing}");
        assert!(missing.contains("missing.md"), "{missing}");
        assert!(!options.output.exists());
    }

    #[test]
    fn without_a_docs_directory_the_page_has_no_validation_sections() {
        let (directory, options) = workspace("no-docs");
        assert!(!options.docs.exists());
        run(&options).unwrap();
        let entries = entries(&options.output);
        std::fs::remove_dir_all(&directory).unwrap();
        assert_eq!(entries.len(), 3);
        let html = page(&entries);
        assert!(!html.contains("<h2>Validation"), "{html}");
        assert!(!html.contains("<img"), "{html}");
    }

    #[test]
    fn unknown_arguments_and_missing_values_are_usage_errors() {
        let args = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert!(parse_arguments(args(&["--bogus"]).into_iter()).is_err());
        assert!(parse_arguments(args(&["--output"]).into_iter()).is_err());
        assert!(parse_arguments(args(&["--figure"]).into_iter()).is_err());
        let options = parse_arguments(args(&["--output", "x.fmu"]).into_iter());
        let options = options.unwrap().unwrap();
        assert_eq!(options.output, PathBuf::from("x.fmu"));
        assert!(options.figures.is_empty() && options.validation.is_none());
        assert_eq!(options.docs, PathBuf::from("docs"));
        let options = parse_arguments(
            args(&[
                "--figure",
                "a.png",
                "--validation",
                "v.md",
                "--figure",
                "b.png",
            ])
            .into_iter(),
        );
        let options = options.unwrap().unwrap();
        assert_eq!(
            options.figures,
            [PathBuf::from("a.png"), PathBuf::from("b.png")]
        );
        assert_eq!(options.validation, Some(PathBuf::from("v.md")));
        assert!(
            parse_arguments(args(&["--help"]).into_iter())
                .unwrap()
                .is_none()
        );
    }
}
