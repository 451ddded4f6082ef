//! The line of a dotted key path in the YAML text (serde_yaml's values carry no positions).

/// Finds the line of a key path in the text: block mappings (`loop:` then indented
/// `K: 0.3`), flow mappings (`loop: {K: 0.3}`, possibly over several lines) and mixtures.
/// Best effort and never panics: anchors, tags and comments are skipped; what it does not
/// understand (keys inside sequences, complex keys) it reports as not found.
pub(super) struct Locator<'a> {
    pub(super) lines: Vec<&'a str>,
}

/// Where the value of a key is: an indented block of lines, or a flow collection starting
/// at (line, byte column).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Region {
    Block { start: usize, end: usize },
    Flow { line: usize, col: usize },
}

#[derive(Debug, Clone, PartialEq)]
pub(super) enum Tok {
    Open(char),
    Close,
    Comma,
    Colon,
    Scalar(String),
}

impl<'a> Locator<'a> {
    pub(super) fn new(text: &'a str) -> Self {
        let mut lines = split_lines(text);
        if let Some(first) = lines.first_mut() {
            *first = first.strip_prefix('\u{feff}').unwrap_or(first);
        }
        Self { lines }
    }

    /// 1-based line of the key at `path`; if a key on the way is not found, the line of
    /// the deepest ancestor that is; None for an empty path or nothing found.
    pub(super) fn line(&self, path: &[String]) -> Option<usize> {
        let mut region = self.root_region()?;
        let mut found = None;
        for (i, key) in path.iter().enumerate() {
            let hit = match region {
                Region::Block { start, end } => self.find_in_block(start, end, key, 0),
                Region::Flow { line, col } => self.find_in_flow(line, col, key, 0),
            };
            let Some((line, child)) = hit else { break };
            found = Some(line + 1);
            if i + 1 < path.len() {
                match child {
                    Some(c) => region = c,
                    None => break,
                }
            }
        }
        found
    }

    /// 1-based line of the second occurrence of `key` in the mapping at `parent` (for
    /// duplicate keys).
    pub(super) fn second_occurrence(&self, parent: &[String], key: &str) -> Option<usize> {
        let mut region = self.root_region()?;
        for k in parent {
            let (_, child) = match region {
                Region::Block { start, end } => self.find_in_block(start, end, k, 0)?,
                Region::Flow { line, col } => self.find_in_flow(line, col, k, 0)?,
            };
            region = child?;
        }
        let (line, _) = match region {
            Region::Block { start, end } => self.find_in_block(start, end, key, 1)?,
            Region::Flow { line, col } => self.find_in_flow(line, col, key, 1)?,
        };
        Some(line + 1)
    }

    /// 1-based line of the first line with content.
    pub(super) fn first_content_line(&self) -> Option<usize> {
        (0..self.lines.len())
            .find(|&i| self.content(i).is_some())
            .map(|i| i + 1)
    }

    /// The line without its comment and trailing blanks, or None if it has no content
    /// (blank, comment, document marker or directive).
    pub(super) fn content(&self, i: usize) -> Option<&'a str> {
        let line = *self.lines.get(i)?;
        let c = strip_comment(line).trim_end();
        let t = c.trim_start();
        if t.is_empty() || line.starts_with('%') {
            return None;
        }
        if (c.starts_with("---") || c.starts_with("...")) && c[3..].trim().is_empty() {
            return None;
        }
        Some(c)
    }

    pub(super) fn root_region(&self) -> Option<Region> {
        let first = (0..self.lines.len()).find(|&i| self.content(i).is_some())?;
        let c = self.content(first)?;
        let body = c.strip_prefix("--- ").unwrap_or(c).trim_start();
        if body.starts_with('{') {
            let line = self.lines.get(first)?;
            return Some(Region::Flow {
                line: first,
                col: offset_in(line, body),
            });
        }
        Some(Region::Block {
            start: first,
            end: self.lines.len(),
        })
    }

    /// A key of the block mapping in lines [start, end): its line and its value's region.
    pub(super) fn find_in_block(
        &self,
        start: usize,
        end: usize,
        key: &str,
        mut skip: usize,
    ) -> Option<(usize, Option<Region>)> {
        let end = end.min(self.lines.len());
        let first = (start..end).find(|&i| self.content(i).is_some())?;
        let bi = indent(self.content(first)?);
        for i in first..end {
            let Some(c) = self.content(i) else { continue };
            let ind = indent(c);
            if ind < bi {
                break;
            }
            if ind > bi {
                continue;
            }
            let body = c.get(bi..)?;
            let Some((k, rest)) = block_key(body) else {
                continue;
            };
            if k != key {
                continue;
            }
            if skip > 0 {
                skip -= 1;
                continue;
            }
            let rest = skip_properties(rest.trim());
            let child = if rest.is_empty() {
                // The value is the indented block below (or a sequence at the same indent).
                let mut j = i + 1;
                while j < end {
                    if let Some(cj) = self.content(j) {
                        let ij = indent(cj);
                        if ij < bi || (ij == bi && !cj.trim_start().starts_with('-')) {
                            break;
                        }
                    }
                    j += 1;
                }
                Some(Region::Block {
                    start: i + 1,
                    end: j,
                })
            } else if rest.starts_with('{') || rest.starts_with('[') {
                let line = self.lines.get(i)?;
                Some(Region::Flow {
                    line: i,
                    col: offset_in(line, rest),
                })
            } else {
                None
            };
            return Some((i, child));
        }
        None
    }

    /// A key of the flow mapping starting at (line, col): its line and its value's region.
    pub(super) fn find_in_flow(
        &self,
        line: usize,
        col: usize,
        key: &str,
        mut skip: usize,
    ) -> Option<(usize, Option<Region>)> {
        let toks = self.flow_tokens(line, col);
        if !matches!(toks.first(), Some((Tok::Open('{'), _, _))) {
            return None;
        }
        let mut depth = 0usize;
        let mut expecting_key = false;
        for (t, (tok, tl, _)) in toks.iter().enumerate() {
            match tok {
                Tok::Open(_) => {
                    depth += 1;
                    expecting_key = depth == 1;
                }
                Tok::Close => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        break;
                    }
                }
                Tok::Comma => {
                    if depth == 1 {
                        expecting_key = true;
                    }
                }
                Tok::Colon => {
                    if depth == 1 {
                        expecting_key = false;
                    }
                }
                Tok::Scalar(s) => {
                    if depth == 1 && expecting_key {
                        expecting_key = false;
                        let colon = matches!(toks.get(t + 1), Some((Tok::Colon, _, _)));
                        if colon && s == key && skip > 0 {
                            skip -= 1;
                        } else if colon && s == key {
                            let child = match toks.get(t + 2) {
                                Some((Tok::Open(_), l, c)) => {
                                    Some(Region::Flow { line: *l, col: *c })
                                }
                                _ => None,
                            };
                            return Some((*tl, child));
                        }
                    }
                }
            }
        }
        None
    }

    /// Tokens of the flow collection starting at (line, col), up to its closing bracket,
    /// each with its line and byte column.
    pub(super) fn flow_tokens(&self, line: usize, col: usize) -> Vec<(Tok, usize, usize)> {
        let mut toks = Vec::new();
        let mut depth = 0usize;
        for li in line..self.lines.len() {
            let Some(&text) = self.lines.get(li) else {
                break;
            };
            let chars: Vec<(usize, char)> = text.char_indices().collect();
            let mut j = if li == line {
                chars
                    .iter()
                    .position(|&(b, _)| b >= col)
                    .unwrap_or(chars.len())
            } else {
                0
            };
            let at = |k: usize| chars.get(k).map(|&(_, c)| c);
            let flow_end = |c: Option<char>| {
                matches!(c, None | Some(' ' | '\t' | ',' | '[' | ']' | '{' | '}'))
            };
            while j < chars.len() {
                let (b, c) = chars[j];
                match c {
                    ' ' | '\t' => j += 1,
                    '#' if j == 0 || matches!(at(j - 1), Some(' ' | '\t')) => break,
                    '{' | '[' => {
                        toks.push((Tok::Open(c), li, b));
                        depth += 1;
                        j += 1;
                    }
                    '}' | ']' => {
                        toks.push((Tok::Close, li, b));
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            return toks;
                        }
                        j += 1;
                    }
                    ',' => {
                        toks.push((Tok::Comma, li, b));
                        j += 1;
                    }
                    ':' if flow_end(at(j + 1)) => {
                        toks.push((Tok::Colon, li, b));
                        j += 1;
                    }
                    '"' | '\'' => {
                        let mut s = String::new();
                        let mut k = j + 1;
                        while let Some(ch) = at(k) {
                            if c == '"' && ch == '\\' {
                                if let Some(e) = at(k + 1) {
                                    s.push(e);
                                }
                                k += 2;
                                continue;
                            }
                            if ch == c {
                                if c == '\'' && at(k + 1) == Some('\'') {
                                    s.push('\'');
                                    k += 2;
                                    continue;
                                }
                                break;
                            }
                            s.push(ch);
                            k += 1;
                        }
                        toks.push((Tok::Scalar(s), li, b));
                        j = k + 1;
                        // A colon right after a quoted key is a value indicator.
                        if at(j) == Some(':') {
                            toks.push((Tok::Colon, li, chars.get(j).map_or(b, |p| p.0)));
                            j += 1;
                        }
                    }
                    _ => {
                        let mut k = j;
                        while let Some(ch) = at(k) {
                            if matches!(ch, ',' | '[' | ']' | '{' | '}') {
                                break;
                            }
                            if ch == ':' && flow_end(at(k + 1)) {
                                break;
                            }
                            if ch == '#' && matches!(at(k.wrapping_sub(1)), Some(' ' | '\t')) {
                                break;
                            }
                            k += 1;
                        }
                        let s: String = chars[j..k].iter().map(|&(_, c)| c).collect();
                        let s = skip_properties(s.trim());
                        toks.push((Tok::Scalar(s.to_string()), li, b));
                        j = k.max(j + 1);
                    }
                }
            }
        }
        toks
    }
}

/// From serde_yaml's message `[path: ]duplicate entry with key "K"[ at ...]`: the path of
/// the mapping and the key (None for paths through sequences or unusual keys).
pub(super) fn duplicate_key(message: &str) -> Option<(Vec<String>, String)> {
    const MARK: &str = "duplicate entry with key \"";
    let at = message.find(MARK)?;
    let prefix = message.get(..at)?;
    let rest = message.get(at + MARK.len()..)?;
    let key = rest.get(..rest.find('"')?)?;
    if key.contains('\\') {
        return None;
    }
    let path = match prefix.strip_suffix(": ") {
        Some(p) if !p.is_empty() => {
            if p.contains(['[', ']']) {
                return None;
            }
            p.split('.').map(str::to_string).collect()
        }
        _ if prefix.is_empty() => Vec::new(),
        _ => return None,
    };
    Some((path, key.to_string()))
}

/// Byte offset of `inner` (a subslice of `outer`) in `outer`; 0 if it is not one.
pub(super) fn offset_in(outer: &str, inner: &str) -> usize {
    let (o, i) = (outer.as_ptr() as usize, inner.as_ptr() as usize);
    if i >= o && i <= o + outer.len() {
        i - o
    } else {
        0
    }
}

pub(super) fn indent(line: &str) -> usize {
    line.len() - line.trim_start_matches(' ').len()
}

/// The line without a trailing `# comment` (a `#` at the start or after a blank, outside
/// quotes).
pub(super) fn strip_comment(line: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut prev: Option<char> = None;
    let mut iter = line.char_indices().peekable();
    while let Some((b, c)) = iter.next() {
        match quote {
            Some('"') => {
                if c == '\\' {
                    iter.next();
                } else if c == '"' {
                    quote = None;
                }
            }
            Some(_) => {
                if c == '\'' {
                    if matches!(iter.peek(), Some((_, '\''))) {
                        iter.next();
                    } else {
                        quote = None;
                    }
                }
            }
            None => {
                let token_start = matches!(prev, None | Some(' ' | '\t' | '{' | '[' | ',' | ':'));
                if (c == '"' || c == '\'') && token_start {
                    quote = Some(c);
                } else if c == '#' && matches!(prev, None | Some(' ' | '\t')) {
                    return &line[..b];
                }
            }
        }
        prev = Some(c);
    }
    line
}

/// Skip anchors (`&a`) and tags (`!t`) in front of a value.
pub(super) fn skip_properties(mut s: &str) -> &str {
    while s.starts_with('&') || s.starts_with('!') {
        s = match s.find([' ', '\t']) {
            Some(p) => s[p..].trim_start(),
            None => "",
        };
    }
    s
}

/// A block mapping key at the start of `body`: the key and the text after its colon.
pub(super) fn block_key(body: &str) -> Option<(String, &str)> {
    if body.starts_with("- ") || body == "-" || body.starts_with('?') {
        return None;
    }
    let colon_ok = |rest: &str| rest.is_empty() || rest.starts_with([' ', '\t']);
    if let Some(q) = body.chars().next().filter(|&c| c == '"' || c == '\'') {
        let mut key = String::new();
        let mut iter = body.char_indices().skip(1).peekable();
        while let Some((b, c)) = iter.next() {
            if q == '"' && c == '\\' {
                if let Some((_, e)) = iter.next() {
                    key.push(e);
                }
                continue;
            }
            if c == q {
                if q == '\'' && matches!(iter.peek(), Some((_, '\''))) {
                    iter.next();
                    key.push('\'');
                    continue;
                }
                let after = body.get(b + 1..)?.trim_start();
                let rest = after.strip_prefix(':')?;
                return colon_ok(rest).then_some((key, rest));
            }
            key.push(c);
        }
        return None;
    }
    if body.starts_with(['{', '[']) {
        return None;
    }
    let mut search = 0;
    while let Some(p) = body.get(search..).and_then(|s| s.find(':')) {
        let pos = search + p;
        let rest = body.get(pos + 1..)?;
        if colon_ok(rest) {
            let key = skip_properties(body.get(..pos)?.trim_end());
            return Some((key.to_string(), rest));
        }
        search = pos + 1;
    }
    None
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

/// Lines (1-based, [first, end)) of the block-style items `- ...` of the top-level list
/// `key:` (empty for a flow-style list).
pub(super) fn block_items(text: &str, key: &str) -> Vec<(usize, usize)> {
    let lines = split_lines(text);
    let Some(start) = lines.iter().position(|l| l.starts_with(&format!("{key}:"))) else {
        return Vec::new();
    };
    let mut starts = Vec::new();
    let mut end = lines.len();
    let mut item_indent: Option<usize> = None;
    for (j, l) in lines.iter().enumerate().skip(start + 1) {
        let body = strip_comment(l);
        if body.trim().is_empty() {
            continue;
        }
        let ind = indent(l);
        if ind == 0 && !body.trim_start().starts_with('-') {
            end = j;
            break;
        }
        if body.trim_start().starts_with('-') && item_indent.is_none_or(|i| ind <= i) {
            item_indent = Some(ind);
            starts.push(j + 1);
        }
    }
    let mut v = Vec::new();
    for (k, &s0) in starts.iter().enumerate() {
        let s1 = starts.get(k + 1).copied().unwrap_or(end + 1);
        v.push((s0, s1));
    }
    v
}

/// The first line in [lo, hi) (1-based) where `key:` appears as a key.
pub(super) fn key_line_in(text: &str, lo: usize, hi: usize, key: &str) -> Option<usize> {
    let pat = format!("{key}:");
    split_lines(text)
        .into_iter()
        .enumerate()
        .skip(lo.saturating_sub(1))
        .take(hi.saturating_sub(lo))
        .find(|(_, l)| {
            let b = strip_comment(l);
            b.match_indices(&pat).any(|(at, _)| {
                at == 0
                    || b[..at]
                        .chars()
                        .last()
                        .is_some_and(|c| c == ' ' || c == '{' || c == ',' || c == '-')
            })
        })
        .map(|(j, _)| j + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(super) fn line(text: &str, path: &str) -> Option<usize> {
        let p: Vec<String> = path.split('.').map(str::to_string).collect();
        Locator::new(text).line(&p)
    }

    #[test]
    pub(super) fn locates_block_and_flow_keys() {
        let text = "# comment\nname: x   # a comment\ngyro:\n  A: 1 # c\n  \"H\": 2\nloop: {K: 1, T1: 2,\n   T2: 3}\nsearch:\n  K: [1, 2]\n  T1:\n    - 1\n    - 2\n";
        assert_eq!(line(text, "name"), Some(2));
        assert_eq!(line(text, "gyro"), Some(3));
        assert_eq!(line(text, "gyro.A"), Some(4));
        assert_eq!(line(text, "gyro.H"), Some(5));
        assert_eq!(line(text, "loop.K"), Some(6));
        assert_eq!(line(text, "loop.T2"), Some(7));
        assert_eq!(line(text, "search.T1"), Some(10));
        // Not found: the deepest ancestor's line, or None.
        assert_eq!(line(text, "loop.T3"), Some(6));
        assert_eq!(line(text, "nothing"), None);
        assert_eq!(line("", "a.b"), None);
        let flow = "---\n{name: x, loop: {K: 1,\n  T1: 2}}\n";
        assert_eq!(line(flow, "loop.T1"), Some(3));
        let nested = "a:\n  b: {c: {d: 1}}\n  e:\n    f: 1\ng: 2\n";
        assert_eq!(line(nested, "a.b.c.d"), Some(2));
        assert_eq!(line(nested, "a.e.f"), Some(4));
        assert_eq!(line(nested, "g"), Some(5));
    }

    #[test]
    pub(super) fn locator_never_panics_on_odd_text() {
        for text in [
            "{",
            "}",
            "a: {",
            "a: [",
            "'",
            "\"",
            "a: 'x",
            ": :",
            "- a\n- b",
            "\u{feff}a: 1",
            "a: \"é#\" #ü",
            "k: &x !t {b: 1}",
            "a:\n\tb: 1",
            "? a\n: b",
            "\"a\\",
            "a: {\"b\"",
        ] {
            for p in ["a", "a.b", "k.b", "b"] {
                let _ = line(text, p);
            }
        }
        assert_eq!(line("k: &x !t {b: 1}", "k.b"), Some(1));
    }
}
