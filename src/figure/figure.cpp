#include "figure/figure.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace forage::figure {

const char* const kFontFamily = "DejaVu Sans";

namespace {

// The family as SVG names it: the font the PNG and PDF draw, then what a reader may have.
constexpr const char* kSvgFamily = "DejaVu Sans, Verdana, Helvetica, Arial, sans-serif";
constexpr double kSuperscriptScale = 0.7;
constexpr double kSuperscriptRise = 0.45;  // of the base size

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Context = std::unique_ptr<cairo_t, CairoDeleter>;
using Surface = std::unique_ptr<cairo_surface_t, CairoDeleter>;

void UseFont(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double Advance(cairo_t* cr, const std::string& text, double size, bool bold) {
  if (text.empty()) return 0;
  UseFont(cr, size, bold);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

// A context that only measures (text widths), one per thread.
cairo_t* Measuring() {
  thread_local Surface surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  thread_local Context cr(cairo_create(surface.get()));
  return cr.get();
}

double MarkWidth(cairo_t* cr, const TextMark& t) {
  return Advance(cr, t.text, t.size, t.bold) +
         Advance(cr, t.superscript, t.size * kSuperscriptScale, t.bold);
}

void SetColour(cairo_t* cr, Colour c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void Draw(cairo_t* cr, const Figure& f) {
  SetColour(cr, f.background);
  cairo_paint(cr);
  for (const Mark& mark : f.marks) {
    if (const auto* r = std::get_if<RectMark>(&mark)) {
      // Rectangles tile (map cells, colour bars): without antialiasing no seam shows between.
      cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
      cairo_rectangle(cr, r->x, r->y, r->w, r->h);
      SetColour(cr, r->fill);
      if (r->stroke) {
        cairo_fill_preserve(cr);
        SetColour(cr, *r->stroke);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
      } else {
        cairo_fill(cr);
      }
      cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    } else if (const auto* l = std::get_if<LineMark>(&mark)) {
      if (l->points.size() < 2) continue;
      cairo_move_to(cr, l->points[0].first, l->points[0].second);
      for (size_t i = 1; i < l->points.size(); ++i)
        cairo_line_to(cr, l->points[i].first, l->points[i].second);
      SetColour(cr, l->colour);
      cairo_set_line_width(cr, l->width);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      const double dash[] = {4 * l->width, 3 * l->width};
      cairo_set_dash(cr, dash, l->dashed ? 2 : 0, 0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    } else if (const auto* a = std::get_if<AreaMark>(&mark)) {
      if (a->points.size() < 3) continue;
      cairo_move_to(cr, a->points[0].first, a->points[0].second);
      for (size_t i = 1; i < a->points.size(); ++i)
        cairo_line_to(cr, a->points[i].first, a->points[i].second);
      cairo_close_path(cr);
      cairo_set_source_rgba(cr, a->fill.r / 255.0, a->fill.g / 255.0, a->fill.b / 255.0,
                            a->opacity);
      cairo_fill(cr);
    } else if (const auto* c = std::get_if<CircleMark>(&mark)) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, c->x, c->y, c->r, 0, 2 * M_PI);
      if (c->fill) {
        SetColour(cr, *c->fill);
        if (c->stroke)
          cairo_fill_preserve(cr);
        else
          cairo_fill(cr);
      }
      if (c->stroke) {
        SetColour(cr, *c->stroke);
        cairo_set_line_width(cr, c->stroke_width);
        cairo_stroke(cr);
      }
      cairo_new_path(cr);
    } else if (const auto* t = std::get_if<TextMark>(&mark)) {
      const double width = MarkWidth(cr, *t);
      const double shift = t->anchor == Anchor::kStart    ? 0
                           : t->anchor == Anchor::kMiddle ? width / 2
                                                          : width;
      cairo_save(cr);
      cairo_translate(cr, t->x, t->y);
      cairo_rotate(cr, -t->rotation * M_PI / 180);
      SetColour(cr, t->colour);
      UseFont(cr, t->size, t->bold);
      cairo_move_to(cr, -shift, 0);
      cairo_show_text(cr, t->text.c_str());
      if (!t->superscript.empty()) {
        UseFont(cr, t->size * kSuperscriptScale, t->bold);
        cairo_rel_move_to(cr, 0, -t->size * kSuperscriptRise);
        cairo_show_text(cr, t->superscript.c_str());
      }
      cairo_restore(cr);
    }
  }
}

cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

Result<std::string> Png(const Figure& f, double dpi) {
  const double scale = dpi / 96;
  const int w = static_cast<int>(std::lround(f.width * scale));
  const int h = static_cast<int>(std::lround(f.height * scale));
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    return Status::LimitExceeded("a " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixel image could not be made");
  Context cr(cairo_create(surface.get()));
  cairo_scale(cr.get(), scale, scale);
  Draw(cr.get(), f);
  cairo_surface_flush(surface.get());
  // Cairo keeps a pixel as a native-endian 32-bit xRGB word; PNG wants bytes R, G, B.
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      unsigned char* out = &rgb[(static_cast<size_t>(y) * static_cast<size_t>(w) + x) * 3];
      out[0] = static_cast<unsigned char>(row[x] >> 16);
      out[1] = static_cast<unsigned char>(row[x] >> 8);
      out[2] = static_cast<unsigned char>(row[x]);
    }
  }
  int length = 0;
  unsigned char* png = stbi_write_png_to_mem(rgb.data(), w * 3, w, h, 3, &length);
  if (png == nullptr) return Status::Internal("PNG encoding failed");
  std::string bytes(reinterpret_cast<const char*>(png), static_cast<size_t>(length));
  STBIW_FREE(png);
  return bytes;
}

Result<std::string> Pdf(const Figure& f) {
  std::string bytes;
  constexpr double kPointsPerUnit = 72.0 / 96.0;
  Surface surface(cairo_pdf_surface_create_for_stream(AppendBytes, &bytes, f.width * kPointsPerUnit,
                                                      f.height * kPointsPerUnit));
  // No date: the same figure is the same bytes.
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "forage");
  {
    Context cr(cairo_create(surface.get()));
    cairo_scale(cr.get(), kPointsPerUnit, kPointsPerUnit);
    Draw(cr.get(), f);
    cairo_show_page(cr.get());
  }
  cairo_surface_finish(surface.get());
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    return Status::Internal(std::string("PDF writing failed: ") +
                            cairo_status_to_string(cairo_surface_status(surface.get())));
  return bytes;
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string Hex(Colour c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

}  // namespace

std::vector<std::string> Figure::Texts() const {
  std::vector<std::string> texts;
  for (const Mark& m : marks) {
    if (const auto* t = std::get_if<TextMark>(&m))
      texts.push_back(t->superscript.empty() ? t->text : t->text + "^" + t->superscript);
  }
  return texts;
}

double TextWidth(const std::string& text, double size, bool bold) {
  return Advance(Measuring(), text, size, bold);
}

Result<Format> FormatOf(const std::string& flag, const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0) return Format::kPng;
  std::string ext = name.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "png") return Format::kPng;
  if (ext == "svg") return Format::kSvg;
  if (ext == "pdf") return Format::kPdf;
  return Status::InvalidInput(flag + ": " + path +
                              ": forage draws figures as .png, .svg or .pdf, "
                              "not ." +
                              name.substr(dot + 1));
}

Result<FigureSize> ParseFigureSize(const std::string& size, const std::string& dpi,
                                   const FigureSize& defaults) {
  FigureSize s = defaults;
  if (!size.empty()) {
    const size_t x = size.find_first_of("xX");
    const std::optional<int64_t> w =
        x == std::string::npos ? std::nullopt : ParseInt64(size.substr(0, x));
    const std::optional<int64_t> h =
        x == std::string::npos ? std::nullopt : ParseInt64(size.substr(x + 1));
    if (!w || !h || *w < 200 || *h < 150 || *w > 10000 || *h > 10000) {
      return Status::InvalidInput("--size: '" + size +
                                  "' is not a figure size (WxH in pixels at 96 dpi, such as "
                                  "1200x800; width 200 to 10000, height 150 to 10000)");
    }
    s.width = static_cast<double>(*w);
    s.height = static_cast<double>(*h);
  }
  if (!dpi.empty()) {
    const std::optional<int64_t> d = ParseInt64(dpi);
    if (!d || *d < 24 || *d > 1200)
      return Status::InvalidInput("--dpi: '" + dpi +
                                  "' is not a resolution (24 to 1200 dots per inch)");
    s.dpi = static_cast<double>(*d);
  }
  const double pixels = (s.width * s.dpi / 96) * (s.height * s.dpi / 96);
  if (pixels > 1e8) {
    return Status::InvalidInput("--size " + Number(s.width) + "x" + Number(s.height) +
                                " at --dpi " + Number(s.dpi) + " is " + Number(pixels / 1e6) +
                                " million pixels; at most 100 million");
  }
  return s;
}

std::string SvgDocument(const Figure& f) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"" +
      Number(f.width) + "\" height=\"" + Number(f.height) + "\" viewBox=\"0 0 " + Number(f.width) +
      " " + Number(f.height) + "\" font-family=\"" + kSvgFamily + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"" + Hex(f.background) + "\"/>\n";
  for (const Mark& mark : f.marks) {
    if (const auto* r = std::get_if<RectMark>(&mark)) {
      out += "<rect x=\"" + Number(r->x) + "\" y=\"" + Number(r->y) + "\" width=\"" + Number(r->w) +
             "\" height=\"" + Number(r->h) + "\" fill=\"" + Hex(r->fill) +
             "\" shape-rendering=\"crispEdges\"" +
             (r->stroke ? " stroke=\"" + Hex(*r->stroke) + "\"" : std::string()) + "/>\n";
    } else if (const auto* l = std::get_if<LineMark>(&mark)) {
      if (l->points.size() < 2) continue;
      out += "<polyline fill=\"none\" stroke=\"" + Hex(l->colour) + "\" stroke-width=\"" +
             Number(l->width) + "\" stroke-linejoin=\"round\"" +
             (l->dashed ? " stroke-dasharray=\"" + Number(4 * l->width) + " " +
                              Number(3 * l->width) + "\""
                        : std::string()) +
             " points=\"";
      for (size_t i = 0; i < l->points.size(); ++i)
        out += (i ? " " : "") + Number(l->points[i].first) + "," + Number(l->points[i].second);
      out += "\"/>\n";
    } else if (const auto* a = std::get_if<AreaMark>(&mark)) {
      if (a->points.size() < 3) continue;
      out += "<polygon fill=\"" + Hex(a->fill) + "\" fill-opacity=\"" + Number(a->opacity) +
             "\" points=\"";
      for (size_t i = 0; i < a->points.size(); ++i)
        out += (i ? " " : "") + Number(a->points[i].first) + "," + Number(a->points[i].second);
      out += "\"/>\n";
    } else if (const auto* c = std::get_if<CircleMark>(&mark)) {
      out += "<circle cx=\"" + Number(c->x) + "\" cy=\"" + Number(c->y) + "\" r=\"" + Number(c->r) +
             "\" fill=\"" + (c->fill ? Hex(*c->fill) : std::string("none")) + "\"" +
             (c->stroke ? " stroke=\"" + Hex(*c->stroke) + "\" stroke-width=\"" +
                              Number(c->stroke_width) + "\""
                        : std::string()) +
             "/>\n";
    } else if (const auto* t = std::get_if<TextMark>(&mark)) {
      const char* anchor = t->anchor == Anchor::kStart    ? "start"
                           : t->anchor == Anchor::kMiddle ? "middle"
                                                          : "end";
      out += "<text x=\"" + Number(t->x) + "\" y=\"" + Number(t->y) + "\" font-size=\"" +
             Number(t->size) + "\" text-anchor=\"" + anchor + "\" fill=\"" + Hex(t->colour) + "\"" +
             (t->bold ? " font-weight=\"bold\"" : "") +
             (t->rotation != 0 ? " transform=\"rotate(" + Number(-t->rotation) + " " +
                                     Number(t->x) + " " + Number(t->y) + ")\""
                               : std::string()) +
             ">" + XmlEscaped(t->text);
      if (!t->superscript.empty()) {
        out += "<tspan dy=\"" + Number(-t->size * kSuperscriptRise) + "\" font-size=\"" +
               Number(t->size * kSuperscriptScale) + "\">" + XmlEscaped(t->superscript) +
               "</tspan>";
      }
      out += "</text>\n";
    }
  }
  return out + "</svg>\n";
}

Result<std::string> Render(const Figure& figure, Format format, double dpi) {
  switch (format) {
    case Format::kPng:
      return Png(figure, dpi);
    case Format::kSvg:
      return SvgDocument(figure);
    case Format::kPdf:
      return Pdf(figure);
  }
  return Status::Internal("unknown figure format");
}

}  // namespace forage::figure
