//! The shapes the web view sends and receives, and their translation into core values.

use curvelab_core::{
    Alpha, ArcSampling, Bias, CatmullRom, Curve, CurveFamily, CurveKind, FamilySettings,
    KbContinuity, KochanekBartels, Point, Project, Tension,
};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

use crate::error::CmdResult;

/// A point as the UI sends it: `[x, y]`.
pub type Xy = [f64; 2];

/// A curve as the UI holds it: type, placed points, per-arc sampling.
#[derive(Debug, Clone, Deserialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct CurveDto {
    /// The curve id, e.g. `hermite-n`.
    #[ts(as = "CurveKind")]
    pub curve: String,
    /// The ordered placed points (Hermite: P0, V0 tip, P1, V1 tip, …).
    pub points: Vec<Xy>,
    /// One sampling per arc (`{"step": Δt}` or `{"ts": [...]}`); the last repeats; empty means Δt 0.01.
    #[serde(default)]
    pub arcs: Vec<ArcSampling>,
    /// The one entry that moved since the last sampling, if only one did: then only the arcs it
    /// shapes are sampled (a dragged point of a 200-point Coons curve reshapes four of 197).
    #[serde(default)]
    #[ts(optional)]
    pub moved: Option<usize>,
    /// The curve's settings besides its points (α and τ of Catmull-Rom); what is missing takes
    /// its default, and a kind without settings ignores them.
    #[serde(default)]
    #[ts(optional)]
    pub settings: Option<CurveSettings>,
}

impl CurveDto {
    /// A curve to evaluate or measure rather than sample: no sampling, nothing moved.
    #[must_use]
    pub fn unsampled(curve: String, points: Vec<Xy>, settings: Option<CurveSettings>) -> Self {
        Self {
            curve,
            points,
            arcs: Vec::new(),
            moved: None,
            settings,
        }
    }

    /// The curve type.
    pub fn kind(&self) -> CmdResult<CurveKind> {
        Ok(CurveKind::parse(&self.curve)?)
    }

    /// The placed points as core points.
    pub fn placed(&self) -> Vec<Point> {
        to_points(&self.points)
    }

    /// The validated curve.
    pub fn curve(&self) -> CmdResult<Curve> {
        let settings = self.settings.unwrap_or_default().family()?;
        Ok(Curve::with_settings(
            self.kind()?,
            &self.placed(),
            settings,
        )?)
    }
}

/// The settings of a curve besides its points, by the keys of [`curvelab_core::Setting`]: each
/// kind reads the ones it has (`KindInfo::settings` lists them). Plain numbers on the wire,
/// checked when the curve is made, so that a value out of range is refused with its own message.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize, TS)]
pub struct CurveSettings {
    /// The parametrisation α of Catmull-Rom, 0 … 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub alpha: Option<f64>,
    /// The tension τ of Catmull-Rom, and T of Kochanek–Bartels, −1 … 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub tension: Option<f64>,
    /// The bias B of Kochanek–Bartels, −1 … 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub bias: Option<f64>,
    /// The continuity C of Kochanek–Bartels, −1 … 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub continuity: Option<f64>,
}

impl CurveSettings {
    /// The Catmull-Rom settings these name, the defaults for what they do not.
    ///
    /// # Errors
    /// The core's `BadAlpha` / `BadTension` for a value out of its range.
    pub fn catmull_rom(self) -> CmdResult<CatmullRom> {
        let mut settings = CatmullRom::default();
        if let Some(alpha) = self.alpha {
            settings.alpha = Alpha::new(alpha)?;
        }
        if let Some(tension) = self.tension {
            settings.tension = Tension::new(tension)?;
        }
        Ok(settings)
    }

    /// The Kochanek–Bartels settings these name, the defaults for what they do not.
    ///
    /// # Errors
    /// The core's `BadTension` / `BadBias` / `BadContinuity` for a value out of its range.
    pub fn kochanek_bartels(self) -> CmdResult<KochanekBartels> {
        let mut settings = KochanekBartels::default();
        if let Some(tension) = self.tension {
            settings.tension = Tension::new(tension)?;
        }
        if let Some(bias) = self.bias {
            settings.bias = Bias::new(bias)?;
        }
        if let Some(continuity) = self.continuity {
            settings.continuity = KbContinuity::new(continuity)?;
        }
        Ok(settings)
    }

    /// The settings of every family these name, each checked.
    ///
    /// # Errors
    /// As [`Self::catmull_rom`] and [`Self::kochanek_bartels`].
    pub fn family(self) -> CmdResult<FamilySettings> {
        Ok(FamilySettings {
            catmull_rom: self.catmull_rom()?,
            kochanek_bartels: self.kochanek_bartels()?,
        })
    }

    /// The settings a project file names for its curve type: `None` for a kind without any.
    ///
    /// # Errors
    /// The core's `BadAlpha` / `BadTension` for a bad `# alpha:` or `# tension:` line.
    pub fn of_project(project: &Project) -> curvelab_core::Result<Option<Self>> {
        match project.curve.map(CurveKind::family) {
            Some(CurveFamily::CatmullRom) => {
                let settings = CatmullRom::from_metadata(&project.metadata)?;
                Ok(Some(Self {
                    alpha: Some(settings.alpha.get()),
                    tension: Some(settings.tension.get()),
                    ..Self::default()
                }))
            }
            Some(CurveFamily::KochanekBartels) => {
                let settings = KochanekBartels::from_metadata(&project.metadata)?;
                Ok(Some(Self {
                    tension: Some(settings.tension.get()),
                    bias: Some(settings.bias.get()),
                    continuity: Some(settings.continuity.get()),
                    ..Self::default()
                }))
            }
            Some(
                CurveFamily::Hermite
                | CurveFamily::Bezier
                | CurveFamily::Coons
                | CurveFamily::Natural,
            )
            | None => Ok(None),
        }
    }
}

/// `[x, y]` pairs as points.
pub fn to_points(xy: &[Xy]) -> Vec<Point> {
    xy.iter().map(|&[x, y]| Point::new(x, y)).collect()
}

/// A point as `[x, y]`.
pub const fn xy(p: Point) -> Xy {
    [p.x, p.y]
}

/// A file or folder the user chose, as the page knows it: a handle to name it by in later
/// requests, and words to show. No request takes a path: `shown` is for the eyes only.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, TS)]
pub struct Chosen {
    /// The opaque handle the shell gave for it (see `chosen.rs` in the shell).
    pub handle: String,
    /// Its file name, e.g. `task1.csv`.
    pub name: String,
    /// Where it is, for messages and tooltips.
    pub shown: String,
}

/// A project read from a file, as the UI receives it.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct OpenedProject {
    /// The file the project belongs to, where Export writes without asking: only a file the user
    /// opened as their project has one (not an example, not a student's submission in the review).
    pub file: Option<Chosen>,
    /// The file name, for messages ("12 points read from task3.csv").
    pub name: String,
    /// The curve type the file names, if it names one.
    #[ts(as = "Option<CurveKind>")]
    pub curve: Option<&'static str>,
    /// The placed points in order.
    pub points: Vec<Xy>,
    /// Per arc, the t values of the file's C rows (empty when it had none).
    pub replay: Vec<Vec<f64>>,
    /// Whether the file has the `s` column (each sample's length), which an export writes again;
    /// left out when it has not.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    #[ts(optional, as = "Option<bool>")]
    pub lengths: bool,
    /// The settings the file names for its curve type (α and τ of Catmull-Rom), if it has any.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub settings: Option<CurveSettings>,
    /// The exercise, when the file is an exercise file (its solution is the project above).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub exercise: Option<crate::ops::ExerciseDto>,
}

/// The request of `open_file` (the desktop's): a file by its handle.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct OpenFileRequest {
    /// The handle of a file the user chose.
    pub file: String,
}

/// The request of `export_project`: the project as CSV, to its file or where the user chooses.
#[derive(Debug, Clone, Deserialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct ExportRequest {
    /// The project.
    pub project: CurveDto,
    /// The CSV dialect to write.
    pub preset: crate::ops::Preset,
    /// The project's file (a handle), to write without asking; `None` asks where (Save As).
    pub file: Option<String>,
    /// The name the Save As dialog suggests.
    #[serde(default)]
    #[ts(optional)]
    pub name: Option<String>,
    /// Whether to write the `s` column, each sample's length from the curve's start.
    #[serde(default)]
    #[ts(optional)]
    pub lengths: Option<bool>,
}

/// The request of `set_dirty`: whether the project has unsaved changes.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct DirtyRequest {
    /// True when it has.
    pub dirty: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ops::{csv_text, parse_project, Preset};

    fn catmull(settings: Option<CurveSettings>) -> CurveDto {
        CurveDto {
            curve: "catmull-rom-n".to_owned(),
            points: vec![[0.0, 0.0], [100.0, 50.0], [120.0, 40.0], [300.0, 0.0]],
            arcs: Vec::new(),
            moved: None,
            settings,
        }
    }

    #[test]
    fn the_settings_of_a_request_shape_the_curve_and_are_checked() {
        let uniform = CurveSettings {
            alpha: Some(0.0),
            ..CurveSettings::default()
        };
        let a = catmull(Some(uniform)).curve().expect("uniform");
        let b = catmull(None).curve().expect("default");
        assert_eq!(a.catmull_rom().map(|s| s.alpha.get()), Some(0.0));
        assert_eq!(b.catmull_rom().map(|s| s.alpha.get()), Some(0.5));
        assert_ne!(
            a.eval(1, 0.5).expect("a").point,
            b.eval(1, 0.5).expect("b").point
        );
        let bad = CurveSettings {
            tension: Some(1.5),
            ..CurveSettings::default()
        };
        let err = catmull(Some(bad)).curve().expect_err("out of range");
        assert_eq!(err.code, "curve.bad-tension", "{err:?}");
    }

    #[test]
    fn the_s_column_is_measured_by_the_core_and_remembered_when_read() {
        // A straight Bézier-1 from (100, 100) to (400, 500): 500 long, s = 500·t.
        let line = CurveDto {
            curve: "bezier-1".to_owned(),
            points: vec![[100.0, 100.0], [400.0, 500.0]],
            arcs: Vec::new(),
            moved: None,
            settings: None,
        };
        let text = csv_text(&line, Preset::Canonical, true).expect("csv");
        assert!(
            text.contains("kind,index,x,y,arc,t,s\nP,0,100,100,,,\n"),
            "{text}"
        );
        for line in text.lines().filter(|l| l.starts_with("C,")) {
            let f: Vec<f64> = line
                .split(',')
                .skip(4)
                .map(|v| v.parse().expect("a number"))
                .collect();
            assert!((f[2] - 500.0 * f[1]).abs() < 1e-9, "{line}");
        }
        let opened = parse_project(text.as_bytes(), "line.csv").expect("read");
        assert!(opened.lengths, "the file had s");
        let plain = csv_text(&line, Preset::Spreadsheet, false).expect("csv");
        assert!(
            !parse_project(plain.as_bytes(), "l.csv")
                .expect("read")
                .lengths,
            "{plain}"
        );
    }

    #[test]
    fn a_kochanek_bartels_request_reads_its_three_settings() {
        let settings = CurveSettings {
            tension: Some(0.5),
            bias: Some(-0.25),
            continuity: Some(0.75),
            ..CurveSettings::default()
        };
        let dto = CurveDto::unsampled(
            "kochanek-bartels-n".to_owned(),
            vec![[0.0, 0.0], [100.0, 50.0], [200.0, 0.0]],
            Some(settings),
        );
        let c = dto.curve().expect("a curve");
        let kb = c.kochanek_bartels().expect("its settings");
        assert_eq!(
            [kb.tension.get(), kb.bias.get(), kb.continuity.get()],
            [0.5, -0.25, 0.75]
        );
        let text = csv_text(&dto, Preset::Canonical, false).expect("csv");
        assert!(
            text.contains("# tension: 0.5\n# bias: -0.25\n# continuity: 0.75\n"),
            "{text}"
        );
        let opened = parse_project(text.as_bytes(), "kb.csv").expect("read");
        assert_eq!(opened.settings, Some(settings));
        let bad = CurveSettings {
            bias: Some(-1.5),
            ..CurveSettings::default()
        };
        let dto = CurveDto::unsampled(dto.curve, dto.points, Some(bad));
        let err = dto.curve().expect_err("out of range");
        assert_eq!(err.code, "curve.bad-bias", "{err:?}");
    }

    #[test]
    fn a_saved_project_reads_back_with_its_settings() {
        let settings = CurveSettings {
            alpha: Some(1.0),
            tension: Some(0.25),
            ..CurveSettings::default()
        };
        let text = csv_text(&catmull(Some(settings)), Preset::Canonical, false).expect("csv");
        assert!(text.contains("# alpha: 1\n"), "{text}");
        assert!(text.contains("# tension: 0.25\n"), "{text}");
        let opened = parse_project(text.as_bytes(), "c.csv").expect("read");
        assert_eq!(opened.settings, Some(settings));
        // A kind without settings reads none.
        let hermite = CurveDto {
            curve: "hermite-1".to_owned(),
            points: vec![[0.0, 0.0], [10.0, 10.0], [50.0, 0.0], [60.0, 10.0]],
            arcs: Vec::new(),
            moved: None,
            settings: Some(settings),
        };
        let text = csv_text(&hermite, Preset::Canonical, false).expect("csv");
        assert!(!text.contains("alpha"), "{text}");
        assert_eq!(
            parse_project(text.as_bytes(), "h.csv")
                .expect("read")
                .settings,
            None
        );
    }
}
