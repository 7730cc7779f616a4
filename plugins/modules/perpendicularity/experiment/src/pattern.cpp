// Pattern files are read through sdk::Params so that every mistake is reported with its place.
#include <mint/experiment/pattern.hpp>

#include <mint/sdk/params.hpp>

#include <cmath>

namespace mint::experiment {
namespace {

constexpr double kMaxAngleDeg = 180.0;  // a plane orientation beyond this is a typo, not a pattern
constexpr double kMaxTimeS = 1e6;

double read_time(const sdk::Params& node, const char* key, double fallback) {
  if (!node.has(key)) return fallback;
  return node.number_in(key, 0.0, kMaxTimeS);
}

std::vector<PatternSegment> read_segments(const sdk::Params& root) {
  root.reject_unknown_keys({"pattern", "hold_s", "transition_s", "segments"});
  const auto version = root.integer("pattern");
  if (version != 1)
    root.fail("pattern", "unsupported pattern version " + std::to_string(version) + " (this build reads version 1)");
  const double hold_default = read_time(root, "hold_s", 5.0);
  const double transition_default = read_time(root, "transition_s", 0.0);

  const auto list = root.list("segments");
  if (list.empty()) root.fail("segments", "a pattern needs at least one segment");
  std::vector<PatternSegment> out;
  out.reserve(list.size());
  for (const auto& seg : list) {
    if (!seg.is_map()) seg.fail("", "expected a map like { abc_deg: [0, 1, 0] }");
    seg.reject_unknown_keys({"abc_deg", "hold_s", "transition_s"});
    const auto abc = seg.numbers<3>("abc_deg");
    for (double v : abc) {
      if (std::abs(v) > kMaxAngleDeg) seg.fail("abc_deg", "angle " + std::to_string(v) + " deg is outside [-180, 180]");
    }
    PatternSegment s{abc[0], abc[1], abc[2], read_time(seg, "hold_s", hold_default),
                     read_time(seg, "transition_s", transition_default)};
    if (s.hold_s + s.transition_s <= 0.0)
      seg.fail("hold_s", "a segment must last some time (hold_s + transition_s > 0)");
    out.push_back(s);
  }
  return out;
}

}  // namespace

std::vector<PatternSegment> read_pattern(const std::string& file) {
  return read_segments(sdk::Params::load_file(file));
}

std::vector<PatternSegment> parse_pattern(const std::string& yaml_text, const std::string& file_name) {
  return read_segments(sdk::Params::parse(yaml_text, file_name));
}

double pattern_duration_s(const std::vector<PatternSegment>& segments) {
  double total = 0.0;
  for (const auto& s : segments) total += s.hold_s + s.transition_s;
  return total;
}

}  // namespace mint::experiment
