//! Text quoted from a file in a message: an excerpt of about 40 characters with its control
//! characters shown escaped, so that no message grows with the file or rewrites a terminal.

use std::borrow::Cow;
use std::fmt;

/// About how many characters of a file's text a message quotes: the excerpt with its escapes
/// is at most this long, plus the ellipsis.
pub const QUOTE_CHARS: usize = 40;

/// Text from a file, as a message quotes it: at most [`QUOTE_CHARS`] characters, cut with an
/// ellipsis (`…`) when the text is longer, and every character that could change how the rest
/// of the message is shown escaped as Rust writes it (`\u{1b}`, `\n`, `\t`, see [`shown`]).
///
/// The only way to make one is [`Quoted::new`] (or `From<&str>`, which calls it), so an error
/// that holds a `Quoted` can never carry a field of 31 MB or a terminal's escape sequence.
#[derive(Debug, Clone, PartialEq, Eq, Hash, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(transparent)]
pub struct Quoted(String);

impl Quoted {
    /// The excerpt of `text` that a message shows. Reads only as far into `text` as the excerpt
    /// needs, so quoting a huge field costs nothing.
    pub fn new(text: &str) -> Self {
        let mut out = String::with_capacity(text.len().min(QUOTE_CHARS + 8));
        let mut used = 0;
        for c in text.chars() {
            let escaped = escape(c);
            let width = escaped.as_ref().map_or(1, String::len);
            if used + width > QUOTE_CHARS {
                out.push('…');
                return Self(out);
            }
            used += width;
            match escaped {
                Some(escaped) => out.push_str(&escaped),
                None => out.push(c),
            }
        }
        Self(out)
    }

    /// The excerpt as text.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl From<&str> for Quoted {
    fn from(text: &str) -> Self {
        Self::new(text)
    }
}

impl fmt::Display for Quoted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// `text` whole, with the characters that could change how the text around it is shown
/// escaped: the control characters (C0, DEL, C1: a terminal's escape sequences, line breaks,
/// tabs), the line and paragraph separators, and the marks that reorder text right to left
/// (U+061C, U+200E, U+200F, U+202A … U+202E, U+2066 … U+2069). Each is written as
/// [`char::escape_debug`] writes it: `\n`, `\r`, `\t`, `\0`, else `\u{…}`.
///
/// For names that must stay whole (a file's name in a report line); text from inside a file
/// is quoted with [`Quoted::new`].
pub fn shown(text: &str) -> Cow<'_, str> {
    if !text.chars().any(needs_escape) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        match escape(c) {
            Some(escaped) => out.push_str(&escaped),
            None => out.push(c),
        }
    }
    Cow::Owned(out)
}

/// Whether a message shows `c` escaped.
fn needs_escape(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061C}'
                | '\u{200E}'
                | '\u{200F}'
                | '\u{2028}'
                | '\u{2029}'
                | '\u{202A}'..='\u{202E}'
                | '\u{2066}'..='\u{2069}'
        )
}

/// How a message shows `c` when not as it is (the escapes are ASCII); `None` to show it as it is.
fn escape(c: char) -> Option<String> {
    if !needs_escape(c) {
        return None;
    }
    Some(match c {
        '\0' => "\\0".to_owned(),
        '\t' => "\\t".to_owned(),
        '\n' => "\\n".to_owned(),
        '\r' => "\\r".to_owned(),
        c => format!("\\u{{{:x}}}", u32::from(c)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_text_is_kept_as_it_is() {
        for text in ["", "12,5", "Bézier ∞", "\"quoted\" \\ backslash"] {
            assert_eq!(Quoted::new(text).as_str(), text, "{text:?}");
        }
    }

    #[test]
    fn long_text_is_cut_with_an_ellipsis() {
        let exact = "x".repeat(QUOTE_CHARS);
        assert_eq!(Quoted::new(&exact).as_str(), exact, "exactly the limit");
        let long = "y".repeat(31 * 1024 * 1024);
        let quoted = Quoted::new(&long);
        assert_eq!(
            quoted.as_str(),
            format!("{}…", "y".repeat(QUOTE_CHARS)),
            "31 MB of y"
        );
        let accents = "á".repeat(100);
        assert_eq!(
            Quoted::new(&accents).as_str().chars().count(),
            QUOTE_CHARS + 1,
            "counted in characters, not bytes"
        );
    }

    #[test]
    fn control_characters_are_escaped_as_rust_escapes_them() {
        let escaped: Vec<char> = (0..=0x10FFFF)
            .filter_map(char::from_u32)
            .filter(|&c| needs_escape(c))
            .collect();
        assert_eq!(escaped.len(), 65 + 3 + 2 + 5 + 4, "{escaped:?}");
        for c in escaped {
            assert_eq!(
                escape(c).unwrap_or_default(),
                c.escape_debug().to_string(),
                "U+{:04X}",
                u32::from(c)
            );
            let text = format!("a{c}b");
            assert!(
                !shown(&text).chars().any(needs_escape),
                "U+{:04X} is left in {:?}",
                u32::from(c),
                shown(&text)
            );
        }
        assert_eq!(
            Quoted::new("\u{1b}[2J\u{1b}]0;owned\u{7}").as_str(),
            "\\u{1b}[2J\\u{1b}]0;owned\\u{7}",
            "a terminal's escape sequences"
        );
        assert_eq!(
            shown("a\tb\r\nc\u{202E}d"),
            "a\\tb\\r\\nc\\u{202e}d",
            "tab, line break, right-to-left override"
        );
    }

    #[test]
    fn an_escape_is_never_cut_in_half() {
        let text = format!("{}\u{1b}tail", "x".repeat(QUOTE_CHARS - 3));
        let quoted = Quoted::new(&text);
        assert_eq!(
            quoted.as_str(),
            format!("{}…", "x".repeat(QUOTE_CHARS - 3)),
            "the 6-character \\u{{1b}} does not fit in the last 3"
        );
        let escapes = "\u{1b}".repeat(1000);
        let quoted = Quoted::new(&escapes);
        assert!(
            quoted.as_str().chars().count() <= QUOTE_CHARS + 1,
            "{quoted}"
        );
    }

    #[test]
    fn plain_text_is_not_copied_by_shown() {
        assert!(matches!(shown("task1.csv"), Cow::Borrowed(_)), "borrowed");
    }
}
