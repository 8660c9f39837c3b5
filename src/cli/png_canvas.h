// A small RGB canvas for the charts forage draws (maps, profiles, histories): rectangles, lines
// and text (stb_easy_font), written as PNG (stb_image_write) or, for a file named *.svg, as
// SVG made of the same shapes. Drawing only; no science here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/forage/foraging_map.h"
#include "engine/util/status.h"

namespace forage::cli {

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);
  void Fill(int x, int y, int w, int h, Rgb colour);
  void Line(int x0, int y0, int x1, int y1, Rgb colour);  // 1 px, any direction
  // Text with its top-left corner at (x, y); `scale` multiplies stb_easy_font's 7 px glyphs.
  void Text(int x, int y, const std::string& text, int scale, Rgb colour);
  static int TextWidth(const std::string& text, int scale);
  // SVG when `path` ends in .svg (any case), PNG otherwise.
  // SVG for a .svg path, PNG for .png or a name without an extension; any other extension
  // (.pdf, .jpg) is refused by name rather than given PNG bytes.
  Status Write(const std::string& path) const;
  // The check Write makes, for commands to run before the work that draws the figure.
  static Status CheckFormat(const std::string& flag, const std::string& path);
  Status WritePng(const std::string& path) const;
  Status WriteSvg(const std::string& path) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void Raster(int x, int y, int w, int h, Rgb colour);
  int width_, height_;
  std::vector<uint8_t> pixels_;
  std::string svg_;  // the same shapes as SVG elements, in drawing order
};

}  // namespace forage::cli
