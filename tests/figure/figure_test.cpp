// A figure's three formats from the same marks: SVG keeps text as text, PNG follows --size and
// --dpi, PDF carries no date; each is the same bytes every time, also from several threads.
#include "figure/figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace forage::figure {
namespace {

Figure Sample() {
  Figure f;
  f.width = 400;
  f.height = 300;
  f.Add(RectMark{10, 10, 100, 50, Colour{200, 60, 50}});
  f.Add(LineMark{{{0, 0}, {100, 100}, {200, 50}}, Colour{0, 0, 200}, 2, true});
  f.Add(CircleMark{50, 50, 5, Colour{255, 255, 255}, Colour{0, 0, 0}, 1});
  f.Add(TextMark{20, 280, "fitness <log> & \"more\"", 12, Anchor::kStart, Colour{}, true, 0, ""});
  f.Add(TextMark{380, 280, "10", 11, Anchor::kEnd, Colour{}, false, 90, "6"});
  return f;
}

uint32_t BigEndian(const std::string& s, size_t at) {
  return (uint32_t{static_cast<uint8_t>(s[at])} << 24) |
         (uint32_t{static_cast<uint8_t>(s[at + 1])} << 16) |
         (uint32_t{static_cast<uint8_t>(s[at + 2])} << 8) |
         uint32_t{static_cast<uint8_t>(s[at + 3])};
}

TEST(Figure, SvgKeepsTextAsTextInAProportionalFont) {
  const std::string svg = SvgDocument(Sample());
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans,"), std::string::npos);
  EXPECT_NE(svg.find(">fitness &lt;log&gt; &amp; &quot;more&quot;</text>"), std::string::npos)
      << svg;
  EXPECT_NE(svg.find(">10<tspan"), std::string::npos);
  EXPECT_NE(svg.find(">6</tspan>"), std::string::npos);
  EXPECT_NE(svg.find("text-anchor=\"end\""), std::string::npos);
  EXPECT_NE(svg.find("transform=\"rotate(-90 380 280)\""), std::string::npos);
  EXPECT_NE(svg.find("width=\"400\" height=\"300\""), std::string::npos);
  EXPECT_EQ(Sample().Texts(), (std::vector<std::string>{"fitness <log> & \"more\"", "10^6"}));
}

TEST(Figure, PngFollowsTheDpi) {
  for (double dpi : {96.0, 300.0}) {
    Result<std::string> png = Render(Sample(), Format::kPng, dpi);
    ASSERT_TRUE(png.ok());
    ASSERT_EQ(png->substr(1, 3), "PNG");
    EXPECT_EQ(BigEndian(*png, 16), static_cast<uint32_t>(std::lround(400 * dpi / 96)));
    EXPECT_EQ(BigEndian(*png, 20), static_cast<uint32_t>(std::lround(300 * dpi / 96)));
  }
}

TEST(Figure, PdfIsAPdfWithNoDate) {
  Result<std::string> pdf = Render(Sample(), Format::kPdf);
  ASSERT_TRUE(pdf.ok());
  EXPECT_EQ(pdf->rfind("%PDF-", 0), 0u);
  EXPECT_EQ(pdf->find("CreationDate"), std::string::npos);
  EXPECT_NE(pdf->find("DejaVuSans"), std::string::npos);  // the font is embedded
  // 400 x 300 figure units are 300 x 225 points.
  EXPECT_NE(pdf->find("/MediaBox [ 0 0 300 225 ]"), std::string::npos);
}

TEST(Figure, SameMarksSameBytesAlsoOnSeveralThreads) {
  for (Format format : {Format::kPng, Format::kSvg, Format::kPdf}) {
    const std::string once = *Render(Sample(), format, 150);
    std::vector<std::string> from_threads(4);
    std::vector<std::thread> threads;
    for (size_t i = 0; i < from_threads.size(); ++i)
      threads.emplace_back([&, i] { from_threads[i] = *Render(Sample(), format, 150); });
    for (std::thread& t : threads) t.join();
    for (const std::string& bytes : from_threads) EXPECT_EQ(bytes, once);
  }
}

TEST(Figure, FormatComesFromTheExtensionOrIsRefusedByName) {
  EXPECT_EQ(*FormatOf("--plot", "a/b.PNG"), Format::kPng);
  EXPECT_EQ(*FormatOf("--plot", "fig"), Format::kPng);
  EXPECT_EQ(*FormatOf("--plot", "dir.v2/fig"), Format::kPng);
  EXPECT_EQ(*FormatOf("--plot", "x.svg"), Format::kSvg);
  EXPECT_EQ(*FormatOf("--plot", "x.Pdf"), Format::kPdf);
  Result<Format> jpg = FormatOf("--plot", "out.jpg");
  ASSERT_FALSE(jpg.ok());
  EXPECT_EQ(jpg.status().message(),
            "--plot: out.jpg: forage draws figures as .png, .svg or .pdf, not .jpg");
}

TEST(Figure, SizeAndDpiAreCheckedByName) {
  Result<FigureSize> s = ParseFigureSize("1200x800", "300");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->width, 1200);
  EXPECT_EQ(s->height, 800);
  EXPECT_EQ(s->dpi, 300);
  for (const char* bad :
       {"1200", "x800", "1200x", "12x8", "1e3x800", "-5x800", "99999x800", "800x600x2"}) {
    Result<FigureSize> r = ParseFigureSize(bad, "");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().message().rfind(std::string("--size: '") + bad + "'", 0), 0u)
        << r.status().message();
  }
  for (const char* bad : {"0", "nan", "2000", "72.5"})
    EXPECT_FALSE(ParseFigureSize("", bad).ok()) << bad;
  Result<FigureSize> huge = ParseFigureSize("10000x10000", "1200");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.status().message().find("at most 100 million"), std::string::npos);
}

TEST(Figure, TextWidthGrowsWithTextAndSize) {
  const double w = TextWidth("generation", 12);
  EXPECT_GT(w, 40);
  EXPECT_LT(w, 90);
  EXPECT_NEAR(TextWidth("generation", 24), 2 * w, 2);     // hinting rounds advances
  EXPECT_GT(TextWidth("WWW", 12), TextWidth("iii", 12));  // proportional
  EXPECT_EQ(TextWidth("", 12), 0);
}

}  // namespace
}  // namespace forage::figure
