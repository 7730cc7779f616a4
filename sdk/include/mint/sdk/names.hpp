#pragma once
// Names a user may have mistyped (a plugin, a metric, a key): how far one is from another, and
// the one of a list that was most likely meant, for a "did you mean ...?".
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mint::sdk {

// Levenshtein distance: insertions, deletions and substitutions of single characters.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name` (the first of equals) when it is close enough to be the one
// meant: at most max(2, name.size() / 3) edits away; else nullopt.
std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace mint::sdk
