//! Quoting for POSIX shell scripts: the one function through which every value pasted into
//! a generated script (Slurm job scripts, the commands shown in spec templates) goes.

/// `s` as one word of a POSIX shell command line, standing for exactly the bytes of `s`.
///
/// Words of only `[A-Za-z0-9/._+:=@,-]` that do not start with `-` or `=` are left bare;
/// everything else is single-quoted, a `'` inside written `'\''`. Inside single quotes the
/// shell interprets nothing (no `$`, backquote, backslash, glob or newline is special), so
/// the word cannot end early or run anything. The empty string is `''`.
pub fn quote(s: &str) -> String {
    let bare = !s.is_empty()
        && !s.starts_with(['-', '='])
        && s
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._+:=@,-".contains(c));
    if bare {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// A text as a shell comment's content: control characters (a newline would end the
/// comment and start a command) written as Rust-style escapes, `\` doubled.
pub fn comment_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() || c == '\\' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_words_stay_bare() {
        assert_eq!(quote("/usr/bin/dtg-synth"), "/usr/bin/dtg-synth");
        assert_eq!(quote("a,b:c@d+e=f"), "a,b:c@d+e=f");
    }

    #[test]
    fn everything_else_is_single_quoted() {
        assert_eq!(quote(""), "''");
        assert_eq!(quote("a b"), "'a b'");
        assert_eq!(quote("-rf"), "'-rf'");
        assert_eq!(quote("it's"), r"'it'\''s'");
        assert_eq!(quote("x;rm -rf /"), "'x;rm -rf /'");
        assert_eq!(quote("a\nb"), "'a\nb'");
        assert_eq!(quote("$(id)`id`\\"), "'$(id)`id`\\'");
        assert_eq!(quote("Kreisel-ü"), "'Kreisel-ü'");
    }

    #[test]
    fn comments_hold_no_line_break() {
        assert_eq!(comment_text("a\nb\r\tc\\"), "a\\nb\\r\\tc\\\\");
        assert_eq!(comment_text("MG-4 #1 (ü)"), "MG-4 #1 (ü)");
    }
}
