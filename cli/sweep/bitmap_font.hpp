#pragma once
// A 5 x 8 pixel font for the PNG of a sweep's plot: digits, lower-case
// letters and the punctuation plot labels use (upper case is drawn as lower
// case). The SVG carries the real text; this only has to be legible.

#include <string_view>

namespace vermeer::cli::sweep {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 8;  ///< row 6 is the baseline, row 7 the descenders
inline constexpr int kGlyphAdvance = 6;

/// Whether pixel (column, row) of character `c`'s glyph is set; a character
/// the font lacks is drawn as a hollow box.
bool glyph_pixel(char c, int column, int row);

/// Width in font pixels of `text` set in one line.
inline int text_width(std::string_view text) { return static_cast<int>(text.size()) * kGlyphAdvance - 1; }

}  // namespace vermeer::cli::sweep
