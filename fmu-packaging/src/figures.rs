//! Validation figures shipped as `documentation/<name>.png`, each with a caption from the
//! sidecar `<name>.png.txt` next to it (the file name when there is none).

use std::path::{Path, PathBuf};

use crate::error::PackagingError;

const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";

/// One figure, ready for the archive and the page.
#[derive(Debug)]
pub struct Figure {
    /// File name in `documentation/`, checked by [`is_plain_png_name`].
    pub name: String,
    pub caption: String,
    pub bytes: Vec<u8>,
}

/// `[A-Za-z0-9._-]+.png`: safe as a zip entry name and as an `src` attribute without escaping.
pub fn is_plain_png_name(name: &str) -> bool {
    name.strip_suffix(".png").is_some_and(|stem| {
        !stem.is_empty()
            && stem
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-'))
    })
}

/// Every `*.png` directly in `docs`, sorted by name; none when `docs` does not exist.
pub fn discover(docs: &Path) -> Result<Vec<PathBuf>, PackagingError> {
    if !docs.exists() {
        return Ok(Vec::new());
    }
    let read_error = |source| PackagingError::Read {
        path: docs.into(),
        source,
    };
    let mut paths = Vec::new();
    for entry in std::fs::read_dir(docs).map_err(read_error)? {
        let path = entry.map_err(read_error)?.path();
        let is_png = path
            .file_name()
            .is_some_and(|name| name.as_encoded_bytes().ends_with(b".png"));
        if is_png && path.is_file() {
            paths.push(path);
        }
    }
    paths.sort();
    Ok(paths)
}

/// The figure at `path`, its name checked and its caption read from `<path>.txt` if present.
pub fn load(path: &Path) -> Result<Figure, PackagingError> {
    let invalid = |message: String| PackagingError::Invalid {
        path: path.into(),
        message,
    };
    let name = path
        .file_name()
        .and_then(|name| name.to_str())
        .filter(|name| is_plain_png_name(name))
        .ok_or_else(|| {
            invalid(
                "a figure's file name must be [A-Za-z0-9._-]+.png (no spaces, no other characters)"
                    .into(),
            )
        })?
        .to_string();
    let bytes = crate::read_input(path, "figure")?;
    if !bytes.starts_with(PNG_SIGNATURE) {
        return Err(invalid("not a PNG file (no PNG signature)".into()));
    }
    let mut sidecar = path.as_os_str().to_owned();
    sidecar.push(".txt");
    let sidecar = PathBuf::from(sidecar);
    let caption = if sidecar.is_file() {
        let text = crate::read_input(&sidecar, "figure caption")?;
        String::from_utf8(text)
            .map_err(|e| PackagingError::Invalid {
                path: sidecar.clone(),
                message: format!("not UTF-8: {e}"),
            })?
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    } else {
        String::new()
    };
    Ok(Figure {
        caption: if caption.is_empty() {
            name.clone()
        } else {
            caption
        },
        name,
        bytes,
    })
}

/// The figures at `paths`, sorted by name; two with the same name are an error.
pub fn load_all(paths: &[PathBuf]) -> Result<Vec<Figure>, PackagingError> {
    let mut figures = paths
        .iter()
        .map(|path| load(path).map(|figure| (figure, path)))
        .collect::<Result<Vec<_>, _>>()?;
    figures.sort_by(|(a, _), (b, _)| a.name.cmp(&b.name));
    if let Some(pair) = figures
        .windows(2)
        .find(|pair| pair[0].0.name == pair[1].0.name)
    {
        return Err(PackagingError::Invalid {
            path: pair[1].1.clone(),
            message: format!(
                "same file name as {}: both would be documentation/{}",
                pair[0].1.display(),
                pair[1].0.name
            ),
        });
    }
    Ok(figures.into_iter().map(|(figure, _)| figure).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_png_names_are_accepted() {
        for name in ["paper_outer.png", "a-1.v2.png", "X.png"] {
            assert!(is_plain_png_name(name), "{name}");
        }
        for name in [
            ".png",
            "a b.png",
            "a/b.png",
            "é.png",
            "a.PNG",
            "a.png.txt",
            "a&.png",
        ] {
            assert!(!is_plain_png_name(name), "{name}");
        }
    }
}
