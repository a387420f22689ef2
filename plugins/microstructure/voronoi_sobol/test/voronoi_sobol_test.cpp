// The voronoi_sobol microstructure plugin (theory.md §9; issue "The paper's model
// ... Voronoi polycrystals").  Every check compares with an independent
// truth: a brute-force nearest-seed search, distinct-grain counts, the
// statistics of uniform random numbers and of uniform random point sets,
// and the lattice facts the framework reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <barrier>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "pdsim/core/errors.hpp"
#include "pdsim/interfaces/microstructure.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

struct SceneOptions {
  int nx = 100, ny = 50;  // lattice points over the body
  double dx = 1.0e-5;     // spacing
  double m = 3.0;         // horizon factor
  long grains = 20;
  long seed = 1;
  double lo = 0.0, hi = 90.0;  // orientation range
  bool clamp = true;           // three fictitious layers on the left
  std::string extra;           // appended to the scene text
};

// alpha-Fe (theory.md §11) plate of nx x ny points, osb_cubic, one static step.
std::string poly_scene(const SceneOptions& o) {
  char buf[2048];
  std::snprintf(buf, sizeof buf, R"(
[scene]
plane = "stress"
thickness = 1.0e-5
[lattice]
spacing = %.17g
horizon_factor = %.17g
[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [%.17g, %.17g]
[material]
type = "osb_cubic"
C11 = 231.4e9
C12 = 134.7e9
C44 = 116.4e9
density = 7870.0
fracture_toughness = 58.4e6
[microstructure]
type = "voronoi_sobol"
grains = %ld
orientation_range_deg = [%.17g, %.17g]
seed = %ld
[corrections]
surface = "none"
volume = "partial_volume"
[solver]
type = "velocity_verlet"
steps = 0
)",
                o.dx, o.m, o.nx * o.dx, o.ny * o.dx, o.grains, o.lo, o.hi, o.seed);
  std::string s = buf;
  if (o.clamp) s.append("[[boundary]]\nname = \"clamp\"\ntype = \"fixed\"\nside = \"left\"\nlayers = 3\n");
  s.append(o.extra);
  return s;
}

// The plugin as the framework creates it, from a scene.
struct Generator {
  Scene scene;
  std::shared_ptr<Microstructure> plugin;
  explicit Generator(const SceneOptions& o) : scene(scene_from_text(poly_scene(o))) {
    const Params params = scene.section("microstructure");
    plugin = plugins().create<Microstructure>(PluginKind::Microstructure, "voronoi_sobol",
                                              PluginArgs{params, scene.context()});
  }
};

// Cell centres of an nx x ny lattice over [0, nx dx] x [0, ny dx], plus
// `layers` columns of fictitious points left of the body, as the framework
// lays them out.
MicrostructureInput lattice_input(const SceneOptions& o, int layers) {
  MicrostructureInput in;
  for (int j = 0; j < o.ny; ++j) {
    for (int i = -layers; i < o.nx; ++i) in.points.push_back({(i + 0.5) * o.dx, (j + 0.5) * o.dx});
  }
  in.bounds = {{0.0, 0.0}, {o.nx * o.dx, o.ny * o.dx}};
  in.spacing = o.dx;
  in.horizon = o.m * o.dx;
  return in;
}

// The same with a round hole (centre c, radius r) cut out of the body.
MicrostructureInput holed_lattice_input(const SceneOptions& o, int layers, Vec2 c, double r) {
  MicrostructureInput in = lattice_input(o, layers);
  std::erase_if(in.points, [&](Vec2 p) { return (p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y) <= r * r; });
  return in;
}

GrainMap generate(const SceneOptions& o, int layers = 3) {
  return Generator(o).plugin->generate(lattice_input(o, layers));
}

double dist2(Vec2 a, Vec2 b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

// How many points belong to a seed farther than their nearest one, by brute
// force over all seeds (ties count as nearest).
std::size_t not_nearest(const std::vector<Vec2>& points, const std::vector<int>& grain,
                        const std::vector<Vec2>& seeds) {
  std::size_t wrong = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec2& s : seeds) best = std::min(best, dist2(points[p], s));
    wrong += !(dist2(points[p], seeds[grain[p]]) <= best * (1.0 + 1e-12));
  }
  return wrong;
}

std::size_t distinct_grains_in_body(const GrainMap& map, const MicrostructureInput& in) {
  std::set<int> seen;
  for (std::size_t p = 0; p < in.points.size(); ++p) {
    if (in.bounds.contains(in.points[p])) seen.insert(map.grain[p]);
  }
  return seen.size();
}

// Hickernell's wrap-around L2 discrepancy (squared) of points in [0,1)^2.
// It is invariant under a rotation of the torus, and for N independent
// uniform points its expectation is ((3/2)^2 - (4/3)^2) / N.
double wrap_around_discrepancy2(const std::vector<Vec2>& u) {
  const double n = static_cast<double>(u.size());
  double sum = 0.0;
  for (const Vec2& a : u) {
    for (const Vec2& b : u) {
      const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
      sum += (1.5 - dx * (1.0 - dx)) * (1.5 - dy * (1.0 - dy));
    }
  }
  return sum / (n * n) - 16.0 / 9.0;
}

// Mean distance to the nearest other point on the unit torus (no edge
// effects).  For a Poisson process of N points it is 1 / (2 sqrt(N)).
double mean_nearest_neighbour_torus(const std::vector<Vec2>& u) {
  double total = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < u.size(); ++j) {
      if (i == j) continue;
      double dx = std::abs(u[i].x - u[j].x), dy = std::abs(u[i].y - u[j].y);
      dx = std::min(dx, 1.0 - dx);
      dy = std::min(dy, 1.0 - dy);
      best = std::min(best, dx * dx + dy * dy);
    }
    total += std::sqrt(best);
  }
  return total / static_cast<double>(u.size());
}

std::vector<Vec2> normalised(const std::vector<Vec2>& seeds, const Box& box) {
  std::vector<Vec2> u;
  for (const Vec2& s : seeds)
    u.push_back({(s.x - box.min.x) / (box.max.x - box.min.x), (s.y - box.min.y) / (box.max.y - box.min.y)});
  return u;
}

bool has_small_grain_warning(const Model& m) {
  for (const auto& w : m.warnings) {
    if (w.find("fewer points than a horizon") != std::string::npos) return true;
  }
  return false;
}

double figure(const Model& m, const std::string& name) {
  for (const auto& [k, v] : m.figures) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "no figure '" << name << "'";
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(VoronoiSobol, SameSeedGivesBitwiseIdenticalOutput) {
  SceneOptions o;
  o.grains = 50;
  o.seed = 7;
  const GrainMap a = generate(o), b = generate(o);  // two plugin objects, two scenes
  EXPECT_EQ(a.grain, b.grain);
  ASSERT_EQ(a.orientation_deg.size(), b.orientation_deg.size());
  ASSERT_EQ(a.seeds.size(), b.seeds.size());
  for (std::size_t g = 0; g < a.orientation_deg.size(); ++g) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.orientation_deg[g]), std::bit_cast<std::uint64_t>(b.orientation_deg[g]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.seeds[g].x), std::bit_cast<std::uint64_t>(b.seeds[g].x));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.seeds[g].y), std::bit_cast<std::uint64_t>(b.seeds[g].y));
  }
}

TEST(VoronoiSobol, AnotherSeedGivesOtherGrains) {
  SceneOptions o;
  o.grains = 50;
  const GrainMap a = generate(o);
  o.seed = 2;
  const GrainMap b = generate(o);
  ASSERT_EQ(a.grain.size(), b.grain.size());
  std::size_t differ = 0;
  for (std::size_t p = 0; p < a.grain.size(); ++p) differ += a.grain[p] != b.grain[p];
  // Grain ids are seed ranks; with all seeds moved, most points change id.
  EXPECT_GT(differ, a.grain.size() / 2) << differ << " of " << a.grain.size() << " points changed grain";
  // No seed position in common, and the orientations differ.
  for (const Vec2& s : a.seeds) {
    for (const Vec2& t : b.seeds) EXPECT_FALSE(s.x == t.x && s.y == t.y);
  }
  EXPECT_NE(a.orientation_deg, b.orientation_deg);
}

TEST(VoronoiSobol, DistinctGrainsEqualRequestedCount) {
  for (long grains : {1L, 2L, 20L, 100L, 500L}) {
    for (long seed : {1L, 2L, 3L}) {
      SceneOptions o;
      o.nx = 200;
      o.ny = 100;
      o.grains = grains;
      o.seed = seed;
      const MicrostructureInput in = lattice_input(o, 3);
      const GrainMap map = Generator(o).plugin->generate(in);
      ASSERT_EQ(map.grain.size(), in.points.size());
      EXPECT_EQ(map.orientation_deg.size(), static_cast<std::size_t>(grains));
      EXPECT_EQ(map.seeds.size(), static_cast<std::size_t>(grains));
      for (int g : map.grain) ASSERT_TRUE(g >= 0 && g < grains);
      EXPECT_EQ(distinct_grains_in_body(map, in), static_cast<std::size_t>(grains))
          << grains << " grains, seed " << seed;
    }
  }
}

// Every point, fictitious layers included, belongs to its truly nearest seed,
// and every seed lies in the body.  The 20 x 20 cases go up to one grain per
// point: a seed that other seeds leave without a point is replaced, so every
// grain still holds a point of the body.
TEST(VoronoiSobol, EveryPointBelongsToItsNearestSeed) {
  struct Case {
    int nx, ny;
    long grains;
  };
  for (const Case& c : {Case{150, 75, 7}, Case{150, 75, 300}, Case{20, 20, 100}, Case{20, 20, 200}, Case{20, 20, 300},
                        Case{20, 20, 400}}) {
    SceneOptions o;
    o.nx = c.nx;
    o.ny = c.ny;
    o.grains = c.grains;
    const MicrostructureInput in = lattice_input(o, 3);
    const GrainMap map = Generator(o).plugin->generate(in);
    for (const Vec2& s : map.seeds) EXPECT_TRUE(in.bounds.contains(s));
    EXPECT_EQ(not_nearest(in.points, map.grain, map.seeds), 0u) << c.grains << " grains";
    EXPECT_EQ(distinct_grains_in_body(map, in), static_cast<std::size_t>(c.grains));
    std::size_t outside = 0;
    for (const Vec2& p : in.points) outside += !in.bounds.contains(p);
    EXPECT_EQ(outside, 3u * c.ny);  // the fictitious layers were checked too
  }
}

// A body with a hole: no seed lies in it, and all grains still exist.
TEST(VoronoiSobol, SeedsOutsideTheBodyShapeAreSkipped) {
  SceneOptions o;
  o.nx = 100;
  o.ny = 100;
  o.grains = 200;
  const Vec2 c{0.5e-3, 0.5e-3};
  const double r = 0.3e-3;  // the hole takes 28 % of the box
  const MicrostructureInput in = holed_lattice_input(o, 0, c, r);
  const GrainMap map = Generator(o).plugin->generate(in);
  // The seed's lattice cell must hold a body point: no seed deeper in the
  // hole than a cell diagonal from its edge.
  for (const Vec2& s : map.seeds) EXPECT_GT(std::sqrt(dist2(s, c)), r - o.dx * std::numbers::sqrt2);
  EXPECT_EQ(distinct_grains_in_body(map, in), 200u);
}

// The ranks of a split lattice (docs/mpi.md "Damage over ranks") as
// threads: sum_over_ranks adds every thread's counts, element by element,
// as the ranks' gather and sum do.
class ThreadRanks {
 public:
  explicit ThreadRanks(int n) : barrier_(n), parts_(static_cast<std::size_t>(n)) {}
  std::vector<double> sum(int rank, const std::vector<double>& mine) {
    parts_[static_cast<std::size_t>(rank)] = mine;
    barrier_.arrive_and_wait();
    std::vector<double> total(mine.size(), 0.0);
    for (const auto& part : parts_) {
      for (std::size_t k = 0; k < total.size(); ++k) total[k] += part[k];
    }
    barrier_.arrive_and_wait();  // all have read the parts before the next sum writes them
    return total;
  }

 private:
  std::barrier<> barrier_;
  std::vector<std::vector<double>> parts_;
};

// A lattice cut into bands of rows, each generated alone with the points it
// owns and ghost rows on either side, keeps the seeds of the whole lattice,
// and its points get the grains they get there.  The body has a hole (seed
// candidates in it are rejected) and about 10 points per grain (seeds left
// without a point are dropped and replaced).
TEST(VoronoiSobol, ALatticeSplitIntoBandsKeepsTheSeedsOfTheWholeLattice) {
  SceneOptions o;
  o.nx = 30;
  o.ny = 24;
  o.grains = 60;
  const MicrostructureInput whole = holed_lattice_input(o, 3, {15.0 * o.dx, 12.0 * o.dx}, 6.0 * o.dx);
  const GrainMap one = Generator(o).plugin->generate(whole);

  constexpr int kRanks = 3, kRows = 8, kGhostRows = 3;
  auto row = [&](Vec2 p) { return static_cast<int>(std::floor(p.y / o.dx)); };
  std::vector<MicrostructureInput> in(kRanks, whole);
  std::vector<std::vector<std::size_t>> at(kRanks);  // each point's index in the whole lattice
  std::vector<Generator> generators;
  ThreadRanks ranks(kRanks);
  for (int r = 0; r < kRanks; ++r) {
    in[r].points.clear();
    in[r].owned_first = in[r].owned_end = 0;
    for (std::size_t p = 0; p < whole.points.size(); ++p) {
      const int j = row(whole.points[p]);
      if (j < r * kRows - kGhostRows || j >= (r + 1) * kRows + kGhostRows) continue;
      in[r].points.push_back(whole.points[p]);
      at[r].push_back(p);
      // Rows are in order: the owned ones follow the ghost rows below.
      if (j < r * kRows) in[r].owned_first = in[r].points.size();
      if (j < (r + 1) * kRows) in[r].owned_end = in[r].points.size();
    }
    in[r].sum_over_ranks = [&ranks, r](const std::vector<double>& mine) { return ranks.sum(r, mine); };
    generators.emplace_back(o);
  }
  std::vector<GrainMap> maps(kRanks);
  std::vector<std::thread> threads;
  for (int r = 0; r < kRanks; ++r) {
    threads.emplace_back([&, r] { maps[r] = generators[r].plugin->generate(in[r]); });
  }
  for (auto& t : threads) t.join();

  for (int r = 0; r < kRanks; ++r) {
    SCOPED_TRACE("band " + std::to_string(r));
    ASSERT_EQ(maps[r].seeds.size(), one.seeds.size());
    for (std::size_t g = 0; g < one.seeds.size(); ++g) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(maps[r].seeds[g].x), std::bit_cast<std::uint64_t>(one.seeds[g].x));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(maps[r].seeds[g].y), std::bit_cast<std::uint64_t>(one.seeds[g].y));
    }
    EXPECT_EQ(maps[r].orientation_deg, one.orientation_deg);
    ASSERT_EQ(maps[r].grain.size(), at[r].size());
    for (std::size_t p = 0; p < at[r].size(); ++p) EXPECT_EQ(maps[r].grain[p], one.grain[at[r][p]]);
  }
}

TEST(VoronoiSobol, OrientationsAreUniformInTheRange) {
  SceneOptions o;
  o.nx = 200;
  o.ny = 200;
  o.grains = 1000;
  o.lo = -45.0;
  o.hi = 45.0;
  const GrainMap map = generate(o, 0);
  ASSERT_EQ(map.orientation_deg.size(), 1000u);
  const double n = 1000.0, width = o.hi - o.lo;
  double sum = 0.0, sum2 = 0.0;
  std::vector<double> u;
  for (double g : map.orientation_deg) {
    EXPECT_GE(g, o.lo);
    EXPECT_LT(g, o.hi);
    sum += g;
    sum2 += g * g;
    u.push_back((g - o.lo) / width);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Uniform on [lo, hi): mean (lo + hi)/2 with standard error w/sqrt(12 n);
  // sd w/sqrt(12) with relative standard error sqrt(0.8 / n) / 2.  Four
  // standard errors each.
  const double sigma = width / std::sqrt(12.0);
  EXPECT_LT(std::abs(mean - 0.5 * (o.lo + o.hi)), 4.0 * sigma / std::sqrt(n)) << "mean " << mean;
  EXPECT_LT(std::abs(sd / sigma - 1.0), 4.0 * 0.5 * std::sqrt(0.8 / n)) << "sd " << sd;
  // Kolmogorov-Smirnov against U(0, 1): D < 1.95 / sqrt(n) at the 0.1 % level.
  std::sort(u.begin(), u.end());
  double D = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    D = std::max({D, (i + 1) / n - u[i], u[i] - i / n});
  }
  EXPECT_LT(D, 1.95 / std::sqrt(n)) << "KS statistic " << D;
  std::printf(
      "1000 orientations in [-45, 45): mean %.3f (bound %.3f), sd %.3f (uniform %.3f), KS D %.4f (bound %.4f)\n", mean,
      4.0 * sigma / std::sqrt(n), sd, sigma, D, 1.95 / std::sqrt(n));

  o.grains = 10;
  o.lo = o.hi = 30.0;  // a degenerate range: every grain at 30 deg
  for (double g : generate(o, 0).orientation_deg) EXPECT_EQ(g, 30.0);
}

TEST(VoronoiSobol, SobolSeedsAreMoreUniformThanPseudoRandomOnes) {
  SceneOptions o;
  o.nx = 200;
  o.ny = 200;
  o.grains = 1000;
  const MicrostructureInput in = lattice_input(o, 0);
  const double n = 1000.0;
  const double iid_wd2 = (2.25 - 16.0 / 9.0) / n;  // expectation for uniform random points
  const double poisson_nn = 0.5 / std::sqrt(n);
  std::vector<double> wd2_of_seed, nn_of_seed;
  for (long seed : {1L, 2L}) {
    o.seed = seed;
    const GrainMap map = Generator(o).plugin->generate(in);
    const auto u = normalised(map.seeds, in.bounds);
    const double wd2 = wrap_around_discrepancy2(u), nn = mean_nearest_neighbour_torus(u);
    // Twenty pseudo-random sets of the same size, for comparison.
    std::mt19937_64 rng(12345 + seed);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    double best_random_wd2 = std::numeric_limits<double>::infinity(), best_random_nn = 0.0;
    for (int r = 0; r < 20; ++r) {
      std::vector<Vec2> v;
      for (int i = 0; i < 1000; ++i) {
        const double x = uni(rng);
        v.push_back({x, uni(rng)});
      }
      best_random_wd2 = std::min(best_random_wd2, wrap_around_discrepancy2(v));
      best_random_nn = std::max(best_random_nn, mean_nearest_neighbour_torus(v));
    }
    std::printf(
        "seed %ld: WD^2 Sobol %.3e, best of 20 random %.3e, iid expectation %.3e; "
        "mean NN distance Sobol %.4f, best random %.4f, Poisson %.4f\n",
        seed, wd2, best_random_wd2, iid_wd2, nn, best_random_nn, poisson_nn);
    // For random sets the mean NN distance has a standard error of about
    // 0.26 / N (0.00026 here): 10 % above Poisson is six of them.
    EXPECT_LT(wd2, 0.1 * iid_wd2);
    EXPECT_LT(wd2, best_random_wd2);
    EXPECT_GT(nn, 1.1 * poisson_nn);
    EXPECT_GT(nn, best_random_nn);
    wd2_of_seed.push_back(wd2);
    nn_of_seed.push_back(nn);

    // Grain sizes: a Poisson-Voronoi cell's area has a coefficient of
    // variation of 0.529; quasi-uniform seeds give more even grains.
    std::vector<double> count(map.seeds.size(), 0.0);
    for (int g : map.grain) count[g] += 1.0;
    double mean = 0.0, var = 0.0;
    for (double c : count) mean += c / n;
    for (double c : count) var += (c - mean) * (c - mean) / n;
    const double cv = std::sqrt(var) / mean;
    std::printf("seed %ld: points per grain: mean %.1f, coefficient of variation %.3f (Poisson-Voronoi 0.529)\n", seed,
                mean, cv);
    EXPECT_LT(cv, 0.8 * 0.529);
  }
  // Both statistics live on the torus, where a Cranley-Patterson rotation is
  // an isometry: the two seeds' sets differ (test above) but score the same.
  EXPECT_NEAR(wd2_of_seed[0], wd2_of_seed[1], 1e-9 * wd2_of_seed[0]);
  EXPECT_NEAR(nn_of_seed[0], nn_of_seed[1], 1e-9 * nn_of_seed[0]);
}

// 300 x 300 points, no fictitious layers: 90000 points, all in the body.
SceneOptions plate_300x300(long grains) {
  SceneOptions o;
  o.nx = o.ny = 300;
  o.grains = grains;
  o.clamp = false;
  return o;
}

// Through Model::build: the framework's figures and its theory.md §9 warning.
TEST(VoronoiSobol, SmallGrainWarningFor10000GrainsOnACoarseLattice) {
  const SceneOptions o = plate_300x300(10000);
  const auto t0 = std::chrono::steady_clock::now();
  const MicrostructureInput in = lattice_input(o, 0);
  const GrainMap map = Generator(o).plugin->generate(in);
  const double gen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(distinct_grains_in_body(map, in), 10000u);

  const auto t1 = std::chrono::steady_clock::now();
  const auto m = model_from_text(poly_scene(o));
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("10000 grains on 300 x 300: generate %.3f s, Model::build %.3f s\n", gen_s, build_s);
  // 90000 points / 10000 grains = 9 points per grain < pi m^2 = 28.3.
  EXPECT_TRUE(has_small_grain_warning(*m));
  EXPECT_EQ(figure(*m, "grains"), 10000.0);
  EXPECT_DOUBLE_EQ(figure(*m, "mean_points_per_grain"), 90000.0 / 10000.0);
}

TEST(VoronoiSobol, NoSmallGrainWarningFor20Grains) {
  const SceneOptions o = plate_300x300(20);
  const auto m = model_from_text(poly_scene(o));
  EXPECT_FALSE(has_small_grain_warning(*m));
  EXPECT_EQ(figure(*m, "grains"), 20.0);
  EXPECT_DOUBLE_EQ(figure(*m, "mean_points_per_grain"), 90000.0 / 20.0);
  // And no grain is small: the smallest holds more than pi m^2 points.
  std::vector<std::size_t> count(m->orientation_deg.size(), 0);
  for (auto c : m->points) {
    if (m->grid.kind(c) == PointKind::Material) ++count[m->grain_of(c)];
  }
  EXPECT_GT(static_cast<double>(*std::min_element(count.begin(), count.end())), std::numbers::pi * 9.0);
}

// The osb_cubic model over a polycrystal: the model's grain array is the
// nearest-seed map, its orientations are in range, and bonds cross grains.
TEST(VoronoiSobol, ModelBuildWithCubicOsbHasGrainBoundaryBonds) {
  SceneOptions o;
  o.nx = 120;
  o.ny = 60;
  o.m = 6.0;
  o.grains = 20;
  o.extra = "[[boundary]]\nname = \"pull\"\ntype = \"traction\"\nside = \"right\"\ntraction = [150.0e6, 0.0]\n";
  const auto m = model_from_text(poly_scene(o));
  ASSERT_EQ(m->orientation_deg.size(), 20u);
  ASSERT_EQ(m->grain_seeds.size(), 20u);
  for (double g : m->orientation_deg) {
    EXPECT_GE(g, 0.0);
    EXPECT_LT(g, 90.0);
  }
  std::size_t fictitious = 0;
  std::set<int> in_body;
  std::vector<Vec2> positions;
  std::vector<int> grain;
  for (auto c : m->points) {
    positions.push_back(m->grid.position(c));
    grain.push_back(m->grain_of(c));
    if (m->grid.kind(c) == PointKind::Fictitious) {
      ++fictitious;
    } else {
      in_body.insert(m->grain_of(c));
    }
  }
  EXPECT_EQ(not_nearest(positions, grain, m->grain_seeds), 0u);
  EXPECT_EQ(fictitious, 3u * 60u);
  EXPECT_EQ(in_body.size(), 20u);
  // The same plugin on the model's own points gives the model's array.
  MicrostructureInput in;
  in.points = positions;
  in.bounds = m->body.bounds();
  in.spacing = m->grid.dx();
  in.horizon = m->context.horizon;
  const GrainMap map = Generator(o).plugin->generate(in);
  EXPECT_EQ(map.grain, grain);
  EXPECT_EQ(map.orientation_deg, m->orientation_deg);

  const Stencil& st = m->bonds.stencil;
  std::size_t across = 0, total = 0;
  for (auto k : m->points) {
    for (int q = 0; q < st.size(); ++q) {
      const auto j = k + st.lin[q];
      if (!m->grid.exists(j)) continue;
      ++total;
      across += m->grain_of(k) != m->grain_of(j);
    }
  }
  std::printf("osb_cubic, 20 grains on 120 x 60, m = 6: %zu of %zu bonds join two grains\n", across, total);
  EXPECT_GT(across, 0u);
  EXPECT_LT(across, total);
  EXPECT_EQ(total, m->bonds.bond_count);
}

// summary.json of a real run carries the figures and the warning.
TEST(VoronoiSobol, SummaryReportsGrainsAndWarning) {
  ScratchDir dir("voronoi-summary");
  SceneOptions o;
  o.nx = 60;
  o.ny = 30;
  o.grains = 100;  // 18 points per grain < 28.3
  write_text(dir / "poly.toml", poly_scene(o));
  const auto r = run_pdsim({"run", (dir / "poly.toml").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_text(dir / "out" / "summary.json"));
  EXPECT_EQ(j.at("grains").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j.at("mean_points_per_grain").get<double>(), 1800.0 / 100.0);
  bool warned = false;
  for (const auto& w : j.at("warnings"))
    warned |= w.get<std::string>().find("fewer points than a horizon") != std::string::npos;
  EXPECT_TRUE(warned) << j.at("warnings").dump();
}

TEST(VoronoiSobol, InvalidInputIsRejected) {
  SceneOptions o;
  o.lo = 45.0;
  o.hi = -45.0;
  EXPECT_THROW(scene_from_text(poly_scene(o)), InputError);
  o = SceneOptions{};
  o.grains = 0;
  EXPECT_THROW(scene_from_text(poly_scene(o)), InputError);
  o = SceneOptions{};
  o.nx = 10;
  o.ny = 10;
  o.grains = 101;  // more grains than body points
  EXPECT_THROW(model_from_text(poly_scene(o)), InputError);
}

}  // namespace
}  // namespace pdsim::test
