//! The rules between rows: P and V numbering, C rows arc by arc, one decimal mark, metadata lines.

use super::number::{grouped, Mark};
use super::read::{csv_error, strip_padding, why, Row};
use super::MAX_CSV_ENTRIES;
use crate::{
    CatmullRom, Code, CurveFamily, CurveKind, Entry, Error, KochanekBartels, Point, Project,
    Quoted, Result,
};

/// Collects rows and metadata, checking each row against the ones before it.
#[derive(Debug, Default)]
pub(super) struct Builder {
    curve: Option<(CurveKind, usize)>,
    metadata: Vec<(String, String)>,
    metadata_lines: Vec<usize>,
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
    pub(super) fn comment(&mut self, n: usize, comment: &str) -> Result<()> {
        let body = comment.strip_prefix('#').unwrap_or(comment).trim();
        if let Some(version) = version(body) {
            return match version.parse::<u64>() {
                Ok(1) => Ok(()),
                Ok(v) if v > 1 => Err(csv_error(
                    n,
                    Some(1),
                    why(
                        Code::NewerVersion,
                        vec![("version", v.to_string().into())],
                        format!(
                            "this file is in CurveLab file format {v}, made by a newer CurveLab; \
                             this version reads format 1"
                        ),
                    ),
                )),
                _ if version.is_empty() => Err(csv_error(
                    n,
                    Some(1),
                    why(
                        Code::MissingVersion,
                        vec![],
                        "the file format version is missing; expected \"# curvelab 1\"",
                    ),
                )),
                _ => {
                    let version = Quoted::new(version);
                    Err(csv_error(
                        n,
                        Some(1),
                        why(
                            Code::BadVersion,
                            vec![("value", (&version).into())],
                            format!(
                                "\"{version}\" is not a file format version; expected \"# curvelab 1\""
                            ),
                        ),
                    ))
                }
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
            self.metadata_lines.push(n);
            return Ok(());
        }
        if let Some((_, first)) = self.curve {
            return Err(csv_error(
                n,
                Some(1),
                why(
                    Code::SecondCurveLine,
                    vec![("first", first.into())],
                    format!(
                        "a second \"# curve:\" line; the curve type is already set on line {first}"
                    ),
                ),
            ));
        }
        let kind = CurveKind::parse(&value).map_err(|_| {
            let ids = CurveKind::ids();
            let (code, args, what) = if value.is_empty() {
                (
                    Code::MissingCurveType,
                    vec![("ids", ids.as_str().into())],
                    "the curve type is missing after \"# curve:\"".to_owned(),
                )
            } else {
                let value = Quoted::new(&value);
                (
                    Code::UnknownCurveType,
                    vec![("value", (&value).into()), ("ids", ids.as_str().into())],
                    format!("\"{value}\" is not a curve type"),
                )
            };
            csv_error(
                n,
                Some(1),
                why(code, args, format!("{what}; expected one of {ids}")),
            )
        })?;
        self.curve = Some((kind, n));
        Ok(())
    }

    /// Takes a data row.
    pub(super) fn row(&mut self, n: usize, row: Row, marks: &[(Mark, usize)]) -> Result<()> {
        for &(mark, column) in marks {
            match self.mark {
                None => self.mark = Some((mark, n)),
                Some((first, line)) if first != mark => {
                    let code = match mark {
                        Mark::Comma => Code::CommaAfterPoint,
                        Mark::Point => Code::PointAfterComma,
                    };
                    return Err(csv_error(
                        n,
                        Some(column),
                        why(
                            code,
                            vec![("first", line.into())],
                            format!(
                                "this number has {} but line {line} has {}; use one decimal mark in the whole file",
                                mark.name(),
                                first.name()
                            ),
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
                        why(
                            Code::VectorBeforePoint,
                            vec![("index", expected.into())],
                            format!(
                                "V {expected} comes before its point P {expected}; \
                                 put each V row after the P row with the same index"
                            ),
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
        let reason = if index < expected && kind == "P" {
            let first = self.point_lines[index];
            why(
                Code::RepeatedPoint,
                vec![
                    ("index", index.into()),
                    ("first", first.into()),
                    ("expected", expected.into()),
                ],
                format!(
                    "P {index} is already on line {first}; expected P {expected} here \
                     ({kind} rows are numbered 0, 1, 2, … in order)"
                ),
            )
        } else if index < expected {
            why(
                Code::RepeatedVector,
                vec![("index", index.into()), ("expected", expected.into())],
                format!("V {index} appears twice; expected V {expected} here (V rows are numbered 0, 1, 2, … in order)"),
            )
        } else {
            why(
                Code::IndexGap,
                vec![
                    ("row", kind.into()),
                    ("expected", expected.into()),
                    ("index", index.into()),
                ],
                format!(
                    "expected {kind} {expected} here, found {kind} {index}: \
                     {kind} rows are numbered 0, 1, 2, … in order, without gaps"
                ),
            )
        };
        Err(csv_error(n, Some(2), reason))
    }

    /// Refuses the entry that would go over [`MAX_CSV_ENTRIES`].
    fn check_room(&self, n: usize) -> Result<()> {
        if self.points.len() + self.vectors.len() >= MAX_CSV_ENTRIES {
            return Err(csv_error(
                n,
                None,
                why(
                    Code::TooManyEntries,
                    vec![("max", grouped(MAX_CSV_ENTRIES).into())],
                    format!(
                        "more than {max} points and vectors; CurveLab imports at most {max}",
                        max = grouped(MAX_CSV_ENTRIES)
                    ),
                ),
            ));
        }
        Ok(())
    }

    /// Takes a `C` row: arcs in order from 0, each from t = 0 up to t = 1.
    fn sample(&mut self, n: usize, arc: usize, t: f64) -> Result<()> {
        if !(0.0..=1.0).contains(&t) {
            return Err(csv_error(
                n,
                Some(6),
                why(
                    Code::TOutOfRange,
                    vec![("t", t.into())],
                    format!("t = {t} is outside 0 … 1"),
                ),
            ));
        }
        let current = self.ts.len().checked_sub(1);
        let new_arc = match current {
            None if arc == 0 => true,
            None => {
                return Err(csv_error(
                    n,
                    Some(5),
                    why(
                        Code::FirstArcNotZero,
                        vec![("arc", arc.into())],
                        format!("expected arc 0 here, found arc {arc}: C rows go arc by arc, from arc 0"),
                    ),
                ))
            }
            Some(c) if arc == c => false,
            Some(c) if arc == c + 1 => true,
            Some(c) => {
                return Err(csv_error(
                    n,
                    Some(5),
                    why(
                        Code::ArcGap,
                        vec![
                            ("current", c.into()),
                            ("next", (c + 1).into()),
                            ("arc", arc.into()),
                        ],
                        format!(
                            "expected arc {c} or {} here, found arc {arc}: C rows go arc by arc, from arc 0",
                            c + 1
                        ),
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
                    why(
                        Code::ArcStart,
                        vec![("arc", arc.into()), ("t", t.into())],
                        format!("arc {arc} starts at t = {t}; each arc's samples start at t = 0"),
                    ),
                ));
            }
            self.ts.push(vec![t]);
        } else if let Some(ts) = self.ts.last_mut() {
            let previous = ts.last().copied().unwrap_or(0.0);
            if t <= previous {
                return Err(csv_error(
                    n,
                    Some(6),
                    why(
                        Code::TNotIncreasing,
                        vec![("t", t.into()), ("previous", previous.into())],
                        format!(
                            "t = {t} does not come after the previous t = {previous}; \
                             the samples of an arc go up in t"
                        ),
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
            Some(&last) if last != 1.0 => {
                let arc = self.ts.len() - 1;
                Err(csv_error(
                    self.last_c_line,
                    Some(6),
                    why(
                        Code::ArcEnd,
                        vec![("arc", arc.into()), ("t", last.into())],
                        format!("arc {arc} ends at t = {last}; each arc's samples end at t = 1"),
                    ),
                ))
            }
            _ => Ok(()),
        }
    }

    /// Checks the file as a whole and builds the project, with the line of
    /// each metadata entry.
    pub(super) fn finish_located(self) -> Result<(Project, Vec<usize>)> {
        self.check_arc_end()?;
        self.check_settings()?;
        let (p, v) = (self.points.len(), self.vectors.len());
        if v > 0 && v + 1 < p {
            return Err(csv_error(
                self.point_lines[v],
                Some(1),
                why(
                    Code::MissingVectorRow,
                    vec![
                        ("index", v.into()),
                        ("points", p.into()),
                        ("vectors", v.into()),
                    ],
                    format!(
                        "P {v} has no V row: the file has {p} P rows but only {v} V rows; \
                     in a Hermite file every point has the V row of its vector \
                     (only the last point may be without one)"
                    ),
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
        let project = Project {
            curve: self.curve.map(|(kind, _)| kind),
            entries,
            recorded_ts: self.ts,
            metadata: self.metadata,
            length_column: false,
        };
        Ok((project, self.metadata_lines))
    }
}

impl Builder {
    /// Checks the settings lines of a Catmull-Rom file (`# alpha:`, `# tension:`) or of a
    /// Kochanek–Bartels one (`# tension:`, `# bias:`, `# continuity:`): each at most once,
    /// each a number in its range. Files of other types keep such lines as plain metadata,
    /// unread.
    fn check_settings(&self) -> Result<()> {
        let family = match self.curve {
            Some((kind, _)) => kind.family(),
            None => return Ok(()),
        };
        let keys: &[&str] = match family {
            CurveFamily::CatmullRom => &[CatmullRom::ALPHA_KEY, CatmullRom::TENSION_KEY],
            CurveFamily::KochanekBartels => &[
                KochanekBartels::TENSION_KEY,
                KochanekBartels::BIAS_KEY,
                KochanekBartels::CONTINUITY_KEY,
            ],
            CurveFamily::Hermite
            | CurveFamily::Bezier
            | CurveFamily::Coons
            | CurveFamily::Natural => return Ok(()),
        };
        for &key in keys {
            let mut first: Option<usize> = None;
            for ((k, value), &n) in self.metadata.iter().zip(&self.metadata_lines) {
                if !k.eq_ignore_ascii_case(key) {
                    continue;
                }
                if let Some(first) = first {
                    return Err(csv_error(
                        n,
                        Some(1),
                        why(
                            Code::SecondSettingLine,
                            vec![("name", key.into()), ("first", first.into())],
                            format!(
                                "a second \"# {key}:\" line; it is already set on line {first}"
                            ),
                        ),
                    ));
                }
                first = Some(n);
                let one = [(k.clone(), value.clone())];
                let read = if family == CurveFamily::CatmullRom {
                    CatmullRom::from_metadata(&one).map(drop)
                } else {
                    KochanekBartels::from_metadata(&one).map(drop)
                };
                if let Err(e) = read {
                    let code = match e {
                        Error::BadTension(_) => Code::CsvBadTension,
                        Error::BadBias(_) => Code::CsvBadBias,
                        Error::BadContinuity(_) => Code::CsvBadContinuity,
                        _ => Code::CsvBadAlpha,
                    };
                    return Err(csv_error(n, Some(1), why(code, e.args(), e.to_string())));
                }
            }
        }
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_lines() {
        assert_eq!(version("curvelab 1"), Some("1"), "canonical");
        assert_eq!(version("CurveLab   2"), Some("2"), "any case");
        assert_eq!(version("curvelab"), Some(""), "no number");
        assert_eq!(version("curvelabs rock"), None, "another word");
        assert_eq!(version("curvelab: 1"), None, "a metadata key");
    }

    #[test]
    fn metadata_is_cleaned_for_writing_back() {
        assert_eq!(
            clean_metadata(" a:b\n ", " x\ry ;;"),
            Some(("a b".to_owned(), "x y".to_owned())),
            "colon and line breaks"
        );
        assert_eq!(clean_metadata(" \t", "x"), None, "empty key");
    }

    #[test]
    fn hermite_pairs_are_interleaved() {
        let mut builder = Builder::default();
        let p = |x| Row::P(None, Point::new(x, 0.0));
        let v = |x| Row::V(None, Point::new(x, 1.0));
        for (n, row) in [p(0.0), p(1.0), v(0.0), v(1.0)].into_iter().enumerate() {
            builder.row(n + 1, row, &[]).unwrap();
        }
        let (project, _) = builder.finish_located().unwrap();
        let xs: Vec<f64> = project.placed().iter().map(|q| q.x + 10.0 * q.y).collect();
        assert_eq!(xs, [0.0, 10.0, 1.0, 11.0], "P0 V0 P1 V1: {project:?}");
    }
}
