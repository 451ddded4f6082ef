//! Quoting of text pasted into generated files and terminal output, one function per
//! target: Python and MATLAB string literals and comments, Markdown text and table cells,
//! CSV cells, HTML text, JSON inside an HTML script element, and terminal lines. Each takes any string (the parsers already restrict
//! names to a safe set; this is the second line of defence) and returns text that the
//! target reads back as the same characters, never as code, markup or a new line.

use std::fmt::Write as _;

/// Whether a character must be escaped in a line of generated text: control characters
/// (C0, DEL, C1), Unicode line and paragraph separators, and the invisible format
/// characters that reorder or hide text (bidirectional overrides and isolates, zero-width
/// characters, the byte order mark).
fn hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{200B}'..='\u{200F}'
                | '\u{2028}'..='\u{202E}'
                | '\u{2060}'..='\u{2069}'
                | '\u{FEFF}'
        )
}

/// `\u{XXXX}`: a visible stand-in for a hidden character.
fn braced(c: char) -> String {
    format!("\\u{{{:04X}}}", c as u32)
}

/// A Python string literal (double quotes) reading back as `s`: ASCII only, `\` and `"`
/// escaped, every other non-printable or non-ASCII character as `\xNN`, `\uNNNN` or
/// `\UNNNNNNNN`.
pub fn python_str(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 2);
    o.push('"');
    for c in s.chars() {
        match c {
            '\\' => o.push_str("\\\\"),
            '"' => o.push_str("\\\""),
            ' '..='~' => o.push(c),
            c if (c as u32) < 0x100 => {
                let _ = write!(o, "\\x{:02x}", c as u32);
            }
            c if (c as u32) < 0x10000 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => {
                let _ = write!(o, "\\U{:08x}", c as u32);
            }
        }
    }
    o.push('"');
    o
}

/// Text for the inside of a comment line: printable ASCII kept, `\` doubled, anything else
/// (line breaks, control and non-ASCII characters) as `\u{XXXX}`, so that the comment
/// cannot end early nor hide text.
fn comment_text(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => o.push_str("\\\\"),
            ' '..='~' => o.push(c),
            c => o.push_str(&braced(c)),
        }
    }
    o
}

/// A Python comment line `# TEXT` (no newline): see [`comment_text`]. An encoding
/// declaration (`coding:` / `coding=`, PEP 263) is broken up, as Python would obey one in
/// the first two lines.
pub fn python_comment(s: &str) -> String {
    let t = comment_text(s)
        .replace("coding:", "coding\\u{3A}")
        .replace("coding=", "coding\\u{3D}");
    format!("# {t}")
}

/// A MATLAB character-vector literal reading back as `s`: `'...'` with `'` doubled; where
/// `s` has characters outside printable ASCII, a concatenation `['ab' char(10) 'c']`.
pub fn matlab_str(s: &str) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut run = String::new();
    for c in s.chars() {
        match c {
            '\'' => run.push_str("''"),
            ' '..='~' => run.push(c),
            c => {
                if !run.is_empty() {
                    parts.push(format!("'{run}'"));
                    run.clear();
                }
                parts.push(format!("char({})", c as u32));
            }
        }
    }
    if parts.is_empty() {
        return format!("'{run}'");
    }
    if !run.is_empty() {
        parts.push(format!("'{run}'"));
    }
    format!("[{}]", parts.join(" "))
}

/// A MATLAB comment line `% TEXT` (no newline): see [`comment_text`]. The space after `%`
/// keeps the line from being `%{` or `%}`, which open and close a block comment.
pub fn matlab_comment(s: &str) -> String {
    format!("% {}", comment_text(s))
}

/// A C comment `/* TEXT */` (no newline): see [`comment_text`], with `*/` and `/*` broken
/// up (`*\/`, `/\*`) so that the comment cannot end early nor nest, and `??` as `?\?`
/// (no trigraph).
pub fn c_comment(s: &str) -> String {
    let t = comment_text(s)
        .replace("*/", "*\\/")
        .replace("/*", "/\\*")
        .replace("??", "?\\?");
    format!("/* {t} */")
}

/// Plain text for Markdown (a table cell, a heading, a list item): `\`, `|`, `` ` ``, `*`,
/// `_`, `[`, `]`, `<`, `>` and `&` backslash-escaped (`&` as `&amp;`), line breaks and
/// other hidden characters as `\u{XXXX}`. The text renders as itself, on one line.
pub fn md_text(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' | '|' | '`' | '*' | '_' | '[' | ']' | '<' | '>' => {
                o.push('\\');
                o.push(c);
            }
            '&' => o.push_str("&amp;"),
            c if hidden(c) => o.push_str(&braced(c)),
            c => o.push(c),
        }
    }
    o
}

/// A table cell or heading of text that may carry the reports' inline marks (`code`,
/// **bold**): `|` escaped, line breaks as spaces, other hidden characters as `\u{XXXX}`;
/// the marks kept.
pub fn md_cell(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '|' => o.push_str("\\|"),
            '\n' | '\r' => o.push(' '),
            c if hidden(c) => o.push_str(&braced(c)),
            c => o.push(c),
        }
    }
    o
}

/// `s` as a Markdown code span where it is safe in one (no backtick, `|` or hidden
/// character), else as plain [`md_text`].
pub fn md_code(s: &str) -> String {
    if s.is_empty() || s.contains(['`', '|']) || s.chars().any(hidden) {
        md_text(s)
    } else {
        format!("`{s}`")
    }
}

/// A CSV cell of text (RFC 4180): a cell starting with `=`, `+`, `-`, `@`, a tab or a
/// carriage return gets a leading `'` (so that spreadsheets do not run it as a formula);
/// a cell with `,`, `"`, a line break or a leading or trailing space is quoted, `"`
/// doubled. For text cells only: a negative number would get the `'` too.
pub fn csv_cell(s: &str) -> String {
    let guarded = if s.starts_with(['=', '+', '-', '@', '\t', '\r']) {
        format!("'{s}")
    } else {
        s.to_string()
    };
    let needs_quotes = guarded.contains([',', '"', '\n', '\r'])
        || guarded.starts_with(' ')
        || guarded.ends_with(' ');
    if needs_quotes {
        format!("\"{}\"", guarded.replace('"', "\"\""))
    } else {
        guarded
    }
}

/// Text for a terminal line: control characters (escape sequences, line breaks, carriage
/// returns, backspaces), line separators and invisible reordering characters as
/// `\u{XXXX}`, and `\` doubled, so that what is shown is unambiguous and one line.
pub fn terminal(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => o.push_str("\\\\"),
            c if hidden(c) => o.push_str(&braced(c)),
            c => o.push(c),
        }
    }
    o
}

/// `s` as one word of a POSIX shell command line, standing for exactly the bytes of `s`.
///
/// Words of only `[A-Za-z0-9/._+:=@,-]` that do not start with `-` or `=` are left bare;
/// everything else is single-quoted, a `'` inside written `'\''`. Inside single quotes the
/// shell interprets nothing (no `$`, backquote, backslash, glob or newline is special), so
/// the word cannot end early or run anything. The empty string is `''`.
pub fn shell_word(s: &str) -> String {
    let bare = !s.is_empty()
        && !s.starts_with(['-', '='])
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._+:=@,-".contains(c));
    if bare {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// A text inside a `#` comment of a shell script or YAML file: as [`terminal`], so no
/// character of it can end the comment's line and start a command or a key.
pub fn shell_comment(s: &str) -> String {
    terminal(s)
}

/// Text for HTML element content or a double- or single-quoted attribute value: `&`, `<`,
/// `>`, `"` and `'` as character references; hidden characters (controls, line and
/// paragraph separators, bidirectional overrides) as `\u{XXXX}`. The text shows as
/// itself and can open no element, end no attribute.
pub fn html_text(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c if hidden(c) => o.push_str(&braced(c)),
            c => o.push(c),
        }
    }
    o
}

/// JSON text (as serde_json writes it) made safe inside an HTML `<script>` element: `<`,
/// `>` and `&` as `\u003c`, `\u003e`, `\u0026`, and U+2028, U+2029 as `\u2028`,
/// `\u2029`. Inside a JSON string these escapes read back as the same characters, and
/// JSON has none of them outside strings, so `JSON.parse` of the element's text gives the
/// same value; no `</script`, `<!--` or `]]>` can appear, so nothing ends the element or
/// starts markup, and a JavaScript parser sees no line terminator inside a string.
pub fn json_in_script(json: &str) -> String {
    let mut o = String::with_capacity(json.len());
    for c in json.chars() {
        match c {
            '<' => o.push_str("\\u003c"),
            '>' => o.push_str("\\u003e"),
            '&' => o.push_str("\\u0026"),
            '\u{2028}' => o.push_str("\\u2028"),
            '\u{2029}' => o.push_str("\\u2029"),
            c => o.push(c),
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A C comment cannot be closed, nested or spliced from its text, and hides nothing.
    #[test]
    fn c_comment_stays_one_comment() {
        let c = c_comment("x */ int main(void){return 3;} /* ??/ \\ \u{202E}\n");
        assert!(c.starts_with("/* ") && c.ends_with(" */"), "{c}");
        assert_eq!(c.matches("*/").count(), 1, "{c}");
        assert_eq!(c.matches("/*").count(), 1, "{c}");
        assert!(
            !c.contains("??") && !c.contains('\n') && !c.contains('\u{202E}'),
            "{c}"
        );
        assert!(c.contains("int main(void){return 3;}"), "{c}");
        assert_eq!(c_comment("/*/"), "/* /\\*\\/ */");
    }

    /// Strings a name could hold if the parser let it through.
    const HOSTILE: &[&str] = &[
        "a\nb",
        "a\r\nb",
        "back\\slash",
        "\"double\"",
        "'single'",
        "100 %",
        "x]]y",
        "[[x",
        "МГ-4 ü",
        "\u{1b}[31mred\u{1b}[0m",
        "nul\0byte",
        "tab\there",
        "rtl\u{202E}txt",
        "line\u{2028}sep",
        "emoji 🙂",
        "%{",
        "}",
        "coding: rot13",
        "`code` | pipe",
        "=1+2",
        "",
    ];

    /// Decode a Python literal made by `python_str` (the escapes it writes).
    fn unpython(lit: &str) -> String {
        let body = lit.strip_prefix('"').unwrap().strip_suffix('"').unwrap();
        let mut out = String::new();
        let mut it = body.chars();
        while let Some(c) = it.next() {
            if c != '\\' {
                assert!(c != '"' && (' '..='~').contains(&c), "{lit}");
                out.push(c);
                continue;
            }
            let n = match it.next().unwrap() {
                '\\' => {
                    out.push('\\');
                    continue;
                }
                '"' => {
                    out.push('"');
                    continue;
                }
                'x' => 2,
                'u' => 4,
                'U' => 8,
                e => panic!("escape {e} in {lit}"),
            };
            let hex: String = (0..n).map(|_| it.next().unwrap()).collect();
            out.push(char::from_u32(u32::from_str_radix(&hex, 16).unwrap()).unwrap());
        }
        out
    }

    /// Decode a MATLAB expression made by `matlab_str`.
    fn unmatlab(lit: &str) -> String {
        let body = lit
            .strip_prefix('[')
            .and_then(|b| b.strip_suffix(']'))
            .unwrap_or(lit);
        let mut out = String::new();
        let mut rest = body;
        while !rest.is_empty() {
            rest = rest.trim_start_matches(' ');
            if let Some(r) = rest.strip_prefix("char(") {
                let (n, r) = r.split_once(')').unwrap();
                out.push(char::from_u32(n.parse().unwrap()).unwrap());
                rest = r;
            } else {
                let r = rest.strip_prefix('\'').unwrap();
                let mut i = 0;
                let b = r.as_bytes();
                loop {
                    if b[i] == b'\'' {
                        if b.get(i + 1) == Some(&b'\'') {
                            out.push('\'');
                            i += 2;
                            continue;
                        }
                        break;
                    }
                    assert!((b' '..=b'~').contains(&b[i]), "{lit}");
                    out.push(b[i] as char);
                    i += 1;
                }
                rest = &r[i + 1..];
            }
        }
        out
    }

    #[test]
    fn python_literals_read_back_and_stay_ascii() {
        for s in HOSTILE {
            let lit = python_str(s);
            assert!(lit.is_ascii() && !lit.contains('\n'), "{lit}");
            assert_eq!(unpython(&lit), *s, "{lit}");
        }
        assert_eq!(python_str("a\nb\\\""), r#""a\x0ab\\\"""#);
        assert_eq!(python_str("MG-4 #1"), "\"MG-4 #1\"");
    }

    #[test]
    fn matlab_literals_read_back() {
        for s in HOSTILE {
            let lit = matlab_str(s);
            assert!(lit.is_ascii() && !lit.contains('\n'), "{lit}");
            assert_eq!(unmatlab(&lit), *s, "{lit}");
        }
        assert_eq!(matlab_str("it's"), "'it''s'");
        assert_eq!(matlab_str("a\nb"), "['a' char(10) 'b']");
        assert_eq!(matlab_str("é"), "[char(233)]");
        assert_eq!(matlab_str(""), "''");
    }

    #[test]
    fn comments_stay_one_line() {
        for s in HOSTILE {
            for c in [python_comment(s), matlab_comment(s)] {
                assert!(c.is_ascii(), "{c}");
                assert!(!c.contains(['\n', '\r', '\0', '\u{1b}']), "{c}");
                assert!(c.starts_with("# ") || c.starts_with("% "), "{c}");
                let t = c.trim();
                assert!(t != "%{" && t != "%}", "{c}");
            }
        }
        assert_eq!(python_comment("a\nb"), "# a\\u{000A}b");
        assert_eq!(matlab_comment("50 % \\ x"), "% 50 % \\\\ x");
        assert!(!python_comment("-*- coding: rot13 -*-").contains("coding:"));
    }

    #[test]
    fn markdown_text_is_one_inert_line() {
        for s in HOSTILE {
            for t in [md_text(s), md_cell(s)] {
                assert!(!t.contains(['\n', '\r', '\u{1b}', '\u{202E}']), "{t}");
                // Every `|` is escaped.
                assert!(!t.replace("\\|", "").contains('|'), "{t}");
            }
            let t = md_text(s);
            assert!(!t.replace("\\`", "").contains('`'), "{t}");
        }
        assert_eq!(md_text("a|b `c` <d>"), "a\\|b \\`c\\` \\<d\\>");
        assert_eq!(md_text("MG-4 #1 (x)"), "MG-4 #1 (x)");
        assert_eq!(md_cell("`MG-4` | x\ny\u{1b}"), "`MG-4` \\| x y\\u{001B}");
        assert_eq!(md_code("mg4_comp"), "`mg4_comp`");
        assert_eq!(md_code("a`b"), "a\\`b");
        assert_eq!(md_code("a\nb"), "a\\u{000A}b");
    }

    #[test]
    fn csv_cells_are_inert() {
        assert_eq!(csv_cell("MG-4"), "MG-4");
        assert_eq!(csv_cell("=1+2"), "'=1+2");
        assert_eq!(csv_cell("+1"), "'+1");
        assert_eq!(csv_cell("-1"), "'-1");
        assert_eq!(csv_cell("@SUM(A1)"), "'@SUM(A1)");
        assert_eq!(csv_cell("\tx"), "'\tx");
        assert_eq!(csv_cell("\rx"), "\"'\rx\"");
        assert_eq!(csv_cell("a,b"), "\"a,b\"");
        assert_eq!(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(csv_cell("a\nb"), "\"a\nb\"");
        assert_eq!(csv_cell("=HYPERLINK(\"x\")"), "\"'=HYPERLINK(\"\"x\"\")\"");
    }

    #[test]
    fn terminal_text_has_no_controls() {
        for s in HOSTILE {
            let t = terminal(s);
            assert!(!t.chars().any(hidden), "{t:?}");
        }
        assert_eq!(terminal("\u{1b}[31mred"), "\\u{001B}[31mred");
        assert_eq!(terminal("a\nb\\"), "a\\u{000A}b\\\\");
        assert_eq!(terminal("МГ-4 🙂"), "МГ-4 🙂");
    }

    #[test]
    fn shell_words_stay_bare_or_are_single_quoted() {
        assert_eq!(shell_word("/usr/bin/dtg-synth"), "/usr/bin/dtg-synth");
        assert_eq!(shell_word("a,b:c@d+e=f"), "a,b:c@d+e=f");
        assert_eq!(shell_word(""), "''");
        assert_eq!(shell_word("a b"), "'a b'");
        assert_eq!(shell_word("-rf"), "'-rf'");
        assert_eq!(shell_word("it's"), r"'it'\''s'");
        assert_eq!(shell_word("x;rm -rf /"), "'x;rm -rf /'");
        assert_eq!(shell_word("a\nb"), "'a\nb'");
        assert_eq!(shell_word("$(id)`id`\\"), "'$(id)`id`\\'");
        assert_eq!(shell_word("Kreisel-ü"), "'Kreisel-ü'");
    }

    #[test]
    fn shell_comments_hold_no_line_break() {
        assert_eq!(shell_comment("a\nb\r\\"), "a\\u{000A}b\\u{000D}\\\\");
        assert_eq!(shell_comment("MG-4 #1 (ü)"), "MG-4 #1 (ü)");
    }

    #[test]
    fn html_text_escapes_markup() {
        assert_eq!(
            html_text("a<b>&\"c'\u{202E}"),
            "a&lt;b&gt;&amp;&quot;c&#39;\\u{202E}"
        );
    }

    #[test]
    fn json_in_script_cannot_end_the_element() {
        let v = serde_json::json!({"name": "</script><script>alert(1)</script>\u{2028}<!--&"});
        let e = json_in_script(&serde_json::to_string(&v).unwrap());
        assert!(
            !e.contains('<') && !e.contains('>') && !e.contains('&'),
            "{e}"
        );
        assert!(!e.contains('\u{2028}'));
        let back: serde_json::Value = serde_json::from_str(&e).unwrap();
        assert_eq!(back, v);
    }
}
