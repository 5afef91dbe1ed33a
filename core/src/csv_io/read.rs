//! Reading a project file: lines, comments, the delimiter and header, and each row on its own.

use super::fields::{lines, Field, Fields};
use super::number::{grouped, parse_index, parse_number, Mark};
use super::rules::Builder;
use super::MAX_CSV_LINES;
use crate::{Args, Code, Error, Point, Project, Quoted, Result};

/// The delimiters tried when no `sep=` line names one, in this order.
const DELIMITERS: [char; 3] = [',', ';', '\t'];
/// The header of the canonical form.
const HEADER: [&str; 6] = ["kind", "index", "x", "y", "arc", "t"];
/// What a row of kinds may look like, for messages.
const KINDS: &str = "expected P (point), V (vector) or C (curve sample)";

/// An [`Error::Csv`].
pub(super) fn csv_error(line: usize, column: Option<usize>, why: Why) -> Error {
    Error::Csv {
        line,
        column,
        message: why.message,
        code: why.code,
        args: why.args,
    }
}

/// What is wrong, before it is known where: the code, its arguments and the English message.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Why {
    pub(super) code: Code,
    pub(super) args: Args,
    pub(super) message: String,
}

/// A [`Why`].
pub(super) fn why(code: Code, args: Args, message: impl Into<String>) -> Why {
    Why {
        code,
        args,
        message: message.into(),
    }
}

/// Which columns the data rows have.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    /// `kind,index,x,y,arc,t`.
    Kinds,
    /// `kind,index,x,y,arc,t,s`: with the length of the curve to each sample, which is checked
    /// to be a number and otherwise not used.
    KindsWithLength,
    /// A plain list of `x,y` control points.
    Xy,
}

impl Layout {
    /// How many fields a row of this layout may fill.
    const fn width(self) -> usize {
        match self {
            Self::Kinds => 6,
            Self::KindsWithLength => 7,
            Self::Xy => 2,
        }
    }
}

/// What the first row that is not blank, a comment or `sep=` tells about the file.
#[derive(Debug, Clone, Copy)]
struct Shape {
    delimiter: char,
    layout: Layout,
    /// The line of the header, if the file has one.
    header_line: Option<usize>,
    /// Whether line 1 is a `sep=` line.
    sep_line: bool,
}

/// One data row, checked on its own (not yet against the rows before it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Row {
    /// A control point, with its index if the row gave one.
    P(Option<usize>, Point),
    /// A vector tip, with its index if the row gave one.
    V(Option<usize>, Point),
    /// A curve sample: its arc and t (x and y are checked, not kept).
    C {
        /// The arc, from 0.
        arc: usize,
        /// The parameter.
        t: f64,
    },
    /// A point of a plain x,y list.
    Xy(Point),
}

/// The decimal marks a row's numbers used, with their columns.
pub(super) type Marks = Vec<(Mark, usize)>;

/// Reads a decoded project file.
pub(super) fn read(text: &str) -> Result<Project> {
    read_located(text).map(|(project, _)| project)
}

/// As [`read`], with the line of each metadata entry.
pub(super) fn read_located(text: &str) -> Result<(Project, Vec<usize>)> {
    let Some(shape) = detect(text)? else {
        if text.trim().is_empty() {
            return Err(csv_error(
                1,
                None,
                why(
                    Code::CsvEmpty,
                    vec![],
                    "the file is empty; expected a CurveLab project (kind,index,x,y,arc,t) \
                     or a list of x,y points",
                ),
            ));
        }
        // Only comments and metadata: an empty project.
        let mut builder = Builder::default();
        for (n, line) in lines(text) {
            if let Some(comment) = comment_text(line.trim()) {
                builder.comment(n, &comment)?;
            }
        }
        return builder.finish_located();
    };
    let length_column = shape.layout == Layout::KindsWithLength;
    let mut builder = Builder::default();
    for (n, line) in lines(text) {
        if n > MAX_CSV_LINES {
            return Err(too_many_lines(n));
        }
        let trimmed = line.trim();
        if trimmed.is_empty() || (n == 1 && shape.sep_line) || Some(n) == shape.header_line {
            continue;
        }
        if let Some(comment) = comment_text(trimmed) {
            builder.comment(n, &comment)?;
            continue;
        }
        if let Some((row, marks)) = parse_row(n, line, shape.delimiter, shape.layout)? {
            builder.row(n, row, &marks)?;
        }
    }
    let (mut project, lines) = builder.finish_located()?;
    project.length_column = length_column;
    Ok((project, lines))
}

fn too_many_lines(line: usize) -> Error {
    csv_error(
        line,
        None,
        why(
            Code::TooManyLines,
            vec![("max", grouped(MAX_CSV_LINES).into())],
            format!(
                "the file has more than {max} lines; CurveLab imports at most {max}",
                max = grouped(MAX_CSV_LINES)
            ),
        ),
    )
}

/// Finds the delimiter and layout from the first row: the known header
/// decides, else the delimiter under which the row reads. Counting delimiters
/// is not enough: in `P;0;1,5;2,25` both `;` and `,` appear three times.
/// `None` when the file has no rows at all.
fn detect(text: &str) -> Result<Option<Shape>> {
    let mut sep = None;
    for (n, line) in lines(text) {
        if n > MAX_CSV_LINES {
            return Err(too_many_lines(n));
        }
        let trimmed = line.trim();
        if trimmed.is_empty() || comment_text(trimmed).is_some() {
            continue;
        }
        if n == 1 {
            if let Some(delimiter) = sep_line(line) {
                sep = Some(delimiter);
                continue;
            }
        }
        let candidates: &[char] = match &sep {
            Some(delimiter) => std::slice::from_ref(delimiter),
            None => &DELIMITERS,
        };
        let shape = |delimiter, layout, header_line| Shape {
            delimiter,
            layout,
            header_line,
            sep_line: sep.is_some(),
        };
        for &delimiter in candidates {
            if let Some(layout) = header(line, delimiter) {
                return Ok(Some(shape(delimiter, layout, Some(n))));
            }
        }
        for &delimiter in candidates {
            for layout in [Layout::Kinds, Layout::Xy] {
                if matches!(parse_row(n, line, delimiter, layout), Ok(Some(_))) {
                    return Ok(Some(shape(delimiter, layout, None)));
                }
            }
        }
        // Nothing reads: report the problem as the most likely reading sees it.
        let delimiter = candidates
            .iter()
            .copied()
            .min_by_key(|&d| std::cmp::Reverse(Fields::new(line, d, n).take(64).count()))
            .unwrap_or(',');
        let first = Fields::new(line, delimiter, n)
            .next()
            .and_then(Result::ok)
            .map(|f| f.text.into_owned())
            .unwrap_or_default();
        let layout = if is_kind(&first) {
            Layout::Kinds
        } else if parse_number(&first, delimiter != ',').is_ok() {
            Layout::Xy
        } else {
            let shown = Quoted::new(trimmed);
            return Err(csv_error(
                n,
                None,
                why(
                    Code::UnknownHeader,
                    vec![("found", (&shown).into())],
                    format!(
                        "expected the header kind,index,x,y,arc,t (or x,y for a plain list of \
                         points) or a first row such as P,0,120,80; found \"{shown}\""
                    ),
                ),
            ));
        };
        parse_row(n, line, delimiter, layout)?;
        return Ok(Some(shape(delimiter, layout, None)));
    }
    Ok(None)
}

/// The delimiter named by an Excel `sep=;` line.
fn sep_line(line: &str) -> Option<char> {
    let start = line.trim_start_matches([' ', '\u{FEFF}']);
    let rest = start
        .get(..4)?
        .eq_ignore_ascii_case("sep=")
        .then(|| &start[4..])?;
    let rest = rest.trim_matches(' ');
    match rest {
        "," => Some(','),
        ";" => Some(';'),
        "\t" => Some('\t'),
        "|" => Some('|'),
        _ => None,
    }
}

/// The layout a known header (any letter case, trailing empty fields allowed) stands for.
fn header(line: &str, delimiter: char) -> Option<Layout> {
    let mut names = Vec::new();
    for field in Fields::new(line, delimiter, 0).take(64) {
        names.push(field.ok()?.text.to_ascii_lowercase());
    }
    while names.last().is_some_and(String::is_empty) {
        names.pop();
    }
    if names == HEADER || names == HEADER[..4] {
        Some(Layout::Kinds)
    } else if names.len() == HEADER.len() + 1 && names[..HEADER.len()] == HEADER && names[6] == "s"
    {
        Some(Layout::KindsWithLength)
    } else if names == ["x", "y"] {
        Some(Layout::Xy)
    } else {
        None
    }
}

/// Whether `text` is a row kind letter.
fn is_kind(text: &str) -> bool {
    ["p", "v", "c"].iter().any(|k| text.eq_ignore_ascii_case(k))
}

/// The text of a comment line (`# …`, or a quoted `"# …"` cell as a
/// spreadsheet writes it), without the padding of empty cells a spreadsheet
/// adds after it; `None` if `trimmed` is not a comment.
fn comment_text(trimmed: &str) -> Option<String> {
    let text = if trimmed.starts_with('#') {
        trimmed.to_owned()
    } else {
        let quoted = trimmed.strip_prefix("\"#")?;
        let mut text = String::from("#");
        let mut chars = quoted.chars().peekable();
        while let Some(c) = chars.next() {
            if c == '"' {
                if chars.peek() == Some(&'"') {
                    chars.next();
                } else {
                    break;
                }
            }
            text.push(c);
        }
        text
    };
    Some(strip_padding(&text).to_owned())
}

/// Drops the trailing delimiters and spaces a spreadsheet pads a row with.
pub(super) fn strip_padding(text: &str) -> &str {
    text.trim_end_matches(|c: char| matches!(c, ',' | ';' | '|') || c.is_whitespace())
}

/// Reads one data row on its own; `None` for a row whose fields are all empty.
fn parse_row(
    n: usize,
    line: &str,
    delimiter: char,
    layout: Layout,
) -> Result<Option<(Row, Marks)>> {
    let width = layout.width();
    let mut fields: Vec<Field<'_>> = Vec::with_capacity(width);
    let mut extra = None;
    for field in Fields::new(line, delimiter, n) {
        let field = field?;
        if fields.len() < width {
            fields.push(field);
        } else if extra.is_none() && !field.text.is_empty() {
            extra = Some(field);
        }
    }
    if extra.is_none() && fields.iter().all(|f| f.text.is_empty()) {
        return Ok(None);
    }
    let text = |i: usize| fields.get(i).map_or("", |f| f.text.as_ref());
    let comma = delimiter != ',';
    let mut marks = Marks::new();
    let mut number = |i: usize, name: &str| -> Result<f64> {
        let column = Some(i + 1);
        let field = text(i);
        if field.is_empty() {
            return Err(csv_error(
                n,
                column,
                why(
                    Code::MissingNumber,
                    vec![("name", name.into())],
                    format!("{name} is missing; expected a number"),
                ),
            ));
        }
        let (value, mark) = parse_number(field, comma).map_err(|m| csv_error(n, column, m))?;
        if let Some(mark) = mark {
            marks.push((mark, i + 1));
        }
        Ok(value)
    };
    let row = match layout {
        Layout::Xy => Row::Xy(Point::new(number(0, "x")?, number(1, "y")?)),
        Layout::Kinds | Layout::KindsWithLength => {
            let kind = text(0).to_ascii_lowercase();
            let index = match text(1) {
                "" => None,
                index => Some(parse_index(index).map_err(|m| csv_error(n, Some(2), m))?),
            };
            let point = Point::new(number(2, "x")?, number(3, "y")?);
            match kind.as_str() {
                "p" | "v" => {
                    for i in [4, 5] {
                        if !text(i).is_empty() {
                            let row = kind.to_ascii_uppercase();
                            let value = Quoted::new(text(i));
                            return Err(csv_error(
                                n,
                                Some(i + 1),
                                why(
                                    Code::ArcOrTInPointRow,
                                    vec![("value", (&value).into()), ("row", row.as_str().into())],
                                    format!(
                                        "\"{value}\" is not expected here: a {row} row leaves arc and t empty"
                                    ),
                                ),
                            ));
                        }
                    }
                    if !text(6).is_empty() {
                        let row = kind.to_ascii_uppercase();
                        let value = Quoted::new(text(6));
                        return Err(csv_error(
                            n,
                            Some(7),
                            why(
                                Code::LengthInPointRow,
                                vec![("value", (&value).into()), ("row", row.as_str().into())],
                                format!(
                                    "\"{value}\" is not expected here: a {row} row leaves s empty \
                                     (s is the length of the curve to a C row's sample)"
                                ),
                            ),
                        ));
                    }
                    if kind == "p" {
                        Row::P(index, point)
                    } else {
                        Row::V(index, point)
                    }
                }
                "c" => {
                    let arc = match text(4) {
                        "" => {
                            return Err(csv_error(
                                n,
                                Some(5),
                                why(
                                    Code::MissingArc,
                                    vec![],
                                    "arc is missing; a C row needs its arc number (0, 1, 2, …)",
                                ),
                            ))
                        }
                        arc => parse_index(arc).map_err(|m| csv_error(n, Some(5), m))?,
                    };
                    let t = number(5, "t")?;
                    // The length is checked and dropped: the writer measures it again.
                    if !text(6).is_empty() {
                        number(6, "s")?;
                    }
                    Row::C { arc, t }
                }
                "" => {
                    return Err(csv_error(
                        n,
                        Some(1),
                        why(
                            Code::MissingKind,
                            vec![],
                            format!("the kind is missing; {KINDS}"),
                        ),
                    ))
                }
                _ => {
                    let value = Quoted::new(text(0));
                    return Err(csv_error(
                        n,
                        Some(1),
                        why(
                            Code::UnknownKind,
                            vec![("value", (&value).into())],
                            format!("\"{value}\" is not a row kind; {KINDS}"),
                        ),
                    ));
                }
            }
        }
    };
    if let Some(field) = extra {
        let (code, what) = match layout {
            Layout::Kinds => (
                Code::ExtraField,
                "a row has at most 6 fields (kind,index,x,y,arc,t)",
            ),
            Layout::KindsWithLength => (
                Code::ExtraFieldWithLength,
                "a row has at most 7 fields (kind,index,x,y,arc,t,s)",
            ),
            Layout::Xy => (
                Code::ExtraColumn,
                "a plain list of points has two columns, x and y",
            ),
        };
        let value = Quoted::new(&field.text);
        return Err(csv_error(
            n,
            Some(field.column),
            why(
                code,
                vec![("value", (&value).into())],
                format!("unexpected value \"{value}\": {what}"),
            ),
        ));
    }
    Ok(Some((row, marks)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sep_lines_name_their_delimiter() {
        for (line, expected) in [
            ("sep=;", Some(';')),
            ("SEP=,", Some(',')),
            ("sep=\t", Some('\t')),
            ("sep=|", Some('|')),
            ("sep=", None),
            ("sep=;;", None),
            ("x,y", None),
        ] {
            assert_eq!(sep_line(line), expected, "{line:?}");
        }
    }

    #[test]
    fn known_headers_in_any_case_with_padding() {
        assert_eq!(
            header("Kind;Index;X;Y;Arc;T", ';'),
            Some(Layout::Kinds),
            "full"
        );
        assert_eq!(
            header("kind,index,x,y,,", ','),
            Some(Layout::Kinds),
            "short, padded"
        );
        assert_eq!(header("\"X\"\t\"Y\"", '\t'), Some(Layout::Xy), "quoted x,y");
        assert_eq!(header("kind;index;x;y;arc;t", ','), None, "wrong delimiter");
        assert_eq!(header("x,y,z", ','), None, "unknown column");
        assert_eq!(
            header("kind;index;x;y;arc;t;S;;", ';'),
            Some(Layout::KindsWithLength),
            "with the length"
        );
        assert_eq!(
            header("kind,index,x,y,arc,t,z", ','),
            None,
            "another seventh"
        );
    }

    #[test]
    fn comment_cells_lose_their_padding() {
        assert_eq!(
            comment_text("# curve: bezier-2;;;;;").as_deref(),
            Some("# curve: bezier-2"),
            "plain"
        );
        assert_eq!(
            comment_text("\"# note: a \"\"b\"\";c\";;").as_deref(),
            Some("# note: a \"b\";c"),
            "quoted"
        );
        assert_eq!(comment_text("P,0,1,2"), None, "a row");
    }
}
