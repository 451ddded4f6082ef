//! The document model of the reports: a title and [`Block`]s, rendered as Markdown or as
//! one self-contained HTML file (inline marks `code` and **bold**, escaping).

use crate::util::quote::{html_text, md_cell};
use std::fmt::Write as _;

/// A block of a report. Text may use two inline marks: `code` and **bold**.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    Heading(u8, String),
    Para(String),
    List(Vec<String>),
    /// Header, rows; `right[i]`: column i is right-aligned (numbers).
    Table {
        head: Vec<String>,
        right: Vec<bool>,
        rows: Vec<Vec<String>>,
    },
    /// A figure: its SVG file name (beside the report), caption, and the SVG itself
    /// (inlined in the HTML).
    Figure {
        file: String,
        caption: String,
        svg: String,
    },
}

/// A report: a title and blocks, rendered as Markdown ([`Doc::markdown`]) or as one
/// self-contained HTML file with the figures inline ([`Doc::html`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Doc {
    pub title: String,
    pub blocks: Vec<Block>,
}

/// Inline marks to HTML: `code` and **bold**; everything else escaped.
fn html_inline(s: &str) -> String {
    let mut o = String::new();
    let mut rest = s;
    while !rest.is_empty() {
        let code = rest.find('`');
        let bold = rest.find("**");
        match (code, bold) {
            (Some(c), b) if b.is_none_or(|b| c < b) => {
                o += &html_text(&rest[..c]);
                let after = &rest[c + 1..];
                match after.find('`') {
                    Some(e) => {
                        o += "<code>";
                        o += &html_text(&after[..e]);
                        o += "</code>";
                        rest = &after[e + 1..];
                    }
                    None => {
                        o += &html_text(&rest[c..]);
                        rest = "";
                    }
                }
            }
            (_, Some(b)) => {
                o += &html_text(&rest[..b]);
                let after = &rest[b + 2..];
                match after.find("**") {
                    Some(e) => {
                        o += "<strong>";
                        o += &html_inline(&after[..e]);
                        o += "</strong>";
                        rest = &after[e + 2..];
                    }
                    None => {
                        o += &html_text(&rest[b..]);
                        rest = "";
                    }
                }
            }
            _ => {
                o += &html_text(rest);
                rest = "";
            }
        }
    }
    o
}

const HTML_STYLE: &str = "body{font-family:sans-serif;max-width:1000px;margin:2em auto;\
padding:0 1em;color:#111;line-height:1.45}\
h1{font-size:1.6em}h2{font-size:1.3em;border-bottom:1px solid #ccc;padding-bottom:2px;\
margin-top:1.6em}h3{font-size:1.1em}\
table{border-collapse:collapse;margin:0.8em 0;font-size:0.9em}\
th,td{border:1px solid #bbb;padding:3px 7px;vertical-align:top}th{background:#eee}\
td.r{text-align:right;white-space:nowrap}\
code{background:#f2f2f2;padding:0 3px;font-size:0.95em}\
figure{margin:1.4em 0;page-break-inside:avoid}figure svg{width:100%;height:auto;\
border:1px solid #ddd}figcaption{font-size:0.9em;color:#333;margin-top:4px}\
@media print{body{max-width:none;margin:0}h2{page-break-after:avoid}}";

impl Doc {
    /// Markdown: figures as images referring to the SVG files beside the report.
    pub fn markdown(&self) -> String {
        let mut o = format!("# {}\n", md_cell(&self.title));
        for b in &self.blocks {
            o.push('\n');
            match b {
                Block::Heading(l, t) => {
                    let t = md_cell(t);
                    let _ = writeln!(o, "{} {t}", "#".repeat((*l).clamp(2, 6) as usize));
                }
                Block::Para(t) => {
                    let _ = writeln!(o, "{t}");
                }
                Block::List(items) => {
                    for i in items {
                        let _ = writeln!(o, "- {i}");
                    }
                }
                Block::Table { head, right, rows } => {
                    let h: Vec<String> = head.iter().map(|c| md_cell(c)).collect();
                    let _ = writeln!(o, "| {} |", h.join(" | "));
                    let al: Vec<&str> = (0..head.len())
                        .map(|i| {
                            if right.get(i).copied().unwrap_or(false) {
                                "---:"
                            } else {
                                "---"
                            }
                        })
                        .collect();
                    let _ = writeln!(o, "|{}|", al.join("|"));
                    for r in rows {
                        let cells: Vec<String> = r.iter().map(|c| md_cell(c)).collect();
                        let _ = writeln!(o, "| {} |", cells.join(" | "));
                    }
                }
                Block::Figure { file, caption, .. } => {
                    let _ = writeln!(o, "![{file}]({file})\n\n*{caption}*");
                }
            }
        }
        o
    }

    /// One HTML file, readable offline: no external style, script, font or image; the
    /// figures are inline SVG.
    pub fn html(&self) -> String {
        let pieces = self.html_pieces();
        // the inline SVGs are most of it: room for all at once
        let mut o = String::with_capacity(pieces.iter().map(|p| p.len()).sum());
        for p in &pieces {
            o += p;
        }
        o
    }

    /// [`Doc::html`] in pieces, one after the other: the text between the figures, and
    /// the figures' SVGs borrowed from their blocks (a report's file writer writes them
    /// as they are, without joining most of a report's bytes into one more buffer).
    pub fn html_pieces(&self) -> Vec<std::borrow::Cow<'_, str>> {
        use std::borrow::Cow;
        let mut pieces: Vec<Cow<'_, str>> = Vec::new();
        let mut o = String::with_capacity(1 << 16);
        o += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
        let _ = writeln!(o, "<title>{}</title>", html_text(&self.title));
        let _ = writeln!(o, "<style>{HTML_STYLE}</style>\n</head>\n<body>");
        let _ = writeln!(o, "<h1>{}</h1>", html_inline(&self.title));
        for b in &self.blocks {
            match b {
                Block::Heading(l, t) => {
                    let l = (*l).clamp(2, 6);
                    let _ = writeln!(o, "<h{l}>{}</h{l}>", html_inline(t));
                }
                Block::Para(t) => {
                    let _ = writeln!(o, "<p>{}</p>", html_inline(t));
                }
                Block::List(items) => {
                    o += "<ul>\n";
                    for i in items {
                        let _ = writeln!(o, "<li>{}</li>", html_inline(i));
                    }
                    o += "</ul>\n";
                }
                Block::Table { head, right, rows } => {
                    o += "<table>\n<tr>";
                    for h in head {
                        let _ = write!(o, "<th>{}</th>", html_inline(h));
                    }
                    o += "</tr>\n";
                    for r in rows {
                        o += "<tr>";
                        for (i, c) in r.iter().enumerate() {
                            let cls = if right.get(i).copied().unwrap_or(false) {
                                " class=\"r\""
                            } else {
                                ""
                            };
                            let _ = write!(o, "<td{cls}>{}</td>", html_inline(c));
                        }
                        o += "</tr>\n";
                    }
                    o += "</table>\n";
                }
                Block::Figure { file, caption, svg } => {
                    let id = file.trim_end_matches(".svg");
                    let _ = writeln!(o, "<figure id=\"{}\">", html_text(id));
                    pieces.push(Cow::Owned(std::mem::take(&mut o)));
                    pieces.push(Cow::Borrowed(svg.trim_end()));
                    let _ = writeln!(
                        o,
                        "\n<figcaption>{} (<code>{}</code>)</figcaption>\n</figure>",
                        html_inline(caption),
                        html_text(file)
                    );
                }
            }
        }
        o += "</body>\n</html>\n";
        pieces.push(Cow::Owned(o));
        pieces
    }
}
