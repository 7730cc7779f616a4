// A beam cast on a 100 000-triangle CAD mesh (goal: <= 2 us), and on the analytic surfaces for
// comparison: each cast timed, p50 and p99 reported as counters. Run: build/bin/mint_mesh_cast_bench
#include "mesh_surface.hpp"
#include "panel_mesh.hpp"
#include "surface.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

namespace {

using namespace mint;

// The example panel refined to 250 x 200 cells: 100 000 triangles, written once to /tmp.
const sim::Surface& big_mesh() {
  static const std::unique_ptr<sim::Surface> mesh = [] {
    const auto file = std::filesystem::temp_directory_path() / "mint_panel_100k.obj";
    {
      std::ofstream out(file);
      sim::PanelSpec spec;
      spec.cells_x = 250;
      spec.cells_y = 200;
      sim::write_panel_obj(out, spec);
    }
    return sim::load_mesh_surface(file.string());
  }();
  return *mesh;
}

void cast(benchmark::State& state, const sim::Surface& s) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> xy(-250, 250), tilt(-0.1, 0.1);
  std::vector<std::pair<sdk::Vec3, sdk::Vec3>> rays;
  for (int i = 0; i < 256; ++i)
    rays.push_back({sdk::Vec3(xy(rng), 0.7 * xy(rng), -150), sdk::Vec3(tilt(rng), tilt(rng), 1).normalized()});
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& r = rays[i++ & 255];
    const auto t0 = std::chrono::steady_clock::now();
    const sim::SurfaceHit h = s.cast(r.first, r.second);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(h);
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    state.counters["p50_us"] = ns[ns.size() / 2] * 1e-3;
    state.counters["p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
  }
}

void BM_mesh_100k_triangles(benchmark::State& s) { cast(s, big_mesh()); }
void BM_cylinder(benchmark::State& s) {
  static const auto c = sim::make_cylinder(2000, sdk::Vec3::UnitY(), true);
  cast(s, *c);
}
void BM_torus(benchmark::State& s) {
  static const auto t = sim::make_torus(2500, 1000, true);
  cast(s, *t);
}
BENCHMARK(BM_mesh_100k_triangles);
BENCHMARK(BM_cylinder);
BENCHMARK(BM_torus);

}  // namespace

BENCHMARK_MAIN();
