#pragma once
// The variants of a comparison: configurations × the cartesian product of --sweep axes, each run
// over the same seeds. docs/experiment.md "Grids and seeds" describes names and seeds.
#include <cstdint>
#include <string>
#include <vector>

namespace mint::experiment {

// One --sweep axis: `key=v1,v2,...`, the values read as the items of a YAML flow list, so a value
// may be a list or a map: `k=[1,2],[3,4]`, `k={a: 1},{a: 2}`, `k=tangent,vectorial`.
struct SweepAxis {
  std::string key;                  // the configuration path, as --set takes it
  std::string label;                // the short name used in variant names (see sweep_labels)
  std::vector<std::string> values;  // each as YAML text, ready for --set key=value
  std::vector<std::string> names;   // each as it appears in a variant name (file-name safe)
};
// Throws std::invalid_argument "--sweep TEXT: column N: why" on a missing '=', an empty key, a
// value that is not YAML, or no value.
SweepAxis parse_sweep(const std::string& text);

// Short labels for the axes' keys: the last component of the path (indices dropped, a final
// `plugin` replaced by the component before it), lengthened with the components before it until
// the labels differ: modules[0].params.compensator.plugin -> "compensator",
// modules[0].params.compensator.params.gain -> "gain".
void set_sweep_labels(std::vector<SweepAxis>& axes);

// --label VALUE=NAME (repeatable): a sweep value, as written in --sweep (YAML text such as
// "[0.5, 1.5]" or as named, "0.5_1.5"), is called NAME in the variant names, the tables and the
// figures. Throws std::invalid_argument "--label TEXT: why" for a label without '=', an empty
// name, or a value no axis has.
void apply_value_labels(std::vector<SweepAxis>& axes, const std::vector<std::string>& labels);

struct Variant {
  std::string name;               // unique, file-name safe
  std::string config;             // configuration file
  std::vector<std::string> sets;  // --set overrides (the common ones, then this variant's)
  std::vector<std::pair<std::string, std::string>> coordinates;  // (label, value name) per axis
};

// configs × axes (first axis slowest). Names: "label=value" joined with '+', prefixed by the
// configuration's stem when there are several configurations (the stem alone without axes);
// a repeated name gets "_<index>".
std::vector<Variant> expand_grid(const std::vector<std::string>& configs, const std::vector<SweepAxis>& axes,
                                 const std::vector<std::string>& common_sets);

// The seeds replicate r = 0 .. n-1 runs with: base + r (the same for every variant, so variants
// can be paired seed by seed).
std::vector<std::uint64_t> replicate_seeds(std::uint64_t base, std::size_t n);

// Characters other than [A-Za-z0-9._=+-] become '_'.
std::string file_safe(std::string text);

}  // namespace mint::experiment
