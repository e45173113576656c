#include "wear_writer.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>

#include "json.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/elements/tip_contact.hpp"

namespace rub::detail {
namespace {

constexpr const char* kHeader = "t,element,track,cell,angle,wear\n";

void append_number(std::string* out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

}  // namespace

int dominant_lobes(const std::vector<double>& wear) {
  const std::size_t n = wear.size();
  double best = 0.0;
  int lobes = 0;
  for (std::size_t k = 1; k <= n / 2; ++k) {
    double c = 0.0, s = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double a = 2.0 * std::numbers::pi * double(k) * (double(j) + 0.5) / double(n);
      c += wear[j] * std::cos(a);
      s += wear[j] * std::sin(a);
    }
    const double amp = c * c + s * s;
    if (amp > best * (1.0 + 1e-12)) best = amp, lobes = static_cast<int>(k);
  }
  return lobes;
}

WearWriter::WearWriter(const Case& c, std::filesystem::path file)
    : file_(std::move(file)), interval_(c.output.wear_interval) {
  for (std::size_t i = 0; i < c.elements.size(); ++i) {
    const auto* stage = dynamic_cast<const TipContact*>(c.elements[i].get());
    if (!stage) continue;
    const auto* wear = dynamic_cast<const LinerWear*>(&stage->law());
    if (!wear || wear->wear_tracks() == 0) continue;
    liners_.push_back({static_cast<int>(i + 1), c.damping.size() + i, wear});
  }
}

template <class F>
void WearWriter::for_each_track(const Marcher& marcher, F&& f) const {
  std::vector<double> map;
  for (const Liner& l : liners_) {
    const History* h = marcher.history(l.marcher_index);
    if (!h) continue;
    for (int k = 0; k < l.wear->wear_tracks(); ++k) {
      const LinerTrack& track = l.wear->wear_track(k);
      map.assign(static_cast<std::size_t>(track.cells()), 0.0);
      l.wear->wear_map(*h, k, map);
      f(l, *h, k, track, map);
    }
  }
}

void WearWriter::snapshot(double t, const Marcher& marcher, std::string* out) const {
  for_each_track(marcher, [&](const Liner& l, const History&, int, const LinerTrack& track,
                              const std::vector<double>& map) {
    for (int j = 0; j < track.cells(); ++j) {
      append_number(out, t);
      out->push_back(',');
      out->append(std::to_string(l.number)).push_back(',');
      out->append(track.params().name).push_back(',');
      out->append(std::to_string(j)).push_back(',');
      append_number(out, track.cell_angle(j));
      out->push_back(',');
      append_number(out, map[static_cast<std::size_t>(j)]);
      out->push_back('\n');
    }
  });
}

void WearWriter::start(const Marcher& marcher) {
  if (!active()) return;
  rows_.clear();
  next_ = 0;
  if (interval_ > 0.0) {
    snapshot(0.0, marcher, &rows_);
    next_ = 1;
  }
}

void WearWriter::resume(double t) {
  if (!active()) return;
  rows_.clear();
  next_ = interval_ > 0.0 ? static_cast<long>(std::floor(t / interval_ + 1e-9)) + 1 : 0;
  std::ifstream in(file_);
  std::string line;
  if (!std::getline(in, line)) return;
  // Keep the snapshot rows at k * interval <= t (not the end-of-run state).
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    double ts = 0.0;
    if (comma == std::string::npos ||
        std::from_chars(line.data(), line.data() + comma, ts).ec != std::errc())
      continue;
    if (!(interval_ > 0.0)) continue;
    const double k = std::round(ts / interval_);
    if (k < static_cast<double>(next_) && std::abs(ts - k * interval_) <= 1e-9 * interval_)
      rows_.append(line).push_back('\n');
  }
}

void WearWriter::on_step(double t, const Marcher& marcher) {
  if (!active() || !(interval_ > 0.0)) return;
  // Every snapshot time the step passed gets the state at its end.
  for (double tk = static_cast<double>(next_) * interval_; t >= tk * (1.0 - 1e-12);
       tk = static_cast<double>(++next_) * interval_)
    snapshot(tk, marcher, &rows_);
}

void WearWriter::write(double t, const Marcher& marcher, bool final_state) {
  if (!active()) return;
  AtomicFile f(file_);
  f.stream() << kHeader << rows_;
  if (final_state) {
    const double last = interval_ > 0.0 ? static_cast<double>(next_ - 1) * interval_ : -1.0;
    if (!(interval_ > 0.0) || std::abs(t - last) > 1e-9 * interval_) {
      std::string end;
      snapshot(t, marcher, &end);
      f.stream() << end;
    }
  }
  f.commit();
}

std::string WearWriter::summary_json(const Marcher& marcher) const {
  if (!active()) return "";
  std::string out = ",\n  \"liners\": [";
  bool first = true;
  for_each_track(marcher, [&](const Liner& l, const History& h, int k, const LinerTrack& track,
                              const std::vector<double>& map) {
    const double volume = l.wear->removed_volume(h, k);
    double peak = 0.0;
    for (double w : map) peak = std::max(peak, w);
    out += first ? "\n    " : ",\n    ";
    first = false;
    out += "{\"element\": " + std::to_string(l.number) +
           ", \"track\": " + json_string(track.params().name) +
           ", \"cells\": " + std::to_string(track.cells()) +
           ", \"removed_volume_m3\": " + json_number(volume) +
           ", \"removed_mass_kg\": " + json_number(volume * track.params().density) +
           ", \"max_wear_m\": " + json_number(peak) +
           ", \"lobes\": " + std::to_string(dominant_lobes(map)) + "}";
  });
  out += "\n  ]";
  return out;
}

}  // namespace rub::detail
