//! A study report as a small document model, rendered to Markdown and to one
//! self-contained HTML file: figures inlined as SVG, the animation as a base64 image,
//! the interactive 3-D viewer (three.js, `assets/viewer/`) inlined with its scene; no
//! network, works offline from `file://`, on a phone (viewport, tables that scroll
//! inside themselves) and on paper (a print stylesheet).
use std::fmt::Write;

/// A block of report content.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A paragraph of plain text.
    Paragraph(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A table with a header row.
    Table {
        /// Column headings.
        header: Vec<String>,
        /// Rows of cells.
        rows: Vec<Vec<String>>,
    },
    /// Preformatted text (tool output).
    Pre(String),
    /// A figure: inline SVG markup for HTML, and the path of its file for Markdown.
    Figure {
        /// Caption.
        caption: String,
        /// SVG document text.
        svg: String,
        /// File name (relative to the report) of the same figure.
        file: String,
    },
    /// A raster image (the GIF animation), inlined base64 in HTML, linked in Markdown.
    Image {
        /// Caption.
        caption: String,
        /// MIME type (`image/gif`).
        mime: String,
        /// The image file's bytes, base64.
        base64: String,
        /// File name (relative to the report) of the same image.
        file: String,
        /// Width and height in pixels.
        size: (u32, u32),
    },
    /// An interactive 3-D viewer with its scene (the first in a report is the main one,
    /// `#pickarm-viewer`; later ones, such as the picking run, mount beside it).
    Viewer {
        /// The scene JSON, already safe inside a `<script>` element
        /// ([`crate::viewer::scene_script_text`]).
        scene: String,
        /// What the viewer shows, for Markdown and print (where it cannot run).
        note: String,
    },
}

/// A titled section.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Heading.
    pub title: String,
    /// Content.
    pub blocks: Vec<Block>,
}

/// A whole report.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    /// Title.
    pub title: String,
    /// One-paragraph summary under the title.
    pub summary: String,
    /// Sections in order.
    pub sections: Vec<Section>,
}

impl Report {
    /// Appends a section and returns it for filling.
    pub fn section(&mut self, title: impl Into<String>) -> &mut Vec<Block> {
        self.sections.push(Section {
            title: title.into(),
            blocks: Vec::new(),
        });
        &mut self.sections.last_mut().expect("just pushed").blocks
    }

    /// Markdown text. Every text goes through [`md_inline`] (code spans kept, HTML and
    /// link syntax of names escaped), so a name from a file cannot inject markup.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# {}\n\n{}\n",
            md_inline(&self.title),
            md_inline(&self.summary)
        );
        for sec in &self.sections {
            let _ = writeln!(s, "## {}\n", md_inline(&sec.title));
            for b in &sec.blocks {
                match b {
                    Block::Paragraph(p) => {
                        let _ = writeln!(s, "{}\n", md_inline(p));
                    }
                    Block::List(items) => {
                        for i in items {
                            let _ = writeln!(s, "- {}", md_inline(i));
                        }
                        s.push('\n');
                    }
                    Block::Table { header, rows } => {
                        let esc = |c: &String| md_inline(c).replace('|', "\\|");
                        let _ = writeln!(
                            s,
                            "| {} |",
                            header.iter().map(esc).collect::<Vec<_>>().join(" | ")
                        );
                        let _ =
                            writeln!(s, "|{}", header.iter().map(|_| "---|").collect::<String>());
                        for r in rows {
                            let _ = writeln!(
                                s,
                                "| {} |",
                                r.iter().map(esc).collect::<Vec<_>>().join(" | ")
                            );
                        }
                        s.push('\n');
                    }
                    Block::Pre(t) => {
                        // A fence longer than any run of backticks inside keeps it closed.
                        let fence = "`".repeat(longest_run(t, '`').max(2) + 1);
                        let _ = writeln!(s, "{fence}\n{}\n{fence}\n", t.trim_end());
                    }
                    Block::Figure { caption, file, .. } | Block::Image { caption, file, .. } => {
                        let c = md_inline(caption);
                        let _ = writeln!(s, "![{c}]({file})\n\n*{c}*\n");
                    }
                    Block::Viewer { note, .. } => {
                        let _ = writeln!(s, "{}\n", md_inline(note));
                    }
                }
            }
        }
        s
    }

    /// One self-contained HTML page.
    pub fn to_html(&self) -> String {
        let mut s = String::new();
        let _ = write!(
            s,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
             <title>{}</title>\n<style>{}</style></head><body>\n",
            esc(&self.title),
            CSS
        );
        let _ = writeln!(
            s,
            "<h1>{}</h1>\n<p>{}</p>",
            esc(&self.title),
            inline(&self.summary)
        );
        let _ = writeln!(s, "<nav><ol>");
        for (i, sec) in self.sections.iter().enumerate() {
            let _ = writeln!(s, "<li><a href=\"#s{i}\">{}</a></li>", esc(&sec.title));
        }
        let _ = writeln!(s, "</ol></nav>");
        let mut viewers = 0usize;
        for (i, sec) in self.sections.iter().enumerate() {
            let _ = writeln!(s, "<section id=\"s{i}\"><h2>{}</h2>", esc(&sec.title));
            for b in &sec.blocks {
                write_html_block(&mut s, b, &mut viewers);
            }
            let _ = writeln!(s, "</section>");
        }
        if viewers > 0 {
            // The viewer's style and script once, after every host and scene.
            let _ = writeln!(
                s,
                "<style>{}</style>\n<script>{}</script>",
                crate::viewer::VIEWER_CSS,
                crate::viewer::VIEWER_JS
            );
        }
        s.push_str("</body></html>\n");
        s
    }
}

/// One block as HTML; `viewers` counts the viewers written so far.
fn write_html_block(s: &mut String, b: &Block, viewers: &mut usize) {
    match b {
        Block::Paragraph(p) => {
            let _ = writeln!(s, "<p>{}</p>", inline(p));
        }
        Block::List(items) => {
            let _ = writeln!(
                s,
                "<ul>{}</ul>",
                items
                    .iter()
                    .map(|i| format!("<li>{}</li>", inline(i)))
                    .collect::<String>()
            );
        }
        Block::Table { header, rows } => write_html_table(s, header, rows),
        Block::Pre(t) => {
            let _ = writeln!(s, "<pre>{}</pre>", esc(t.trim_end()));
        }
        Block::Figure { caption, svg, .. } => {
            let _ = writeln!(
                s,
                "<figure>{}<figcaption>{}</figcaption></figure>",
                strip_xml_prolog(svg),
                esc(caption)
            );
        }
        Block::Image {
            caption,
            mime,
            base64,
            size,
            ..
        } => {
            let _ = writeln!(
                s,
                "<figure><img src=\"data:{};base64,{base64}\" width=\"{}\" height=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                esc(mime),
                size.0,
                size.1,
                esc(caption),
                esc(caption)
            );
        }
        Block::Viewer { scene, note } => write_html_viewer(s, scene, note, viewers),
    }
}

/// A table in a scrolling wrapper (wide tables scroll instead of widening the page).
fn write_html_table(s: &mut String, header: &[String], rows: &[Vec<String>]) {
    let _ = write!(
        s,
        "<div class=\"table-wrap\"><table><thead><tr>{}</tr></thead><tbody>",
        header
            .iter()
            .map(|h| format!("<th>{}</th>", esc(h)))
            .collect::<String>()
    );
    for r in rows {
        let _ = write!(
            s,
            "<tr>{}</tr>",
            r.iter()
                .map(|c| format!("<td>{}</td>", esc(c)))
                .collect::<String>()
        );
    }
    let _ = writeln!(s, "</tbody></table></div>");
}

/// A viewer's host element and scene, after its note for print.
fn write_html_viewer(s: &mut String, scene: &str, note: &str, viewers: &mut usize) {
    // The first viewer is the main one (`#pickarm-viewer`); others name their scene
    // element in `data-scene`.
    let (host, data) = if *viewers == 0 {
        ("pickarm-viewer".to_string(), "pickarm-scene".to_string())
    } else {
        (
            format!("pickarm-viewer-{}", *viewers + 1),
            format!("pickarm-scene-{}", *viewers + 1),
        )
    };
    let attr = if *viewers == 0 {
        String::new()
    } else {
        format!(" data-scene=\"{data}\"")
    };
    *viewers += 1;
    let _ = writeln!(
        s,
        "<p class=\"print-only\">{}</p>\n<div id=\"{host}\" class=\"pickarm-viewer\"{attr}></div>\n\
         <script type=\"application/json\" id=\"{data}\">{scene}</script>",
        inline(note)
    );
}

const CSS: &str = "html{-webkit-text-size-adjust:100%;text-size-adjust:100%}\
body{font-family:sans-serif;max-width:980px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45;overflow-wrap:break-word}\
h1{font-size:1.7em;line-height:1.2}\
.table-wrap{overflow-x:auto;-webkit-overflow-scrolling:touch;margin:1em 0;max-width:100%}\
table{border-collapse:collapse;font-variant-numeric:tabular-nums}th,td{border:1px solid #bbb;padding:.25em .6em;text-align:right}\
th{background:#eee}td:first-child,th:first-child{text-align:left}pre{background:#f6f6f6;padding:.8em;overflow-x:auto;max-width:100%}\
code{background:#f2f2f2;padding:0 .2em;font-size:.92em;overflow-wrap:anywhere}figure{margin:1em 0}\
figure svg,figure img{max-width:100%;height:auto;display:block}figcaption{font-style:italic;color:#555}\
nav ol{columns:2}.print-only{display:none}\
@media (max-width:600px){body{margin:1em auto;padding:0 .6em}nav ol{columns:1}th,td{padding:.2em .4em}}\
@media print{@page{margin:16mm 14mm}body{max-width:none;margin:0;padding:0;font-size:10pt;color:#000}\
nav,.pickarm-viewer,#pickarm-viewer{display:none!important}.print-only{display:block;font-style:italic}\
h2{break-after:avoid;page-break-after:avoid}figure,table,pre{break-inside:avoid;page-break-inside:avoid}\
.table-wrap{overflow:visible}th{background:#eee!important;-webkit-print-color-adjust:exact;print-color-adjust:exact}\
a{color:inherit;text-decoration:none}}";

/// Escapes text for HTML and turns Markdown code spans (`` `x` ``) into `<code>`, so
/// the same text reads well in both renderings.
pub fn inline(s: &str) -> String {
    let parts: Vec<&str> = s.split('`').collect();
    if parts.len() % 2 == 0 {
        return esc(s); // an unpaired backtick: no code spans
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if i % 2 == 1 {
                format!("<code>{}</code>", esc(p))
            } else {
                esc(p)
            }
        })
        .collect()
}

/// Text for Markdown: code spans (`` `x` ``) kept as they are (Markdown shows their
/// content literally); elsewhere `&`, `<`, `>` become entities and `[`, `]`, `\` are
/// escaped, so a name cannot open an HTML tag, a comment or a link.
pub fn md_inline(s: &str) -> String {
    let text = |p: &str| {
        p.replace('\\', "\\\\")
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('[', "\\[")
            .replace(']', "\\]")
    };
    let parts: Vec<&str> = s.split('`').collect();
    if parts.len() % 2 == 0 {
        return text(s); // an unpaired backtick: no code spans
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if i % 2 == 1 {
                format!("`{p}`")
            } else {
                text(p)
            }
        })
        .collect()
}

/// The longest run of `c` in `s`.
fn longest_run(s: &str, c: char) -> usize {
    let (mut best, mut run) = (0, 0);
    for ch in s.chars() {
        run = if ch == c { run + 1 } else { 0 };
        best = best.max(run);
    }
    best
}

/// Escapes text for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn strip_xml_prolog(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_every_block_kind() {
        let mut r = Report {
            title: "T <1>".into(),
            summary: "S".into(),
            sections: vec![],
        };
        let b = r.section("A & B");
        b.push(Block::Paragraph("p".into()));
        b.push(Block::List(vec!["x".into()]));
        b.push(Block::Table {
            header: vec!["h|1".into(), "h2".into()],
            rows: vec![vec!["1".into(), "2".into()]],
        });
        b.push(Block::Pre("out".into()));
        b.push(Block::Figure {
            caption: "c".into(),
            svg: "<?xml version=\"1.0\"?><svg></svg>".into(),
            file: "f.svg".into(),
        });
        let md = r.to_markdown();
        assert!(
            md.contains("| h\\|1 | h2 |")
                && md.contains("![c](f.svg)")
                && md.contains("## A &amp; B")
        );
        let html = r.to_html();
        assert!(
            html.contains("<h2>A &amp; B</h2>")
                && html.contains("<figure><svg></svg>")
                && !html.contains("<?xml")
        );
        assert!(html.contains("<title>T &lt;1&gt;</title>"));
        assert_eq!(inline("run `a < b` now"), "run <code>a &lt; b</code> now");
        assert_eq!(inline("odd ` tick"), "odd ` tick");
        // Names cannot inject markup into report.md: tags, comments and links are
        // escaped outside code spans (issue 19).
        assert_eq!(
            md_inline("arm <script>alert(1)</script> [x](javascript:y) `a<b>`"),
            "arm &lt;script&gt;alert(1)&lt;/script&gt; \\[x\\](javascript:y) `a<b>`"
        );
        assert_eq!(md_inline("<!--"), "&lt;!--");
    }
}
