#include "blade_history_writer.hpp"

#include <charconv>

#include "rub/cases/output_folder.hpp"
#include "rub/elements/blade_history_file.hpp"

namespace rub::detail {
namespace {

void append_number(std::string* out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

}  // namespace

BladeHistoryWriter::BladeHistoryWriter(const Case& c, std::filesystem::path file)
    : file_(std::move(file)) {
  for (std::size_t i = 0; i < c.elements.size(); ++i) {
    const auto* stage = dynamic_cast<const TipContact*>(c.elements[i].get());
    if (!stage) continue;
    const auto* law = dynamic_cast<const LinerLaw*>(&stage->law());
    if (!law || !law->blade().has_history()) continue;
    stages_.push_back({static_cast<int>(i + 1), c.damping.size() + i, stage, law});
  }
}

void BladeHistoryWriter::write(double t, const Marcher& marcher) const {
  if (!active()) return;
  std::string rows = kBladeHistoryHeader;
  rows.push_back('\n');
  for (const Stage& s : stages_) {
    const History* h = marcher.history(s.marcher_index);
    if (!h) continue;
    for (int i = 0; i < s.element->contact_points(); ++i) {
      const BladeLawState& b = s.law->blade_state(*h, i);
      append_number(&rows, t);
      rows.push_back(',');
      rows.append(std::to_string(s.number)).push_back(',');
      rows.append(s.element->contact_point_name(i)).push_back(',');
      append_number(&rows, b.plastic);
      rows.push_back(',');
      append_number(&rows, b.peak);
      rows.push_back(',');
      append_number(&rows, b.tip_wear);
      rows.push_back('\n');
    }
  }
  AtomicFile f(file_);
  f.stream() << rows;
  f.commit();
}

}  // namespace rub::detail
