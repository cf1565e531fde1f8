//! Text from files in messages and outputs: one rule per output format.
//!
//! * Names (models, joints, links, parts, markers, fruit, boxes, scenarios) are checked
//!   once, when their file loads ([`name_problem`]): a control character (a terminal
//!   escape, a line break, C1) is refused, so names are safe to print anywhere.
//! * Messages quote other file contents only as a short escaped excerpt ([`excerpt`]):
//!   a loader handed `/proc/self/environ` names its first bytes, not the environment.
//! * CSV cells of text ([`csv_text`]) are quoted when they hold a separator, a quote or
//!   a line break, and a leading `=`, `+`, `-` or `@` (a spreadsheet formula) is
//!   prefixed with `'`.
//! * Terminal text ([`terminal`]) has control characters other than line breaks and
//!   tabs written as escapes, the last line of defence for error messages.

/// At most this many characters of untrusted text are quoted in a message.
pub const EXCERPT_CHARS: usize = 40;

/// Why `name` cannot be a name, or `None`: a control character (C0 such as ESC or a
/// line break, DEL, C1) is refused.
pub fn name_problem(name: &str) -> Option<String> {
    name.chars().find(|c| c.is_control()).map(|c| {
        format!(
            "contains the control character U+{:04X} (names may not: they are printed in terminals, CSV and reports)",
            u32::from(c)
        )
    })
}

/// A short excerpt of untrusted text for a message: control characters escaped
/// (`\u{1b}`), at most [`EXCERPT_CHARS`] characters, with the full length when cut.
pub fn excerpt(s: &str) -> String {
    let n = s.chars().count();
    let cut: String = s.chars().take(EXCERPT_CHARS).collect();
    let escaped: String = cut
        .chars()
        .map(|c| {
            if c.is_control() {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect();
    if n > EXCERPT_CHARS {
        format!("{escaped}... ({n} characters)")
    } else {
        escaped
    }
}

/// A text value as one CSV cell (RFC 4180): quoted (quotes doubled) when it holds a
/// comma, a quote or a line break; a leading `=`, `+`, `-`, `@`, tab or carriage return
/// (what spreadsheets read as a formula) prefixed with `'`. Numbers are not text: write
/// them as they are.
pub fn csv_text(s: &str) -> String {
    let s = formula_safe(s);
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s
    }
}

/// `s` with a leading `=`, `+`, `-`, `@`, tab or carriage return prefixed with `'`, so a
/// spreadsheet does not evaluate it (for CSV writers that quote on their own).
pub fn formula_safe(s: &str) -> String {
    match s.chars().next() {
        Some('=' | '+' | '-' | '@' | '\t' | '\r') => format!("'{s}"),
        _ => s.to_string(),
    }
}

/// The text [`formula_safe`] protected, as it was.
pub fn formula_unsafe(s: &str) -> &str {
    match s.strip_prefix('\'') {
        Some(rest) if rest.starts_with(['=', '+', '-', '@', '\t', '\r']) => rest,
        _ => s,
    }
}

/// Text for a terminal: every control character other than a line break or a tab
/// written as an escape (`\u{1b}`), so nothing printed can move the cursor, set the
/// title or the clipboard, or clear the screen.
pub fn terminal(s: &str) -> String {
    if !s.chars().any(|c| c.is_control() && c != '\n' && c != '\t') {
        return s.to_string();
    }
    s.chars()
        .map(|c| {
            if c.is_control() && c != '\n' && c != '\t' {
                c.escape_unicode().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// A plain-text table with columns padded to their widest cell: the first `left`
/// columns (names) left-aligned, the rest (numbers) right-aligned, each line's trailing
/// spaces dropped.
pub fn table(header: &[String], rows: &[Vec<String>], left: usize) -> String {
    let n = header.len();
    let mut w = vec![0; n];
    for r in std::iter::once(header).chain(rows.iter().map(Vec::as_slice)) {
        for (k, c) in r.iter().enumerate() {
            w[k] = w[k].max(c.chars().count());
        }
    }
    let line = |r: &[String]| {
        let cells: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(k, c)| {
                // Padded by hand: `{:width$}` panics for widths beyond u16::MAX (a
                // 65,536-character link name).
                let pad = " ".repeat(w[k] - c.chars().count());
                if k < left {
                    format!("{c}{pad}")
                } else {
                    format!("{pad}{c}")
                }
            })
            .collect();
        format!("{}\n", cells.join("  ").trim_end())
    };
    let mut s = line(header);
    for r in rows {
        s.push_str(&line(r));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_with_control_characters_are_refused() {
        assert!(name_problem("elbow_joint").is_none());
        assert!(name_problem("épaule 2").is_none());
        for bad in ["a\u{1b}]0;x\u{7}", "line\nbreak", "c1\u{9b}2J", "nul\0"] {
            assert!(
                name_problem(bad).unwrap().contains("control character"),
                "{bad:?}"
            );
        }
    }

    #[test]
    fn excerpts_are_short_and_escaped() {
        assert_eq!(excerpt("abc"), "abc");
        assert_eq!(excerpt("a\u{1b}[2Jb"), "a\\u{1b}[2Jb");
        let long = "x".repeat(100);
        assert_eq!(
            excerpt(&long),
            format!("{}... (100 characters)", "x".repeat(40))
        );
    }

    #[test]
    fn csv_cells_are_quoted_and_formulas_neutralised() {
        assert_eq!(csv_text("p1f2"), "p1f2");
        assert_eq!(csv_text("a,b"), "\"a,b\"");
        assert_eq!(csv_text("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(csv_text("two\nlines"), "\"two\nlines\"");
        assert_eq!(csv_text("=1+1"), "'=1+1");
        assert_eq!(csv_text("@SUM(A1)"), "'@SUM(A1)");
        assert_eq!(csv_text("-2,x"), "\"'-2,x\"");
    }

    #[test]
    fn terminal_text_has_no_live_escapes() {
        assert_eq!(terminal("ok\n\tindented"), "ok\n\tindented");
        assert_eq!(terminal("\u{1b}]52;c;Zm9v\u{7}"), "\\u{1b}]52;c;Zm9v\\u{7}");
        assert_eq!(terminal("c1 \u{9b}"), "c1 \\u{9b}");
    }
}
