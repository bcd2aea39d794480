//! A deliberately tiny Markdown subset for `docs/validation.md`: blocks separated by blank lines,
//! each block either a pipe table (header row, separator row, body rows) or a plain paragraph.
//! Nothing else is interpreted: `*`, `#`, backticks, links and HTML come out literally, escaped.
//! Anything that looks like a table but is not a well-formed one is an error, so a broken table
//! fails `make fmu` instead of reaching the page as a paragraph of pipes.

use std::fmt::Write;

use quick_xml::escape::escape;

#[derive(Clone, Copy)]
enum Align {
    Default,
    Left,
    Center,
    Right,
}

impl Align {
    fn attribute(self) -> &'static str {
        match self {
            Self::Default => "",
            Self::Left => " style=\"text-align: left\"",
            Self::Center => " style=\"text-align: center\"",
            Self::Right => " style=\"text-align: right\"",
        }
    }
}

/// HTML for `source`, or a message naming the (1-based) line that is not in the subset.
pub fn to_html(source: &str) -> Result<String, String> {
    let mut html = String::new();
    let mut block: Vec<(usize, &str)> = Vec::new();
    let lines = source.lines().enumerate().map(|(i, line)| (i + 1, line));
    for (number, line) in lines.chain(std::iter::once((0, ""))) {
        if line.trim().is_empty() {
            if !block.is_empty() {
                write_block(&mut html, &block)?;
                block.clear();
            }
        } else {
            block.push((number, line));
        }
    }
    if html.is_empty() {
        return Err("no table or paragraph".into());
    }
    Ok(html)
}

fn is_table_line(line: &str) -> bool {
    line.trim_start().starts_with('|')
}

fn write_block(html: &mut String, block: &[(usize, &str)]) -> Result<(), String> {
    if is_table_line(block[0].1) {
        return write_table(html, block);
    }
    if let Some((number, _)) = block.iter().find(|(_, line)| is_table_line(line)) {
        return Err(format!(
            "line {number}: a table must be separated from the paragraph before it by a blank line"
        ));
    }
    let text: Vec<&str> = block.iter().map(|(_, line)| line.trim()).collect();
    let _ = writeln!(html, "<p>{}</p>", escape(text.join("\n")));
    Ok(())
}

/// The cells of a `| a | b |` row, trimmed.
fn cells(number: usize, line: &str) -> Result<Vec<&str>, String> {
    let inner = line
        .trim()
        .strip_prefix('|')
        .and_then(|rest| rest.strip_suffix('|'))
        .ok_or_else(|| format!("line {number}: a table row must start and end with '|'"))?;
    Ok(inner.split('|').map(str::trim).collect())
}

fn alignment(number: usize, cell: &str) -> Result<Align, String> {
    let left = cell.starts_with(':');
    let right = cell.len() > 1 && cell.ends_with(':');
    let dashes = &cell[usize::from(left)..cell.len() - usize::from(right)];
    if dashes.is_empty() || !dashes.bytes().all(|b| b == b'-') {
        return Err(format!(
            "line {number}: the second row of a table must be a separator row like |---|---|, \
             found cell {cell:?}"
        ));
    }
    Ok(match (left, right) {
        (true, true) => Align::Center,
        (true, false) => Align::Left,
        (false, true) => Align::Right,
        (false, false) => Align::Default,
    })
}

fn write_table(html: &mut String, block: &[(usize, &str)]) -> Result<(), String> {
    let (header_number, header_line) = block[0];
    let header = cells(header_number, header_line)?;
    let Some(&(separator_number, separator_line)) = block.get(1) else {
        return Err(format!(
            "line {header_number}: a table needs a separator row like |---|---| after its header"
        ));
    };
    let aligns = cells(separator_number, separator_line)?
        .into_iter()
        .map(|cell| alignment(separator_number, cell))
        .collect::<Result<Vec<_>, _>>()?;
    if aligns.len() != header.len() {
        return Err(format!(
            "line {separator_number}: the separator row has {} columns, the header {}",
            aligns.len(),
            header.len()
        ));
    }
    html.push_str("<table class=\"validation\">\n<tr>");
    for (cell, align) in header.iter().zip(&aligns) {
        let _ = write!(html, "<th{}>{}</th>", align.attribute(), escape(*cell));
    }
    html.push_str("</tr>\n");
    for &(number, line) in &block[2..] {
        let row = cells(number, line)?;
        if row.len() != header.len() {
            return Err(format!(
                "line {number}: the row has {} columns, the header {}",
                row.len(),
                header.len()
            ));
        }
        html.push_str("<tr>");
        for (cell, align) in row.iter().zip(&aligns) {
            let _ = write!(html, "<td{}>{}</td>", align.attribute(), escape(*cell));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_and_a_paragraph_become_html_with_escaped_text() {
        let html = to_html(
            "| quantity | a<b & \"c\" |\n|---|--:|\n| f_ω | −0.006 % |\n| <i>x</i> | 2 |\n\n\
             First line of a *paragraph*\nsecond <line> & more.\n\nAnother paragraph.\n",
        )
        .unwrap();
        assert_eq!(
            html,
            "<table class=\"validation\">\n\
             <tr><th>quantity</th><th style=\"text-align: right\">a&lt;b &amp; &quot;c&quot;</th></tr>\n\
             <tr><td>f_ω</td><td style=\"text-align: right\">−0.006 %</td></tr>\n\
             <tr><td>&lt;i&gt;x&lt;/i&gt;</td><td style=\"text-align: right\">2</td></tr>\n\
             </table>\n\
             <p>First line of a *paragraph*\nsecond &lt;line&gt; &amp; more.</p>\n\
             <p>Another paragraph.</p>\n"
        );
    }

    #[test]
    fn crlf_line_ends_and_surrounding_blank_lines_are_accepted() {
        let html = to_html("\r\n| a |\r\n|:-:|\r\n| 1 |\r\n\r\ntext\r\n").unwrap();
        assert!(
            html.contains("<th style=\"text-align: center\">a</th>"),
            "{html}"
        );
        assert!(html.ends_with("<p>text</p>\n"), "{html}");
    }

    #[test]
    fn malformed_tables_are_refused_with_their_line() {
        for (source, expected) in [
            ("| a | b |\n| 1 | 2 |\n", "line 2: the second row"),
            ("| a | b |\n", "line 1: a table needs a separator row"),
            (
                "| a | b |\n|---|\n",
                "line 2: the separator row has 1 columns",
            ),
            (
                "| a | b |\n|---|---|\n| 1 |\n",
                "line 3: the row has 1 columns",
            ),
            (
                "| a | b |\n|---|---|\n| 1 | 2\n",
                "line 3: a table row must start and end",
            ),
            ("text\n| a |\n|---|\n", "line 2: a table must be separated"),
            ("\n  \n", "no table or paragraph"),
        ] {
            let message = to_html(source).unwrap_err();
            assert!(message.starts_with(expected), "{source:?}: {message}");
        }
    }
}
