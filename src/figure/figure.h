// A figure as plain data: marks (rectangles, lines, circles, text) in figure units, which are
// CSS pixels (1/96 inch) with y growing downwards, drawn in order. One figure is written as PNG
// (at any dpi), SVG (text stays text, in a proportional font) or PDF, all three from the same
// marks; the plots (maps, profiles, histories, censuses) only build marks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "engine/util/status.h"

namespace forage::figure {

struct Colour {
  uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Colour, Colour) = default;
};

enum class Anchor { kStart, kMiddle, kEnd };

struct RectMark {
  double x = 0, y = 0, w = 0, h = 0;
  Colour fill;
  std::optional<Colour> stroke = std::nullopt;
};

struct LineMark {
  std::vector<std::pair<double, double>> points;
  Colour colour;
  double width = 1;
  bool dashed = false;
};

struct CircleMark {
  double x = 0, y = 0, r = 0;
  std::optional<Colour> fill = std::nullopt;
  std::optional<Colour> stroke = std::nullopt;
  double stroke_width = 1;
};

// A filled polygon, drawn with `opacity` (a band between two lines).
struct AreaMark {
  std::vector<std::pair<double, double>> points;
  Colour fill;
  double opacity = 1;
};

// Text with its baseline at y; `superscript` follows it raised and smaller (10 with 6: 10^6).
struct TextMark {
  double x = 0, y = 0;
  std::string text;
  double size = 12;  // font size, in figure units
  Anchor anchor = Anchor::kStart;
  Colour colour;
  bool bold = false;
  double rotation = 0;  // degrees, counter-clockwise about (x, y)
  std::string superscript = "";
};

using Mark = std::variant<RectMark, LineMark, CircleMark, AreaMark, TextMark>;

struct Figure {
  double width = 800, height = 480;
  Colour background{255, 255, 255};
  std::vector<Mark> marks;

  template <typename M>
  void Add(M mark) {
    marks.emplace_back(std::in_place_type<M>, std::move(mark));
  }
  // Every text mark's text (with its superscript as "^k"), in drawing order: what a test
  // reads of a figure.
  std::vector<std::string> Texts() const;
};

// The width of `text` at `size` in the figure's font, for laying marks out.
double TextWidth(const std::string& text, double size, bool bold = false);
// The family every format names and draws text in.
extern const char* const kFontFamily;

enum class Format { kPng, kSvg, kPdf };
// The format a file name asks for: .png (or no extension), .svg or .pdf, in any case; any
// other extension is refused naming `flag` and the file, rather than given other bytes.
Result<Format> FormatOf(const std::string& flag, const std::string& path);

// Size and resolution, as `--size WxH` and `--dpi N` give them.
struct FigureSize {
  double width = 800, height = 480;  // figure units (CSS pixels)
  double dpi = 96;                   // PNG pixels per inch: 96 draws one pixel per unit
};
// Empty texts keep `defaults`.
Result<FigureSize> ParseFigureSize(const std::string& size, const std::string& dpi,
                                   const FigureSize& defaults = {});

// The figure's bytes in `format`; the same figure gives the same bytes every time (a PDF's
// metadata carries no date).
Result<std::string> Render(const Figure& figure, Format format, double dpi = 96);
std::string SvgDocument(const Figure& figure);

}  // namespace forage::figure
