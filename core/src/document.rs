//! A project together with its curve: from the placed points to a file and back.
//!
//! [`Project`] is plain file data and [`Curve`] is validated geometry; these
//! functions are the one place where the two meet, shared by the app and the
//! `curvelab` command.

use crate::{
    sample, write_csv, write_csv_with_lengths, ArcSampling, CatmullRom, CsvPreset, Curve,
    CurveFamily, CurveKind, Entry, Error, FamilySettings, KochanekBartels, Project, Result,
};

impl Project {
    /// The project of `curve`: its type and its placed points as P (and, for
    /// Hermite, V) entries in placement order, and for Catmull-Rom its
    /// settings as the metadata `alpha` and `tension` (Kochanek–Bartels: `tension`, `bias`,
    /// `continuity`). Nothing is recorded yet.
    pub fn from_curve(curve: &Curve) -> Self {
        let per_point = curve.kind().entries_per_point();
        let entries = curve
            .placed()
            .iter()
            .enumerate()
            .map(|(i, &point)| {
                let index = i / per_point;
                if per_point == 2 && i % 2 == 1 {
                    Entry::v(index, point)
                } else {
                    Entry::p(index, point)
                }
            })
            .collect();
        let metadata = curve
            .catmull_rom()
            .map(|settings| settings.metadata().to_vec())
            .or_else(|| {
                curve
                    .kochanek_bartels()
                    .map(|settings| settings.metadata().to_vec())
            })
            .unwrap_or_default();
        Self {
            curve: Some(curve.kind()),
            entries,
            metadata,
            ..Self::default()
        }
    }

    /// This project's points read as a curve of `kind`, or of the project's own
    /// type when `kind` is `None`.
    ///
    /// # Errors
    /// [`Error::NoCurveType`] when neither names a type, and every error of
    /// [`Curve::new`] (too few points, a point without its vector, …); for
    /// Catmull-Rom, [`Error::BadAlpha`] and [`Error::BadTension`] for a bad
    /// `alpha` or `tension` metadata line; for Kochanek–Bartels, [`Error::BadTension`],
    /// [`Error::BadBias`] and [`Error::BadContinuity`] for a bad `tension`, `bias` or
    /// `continuity` line (other kinds do not read them).
    pub fn to_curve(&self, kind: Option<CurveKind>) -> Result<Curve> {
        let kind = kind.or(self.curve).ok_or(Error::NoCurveType)?;
        let settings: FamilySettings = match kind.family() {
            CurveFamily::CatmullRom => CatmullRom::from_metadata(&self.metadata)?.into(),
            CurveFamily::KochanekBartels => KochanekBartels::from_metadata(&self.metadata)?.into(),
            CurveFamily::Hermite
            | CurveFamily::Bezier
            | CurveFamily::Coons
            | CurveFamily::Natural => FamilySettings::default(),
        };
        Curve::with_settings(kind, &self.placed(), settings)
    }

    /// The sampling recorded in the file, one explicit list of t per arc
    /// (empty when the file had no `C` rows).
    pub fn recorded_sampling(&self) -> Vec<ArcSampling> {
        self.recorded_ts
            .iter()
            .cloned()
            .map(ArcSampling::Ts)
            .collect()
    }
}

/// The CSV file of `curve` sampled as `sampling` says (see [`sample`]), in `preset`'s dialect.
///
/// # Errors
/// Every error of [`sample`].
pub fn export_csv(curve: &Curve, sampling: &[ArcSampling], preset: CsvPreset) -> Result<String> {
    let samples = sample(curve, sampling)?;
    Ok(write_csv(&Project::from_curve(curve), &samples, preset))
}

/// As [`export_csv`], with the `s` column: on each `C` row the length of the curve from its
/// start to that sample ([`Curve::lengths_at`]).
///
/// # Errors
/// Every error of [`sample`].
pub fn export_csv_with_lengths(
    curve: &Curve,
    sampling: &[ArcSampling],
    preset: CsvPreset,
) -> Result<String> {
    let samples = sample(curve, sampling)?;
    let lengths = curve.lengths_at(&samples)?;
    let project = Project {
        length_column: true,
        ..Project::from_curve(curve)
    };
    Ok(write_csv_with_lengths(&project, &samples, &lengths, preset))
}

#[cfg(feature = "render")]
impl crate::Scene {
    /// The picture of `curve` sampled as `sampling` says: its placed points,
    /// samples and (for Coons) R points.
    ///
    /// # Errors
    /// Every error of [`sample`].
    pub fn from_curve(curve: &Curve, sampling: &[ArcSampling]) -> Result<Self> {
        Ok(Self {
            kind: curve.kind().into(),
            placed: curve.placed().to_vec(),
            samples: sample(curve, sampling)?,
            r_points: curve.r_points(),
            measures: crate::Measures::default(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{read_csv, EntryKind, Point, Step};

    fn hermite() -> Curve {
        let placed = [
            Point::new(120.0, 80.0),
            Point::new(180.0, 160.0),
            Point::new(400.0, 300.0),
            Point::new(420.0, 380.0),
        ];
        Curve::new(CurveKind::Hermite1, &placed).expect("a valid Hermite arc")
    }

    #[test]
    fn hermite_entries_alternate_points_and_vectors() {
        let project = Project::from_curve(&hermite());
        let kinds: Vec<_> = project.entries.iter().map(|e| (e.kind, e.index)).collect();
        assert_eq!(
            kinds,
            [
                (EntryKind::P, 0),
                (EntryKind::V, 0),
                (EntryKind::P, 1),
                (EntryKind::V, 1)
            ],
            "entries: {kinds:?}"
        );
    }

    #[test]
    fn an_export_reads_back_as_the_same_curve_and_sampling() {
        let curve = hermite();
        let sampling = [ArcSampling::Step(Step::new(0.25).expect("valid step"))];
        let text = export_csv(&curve, &sampling, CsvPreset::Canonical).expect("export");
        let project = read_csv(text.as_bytes()).expect("read back");
        assert_eq!(
            project.to_curve(None).expect("curve"),
            curve,
            "curve of {text}"
        );
        assert_eq!(
            project.recorded_ts,
            vec![vec![0.0, 0.25, 0.5, 0.75, 1.0]],
            "ts of {text}"
        );
    }

    #[cfg(feature = "render")]
    #[test]
    fn a_coons_scene_has_its_r_points_and_samples() {
        let placed: Vec<Point> = (0..6)
            .map(|i| Point::new(100.0 * f64::from(i), if i % 2 == 0 { 100.0 } else { 400.0 }))
            .collect();
        let curve = Curve::new(CurveKind::CoonsN, &placed).expect("six points make three arcs");
        let scene = crate::Scene::from_curve(&curve, &[]).expect("scene");
        assert_eq!(scene.r_points.len(), 4, "R(0)..R(3): {:?}", scene.r_points);
        assert_eq!(scene.samples.len(), 3 * 101, "three arcs at Δt 0.01");
        assert_eq!(
            scene.samples[0].point, scene.r_points[0],
            "the curve starts at R(0)"
        );
    }

    #[test]
    fn a_file_without_a_curve_type_needs_one() {
        let project = read_csv(b"10,20\n30,40\n").expect("a plain x,y list");
        assert_eq!(
            project.to_curve(None),
            Err(Error::NoCurveType),
            "{project:?}"
        );
        let curve = project
            .to_curve(Some(CurveKind::BezierN))
            .expect("as Bézier");
        assert_eq!(curve.arc_count(), 1, "a Bézier is one arc");
    }
}
