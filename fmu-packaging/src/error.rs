//! The one error type of the packager. Every variant names the file it concerns, so a failed
//! `make fmu` says which input is missing or broken.

use std::fmt;
use std::path::PathBuf;

#[derive(Debug)]
pub enum PackagingError {
    /// An input file does not exist (typically: the library was not built yet).
    MissingInput { path: PathBuf, role: &'static str },
    /// An input file exists but could not be read.
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The model description is not well-formed XML, or lacks what the FMU needs.
    ModelDescription { path: PathBuf, message: String },
    /// A figure, its caption or the validation text is not what the page can show.
    Invalid { path: PathBuf, message: String },
    /// Writing the archive failed.
    Write { path: PathBuf, message: String },
    /// The command line could not be understood.
    Usage(String),
}

impl fmt::Display for PackagingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::MissingInput { path, role } => {
                write!(f, "{role} not found: {}", path.display())?;
                if *role == "library" {
                    write!(
                        f,
                        " (build it first: cargo build --release -p axle_box_bearing)"
                    )?;
                }
                Ok(())
            }
            Self::Read { path, source } => write!(f, "cannot read {}: {source}", path.display()),
            Self::ModelDescription { path, message } | Self::Invalid { path, message } => {
                write!(f, "{}: {message}", path.display())
            }
            Self::Write { path, message } => {
                write!(f, "cannot write {}: {message}", path.display())
            }
            Self::Usage(message) => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for PackagingError {}
