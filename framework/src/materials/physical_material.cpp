#include "pdsim/materials/physical_material.hpp"

#include <cmath>

#include "pdsim/materials/elastic_constants.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

IsotropicAverage cubic_average(double C11, double C12, double C44, const std::string& kind) {
  const double K = (C11 + 2.0 * C12) / 3.0;  // the same in both bounds for a cubic crystal
  const double Gv = (C11 - C12 + 3.0 * C44) / 5.0;
  const double Gr = 5.0 * C44 * (C11 - C12) / (4.0 * C44 + 3.0 * (C11 - C12));
  const double G = kind == "voigt" ? Gv : 0.5 * (Gv + Gr);
  IsotropicAverage a;
  a.E = 9.0 * K * G / (3.0 * K + G);
  a.nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  return a;
}

void add_isotropic_material_keys(Schema& s) {
  s.real("youngs_modulus").with_unit("Pa").positive().with_doc("Young's modulus E (or C11, C12, C44)");
  s.real("poisson_ratio").with_unit("1").above(-1.0).below(0.5).with_doc("Poisson's ratio nu");
  s.real("C11").with_unit("Pa").positive().with_doc("a cubic crystal instead of E, nu: its isotropic average is used");
  s.real("C12").with_unit("Pa").with_doc("cubic stiffness C12 (with C11, C44)");
  s.real("C44").with_unit("Pa").positive().with_doc("cubic stiffness C44 (with C11, C12)");
  s.real("orientation_deg")
      .with_unit("deg")
      .with_doc("a cubic crystal's orientation: accepted, and irrelevant to an isotropic model");
  s.string("average")
      .one_of({"hill", "voigt"})
      .with_default(std::string("hill"))
      .with_doc("the isotropic average of a cubic crystal: Voigt-Reuss-Hill or Voigt (theory.md §2)");
}

void check_isotropic_material(const Params& m, bool poisson_required, Diagnostics& diag) {
  const int cubic = m.has("C11") + m.has("C12") + m.has("C44");
  const bool E = m.has("youngs_modulus");
  if (cubic > 0 && cubic < 3) {
    for (const char* k : {"C11", "C12", "C44"}) {
      if (!m.has(k)) m.error(diag, k, "a cubic crystal needs C11, C12 and C44; this one lacks " + std::string(k));
    }
    return;
  }
  if (cubic == 3 && (E || m.has("poisson_ratio"))) {
    m.error(diag, E ? "youngs_modulus" : "poisson_ratio",
            "give the material once: youngs_modulus and poisson_ratio, or C11, C12 and C44, not both");
    return;
  }
  if (cubic == 0 && !E) {
    m.error(diag, "youngs_modulus",
            "missing: give youngs_modulus (and poisson_ratio), or a cubic crystal's C11, C12 and C44");
    return;
  }
  if (E && poisson_required && !m.has("poisson_ratio")) {
    m.error(diag, "poisson_ratio", "missing: " + m.string("type") + " needs poisson_ratio with youngs_modulus");
    return;
  }
  if (cubic == 3) {
    const std::string kind = m.string("average");
    const IsotropicAverage a = cubic_average(m.real("C11"), m.real("C12"), m.real("C44"), kind);
    diag.warning(m.key_path("type") + " = '" + m.string("type") + "' is isotropic: the cubic crystal C11 = " +
                 format_sig(m.real("C11"), 4) + ", C12 = " + format_sig(m.real("C12"), 4) +
                 ", C44 = " + format_sig(m.real("C44"), 4) + " Pa is replaced by its " +
                 (kind == "voigt" ? "Voigt" : "Voigt-Reuss-Hill") + " average E = " + format_sig(a.E, 4) +
                 " Pa, nu = " + format_sig(a.nu, 4) + " (material.average); its anisotropy is lost");
  }
}

IsotropicInput isotropic_input(const Params& m) {
  IsotropicInput in;
  if (m.has("C11") && m.has("C12") && m.has("C44")) {
    const IsotropicAverage a = cubic_average(m.real("C11"), m.real("C12"), m.real("C44"), m.string("average"));
    in.E = a.E;
    in.nu = a.nu;
    return in;
  }
  in.E = m.real("youngs_modulus");
  if (m.has("poisson_ratio")) in.nu = m.real("poisson_ratio");
  return in;
}

PhysicalMaterial read_physical_material(const Params& m) {
  PhysicalMaterial p;
  if (m.has("C11") && m.has("C12") && m.has("C44")) {
    p.cubic = true;
    p.C11 = m.real("C11");
    p.C12 = m.real("C12");
    p.C44 = m.real("C44");
    return p;
  }
  if (m.has("youngs_modulus")) p.E = m.real("youngs_modulus");
  if (m.has("poisson_ratio")) p.nu = m.real("poisson_ratio");
  return p;
}

Stiffness physical_stiffness(const PhysicalMaterial& m, Plane plane, double gamma, double fallback_nu) {
  if (m.cubic) return rotate_cubic(cubic_stiffness(m.C11, m.C12, m.C44, plane), gamma);
  return rotate_cubic(isotropic_stiffness(m.E, m.nu.value_or(fallback_nu), plane), 0.0);
}

}  // namespace pdsim
