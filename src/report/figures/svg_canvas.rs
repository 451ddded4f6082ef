//! The figures' drawing backend: plotters' `SVGBackend` writing into a string, with
//! three additions the figures need on their fine canvas: rectangle outlines drawn a
//! given width (plotters writes them one canvas unit wide, too thin here), dashed
//! polylines as one element with a dash pattern ([`Polyline`]) rather than an element
//! per dash, and the markers along a curve as one element ([`Markers`]); a sampled curve
//! is written with the points its line needs ([`super::simplify`]).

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

/// An element written by the figure itself rather than by plotters (the markers along a
/// curve, [`Markers`]): `text` goes where it was drawn, after the first `polylines`
/// polylines of the document and the `then` elements plotters wrote after the last of
/// them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Insert {
    polylines: usize,
    then: usize,
    text: String,
}

/// `SVGBackend` with outlines `outline_width` wide; the dash patterns of its dashed
/// polylines are collected in `dashes` and the elements it writes itself in `inserts`,
/// for [`apply_extras`] once the document is written.
pub(crate) struct SvgCanvas<'a> {
    svg: SVGBackend<'a>,
    outline_width: u32,
    polylines: usize,
    /// Elements plotters has written since the last polyline (or the document's start).
    since_polyline: usize,
    dashes: &'a mut Vec<Dashes>,
    inserts: &'a mut Vec<Insert>,
}

impl<'a> SvgCanvas<'a> {
    /// A document of `size` canvas units written into `buf`.
    pub(crate) fn new(
        buf: &'a mut String,
        dashes: &'a mut Vec<Dashes>,
        inserts: &'a mut Vec<Insert>,
        size: (u32, u32),
        outline_width: u32,
    ) -> Self {
        SvgCanvas {
            svg: SVGBackend::with_string(buf, size),
            outline_width,
            polylines: 0,
            since_polyline: 0,
            dashes,
            inserts,
        }
    }

    /// Count an element of `color` plotters writes (it writes none when transparent).
    fn count(&mut self, color: BackendColor) {
        if color.alpha != 0.0 {
            self.since_polyline += 1;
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
        self.since_polyline = 0;
        self.svg.draw_path(path, style)
    }
}

/// `doc` (written by an [`SvgCanvas`]) with each recorded dash pattern written into its
/// polyline as `stroke-dasharray` and each of `inserts` written where it was drawn: the
/// polylines are found by their tag, the few elements after one by their lines (each
/// element plotters writes is one line, a `<text>` through its `</text>` line; text is
/// escaped). Stops looking once nothing is left to write.
pub(crate) fn apply_extras(doc: &str, dashes: &[Dashes], inserts: &[Insert]) -> String {
    const TAG: &str = "<polyline";
    let extra = 32 * dashes.len() + inserts.iter().map(|i| i.text.len()).sum::<usize>();
    let mut out = String::with_capacity(doc.len() + extra);
    // the root's start tag is the first line
    let body = doc.find('\n').map_or(doc.len(), |i| i + 1);
    out.push_str(&doc[..body]);
    let mut rest = &doc[body..];
    let (mut polylines, mut after) = (0, 0);
    let mut dashes = dashes.iter().peekable();
    let mut inserts = inserts.iter().peekable();
    loop {
        // `rest` starts with an element or the end tag: the inserts drawn from here on
        while let Some(i) = inserts.next_if(|i| i.polylines == polylines) {
            while after < i.then {
                let n = element_len(rest);
                if n == 0 {
                    break;
                }
                out.push_str(&rest[..n]);
                rest = &rest[n..];
                after += 1;
            }
            out.push_str(&i.text);
        }
        if dashes.peek().is_none() && inserts.peek().is_none() {
            break;
        }
        let Some(at) = rest.find(TAG) else { break };
        out.push_str(&rest[..at + TAG.len()]);
        if let Some(d) = dashes.next_if(|d| d.index == polylines) {
            out.push_str(&format!(" stroke-dasharray=\"{} {}\"", d.on, d.off));
        }
        rest = &rest[at + TAG.len()..];
        let n = rest.find('\n').map_or(rest.len(), |i| i + 1);
        out.push_str(&rest[..n]);
        rest = &rest[n..];
        polylines += 1;
        after = 0;
    }
    out.push_str(rest);
    out
}

/// Length of the element `s` starts with, through its last line; 0 at the document's end
/// tag or end.
fn element_len(s: &str) -> usize {
    if s.is_empty() || s.starts_with("</svg") {
        return 0;
    }
    let from = if s.starts_with("<text") {
        s.find("</text>").unwrap_or(0)
    } else {
        0
    };
    from + s[from..].find('\n').map_or(s.len() - from, |i| i + 1)
}

/// Markers of one shape centred at `centres` (backend coordinates), white inside and
/// outlined in `color`, `stroke` wide, half-size `r`: written as one `<path>`
/// ([`apply_extras`]; two elements per marker through plotters would cost more than the
/// curve they mark).
pub(crate) struct Markers {
    pub(crate) centres: Vec<BackendCoord>,
    pub(crate) shape: MarkerShape,
    pub(crate) r: i32,
    pub(crate) color: plotters::style::RGBColor,
    pub(crate) stroke: u32,
}

/// The shape of [`Markers`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum MarkerShape {
    Square,
    Circle,
    Triangle,
}

impl<'a> PointCollection<'a, BackendCoord> for &'a Markers {
    type Point = &'a BackendCoord;
    type IntoIter = &'a [BackendCoord];
    fn point_iter(self) -> &'a [BackendCoord] {
        &self.centres
    }
}

impl Drawable<SvgCanvas<'_>> for Markers {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        pos: I,
        backend: &mut SvgCanvas<'_>,
        _: (u32, u32),
    ) -> DrawResult {
        use std::fmt::Write;
        let r = self.r;
        let mut d = String::with_capacity(40 * self.centres.len());
        for (x, y) in pos {
            // writing into a String cannot fail
            let _ = match self.shape {
                MarkerShape::Square => {
                    write!(d, "M{},{}h{}v{}h{}z", x - r, y - r, 2 * r, 2 * r, -2 * r)
                }
                MarkerShape::Circle => write!(
                    d,
                    "M{},{}a{r},{r} 0 1,0 {},0a{r},{r} 0 1,0 {},0z",
                    x - r,
                    y,
                    2 * r,
                    -2 * r
                ),
                MarkerShape::Triangle => {
                    let q = r + r / 4;
                    write!(d, "M{},{}l{},{}h{}z", x, y - q, q, 2 * q, -2 * q)
                }
            };
        }
        if d.is_empty() {
            return Ok(());
        }
        let c = self.color;
        backend.inserts.push(Insert {
            polylines: backend.polylines,
            then: backend.since_polyline,
            text: format!(
                "<path d=\"{d}\" fill=\"#FFFFFF\" stroke=\"#{:02X}{:02X}{:02X}\" \
                 stroke-width=\"{}\"/>\n",
                c.0, c.1, c.2, self.stroke
            ),
        });
        Ok(())
    }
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
        self.count(color);
        self.svg.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> DrawResult {
        self.count(style.color());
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
            self.count(style.color());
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
        self.count(style.color());
        self.svg.fill_polygon(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        self.count(style.color());
        self.svg.draw_circle(center, radius, style, fill)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> DrawResult {
        self.count(style.color());
        self.svg.draw_text(text, style, pos)
    }
}

#[cfg(test)]
mod tests {
    use super::{apply_extras, MarkerShape, Markers, Polyline, SvgCanvas};
    use plotters::prelude::*;

    /// Draws with `draw` on a fresh canvas; the document with its dashes applied.
    fn document(
        size: (u32, u32),
        outline_width: u32,
        draw: impl FnOnce(&DrawingArea<SvgCanvas, plotters::coord::Shift>),
    ) -> String {
        let (mut buf, mut dashes, mut inserts) = (String::new(), Vec::new(), Vec::new());
        {
            let root = SvgCanvas::new(&mut buf, &mut dashes, &mut inserts, size, outline_width)
                .into_drawing_area();
            draw(&root);
            root.present().unwrap();
        }
        apply_extras(&buf, &dashes, &inserts)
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

    /// Markers are one path each, written where they were drawn among plotters' elements
    /// (after the line and text drawn before them, before the circle drawn after), also
    /// after a transparent element plotters leaves out and at the end of the document.
    #[test]
    fn markers_are_written_in_drawing_order() {
        let buf = document((200, 100), 1, |root| {
            let marks = |shape, x: i32| Markers {
                centres: vec![(x, 20), (x + 20, 40)],
                shape,
                r: 4,
                color: RGBColor(230, 159, 0),
                stroke: 2,
            };
            root.draw(&PathElement::new(vec![(0, 0), (50, 50)], BLACK))
                .unwrap();
            root.draw(&Text::new("t", (5, 5), ("sans-serif", 10).into_font()))
                .unwrap();
            root.draw(&Circle::new((1, 1), 2, BLACK.mix(0.0))).unwrap();
            root.draw(&marks(MarkerShape::Square, 10)).unwrap();
            root.draw(&Circle::new((9, 9), 2, BLACK)).unwrap();
            root.draw(&marks(MarkerShape::Circle, 60)).unwrap();
            root.draw(&marks(MarkerShape::Triangle, 110)).unwrap();
        });
        let doc = roxmltree::Document::parse(&buf).unwrap_or_else(|e| panic!("{e}: {buf}"));
        let tags: Vec<&str> = doc
            .root_element()
            .children()
            .filter(|n| n.is_element())
            .map(|n| n.tag_name().name())
            .collect();
        assert_eq!(tags, ["polyline", "text", "path", "circle", "path", "path"]);
        let paths: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("path"))
            .collect();
        assert_eq!(paths[0].attribute("d"), Some("M6,16h8v8h-8zM26,36h8v8h-8z"));
        assert_eq!(
            paths[1].attribute("d"),
            Some("M56,20a4,4 0 1,0 8,0a4,4 0 1,0 -8,0zM76,40a4,4 0 1,0 8,0a4,4 0 1,0 -8,0z")
        );
        assert_eq!(
            paths[2].attribute("d"),
            Some("M110,15l5,10h-10zM130,35l5,10h-10z")
        );
        assert_eq!(paths[0].attribute("fill"), Some("#FFFFFF"));
        assert_eq!(paths[0].attribute("stroke"), Some("#E69F00"));
        assert_eq!(paths[0].attribute("stroke-width"), Some("2"));
    }
}
