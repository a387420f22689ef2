// pdsim compare against the physical material (issue 17, points 2 and 3):
// an isotropic model on the alpha-Fe crystal of s41 is checked against the
// crystal (its model error) and against its own continuum (its
// discretisation error); the PD frame carries the reference and PD minus
// reference at every point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "framework/test_helpers.hpp"
#include "pdsim/output/vtk_io.hpp"
#include "support/test_support.hpp"

namespace pdsim::test {
namespace {

// The s41 plate on a 40 x 20 lattice, m = 3, linear PD (cg_static).
CommandResult coarse_s41(const std::string& out, const std::string& material) {
  return run_pdsim({"compare", source_path("share/scenes/paper/s41_fe_single_static.toml"), "--set",
                    "lattice.spacing=5e-7", "--set", "lattice.horizon_factor=3", "--set", "material.type=" + material,
                    "--linear", "--out", out, "--quiet", "--threads", "1"});
}

nlohmann::json read_json(const std::filesystem::path& p) {
  return nlohmann::json::parse(read_text(p));
}

const PointArray* array(const PointCloud& c, const std::string& name) {
  for (const auto& a : c.arrays) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

// bb_isotropic on a cubic crystal: the model (Hill average, nu fixed at
// 1/3) misses the crystal by far more than its lattice misses its own
// continuum, and compare.json says both.
TEST(PhysicalReference, AnIsotropicModelOfACrystalShowsItsModelError) {
  ScratchDir dir("physical-reference-bb");
  const auto r = coarse_s41(dir.path().string(), "bb_isotropic");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_CONTAINS(r.output, "Voigt-Reuss-Hill average");
  const auto j = read_json(dir / "compare.json");
  ASSERT_TRUE(j["model_continuum_differs"].get<bool>());
  const double model = j["model_error"]["rel_l2"].get<double>();
  const double disc = j["discretisation_error"]["rel_l2"].get<double>();
  EXPECT_EQ(j["field_rel_l2"].get<double>(), model);
  EXPECT_GT(model, 2.0 * disc);
  EXPECT_GT(model, 0.05);  // alpha-Fe's Zener ratio is 2.4: an isotropic plate is another plate
}

// osb_cubic represents the crystal: one continuum, one number.
TEST(PhysicalReference, AModelOfTheCrystalHasOneContinuum) {
  ScratchDir dir("physical-reference-osb");
  const auto r = coarse_s41(dir.path().string(), "osb_cubic");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = read_json(dir / "compare.json");
  EXPECT_FALSE(j["model_continuum_differs"].get<bool>());
  EXPECT_EQ(j["model_error"]["rel_l2"].get<double>(), j["discretisation_error"]["rel_l2"].get<double>());

  // The PD frame: fem_displacement and error = displacement - fem_displacement,
  // whose relative L2 norm is compare.json's field_rel_l2.
  const PointCloud frame = read_vtu(dir / "s41_fe_single_static_000000.vtu");
  const PointArray* u = array(frame, "displacement");
  const PointArray* fem = array(frame, "fem_displacement");
  const PointArray* err = array(frame, "error");
  ASSERT_TRUE(u && fem && err);
  ASSERT_EQ(fem->values.size(), u->values.size());
  double e2 = 0.0, r2 = 0.0;
  for (std::size_t k = 0; k < u->values.size(); ++k) {
    ASSERT_TRUE(std::isfinite(fem->values[k])) << k;
    EXPECT_DOUBLE_EQ(err->values[k], u->values[k] - fem->values[k]);
    e2 += err->values[k] * err->values[k];
    r2 += fem->values[k] * fem->values[k];
  }
  EXPECT_NEAR(std::sqrt(e2 / r2), j["field_rel_l2"].get<double>(), 1e-9);
  // The reference sampled at the PD points peaks where the reference does: the tip.
  double peak = 0.0;
  for (std::size_t k = 0; k + 2 < fem->values.size(); k += 3)
    peak = std::max(peak, std::hypot(fem->values[k], fem->values[k + 1]));
  EXPECT_NEAR(peak, j["reference_max_displacement"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace pdsim::test
