//! Bounds on an input text, checked before serde_yaml sees it: its size, and how deeply its
//! lists and mappings nest. libyaml's scanner is quadratic in the nesting depth (200 000
//! `[` take minutes) and serde_yaml holds the whole document in memory, so both are
//! refused up front, by a cheap linear pre-scan, with a message that names the limit.

/// Largest input file (spec, design, sweep, ADC file) the tool reads: 4 MiB. The largest
/// file the tool writes is a few tens of kB.
pub const MAX_INPUT_BYTES: usize = 4 * 1024 * 1024;

/// Deepest nesting of lists and mappings (block indentation and flow brackets together)
/// in an input file. Real files nest at most 5 deep.
pub const MAX_NESTING_DEPTH: usize = 64;

/// The text without a leading UTF-8 byte order mark (it is not a line: line numbers are
/// unchanged).
pub(super) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The message of a file over `limit` bytes; `size` None: more than that was read.
pub(super) fn too_large(size: Option<u64>, limit: u64) -> String {
    let found = match size {
        Some(n) => format!("{n} bytes"),
        None => format!("more than {limit} bytes"),
    };
    let mib = 1u64 << 20;
    let named = if limit >= 1 << 30 && limit.is_multiple_of(1 << 30) {
        format!("{} GiB = ", limit >> 30)
    } else if limit.is_multiple_of(mib) {
        format!("{} MiB = ", limit / mib)
    } else {
        String::new()
    };
    format!("file too large: {found} (the limit is {named}{limit} bytes)")
}

/// Ok if the text is within [`MAX_INPUT_BYTES`] and [`MAX_NESTING_DEPTH`]; else the line
/// (1-based, where known) and the message.
pub(super) fn check(text: &str) -> Result<(), (Option<usize>, String)> {
    if text.len() > MAX_INPUT_BYTES {
        return Err((
            None,
            too_large(Some(text.len() as u64), MAX_INPUT_BYTES as u64),
        ));
    }
    if let Some((line, column, c)) = forbidden_char(text) {
        let what = if c == '\0' {
            "a NUL byte (U+0000)".to_string()
        } else {
            format!("the control character U+{:04X}", c as u32)
        };
        return Err((
            Some(line),
            format!("column {column}: {what}: YAML text may not hold control characters"),
        ));
    }
    match nesting_exceeded(text) {
        Some(line) => Err((
            Some(line),
            format!(
                "nested too deeply: more than {MAX_NESTING_DEPTH} levels of lists and mappings \
                 inside one another (at most {MAX_NESTING_DEPTH})"
            ),
        )),
        None => Ok(()),
    }
}

/// The first character YAML does not allow in a text (libyaml's reader refuses it: the C0
/// controls but tab, line feed and carriage return; DEL; the C1 controls but U+0085;
/// U+FFFE and U+FFFF), with its 1-based line and column (in characters).
pub(super) fn forbidden_char(text: &str) -> Option<(usize, usize, char)> {
    let allowed = |c: char| {
        matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{7e}' | '\u{85}')
            || ('\u{a0}'..='\u{fffd}').contains(&c)
            || c >= '\u{10000}'
    };
    let at = text.find(|c: char| !allowed(c))?;
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..at].chars().count() + 1;
    Some((line, column, text[at..].chars().next()?))
}

/// Scanner state carried from one line to the next.
#[derive(Default)]
struct Scan {
    /// Depth of flow collections (`[`, `{`) open.
    flow: usize,
    /// Inside a quoted scalar that goes on past the end of the line.
    quote: Option<char>,
    /// Inside a block scalar (`|`, `>`) introduced on a line with this indentation.
    block_scalar: Option<usize>,
    /// Columns of the open block collections (indentation, and compact `- ` nesting).
    stack: Vec<usize>,
    /// The indentation of this line, if deeper than the innermost open block collection:
    /// a new level once the line turns out to be a block entry (`- `, `? `, `key:`).
    pending: Option<usize>,
}

/// The first line (1-based) where the nesting exceeds [`MAX_NESTING_DEPTH`], or None.
///
/// A forgiving estimate, linear in the text: comments, quoted scalars, block scalars and
/// plain scalars in block context (`a [b`) are skipped; block levels are counted from the
/// indentation (and compact `- - x`), flow levels from the brackets. It may count a level
/// too few (harmless: serde_yaml's own recursion limit stays behind it), and counts a
/// level too many only in contrived text (a plain scalar's continuation line starting
/// with `[`).
pub(super) fn nesting_exceeded(text: &str) -> Option<usize> {
    let mut s = Scan::default();
    for (i, line) in split_lines(text).into_iter().enumerate() {
        if s.line(line) {
            return Some(i + 1);
        }
    }
    None
}

fn is_blank(c: char) -> bool {
    c == ' ' || c == '\t'
}

impl Scan {
    fn depth(&self) -> usize {
        self.stack.len() + self.flow
    }

    /// This line is a block entry: its indentation, if new, is a level.
    fn open_block(&mut self) {
        if let Some(c) = self.pending.take() {
            self.stack.push(c);
        }
    }

    /// Scan one line; true if the depth limit is exceeded on it.
    fn line(&mut self, line: &str) -> bool {
        let indent = line.len() - line.trim_start_matches(' ').len();
        let rest = &line[indent..];
        if let Some(n) = self.block_scalar {
            if rest.trim_start_matches(is_blank).is_empty() || indent > n {
                return false;
            }
            self.block_scalar = None;
        }
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        if self.quote.is_none() && self.flow == 0 {
            let body = rest.trim_start_matches(is_blank);
            if body.is_empty() || body.starts_with('#') || line.starts_with('%') {
                return false;
            }
            if line.starts_with("---") || line.starts_with("...") {
                // A document marker: a new top level.
                self.stack.clear();
                i = 3;
            } else {
                while self.stack.last().is_some_and(|&c| c > indent) {
                    self.stack.pop();
                }
                self.pending = (self.stack.last() != Some(&indent)).then_some(indent);
                i = indent;
                // Compact nesting: `- - x`, `? - x` (a list inside a list on one line).
                let indicator = |i: usize| {
                    chars.get(i).is_some_and(|&c| c == '-' || c == '?')
                        && chars.get(i + 1).is_none_or(|&n| is_blank(n))
                };
                while indicator(i) {
                    self.open_block();
                    i += 1;
                    while chars.get(i).is_some_and(|&n| is_blank(n)) {
                        i += 1;
                    }
                    if indicator(i) {
                        self.stack.push(i);
                    }
                }
            }
            if self.depth() > super::MAX_NESTING_DEPTH {
                return true;
            }
        }
        let exceeded = self.tokens(&chars[i.min(chars.len())..], indent);
        self.pending = None;
        exceeded || self.depth() > super::MAX_NESTING_DEPTH
    }

    /// The rest of a line, from a token boundary: quotes, comments, brackets.
    fn tokens(&mut self, chars: &[char], indent: usize) -> bool {
        let mut i = 0;
        // Where a token may start (line start, after a blank or a flow indicator).
        let mut at_start = true;
        let mut plain = false;
        while i < chars.len() {
            let c = chars[i];
            if let Some(q) = self.quote {
                if q == '"' && c == '\\' {
                    i += 2;
                    continue;
                }
                if c == q {
                    if q == '\'' && chars.get(i + 1) == Some(&'\'') {
                        i += 2;
                        continue;
                    }
                    self.quote = None;
                    at_start = false;
                }
                i += 1;
                continue;
            }
            let next_blank = chars.get(i + 1).is_none_or(|&n| is_blank(n));
            if is_blank(c) {
                at_start = true;
                i += 1;
                continue;
            }
            if c == '#' && at_start {
                return false;
            }
            if plain {
                // A plain scalar in block context ends at `: ` (it was a key).
                if c == ':' && next_blank {
                    plain = false;
                    self.open_block();
                }
                at_start = false;
                i += 1;
                continue;
            }
            let in_flow = self.flow > 0;
            match c {
                '[' | '{' if at_start || in_flow => {
                    self.flow += 1;
                    if self.depth() > super::MAX_NESTING_DEPTH {
                        return true;
                    }
                    at_start = true;
                }
                ']' | '}' if in_flow => {
                    self.flow -= 1;
                    at_start = self.flow > 0;
                }
                ',' if in_flow => at_start = true,
                ':' if in_flow => at_start = true,
                '"' | '\'' if at_start => self.quote = Some(c),
                '|' | '>' if at_start && !in_flow => {
                    let tail = &chars[i + 1..];
                    let ind = tail
                        .iter()
                        .take_while(|&&t| t == '+' || t == '-' || t.is_ascii_digit())
                        .count();
                    if tail.get(ind).is_none_or(|&t| is_blank(t)) {
                        self.block_scalar = Some(indent);
                        return false;
                    }
                    plain = true;
                }
                ':' if !in_flow && next_blank => self.open_block(),
                '-' | '?' if at_start && !in_flow && next_blank => {}
                _ => {
                    if at_start && !in_flow && !matches!(c, '&' | '!' | '*') {
                        plain = true;
                    }
                    at_start = false;
                }
            }
            i += 1;
        }
        false
    }
}

/// The lines of a text, split where libyaml (and so serde_yaml's error positions) counts a
/// line break: LF, CRLF, a lone CR (old Mac files), NEL, LS and PS. Like `str::lines`, a
/// final line break ends the last line rather than starting an empty one.
pub(super) fn split_lines(text: &str) -> Vec<&str> {
    let mut lines = Vec::new();
    let mut start = 0;
    let mut it = text.char_indices().peekable();
    while let Some((i, c)) = it.next() {
        let end = match c {
            '\r' if it.peek().is_some_and(|&(_, n)| n == '\n') => {
                it.next();
                i + 2
            }
            '\n' | '\r' | '\u{85}' | '\u{2028}' | '\u{2029}' => i + c.len_utf8(),
            _ => continue,
        };
        lines.push(&text[start..i]);
        start = end;
    }
    if start < text.len() {
        lines.push(&text[start..]);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deep(text: &str) -> Option<usize> {
        nesting_exceeded(text)
    }

    #[test]
    fn control_characters_are_found_with_line_and_column() {
        assert_eq!(forbidden_char("a: 1\tb\r\n# é\u{85}\u{feff}\n"), None);
        assert_eq!(
            forbidden_char("a: 1\nb: {K: 2,\0 T: 3}"),
            Some((2, 10, '\0'))
        );
        assert_eq!(forbidden_char("é\u{1b}"), Some((1, 2, '\u{1b}')));
        assert_eq!(forbidden_char("x\u{7f}"), Some((1, 2, '\u{7f}')));
        assert_eq!(forbidden_char("\u{ffff}"), Some((1, 1, '\u{ffff}')));
        let (line, m) = check("a: 1\nb: \"x\0\"\n").unwrap_err();
        assert_eq!(line, Some(2));
        assert!(m.starts_with("column 6: a NUL byte (U+0000)"), "{m}");
    }

    #[test]
    fn flow_and_block_depth() {
        let n = MAX_NESTING_DEPTH;
        assert_eq!(deep(&"[".repeat(n)), None);
        assert_eq!(deep(&"[".repeat(n + 1)), Some(1));
        assert_eq!(deep(&format!("a:\n  b: {}\n", "[".repeat(n - 2))), None);
        assert_eq!(deep(&format!("a:\n  b: {}\n", "[".repeat(n - 1))), Some(2));
        let block: String = (0..n)
            .map(|i| format!("{}k{i}:\n", " ".repeat(i)))
            .collect();
        assert_eq!(deep(&block), None);
        let block: String = (0..=n)
            .map(|i| format!("{}k{i}:\n", " ".repeat(i)))
            .collect();
        assert_eq!(deep(&block), Some(n + 1));
        assert_eq!(deep(&format!("{}x\n", "- ".repeat(n))), None);
        assert_eq!(deep(&format!("{}x\n", "- ".repeat(n + 1))), Some(1));
        assert_eq!(deep(&format!("a:\n{}x\n", "- ".repeat(n + 1))), Some(2));
        // Siblings and dedents do not add up.
        let flat: String = (0..1000).map(|i| format!("k{i}:\n  a: [[1]]\n")).collect();
        assert_eq!(deep(&flat), None);
    }

    #[test]
    fn brackets_in_scalars_and_comments_do_not_count() {
        let b = "[".repeat(2 * MAX_NESTING_DEPTH);
        for text in [
            format!("name: a {b}\n"),
            format!("name: '{b}'\n"),
            format!("name: \"{b}\\\"\"\n"),
            format!("name: \"x\n  {b}\"\n"),
            format!("name: x # {b}\n"),
            format!("# {b}\n"),
            format!("note: |\n  {b}\n  {b}\nname: x\n"),
            format!("l: ['{b}', \"{b}\"] # {b}\n"),
        ] {
            assert_eq!(deep(&text), None, "{text}");
        }
    }

    #[test]
    fn size_and_bom() {
        assert!(check(&" ".repeat(MAX_INPUT_BYTES)).is_ok());
        let e = check(&" ".repeat(MAX_INPUT_BYTES + 1)).unwrap_err();
        assert!(e.1.contains("4 MiB"), "{}", e.1);
        assert_eq!(strip_bom("\u{feff}a: 1"), "a: 1");
        assert_eq!(strip_bom("a: 1"), "a: 1");
    }
}
