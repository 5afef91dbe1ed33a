//! The one error type of `curvelab-core`, with messages a student can read as they are.

use crate::error_code::{Arg, Args, Code};
use crate::{CurveKind, Quoted};

/// A value typed by a person (a command-line option) that is not one: the
/// message says what was typed and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ParseValueError(pub(crate) String);

/// A result whose error is [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in the core. Every message is a full sentence
/// that says what was wrong and, where it helps, what was expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The curve id is not one of the known ones.
    #[error("\"{0}\" is not a curve type; expected one of {ids}", ids = CurveKind::ids())]
    UnknownCurve(Quoted),
    /// Fewer points than the curve type needs.
    #[error("a \"{kind}\" curve needs at least {needed} points, but {got} {} given", if *got == 1 { "was" } else { "were" })]
    TooFewPoints {
        /// The curve type.
        kind: CurveKind,
        /// The minimum number of placed points.
        needed: usize,
        /// How many were given.
        got: usize,
    },
    /// More points than the curve type takes.
    #[error("a \"{kind}\" curve takes at most {allowed} points, but {got} {} given", if *got == 1 { "was" } else { "were" })]
    TooManyPoints {
        /// The curve type.
        kind: CurveKind,
        /// The maximum number of placed points.
        allowed: usize,
        /// How many were given.
        got: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("point {index} has a coordinate that is not a finite number")]
    NonFinite {
        /// Index of the offending point in the placed list.
        index: usize,
    },
    /// A sampling step outside the allowed range.
    #[error("the step Δt = {0} is outside the allowed range 0.0001 … 1")]
    BadStep(f64),
    /// A spacing along the curve that is not a positive length.
    #[error("the spacing Δs = {0} is not a positive length")]
    BadSpacing(f64),
    /// A request that would produce more samples than one call may.
    #[error("that would make {requested} curve samples; at most {limit} are allowed in one go")]
    TooManySamples {
        /// How many samples the request would make.
        requested: usize,
        /// The limit.
        limit: usize,
    },
    /// A file that does not say which curve it holds, read without a type chosen.
    #[error(
        "the file does not say which curve type it holds (it has no \"# curve:\" line): choose one"
    )]
    NoCurveType,
    /// A Hermite list ends with a point that has no vector after it.
    #[error("P{point} has no vector yet: a Hermite curve needs each point followed by the tip of its vector")]
    MissingVector {
        /// Index of the point without a vector (P0, P1, …).
        point: usize,
    },
    /// A coordinate so large that the curve could not be computed reliably.
    #[error("point {index} lies too far out: coordinates must be within ±{limit:e}")]
    CoordinateTooLarge {
        /// Index of the offending point in the placed list.
        index: usize,
        /// The largest allowed absolute coordinate.
        limit: f64,
    },
    /// A Catmull-Rom parametrisation α that is not a number from 0 to 1.
    #[error("\"{0}\" is not a parametrisation α; expected a number from 0 to 1 (0 uniform, 0.5 centripetal, 1 chordal)")]
    BadAlpha(Quoted),
    /// A cardinal spline tension τ that is not a number from −1 to 1.
    #[error(
        "\"{0}\" is not a tension τ; expected a number from -1 to 1 (0 Catmull-Rom, 1 no tangents)"
    )]
    BadTension(Quoted),
    /// A Kochanek–Bartels bias B that is not a number from −1 to 1.
    #[error("\"{0}\" is not a bias B; expected a number from -1 to 1 (0 both chords alike)")]
    BadBias(Quoted),
    /// A Kochanek–Bartels continuity C that is not a number from −1 to 1.
    #[error("\"{0}\" is not a continuity C; expected a number from -1 to 1 (0 smooth joins)")]
    BadContinuity(Quoted),
    /// Two consecutive Catmull-Rom points at the same place: a zero-length
    /// segment, which the knot intervals would divide by.
    #[error("P{first} and P{second} are at the same place: a Catmull-Rom segment needs two different points")]
    ZeroSegment {
        /// The index of the first of the two points (P0, P1, …).
        first: usize,
        /// The index of the second, `first + 1`.
        second: usize,
    },
    /// A curve parameter t that is not a number from 0 to 1.
    #[error("the parameter t = {0} must be a number from 0 to 1")]
    BadParameter(f64),
    /// An arc index past the last arc.
    #[error("arc {arc} does not exist: this curve has {arcs} arc(s), numbered from 0")]
    NoSuchArc {
        /// The requested arc.
        arc: usize,
        /// How many arcs the curve has.
        arcs: usize,
    },
    /// A Bézier curve of degree above 3 asked for as one cubic.
    #[error("a Bézier curve of degree {0} is not a cubic, so it has no single cubic Bézier form")]
    NotCubic(usize),
    /// Degree elevation asked of a curve that is not a Bézier curve.
    #[error("only a Bézier curve has a degree to raise, but this is a \"{0}\" curve")]
    NotBezier(CurveKind),
    /// A conversion between curve types that is not exact for this curve.
    #[error("a \"{kind}\" curve of {points} points has no exact form as a \"{to}\" curve")]
    NoExactForm {
        /// The curve's type.
        kind: CurveKind,
        /// The type asked for.
        to: CurveKind,
        /// How many control points the curve has.
        points: usize,
    },
    /// A Catmull-Rom curve with α > 0 asked for as Hermite-n: two arcs meet with different
    /// tangents, and a Hermite point has one vector.
    #[error("the Hermite form is exact only for uniform Catmull-Rom (α = 0): with α = {alpha} the two arcs meeting at P{point} have different tangent vectors there")]
    NotUniform {
        /// The curve's parametrisation α.
        alpha: f64,
        /// The first point where the two tangents differ.
        point: usize,
    },
    /// A de Casteljau construction too large to show.
    #[error("the de Casteljau construction is shown for up to {limit} control points, but this curve has {points}")]
    ConstructionTooLarge {
        /// How many control points the curve has.
        points: usize,
        /// The most for which the construction is built.
        limit: usize,
    },
    /// A project file (CSV) that cannot be read: where, and what was expected.
    #[error("{}", located(*line, *column, message))]
    Csv {
        /// The line of the file, from 1.
        line: usize,
        /// The field of that line, from 1, when the problem is in one field.
        column: Option<usize>,
        /// What is wrong and what was expected, without the location; text it quotes from the
        /// file is a [`Quoted`] excerpt.
        message: String,
        /// The stable code of what is wrong.
        code: Code,
        /// The arguments of the message, by name.
        args: Args,
    },
    /// A file that is not UTF-8 text (a legacy code page, a workbook, an image).
    #[error("{}", match line { Some(line) => located(*line, None, message), None => message.clone() })]
    Encoding {
        /// The line of the first byte that could not be read, when known.
        line: Option<usize>,
        /// What the file seems to be and how to save it as UTF-8.
        message: String,
        /// The stable code of what is wrong.
        code: Code,
        /// The arguments of the message, by name.
        args: Args,
    },
    /// A file over the size that an import reads.
    #[error("the file has {size} bytes, but at most {limit} bytes (32 MiB) can be imported")]
    FileTooLarge {
        /// The size of the file in bytes.
        size: usize,
        /// The limit in bytes.
        limit: usize,
    },
    /// The scale of an exported picture is not a finite number in 0.25 … 8.
    #[error("the image scale {0} is outside the allowed range 0.25 … 8")]
    BadScale(f32),
    /// A point of a picture cannot be drawn.
    #[error("{what}{index} cannot be drawn: {reason}")]
    Undrawable {
        /// What the point is, e.g. "point P", "vector tip V", "curve sample ".
        what: &'static str,
        /// Its index among its kind.
        index: usize,
        /// Why it cannot be drawn.
        reason: &'static str,
        /// [`Code::UndrawableNonFinite`] or [`Code::UndrawableTooFar`].
        code: Code,
    },
    /// A tolerance for checking an answer that is not a finite number ≥ 0.
    #[error("the tolerance {0} must be a number of canvas units, 0 or more")]
    BadTolerance(f64),
    /// A sketch (a project without a curve type) of fewer than two points.
    #[error("a sketched curve needs at least 2 points, but {got} {} given", if *got == 1 { "was" } else { "were" })]
    TooFewSketchPoints {
        /// How many points the sketch has.
        got: usize,
    },
    /// An exercise task number that is not one of the paper's four (see the
    /// crate docs).
    #[error("\"{0}\" is not an exercise task; expected 1, 2, 3 or 4 (or custom for an exercise made from a curve)")]
    UnknownTask(Quoted),
    /// An exercise that asks nothing, or asks for what the curve does not have.
    #[error("{0}")]
    BadExercise(String),
    /// An answer with not one point for each thing the exercise asks to place.
    #[error("the answer has {got} points, but this exercise asks for {expected}")]
    AnswerCount {
        /// How many points the exercise asks for.
        expected: usize,
        /// How many the answer has.
        got: usize,
    },
    /// The PNG encoder failed.
    #[error("the PNG image could not be written: {0}")]
    ImageEncoding(String),
}

impl Error {
    /// The line of the file an error is about (from 1), if it is about one.
    pub fn line(&self) -> Option<usize> {
        match self {
            Self::Csv { line, .. } => Some(*line),
            Self::Encoding { line, .. } => *line,
            _ => None,
        }
    }

    /// The stable code of this error, for a user interface to word it in its language.
    pub fn code(&self) -> Code {
        match self {
            Self::UnknownCurve(_) => Code::UnknownCurve,
            Self::TooFewPoints { .. } => Code::TooFewPoints,
            Self::TooManyPoints { .. } => Code::TooManyPoints,
            Self::NonFinite { .. } => Code::NonFinite,
            Self::BadStep(_) => Code::BadStep,
            Self::BadSpacing(_) => Code::BadSpacing,
            Self::TooManySamples { .. } => Code::TooManySamples,
            Self::NoCurveType => Code::NoCurveType,
            Self::MissingVector { .. } => Code::MissingVector,
            Self::CoordinateTooLarge { .. } => Code::CoordinateTooLarge,
            Self::BadParameter(_) => Code::BadParameter,
            Self::BadAlpha(_) => Code::BadAlpha,
            Self::BadTension(_) => Code::BadTension,
            Self::BadBias(_) => Code::BadBias,
            Self::BadContinuity(_) => Code::BadContinuity,
            Self::ZeroSegment { .. } => Code::ZeroSegment,
            Self::NoSuchArc { .. } => Code::NoSuchArc,
            Self::NotCubic(_) => Code::NotCubic,
            Self::NotBezier(_) => Code::NotBezier,
            Self::NoExactForm { .. } => Code::NoExactForm,
            Self::NotUniform { .. } => Code::NotUniform,
            Self::ConstructionTooLarge { .. } => Code::ConstructionTooLarge,
            Self::Csv { code, .. }
            | Self::Encoding { code, .. }
            | Self::Undrawable { code, .. } => *code,
            Self::FileTooLarge { .. } => Code::FileTooLarge,
            Self::BadScale(_) => Code::BadScale,
            Self::ImageEncoding(_) => Code::ImageEncoding,
            Self::BadTolerance(_) => Code::BadTolerance,
            Self::TooFewSketchPoints { .. } => Code::TooFewSketchPoints,
            Self::UnknownTask(_) => Code::UnknownTask,
            Self::BadExercise(_) => Code::BadExercise,
            Self::AnswerCount { .. } => Code::AnswerCount,
        }
    }

    /// The arguments of the message, by name; a curve type is its id (`kind`),
    /// what an undrawable point is one of `point`, `vector`, `sample`, `r-point` (`what`);
    /// numbers the message writes grouped or in exponent form are text as it shows them.
    pub fn args(&self) -> Args {
        match self {
            Self::UnknownCurve(value) => vec![
                ("value", value.into()),
                ("ids", CurveKind::ids().as_str().into()),
            ],
            Self::TooFewPoints { kind, needed, got } => vec![
                ("kind", kind.id().into()),
                ("needed", (*needed).into()),
                ("got", (*got).into()),
            ],
            Self::TooManyPoints { kind, allowed, got } => vec![
                ("kind", kind.id().into()),
                ("allowed", (*allowed).into()),
                ("got", (*got).into()),
            ],
            Self::NonFinite { index } => vec![("index", (*index).into())],
            Self::BadStep(dt) => vec![("dt", (*dt).into())],
            Self::BadSpacing(ds) => vec![("ds", (*ds).into())],
            Self::TooManySamples { requested, limit } => {
                vec![
                    ("requested", (*requested).into()),
                    ("limit", (*limit).into()),
                ]
            }
            Self::NoCurveType => vec![],
            Self::MissingVector { point } => vec![("point", (*point).into())],
            Self::CoordinateTooLarge { index, limit } => {
                vec![
                    ("index", (*index).into()),
                    ("limit", format!("{limit:e}").into()),
                ]
            }
            Self::BadParameter(t) => vec![("t", (*t).into())],
            Self::BadAlpha(value)
            | Self::BadTension(value)
            | Self::BadBias(value)
            | Self::BadContinuity(value) => vec![("value", value.into())],
            Self::ZeroSegment { first, second } => {
                vec![("first", (*first).into()), ("second", (*second).into())]
            }
            Self::NoSuchArc { arc, arcs } => vec![("arc", (*arc).into()), ("arcs", (*arcs).into())],
            Self::NotCubic(degree) => vec![("degree", (*degree).into())],
            Self::NotBezier(kind) => vec![("kind", kind.id().into())],
            Self::NoExactForm { kind, to, points } => vec![
                ("kind", kind.id().into()),
                ("points", (*points).into()),
                ("to", to.id().into()),
            ],
            Self::NotUniform { alpha, point } => {
                vec![("alpha", (*alpha).into()), ("point", (*point).into())]
            }
            Self::ConstructionTooLarge { points, limit } => {
                vec![("points", (*points).into()), ("limit", (*limit).into())]
            }
            Self::Csv { args, .. } | Self::Encoding { args, .. } => args.clone(),
            Self::FileTooLarge { size, limit } => {
                vec![("size", (*size).into()), ("limit", (*limit).into())]
            }
            Self::BadScale(scale) => {
                // As the message shows it: 0.1, not the f32's 0.10000000149.
                let shown = scale.to_string().parse().unwrap_or(f64::from(*scale));
                vec![("scale", Arg::Number(shown))]
            }
            Self::Undrawable { what, index, .. } => {
                let what = match *what {
                    "vector tip V" => "vector",
                    "curve sample " => "sample",
                    "point R" => "r-point",
                    _ => "point",
                };
                vec![("what", Arg::from(what)), ("index", (*index).into())]
            }
            Self::ImageEncoding(reason) => vec![("reason", reason.as_str().into())],
            Self::BadTolerance(value) => vec![("value", (*value).into())],
            Self::TooFewSketchPoints { got } => vec![("got", (*got).into())],
            Self::UnknownTask(value) => vec![("value", value.into())],
            // The exercise module words these itself (which entries, which curve).
            Self::BadExercise(message) => vec![("message", message.as_str().into())],
            Self::AnswerCount { expected, got } => {
                vec![("expected", (*expected).into()), ("got", (*got).into())]
            }
        }
    }

    /// The field (from 1) of that line, if the error is about one field.
    pub fn column(&self) -> Option<usize> {
        match self {
            Self::Csv { column, .. } => *column,
            _ => None,
        }
    }
}

/// `line 7, column 3: message`, or `line 7: message` without a column.
fn located(line: usize, column: Option<usize>, message: &str) -> String {
    match column {
        Some(column) => format!("line {line}, column {column}: {message}"),
        None => format!("line {line}: {message}"),
    }
}
