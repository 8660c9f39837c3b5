#include "serve/census_figure.h"

namespace forage::serve {

figure::Figure WorldCensusFigure(const store::WorldCensusView& census, const std::string& title,
                                 const figure::FigureSize& size) {
  std::vector<figure::CensusPoint> points;
  for (size_t i = 0; i < census.rows.size(); ++i) {
    const store::CensusRow& r = census.rows[i];
    points.push_back({r.seconds, r.population, r.births, r.deaths,
                      i < census.lines.size() ? census.lines[i].alive : std::array<uint64_t, 2>{}});
  }
  const std::array<std::string, 2> names = {
      "population's line (" + std::string(EnumName(census.config.control)) + ")",
      "rival's line (" + std::string(EnumName(census.config.rival_control)) + ")"};
  return figure::CensusFigure(points, title, size, census.has_rival() ? &names : nullptr);
}

}  // namespace forage::serve
