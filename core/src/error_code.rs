//! A stable code and named arguments for every error, so that a user interface
//! can say the same thing in its own language; the English message stays the
//! error's `Display`.

use serde::Serialize;

use crate::Quoted;

/// One argument of an error message: a count, a number, the core's own text, or text from the
/// file (an excerpt, see [`Quoted`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum Arg {
    /// A whole number: an index, a line, a count.
    Count(usize),
    /// A number as it was given (a t, a Δt, a scale).
    Number(f64),
    /// Text the core writes itself, shown as it is: a curve id, a number as the message writes it.
    Text(String),
    /// Text from the file, as the message quotes it: cut and with its control characters escaped.
    Quoted(Quoted),
}

/// The arguments of one error, by name, in the order the English message uses them.
pub type Args = Vec<(&'static str, Arg)>;

impl From<usize> for Arg {
    fn from(n: usize) -> Self {
        Self::Count(n)
    }
}

impl From<f64> for Arg {
    fn from(x: f64) -> Self {
        Self::Number(x)
    }
}

impl From<&str> for Arg {
    fn from(text: &str) -> Self {
        Self::Text(text.to_owned())
    }
}

impl From<String> for Arg {
    fn from(text: String) -> Self {
        Self::Text(text)
    }
}

impl From<Quoted> for Arg {
    fn from(text: Quoted) -> Self {
        Self::Quoted(text)
    }
}

impl From<&Quoted> for Arg {
    fn from(text: &Quoted) -> Self {
        Self::Quoted(text.clone())
    }
}

/// Declares [`Code`] with its string form and the list of all codes at once,
/// so that no code can be left out of [`Code::ALL`].
macro_rules! codes {
    ($($(#[$doc:meta])* $name:ident = $code:literal,)*) => {
        /// What went wrong, as a stable code such as `csv.bad-number`; a user
        /// interface looks its wording up by [`Code::as_str`].
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[non_exhaustive]
        pub enum Code {
            $($(#[$doc])* $name,)*
        }

        impl Code {
            /// Every code, in declaration order.
            pub const ALL: &'static [Self] = &[$(Self::$name,)*];

            /// The code as a string, e.g. `"csv.bad-number"`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(Self::$name => $code,)*
                }
            }
        }
    };
}

codes! {
    /// Not one of the ten curve ids.
    UnknownCurve = "curve.unknown",
    /// Fewer points than the curve type needs.
    TooFewPoints = "curve.too-few-points",
    /// More points than the curve type takes.
    TooManyPoints = "curve.too-many-points",
    /// A coordinate that is NaN or infinite.
    NonFinite = "curve.non-finite",
    /// A Hermite point without its vector.
    MissingVector = "curve.missing-vector",
    /// A coordinate too far out.
    CoordinateTooLarge = "curve.coordinate-too-large",
    /// A t outside 0 … 1.
    BadParameter = "curve.bad-t",
    /// An arc past the last.
    NoSuchArc = "curve.no-such-arc",
    /// A Catmull-Rom α outside 0 … 1.
    BadAlpha = "curve.bad-alpha",
    /// A cardinal tension τ outside −1 … 1.
    BadTension = "curve.bad-tension",
    /// A Kochanek–Bartels bias B outside −1 … 1.
    BadBias = "curve.bad-bias",
    /// A Kochanek–Bartels continuity C outside −1 … 1.
    BadContinuity = "curve.bad-continuity",
    /// Two consecutive Catmull-Rom points at the same place: a zero-length segment.
    ZeroSegment = "curve.zero-segment",
    /// A Bézier of degree above 3 asked for as a cubic.
    NotCubic = "curve.not-cubic",
    /// Degree elevation of a curve that is not a Bézier curve.
    NotBezier = "curve.not-bezier",
    /// A conversion between types that is not exact for the curve.
    NoExactForm = "curve.no-exact-form",
    /// A Catmull-Rom curve with α > 0 whose arcs meet with different tangents, as Hermite-n.
    NotUniform = "curve.not-uniform",
    /// A de Casteljau construction too large to show.
    ConstructionTooLarge = "curve.construction-too-large",
    /// A Δt outside its range.
    BadStep = "sample.bad-step",
    /// A Δs that is not a positive length.
    BadSpacing = "sample.bad-spacing",
    /// Too many samples in one call.
    TooManySamples = "sample.too-many",
    /// A file without a `# curve:` line, read without a chosen type.
    NoCurveType = "file.no-curve-type",
    /// A file over the import size.
    FileTooLarge = "file.too-large",
    /// An image scale outside 0.25 … 8.
    BadScale = "image.bad-scale",
    /// A point of the picture with a coordinate that is not finite.
    UndrawableNonFinite = "image.non-finite",
    /// A point of the picture too far from the origin.
    UndrawableTooFar = "image.too-far",
    /// The PNG encoder failed.
    ImageEncoding = "image.encoding",
    /// A tolerance that is not a finite number of canvas units, 0 or more.
    BadTolerance = "check.bad-tolerance",
    /// A sketch of fewer than two points.
    TooFewSketchPoints = "check.sketch-too-few",
    /// Not one of the paper's four exercise tasks (see the crate docs).
    UnknownTask = "exercise.unknown-task",
    /// An exercise that asks nothing, or what its curve does not have.
    BadExercise = "exercise.bad",
    /// An answer with not one point per asked entry.
    AnswerCount = "exercise.answer-count",
    /// A bad `# exercise` line, or a file that is not the exercise it says.
    ExerciseFile = "exercise.file",
    /// A spreadsheet workbook or a zip archive.
    Workbook = "encoding.workbook",
    /// An old Excel workbook.
    OldExcel = "encoding.old-excel",
    /// A PNG image.
    PngFile = "encoding.png",
    /// A PDF document.
    PdfFile = "encoding.pdf",
    /// NUL bytes in UTF-8 text.
    NulBytes = "encoding.nul-bytes",
    /// Bytes that are not UTF-8.
    NotUtf8 = "encoding.not-utf8",
    /// UTF-16 with an odd number of bytes.
    Utf16Odd = "encoding.utf16-odd",
    /// UTF-16 with a character that cannot be read.
    Utf16Bad = "encoding.utf16-bad",
    /// An empty file.
    CsvEmpty = "csv.empty",
    /// More lines than an import reads.
    TooManyLines = "csv.too-many-lines",
    /// More points and vectors than an import reads.
    TooManyEntries = "csv.too-many-entries",
    /// A first line that is neither a header nor a row.
    UnknownHeader = "csv.unknown-header",
    /// An empty number field.
    MissingNumber = "csv.missing-number",
    /// Text that is not a number.
    NotANumber = "csv.not-a-number",
    /// NaN or infinity.
    NumberNotFinite = "csv.not-finite",
    /// A number beyond f64.
    NumberTooLarge = "csv.number-too-large",
    /// A number with both a decimal point and a decimal comma.
    BothMarks = "csv.both-marks",
    /// A decimal comma in a comma-separated file.
    CommaInCommaFile = "csv.comma-in-comma-file",
    /// More than one decimal mark.
    ManyMarks = "csv.many-marks",
    /// Spaces or thousands separators inside a number.
    SpacesInNumber = "csv.spaces-in-number",
    /// A decimal comma after a file that used a decimal point.
    CommaAfterPoint = "csv.comma-after-point",
    /// A decimal point after a file that used a decimal comma.
    PointAfterComma = "csv.point-after-comma",
    /// An index that is not a whole number.
    BadIndex = "csv.bad-index",
    /// A quote not closed on its line.
    UnclosedQuote = "csv.unclosed-quote",
    /// Text after a closing quote.
    TextAfterQuote = "csv.text-after-quote",
    /// Text after a closing quote in a tab-separated file.
    TextAfterQuoteTab = "csv.text-after-quote-tab",
    /// An arc or t value in a P or V row.
    ArcOrTInPointRow = "csv.arc-or-t-in-point-row",
    /// An s value (the length column) in a P or V row.
    LengthInPointRow = "csv.length-in-point-row",
    /// A C row without its arc.
    MissingArc = "csv.missing-arc",
    /// A row without a kind.
    MissingKind = "csv.missing-kind",
    /// A row kind other than P, V and C.
    UnknownKind = "csv.unknown-kind",
    /// A seventh field in a row.
    ExtraField = "csv.extra-field",
    /// An eighth field in a row of a file with the length column.
    ExtraFieldWithLength = "csv.extra-field-with-length",
    /// A third column in a plain x,y list.
    ExtraColumn = "csv.extra-column",
    /// A file format newer than this version reads.
    NewerVersion = "csv.newer-version",
    /// `# curvelab` without a version.
    MissingVersion = "csv.missing-version",
    /// `# curvelab` with something that is not a version.
    BadVersion = "csv.bad-version",
    /// A second `# curve:` line.
    SecondCurveLine = "csv.second-curve-line",
    /// `# curve:` without a type.
    MissingCurveType = "csv.missing-curve-type",
    /// `# curve:` with an unknown type.
    UnknownCurveType = "csv.unknown-curve-type",
    /// A V row before its P row.
    VectorBeforePoint = "csv.vector-before-point",
    /// A P index that was already used.
    RepeatedPoint = "csv.repeated-point",
    /// A V index that was already used.
    RepeatedVector = "csv.repeated-vector",
    /// A P or V index past the next one.
    IndexGap = "csv.index-gap",
    /// A t outside 0 … 1 in a C row.
    TOutOfRange = "csv.t-out-of-range",
    /// C rows that do not start with arc 0.
    FirstArcNotZero = "csv.first-arc-not-zero",
    /// C rows that skip an arc.
    ArcGap = "csv.arc-gap",
    /// An arc whose samples do not start at t = 0.
    ArcStart = "csv.arc-start",
    /// An arc whose samples do not end at t = 1.
    ArcEnd = "csv.arc-end",
    /// A t not above the previous one.
    TNotIncreasing = "csv.t-not-increasing",
    /// A Hermite file with a point without its V row.
    MissingVectorRow = "csv.missing-vector-row",
    /// A `# alpha:` line that is not a number from 0 to 1.
    CsvBadAlpha = "csv.bad-alpha",
    /// A `# tension:` line that is not a number from −1 to 1.
    CsvBadTension = "csv.bad-tension",
    /// A `# bias:` line that is not a number from −1 to 1.
    CsvBadBias = "csv.bad-bias",
    /// A `# continuity:` line that is not a number from −1 to 1.
    CsvBadContinuity = "csv.bad-continuity",
    /// A second `# alpha:`, `# tension:`, `# bias:` or `# continuity:` line.
    SecondSettingLine = "csv.second-setting-line",
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_unique_and_well_formed() {
        let mut seen = std::collections::HashSet::new();
        for code in Code::ALL {
            let text = code.as_str();
            assert!(seen.insert(text), "{text} appears twice");
            assert!(
                text.split('.').count() == 2
                    && text.chars().all(|c| c.is_ascii_lowercase()
                        || c.is_ascii_digit()
                        || c == '-'
                        || c == '.'),
                "{text} is not group.kebab-name"
            );
        }
    }
}
