//! The figures' SVG drawing backend: the same bytes as plotters' `SVGBackend` writing into
//! a string (elements, attributes and their order, number formats), written directly
//! instead of through `format!` and a character-by-character escape of every attribute
//! (the numbers of the polylines were most of a figure's time). Only text and font names
//! are escaped, as there; numbers and colours need no escaping.

use plotters_backend::{
    text_anchor::{HPos, VPos},
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontStyle, FontTransform,
};
use std::fmt::Write as _;

type DrawResult = Result<(), DrawingErrorKind<std::io::Error>>;

/// An SVG document of `size` canvas units drawn into a string (`SVGBackend::with_string`).
pub(crate) struct SvgCanvas<'a> {
    buf: &'a mut String,
    size: (u32, u32),
    /// Tags opened and not yet closed (only the root here).
    open: Vec<&'static str>,
    saved: bool,
    /// The stroke width of rectangle outlines (plotters writes none: one canvas unit).
    outline_width: Option<u32>,
    /// Reused buffer of [`SvgCanvas::attr_points`].
    scratch: Vec<u8>,
}

impl<'a> SvgCanvas<'a> {
    /// The document's root element opened, as `SVGBackend::with_string` writes it.
    #[cfg(test)]
    pub(crate) fn with_string(buf: &'a mut String, size: (u32, u32)) -> Self {
        Self::for_figure(buf, size, size, None)
    }

    /// A document of `size` canvas units shown at `shown` (the root's width and height;
    /// its viewBox is the canvas), rectangle outlines `outline_width` wide when given;
    /// otherwise the bytes of `SVGBackend::with_string`.
    pub(crate) fn for_figure(
        buf: &'a mut String,
        size: (u32, u32),
        shown: (u32, u32),
        outline_width: Option<u32>,
    ) -> Self {
        buf.push_str("<svg width=\"");
        push_u32(buf, shown.0);
        buf.push_str("\" height=\"");
        push_u32(buf, shown.1);
        buf.push_str("\" viewBox=\"0 0 ");
        push_u32(buf, size.0);
        buf.push(' ');
        push_u32(buf, size.1);
        buf.push_str("\" xmlns=\"http://www.w3.org/2000/svg\">\n");
        SvgCanvas {
            buf,
            size,
            open: vec!["svg"],
            saved: false,
            outline_width,
            scratch: Vec::new(),
        }
    }

    /// `<tag` and ` opacity=".." ` etc. are written by the callers; this ends the element.
    fn end_empty(&mut self) {
        self.buf.push_str("/>\n");
    }

    /// ` name="` value `"` for a value that needs no escaping.
    fn attr(&mut self, name: &str, value: &str) {
        self.buf.push(' ');
        self.buf.push_str(name);
        self.buf.push_str("=\"");
        self.buf.push_str(value);
        self.buf.push('"');
    }

    fn attr_i32(&mut self, name: &str, v: i32) {
        self.buf.push(' ');
        self.buf.push_str(name);
        self.buf.push_str("=\"");
        push_i32(self.buf, v);
        self.buf.push('"');
    }

    fn attr_u32(&mut self, name: &str, v: u32) {
        self.buf.push(' ');
        self.buf.push_str(name);
        self.buf.push_str("=\"");
        push_u32(self.buf, v);
        self.buf.push('"');
    }

    /// ` opacity="α"` as plotters formats it (`{}` of the f64 alpha).
    fn attr_opacity(&mut self, c: BackendColor) {
        self.buf.push_str(" opacity=\"");
        if c.alpha == 1.0 {
            self.buf.push('1');
        } else {
            let _ = write!(self.buf, "{}", c.alpha);
        }
        self.buf.push('"');
    }

    /// ` name="#RRGGBB"` (upper-case hex).
    fn attr_color(&mut self, name: &str, c: BackendColor) {
        self.buf.push(' ');
        self.buf.push_str(name);
        self.buf.push_str("=\"");
        push_color(self.buf, c);
        self.buf.push('"');
    }

    /// A filled shape's ` fill="#.." stroke="none"`, or an outline's ` fill="none"`, its
    /// ` stroke-width` if given, and ` stroke="#.."`, in plotters' attribute order.
    fn attr_paint(&mut self, fill: bool, c: BackendColor, outline_width: Option<u32>) {
        if fill {
            self.attr_color("fill", c);
            self.attr("stroke", "none");
        } else {
            self.attr("fill", "none");
            if let Some(w) = outline_width {
                self.attr_u32("stroke-width", w);
            }
            self.attr_color("stroke", c);
        }
    }

    /// ` points="x,y x,y "`.
    fn attr_points<I: IntoIterator<Item = BackendCoord>>(&mut self, path: I) {
        self.buf.push_str(" points=\"");
        // the pairs formatted as bytes into one scratch buffer, checked as text and
        // pushed at once (the points are most of a figure's bytes)
        let mut out = std::mem::take(&mut self.scratch);
        out.clear();
        let mut d = [0u8; 24];
        for (x, y) in path {
            let mut i = d.len() - 1;
            d[i] = b' ';
            i = digits_before(&mut d, i, y);
            i -= 1;
            d[i] = b',';
            i = digits_before(&mut d, i, x);
            out.extend_from_slice(&d[i..]);
        }
        push_ascii(self.buf, &out);
        self.scratch = out;
        self.buf.push('"');
    }
}

/// "00" to "99": two digits at a time.
const DIGIT_PAIRS: [u8; 200] = {
    let mut t = [0u8; 200];
    let mut k = 0;
    while k < 100 {
        t[2 * k] = b'0' + (k / 10) as u8;
        t[2 * k + 1] = b'0' + (k % 10) as u8;
        k += 1;
    }
    t
};

/// Writes `v` in decimal (a leading '-' when negative, as `{}` writes it) into `d` so
/// that it ends just before index `end`; returns the index of its first byte. `d` must
/// have room for 11 bytes before `end`.
fn digits_before(d: &mut [u8], end: usize, v: i32) -> usize {
    let mut u = v.unsigned_abs();
    let mut i = end;
    while u >= 100 {
        let r = 2 * (u % 100) as usize;
        u /= 100;
        i -= 2;
        d[i..i + 2].copy_from_slice(&DIGIT_PAIRS[r..r + 2]);
    }
    if u >= 10 {
        let r = 2 * u as usize;
        i -= 2;
        d[i..i + 2].copy_from_slice(&DIGIT_PAIRS[r..r + 2]);
    } else {
        i -= 1;
        d[i] = b'0' + u as u8;
    }
    if v < 0 {
        i -= 1;
        d[i] = b'-';
    }
    i
}

/// Push ASCII bytes (digits and separators written here) onto the string.
fn push_ascii(buf: &mut String, bytes: &[u8]) {
    // always ASCII: the empty fallback is never taken
    buf.push_str(std::str::from_utf8(bytes).unwrap_or_default());
}

/// `v` in decimal, as `{}` writes it.
fn push_u32(buf: &mut String, mut v: u32) {
    let mut d = [0u8; 10];
    let mut i = d.len();
    loop {
        i -= 1;
        d[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    push_ascii(buf, &d[i..]);
}

/// `v` in decimal with a leading '-' when negative, as `{}` writes it.
fn push_i32(buf: &mut String, v: i32) {
    let mut d = [0u8; 11];
    let i = digits_before(&mut d, 11, v);
    push_ascii(buf, &d[i..]);
}

fn push_color(buf: &mut String, c: BackendColor) {
    const HEX: &[u8; 16] = b"0123456789ABCDEF";
    let (r, g, b) = c.rgb;
    buf.push('#');
    for v in [r, g, b] {
        buf.push(HEX[(v >> 4) as usize] as char);
        buf.push(HEX[(v & 15) as usize] as char);
    }
}

/// `value` with the five XML specials escaped, as plotters' `escape_and_push`.
fn push_escaped(buf: &mut String, value: &str) {
    let mut rest = value;
    while let Some(i) = rest.find(['<', '>', '&', '"', '\'']) {
        buf.push_str(&rest[..i]);
        buf.push_str(match rest.as_bytes()[i] {
            b'<' => "&lt;",
            b'>' => "&gt;",
            b'&' => "&amp;",
            b'"' => "&quot;",
            _ => "&apos;",
        });
        rest = &rest[i + 1..];
    }
    buf.push_str(rest);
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
        if !self.saved {
            while let Some(tag) = self.open.pop() {
                self.buf.push_str("</");
                self.buf.push_str(tag);
                self.buf.push_str(">\n");
            }
            self.saved = true;
        }
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> DrawResult {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<rect");
        self.attr_i32("x", point.0);
        self.attr_i32("y", point.1);
        self.attr("width", "1");
        self.attr("height", "1");
        self.attr("stroke", "none");
        self.attr_opacity(color);
        self.attr_color("fill", color);
        self.end_empty();
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<line");
        self.attr_opacity(c);
        self.attr_color("stroke", c);
        self.attr_u32("stroke-width", style.stroke_width());
        self.attr_i32("x1", from.0);
        self.attr_i32("y1", from.1);
        self.attr_i32("x2", to.0);
        self.attr_i32("y2", to.1);
        self.end_empty();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<rect");
        self.attr_i32("x", upper_left.0);
        self.attr_i32("y", upper_left.1);
        self.attr_i32("width", bottom_right.0 - upper_left.0);
        self.attr_i32("height", bottom_right.1 - upper_left.1);
        self.attr_opacity(c);
        self.attr_paint(fill, c, self.outline_width);
        self.end_empty();
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<polyline");
        self.attr("fill", "none");
        self.attr_opacity(c);
        self.attr_color("stroke", c);
        self.attr_u32("stroke-width", style.stroke_width());
        self.attr_points(path);
        self.end_empty();
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<polygon");
        self.attr_opacity(c);
        self.attr_color("fill", c);
        self.attr_points(path);
        self.end_empty();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
            return Ok(());
        }
        self.buf.push_str("<circle");
        self.attr_i32("cx", center.0);
        self.attr_i32("cy", center.1);
        self.attr_u32("r", radius);
        self.attr_opacity(c);
        self.attr_paint(fill, c, None);
        self.attr_u32("stroke-width", style.stroke_width());
        self.end_empty();
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> DrawResult {
        let c = style.color();
        if c.alpha == 0.0 {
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
        self.buf.push_str("<text");
        self.attr_i32("x", x0);
        self.attr_i32("y", y0);
        self.attr("dy", dy);
        self.attr("text-anchor", anchor);
        self.buf.push_str(" font-family=\"");
        push_escaped(self.buf, style.family().as_str());
        self.buf.push('"');
        self.buf.push_str(" font-size=\"");
        let _ = write!(self.buf, "{}", style.size() / 1.24);
        self.buf.push('"');
        self.attr_opacity(c);
        self.attr_color("fill", c);
        match style.style() {
            FontStyle::Normal => {}
            FontStyle::Bold => self.attr("font-weight", "bold"),
            other => self.attr("font-style", other.as_str()),
        }
        let rot = match style.transform() {
            FontTransform::Rotate90 => Some(90),
            FontTransform::Rotate180 => Some(180),
            FontTransform::Rotate270 => Some(270),
            _ => None,
        };
        if let Some(deg) = rot {
            self.buf.push_str(" transform=\"rotate(");
            push_i32(self.buf, deg);
            self.buf.push_str(", ");
            push_i32(self.buf, x0);
            self.buf.push_str(", ");
            push_i32(self.buf, y0);
            self.buf.push_str(")\"");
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
    use super::SvgCanvas;
    use plotters::coord::Shift;
    use plotters::prelude::*;
    use plotters::style::text_anchor::{HPos as H, Pos, VPos as V};

    /// Every element kind the figures draw (and the rest of the backend's calls: pixels,
    /// filled and outlined circles and rectangles, polygons, alpha below 1, text in every
    /// anchor, rotation, weight, with XML specials and a negative coordinate), on one
    /// drawing area of either backend.
    fn scene<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>) {
        root.fill(&WHITE).unwrap();
        let c = RGBColor(0, 114, 178);
        root.draw(&Circle::new((50, 60), 7, c.filled())).unwrap();
        root.draw(&Circle::new((-5, 60), 9, c.stroke_width(3)))
            .unwrap();
        root.draw(&Rectangle::new([(10, 10), (90, 40)], c.mix(0.4).filled()))
            .unwrap();
        root.draw(&Rectangle::new([(12, 12), (80, 33)], BLACK))
            .unwrap();
        root.draw(&Polygon::new(
            vec![(1, 2), (30, -4), (17, 25)],
            RED.mix(0.25),
        ))
        .unwrap();
        root.draw(&PathElement::new(
            vec![(0, 0), (-12, 345), (678, 9), (1_000_000, -2_147_483_647)],
            ShapeStyle::from(&c).stroke_width(20),
        ))
        .unwrap();
        root.draw_pixel((3, 4), &RGBColor(255, 1, 16)).unwrap();
        let mut i = 0;
        for h in [H::Left, H::Center, H::Right] {
            for v in [V::Top, V::Center, V::Bottom] {
                for t in [
                    FontTransform::None,
                    FontTransform::Rotate90,
                    FontTransform::Rotate180,
                    FontTransform::Rotate270,
                ] {
                    let st = ("DejaVu Sans", 140 + i)
                        .into_font()
                        .style(if i % 3 == 0 {
                            FontStyle::Bold
                        } else if i % 3 == 1 {
                            FontStyle::Italic
                        } else {
                            FontStyle::Normal
                        })
                        .transform(t)
                        .color(&c.mix(if i % 2 == 0 { 1.0 } else { 0.6 }))
                        .pos(Pos::new(h, v));
                    root.draw(&Text::new(
                        format!("a<b & \"c\" 'd' > ±{i}"),
                        (10 * i, -3 * i),
                        st,
                    ))
                    .unwrap();
                    i += 1;
                }
            }
        }
        let mut ch = ChartBuilder::on(root)
            .caption("caption", ("sans-serif", 160))
            .margin(120)
            .x_label_area_size(440)
            .y_label_area_size(700)
            .build_cartesian_2d(0.0..10.0, -1.0..1.0)
            .unwrap();
        ch.configure_mesh()
            .x_desc("time, s")
            .y_desc("y")
            .draw()
            .unwrap();
        ch.draw_series(LineSeries::new(
            (0..200).map(|k| (k as f64 / 20.0, (k as f64 / 7.0).sin())),
            c.stroke_width(20),
        ))
        .unwrap();
        ch.draw_series(DashedLineSeries::new(
            vec![(0.0, 0.5), (10.0, -0.5)],
            70,
            50,
            BLACK.stroke_width(10),
        ))
        .unwrap();
        root.present().unwrap();
    }

    /// Integers as `{}` writes them, at the ends of the ranges and across digit counts.
    #[test]
    fn integers_are_written_as_display_writes_them() {
        let mut v: Vec<i32> = vec![
            0,
            1,
            -1,
            9,
            10,
            -10,
            99,
            100,
            i32::MAX,
            i32::MIN,
            i32::MIN + 1,
        ];
        let mut x: i64 = 1;
        while x < i32::MAX as i64 {
            for d in [-1, 0, 1] {
                for s in [1, -1] {
                    v.push(((x + d) * s).clamp(i32::MIN as i64, i32::MAX as i64) as i32);
                }
            }
            x *= 10;
        }
        for &a in &v {
            let mut s = String::new();
            super::push_i32(&mut s, a);
            assert_eq!(s, a.to_string());
            if a >= 0 {
                let mut s = String::new();
                super::push_u32(&mut s, a as u32);
                assert_eq!(s, a.to_string());
            }
        }
        let mut s = String::new();
        super::push_u32(&mut s, u32::MAX);
        assert_eq!(s, u32::MAX.to_string());
        let mut buf = String::new();
        let mut c = SvgCanvas::with_string(&mut buf, (10, 10));
        c.attr_points(v.iter().zip(v.iter().rev()).map(|(&a, &b)| (a, b)));
        drop(c);
        let want: String = v
            .iter()
            .zip(v.iter().rev())
            .map(|(a, b)| format!("{a},{b} "))
            .collect();
        assert!(buf.contains(&format!(" points=\"{want}\"")), "{buf}");
    }

    /// The same bytes as plotters' SVG backend, element for element.
    #[test]
    fn writes_what_plotters_svg_backend_writes() {
        let size = (9600, 4700);
        let mut theirs = String::new();
        scene(&SVGBackend::with_string(&mut theirs, size).into_drawing_area());
        let mut ours = String::new();
        scene(&SvgCanvas::with_string(&mut ours, size).into_drawing_area());
        assert!(theirs.len() > 5000 && theirs.contains("rotate(270"));
        for (a, b) in theirs.lines().zip(ours.lines()) {
            assert_eq!(a, b);
        }
        assert_eq!(theirs, ours);
    }
}
