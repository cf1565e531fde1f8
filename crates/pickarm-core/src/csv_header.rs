//! Pieces shared by the plain CSV readers of pickarm-core (a zone's points file, a
//! scenario's fruit file): a leading byte-order mark, the cells of a line with where
//! each starts, and the checks of a header that names its columns.

/// `text` without a leading UTF-8 byte-order mark (some editors write one; it is not
/// part of the first column, and columns are counted without it).
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// One comma-separated cell of a line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Cell<'a> {
    /// The cell's text, trimmed.
    pub text: &'a str,
    /// Byte offset in the line where `text` starts (where the cell starts when it is
    /// empty or blank).
    pub offset: usize,
}

/// The comma-separated cells of `line` (no quoting: these files hold numbers and plain
/// names).
pub(crate) fn cells(line: &str) -> Vec<Cell<'_>> {
    let mut out = Vec::new();
    let mut start = 0;
    for raw in line.split(',') {
        let text = raw.trim();
        let lead = if text.is_empty() {
            0
        } else {
            raw.len() - raw.trim_start().len()
        };
        out.push(Cell {
            text,
            offset: start + lead,
        });
        start += raw.len() + 1;
    }
    out
}

/// The columns a header may name.
pub(crate) struct Columns<'a> {
    /// Every column name (lower case).
    pub known: &'a [&'a str],
    /// The names that must be there.
    pub required: &'a [&'a str],
    /// Named groups of columns given all together or not at all.
    pub groups: &'a [(&'a str, &'a [&'a str])],
    /// What a header may name, for the messages (`x, y, z and optionally ...`).
    pub expected: &'a str,
}

/// Checks a header's cells against `columns` (names compared case-insensitively):
/// no empty name, no unknown name, none twice, every required one, each group whole.
/// Returns the lower-case names, or the byte offset in the line of the cell at fault
/// (0 for a missing column) and what is wrong.
pub(crate) fn check_header(
    cells: &[Cell<'_>],
    columns: &Columns<'_>,
) -> Result<Vec<String>, (usize, String)> {
    let names: Vec<String> = cells.iter().map(|c| c.text.to_ascii_lowercase()).collect();
    for (k, (cell, name)) in cells.iter().zip(&names).enumerate() {
        if name.is_empty() {
            return Err((
                cell.offset,
                format!(
                    "empty column name in the header (expected {})",
                    columns.expected
                ),
            ));
        }
        if !columns.known.contains(&name.as_str()) {
            return Err((
                cell.offset,
                format!(
                    "unknown column `{}` (expected {})",
                    crate::text::excerpt(cell.text),
                    columns.expected
                ),
            ));
        }
        if let Some(first) = names[..k].iter().position(|n| n == name) {
            return Err((
                cell.offset,
                format!(
                    "column `{}` appears twice in the header (fields {} and {})",
                    crate::text::excerpt(cell.text),
                    first + 1,
                    k + 1
                ),
            ));
        }
    }
    let has = |n: &str| names.iter().any(|m| m == n);
    if let Some(need) = columns.required.iter().find(|n| !has(n)) {
        return Err((0, format!("header has no `{need}` column")));
    }
    for (what, group) in columns.groups {
        let Some(k) = names.iter().position(|n| group.contains(&n.as_str())) else {
            continue;
        };
        if let Some(missing) = group.iter().find(|n| !has(n)) {
            let all: Vec<String> = group.iter().map(|n| format!("`{n}`")).collect();
            return Err((
                cells[k].offset,
                format!(
                    "{what} columns must be all of {} or none: the header has `{}` but no `{missing}`",
                    all.join(", "),
                    cells[k].text
                ),
            ));
        }
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_start_at_their_text_or_at_the_empty_cell() {
        let c = cells(" a ,,b,  ,é,c\n");
        let got: Vec<(&str, usize)> = c.iter().map(|c| (c.text, c.offset)).collect();
        assert_eq!(
            got,
            [("a", 1), ("", 4), ("b", 5), ("", 7), ("é", 10), ("c", 13)]
        );
        assert_eq!(strip_bom("\u{feff}x,y"), "x,y");
        assert_eq!(strip_bom("x,\u{feff}y"), "x,\u{feff}y");
    }
}
