//! Reading a project file: metadata lines, the delimiter and header, and the row rules.

use super::fields::{lines, Field, Fields};
use super::number::{parse_index, parse_number, Mark};
use super::{MAX_ENTRIES, MAX_LINES};
use crate::{CurveKind, Entry, Error, Point, Project, Result};

/// The delimiters tried when no `sep=` line names one, in this order.
const DELIMITERS: [char; 3] = [',', ';', '\t'];
/// The header of the canonical form.
const HEADER: [&str; 6] = ["kind", "index", "x", "y", "arc", "t"];
/// What a row of kinds may look like, for messages.
const KINDS: &str = "expected P (point), V (vector) or C (curve sample)";

/// An [`Error::Csv`].
fn csv_error(line: usize, column: Option<usize>, message: impl Into<String>) -> Error {
    Error::Csv {
        line,
        column,
        message: message.into(),
    }
}

/// Which columns the data rows have.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layout {
    /// `kind,index,x,y,arc,t`.
    Kinds,
    /// A plain list of `x,y` control points.
    Xy,
}

impl Layout {
    /// How many fields a row of this layout may fill.
    const fn width(self) -> usize {
        match self {
            Self::Kinds => 6,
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
enum Row {
    P(Option<usize>, Point),
    V(Option<usize>, Point),
    C { arc: usize, t: f64 },
    Xy(Point),
}

/// The decimal marks a row's numbers used, with their columns.
type Marks = Vec<(Mark, usize)>;

/// Reads a decoded project file.
pub(super) fn read(text: &str) -> Result<Project> {
    let Some(shape) = detect(text)? else {
        if text.trim().is_empty() {
            return Err(csv_error(
                1,
                None,
                "the file is empty; expected a CurveLab project (kind,index,x,y,arc,t) \
                 or a list of x,y points",
            ));
        }
        // Only comments and metadata: an empty project.
        let mut builder = Builder::default();
        for (n, line) in lines(text) {
            if let Some(comment) = comment_text(line.trim()) {
                builder.comment(n, &comment)?;
            }
        }
        return builder.finish();
    };
    let mut builder = Builder::default();
    for (n, line) in lines(text) {
        if n > MAX_LINES {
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
    builder.finish()
}

fn too_many_lines(line: usize) -> Error {
    csv_error(
        line,
        None,
        "the file has more than 1 100 000 lines; CurveLab imports at most 1 100 000",
    )
}

/// Finds the delimiter and layout from the first row: the known header
/// decides, else the delimiter under which the row reads. Counting delimiters
/// is not enough: in `P;0;1,5;2,25` both `;` and `,` appear three times.
/// `None` when the file has no rows at all.
fn detect(text: &str) -> Result<Option<Shape>> {
    let mut sep = None;
    for (n, line) in lines(text) {
        if n > MAX_LINES {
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
            let shown: String = trimmed.chars().take(60).collect();
            return Err(csv_error(
                n,
                None,
                format!(
                    "expected the header kind,index,x,y,arc,t (or x,y for a plain list of \
                     points) or a first row such as P,0,120,80; found \"{shown}\""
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

/// A metadata entry as it is kept, and as it can be written and read back
/// unchanged: the key without `:` and control characters (line breaks), the
/// value on one line without trailing delimiters; `None` for an empty key.
pub(super) fn clean_metadata(key: &str, value: &str) -> Option<(String, String)> {
    let clean = |text: &str, colon: bool| -> String {
        text.chars()
            .map(|c| {
                if c.is_control() || (colon && c == ':') {
                    ' '
                } else {
                    c
                }
            })
            .collect()
    };
    let key = clean(key, true);
    let key = key.trim();
    if key.is_empty() {
        return None;
    }
    let value = clean(value, false);
    let value = strip_padding(value.trim()).trim();
    Some((key.to_owned(), value.to_owned()))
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
                format!("{name} is missing; expected a number"),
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
        Layout::Kinds => {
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
                            return Err(csv_error(
                                n,
                                Some(i + 1),
                                format!(
                                    "\"{}\" is not expected here: a {} row leaves arc and t empty",
                                    text(i),
                                    kind.to_ascii_uppercase()
                                ),
                            ));
                        }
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
                                "arc is missing; a C row needs its arc number (0, 1, 2, …)",
                            ))
                        }
                        arc => parse_index(arc).map_err(|m| csv_error(n, Some(5), m))?,
                    };
                    let t = number(5, "t")?;
                    Row::C { arc, t }
                }
                "" => {
                    return Err(csv_error(
                        n,
                        Some(1),
                        format!("the kind is missing; {KINDS}"),
                    ))
                }
                _ => {
                    return Err(csv_error(
                        n,
                        Some(1),
                        format!("\"{}\" is not a row kind; {KINDS}", text(0)),
                    ))
                }
            }
        }
    };
    if let Some(field) = extra {
        let what = match layout {
            Layout::Kinds => "a row has at most 6 fields (kind,index,x,y,arc,t)",
            Layout::Xy => "a plain list of points has two columns, x and y",
        };
        return Err(csv_error(
            n,
            Some(field.column),
            format!("unexpected value \"{}\": {what}", field.text),
        ));
    }
    Ok(Some((row, marks)))
}

/// Collects rows and metadata, checking each row against the ones before it.
#[derive(Debug, Default)]
struct Builder {
    curve: Option<(CurveKind, usize)>,
    metadata: Vec<(String, String)>,
    points: Vec<Point>,
    point_lines: Vec<usize>,
    vectors: Vec<Point>,
    ts: Vec<Vec<f64>>,
    last_c_line: usize,
    mark: Option<(Mark, usize)>,
}

impl Builder {
    /// Takes a comment line: `# curvelab 1`, `# curve: ID`, other `# key: value`
    /// lines (kept), or a plain comment (dropped).
    fn comment(&mut self, n: usize, comment: &str) -> Result<()> {
        let body = comment.strip_prefix('#').unwrap_or(comment).trim();
        if let Some(version) = version(body) {
            return match version {
                "1" => Ok(()),
                v if v.parse::<u64>().is_ok_and(|v| v > 1) => Err(csv_error(
                    n,
                    Some(1),
                    format!(
                        "this file is in CurveLab file format {v}, made by a newer CurveLab; \
                         this version reads format 1"
                    ),
                )),
                v => Err(csv_error(
                    n,
                    Some(1),
                    format!("\"{v}\" is not a file format version; expected \"# curvelab 1\""),
                )),
            };
        }
        let Some((key, value)) = body.split_once(':') else {
            return Ok(());
        };
        let Some((key, value)) = clean_metadata(key, value) else {
            return Ok(());
        };
        if !key.eq_ignore_ascii_case("curve") {
            self.metadata.push((key, value));
            return Ok(());
        }
        if let Some((_, first)) = self.curve {
            return Err(csv_error(
                n,
                Some(1),
                format!(
                    "a second \"# curve:\" line; the curve type is already set on line {first}"
                ),
            ));
        }
        let ids: Vec<&str> = CurveKind::ALL.iter().map(|k| k.id()).collect();
        let kind = CurveKind::parse(&value).map_err(|_| {
            let what = if value.is_empty() {
                "the curve type is missing after \"# curve:\"".to_owned()
            } else {
                format!("\"{value}\" is not a curve type")
            };
            csv_error(
                n,
                Some(1),
                format!("{what}; expected one of {}", ids.join(", ")),
            )
        })?;
        self.curve = Some((kind, n));
        Ok(())
    }

    /// Takes a data row.
    fn row(&mut self, n: usize, row: Row, marks: &[(Mark, usize)]) -> Result<()> {
        for &(mark, column) in marks {
            match self.mark {
                None => self.mark = Some((mark, n)),
                Some((first, line)) if first != mark => {
                    return Err(csv_error(
                        n,
                        Some(column),
                        format!(
                            "this number has {} but line {line} has {}; use one decimal mark in the whole file",
                            mark.name(),
                            first.name()
                        ),
                    ));
                }
                Some(_) => {}
            }
        }
        match row {
            Row::P(index, point) => {
                self.check_index(n, "P", index, self.points.len())?;
                self.check_room(n)?;
                self.points.push(point);
                self.point_lines.push(n);
            }
            Row::Xy(point) => {
                self.check_room(n)?;
                self.points.push(point);
                self.point_lines.push(n);
            }
            Row::V(index, point) => {
                let expected = self.vectors.len();
                self.check_index(n, "V", index, expected)?;
                if expected >= self.points.len() {
                    return Err(csv_error(
                        n,
                        Some(1),
                        format!(
                            "V {expected} comes before its point P {expected}; \
                             put each V row after the P row with the same index"
                        ),
                    ));
                }
                self.check_room(n)?;
                self.vectors.push(point);
            }
            Row::C { arc, t } => self.sample(n, arc, t)?,
        }
        Ok(())
    }

    /// Checks that P or V rows are numbered 0, 1, 2, … in order.
    fn check_index(
        &self,
        n: usize,
        kind: &str,
        index: Option<usize>,
        expected: usize,
    ) -> Result<()> {
        let Some(index) = index else { return Ok(()) };
        if index == expected {
            return Ok(());
        }
        let message = if index < expected && kind == "P" {
            format!(
                "P {index} is already on line {}; expected P {expected} here \
                 ({kind} rows are numbered 0, 1, 2, … in order)",
                self.point_lines[index]
            )
        } else if index < expected {
            format!("V {index} appears twice; expected V {expected} here (V rows are numbered 0, 1, 2, … in order)")
        } else {
            format!(
                "expected {kind} {expected} here, found {kind} {index}: \
                 {kind} rows are numbered 0, 1, 2, … in order, without gaps"
            )
        };
        Err(csv_error(n, Some(2), message))
    }

    /// Refuses the entry that would go over [`MAX_ENTRIES`].
    fn check_room(&self, n: usize) -> Result<()> {
        if self.points.len() + self.vectors.len() >= MAX_ENTRIES {
            return Err(csv_error(
                n,
                None,
                "more than 100 000 points and vectors; CurveLab imports at most 100 000",
            ));
        }
        Ok(())
    }

    /// Takes a `C` row: arcs in order from 0, each from t = 0 up to t = 1.
    fn sample(&mut self, n: usize, arc: usize, t: f64) -> Result<()> {
        if !(0.0..=1.0).contains(&t) {
            return Err(csv_error(n, Some(6), format!("t = {t} is outside 0 … 1")));
        }
        let current = self.ts.len().checked_sub(1);
        let new_arc = match current {
            None if arc == 0 => true,
            None => {
                return Err(csv_error(
                    n,
                    Some(5),
                    format!("expected arc 0 here, found arc {arc}: C rows go arc by arc, from arc 0"),
                ))
            }
            Some(c) if arc == c => false,
            Some(c) if arc == c + 1 => true,
            Some(c) => {
                return Err(csv_error(
                    n,
                    Some(5),
                    format!(
                        "expected arc {c} or {} here, found arc {arc}: C rows go arc by arc, from arc 0",
                        c + 1
                    ),
                ))
            }
        };
        if new_arc {
            self.check_arc_end()?;
            if t != 0.0 {
                return Err(csv_error(
                    n,
                    Some(6),
                    format!("arc {arc} starts at t = {t}; each arc's samples start at t = 0"),
                ));
            }
            self.ts.push(vec![t]);
        } else if let Some(ts) = self.ts.last_mut() {
            let previous = ts.last().copied().unwrap_or(0.0);
            if t <= previous {
                return Err(csv_error(
                    n,
                    Some(6),
                    format!(
                        "t = {t} does not come after the previous t = {previous}; \
                         the samples of an arc go up in t"
                    ),
                ));
            }
            ts.push(t);
        }
        self.last_c_line = n;
        Ok(())
    }

    /// Checks that the last arc so far ends at t = 1.
    fn check_arc_end(&self) -> Result<()> {
        let Some(ts) = self.ts.last() else {
            return Ok(());
        };
        match ts.last() {
            Some(&last) if last != 1.0 => Err(csv_error(
                self.last_c_line,
                Some(6),
                format!(
                    "arc {} ends at t = {last}; each arc's samples end at t = 1",
                    self.ts.len() - 1
                ),
            )),
            _ => Ok(()),
        }
    }

    /// Checks the file as a whole and builds the project.
    fn finish(self) -> Result<Project> {
        self.check_arc_end()?;
        let (p, v) = (self.points.len(), self.vectors.len());
        if v > 0 && v + 1 < p {
            return Err(csv_error(
                self.point_lines[v],
                Some(1),
                format!(
                    "P {v} has no V row: the file has {p} P rows but only {v} V rows; \
                     in a Hermite file every point has the V row of its vector \
                     (only the last point may be without one)"
                ),
            ));
        }
        let mut entries = Vec::with_capacity(p + v);
        let mut vectors = self.vectors.into_iter();
        for (i, point) in self.points.into_iter().enumerate() {
            entries.push(Entry::p(i, point));
            if let Some(tip) = vectors.next() {
                entries.push(Entry::v(i, tip));
            }
        }
        Ok(Project {
            curve: self.curve.map(|(kind, _)| kind),
            entries,
            recorded_ts: self.ts,
            metadata: self.metadata,
        })
    }
}

/// The version of a `curvelab N` line (the text after `#`), if it is one.
fn version(body: &str) -> Option<&str> {
    let rest = body
        .get(..8)?
        .eq_ignore_ascii_case("curvelab")
        .then(|| &body[8..])?;
    if rest.contains(':') || !(rest.is_empty() || rest.starts_with(char::is_whitespace)) {
        return None;
    }
    Some(rest.trim())
}
