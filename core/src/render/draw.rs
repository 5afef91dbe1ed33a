//! Drawing a validated scene, layer by layer, from the grid up to the caption.

use tiny_skia::{FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform};

use super::ink::Ink;
use super::palette::{Palette, Rgb};
use super::stamp::Stamp;
use super::text::{draw_labels, Anchor, Font, Label, CAP_HEIGHT};
use super::view::View;
use super::{RenderOptions, Scene, SceneKind};
use crate::{CurveFamily, Point};

/// Sizes at scale 1, in pixels (= logical units of the default view).
mod size {
    pub(super) const GRID: f32 = 1.0;
    pub(super) const AXES: f32 = 1.5;
    pub(super) const POLYGON: f32 = 1.5;
    pub(super) const POLYGON_DASH: [f32; 2] = [7.0, 5.0];
    pub(super) const CONSTRUCTION: f32 = 1.25;
    pub(super) const CONSTRUCTION_DASH: [f32; 2] = [3.0, 4.0];
    pub(super) const MIDPOINT_RADIUS: f32 = 2.5;
    pub(super) const CURVE: f32 = 2.0;
    pub(super) const SAMPLE_RADIUS: f32 = 2.25;
    pub(super) const VECTOR: f32 = 2.25;
    pub(super) const ARROW_LENGTH: f32 = 13.0;
    pub(super) const ARROW_HALF_WIDTH: f32 = 5.5;
    pub(super) const POINT_RADIUS: f32 = 6.0;
    pub(super) const R_RADIUS: f32 = 6.0;
    /// Background ring around point markers, so they stand off the curve.
    pub(super) const RING: f32 = 2.0;
    pub(super) const LABEL: f32 = 15.0;
    /// Gap between a marker's edge and its label.
    pub(super) const LABEL_GAP: f32 = 6.0;
    pub(super) const HALO: f32 = 4.0;
    pub(super) const CAPTION: f32 = 15.0;
    pub(super) const CAPTION_MARGIN: f32 = 12.0;
    pub(super) const COMB_TOOTH: f32 = 1.0;
    pub(super) const COMB_LINE: f32 = 1.75;
    /// The unit tangent and normal, drawn this long (as on the app's canvas).
    pub(super) const FRAME_ARROW: f32 = 56.0;
    /// An osculating circle wider than this (at scale 1) is drawn as none.
    pub(super) const MAX_CIRCLE: f32 = 20_000.0;
}

/// Draws every layer of `scene` onto `pixmap` (which the caller sized).
pub(super) fn draw(pixmap: &mut Pixmap, scene: &Scene, options: &RenderOptions) {
    let colors = options.theme.palette();
    let weight = if options.weight.is_finite() {
        options.weight.clamp(0.5, 4.0)
    } else {
        1.0
    };
    let s = options.scale.get() * weight;
    let all = scene
        .placed
        .iter()
        .chain(scene.samples.iter().map(|x| &x.point))
        .chain(&scene.r_points);
    let view = View::fit(all, f64::from(pixmap.width()));
    let hermite = scene.kind.family() == Some(CurveFamily::Hermite);
    let (points, tips): (Vec<Point>, Vec<Point>) = if hermite {
        (
            scene.placed.iter().step_by(2).copied().collect(),
            scene.placed.iter().skip(1).step_by(2).copied().collect(),
        )
    } else {
        (scene.placed.clone(), Vec::new())
    };
    let px = |p: &Point| view.pixel(*p);

    pixmap.fill(colors.background.to_skia());
    let mut ink = Ink::for_pixmap(pixmap);
    if options.grid {
        grid(pixmap, &view, &colors, s);
    }
    if options.construction && scene.kind.family() == Some(CurveFamily::Coons) {
        construction(
            pixmap,
            &mut ink,
            &points,
            scene.r_points.len(),
            &view,
            colors.construction,
            s,
        );
    }
    if !hermite {
        let corners: Vec<(f32, f32)> = points.iter().map(px).collect();
        let dash = (size::POLYGON_DASH[0] * s, size::POLYGON_DASH[1] * s);
        ink.dashed(&corners, size::POLYGON * s, dash);
        ink.flush(pixmap, colors.polygon);
    }
    if let Some(comb) = &scene.measures.comb {
        draw_comb(pixmap, &mut ink, comb, &view, &colors, s);
    }
    curve(pixmap, &mut ink, scene, &view, &colors, s);
    let frame = scene
        .measures
        .frame
        .map(|(at, f)| draw_frame(pixmap, &mut ink, at, &f, &view, colors.construction, s));
    let arrows = arrows(pixmap, &mut ink, &points, &tips, &view, colors.vectors, s);
    markers(
        pixmap,
        &scene.r_points,
        &view,
        colors.construction,
        colors.background,
        s,
        Marker::Diamond,
    );
    markers(
        pixmap,
        &points,
        &view,
        colors.points,
        colors.background,
        s,
        Marker::Disc,
    );

    let Some(mut font) = Font::bundled() else {
        return;
    };
    let mut labels = Vec::new();
    if options.indices {
        labels = index_labels(
            &mut font,
            &points,
            &scene.r_points,
            &arrows,
            &view,
            &colors,
            s,
        );
    }
    for (text, (x, y)) in frame.into_iter().flatten() {
        labels.push(Label {
            text: text.to_owned(),
            anchor: Anchor::Center(x, y),
            size: size::LABEL * s,
            color: colors.construction,
        });
    }
    if options.caption {
        let y = pixmap.height() as f32 - size::CAPTION_MARGIN * s;
        labels.push(Label {
            text: caption(scene, points.len(), tips.len()),
            anchor: Anchor::BaselineLeft(size::CAPTION_MARGIN * s, y),
            size: size::CAPTION * s,
            color: colors.caption,
        });
    }
    draw_labels(
        pixmap,
        &mut font,
        &labels,
        colors.background,
        size::HALO * s,
    );
}

/// The construction of the Coons R(j) points: R(j) = (P(j) + 4 P(j+1) +
/// P(j+2)) / 6 lies on the median from P(j+1) to the midpoint M of
/// P(j) P(j+2), one third of the way to M. Draws each median and M.
fn construction(
    pixmap: &mut Pixmap,
    ink: &mut Ink,
    points: &[Point],
    r_count: usize,
    view: &View,
    color: Rgb,
    s: f32,
) {
    let dash = (
        size::CONSTRUCTION_DASH[0] * s,
        size::CONSTRUCTION_DASH[1] * s,
    );
    for w in points.windows(3).take(r_count) {
        let mid = view.pixel(Point::new((w[0].x + w[2].x) / 2.0, (w[0].y + w[2].y) / 2.0));
        ink.dashed(&[view.pixel(w[1]), mid], size::CONSTRUCTION * s, dash);
        ink.dot(mid, size::MIDPOINT_RADIUS * s);
    }
    ink.flush(pixmap, color);
}

/// Labels P0, P1, … and R0, R1, … under their points, and V0, V1, … just
/// beyond each arrow's tip (beside P(j) when the vector is too short).
fn index_labels(
    font: &mut Font,
    points: &[Point],
    r_points: &[Point],
    arrows: &[Option<Arrow>],
    view: &View,
    colors: &Palette,
    s: f32,
) -> Vec<Label> {
    let size = size::LABEL * s;
    let below = |p: &Point| {
        let (x, y) = view.pixel(*p);
        Anchor::TopCenter(x, y + (size::POINT_RADIUS + size::LABEL_GAP) * s)
    };
    let label = |text: String, anchor, color| Label {
        text,
        anchor,
        size,
        color,
    };
    let mut labels = Vec::with_capacity(points.len() + r_points.len() + arrows.len());
    for (j, p) in points.iter().enumerate() {
        labels.push(label(format!("P{j}"), below(p), colors.points));
    }
    for (j, p) in r_points.iter().enumerate() {
        labels.push(label(format!("R{j}"), below(p), colors.construction));
    }
    for (j, (arrow, p)) in arrows.iter().zip(points).enumerate() {
        let text = format!("V{j}");
        let (w, h) = (font.width(&text, size), CAP_HEIGHT * size);
        let anchor = match arrow {
            Some((tip, (ux, uy))) => {
                let reach = size::LABEL_GAP * s + 0.5 * (ux.abs() * w + uy.abs() * h);
                Anchor::Center(tip.0 + ux * reach, tip.1 + uy * reach)
            }
            None => {
                let (x, y) = view.pixel(*p);
                let off = (size::POINT_RADIUS + size::LABEL_GAP) * s;
                Anchor::Center(x + off + w / 2.0, y - off - h / 2.0)
            }
        };
        labels.push(label(text, anchor, colors.vectors));
    }
    labels
}

/// "Bézier, third degree · 4 points · 1 arc · 101 samples"; "Sketch · 12 points".
pub(super) fn caption(scene: &Scene, points: usize, vectors: usize) -> String {
    let count =
        |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
    let SceneKind::Curve(kind) = scene.kind else {
        return format!("Sketch · {}", count(scene.samples.len(), "point", "points"));
    };
    let mut parts = vec![kind.label().to_owned(), count(points, "point", "points")];
    if kind.has_vectors() {
        parts.push(count(vectors, "vector", "vectors"));
    }
    parts.push(count(kind.arcs_for(points), "arc", "arcs"));
    parts.push(count(scene.samples.len(), "sample", "samples"));
    parts.join(" · ")
}

/// Grid lines at multiples of the grid step, then the axes where they are in view.
fn grid(pixmap: &mut Pixmap, view: &View, colors: &Palette, s: f32) {
    let step = view.grid_step();
    let (w, h) = (pixmap.width() as f32, pixmap.height() as f32);
    let mut pb = PathBuilder::new();
    let mut x = (view.left / step).ceil() * step;
    while x <= view.left + view.width {
        let (px, _) = view.pixel(Point::new(x, 0.0));
        segment(&mut pb, (px, 0.0), (px, h));
        x += step;
    }
    let mut y = (view.bottom / step).ceil() * step;
    while y <= view.bottom + view.height() {
        let (_, py) = view.pixel(Point::new(0.0, y));
        segment(&mut pb, (0.0, py), (w, py));
        y += step;
    }
    stroke(pixmap, pb, colors.grid, size::GRID * s);
    let (ox, oy) = view.pixel(Point::new(0.0, 0.0));
    let mut pb = PathBuilder::new();
    segment(&mut pb, (ox, 0.0), (ox, h));
    segment(&mut pb, (0.0, oy), (w, oy));
    stroke(pixmap, pb, colors.axes, size::AXES * s);
}

/// The curve line through the samples, broken between arcs, and a dot at each sample.
fn curve(pixmap: &mut Pixmap, ink: &mut Ink, scene: &Scene, view: &View, colors: &Palette, s: f32) {
    let mut last: Option<(usize, (f32, f32))> = None;
    for sample in &scene.samples {
        let at = view.pixel(sample.point);
        match last {
            Some((arc, from)) if arc == sample.arc => ink.segment(from, at, size::CURVE * s),
            _ => ink.dot(at, size::CURVE * s / 2.0),
        }
        last = Some((sample.arc, at));
    }
    if colors.samples != colors.curve {
        ink.flush(pixmap, colors.curve);
    }
    let r = size::SAMPLE_RADIUS * s;
    if let Some(dot) = Stamp::new(r, |pb, x, y| pb.push_circle(x, y, r)) {
        for sample in &scene.samples {
            if let Some((coverage, pixel)) = dot.at(view.pixel(sample.point)) {
                ink.stamp(coverage, pixel);
            }
        }
    }
    ink.flush(pixmap, colors.samples);
}

/// The comb: each tooth a thin line in a light shade of the construction colour, and the line
/// through the tips of each arc's teeth in the colour itself, broken where the curve stops.
fn draw_comb(
    pixmap: &mut Pixmap,
    ink: &mut Ink,
    comb: &crate::Comb,
    view: &View,
    colors: &Palette,
    s: f32,
) {
    for tooth in comb.arcs.iter().flatten().flatten() {
        ink.segment(
            view.pixel(tooth.base),
            view.pixel(tooth.tip),
            size::COMB_TOOTH * s,
        );
    }
    ink.flush(pixmap, mix(colors.construction, colors.background, 0.45));
    for arc in &comb.arcs {
        let mut last: Option<(f32, f32)> = None;
        for tooth in arc {
            let at = tooth.map(|t| view.pixel(t.tip));
            if let (Some(a), Some(b)) = (last, at) {
                ink.segment(a, b, size::COMB_LINE * s);
            }
            last = at;
        }
    }
    ink.flush(pixmap, colors.construction);
}

/// The moving frame at `at`: the dashed osculating circle with its radius and centre, and the
/// unit tangent T and normal N as arrows of one length. Returns where their names go.
fn draw_frame(
    pixmap: &mut Pixmap,
    ink: &mut Ink,
    at: Point,
    f: &crate::Frame,
    view: &View,
    color: Rgb,
    s: f32,
) -> [(&'static str, (f32, f32)); 2] {
    let p = view.pixel(at);
    let per_unit = f64::from(pixmap.width()) / view.width;
    let dash = (size::POLYGON_DASH[0] * s, size::POLYGON_DASH[1] * s);
    if let Some(o) = f.circle {
        let r = o.radius * per_unit;
        // Wider than this the circle is the tangent line it looks like, and is left out.
        if r <= f64::from(size::MAX_CIRCLE) * f64::from(s) {
            let c = view.pixel(o.centre);
            let n = ((std::f64::consts::TAU * r / 4.0).ceil() as usize).clamp(90, 40_000);
            let ring: Vec<(f32, f32)> = (0..=n)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    (c.0 + (r * a.cos()) as f32, c.1 + (r * a.sin()) as f32)
                })
                .collect();
            ink.dashed(&ring, size::CONSTRUCTION * s, dash);
            ink.dashed(&[p, c], size::CONSTRUCTION * s, (2.0 * s, 4.0 * s));
            ink.dot(c, size::MIDPOINT_RADIUS * 1.5 * s);
        }
    }
    let len = size::FRAME_ARROW * s;
    let gap = size::LABEL_GAP * 2.0 * s;
    let mut names = [("T", p), ("N", p)];
    let mut heads = PathBuilder::new();
    for (name, u) in names.iter_mut().zip([f.tangent, f.normal]) {
        // The plane's y is up and the picture's down.
        let (ux, uy) = (u.x as f32, -u.y as f32);
        let tip = (p.0 + ux * len, p.1 + uy * len);
        let head = size::ARROW_LENGTH * s;
        let half = size::ARROW_HALF_WIDTH * s;
        let base = (tip.0 - ux * head, tip.1 - uy * head);
        ink.segment(
            p,
            (tip.0 - ux * head * 0.8, tip.1 - uy * head * 0.8),
            size::VECTOR * s,
        );
        heads.move_to(tip.0, tip.1);
        heads.line_to(base.0 - uy * half, base.1 + ux * half);
        heads.line_to(base.0 + uy * half, base.1 - ux * half);
        heads.close();
        name.1 = (tip.0 + ux * gap, tip.1 + uy * gap);
    }
    ink.flush(pixmap, color);
    fill(pixmap, heads.finish(), color);
    names
}

/// `a` mixed with `b`: `share` of `a`, the rest `b`.
fn mix(a: Rgb, b: Rgb, share: f32) -> Rgb {
    let m = |x: u8, y: u8| (f32::from(x) * share + f32::from(y) * (1.0 - share)).round() as u8;
    Rgb(m(a.0, b.0), m(a.1, b.1), m(a.2, b.2))
}

/// A pixel position and the unit direction of a drawn arrow.
type Arrow = ((f32, f32), (f32, f32));

/// Hermite vectors as arrows from P(j) to the tip; `None` for a vector too
/// short to show a direction.
fn arrows(
    pixmap: &mut Pixmap,
    ink: &mut Ink,
    points: &[Point],
    tips: &[Point],
    view: &View,
    color: Rgb,
    s: f32,
) -> Vec<Option<Arrow>> {
    let mut heads = PathBuilder::new();
    let mut out = Vec::with_capacity(tips.len());
    for (p, tip) in points.iter().zip(tips) {
        let (a, b) = (view.pixel(*p), view.pixel(*tip));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        if !len.is_finite() || len < 0.5 * s {
            out.push(None);
            continue;
        }
        let (ux, uy) = (dx / len, dy / len);
        let head = (size::ARROW_LENGTH * s).min(0.6 * len);
        let half = head * size::ARROW_HALF_WIDTH / size::ARROW_LENGTH;
        let base = (b.0 - ux * head, b.1 - uy * head);
        let shaft_end = (b.0 - ux * head * 0.8, b.1 - uy * head * 0.8);
        ink.segment(a, shaft_end, size::VECTOR * s);
        heads.move_to(b.0, b.1);
        heads.line_to(base.0 - uy * half, base.1 + ux * half);
        heads.line_to(base.0 + uy * half, base.1 - ux * half);
        heads.close();
        out.push(Some((b, (ux, uy))));
    }
    ink.flush(pixmap, color);
    fill(pixmap, heads.finish(), color);
    out
}

/// The shape of a point marker.
#[derive(Clone, Copy)]
enum Marker {
    /// Control points.
    Disc,
    /// Coons R(j) points, so they differ from control points by shape too.
    Diamond,
}

/// Point markers with a ring of the background colour around each.
fn markers(
    pixmap: &mut Pixmap,
    points: &[Point],
    view: &View,
    color: Rgb,
    ring: Rgb,
    s: f32,
    marker: Marker,
) {
    let radius = match marker {
        Marker::Disc => size::POINT_RADIUS,
        Marker::Diamond => size::R_RADIUS * 1.25,
    } * s;
    let stamp = |r: f32| {
        Stamp::new(r, move |pb, x, y| match marker {
            Marker::Disc => pb.push_circle(x, y, r),
            Marker::Diamond => {
                pb.move_to(x, y - r);
                pb.line_to(x + r, y);
                pb.line_to(x, y + r);
                pb.line_to(x - r, y);
                pb.close();
            }
        })
    };
    let at: Vec<(f32, f32)> = points.iter().map(|p| view.pixel(*p)).collect();
    for (stamp, color) in [
        (stamp(radius + size::RING * s), ring),
        (stamp(radius), color),
    ] {
        if let Some(stamp) = stamp {
            for &p in &at {
                stamp.draw(pixmap, p, color);
            }
        }
    }
}

fn paint(color: Rgb) -> Paint<'static> {
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    paint.set_color(color.to_skia());
    paint
}

fn segment(pb: &mut PathBuilder, a: (f32, f32), b: (f32, f32)) {
    pb.move_to(a.0, a.1);
    pb.line_to(b.0, b.1);
}

/// Strokes a path with round caps and joins; an empty or degenerate path draws nothing.
fn stroke(pixmap: &mut Pixmap, pb: PathBuilder, color: Rgb, width: f32) {
    let Some(path) = pb.finish() else {
        return;
    };
    let stroke = Stroke {
        width,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
}

fn fill(pixmap: &mut Pixmap, path: Option<Path>, color: Rgb) {
    if let Some(path) = path {
        pixmap.fill_path(
            &path,
            &paint(color),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}
