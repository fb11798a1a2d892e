#pragma once

#include <string>
#include <string_view>

namespace rtplan::metrics {

/// An SVG document rendered to PNG bytes: librsvg draws it onto a cairo image surface of the
/// SVG's own pixel size (its width and height attributes), on an opaque white background, and
/// cairo encodes the PNG. So the bitmap is the SVG, pixel for pixel what a browser shows up
/// to anti-aliasing, with no second drawing code to keep in step. A malformed SVG, a missing
/// size or one above 16384 px per side is a ConfigError.
std::string renderSvgToPng(std::string_view svg);

}  // namespace rtplan::metrics
