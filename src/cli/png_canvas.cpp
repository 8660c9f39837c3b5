#include "cli/png_canvas.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO_UNUSED
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include "cli/output_file.h"

namespace forage::cli {

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height * 3) {
  Fill(0, 0, width, height, background);
}

namespace {

std::string Hex(Rgb c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

std::string XmlText(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '&')
      out += "&amp;";
    else if (ch == '"')
      out += "&quot;";
    else if (static_cast<unsigned char>(ch) >= 0x20)
      out += ch;
  }
  return out;
}

}  // namespace

void Canvas::Fill(int x, int y, int w, int h, Rgb c) {
  svg_ += "<rect x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" +
          std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" fill=\"" + Hex(c) + "\"/>\n";
  Raster(x, y, w, h, c);
}

void Canvas::Raster(int x, int y, int w, int h, Rgb c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + w), y1 = std::min(height_, y + h);
  for (int yy = y0; yy < y1; ++yy) {
    for (int xx = x0; xx < x1; ++xx) {
      uint8_t* p = &pixels_[(static_cast<size_t>(yy) * width_ + xx) * 3];
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
  }
}

void Canvas::Line(int x0, int y0, int x1, int y1, Rgb c) {
  svg_ += "<line x1=\"" + std::to_string(x0) + ".5\" y1=\"" + std::to_string(y0) + ".5\" x2=\"" +
          std::to_string(x1) + ".5\" y2=\"" + std::to_string(y1) + ".5\" stroke=\"" + Hex(c) +
          "\"/>\n";
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  for (int i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? 0 : static_cast<double>(i) / steps;
    Raster(static_cast<int>(std::lround(x0 + t * (x1 - x0))),
           static_cast<int>(std::lround(y0 + t * (y1 - y0))), 1, 1, c);
  }
}

void Canvas::Text(int x, int y, const std::string& text, int scale, Rgb c) {
  // stb_easy_font's glyphs are about 6 px wide and 7 px high above the baseline.
  svg_ += "<text x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y + 7 * scale) +
          "\" font-family=\"monospace\" font-size=\"" + std::to_string(9 * scale) + "\" fill=\"" +
          Hex(c) + "\">" + XmlText(text) + "</text>\n";
  // stb_easy_font emits quads of 4 vertices, 16 bytes each: x, y (floats), z, colour.
  static char buffer[200000];
  std::string copy = text;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
  const float* v = reinterpret_cast<const float*>(buffer);
  for (int q = 0; q < quads; ++q) {
    const float* quad = v + q * 16;
    const float qx0 = quad[0], qy0 = quad[1], qx1 = quad[8], qy1 = quad[9];
    const auto s = static_cast<float>(scale);
    Raster(x + static_cast<int>(qx0 * s), y + static_cast<int>(qy0 * s),
           std::max(1, static_cast<int>((qx1 - qx0) * s)),
           std::max(1, static_cast<int>((qy1 - qy0) * s)), c);
  }
}

int Canvas::TextWidth(const std::string& text, int scale) {
  std::string copy = text;
  return stb_easy_font_width(copy.data()) * scale;
}

namespace {

// The extension of the file name, lower case, without the dot ("" when there is none).
std::string ExtensionOf(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return "";
  std::string ext = name.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

}  // namespace

Status Canvas::CheckFormat(const std::string& flag, const std::string& path) {
  const std::string ext = ExtensionOf(path);
  if (ext.empty() || ext == "png" || ext == "svg") return Status::Ok();
  return Status::InvalidInput(flag + ": " + path + ": figures are written as PNG (.png) or SVG " +
                              "(.svg), not ." + ext + "; name the file with one of those");
}

Status Canvas::Write(const std::string& path) const {
  if (Status s = CheckFormat("figure", path); !s.ok()) return s;
  std::string lower = path;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool svg = lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".svg") == 0;
  return svg ? WriteSvg(path) : WritePng(path);
}

Status Canvas::WriteSvg(const std::string& path) const {
  const std::string document =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"" +
      std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " +
      std::to_string(width_) + " " + std::to_string(height_) +
      "\" shape-rendering=\"crispEdges\">\n" + svg_ + "</svg>\n";
  return WriteOutputFile(path, document);
}

Status Canvas::WritePng(const std::string& path) const {
  int length = 0;
  unsigned char* png =
      stbi_write_png_to_mem(pixels_.data(), width_ * 3, width_, height_, 3, &length);
  if (png == nullptr) return Status::Internal(path + ": PNG encoding failed");
  Status s = WriteOutputFile(
      path, std::string_view(reinterpret_cast<const char*>(png), static_cast<size_t>(length)));
  STBIW_FREE(png);
  return s;
}

}  // namespace forage::cli
