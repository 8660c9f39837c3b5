// The page `forage watch` writes and `forage serve` shows: every block's pose at every step of
// each simulation, the food sources, and three.js, in one self-contained HTML file
// (docs/watch.md).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace forage::viewer {

struct WatchFood {
  double x = 0, y = 0;
  uint32_t appear_step = 1;             // the step it appeared at (steps count from 1)
  std::optional<uint32_t> absorbed_at;  // the step it was absorbed at
};

struct WatchSimulation {
  std::string label;  // "0: 90°"
  uint32_t settle_steps = 0;
  std::vector<float> poses;  // per step, per block: x, y, z, qw, qx, qy, qz
  std::vector<WatchFood> foods;
  double score = 0;  // W
  uint32_t frames() const;
  size_t blocks = 0;
};

struct WatchRecording {
  std::string title;
  double fitness = 0;
  double dt = 0;
  double absorption_radius = 0;
  std::vector<std::array<double, 3>> block_sizes;
  std::vector<WatchSimulation> simulations;
  uint32_t initial_simulation = 0;
  // What the page says of the simulation against the store, under the title: "trajectory ...
  // matches the store", or how it differs (`check_failed`); empty for a genome file.
  std::string check;
  bool check_failed = false;
};

std::string WatchPage(const WatchRecording& recording);

// The pieces every viewer page is made of: bytes as base64 (how poses travel), and a page
// template with the shared viewer style and script, three.js, its orbit controls and `data_json`
// filled in at their marks.
std::string Base64(const void* data, size_t size);
std::string FillPage(std::string_view page, const std::string& data_json);

}  // namespace forage::viewer
