//! The line of a dotted field path in the YAML text (serde_yaml's values carry no
//! positions): the text's node tree with the line of every key and item, from the events
//! of saphyr-parser (a maintained YAML 1.2 parser whose events carry their spans).

use saphyr_parser::{Event, Parser};

/// A node of the text: its 1-based line, and its keys or items.
#[derive(Debug)]
enum Node {
    Leaf,
    /// Entries in the order of the text (duplicate keys kept): key (None: not a scalar),
    /// the key's line, the value.
    Map(Vec<(Option<String>, usize, Located)>),
    Seq(Vec<Located>),
}

#[derive(Debug)]
struct Located {
    line: usize,
    node: Node,
}

/// The first document of a text as a tree of lines. Best effort and never panics: where
/// the parser stops at an error, the tree holds what it read before.
pub(super) struct Locator {
    root: Option<Located>,
}

/// A collection being read, with the line it starts on.
enum Open {
    Map(
        usize,
        Vec<(Option<String>, usize, Located)>,
        Option<(Option<String>, usize)>,
    ),
    Seq(usize, Vec<Located>),
}

impl Locator {
    pub(super) fn new(text: &str) -> Self {
        let mut stack: Vec<Open> = Vec::new();
        let mut root = None;
        let mut parser = Parser::new_from_str(text);
        while root.is_none() {
            let Some(Ok((event, span))) = parser.next_event() else {
                break;
            };
            let line = span.start.line();
            let done = match event {
                Event::Scalar(s, ..) => Some((
                    Located {
                        line,
                        node: Node::Leaf,
                    },
                    Some(s),
                )),
                Event::Alias(_) => Some((
                    Located {
                        line,
                        node: Node::Leaf,
                    },
                    None,
                )),
                Event::MappingStart(..) => {
                    stack.push(Open::Map(line, Vec::new(), None));
                    None
                }
                Event::SequenceStart(..) => {
                    stack.push(Open::Seq(line, Vec::new()));
                    None
                }
                Event::MappingEnd | Event::SequenceEnd => stack.pop().map(|o| (close(o), None)),
                _ => None,
            };
            if let Some((node, text)) = done {
                root = add(&mut stack, node, text.map(|s| s.into_owned()));
            }
        }
        // Collections left open by a parse error: closed where they stop.
        while let Some(o) = stack.pop() {
            if let Some(r) = add(&mut stack, close(o), None) {
                root = Some(r);
            }
        }
        Self { root }
    }

    /// The node at `path` (keys of mappings, 1-based indices of sequences).
    fn node_at(&self, path: &[String]) -> Option<&Located> {
        let mut at = self.root.as_ref()?;
        for key in path {
            at = child(at, key, 0)?.1;
        }
        Some(at)
    }

    /// 1-based line of the field at `path` (the key's line; an item's own line); if a key
    /// on the way is not found, the line of the deepest ancestor that is; None for an
    /// empty path or nothing found.
    pub(super) fn line(&self, path: &[String]) -> Option<usize> {
        let mut at = self.root.as_ref()?;
        let mut line = None;
        for key in path {
            let Some((l, c)) = child(at, key, 0) else {
                break;
            };
            line = Some(l);
            at = c;
        }
        line
    }

    /// 1-based line of the second occurrence of `key` in the mapping at `parent` (for
    /// duplicate keys).
    pub(super) fn second_occurrence(&self, parent: &[String], key: &str) -> Option<usize> {
        child(self.node_at(parent)?, key, 1).map(|c| c.0)
    }

    /// 1-based line where the document's content starts.
    pub(super) fn first_content_line(&self) -> Option<usize> {
        self.root.as_ref().map(|r| r.line)
    }
}

/// The `nth` (0-based) entry `key` of a mapping, or the item of 1-based index `key` of a
/// sequence: (its line, its value).
fn child<'a>(n: &'a Located, key: &str, nth: usize) -> Option<(usize, &'a Located)> {
    match &n.node {
        Node::Map(entries) => entries
            .iter()
            .filter(|(k, ..)| k.as_deref() == Some(key))
            .nth(nth)
            .map(|(_, line, v)| (*line, v)),
        Node::Seq(items) => {
            let i: usize = key.parse().ok()?;
            let item = items.get(i.checked_sub(1)?)?;
            (nth == 0).then_some((item.line, item))
        }
        Node::Leaf => None,
    }
}

fn close(o: Open) -> Located {
    match o {
        Open::Map(line, mut entries, pending) => {
            // A key without its value (the text stopped): still found.
            if let Some((k, kl)) = pending {
                entries.push((
                    k,
                    kl,
                    Located {
                        line: kl,
                        node: Node::Leaf,
                    },
                ));
            }
            Located {
                line,
                node: Node::Map(entries),
            }
        }
        Open::Seq(line, items) => Located {
            line,
            node: Node::Seq(items),
        },
    }
}

/// Add a finished node (with its text when it is a scalar) to the open collection; the
/// root when there is none.
fn add(stack: &mut [Open], node: Located, text: Option<String>) -> Option<Located> {
    match stack.last_mut() {
        None => return Some(node),
        Some(Open::Seq(_, items)) => items.push(node),
        Some(Open::Map(_, entries, pending)) => match pending.take() {
            None => *pending = Some((text, node.line)),
            Some((k, kl)) => entries.push((k, kl, node)),
        },
    }
    None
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

#[cfg(test)]
mod tests {
    use super::*;

    fn line(text: &str, path: &str) -> Option<usize> {
        let p: Vec<String> = path.split('.').map(str::to_string).collect();
        Locator::new(text).line(&p)
    }

    #[test]
    fn locates_block_and_flow_keys() {
        let text = "# comment\nname: x   # a comment\ngyro:\n  A: 1 # c\n  \"H\": 2\nloop: {K: 1, T1: 2,\n   T2: 3}\nsearch:\n  K: [1, 2]\n  T1:\n    - 1\n    - 2\n";
        assert_eq!(line(text, "name"), Some(2));
        assert_eq!(line(text, "gyro"), Some(3));
        assert_eq!(line(text, "gyro.A"), Some(4));
        assert_eq!(line(text, "gyro.H"), Some(5));
        assert_eq!(line(text, "loop.K"), Some(6));
        assert_eq!(line(text, "loop.T2"), Some(7));
        assert_eq!(line(text, "search.T1"), Some(10));
        assert_eq!(line(text, "search.T1.2"), Some(12));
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
        let cr = "a: 1\rb:\r  c: 2\r";
        assert_eq!(line(cr, "b.c"), Some(3));
        let dup = Locator::new("a: 1\nb:\n  c: 1\n  c: 2\na: 3\n");
        assert_eq!(dup.second_occurrence(&["b".into()], "c"), Some(4));
        assert_eq!(dup.second_occurrence(&[], "a"), Some(5));
        assert_eq!(dup.first_content_line(), Some(1));
    }

    #[test]
    fn locator_never_panics_on_odd_text() {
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
            for p in ["a", "a.b", "k.b", "b", "1"] {
                let _ = line(text, p);
            }
        }
        assert_eq!(line("k: &x !t {b: 1}", "k.b"), Some(1));
        assert_eq!(line("a: {b: 1, c", "a.b"), Some(1));
    }
}
