//! The pictures' colours: the Okabe-Ito palette (Okabe and Ito, "Color
//! Universal Design", 2008), told apart with every common form of colour
//! blindness. One place for each role: the SVG drawings, the plots and the
//! replay use these.

use plotters::style::RGBColor;

/// Blue (0, 114, 178): the tracker P, measured values.
pub(crate) const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Vermillion (213, 94, 0): the target Q, upper bounds, paths.
pub(crate) const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Orange (230, 159, 0): the reports Q~ and their error disks, phase ends.
pub(crate) const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Bluish green (0, 158, 115): lower bounds.
pub(crate) const GREEN: RGBColor = RGBColor(0, 158, 115);
/// Sky blue (86, 180, 233): the visibility graph.
pub(crate) const SKY: RGBColor = RGBColor(86, 180, 233);
/// Reddish purple (204, 121, 167): a third path.
pub(crate) const PURPLE: RGBColor = RGBColor(204, 121, 167);

/// `#rrggbb` of a colour, for CSS.
pub(crate) fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}
