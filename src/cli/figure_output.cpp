#include "cli/figure_output.h"

#include "cli/output_file.h"

namespace forage::cli {

Result<FigureOutput> CheckFigureOutput(const std::string& flag, const std::string& path,
                                       const std::string& size, const std::string& dpi,
                                       const figure::FigureSize& defaults) {
  FigureOutput out;
  out.flag = flag;
  out.path = path;
  Result<figure::Format> format = figure::FormatOf(flag, path);
  if (!format.ok()) return format.status();
  out.format = *format;
  Result<figure::FigureSize> parsed = figure::ParseFigureSize(size, dpi, defaults);
  if (!parsed.ok()) return parsed.status();
  out.size = *parsed;
  return out;
}

Status WriteFigure(const FigureOutput& output, const figure::Figure& figure) {
  Result<std::string> bytes = figure::Render(figure, output.format, output.size.dpi);
  if (!bytes.ok()) return bytes.status().WithContext(output.flag + " " + output.path);
  return WriteOutputFile(output.path, *bytes);
}

}  // namespace forage::cli
