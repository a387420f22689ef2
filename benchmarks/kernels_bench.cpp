// Google Benchmark cases of the bond kernels: one force evaluation (for the
// state-based models the dilatation pass plus the force pass) on a square
// lattice, reported as bond visits per second (bonds x evaluations / time),
// the figure LAMMPS' peri/lps is compared with (docs/performance.md).
//   build/bin/pdsim_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>

#include "pdsim/model/model.hpp"
#include "pdsim/plugin/registry.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/format.hpp"

namespace {

using namespace pdsim;

const Registry& registry() {
  static const std::unique_ptr<Registry> r = [] {
    auto reg = std::make_unique<Registry>();
    reg->load_directory(PDSIM_PLUGIN_DIR);
    return reg;
  }();
  return *r;
}

const char* material(int which) {
  switch (which) {
    case 0: return "type = \"bb_isotropic\"\nyoungs_modulus = 200e9\ndensity = 7800.0\nenergy_release_rate = 1e4\n";
    case 1:
      return "type = \"osb_isotropic\"\nyoungs_modulus = 200e9\npoisson_ratio = 0.3\ndensity = "
             "7800.0\nenergy_release_rate = 1e4\n";
    case 2:
      return "type = \"osb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\nfracture_toughness "
             "= 58.4e6\norientation_deg = 30.0\n";
    default:
      return "type = \"bb_cubic\"\nC11 = 231.4e9\nC12 = 134.7e9\nC44 = 116.4e9\ndensity = 7870.0\nfracture_toughness = "
             "58.4e6\norientation_deg = 0.0\n";
  }
}
const char* kNames[] = {"bb_isotropic", "osb_isotropic", "osb_cubic", "bb_cubic"};

struct Fixture {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Model> model;
};

const char* kSurfaces[] = {"energy", "moment"};

// surface: the surface correction, "" for the scene default; shallow: the
// layout of the shallow bonds (lattice.shallow_bonds), "" for the default.
Fixture make(int which, int n, double m, bool damage, const std::string& surface = "",
             const std::string& shallow = "") {
  const std::string L = format_real(n * 1e-3);
  const std::string text = "[scene]\nthickness = 1e-3\n[lattice]\nspacing = 1e-3\nhorizon_factor = " + format_real(m) +
                           (shallow.empty() ? "" : "\nshallow_bonds = \"" + shallow + "\"") +
                           "\n[body]\nshape = \"rectangle\"\nmin = [0.0, 0.0]\nmax = [" + L + ", " + L +
                           "]\n[material]\n" + material(which) +
                           (damage ? "[damage]\ntype = \"critical_stretch\"\n" : "") +
                           (surface.empty() ? "" : "[corrections]\nsurface = \"" + surface + "\"\n") +
                           "[solver]\ntype = \"velocity_verlet\"\nsteps = 0\n";
  Fixture f;
  f.scene = std::make_unique<Scene>(load_scene_text(text, "bench.toml", {}, registry()));
  f.model = Model::build(*f.scene, registry(), ModelNeeds{true});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-7, 1e-7);  // small random field: no bond breaks
  for (auto c : f.model->points) {
    f.model->fields.ux[c] = u(rng);
    f.model->fields.uy[c] = u(rng);
  }
  return f;
}

void report(benchmark::State& state, const Model& m) {
  state.counters["bond_visits_per_s"] =
      benchmark::Counter(static_cast<double>(m.bonds.bond_count) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["bonds"] = static_cast<double>(m.bonds.bond_count);
  // The fields are meant to break no bond (a broken bond makes its offset
  // take the masked loop): the count shows when they do.
  std::size_t broken = 0, intergranular = 0;
  m.broken_bond_counts(broken, intergranular);
  state.counters["broken"] = static_cast<double>(broken);
}

// args: model, points per side, horizon factor x 10, damage (0 none, 1 on,
// 2 bond state allocated but the damage test skipped)
void BM_Force(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  Fixture f = make(which, static_cast<int>(state.range(1)), state.range(2) / 10.0, state.range(3) != 0);
  state.SetLabel(kNames[which]);
  for (auto _ : state) {
    f.model->internal_force(state.range(3) == 1);
    benchmark::DoNotOptimize(f.model->fields.fx.data());
  }
  report(state, *f.model);
}

// The cost of the surface correction in the force kernels: osb_cubic at 30
// deg, 250 x 250, m = 6; args: correction (0 energy, 1 moment), damage.
void BM_ForceCorrection(benchmark::State& state) {
  Fixture f = make(2, 250, 6.0, state.range(1) != 0, kSurfaces[state.range(0)]);
  state.SetLabel(std::string("osb_cubic ") + kSurfaces[state.range(0)]);
  for (auto _ : state) {
    f.model->internal_force(state.range(1) != 0);
    benchmark::DoNotOptimize(f.model->fields.fx.data());
  }
  report(state, *f.model);
}

// BM_Force with the shallow bonds in one layout: args model, damage (as
// BM_Force), layout (0 pieces, 1 arrays); 250 x 250, m = 6.
void BM_ForceLayout(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const char* layout = state.range(2) == 0 ? "pieces" : "arrays";
  Fixture f = make(which, 250, 6.0, state.range(1) != 0, "", layout);
  state.SetLabel(std::string(kNames[which]) + " " + layout);
  for (auto _ : state) {
    f.model->internal_force(state.range(1) == 1);
    benchmark::DoNotOptimize(f.model->fields.fx.data());
  }
  report(state, *f.model);
}

void BM_LinearForce(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  Fixture f = make(which, static_cast<int>(state.range(1)), state.range(2) / 10.0, false);
  state.SetLabel(kNames[which]);
  Fields& fl = f.model->fields;
  for (auto _ : state) {
    f.model->linear_force(fl.ux.data(), fl.uy.data(), fl.fx.data(), fl.fy.data());
    benchmark::DoNotOptimize(fl.fx.data());
  }
  report(state, *f.model);
}

void ForceArgs(benchmark::internal::Benchmark* b) {
  for (int which = 0; which < 4; ++which) {
    b->Args({which, 250, 30, 0});
    b->Args({which, 250, 60, 0});
    b->Args({which, 250, 60, 1});
    b->Args({which, 250, 60, 2});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

// The s43 benchmark configuration of the performance issue: the paper's
// polycrystal scene at 250 x 250 points, m = 6, osb_cubic with damage.
// Variant 0 is the configuration itself; 1 and 2 take out the grains or the
// pre-cracks, to see what each costs.  Second argument: the surface
// correction (0 energy, the scene's, 1 moment).  Third: the layout of the
// shallow bonds' coefficients (lattice.shallow_bonds: 0 auto, 1 pieces, 2
// arrays).
void BM_S43(benchmark::State& state) {
  static const std::string scene_path = std::string(PDSIM_SOURCE_DIR) + "/share/scenes/paper/s43_fe_poly_dynamic.toml";
  std::vector<std::string> overrides{"lattice.spacing=2e-5",
                                     std::string("corrections.surface=") + kSurfaces[state.range(1)]};
  const char* layouts[] = {"auto", "pieces", "arrays"};
  overrides.push_back(std::string("lattice.shallow_bonds=") + layouts[state.range(2)]);
  if (state.range(0) == 1) overrides.push_back("microstructure.grains=1");
  if (state.range(0) == 2) {
    overrides.push_back("crack.top.from=[0.0, 3.0e-3]");  // outside the body: cuts no bond
    overrides.push_back("crack.top.to=[0.0, 2.9e-3]");
    overrides.push_back("crack.bottom.from=[0.0, -3.0e-3]");
    overrides.push_back("crack.bottom.to=[0.0, -2.9e-3]");
  }
  state.SetLabel(std::string("osb_cubic s43 ") + kSurfaces[state.range(1)] + " " + layouts[state.range(2)]);
  Fixture f;
  f.scene = std::make_unique<Scene>(load_scene(scene_path, overrides, registry()));
  f.model = Model::build(*f.scene, registry(), ModelNeeds{true});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-9, 1e-9);
  for (auto c : f.model->points) {
    f.model->fields.ux[c] = u(rng);
    f.model->fields.uy[c] = u(rng);
  }
  for (auto _ : state) {
    f.model->internal_force(true);
    benchmark::DoNotOptimize(f.model->fields.fx.data());
  }
  report(state, *f.model);
  std::size_t deep = 0, pieced = 0;
  for (const auto& s : f.model->bonds.segments) {
    deep += s.deep ? s.length : 0;
    pieced += s.pieced ? s.length : 0;
  }
  state.counters["deep_fraction"] = static_cast<double>(deep) / f.model->points.size();
  state.counters["pieced_fraction"] = static_cast<double>(pieced) / f.model->points.size();
}

BENCHMARK(BM_Force)->Apply(ForceArgs);
BENCHMARK(BM_ForceLayout)->ArgsProduct({{0, 2}, {0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForceCorrection)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_S43)
    ->Args({0, 0, 0})
    ->Args({0, 1, 0})
    ->Args({1, 0, 0})
    ->Args({2, 0, 0})
    ->Args({0, 0, 1})
    ->Args({0, 0, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_LinearForce)->Args({1, 250, 60, 0})->Args({2, 250, 60, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
