//! The validation context: the file, the typed readers of fields, and the rules numbers obey.

use super::limits::{self, strip_bom};
use super::locator::{duplicate_key, Locator};
use crate::spec::validate::check_band;
use crate::spec::{InputError, Requirement};
use crate::util::fmt::quoted;
use serde_yaml::Value;

pub(super) use crate::spec::ranges::{self, fmt_num, Range, ValueError};

pub(super) type R<T> = Result<T, InputError>;

pub(super) struct Ctx<'a> {
    pub(super) file: &'a str,
    /// The text, for the locator.
    text: &'a str,
    /// The text's tree of lines, parsed when an error first needs a line ([`Ctx::loc`]):
    /// a valid file never does.
    loc: std::cell::OnceCell<Locator>,
}

/// A validated mapping: its dotted path and its entries with string keys.
pub(super) struct Table<'v> {
    pub(super) path: Vec<String>,
    pub(super) entries: Vec<(String, &'v Value)>,
}

impl<'v> Table<'v> {
    pub(super) fn path_of(&self, key: &str) -> Vec<String> {
        let mut p = self.path.clone();
        p.push(key.to_string());
        p
    }
    pub(super) fn entry(&self, key: &str) -> Option<&'v Value> {
        self.entries.iter().find(|(k, _)| k == key).map(|(_, v)| *v)
    }
    /// The value of an optional key; null counts as absent.
    pub(super) fn get(&self, key: &str) -> Option<&'v Value> {
        self.entry(key).filter(|v| !matches!(v, Value::Null))
    }
}

#[derive(Clone, Copy)]
pub(super) enum Rule {
    Finite,
    Positive,
    /// In a plausible range; a range with lo > 0 reports a value <= 0 as "must be > 0".
    In(Range),
    /// A rule of `crate::spec::ranges` (it checks finiteness itself).
    With(fn(f64) -> Result<f64, ValueError>),
    /// The limit of a stated requirement (`crate::spec::ranges::check_limit`).
    Limit(Requirement),
}

impl Rule {
    pub(super) fn check(self, x: f64) -> Result<f64, ValueError> {
        match self {
            Rule::Finite => ranges::check_finite(x),
            Rule::Positive => ranges::check_positive(x),
            Rule::In(r) => r.check(x),
            Rule::With(f) => f(x),
            Rule::Limit(r) => ranges::check_limit(r, x),
        }
    }
}

/// Why a YAML value is not a number obeying its rule.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum NumberError {
    /// Not a number at all (`found` describes the value).
    NotANumber { found: String },
    /// A quoted number.
    Quoted(String),
    /// A quoted non-finite number (`"inf"`, `".nan"`).
    QuotedNotFinite(String),
    /// A number that fails its rule.
    Value(ValueError),
}

impl std::fmt::Display for NumberError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NumberError::NotANumber { found } => write!(f, "expected a number, found {found}"),
            NumberError::Quoted(s) => write!(
                f,
                "expected a number, found the string {} (remove the quotes)",
                quoted(s)
            ),
            NumberError::QuotedNotFinite(s) => {
                write!(f, "must be a finite number, found {}", quoted(s))
            }
            NumberError::Value(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for NumberError {}

impl From<ValueError> for NumberError {
    fn from(e: ValueError) -> Self {
        NumberError::Value(e)
    }
}

/// A YAML number obeying `rule`.
pub(super) fn checked_number(v: &Value, rule: Rule) -> Result<f64, NumberError> {
    Ok(rule.check(as_number(v)?)?)
}

impl<'a> Ctx<'a> {
    pub(super) fn new(file: &'a str, text: &'a str) -> Self {
        Self {
            file,
            text,
            loc: std::cell::OnceCell::new(),
        }
    }

    /// The locator of the text (built on first use).
    pub(super) fn loc(&self) -> &Locator {
        self.loc.get_or_init(|| Locator::new(self.text))
    }

    pub(super) fn error(
        &self,
        field: Option<String>,
        line: Option<usize>,
        message: String,
    ) -> InputError {
        InputError {
            file: self.file.to_string(),
            field,
            line,
            message,
        }
    }

    /// An error about the field at `path`, with the line where that field is.
    pub(super) fn at(&self, path: &[String], message: impl Into<String>) -> InputError {
        self.error(Some(path.join(".")), self.loc().line(path), message.into())
    }

    /// Parse YAML text (a leading byte order mark dropped) into `T`, once the text has
    /// passed the size and nesting limits ([`limits`]). Every parse of an input goes here.
    pub(super) fn parse<T: serde::de::DeserializeOwned>(&self, text: &str) -> R<T> {
        let text = strip_bom(text);
        limits::check(text).map_err(|(line, m)| self.error(None, line, m))?;
        serde_yaml::from_str(text).map_err(|e| self.yaml_error(&e))
    }

    /// Parse the YAML text; the top level must be a mapping. `keys` are named in messages.
    pub(super) fn load(&self, text: &str, keys: &[&str]) -> R<Value> {
        let v: Value = self.parse(text)?;
        match v {
            Value::Mapping(_) => Ok(v),
            Value::Null => Err(self.error(
                None,
                None,
                format!(
                    "empty file: expected a YAML mapping with keys such as {}",
                    keys.join(", ")
                ),
            )),
            other => Err(self.error(
                None,
                self.loc().first_content_line(),
                format!(
                    "the top level must be a mapping with keys such as {}, found {}",
                    keys.join(", "),
                    describe(&other)
                ),
            )),
        }
    }

    /// A serde_yaml error: its message and line. For a duplicate key, serde_yaml points at
    /// the mapping; the line is then that of the repeated key, where it can be found.
    pub(super) fn yaml_error(&self, e: &serde_yaml::Error) -> InputError {
        let mut message = e.to_string();
        let mut line = e.location().map(|l| l.line());
        if let Some((field, m)) = integer_out_of_range(&message) {
            return self.error(field, line, m);
        }
        // A tab in the indentation: say so (YAML indents with spaces only).
        let tab_indent = line
            .and_then(|l| {
                limits::split_lines(self.text)
                    .get(l.wrapping_sub(1))
                    .copied()
            })
            .is_some_and(|t| {
                t.starts_with([' ', '\t']) && t.trim_start_matches(' ').starts_with('\t')
            });
        if tab_indent {
            message.push_str(" (a tab in the indentation: YAML indents with spaces only)");
        }
        if let Some((parent, key)) = duplicate_key(&message) {
            if let Some(l) = self.loc().second_occurrence(&parent, &key) {
                if line != Some(l) {
                    message.push_str(&format!(" (repeated at line {l})"));
                }
                line = Some(l);
            }
        }
        self.error(None, line, message)
    }

    /// The value of a required key.
    pub(super) fn require<'v>(&self, t: &Table<'v>, key: &str) -> R<&'v Value> {
        match t.entry(key) {
            Some(Value::Null) => Err(self.at(&t.path_of(key), "has no value (required)")),
            Some(v) => Ok(v),
            None => Err(self.error(
                Some(t.path_of(key).join(".")),
                self.loc().line(&t.path),
                format!("missing required key `{key}`"),
            )),
        }
    }

    /// Check that `v` is a mapping with string keys from `allowed` (keys in `ignored` are
    /// dropped silently), and return its entries.
    pub(super) fn table<'v>(
        &self,
        v: &'v Value,
        path: Vec<String>,
        allowed: &[&str],
        ignored: &[&str],
    ) -> R<Table<'v>> {
        let m = match v {
            Value::Mapping(m) => m,
            other => {
                return Err(self.at(
                    &path,
                    format!(
                        "expected a mapping with keys {}, found {}",
                        allowed.join(", "),
                        describe(other)
                    ),
                ))
            }
        };
        let mut entries = Vec::with_capacity(m.len());
        for (k, val) in m {
            let key = match k {
                Value::String(s) => s.clone(),
                Value::Number(n) => n.to_string(),
                Value::Bool(b) => b.to_string(),
                Value::Null => "null".to_string(),
                other => {
                    return Err(self.at(
                        &path,
                        format!("keys must be plain names, found {}", describe(other)),
                    ))
                }
            };
            if allowed.contains(&key.as_str()) {
                entries.push((key, val));
            } else if ignored.contains(&key.as_str()) {
                continue;
            } else {
                let mut p = path.clone();
                p.push(key.clone());
                let hint = allowed
                    .iter()
                    .find(|a| a.eq_ignore_ascii_case(&key))
                    .map(|a| format!("; did you mean `{a}`?"))
                    .unwrap_or_default();
                return Err(self.at(
                    &p,
                    format!("unknown key (expected one of {}){hint}", allowed.join(", ")),
                ));
            }
        }
        Ok(Table { path, entries })
    }

    pub(super) fn number(&self, v: &Value, path: &[String], rule: Rule) -> R<f64> {
        checked_number(v, rule).map_err(|m| self.at(path, m.to_string()))
    }

    /// A frequency band [lo, hi], Hz: 0 <= lo < hi, both in the plausible range.
    pub(super) fn band(&self, v: &Value, path: &[String]) -> R<[f64; 2]> {
        let [lo, hi] = self.pair(v, path)?;
        check_band([lo, hi]).map_err(|m| self.at(path, m.to_string()))?;
        Ok([lo, hi])
    }

    /// A list [a, b] of two finite numbers.
    pub(super) fn pair(&self, v: &Value, path: &[String]) -> R<[f64; 2]> {
        match v {
            Value::Sequence(s) if s.len() == 2 => {
                let mut out = [0.0; 2];
                for (i, (slot, x)) in out.iter_mut().zip(s).enumerate() {
                    *slot = checked_number(x, Rule::Finite).map_err(|m| {
                        let which = if i == 0 { "min" } else { "max" };
                        self.at(path, format!("{which} (element {}): {m}", i + 1))
                    })?;
                }
                Ok(out)
            }
            Value::Sequence(s) => Err(self.at(
                path,
                format!(
                    "expected a list [min, max] of 2 numbers, found a list of {} item{}",
                    s.len(),
                    if s.len() == 1 { "" } else { "s" }
                ),
            )),
            other => Err(self.at(
                path,
                format!(
                    "expected a list [min, max] of 2 numbers, found {}",
                    describe(other)
                ),
            )),
        }
    }
}

/// serde_yaml's message for a plain integer beyond ±2^64 (`[PATH: ]invalid type: integer
/// `N` as u128, expected any YAML value`, which no `Value` can hold): the field (the path
/// up to its first list index) and a message as for any number out of range.
fn integer_out_of_range(message: &str) -> Option<(Option<String>, String)> {
    const MARK: &str = "invalid type: integer `";
    let at = message.find(MARK)?;
    let rest = &message[at + MARK.len()..];
    let (n, tail) = rest.split_once('`')?;
    if !(tail.starts_with(" as u128") || tail.starts_with(" as i128")) {
        return None;
    }
    let path = message[..at].strip_suffix(": ").unwrap_or("");
    let (field, element) = match path.split_once('[') {
        Some((f, idx)) => {
            let i: usize = idx.split(']').next()?.parse().ok()?;
            (f, format!("element {}: ", i + 1))
        }
        None => (path, String::new()),
    };
    let as_float = n.parse::<f64>().map(fmt_num).unwrap_or_default();
    Some((
        (!field.is_empty()).then(|| field.to_string()),
        format!(
            "{element}expected a number in range, found the integer {n} (integers must lie \
             within ±2^64; write a larger value as a float, e.g. {as_float})"
        ),
    ))
}

/// A YAML number as f64 (possibly non-finite: the caller checks).
pub(super) fn as_number(v: &Value) -> Result<f64, NumberError> {
    let not_a_number = |found: String| NumberError::NotANumber { found };
    match v {
        Value::Number(n) => n.as_f64().ok_or_else(|| not_a_number(n.to_string())),
        Value::String(s) => match s.trim().parse::<f64>() {
            Ok(x) if !x.is_finite() => Err(NumberError::QuotedNotFinite(s.clone())),
            Ok(_) => Err(NumberError::Quoted(s.clone())),
            Err(_) => Err(not_a_number(format!("the string {}", quoted(s)))),
        },
        other => Err(not_a_number(describe(other))),
    }
}

pub(super) fn describe(v: &Value) -> String {
    match v {
        Value::Null => "nothing (null)".to_string(),
        Value::Bool(b) => format!("a boolean ({b})"),
        Value::Number(n) => format!("a number ({n})"),
        Value::String(s) => format!("the string {}", quoted(s)),
        Value::Sequence(s) => format!(
            "a list of {} item{}",
            s.len(),
            if s.len() == 1 { "" } else { "s" }
        ),
        Value::Mapping(_) => "a mapping".to_string(),
        Value::Tagged(t) => format!("a tagged value ({})", quoted(&t.tag.to_string())),
    }
}

/// `none`, null or absent: no compensator.
pub(super) fn is_none(v: &Value) -> bool {
    match v {
        Value::Null => true,
        Value::String(s) => s.eq_ignore_ascii_case("none"),
        _ => false,
    }
}

pub(super) fn nonempty_string(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<String> {
    match v {
        Value::String(s) if !s.trim().is_empty() => Ok(s.clone()),
        Value::String(_) => Err(ctx.at(&path, "must not be empty")),
        other => Err(ctx.at(
            &path,
            format!("expected a string, found {} (quote it)", describe(other)),
        )),
    }
}

/// A name ([`crate::spec::validate::check_name`]): a non-empty string of the safe set.
pub(super) fn name_string(ctx: &Ctx, v: &Value, path: Vec<String>) -> R<String> {
    let s = nonempty_string(ctx, v, path.clone())?;
    crate::spec::validate::check_name(&s).map_err(|m| ctx.at(&path, m.to_string()))?;
    Ok(s)
}

/// The `name` of a file's top table, or, where it names none, the file's stem made a
/// valid name ([`crate::spec::validate::name_from`]; `fallback` if nothing is left).
pub(super) fn name_or_file_stem(ctx: &Ctx, t: &Table, file: &str, fallback: &str) -> R<String> {
    match t.get("name") {
        Some(v) => name_string(ctx, v, t.path_of("name")),
        None => Ok(crate::spec::validate::name_from(
            &std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            fallback,
        )),
    }
}
