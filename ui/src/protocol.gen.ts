// Generated from the Rust types of curvelab-protocol and curvelab-core by ts-rs (see
// protocol/src/ts.rs): do not edit. After changing those types or the command table
// (protocol/src/commands.rs), regenerate: CURVELAB_WRITE_JSON=1 cargo test -p curvelab-protocol

/**
 * One of the curve types: the ten of the paper, named as it names them, and
 * the families after them.
 *
 * "Degree" counts arcs for Hermite (each arc is a cubic) and the polynomial
 * degree for Bézier.
 */
export type CurveKind = "hermite-1" | "hermite-2" | "hermite-3" | "hermite-n" | "bezier-1" | "bezier-2" | "bezier-3" | "bezier-n" | "coons-4" | "coons-n" | "catmull-rom-n" | "kochanek-bartels-n" | "natural-n";

/**
 * Interpolation (Hermite, Catmull-Rom, natural spline) or approximation (Bézier, Coons).
 */
export type CurveFamily = "hermite" | "bezier" | "coons" | "catmull-rom" | "kochanek-bartels" | "natural";

/**
 * How many arcs a kind's control points make, once there are enough of them.
 */
export type ArcRule = "one" | { "pointsLess": number };

/**
 * The letters a kind's parts are named by, in the list, on the canvas and in the formulas.
 */
export type PartNames = { 
/**
 * The control points: `P0`, `P1`, …
 */
point: string, 
/**
 * The tangent vectors placed after each point (Hermite: `V0`, `V1`, …), if the kind has any.
 */
vector: string | null, 
/**
 * The points where the arcs join, when they are not control points and the canvas shows
 * them (Coons: `R(0)`, `R(1)`, …; see [`Curve::r_points`](crate::Curve::r_points)).
 */
joint: string | null, };

/**
 * An exact conversion a curve type offers: to which type, for curves of how many control
 * points P (the vector tips of Hermite not counted).
 */
export type Conversion = { 
/**
 * The type the curve becomes.
 */
to: CurveKind, 
/**
 * The fewest control points of a curve this conversion takes.
 */
minPoints: number, 
/**
 * The most.
 */
maxPoints: number, };

/**
 * A number that shapes the whole curve besides its points, as the interface offers it: its
 * key (the metadata key of a project file too), its range, its default and the values with a
 * name of their own.
 */
export type Setting = "alpha" | "tension" | "bias" | "continuity";

/**
 * A validated sampling step Δt, in [`Step::MIN`, `Step::MAX`].
 *
 * In JSON it is a plain number; deserializing validates it like [`Step::new`].
 */
export type Step = number;

/**
 * How one arc is sampled. In JSON: `{"step": 0.01}`, `{"even": 0.01}` or `{"ts": [0, 0.5, 1]}`.
 */
export type ArcSampling = { "step": Step } | { "even": Step } | { "ts": Array<number> };

/**
 * How close a submission's curve is to the key's, in canvas units.
 */
export type Comparison = { 
/**
 * The largest distance between the curves (discrete Hausdorff).
 */
max: number, 
/**
 * The mean distance between the curves (over arc length, both ways).
 */
mean: number, 
/**
 * The tolerance the answer was checked against.
 */
tolerance: number, 
/**
 * Whether `max ≤ tolerance`.
 */
pass: boolean, };

/**
 * Text from a file, as a message quotes it: at most [`QUOTE_CHARS`] characters, cut with an
 * ellipsis (`…`) when the text is longer, and every character that could change how the rest
 * of the message is shown escaped as Rust writes it (`\u{1b}`, `\n`, `\t`, see [`shown`]).
 *
 * The only way to make one is [`Quoted::new`] (or `From<&str>`, which calls it), so an error
 * that holds a `Quoted` can never carry a field of 31 MB or a terminal's escape sequence.
 */
export type Quoted = string;

/**
 * One argument of an error message: a count, a number, the core's own text, or text from the
 * file (an excerpt, see [`Quoted`]).
 */
export type Arg = number | number | string | Quoted;

/**
 * What sort of failure a command reports; the UI picks its wording and hint by it.
 */
export type ErrorKind = "invalid-input" | "csv" | "io" | "internal";

/**
 * A command's error, as the UI receives it.
 */
export type AppError = { 
/**
 * The sort of failure.
 */
kind: ErrorKind, 
/**
 * What went wrong, as a stable code (`csv.bad-number`): the UI words it in its language.
 */
code: string, 
/**
 * The arguments of that wording, by name (`value`, `line`, `file`, …).
 */
args: { [key in string]: Arg }, 
/**
 * The same in English, a sentence a student can read as it is.
 */
message: string, 
/**
 * The line of a file the error is about, when there is one.
 */
line?: number, 
/**
 * The column of that line, when there is one.
 */
column?: number, };

/**
 * The settings of a curve besides its points, by the keys of [`curvelab_core::Setting`]: each
 * kind reads the ones it has (`KindInfo::settings` lists them). Plain numbers on the wire,
 * checked when the curve is made, so that a value out of range is refused with its own message.
 */
export type CurveSettings = { 
/**
 * The parametrisation α of Catmull-Rom, 0 … 1.
 */
alpha?: number, 
/**
 * The tension τ of Catmull-Rom, and T of Kochanek–Bartels, −1 … 1.
 */
tension?: number, 
/**
 * The bias B of Kochanek–Bartels, −1 … 1.
 */
bias?: number, 
/**
 * The continuity C of Kochanek–Bartels, −1 … 1.
 */
continuity?: number, };

/**
 * A curve as the UI holds it: type, placed points, per-arc sampling.
 */
export type CurveDto = { 
/**
 * The curve id, e.g. `hermite-n`.
 */
curve: CurveKind, 
/**
 * The ordered placed points (Hermite: P0, V0 tip, P1, V1 tip, …).
 */
points: Array<[number, number]>, 
/**
 * One sampling per arc (`{"step": Δt}` or `{"ts": [...]}`); the last repeats; empty means Δt 0.01.
 */
arcs: Array<ArcSampling>, 
/**
 * The one entry that moved since the last sampling, if only one did: then only the arcs it
 * shapes are sampled (a dragged point of a 200-point Coons curve reshapes four of 197).
 */
moved?: number, 
/**
 * The curve's settings besides its points (α and τ of Catmull-Rom); what is missing takes
 * its default, and a kind without settings ignores them.
 */
settings?: CurveSettings, };

/**
 * A file or folder the user chose, as the page knows it: a handle to name it by in later
 * requests, and words to show. No request takes a path: `shown` is for the eyes only.
 */
export type Chosen = { 
/**
 * The opaque handle the shell gave for it (see `chosen.rs` in the shell).
 */
handle: string, 
/**
 * Its file name, e.g. `task1.csv`.
 */
name: string, 
/**
 * Where it is, for messages and tooltips.
 */
shown: string, };

/**
 * A project read from a file, as the UI receives it.
 */
export type OpenedProject = { 
/**
 * The file the project belongs to, where Export writes without asking: only a file the user
 * opened as their project has one (not an example, not a student's submission in the review).
 */
file: Chosen | null, 
/**
 * The file name, for messages ("12 points read from task3.csv").
 */
name: string, 
/**
 * The curve type the file names, if it names one.
 */
curve: CurveKind | null, 
/**
 * The placed points in order.
 */
points: Array<[number, number]>, 
/**
 * Per arc, the t values of the file's C rows (empty when it had none).
 */
replay: Array<Array<number>>, 
/**
 * Whether the file has the `s` column (each sample's length), which an export writes again;
 * left out when it has not.
 */
lengths?: boolean, 
/**
 * The settings the file names for its curve type (α and τ of Catmull-Rom), if it has any.
 */
settings?: CurveSettings, 
/**
 * The exercise, when the file is an exercise file (its solution is the project above).
 */
exercise?: ExerciseDto, };

/**
 * The request of `open_file` (the desktop's): a file by its handle.
 */
export type OpenFileRequest = { 
/**
 * The handle of a file the user chose.
 */
file: string, };

/**
 * The request of `export_project`: the project as CSV, to its file or where the user chooses.
 */
export type ExportRequest = { 
/**
 * The project.
 */
project: CurveDto, 
/**
 * The CSV dialect to write.
 */
preset: CsvPreset, 
/**
 * The project's file (a handle), to write without asking; `None` asks where (Save As).
 */
file: string | null, 
/**
 * The name the Save As dialog suggests.
 */
name?: string, 
/**
 * Whether to write the `s` column, each sample's length from the curve's start.
 */
lengths?: boolean, };

/**
 * The request of `set_dirty`: whether the project has unsaved changes.
 */
export type DirtyRequest = { 
/**
 * True when it has.
 */
dirty: boolean, };

/**
 * One setting of a kind (see [`curvelab_core::Setting`]): its key, range, default and the
 * values with names of their own, for a slider with marks.
 */
export type SettingInfo = { key: Setting, min: number, max: number, default: number, named: Array<number>, };

/**
 * What the UI needs to know about a curve type to let the user place its points.
 */
export type KindInfo = { id: CurveKind, label: string, family: CurveFamily, hasVectors: boolean, fixedPoints: number | null, minPoints: number, 
/**
 * The most control points P the core takes for this kind: the interface's limit too.
 */
maxPoints: number, 
/**
 * Entries of the placed list per control point (a Hermite point and its vector tip: 2).
 */
entriesPerPoint: number, 
/**
 * How many arcs the points make.
 */
arcs: ArcRule, 
/**
 * Listed under interpolation (the curve passes through its points), else approximation.
 */
interpolates: boolean, 
/**
 * The n-point kind of the same family, which a file of another point count is read as.
 */
nKind: CurveKind, 
/**
 * The letters of the list's and the canvas's labels.
 */
parts: PartNames, 
/**
 * The settings of the whole curve besides its points, as the controls offer them.
 */
settings: Array<SettingInfo>, 
/**
 * The exact conversions to other types, each for curves of so many points.
 */
conversions: Array<Conversion>, };

/**
 * A change of Δt in the middle of an arc.
 */
export type StepFrom = { from: number, step: number, };

/**
 * One arc at one t, as the UI asks for it.
 */
export type EvalRequest = { curve: CurveKind, points: Array<[number, number]>, arc: number, t: number, 
/**
 * Whether to build the whole construction; without it a Bézier's has only its control
 * points (level 0), which is all the formula panel needs: the full de Casteljau scheme of
 * a 200-point curve is 20 000 points on every drag step.
 */
construction?: boolean, 
/**
 * The curve's settings besides its points (see [`CurveDto::settings`]).
 */
settings?: CurveSettings, };

/**
 * Everything about one point of the curve: where, which way, who pulls how much, how it is built.
 */
export type Evaluation = { point: [number, number], derivative: [number, number], weights: Array<number>, weighted: Array<number>, basis: Array<number>, construction: Construction, rPoints: Array<[number, number]>, 
/**
 * The length of the curve from its start (arc 0, t = 0) to this point, in canvas units.
 */
length: number, 
/**
 * The length of the whole curve.
 */
totalLength: number, 
/**
 * The tangent, normal, curvature and osculating circle here; null where the curve stops.
 */
frame: Frame | null, };

/**
 * The moving frame at one point of the curve (`curvelab_core::Frame`), as the UI draws it.
 */
export type Frame = { 
/**
 * The unit tangent, the direction of increasing t.
 */
tangent: [number, number], 
/**
 * The unit normal, the tangent turned a quarter to the left.
 */
normal: [number, number], 
/**
 * The signed curvature κ (1 / canvas units), positive turning left (counter-clockwise).
 */
curvature: number, 
/**
 * The radius of curvature 1/|κ|; null where the curve is straight.
 */
radius: number | null, 
/**
 * The centre of the osculating circle; null where the curve is straight.
 */
centre: [number, number] | null, };

/**
 * [`Construction`] with every point and vector as `[x, y]`, as the UI draws it.
 */
export type Construction = { "type": "bezier", 
/**
 * Levels of the de Casteljau scheme.
 */
levels: Array<Array<[number, number]>>, } | { "type": "hermite", 
/**
 * Start point `P_j`.
 */
p0: [number, number], 
/**
 * End point `P_(j+1)`.
 */
p1: [number, number], 
/**
 * Tangent at the start, `V_j = tip_j − P_j`.
 */
v0: [number, number], 
/**
 * Tangent at the end, `V_(j+1)`.
 */
v1: [number, number], } | { "type": "coons", 
/**
 * `P_j..P_(j+3)`.
 */
controls: Array<[number, number]>, 
/**
 * `R(j)`.
 */
r0: [number, number], 
/**
 * `R(j+1)`.
 */
r1: [number, number], };

/**
 * Which basis functions to tabulate: the curve type and, for Bézier, its degree.
 */
export type BasisRequest = { curve: CurveKind, degree: number, samples: number, };

/**
 * The basis functions over t in [0, 1], for the formula panel's plot.
 */
export type BasisTable = { ts: Array<number>, 
/**
 * `values[i][k]`: function i at `ts[k]`.
 */
values: Array<Array<number>>, };

/**
 * A whole curve, for its speed and curvature over every arc.
 */
export type ProfileRequest = { curve: CurveKind, points: Array<[number, number]>, 
/**
 * The curve's settings besides its points (see [`CurveDto::settings`]).
 */
settings?: CurveSettings, };

/**
 * How fast the curve runs and how much it bends, arc by arc, for the formula panel's plots.
 */
export type Profile = { 
/**
 * One entry per arc, in order.
 */
arcs: Array<ArcProfile>, 
/**
 * The largest speed of all arcs.
 */
maxSpeed: number, 
/**
 * How each pair of neighbouring arcs meets, in order (none for one arc).
 */
joins: Array<Join>, };

/**
 * One arc's speed and curvature at equal steps of t from 0 to 1.
 */
export type ArcProfile = { ts: Array<number>, 
/**
 * `|C′(t)|`, the speed, in canvas units per unit of t.
 */
speed: Array<number>, 
/**
 * The signed curvature κ(t); null where the curve stops (`C′ = 0`).
 */
curvature: Array<number | null>, };

/**
 * What the core measured where arc `arc` ends and the next begins (`curvelab_core::Join`).
 */
export type Join = { arc: number, point: [number, number], continuity: Continuity, gap: number, 
/**
 * The first derivatives: the end of arc `arc`, the start of the next.
 */
d1: [[number, number], [number, number]], 
/**
 * The second derivatives, likewise.
 */
d2: [[number, number], [number, number]], 
/**
 * The angle between the first derivatives, in degrees.
 */
angle: number, 
/**
 * The curve stops at the join (a first derivative is zero).
 */
stops: boolean, };

/**
 * The best continuity that holds at a join.
 */
export type Continuity = "None" | "C0" | "G1" | "C1" | "C2";

/**
 * A Bézier curve whose degree is to be raised by one.
 */
export type ElevateRequest = { curve: CurveKind, points: Array<[number, number]>, };

/**
 * The same curve one degree higher: its type and control points.
 */
export type Elevated = { curve: CurveKind, points: Array<[number, number]>, };

/**
 * A curve to put into another type, exactly: the curve and the type it is to become.
 */
export type ConvertRequest = { curve: CurveKind, points: Array<[number, number]>, 
/**
 * The curve's settings besides its points (a Catmull-Rom curve's α and τ).
 */
settings?: CurveSettings, 
/**
 * The type it is to become.
 */
to: CurveKind, };

/**
 * The same curve in the other type: its type and placed points (Hermite: each point then the
 * tip of its vector).
 */
export type Converted = { curve: CurveKind, points: Array<[number, number]>, };

/**
 * A Bézier curve to cut at `t`, and which piece of it to keep.
 */
export type SplitRequest = { curve: CurveKind, points: Array<[number, number]>, t: number, keep: Piece, };

/**
 * Which piece of a Bézier curve cut at t to keep.
 */
export type Piece = "first" | "second";

/**
 * Everything the canvas can mark on a whole curve.
 */
export type CurveMarks = { 
/**
 * The extremes in x and y, arc after arc.
 */
extremes: Array<Extreme>, 
/**
 * Where the curve changes the way it turns.
 */
inflections: Array<Mark>, 
/**
 * Where it stops and goes on.
 */
cusps: Array<Mark>, 
/**
 * The tight bounding box: lowest and highest corner.
 */
bounds: [[number, number], [number, number]], 
/**
 * Each arc's comb teeth in order of t; null where the curve stops.
 */
comb: Array<Array<Tooth | null>>, 
/**
 * Canvas units of tooth per unit of curvature.
 */
combScale: number, 
/**
 * How each pair of neighbouring arcs meets.
 */
joins: Array<Join>, };

/**
 * A marked place of the curve: arc `arc` at `t`, at `point`.
 */
export type Mark = { arc: number, t: number, point: [number, number], };

/**
 * An extreme in x (a vertical tangent) or in y (a horizontal one).
 */
export type Extreme = { at: Mark, axis: Axis, };

/**
 * Which coordinate an extreme is an extreme of.
 */
export type Axis = "x" | "y";

/**
 * One tooth of the curvature comb: from the curve at `base` to `tip`, away from the centre of
 * curvature, `|κ|·scale` long.
 */
export type Tooth = { t: number, base: [number, number], tip: [number, number], };

/**
 * The request of `import_text`.
 */
export type ImportText = { name: string, text: string, };

/**
 * The CSV dialects the UI offers.
 */
export type CsvPreset = "canonical" | "spreadsheet";

/**
 * The request of `save_image`.
 */
export type ImageRequest = { project: CurveDto, scale: number, grid: boolean, indices: boolean, 
/**
 * The curvature comb over the whole curve, as the canvas shows it.
 */
comb?: boolean, 
/**
 * The moving frame and osculating circle at this point of the curve, as the canvas shows it.
 */
frame?: CurvePoint, };

/**
 * A point of a curve: arc `arc` at `t`.
 */
export type CurvePoint = { arc: number, t: number, };

/**
 * An exercise as the UI holds it. `points` is the whole solution (the UI hides
 * the `hidden` entries, or the curve for a sketch, until asked to show it).
 */
export type ExerciseDto = { 
/**
 * The paper's task 1 … 4 (the paper: see `curvelab-core`'s crate docs), or `None` for one
 * made from a curve.
 */
task: 1 | 2 | 3 | 4 | null, 
/**
 * The seed of a generated task. Read leniently: a seed beyond 2^53 comes back from
 * JavaScript rounded, and is then dropped rather than refused.
 */
seed: number | null, 
/**
 * The solution's curve id.
 */
curve: CurveKind, 
/**
 * The solution's placed points (Hermite: P0, V0 tip, P1, V1 tip).
 */
points: Array<[number, number]>, 
/**
 * Indices into `points` of what the student places, in order.
 */
hidden: Array<number>, 
/**
 * Whether the answer is a freehand sketch of the (hidden) curve.
 */
sketch: boolean, 
/**
 * The largest distance (canvas units) an answer may have.
 */
tolerance: number, 
/**
 * The names of what is asked, e.g. `["V0", "V1"]` (filled in from the core's exercise).
 */
asked: Array<string>, 
/**
 * The solution's settings besides its points (α and τ of Catmull-Rom), if its kind has any.
 */
settings?: CurveSettings, };

/**
 * The request of `generate_exercise`.
 */
export type GenerateRequest = { task: number, seed: number, };

/**
 * The request of `check_answer`.
 */
export type CheckRequest = { exercise: ExerciseDto, 
/**
 * The points of the hidden entries in order, or the sketch's polyline.
 */
answer: Array<[number, number]>, };

/**
 * The verdict on an answer, with the answer's own curve for drawing it over the key's.
 */
export type Checked = { verdict: Comparison, 
/**
 * The curve id of the answer's curve; `None` for a sketch.
 */
curve: CurveKind | null, 
/**
 * The answer's placed points (the solution's with the answer in place), or the sketch.
 */
points: Array<[number, number]>, };

/**
 * The request of `make_exercise`.
 */
export type MakeRequest = { project: CurveDto, hidden: Array<number>, sketch: boolean, tolerance: number | null, };

/**
 * The request of `save_exercise`.
 */
export type SaveExerciseRequest = { exercise: ExerciseDto, preset: CsvPreset, };

/**
 * An exercise file to be written: the name to suggest and its text.
 */
export type ExerciseFile = { 
/**
 * `task1-seed17.csv` for a generated task, else `exercise.csv`.
 */
name: string, 
/**
 * The file's text, in the dialect asked for.
 */
text: string, };

/**
 * An exercise read from a file.
 */
export type OpenedExercise = { name: string, exercise: ExerciseDto, };

/**
 * The request of `review_list`.
 */
export type ListRequest = { 
/**
 * Handles of chosen or dropped files and folders.
 */
items: Array<string>, };

/**
 * How far the listing of a review's folders is: what `review_list` tells on its way.
 */
export type ListProgress = { 
/**
 * Entries of the folders looked at so far.
 */
looked: number, 
/**
 * CSV files found so far.
 */
found: number, };

/**
 * The request of `review_inspect`.
 */
export type InspectRequest = { 
/**
 * Handles of the files, as `review_list` gave them.
 */
files: Array<string>, tolerance: number, };

/**
 * What the gallery shows of one submission.
 */
export type Submission = { 
/**
 * The handle it was asked for by.
 */
file: string, 
/**
 * The file name.
 */
name: string, 
/**
 * The curve type the file names, if it names one.
 */
curve: CurveKind | null, 
/**
 * How many control points P it has.
 */
points: number, 
/**
 * How many Hermite vectors V it has.
 */
vectors: number, 
/**
 * Why it cannot be shown or scored: the import error (with line and column) or the curve's.
 */
error?: AppError, 
/**
 * Its distance to the key, when a key is chosen and both make a curve.
 */
comparison?: Comparison, };

/**
 * The request of `review_thumbnail`.
 */
export type ThumbnailRequest = { 
/**
 * The handle of the file.
 */
file: string, 
/**
 * Pixels per unit of the plane, 0.25 … 0.5 (more on a high-density screen).
 */
scale: number, 
/**
 * Draw on the dark background.
 */
dark: boolean, };

/**
 * The key file as the review shows it.
 */
export type KeyInfo = { name: string, 
/**
 * Where it is, for the tooltip.
 */
shown: string, curve: CurveKind | null, points: number, vectors: number, 
/**
 * The tolerance to check against, in canvas units.
 */
tolerance: number, };

/**
 * The request of `review_set_key`.
 */
export type SetKeyRequest = { 
/**
 * The handle of a chosen file, or null for no key.
 */
file: string | null, };

/**
 * One line of the summary, as the gallery knows it (the columns of `curvelab check --summary`).
 */
export type SummaryRow = { file: string, curve: CurveKind | null, 
/**
 * Null when the file could not be read.
 */
points: number | null, 
/**
 * The key's tolerance, when a key is chosen.
 */
tolerance: number | null, comparison: Comparison | null, error: string | null, 
/**
 * The line of the file where reading it failed.
 */
line: number | null, };

/**
 * The request of `review_export_summary`.
 */
export type SummaryRequest = { rows: Array<SummaryRow>, };

/**
 * Why a dropped file was not opened, for the page to show.
 */
export type OpenFailed = { 
/**
 * The dropped file, as it is shown (empty when no single file was dropped).
 */
file: string, 
/**
 * What was wrong, with the line and column when it was the file's content.
 */
error: AppError, };

/**
 * A drop that goes to the teacher's review: the dropped files and folders, for it to list.
 */
export type ReviewDrop = { 
/**
 * The dropped files and folders.
 */
items: Array<Chosen>, };

/** Every command the page invokes, with its request (sent as `request`) and its reply. */
export type Commands = {
  app_version: { request: null; reply: string };
  curve_kinds: { request: null; reply: Array<KindInfo> };
  sample_curve: { request: CurveDto; reply: ArrayBuffer | number[] | Uint8Array | Float64Array };
  sample_lengths: { request: CurveDto; reply: Array<number> };
  step_ts: { request: StepFrom; reply: Array<number> };
  eval_curve: { request: EvalRequest; reply: Evaluation };
  basis_table: { request: BasisRequest; reply: BasisTable };
  profile_curve: { request: ProfileRequest; reply: Profile };
  split_curve: { request: SplitRequest; reply: Elevated };
  mark_curve: { request: ProfileRequest; reply: CurveMarks };
  elevate_curve: { request: ElevateRequest; reply: Elevated };
  convert_curve: { request: ConvertRequest; reply: Converted };
  open_project: { request: null; reply: OpenedProject | null };
  open_file: { request: OpenFileRequest; reply: OpenedProject };
  import_text: { request: ImportText; reply: OpenedProject };
  export_project: { request: ExportRequest; reply: Chosen | null };
  save_image: { request: ImageRequest; reply: string | null };
  set_dirty: { request: DirtyRequest; reply: null };
  review_pick_files: { request: null; reply: Array<Chosen> | null };
  review_pick_folder: { request: null; reply: Array<Chosen> | null };
  review_list: { request: ListRequest; reply: Array<Chosen> | null };
  review_stop_listing: { request: null; reply: null };
  review_inspect: { request: InspectRequest; reply: Array<Submission> };
  review_thumbnail: { request: ThumbnailRequest; reply: ArrayBuffer | number[] | Uint8Array };
  review_pick_key: { request: null; reply: KeyInfo | null };
  review_set_key: { request: SetKeyRequest; reply: KeyInfo | null };
  review_export_summary: { request: SummaryRequest; reply: string | null };
  generate_exercise: { request: GenerateRequest; reply: ExerciseDto };
  check_answer: { request: CheckRequest; reply: Checked };
  make_exercise: { request: MakeRequest; reply: ExerciseDto };
  save_exercise: { request: SaveExerciseRequest; reply: string | null };
  open_exercise: { request: null; reply: OpenedExercise | null };
};

/** Every event the desktop shell sends the page, by its name, with its payload. */
export type Events = {
  "curvelab://opened": OpenedProject;
  "curvelab://open-failed": OpenFailed;
  "curvelab://review": ReviewDrop;
};

/** The commands whose work both front ends share, the WebAssembly build exporting each by its name. */
export type CoreCommand = "app_version" | "curve_kinds" | "sample_curve" | "sample_lengths" | "step_ts" | "eval_curve" | "basis_table" | "profile_curve" | "split_curve" | "mark_curve" | "elevate_curve" | "convert_curve" | "import_text" | "generate_exercise" | "check_answer" | "make_exercise";
/** The commands the browser's page answers with its own pickers and downloads. */
export type PageCommand = "open_project" | "export_project" | "save_image" | "set_dirty" | "save_exercise" | "open_exercise";
/** The commands only the desktop app serves; the browser's backend refuses them. */
export type DesktopCommand = "open_file" | "review_pick_files" | "review_pick_folder" | "review_list" | "review_stop_listing" | "review_inspect" | "review_thumbnail" | "review_pick_key" | "review_set_key" | "review_export_summary";
