//! The figures' SVG drawing backend: plotters' drawing calls written as SVG elements into
//! a string (the markup of plotters' `SVGBackend`, written straight into the buffer with
//! no string per attribute: most of a figure's time is its polylines' coordinates), with
//! rectangle outlines drawn a given width (one canvas unit is too thin on the figures'
//! fine canvas) and dashed polylines as one element with a dash pattern
//! ([`DashedPolyline`]). Text is escaped.

use plotters::element::{Drawable, PointCollection};
use plotters_backend::{
    text_anchor::{HPos, VPos},
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontStyle, FontTransform,
};
use std::fmt::Write as _;

type DrawResult = Result<(), DrawingErrorKind<std::io::Error>>;

/// An SVG document of `size` canvas units drawn into a string.
pub(crate) struct SvgCanvas<'a> {
    buf: &'a mut String,
    size: (u32, u32),
    outline_width: u32,
    closed: bool,
}

impl<'a> SvgCanvas<'a> {
    /// A document of `size` canvas units, rectangle outlines `outline_width` wide.
    pub(crate) fn new(buf: &'a mut String, size: (u32, u32), outline_width: u32) -> Self {
        buf.push_str("<svg width=\"");
        push_int(buf, size.0 as i64);
        buf.push_str("\" height=\"");
        push_int(buf, size.1 as i64);
        buf.push_str("\" viewBox=\"0 0 ");
        push_int(buf, size.0 as i64);
        buf.push(' ');
        push_int(buf, size.1 as i64);
        buf.push_str("\" xmlns=\"http://www.w3.org/2000/svg\">\n");
        SvgCanvas {
            buf,
            size,
            outline_width,
            closed: false,
        }
    }

    /// The start of an element `<tag`, left open for its attributes.
    fn open(&mut self, tag: &str) {
        self.buf.push('<');
        self.buf.push_str(tag);
    }

    fn attr_int(&mut self, key: &str, v: i64) {
        self.buf.push(' ');
        self.buf.push_str(key);
        self.buf.push_str("=\"");
        push_int(self.buf, v);
        self.buf.push('"');
    }

    fn attr(&mut self, key: &str, v: &str) {
        self.buf.push(' ');
        self.buf.push_str(key);
        self.buf.push_str("=\"");
        self.buf.push_str(v);
        self.buf.push('"');
    }

    fn attr_color(&mut self, key: &str, c: BackendColor) {
        let (r, g, b) = c.rgb;
        self.buf.push(' ');
        self.buf.push_str(key);
        self.buf.push_str("=\"#");
        for v in [r, g, b] {
            const HEX: &[u8; 16] = b"0123456789ABCDEF";
            self.buf.push(HEX[(v >> 4) as usize] as char);
            self.buf.push(HEX[(v & 15) as usize] as char);
        }
        self.buf.push('"');
    }

    fn attr_opacity(&mut self, c: BackendColor) {
        self.buf.push_str(" opacity=\"");
        if c.alpha == 1.0 {
            self.buf.push('1');
        } else {
            let _ = write!(self.buf, "{}", c.alpha);
        }
        self.buf.push('"');
    }

    fn attr_points(&mut self, path: impl IntoIterator<Item = BackendCoord>) {
        self.buf.push_str(" points=\"");
        for (x, y) in path {
            push_int(self.buf, x as i64);
            self.buf.push(',');
            push_int(self.buf, y as i64);
            self.buf.push(' ');
        }
        self.buf.push('"');
    }

    fn polyline<S: BackendStyle>(
        &mut self,
        path: impl IntoIterator<Item = BackendCoord>,
        style: &S,
        width: u32,
        dash: Option<(u32, u32)>,
    ) {
        if style.color().alpha == 0.0 {
            return;
        }
        self.open("polyline");
        self.attr("fill", "none");
        self.attr_opacity(style.color());
        self.attr_color("stroke", style.color());
        self.attr_int("stroke-width", width as i64);
        if let Some((on, off)) = dash {
            self.buf.push_str(" stroke-dasharray=\"");
            push_int(self.buf, on as i64);
            self.buf.push(' ');
            push_int(self.buf, off as i64);
            self.buf.push('"');
        }
        self.attr_points(path);
        self.buf.push_str("/>\n");
    }

    /// A polyline dashed `on` canvas units drawn, `off` left out, along its length.
    fn dashed_path<S: BackendStyle>(
        &mut self,
        path: impl IntoIterator<Item = BackendCoord>,
        style: &S,
        on: u32,
        off: u32,
    ) {
        let w = style.stroke_width();
        self.polyline(path, style, w, Some((on, off)));
    }
}

/// `v` in decimal appended to `buf`.
fn push_int(buf: &mut String, v: i64) {
    let mut digits = [0u8; 20];
    let mut n = v.unsigned_abs();
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    if v < 0 {
        buf.push('-');
    }
    for &d in &digits[i..] {
        buf.push(d as char);
    }
}

/// `text` escaped for XML text or an attribute value, appended to `buf`.
fn push_escaped(buf: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '<' => buf.push_str("&lt;"),
            '>' => buf.push_str("&gt;"),
            '&' => buf.push_str("&amp;"),
            '"' => buf.push_str("&quot;"),
            '\'' => buf.push_str("&apos;"),
            c => buf.push(c),
        }
    }
}

/// A polyline in backend coordinates drawn dashed, one SVG element (`stroke-dasharray`)
/// rather than an element per dash: the dashes follow the drawn length as plotters'
/// dashed elements lay them.
pub(crate) struct DashedPolyline {
    pub(crate) points: Vec<BackendCoord>,
    pub(crate) on: u32,
    pub(crate) off: u32,
    pub(crate) style: plotters::style::ShapeStyle,
}

impl<'a> PointCollection<'a, BackendCoord> for &'a DashedPolyline {
    type Point = &'a BackendCoord;
    type IntoIter = &'a [BackendCoord];
    fn point_iter(self) -> &'a [BackendCoord] {
        &self.points
    }
}

impl Drawable<SvgCanvas<'_>> for DashedPolyline {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        pos: I,
        backend: &mut SvgCanvas<'_>,
        _: (u32, u32),
    ) -> DrawResult {
        backend.dashed_path(pos, &self.style, self.on, self.off);
        Ok(())
    }
}

impl DrawingBackend for SvgCanvas<'_> {
    type ErrorType = std::io::Error;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> DrawResult {
        Ok(())
    }

    fn present(&mut self) -> DrawResult {
        if !self.closed {
            self.buf.push_str("</svg>\n");
            self.closed = true;
        }
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> DrawResult {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.open("rect");
        self.attr_int("x", point.0 as i64);
        self.attr_int("y", point.1 as i64);
        self.attr("width", "1");
        self.attr("height", "1");
        self.attr("stroke", "none");
        self.attr_opacity(color);
        self.attr_color("fill", color);
        self.buf.push_str("/>\n");
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> DrawResult {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.open("line");
        self.attr_opacity(style.color());
        self.attr_color("stroke", style.color());
        self.attr_int("stroke-width", style.stroke_width() as i64);
        self.attr_int("x1", from.0 as i64);
        self.attr_int("y1", from.1 as i64);
        self.attr_int("x2", to.0 as i64);
        self.attr_int("y2", to.1 as i64);
        self.buf.push_str("/>\n");
        Ok(())
    }

    /// A filled rectangle; an outline as a closed polyline of the outline width (once
    /// more along the first side, so that every corner is joined).
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let ((x0, y0), (x1, y1)) = (upper_left, bottom_right);
        if !fill {
            let corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0), (x1, y0)];
            let w = self.outline_width;
            self.polyline(corners, style, w, None);
            return Ok(());
        }
        self.open("rect");
        self.attr_int("x", x0 as i64);
        self.attr_int("y", y0 as i64);
        self.attr_int("width", (x1 - x0) as i64);
        self.attr_int("height", (y1 - y0) as i64);
        self.attr_opacity(style.color());
        self.attr_color("fill", style.color());
        self.attr("stroke", "none");
        self.buf.push_str("/>\n");
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        self.polyline(path, style, style.stroke_width(), None);
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.open("polygon");
        self.attr_opacity(style.color());
        self.attr_color("fill", style.color());
        self.attr_points(path);
        self.buf.push_str("/>\n");
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.open("circle");
        self.attr_int("cx", center.0 as i64);
        self.attr_int("cy", center.1 as i64);
        self.attr_int("r", radius as i64);
        self.attr_opacity(style.color());
        if fill {
            self.attr_color("fill", style.color());
            self.attr("stroke", "none");
        } else {
            self.attr("fill", "none");
            self.attr_color("stroke", style.color());
        }
        self.attr_int("stroke-width", style.stroke_width() as i64);
        self.buf.push_str("/>\n");
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> DrawResult {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let (x0, y0) = pos;
        let anchor = match style.anchor().h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "middle",
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => "0.76em",
            VPos::Center => "0.5ex",
            VPos::Bottom => "-0.5ex",
        };
        self.open("text");
        self.attr_int("x", x0 as i64);
        self.attr_int("y", y0 as i64);
        self.attr("dy", dy);
        self.attr("text-anchor", anchor);
        self.buf.push_str(" font-family=\"");
        push_escaped(self.buf, style.family().as_str());
        self.buf.push_str("\" font-size=\"");
        let _ = write!(self.buf, "{}", style.size() / 1.24);
        self.buf.push('"');
        self.attr_opacity(color);
        self.attr_color("fill", color);
        match style.style() {
            FontStyle::Normal => {}
            FontStyle::Bold => self.attr("font-weight", "bold"),
            other => self.attr("font-style", other.as_str()),
        }
        let angle = match style.transform() {
            FontTransform::Rotate90 => Some(90),
            FontTransform::Rotate180 => Some(180),
            FontTransform::Rotate270 => Some(270),
            _ => None,
        };
        if let Some(a) = angle {
            let _ = write!(self.buf, " transform=\"rotate({a}, {x0}, {y0})\"");
        }
        self.buf.push_str(">\n");
        push_escaped(self.buf, text);
        self.buf.push_str("\n</text>\n");
        Ok(())
    }
}

impl Drop for SvgCanvas<'_> {
    fn drop(&mut self) {
        let _ = self.present();
    }
}

#[cfg(test)]
mod tests {
    use super::{DashedPolyline, SvgCanvas};
    use plotters::prelude::*;

    /// Text is escaped; outlines are closed polylines of the outline width; the document
    /// is well-formed XML.
    #[test]
    fn escapes_text_and_widens_outlines() {
        let mut buf = String::new();
        {
            let root = SvgCanvas::new(&mut buf, (400, 300), 7).into_drawing_area();
            root.fill(&WHITE).unwrap();
            root.draw(&Rectangle::new([(12, 12), (80, 33)], BLACK))
                .unwrap();
            let font = ("sans-serif", 20).into_font();
            root.draw(&Text::new("a < b & \"c\"", (10, 50), font))
                .unwrap();
            root.present().unwrap();
        }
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

    /// The markup of every element is plotters' own `SVGBackend`'s (the same drawing
    /// into both gives the same document), except the outlines' width.
    #[test]
    fn writes_the_markup_of_plotters_svg_backend() {
        fn draw<DB: DrawingBackend>(root: DrawingArea<DB, plotters::coord::Shift>) {
            root.fill(&WHITE).unwrap();
            let red = RGBColor(200, 10, 255);
            root.draw(&PathElement::new(
                vec![(1, 2), (-3, 40), (500, 7)],
                red.stroke_width(3),
            ))
            .unwrap();
            root.draw(&Circle::new((20, 30), 5, red.filled())).unwrap();
            root.draw(&Circle::new((20, 30), 5, red.mix(0.5).stroke_width(2)))
                .unwrap();
            root.draw(&Polygon::new(vec![(1, 1), (9, 1), (5, 8)], BLUE.filled()))
                .unwrap();
            let font = ("sans-serif", 20).into_font();
            root.draw(&Text::new("x' > 1", (10, 50), font.clone()))
                .unwrap();
            let rot = font.transform(FontTransform::Rotate270).color(&GREEN).pos(
                plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Center,
                    plotters::style::text_anchor::VPos::Top,
                ),
            );
            root.draw(&Text::new("rotated", (30, 60), rot)).unwrap();
            root.present().unwrap();
        }
        let mut ours = String::new();
        draw(SvgCanvas::new(&mut ours, (400, 300), 1).into_drawing_area());
        let mut theirs = String::new();
        draw(SVGBackend::with_string(&mut theirs, (400, 300)).into_drawing_area());
        assert_eq!(ours, theirs);
    }

    /// A dashed polyline is one element with its dash pattern and every point.
    #[test]
    fn dashed_polyline_is_one_element() {
        let mut buf = String::new();
        {
            let root = SvgCanvas::new(&mut buf, (100, 100), 1).into_drawing_area();
            root.draw(&DashedPolyline {
                points: vec![(0, 0), (50, 10), (90, 90)],
                on: 7,
                off: 5,
                style: BLACK.stroke_width(2),
            })
            .unwrap();
        }
        let doc = roxmltree::Document::parse(&buf).unwrap();
        let lines: Vec<_> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .collect();
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].attribute("stroke-dasharray"), Some("7 5"));
        assert_eq!(lines[0].attribute("points"), Some("0,0 50,10 90,90 "));
    }
}
