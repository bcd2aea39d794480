//! Writes the `.fmu` zip. Entry names use forward slashes and no `./` prefix; timestamps are
//! fixed (1980-01-01, the zip epoch) so the same inputs give the same bytes. Figures follow
//! `documentation/index.html` in the order given (the packager sorts them by name).

use std::io::{Cursor, Seek, Write};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::figures::Figure;

/// The entries of the archive, in the order they are written.
pub struct Contents<'a> {
    pub model_identifier: &'a str,
    /// The model description, byte for byte (its GUID is a hash of this text).
    pub model_description: &'a [u8],
    pub library: &'a [u8],
    /// The win64 DLL, if one was built (`binaries/win64/<id>.dll`).
    pub windows_library: Option<&'a [u8]>,
    pub documentation: &'a str,
    /// Each written as `documentation/<name>`, stored (a PNG is compressed already).
    pub figures: &'a [Figure],
}

/// Archive path of the shared library for `model_identifier`.
pub fn library_entry(model_identifier: &str) -> String {
    format!("binaries/linux64/{model_identifier}.so")
}

/// Archive path of the Windows DLL for `model_identifier`.
pub fn windows_library_entry(model_identifier: &str) -> String {
    format!("binaries/win64/{model_identifier}.dll")
}

/// The archive as bytes.
pub fn build(contents: &Contents) -> zip::result::ZipResult<Vec<u8>> {
    let mut writer = ZipWriter::new(Cursor::new(Vec::new()));
    write_entries(&mut writer, contents)?;
    Ok(writer.finish()?.into_inner())
}

fn write_entries<W: Write + Seek>(
    writer: &mut ZipWriter<W>,
    contents: &Contents,
) -> zip::result::ZipResult<()> {
    let options = SimpleFileOptions::DEFAULT
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::DEFAULT);
    let mut entries: Vec<(String, &[u8], u32)> = vec![
        (
            "modelDescription.xml".to_string(),
            contents.model_description,
            0o644,
        ),
        (
            library_entry(contents.model_identifier),
            contents.library,
            0o755,
        ),
    ];
    if let Some(dll) = contents.windows_library {
        entries.push((windows_library_entry(contents.model_identifier), dll, 0o755));
    }
    entries.push((
        "documentation/index.html".to_string(),
        contents.documentation.as_bytes(),
        0o644,
    ));
    for (name, data, mode) in entries {
        writer.start_file(name, options.unix_permissions(mode))?;
        writer.write_all(data)?;
    }
    for figure in contents.figures {
        writer.start_file(
            format!("documentation/{}", figure.name),
            options
                .compression_method(CompressionMethod::Stored)
                .unix_permissions(0o644),
        )?;
        writer.write_all(&figure.bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    fn sample_archive_with(figures: &[Figure]) -> Vec<u8> {
        build(&Contents {
            model_identifier: "Sample_1",
            model_description: b"<fmiModelDescription/>",
            library: b"\x7fELF not really",
            windows_library: None,
            documentation: "<html></html>",
            figures,
        })
        .unwrap()
    }

    fn sample_archive() -> Vec<u8> {
        sample_archive_with(&[])
    }

    fn sample_figures() -> [Figure; 2] {
        ["a.png", "b-2.png"].map(|name| Figure {
            name: name.into(),
            caption: String::new(),
            bytes: format!("PNG-ish {name} bytes").into_bytes(),
        })
    }

    /// The entry names of an archive, in order, and the bytes of `entry`.
    fn names_and_entry(bytes: Vec<u8>, entry: &str) -> (Vec<String>, Vec<u8>) {
        let mut archive = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
        let names = archive
            .file_names()
            .map(|name| name.unwrap().into_owned())
            .collect();
        let mut data = Vec::new();
        archive
            .by_name(entry)
            .unwrap()
            .read_to_end(&mut data)
            .unwrap();
        (names, data)
    }

    #[test]
    fn archive_holds_exactly_the_three_entries_with_their_bytes() {
        let (names, library) = names_and_entry(sample_archive(), "binaries/linux64/Sample_1.so");
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Sample_1.so",
                "documentation/index.html"
            ]
        );
        assert_eq!(library, b"\x7fELF not really");
    }

    #[test]
    fn a_windows_library_is_shipped_as_win64_dll() {
        let bytes = build(&Contents {
            model_identifier: "Sample_1",
            model_description: b"<fmiModelDescription/>",
            library: b"\x7fELF not really",
            windows_library: Some(b"MZ not really"),
            documentation: "<html></html>",
            figures: &[],
        })
        .unwrap();
        let (names, dll) = names_and_entry(bytes, "binaries/win64/Sample_1.dll");
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                "binaries/linux64/Sample_1.so",
                "binaries/win64/Sample_1.dll",
                "documentation/index.html"
            ]
        );
        assert_eq!(dll, b"MZ not really");
    }

    #[test]
    fn same_inputs_give_the_same_bytes() {
        assert_eq!(sample_archive(), sample_archive());
    }

    #[test]
    fn figures_follow_the_page_under_documentation_with_their_bytes() {
        let figures = sample_figures();
        let mut archive = zip::ZipArchive::new(Cursor::new(sample_archive_with(&figures))).unwrap();
        let names: Vec<String> = archive
            .file_names()
            .map(|name| name.unwrap().into_owned())
            .collect();
        assert_eq!(
            names[2..],
            [
                "documentation/index.html",
                "documentation/a.png",
                "documentation/b-2.png"
            ]
        );
        for figure in &figures {
            let mut bytes = Vec::new();
            let mut entry = archive
                .by_name(&format!("documentation/{}", figure.name))
                .unwrap();
            assert_eq!(entry.last_modified(), Some(DateTime::DEFAULT));
            entry.read_to_end(&mut bytes).unwrap();
            assert_eq!(bytes, figure.bytes);
        }
        assert_eq!(
            sample_archive_with(&figures),
            sample_archive_with(&sample_figures())
        );
    }
}
