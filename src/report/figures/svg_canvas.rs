//! The figures' drawing backend: plotters' `SVGBackend` writing into a string, with two
//! additions the figures need on their fine canvas: rectangle outlines drawn a given
//! width (plotters writes them one canvas unit wide, too thin here), and dashed polylines
//! as one element with a dash pattern ([`Polyline`]) rather than an element per dash;
//! a sampled curve is written with the points its line needs ([`super::simplify`]).

use plotters::element::{Drawable, PointCollection};
use plotters::prelude::SVGBackend;
use plotters::style::{RGBAColor, ShapeStyle};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

type DrawResult = Result<(), DrawingErrorKind<std::io::Error>>;

/// The dash pattern of the `index`-th `<polyline>` of a document: (drawn, left out)
/// canvas units along its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Dashes {
    index: usize,
    on: u32,
    off: u32,
}

/// `SVGBackend` with outlines `outline_width` wide; the dash patterns of its dashed
/// polylines are collected in `dashes`, for [`apply_dashes`] once the document is written.
pub(crate) struct SvgCanvas<'a> {
    svg: SVGBackend<'a>,
    outline_width: u32,
    polylines: usize,
    dashes: &'a mut Vec<Dashes>,
}

impl<'a> SvgCanvas<'a> {
    /// A document of `size` canvas units written into `buf`.
    pub(crate) fn new(
        buf: &'a mut String,
        dashes: &'a mut Vec<Dashes>,
        size: (u32, u32),
        outline_width: u32,
    ) -> Self {
        SvgCanvas {
            svg: SVGBackend::with_string(buf, size),
            outline_width,
            polylines: 0,
            dashes,
        }
    }

    /// `path` as one polyline (plotters writes one `<polyline>` per path drawn, none when
    /// transparent), `dash` recorded against its index.
    fn polyline<S: BackendStyle>(
        &mut self,
        path: impl IntoIterator<Item = BackendCoord>,
        style: &S,
        dash: Option<(u32, u32)>,
    ) -> DrawResult {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        if let Some((on, off)) = dash {
            self.dashes.push(Dashes {
                index: self.polylines,
                on,
                off,
            });
        }
        self.polylines += 1;
        self.svg.draw_path(path, style)
    }
}

/// `doc` (written by an [`SvgCanvas`]) with each recorded dash pattern written into its
/// polyline as `stroke-dasharray`.
pub(crate) fn apply_dashes(doc: &str, dashes: &[Dashes]) -> String {
    const TAG: &str = "<polyline";
    let mut out = String::with_capacity(doc.len() + 32 * dashes.len());
    let mut rest = doc;
    let mut index = 0;
    let mut pending = dashes.iter().peekable();
    while let Some(at) = rest.find(TAG) {
        let (head, tail) = rest.split_at(at + TAG.len());
        out.push_str(head);
        if let Some(d) = pending.next_if(|d| d.index == index) {
            out.push_str(&format!(" stroke-dasharray=\"{} {}\"", d.on, d.off));
        }
        index += 1;
        rest = tail;
    }
    out.push_str(rest);
    out
}

/// A polyline in backend coordinates: dashed as one SVG element (`stroke-dasharray`)
/// rather than an element per dash (the dashes follow the drawn length as plotters'
/// dashed elements lay them), and written through every point when the points are data
/// (measured or printed values) rather than samples of a function.
pub(crate) struct Polyline {
    pub(crate) points: Vec<BackendCoord>,
    pub(crate) style: ShapeStyle,
    /// (drawn, left out) canvas units along the line; none: solid.
    pub(crate) dash: Option<(u32, u32)>,
    /// Every point written; else the points the line needs ([`super::simplify`]).
    pub(crate) every_point: bool,
}

impl<'a> PointCollection<'a, BackendCoord> for &'a Polyline {
    type Point = &'a BackendCoord;
    type IntoIter = &'a [BackendCoord];
    fn point_iter(self) -> &'a [BackendCoord] {
        &self.points
    }
}

impl Drawable<SvgCanvas<'_>> for Polyline {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        pos: I,
        backend: &mut SvgCanvas<'_>,
        _: (u32, u32),
    ) -> DrawResult {
        let points: Vec<BackendCoord> = pos.collect();
        let points = if self.every_point {
            points
        } else {
            super::simplify::simplified(points)
        };
        backend.polyline(points, &self.style, self.dash)
    }
}

impl DrawingBackend for SvgCanvas<'_> {
    type ErrorType = std::io::Error;

    fn get_size(&self) -> (u32, u32) {
        self.svg.get_size()
    }

    fn ensure_prepared(&mut self) -> DrawResult {
        self.svg.ensure_prepared()
    }

    fn present(&mut self) -> DrawResult {
        self.svg.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> DrawResult {
        self.svg.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> DrawResult {
        self.svg.draw_line(from, to, style)
    }

    /// A filled rectangle as plotters draws it; an outline as a closed polyline of the
    /// outline width (once more along the first side, so that every corner is joined).
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        if fill {
            return self.svg.draw_rect(upper_left, bottom_right, style, true);
        }
        let ((x0, y0), (x1, y1)) = (upper_left, bottom_right);
        let c = style.color();
        let outline = ShapeStyle {
            color: RGBAColor(c.rgb.0, c.rgb.1, c.rgb.2, c.alpha),
            filled: false,
            stroke_width: self.outline_width,
        };
        let corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0), (x1, y0)];
        self.polyline(corners, &outline, None)
    }

    /// A path drawn by plotters' elements and series (samples of a function): written
    /// with the points its line needs.
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        let points = super::simplify::simplified(path.into_iter().collect());
        self.polyline(points, style, None)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        self.svg.fill_polygon(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        self.svg.draw_circle(center, radius, style, fill)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> DrawResult {
        self.svg.draw_text(text, style, pos)
    }
}

#[cfg(test)]
mod tests {
    use super::{apply_dashes, Polyline, SvgCanvas};
    use plotters::prelude::*;

    /// Draws with `draw` on a fresh canvas; the document with its dashes applied.
    fn document(
        size: (u32, u32),
        outline_width: u32,
        draw: impl FnOnce(&DrawingArea<SvgCanvas, plotters::coord::Shift>),
    ) -> String {
        let (mut buf, mut dashes) = (String::new(), Vec::new());
        {
            let root =
                SvgCanvas::new(&mut buf, &mut dashes, size, outline_width).into_drawing_area();
            draw(&root);
            root.present().unwrap();
        }
        apply_dashes(&buf, &dashes)
    }

    /// Text is escaped; outlines are closed polylines of the outline width; the document
    /// is well-formed XML.
    #[test]
    fn escapes_text_and_widens_outlines() {
        let buf = document((400, 300), 7, |root| {
            root.fill(&WHITE).unwrap();
            root.draw(&Rectangle::new([(12, 12), (80, 33)], BLACK))
                .unwrap();
            let font = ("sans-serif", 20).into_font();
            root.draw(&Text::new("a < b & \"c\"", (10, 50), font))
                .unwrap();
        });
        let doc = roxmltree::Document::parse(&buf).unwrap();
        let text = doc.descendants().find(|n| n.has_tag_name("text")).unwrap();
        assert_eq!(text.text().map(str::trim), Some("a < b & \"c\""));
        assert!(buf.contains("a &lt; b &amp; &quot;c&quot;"), "{buf}");
        let outline = doc
            .descendants()
            .find(|n| n.has_tag_name("polyline"))
            .unwrap();
        assert_eq!(outline.attribute("stroke-width"), Some("7"));
        assert_eq!(
            outline.attribute("points"),
            Some("12,12 80,12 80,33 12,33 12,12 80,12 ")
        );
    }

    /// A dashed polyline is one element with its dash pattern and every point; the solid
    /// polylines around it (a transparent one drawn before it included) have none.
    #[test]
    fn dashed_polyline_is_one_element() {
        let buf = document((100, 100), 1, |root| {
            let line = |c: RGBAColor| PathElement::new(vec![(1, 1), (5, 5)], c.stroke_width(1));
            root.draw(&line(BLACK.mix(0.0))).unwrap();
            root.draw(&line(BLACK.to_rgba())).unwrap();
            root.draw(&Polyline {
                points: vec![(0, 0), (50, 10), (90, 90)],
                style: BLACK.stroke_width(2),
                dash: Some((7, 5)),
                every_point: true,
            })
            .unwrap();
            root.draw(&line(BLUE.to_rgba())).unwrap();
        });
        let doc = roxmltree::Document::parse(&buf).unwrap();
        let lines: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .collect();
        assert_eq!(lines.len(), 3);
        let dashes: Vec<_> = lines
            .iter()
            .map(|l| l.attribute("stroke-dasharray"))
            .collect();
        assert_eq!(dashes, [None, Some("7 5"), None]);
        assert_eq!(lines[1].attribute("points"), Some("0,0 50,10 90,90 "));
    }
}
