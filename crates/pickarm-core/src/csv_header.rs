//! Pieces shared by the CSV readers of pickarm-core (a zone's points file, a scenario's
//! fruit file): a leading byte-order mark, the records read by the `csv` crate with
//! where each cell starts (their errors name the line and column), and the checks of a
//! header that names its columns.

/// `text` without a leading UTF-8 byte-order mark (some editors write one; it is not
/// part of the first column, and columns are counted without it).
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// One cell of a CSV record.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Cell {
    /// The cell's text, trimmed (without its quotes when quoted).
    pub text: String,
    /// Byte offset in the file's text where the cell starts (its opening quote when
    /// quoted).
    pub start: usize,
    /// Byte offset in the file's text where `text` starts (where the cell's content
    /// starts when it is empty or blank).
    pub offset: usize,
}

/// One record of a CSV file: where it starts and ends in the text, and its cells.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Row {
    /// Byte offset of the record's first cell.
    pub start: usize,
    /// Byte offset just past its last cell (before a comment or the line's end).
    pub end: usize,
    /// The cells, up to a comment.
    pub cells: Vec<Cell>,
}

impl Row {
    /// The record as written (quotes included, comment and line end left out).
    pub fn raw<'t>(&self, text: &'t str) -> &'t str {
        text.get(self.start..self.end).unwrap_or_default()
    }
}

/// The records of a CSV text (without a byte-order mark: see [`strip_bom`]), read by the
/// `csv` crate: RFC 4180 quoting, any number of cells per record. Empty lines, blank
/// lines and `#` comments are skipped: a `#` outside a quoted cell starts a comment to
/// the end of its line. The csv reader's own error (none is expected of text: every
/// record length is accepted) comes with its byte offset.
pub(crate) fn rows(text: &str) -> Vec<Result<Row, (usize, String)>> {
    // The reader sees the text with its comments blanked out byte for byte, so every
    // offset it gives is one in `text`, and a quote inside a comment opens no cell.
    let blanked = blank_comments(text);
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(blanked.as_bytes())
        .into_records()
        .filter_map(|record| match record {
            Ok(record) => {
                let row = located_row(&blanked, &record);
                let blank = row.cells.len() == 1 && row.cells[0].text.is_empty();
                (!blank).then_some(Ok(row))
            }
            Err(e) => Some(Err((
                e.position().map_or(0, |p| p.byte() as usize),
                e.to_string(),
            ))),
        })
        .collect()
}

/// `text` with every `#` comment (from a `#` outside quotes to the end of its line)
/// replaced by spaces: the same length, so byte offsets stay those of `text`. A quote
/// opens a quoted cell only as the cell's first byte, as in RFC 4180 and the `csv` crate.
fn blank_comments(text: &str) -> String {
    #[derive(Clone, Copy, PartialEq)]
    enum State {
        CellStart,
        Unquoted,
        Quoted,
        QuoteInQuoted,
        Comment,
    }
    use State::*;
    let mut out = String::with_capacity(text.len());
    let mut state = CellStart;
    for c in text.chars() {
        state = match (state, c) {
            (Comment, '\n' | '\r') => CellStart,
            (Comment, _) => {
                out.extend(std::iter::repeat_n(' ', c.len_utf8()));
                continue;
            }
            (Quoted, '"') => QuoteInQuoted,
            (Quoted, _) => Quoted,
            (QuoteInQuoted, '"') | (CellStart, '"') => Quoted,
            (_, '#') => {
                state = Comment;
                out.push(' ');
                continue;
            }
            (_, ',' | '\n' | '\r') => CellStart,
            _ => Unquoted,
        };
        out.push(c);
    }
    out
}

/// Where `record`'s cells start in `text`. The csv reader reads the cells' contents;
/// their places follow from them: a quoted cell is its content, two quotes and one more
/// quote for each doubled one, and one comma separates two cells.
fn located_row(text: &str, record: &csv::StringRecord) -> Row {
    let bytes = text.as_bytes();
    let start = record_start(bytes, record.position().map_or(0, |p| p.byte() as usize));
    let mut at = start;
    let mut end = start;
    let mut cells = Vec::with_capacity(record.len());
    for field in record.iter() {
        let quoted = bytes.get(at) == Some(&b'"');
        let content = field.trim();
        let lead = if content.is_empty() {
            0
        } else {
            field.len() - field.trim_start().len()
        };
        cells.push(Cell {
            text: content.to_string(),
            start: at,
            offset: at + usize::from(quoted) + lead,
        });
        let width = if quoted {
            field.len() + 2 + field.matches('"').count()
        } else {
            field.len()
        };
        // The record as written ends at its last text, before a blanked comment.
        let blank_tail = if quoted {
            0
        } else {
            field.len() - field.trim_end().len()
        };
        end = at + width - blank_tail;
        at += width + 1;
    }
    Row { start, end, cells }
}

/// Where the record read from byte `at` on starts: the csv reader's position of a record
/// is where the one before it ended, and the empty and blank lines before it (blanked
/// comments among them) come first.
fn record_start(bytes: &[u8], mut at: usize) -> usize {
    loop {
        let rest = &bytes[at.min(bytes.len())..];
        let line = rest.iter().position(|&b| b == b'\n').map(|k| &rest[..=k]);
        match line {
            Some(line) if line.iter().all(u8::is_ascii_whitespace) => at += line.len(),
            _ => return at,
        }
    }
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
/// Returns the lower-case names, or the byte offset of the cell at fault (the row's
/// start for a missing column) and what is wrong.
pub(crate) fn check_header(
    row: &Row,
    columns: &Columns<'_>,
) -> Result<Vec<String>, (usize, String)> {
    let cells = &row.cells;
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
                    crate::text::excerpt(&cell.text),
                    columns.expected
                ),
            ));
        }
        if let Some(first) = names[..k].iter().position(|n| n == name) {
            return Err((
                cell.offset,
                format!(
                    "column `{}` appears twice in the header (fields {} and {})",
                    crate::text::excerpt(&cell.text),
                    first + 1,
                    k + 1
                ),
            ));
        }
    }
    let has = |n: &str| names.iter().any(|m| m == n);
    if let Some(need) = columns.required.iter().find(|n| !has(n)) {
        return Err((row.start, format!("header has no `{need}` column")));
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
        let c = rows(" a ,,b,  ,é,c\n").remove(0).unwrap().cells;
        let got: Vec<(&str, usize)> = c.iter().map(|c| (c.text.as_str(), c.offset)).collect();
        assert_eq!(
            got,
            [("a", 1), ("", 4), ("b", 5), ("", 7), ("é", 10), ("c", 13)]
        );
        assert_eq!(strip_bom("\u{feff}x,y"), "x,y");
        assert_eq!(strip_bom("x,\u{feff}y"), "x,\u{feff}y");
    }

    /// A quoted cell starts at its quote, its text after it; a row starts after the empty
    /// lines, comment lines and line ends before it; a `#` outside quotes ends the row.
    #[test]
    fn rows_start_after_skipped_lines_and_quoted_cells_at_their_quote() {
        let text = "# note\r\n\r\n\"a,\"\"b\"\"\", 2 ,x # c, d\r\n  # indented\n\n\"#\",5\n";
        let rows: Vec<Row> = rows(text).into_iter().map(Result::unwrap).collect();
        assert_eq!(rows.len(), 2);
        let cells: Vec<(&str, usize, usize)> = rows[0]
            .cells
            .iter()
            .map(|c| (c.text.as_str(), c.start, c.offset))
            .collect();
        assert_eq!(cells, [("a,\"b\"", 10, 11), ("2", 20, 21), ("x", 24, 24)]);
        assert_eq!(rows[0].start, 10);
        assert_eq!(rows[0].raw(text).trim_end(), "\"a,\"\"b\"\"\", 2 ,x");
        let second = &rows[1];
        assert_eq!(second.cells[0].text, "#");
        assert_eq!(second.cells[1].offset, second.start + 4);
        assert_eq!(&text[second.start..second.start + 3], "\"#\"");
    }

    /// A quote in a comment opens no cell (the lines after it are read), a `#` inside a
    /// quoted cell or after a quote in the middle of a cell is text or a comment as in
    /// RFC 4180, and blanking keeps every offset.
    #[test]
    fn comments_are_blanked_in_place_and_quotes_in_them_open_nothing() {
        let text = "x,y # a \"quoted, note\n1,2\nab\"c,3 # é\n\"p#q\",4\n";
        let blanked = blank_comments(text);
        assert_eq!(blanked.len(), text.len());
        let lines: Vec<&str> = blanked.lines().map(str::trim_end).collect();
        assert_eq!(lines, ["x,y", "1,2", "ab\"c,3", "\"p#q\",4"]);
        let rows: Vec<Row> = rows(text).into_iter().map(Result::unwrap).collect();
        let cells: Vec<Vec<&str>> = rows
            .iter()
            .map(|r| r.cells.iter().map(|c| c.text.as_str()).collect())
            .collect();
        assert_eq!(
            cells,
            [
                vec!["x", "y"],
                vec!["1", "2"],
                vec!["ab\"c", "3"],
                vec!["p#q", "4"]
            ]
        );
        assert_eq!(rows[3].cells[1].offset, text.find(",4").unwrap() + 1);
    }
}
