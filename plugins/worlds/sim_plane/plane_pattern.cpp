#include "plane_pattern.hpp"

#include <mint/sdk/geometry.hpp>

#include <algorithm>
#include <cmath>

namespace mint::sim {

namespace {

sdk::TimeNs seconds_to_ns(double s) { return static_cast<sdk::TimeNs>(std::llround(s * 1e9)); }

double seconds_at_least_zero(const sdk::Params& p, std::string_view key) { return p.number_in(key, 0.0, 1e7); }

}  // namespace

PlanePattern PlanePattern::load(const std::string& path) { return from_params(sdk::Params::load_file(path)); }

PlanePattern PlanePattern::from_params(const sdk::Params& doc) {
  if (!doc.is_map()) doc.fail("", "a pattern file must be a map with 'pattern: 1' and 'segments'");
  doc.reject_unknown_keys({"pattern", "description", "hold_s", "transition_s", "segments"});
  const auto version = doc.integer("pattern");
  if (version != 1)
    doc.fail("pattern",
             "unsupported pattern format version " + std::to_string(version) + " (this build reads version 1)");
  const bool has_default_hold = doc.has("hold_s");
  const double default_hold = has_default_hold ? seconds_at_least_zero(doc, "hold_s") : 0.0;
  const double default_transition = doc.has("transition_s") ? seconds_at_least_zero(doc, "transition_s") : 0.0;

  const std::vector<sdk::Params> list = doc.list("segments");
  if (list.empty()) doc.fail("segments", "a pattern needs at least one segment");

  PlanePattern p;
  sdk::TimeNs t = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const sdk::Params& s = list[i];
    if (!s.is_map()) s.fail("", "a segment must be a map like { abc_deg: [0, 1, 0] }");
    s.reject_unknown_keys({"abc_deg", "hold_s", "transition_s", "label"});
    PatternSegment seg;
    const auto abc = s.numbers<3>("abc_deg");
    for (double v : abc)
      if (std::abs(v) > 180.0) s.fail("abc_deg", "angles must lie in [-180, 180] degrees");
    seg.abc_rad = sdk::Vec3(sdk::deg2rad(abc[0]), sdk::deg2rad(abc[1]), sdk::deg2rad(abc[2]));
    if (!s.has("hold_s") && !has_default_hold)
      s.fail("", "segment has no hold_s and the pattern gives no default hold_s");
    seg.hold_ns = seconds_to_ns(s.has("hold_s") ? seconds_at_least_zero(s, "hold_s") : default_hold);
    seg.transition_ns =
        i == 0 ? 0
               : seconds_to_ns(s.has("transition_s") ? seconds_at_least_zero(s, "transition_s") : default_transition);
    seg.label = s.string_or("label", "");
    t += seg.transition_ns;
    p.hold_starts_.push_back(t);
    t += seg.hold_ns;
    p.ends_.push_back(t);
    p.segments_.push_back(std::move(seg));
  }
  if (t <= 0) doc.fail("segments", "the pattern lasts no time: give the segments a hold_s > 0");
  return p;
}

PatternPhase PlanePattern::phase_at(sdk::TimeNs t) const noexcept {
  PatternPhase ph;
  if (segments_.empty()) return ph;
  if (t >= duration_ns()) {
    ph.from = ph.to = segments_.size() - 1;
    ph.ended = true;
    return ph;
  }
  if (t < 0) return ph;  // before the start: the first segment
  // The first segment whose hold ends after t.
  const auto it = std::upper_bound(ends_.begin(), ends_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - ends_.begin());
  ph.to = i;
  if (t >= hold_starts_[i] || i == 0) {
    ph.from = i;
    ph.fraction = 1.0;
  } else {
    ph.from = i - 1;
    const sdk::TimeNs start = hold_starts_[i] - segments_[i].transition_ns;
    ph.fraction = static_cast<double>(t - start) / static_cast<double>(segments_[i].transition_ns);
  }
  return ph;
}

sdk::Mat3 slerp_rotation(const sdk::Mat3& a, const sdk::Mat3& b, double u) {
  const Eigen::Quaterniond qa(a), qb(b);
  return qa.slerp(u, qb).toRotationMatrix();
}

sdk::Mat3 PlanePattern::rotation_at(sdk::TimeNs t) const noexcept {
  const PatternPhase ph = phase_at(t);
  const auto rot = [&](std::size_t i) {
    const sdk::Vec3& abc = segments_[i].abc_rad;
    return sdk::rotation_from_abc_rad(abc.x(), abc.y(), abc.z());
  };
  if (segments_.empty()) return sdk::Mat3::Identity();
  if (ph.from == ph.to) return rot(ph.to);
  return slerp_rotation(rot(ph.from), rot(ph.to), ph.fraction);
}

}  // namespace mint::sim
