#include "viewer/watch_page.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"

namespace forage {
std::string_view three_js_text();
std::string_view three_orbit_controls_text();
std::string_view watch_page_text();
std::string_view viewer_common_js_text();
std::string_view viewer_common_css_text();
}  // namespace forage

namespace forage::viewer {

std::string Base64(const void* data, size_t size) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const uint32_t a = bytes[i], b = i + 1 < size ? bytes[i + 1] : 0,
                   c = i + 2 < size ? bytes[i + 2] : 0;
    const uint32_t triple = (a << 16) | (b << 8) | c;
    out += kDigits[(triple >> 18) & 63];
    out += kDigits[(triple >> 12) & 63];
    out += i + 1 < size ? kDigits[(triple >> 6) & 63] : '=';
    out += i + 2 < size ? kDigits[triple & 63] : '=';
  }
  return out;
}

namespace {

std::string Number(double v) {
  return std::isfinite(v) ? FormatDouble(v) : "null";
}

std::string DataJson(const WatchRecording& r) {
  std::string json =
      "{\"title\": " + JsonString(r.title) + ", \"fitness\": " + Number(r.fitness) +
      ", \"dt\": " + Number(r.dt) + ", \"absorption_radius\": " + Number(r.absorption_radius) +
      ", \"initial_simulation\": " + std::to_string(r.initial_simulation) +
      ", \"check\": " + JsonString(r.check) +
      ", \"check_failed\": " + (r.check_failed ? "true" : "false") + ", \"blocks\": [";
  for (size_t i = 0; i < r.block_sizes.size(); ++i) {
    const auto& b = r.block_sizes[i];
    json += (i ? ", [" : "[") + Number(b[0]) + ", " + Number(b[1]) + ", " + Number(b[2]) + "]";
  }
  json += "], \"simulations\": [";
  for (size_t k = 0; k < r.simulations.size(); ++k) {
    const WatchSimulation& s = r.simulations[k];
    json += (k ? ", " : "") + std::string("{\"label\": ") + JsonString(s.label) +
            ", \"settle_steps\": " + std::to_string(s.settle_steps) +
            ", \"frames\": " + std::to_string(s.frames()) + ", \"score\": " + Number(s.score) +
            ", \"foods\": [";
    for (size_t f = 0; f < s.foods.size(); ++f) {
      const WatchFood& food = s.foods[f];
      json += (f ? ", " : "") + std::string("{\"x\": ") + Number(food.x) +
              ", \"y\": " + Number(food.y) +
              ", \"appear_step\": " + std::to_string(food.appear_step) + ", \"absorbed_step\": " +
              (food.absorbed_at ? std::to_string(*food.absorbed_at) : std::string("null")) + "}";
    }
    // Little-endian float32, as the page's Float32Array reads it on every browser in use.
    json += "], \"poses\": \"" + Base64(s.poses.data(), s.poses.size() * sizeof(float)) + "\"}";
  }
  return json + "]}";
}

}  // namespace

uint32_t WatchSimulation::frames() const {
  return blocks == 0 ? 0 : static_cast<uint32_t>(poses.size() / (blocks * 7));
}

std::string FillPage(std::string_view page, const std::string& data_json) {
  // The template is cut at its marks, in the order they stand in it, so that nothing inserted
  // (a title, three.js itself) is ever searched for a mark.
  const std::pair<std::string_view, std::string> parts[] = {
      {"/*VIEWER_CSS*/", std::string(viewer_common_css_text())},
      {"/*VIEWER_JS*/", std::string(viewer_common_js_text())},
      {"/*THREE_JS*/", std::string(three_js_text())},
      {"/*ORBIT_CONTROLS_JS*/", std::string(three_orbit_controls_text())},
      {"/*FORAGE_DATA*/", data_json}};
  std::string out;
  size_t from = 0;
  for (const auto& [mark, with] : parts) {
    const size_t at = page.find(mark, from);
    if (at == std::string_view::npos) continue;  // a template without the mark: tested
    out.append(page.substr(from, at - from));
    out += with;
    from = at + mark.size();
  }
  out.append(page.substr(from));
  return out;
}

std::string WatchPage(const WatchRecording& recording) {
  return FillPage(watch_page_text(), DataJson(recording));
}

}  // namespace forage::viewer
