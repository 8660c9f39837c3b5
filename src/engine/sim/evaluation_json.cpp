#include "engine/sim/evaluation_json.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "engine/util/hex.h"
#include "engine/util/number_format.h"

namespace forage {

namespace {

void Append(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
void Append(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const size_t at = out.size();
    out.resize(at + static_cast<size_t>(n) + 1);
    std::vsnprintf(&out[at], static_cast<size_t>(n) + 1, format, again);
    out.resize(at + static_cast<size_t>(n));
  }
  va_end(again);
}

// A JSON string; the texts here (reasons forage writes) hold no quote or control character,
// but escape them anyway.
std::string JsonText(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

std::string Json(double v) {
  return std::isfinite(v) ? FormatDouble(v) : "null";
}

}  // namespace

std::string EvaluationJson(const EvaluationResult& r, const std::string& hash) {
  std::string out;
  Append(out,
         "{\"genome\": \"%s\", \"valid\": %s, \"invalid_reason\": %s, \"fitness\": %s, "
         "\"trajectory_hash\": \"%s\", \"engine_version\": %d, \"simulations\": [",
         hash.c_str(), r.valid ? "true" : "false",
         r.valid ? "null" : ("\"" + r.invalid_reason + "\"").c_str(), Json(r.fitness).c_str(),
         Hex64(r.trajectory_hash).c_str(), r.engine_version);
  for (size_t i = 0; i < r.simulations.size(); ++i) {
    const SimulationResult& s = r.simulations[i];
    Append(out, "%s{\"index\": %u, \"direction\": %s, \"foods\": [", i ? ", " : "", s.index,
           Json(s.direction).c_str());
    for (size_t f = 0; f < s.foods.size(); ++f) {
      Append(out, "%s[%s, %s]", f ? ", " : "", Json(s.foods[f][0]).c_str(),
             Json(s.foods[f][1]).c_str());
    }
    Append(out, "], \"foods_absorbed\": %u, \"steps\": %u, \"W_l\": %s, \"W_s\": [",
           s.foods_absorbed, s.steps, Json(s.score.w_l).c_str());
    for (size_t f = 0; f < s.score.w_s.size(); ++f)
      Append(out, "%s%s", f ? ", " : "", Json(s.score.w_s[f]).c_str());
    const double dx = s.last_position[0] - s.first_position[0];
    const double dy = s.last_position[1] - s.first_position[1];
    Append(out,
           "], \"W_r\": %s, \"W\": %s, \"outcome\": \"%s\", \"end_reason\": %s, "
           "\"ended_at_step\": %u, \"trajectory_hash\": \"%s\", "
           "\"displacement\": %s, \"first_food_start_distance\": %s, "
           "\"first_food_end_distance\": %s}",
           Json(s.score.w_r).c_str(), Json(s.score.w).c_str(), std::string(Name(s.outcome)).c_str(),
           JsonText(s.end_reason).c_str(), s.diverged_at_step, Hex64(s.trajectory_hash).c_str(),
           Json(std::sqrt(dx * dx + dy * dy)).c_str(),
           Json(s.episodes.empty() ? 0.0 : s.episodes[0].start_distance).c_str(),
           Json(s.episodes.empty() ? 0.0 : s.episodes[0].end_distance).c_str());
  }
  return out + "]}";
}

}  // namespace forage
