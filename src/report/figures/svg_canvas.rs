//! The figures' SVG drawing backend: plotters' `SVGBackend` writing into a string, with
//! rectangle outlines drawn a given width (plotters writes them without a stroke width,
//! one canvas unit, too thin on the figures' fine canvas). Text is escaped by plotters.

use plotters::prelude::SVGBackend;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

type DrawResult = Result<(), DrawingErrorKind<std::io::Error>>;

/// An SVG document of `size` canvas units drawn into a string.
pub(crate) struct SvgCanvas<'a> {
    inner: SVGBackend<'a>,
    outline_width: u32,
}

impl<'a> SvgCanvas<'a> {
    /// A document of `size` canvas units, rectangle outlines `outline_width` wide.
    pub(crate) fn new(buf: &'a mut String, size: (u32, u32), outline_width: u32) -> Self {
        SvgCanvas {
            inner: SVGBackend::with_string(buf, size),
            outline_width,
        }
    }
}

/// A stroke of one colour and width.
struct Stroke {
    color: BackendColor,
    width: u32,
}

impl BackendStyle for Stroke {
    fn color(&self) -> BackendColor {
        self.color
    }
    fn stroke_width(&self) -> u32 {
        self.width
    }
}

impl DrawingBackend for SvgCanvas<'_> {
    type ErrorType = std::io::Error;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> DrawResult {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> DrawResult {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> DrawResult {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> DrawResult {
        self.inner.draw_line(from, to, style)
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
            return self.inner.draw_rect(upper_left, bottom_right, style, true);
        }
        let ((x0, y0), (x1, y1)) = (upper_left, bottom_right);
        let stroke = Stroke {
            color: style.color(),
            width: self.outline_width,
        };
        let corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0), (x1, y0)];
        self.inner.draw_path(corners, &stroke)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        self.inner.draw_path(path, style)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        self.inner.fill_polygon(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        self.inner.estimate_text_size(text, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> DrawResult {
        self.inner.draw_text(text, style, pos)
    }
}

#[cfg(test)]
mod tests {
    use super::SvgCanvas;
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
}
