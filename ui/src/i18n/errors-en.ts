// The English wording of every error code of the core and the shell; the same text the
// core prints (error-samples.json holds the core's own messages, and a test compares).

const SAVE_AS_UTF8 =
  'Save it again as UTF-8: in Excel choose "CSV UTF-8 (Comma delimited)"; in LibreOffice tick "Edit filter settings" and choose the character set "Unicode (UTF-8)"';
const NOT_CSV =
  ', not a CSV file. Save the points as CSV (in the spreadsheet: File, Save As, "CSV UTF-8") and import that file';
const KINDS = "expected P (point), V (vector) or C (curve sample)";

/** Error messages by `error.<code>`, and the words they are put together from. */
export const errorsEn = {
  "error.at.line": "line {line}: {message}",
  "error.at.lineColumn": "line {line}, column {column}: {message}",
  "error.in": "{source}: {message}",
  "error.what.point": "point P{index}",
  "error.what.vector": "vector tip V{index}",
  "error.what.sample": "curve sample {index}",
  "error.what.r-point": "point R{index}",
  "error.what.folder": "a folder",
  "error.what.fifo": "a named pipe (FIFO)",
  "error.what.device": "a device",
  "error.what.socket": "a socket",
  "error.what.special": "a special file",
  "error.action.open": "open",
  "error.action.read": "read",
  "error.action.save": "save",
  "error.curve.unknown": '"{value}" is not a curve type; expected one of {ids}',
  "error.curve.too-few-points":
    'a "{kind}" curve needs at least {needed} points, but {got, plural, one {# was} other {# were}} given',
  "error.curve.too-many-points":
    'a "{kind}" curve takes at most {allowed} points, but {got, plural, one {# was} other {# were}} given',
  "error.curve.non-finite": "point {index} has a coordinate that is not a finite number",
  "error.curve.missing-vector":
    "P{point} has no vector yet: a Hermite curve needs each point followed by the tip of its vector",
  "error.curve.coordinate-too-large":
    "point {index} lies too far out: coordinates must be within ±{limit}",
  "error.curve.bad-t": "the parameter t = {t} must be a number from 0 to 1",
  "error.curve.bad-alpha":
    '"{value}" is not a parametrisation α; expected a number from 0 to 1 (0 uniform, 0.5 centripetal, 1 chordal)',
  "error.curve.bad-tension":
    '"{value}" is not a tension τ; expected a number from -1 to 1 (0 Catmull-Rom, 1 no tangents)',
  "error.curve.bad-bias":
    '"{value}" is not a bias B; expected a number from -1 to 1 (0 both chords alike)',
  "error.curve.bad-continuity":
    '"{value}" is not a continuity C; expected a number from -1 to 1 (0 smooth joins)',
  "error.curve.zero-segment":
    "P{first} and P{second} are at the same place: a Catmull-Rom segment needs two different points",
  "error.curve.no-such-arc":
    "arc {arc} does not exist: this curve has {arcs} arc(s), numbered from 0",
  "error.curve.not-bezier":
    'only a Bézier curve has a degree to raise, but this is a "{kind}" curve',
  "error.curve.no-exact-form":
    'a "{kind}" curve of {points} points has no exact form as a "{to}" curve',
  "error.curve.not-uniform":
    "the Hermite form is exact only for uniform Catmull-Rom (α = 0): with α = {alpha} the two arcs meeting at P{point} have different tangent vectors there",
  "error.curve.not-cubic":
    "a Bézier curve of degree {degree} is not a cubic, so it has no single cubic Bézier form",
  "error.curve.construction-too-large":
    "the de Casteljau construction is shown for up to {limit} control points, but this curve has {points}",
  "error.sample.bad-step": "the step Δt = {dt} is outside the allowed range 0.0001 … 1",
  "error.sample.bad-spacing": "the spacing Δs = {ds} is not a positive length",
  "error.sample.too-many":
    "that would make {requested} curve samples; at most {limit} are allowed in one go",
  "error.file.no-curve-type":
    'the file does not say which curve type it holds (it has no "# curve:" line): choose one',
  "error.file.too-large":
    "the file has {size} bytes, but at most {limit} bytes (32 MiB) can be imported",
  "error.image.bad-scale": "the image scale {scale} is outside the allowed range 0.25 … 8",
  "error.image.non-finite": "{what} cannot be drawn: a coordinate is not a finite number",
  "error.image.too-far":
    "{what} cannot be drawn: it lies more than 1 000 000 000 units from the origin",
  "error.check.bad-tolerance": "the tolerance {value} must be a number of canvas units, 0 or more",
  "error.check.sketch-too-few":
    "a sketched curve needs at least 2 points, but {got, plural, one {# was} other {# were}} given",
  "error.exercise.unknown-task":
    '"{value}" is not an exercise task; expected 1, 2, 3 or 4 (or custom for an exercise made from a curve)',
  "error.exercise.bad": "{message}",
  "error.exercise.answer-count":
    "the answer has {got} points, but this exercise asks for {expected}",
  "error.exercise.file": "{message}",
  "error.image.encoding": "the PNG image could not be written: {reason}",
  "error.encoding.workbook": `this is a spreadsheet workbook (.xlsx or .ods) or another zip archive${NOT_CSV}`,
  "error.encoding.old-excel": `this is an old Excel workbook (.xls)${NOT_CSV}`,
  "error.encoding.png": `this is a PNG image${NOT_CSV}`,
  "error.encoding.pdf": `this is a PDF document${NOT_CSV}`,
  "error.encoding.nul-bytes": `the file contains NUL bytes, so it is not plain text (or it is UTF-16 that could not be recognised). ${SAVE_AS_UTF8}`,
  "error.encoding.not-utf8": `the file is not UTF-8 text (byte {byte} cannot be read). It was probably saved in a regional encoding such as Windows-1250 (Central European: Slovak, Czech, Polish, Hungarian) or Windows-1252 (Western European). ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-odd": `the file looks like UTF-16 text but has an odd number of bytes, so it is cut off or damaged. ${SAVE_AS_UTF8}`,
  "error.encoding.utf16-bad": `the file looks like UTF-16 text but contains a character that cannot be read. ${SAVE_AS_UTF8}`,
  "error.csv.empty":
    "the file is empty; expected a CurveLab project (kind,index,x,y,arc,t) or a list of x,y points",
  "error.csv.too-many-lines": "the file has more than {max} lines; CurveLab imports at most {max}",
  "error.csv.too-many-entries":
    "more than {max} points and vectors; CurveLab imports at most {max}",
  "error.csv.unknown-header":
    'expected the header kind,index,x,y,arc,t (or x,y for a plain list of points) or a first row such as P,0,120,80; found "{found}"',
  "error.csv.missing-number": "{name} is missing; expected a number",
  "error.csv.not-a-number": '"{value}" is not a number',
  "error.csv.not-finite": '"{value}" is not a number: coordinates must be finite numbers',
  "error.csv.number-too-large":
    '"{value}" is too large: numbers must be finite (at most about 1.8e308)',
  "error.csv.both-marks":
    '"{value}" is not a number: it has both a decimal point and a decimal comma (thousands separators are not allowed)',
  "error.csv.comma-in-comma-file":
    '"{value}" is not a number: in a comma-separated file the decimal mark is a point (write {fixed})',
  "error.csv.many-marks":
    '"{value}" is not a number: it has more than one decimal mark (thousands separators are not allowed)',
  "error.csv.spaces-in-number":
    '"{value}" is not a number: spaces and thousands separators are not allowed inside a number',
  "error.csv.comma-after-point":
    "this number has a decimal comma but line {first} has a decimal point; use one decimal mark in the whole file",
  "error.csv.point-after-comma":
    "this number has a decimal point but line {first} has a decimal comma; use one decimal mark in the whole file",
  "error.csv.bad-index":
    '"{value}" is not an index; expected a whole number 0, 1, 2, … (at most 9 digits)',
  "error.csv.unclosed-quote":
    'the quote that opens this field is not closed on this line; expected a closing "',
  "error.csv.text-after-quote":
    'unexpected text "{text}" after the closing quote; expected the delimiter "{delimiter}" or the end of the line',
  "error.csv.text-after-quote-tab":
    'unexpected text "{text}" after the closing quote; expected the delimiter "tab" or the end of the line',
  "error.csv.arc-or-t-in-point-row":
    '"{value}" is not expected here: a {row} row leaves arc and t empty',
  "error.csv.length-in-point-row":
    '"{value}" is not expected here: a {row} row leaves s empty (s is the length of the curve to a C row\'s sample)',
  "error.csv.missing-arc": "arc is missing; a C row needs its arc number (0, 1, 2, …)",
  "error.csv.missing-kind": `the kind is missing; ${KINDS}`,
  "error.csv.unknown-kind": `"{value}" is not a row kind; ${KINDS}`,
  "error.csv.extra-field":
    'unexpected value "{value}": a row has at most 6 fields (kind,index,x,y,arc,t)',
  "error.csv.extra-field-with-length":
    'unexpected value "{value}": a row has at most 7 fields (kind,index,x,y,arc,t,s)',
  "error.csv.extra-column":
    'unexpected value "{value}": a plain list of points has two columns, x and y',
  "error.csv.newer-version":
    "this file is in CurveLab file format {version}, made by a newer CurveLab; this version reads format 1",
  "error.csv.missing-version": 'the file format version is missing; expected "# curvelab 1"',
  "error.csv.bad-version": '"{value}" is not a file format version; expected "# curvelab 1"',
  "error.csv.second-curve-line":
    'a second "# curve:" line; the curve type is already set on line {first}',
  "error.csv.missing-curve-type":
    'the curve type is missing after "# curve:"; expected one of {ids}',
  "error.csv.unknown-curve-type": '"{value}" is not a curve type; expected one of {ids}',
  "error.csv.vector-before-point":
    "V {index} comes before its point P {index}; put each V row after the P row with the same index",
  "error.csv.repeated-point":
    "P {index} is already on line {first}; expected P {expected} here (P rows are numbered 0, 1, 2, … in order)",
  "error.csv.repeated-vector":
    "V {index} appears twice; expected V {expected} here (V rows are numbered 0, 1, 2, … in order)",
  "error.csv.index-gap":
    "expected {row} {expected} here, found {row} {index}: {row} rows are numbered 0, 1, 2, … in order, without gaps",
  "error.csv.t-out-of-range": "t = {t} is outside 0 … 1",
  "error.csv.first-arc-not-zero":
    "expected arc 0 here, found arc {arc}: C rows go arc by arc, from arc 0",
  "error.csv.arc-gap":
    "expected arc {current} or {next} here, found arc {arc}: C rows go arc by arc, from arc 0",
  "error.csv.arc-start": "arc {arc} starts at t = {t}; each arc's samples start at t = 0",
  "error.csv.arc-end": "arc {arc} ends at t = {t}; each arc's samples end at t = 1",
  "error.csv.t-not-increasing":
    "t = {t} does not come after the previous t = {previous}; the samples of an arc go up in t",
  "error.csv.missing-vector-row":
    "P {index} has no V row: the file has {points} P rows but only {vectors} V rows; in a Hermite file every point has the V row of its vector (only the last point may be without one)",
  "error.csv.bad-alpha":
    '"{value}" is not a parametrisation α; expected a number from 0 to 1 (0 uniform, 0.5 centripetal, 1 chordal)',
  "error.csv.bad-tension":
    '"{value}" is not a tension τ; expected a number from -1 to 1 (0 Catmull-Rom, 1 no tangents)',
  "error.csv.bad-bias":
    '"{value}" is not a bias B; expected a number from -1 to 1 (0 both chords alike)',
  "error.csv.bad-continuity":
    '"{value}" is not a continuity C; expected a number from -1 to 1 (0 smooth joins)',
  "error.csv.second-setting-line": 'a second "# {name}:" line; it is already set on line {first}',
  "error.io.not-found": "Could not {action} {file}: there is no such file or folder.",
  "error.io.permission-denied":
    "Could not {action} {file}: permission denied. Choose another folder.",
  "error.io.disk-full":
    "Could not {action} {file}: the disk is full. Free some space and try again.",
  "error.io.locked":
    "Could not {action} {file}: it is open in another program. Close it in the other program and try again.",
  "error.io.other": "Could not {action} {file}: {reason}.",
  "error.io.read-only":
    "Could not {action} {file}: the file is read-only. Save it under another name, or remove its read-only mark first.",
  "error.io.folder": "Could not {action} {file}: it is a folder, not a file.",
  "error.io.not-chosen":
    "CurveLab reads and writes only the files and folders you choose in its dialogs or drop on its window.",
  "error.io.not-a-file":
    "Could not {action} {file}: it is {what}, not a file. CurveLab reads and writes only files on a disk.",
  "error.review.batch": "At most {limit} files are read at a time.",
  "error.review.no-csv-in":
    "There are no CSV files in {folder}: choose the folder that holds the submissions.",
  "error.review.no-csv": "There are no CSV files to review.",
  "error.review.too-many":
    "{count} files were chosen, but a review holds at most {limit}: review them folder by folder.",
  "error.internal.stopped": "The work stopped: {reason}.",
  "error.internal.bad-request": "The request could not be read: {reason}.",
  "error.import.too-large": "{file} is too large to import.",
} as const;

/** A key of the error messages. */
export type ErrorKey = keyof typeof errorsEn;
