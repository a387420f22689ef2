// Kernels of the bond-based models (theory.md §3.3, §3.4): the per-bond terms
// of bond_terms.hpp run by the shared traversals.
#include "pdsim/kernels/bond_terms.hpp"
#include "pdsim/materials/bond_model.hpp"

namespace pdsim {

using namespace kernels;

ChannelSet BondBasedMaterial::channels() const {
  return {Channel::Stiffness};
}

void BondBasedMaterial::force(const KernelArgs& a, Block block) const {
  for_bonds(a, block, PmbForce{a.fields});
}

void BondBasedMaterial::linear_force(const KernelArgs& a, Block block) const {
  for_bonds(a, block, PmbLinearForce{a.fields});
}

void BondBasedMaterial::energy_density(const KernelArgs& a, Block block, double* W) const {
  for_bonds(a, block, PmbEnergy{a.fields, W});
}

void BondBasedMaterial::stiffness_rows(const KernelArgs& a, Block block, int pass, double*, double* bound,
                                       double* diag_x, double* diag_y) const {
  if (pass != 1) return;  // one phase suffices for bond-based models
  for_bonds(a, block, PmbStiffnessRow{bound, diag_x, diag_y});
}

}  // namespace pdsim
