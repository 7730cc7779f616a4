#pragma once
// Target-plane pattern files (configs/patterns/*.yaml, format in docs/architecture.md): the
// orientation of the plane relative to its origin pose, segment by segment.
#include <string>
#include <vector>

namespace mint::experiment {

// One segment: the plane moves from the previous segment's orientation (the origin for the first)
// to (a, b, c) in `transition_s` (0 = a step), then holds it for `hold_s`.
struct PatternSegment {
  double a_deg, b_deg, c_deg;  // KUKA A, B, C (about Z, then Y, then X), degrees
  double hold_s, transition_s;
};

// Reads and checks a pattern file. Throws sdk::ConfigError with file:line:column and key path on
// a wrong version, an unknown key, a missing or malformed abc_deg, a negative or non-finite time,
// or a pattern without segments.
std::vector<PatternSegment> read_pattern(const std::string& file);

// Same, from text (for tests and generated patterns); `file_name` is used in messages.
std::vector<PatternSegment> parse_pattern(const std::string& yaml_text, const std::string& file_name = "<string>");

// Total duration: the sum of every segment's transition and hold.
double pattern_duration_s(const std::vector<PatternSegment>& segments);

}  // namespace mint::experiment
