#include "cli/world_watch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "cli/arguments.h"
#include "cli/output_file.h"
#include "cli/table_output.h"
#include "cli/world_commands.h"
#include "engine/sim/ode_runtime.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"
#include "run/world_stretch.h"
#include "store/world_store.h"
#include "viewer/watch_page.h"

namespace forage {
std::string_view world_page_text();
}  // namespace forage

namespace forage::cli {
namespace {

constexpr uint64_t kMaxPageFloats = 16'000'000;  // as forage watch: an 85 MB page at most
constexpr uint64_t kStepsPerFrame = 5;           // 10 frames per simulated second at 50 Hz

struct Track {
  uint64_t id = 0, depth = 0;
  int64_t first = -1, last = -1;  // frames
  std::vector<std::array<double, 3>> sizes;
  std::vector<float> poses;
  std::vector<double> energy;
};

struct ItemTrack {
  uint64_t id = 0;
  double x = 0, y = 0;
  int64_t first = -1, last = -1;
};

std::string Number(double v) {
  return std::isfinite(v) ? FormatDouble(v) : "null";
}

// The stretch --from and --to ask for, in simulated seconds (default: the first minute, or the
// minute from --from), within what the world holds.
Result<std::pair<double, double>> StretchSeconds(const WorldWatchOptions& o, double stored_seconds,
                                                 int64_t run_id) {
  double from = 0, to = std::min(stored_seconds, 60.0);
  if (!o.from.empty()) {
    Result<double> v = FiniteNumber("--from", o.from);
    if (!v.ok()) return v.status();
    from = *v;
  }
  if (!o.to.empty()) {
    Result<double> v = FiniteNumber("--to", o.to);
    if (!v.ok()) return v.status();
    to = *v;
  } else if (!o.from.empty()) {
    to = std::min(stored_seconds, from + 60.0);
  }
  if (!(from >= 0 && from < to && to <= stored_seconds)) {
    return Status::InvalidInput("--from " + FormatDouble(from) + " --to " + FormatDouble(to) +
                                ": world " + std::to_string(run_id) + " holds 0 to " +
                                FormatDouble(stored_seconds) +
                                " s; expected 0 <= from < to <= that");
  }
  return std::make_pair(from, to);
}

// Births, deaths and meals of the stretch as the page lists them, in time order (within one
// step: births, deaths, meals).
std::string EventsJson(const run::WorldStretch& stretch, double dt) {
  struct Event {
    uint64_t step;
    const char* kind;
    std::string text;
  };
  std::vector<Event> events;
  for (const WorldBirth& b : stretch.births)
    events.push_back(
        {b.step, "birth",
         "organism " + std::to_string(b.organism) + " born of " + std::to_string(b.parent)});
  for (const WorldDeath& d : stretch.deaths)
    events.push_back(
        {d.step, "death", "organism " + std::to_string(d.organism) + " died: " + d.cause});
  for (const WorldAbsorption& a : stretch.absorptions)
    events.push_back(
        {a.step, "meal",
         "organism " + std::to_string(a.organism) + " ate item " + std::to_string(a.item)});
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.step < b.step; });
  std::string json;
  for (const Event& e : events) {
    json += (json.empty() ? "" : ", ") + std::string("{\"t\": ") +
            Number(static_cast<double>(e.step) * dt) + ", \"kind\": \"" + e.kind +
            "\", \"text\": " + JsonString(e.text) + "}";
  }
  return json;
}

// What the page shows of the stretch: every organism's and food item's frames, recorded as
// the world is simulated again (one frame every kStepsPerFrame steps).
class PageRecorder {
 public:
  PageRecorder(uint64_t first_step, uint64_t last_step)
      : first_step_(first_step), last_step_(last_step) {}

  void Observe(const World& w) {
    const uint64_t step = w.step();
    if (step < first_step_ || step > last_step_ || (step - first_step_) % kStepsPerFrame != 0)
      return;
    const int64_t f = frames_++;
    for (const World::OrganismView& v : w.View()) {
      Track& t = tracks_[v.id];
      if (t.first < 0) {
        t.id = v.id;
        t.first = f;
        for (const World::BlockView& b : v.blocks) t.sizes.push_back(b.size);
      }
      t.last = f;
      t.energy.push_back(v.energy);
      for (const World::BlockView& b : v.blocks) {
        for (double x : b.pose) t.poses.push_back(static_cast<float>(x));
      }
      floats_ += v.blocks.size() * 7;
    }
    for (const WorldItem& item : w.Items()) {
      ItemTrack& t = item_tracks_[item.id];
      if (t.first < 0) t = {item.id, item.x, item.y, f, f};
      t.last = f;
    }
    too_big_ = too_big_ || floats_ > kMaxPageFloats;
  }

  bool too_big() const { return too_big_; }
  int64_t frames() const { return frames_; }
  size_t organisms() const { return tracks_.size(); }
  size_t items() const { return item_tracks_.size(); }

  // The organisms as the page reads them, each with its generation from `depth`, and their
  // poses, appended to `poses` in the same order.
  std::string OrganismsJson(const std::map<uint64_t, uint64_t>& depth, std::vector<float>& poses) {
    std::string json;
    for (auto& [id, t] : tracks_) {
      t.depth = depth.count(id) ? depth.at(id) : 0;
      std::string sizes;
      for (const auto& b : t.sizes)
        sizes += (sizes.empty() ? "[" : ", [") + Number(b[0]) + ", " + Number(b[1]) + ", " +
                 Number(b[2]) + "]";
      std::string energy;
      for (double e : t.energy)
        energy += (energy.empty() ? "" : ",") + Number(std::round(e * 10) / 10);
      json += (json.empty() ? "" : ", ") + std::string("{\"id\": ") + std::to_string(id) +
              ", \"generation\": " + std::to_string(t.depth) +
              ", \"first\": " + std::to_string(t.first) + ", \"last\": " + std::to_string(t.last) +
              ", \"offset\": " + std::to_string(poses.size()) + ", \"sizes\": [" + sizes +
              "], \"energy\": [" + energy + "]}";
      poses.insert(poses.end(), t.poses.begin(), t.poses.end());
    }
    return json;
  }

  std::string ItemsJson() const {
    std::string json;
    for (const auto& [id, t] : item_tracks_) {
      json += (json.empty() ? "" : ", ") + std::string("{\"id\": ") + std::to_string(id) +
              ", \"x\": " + Number(t.x) + ", \"y\": " + Number(t.y) +
              ", \"first\": " + std::to_string(t.first) + ", \"last\": " + std::to_string(t.last) +
              "}";
    }
    return json;
  }

 private:
  uint64_t first_step_, last_step_;
  std::map<uint64_t, Track> tracks_;
  std::map<uint64_t, ItemTrack> item_tracks_;
  uint64_t floats_ = 0;
  int64_t frames_ = 0;
  bool too_big_ = false;
};

}  // namespace

int RunWorldWatch(const WorldWatchOptions& o) {
  OutputGuard guard;
  guard.ProtectStore(o.db);
  if (Status st = guard.Check("--out", o.out); !st.ok()) return Fail(st);
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kRead);
  if (!s.ok()) return Fail(s.status());
  Result<store::WorldRecord> world = ChosenWorld(**s, o.run);
  if (!world.ok()) return Fail(world.status());
  Result<WorldSetup> setup = store::StoredWorldSetup(*world, o.db);
  if (!setup.ok()) return Fail(setup.status());
  const double dt = setup->config.physics.dt;
  const double stored_seconds = static_cast<double>(world->last_step) * dt;
  Result<std::pair<double, double>> seconds = StretchSeconds(o, stored_seconds, world->run_id);
  if (!seconds.ok()) return Fail(seconds.status());
  const auto [from, to] = *seconds;
  const auto first_step = static_cast<uint64_t>(std::llround(from / dt));
  const auto last_step = static_cast<uint64_t>(std::llround(to / dt));
  PageRecorder page(first_step, last_step);
  const std::function<void(const World&)> observer = [&page](const World& w) { page.Observe(w); };
  Result<run::WorldStretch> stretch = run::ResimulateStretch(
      **s, *world, *setup, first_step, last_step, observer, [&] { return page.too_big(); });
  if (!stretch.ok()) return Fail(stretch.status());
  if (page.too_big()) {
    return Fail(Status::LimitExceeded("--from " + FormatDouble(from) + " --to " + FormatDouble(to) +
                                      ": more than a page can carry (" +
                                      std::to_string(kMaxPageFloats) +
                                      " pose values); watch a shorter stretch"));
  }
  std::vector<float> poses;
  const std::string organisms_json = page.OrganismsJson(stretch->depth, poses);
  const std::string title = "world " + std::to_string(world->run_id) + " of " + o.db + ", " +
                            FormatDouble(from) + " to " + FormatDouble(to) + " s";
  const std::string json =
      "{\"title\": " + JsonString(title) + ", \"size\": " + Number(setup->config.size) +
      ", \"wall_height\": 2, \"from\": " + Number(from) +
      ", \"frame_seconds\": " + Number(dt * kStepsPerFrame) +
      ", \"frames\": " + std::to_string(page.frames()) + ", \"organisms\": [" + organisms_json +
      "], \"items\": [" + page.ItemsJson() + "], \"events\": [" + EventsJson(*stretch, dt) +
      "], \"poses\": \"" + viewer::Base64(poses.data(), poses.size() * sizeof(float)) + "\"}";
  if (Status st = WriteOutputFile(o.out, viewer::FillPage(world_page_text(), json)); !st.ok())
    return Fail(st);
  std::printf(
      "wrote %s: %lld frames of world %lld, %zu organisms, %zu food items; every epoch "
      "re-simulated matches the store\n",
      EscapeControl(o.out).c_str(), static_cast<long long>(page.frames()),
      static_cast<long long>(world->run_id), page.organisms(), page.items());
  return 0;
}

}  // namespace forage::cli
