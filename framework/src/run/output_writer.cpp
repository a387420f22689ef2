#include "pdsim/run/output_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/output/probes.hpp"
#include "pdsim/run/crack_tracker.hpp"
#include "pdsim/run/field_picture_ranks.hpp"
#include "pdsim/util/format.hpp"

namespace pdsim {

namespace {

// Whether the crystal orientation changes anything: the in-plane stiffness
// of an isotropic material (or a cubic one with Zener ratio 1) is the same at
// every angle, R11 - R12 - 2 R66 = mu cos(4 gamma) and R16 = mu sin(4 gamma)/4
// both vanish (theory.md §2).  Then `orientation_deg` is not written.
bool orientation_matters(const Model& m) {
  if (!m.material) return true;
  for (int g = 0; g < static_cast<int>(m.orientation_deg.size()); ++g) {
    const Stiffness s = m.material->stiffness(g);
    const double scale = 1e-9 * (std::abs(s.R11) + std::abs(s.R12) + std::abs(s.R66));
    if (std::abs(s.R11 - s.R12 - 2 * s.R66) > scale || std::abs(s.R16) > scale) return true;
  }
  return false;
}

}  // namespace

OutputWriter::OutputWriter(std::filesystem::path dir, std::string stem, const Params& output)
    : dir_(std::move(dir)), stem_(std::move(stem)), output_(output), pvd_(dir_ / (stem_ + ".pvd")) {
  frames_ = output.boolean("frames");
  include_fictitious_ = output.boolean("include_fictitious");
  fields_ = output.strings("fields");
}

PointCloud OutputWriter::frame_cloud(const Model& m) const {
  PointCloud cloud;
  std::vector<std::ptrdiff_t> cells;
  for (auto c : m.points) {
    if (include_fictitious_ || m.grid.kind(c) == PointKind::Material) cells.push_back(c);
  }
  for (auto c : cells) cloud.positions.push_back(m.grid.position(c));
  const std::size_t n = cells.size();
  auto vector3 = [&](const char* name, const std::vector<double>& x, const std::vector<double>& y, const char* unit,
                     const char* meaning) {
    PointArray a{name, 3, false, {}, unit, meaning};
    a.values.reserve(3 * n);
    for (auto c : cells) {
      a.values.push_back(x[c]);
      a.values.push_back(y[c]);
      a.values.push_back(0.0);
    }
    cloud.arrays.push_back(std::move(a));
  };
  auto scalar = [&](const char* name, bool integer, const char* unit, const char* meaning, auto&& value) {
    PointArray a{name, 1, integer, {}, unit, meaning};
    a.values.reserve(n);
    for (auto c : cells) a.values.push_back(value(c));
    cloud.arrays.push_back(std::move(a));
  };
  std::vector<double> phi;
  for (const auto& f : fields_) {
    if (f == "displacement") {
      vector3("displacement", m.fields.ux, m.fields.uy, "m", "u = y - x at the reference position");
    } else if (f == "velocity" && m.dynamic()) {
      vector3("velocity", m.fields.vx, m.fields.vy, "m/s", "du/dt");
    } else if (f == "force") {
      vector3("force", m.fields.fx, m.fields.fy, "N/m^3",
              "internal force density sum_j f_kj (force per unit volume; applied body force not included)");
    } else if (f == "damage" && m.bonds.has_bond_state) {
      phi = m.damage_index();
      scalar("damage", false, "1", "damage index phi in [0, 1] (theory.md §6)",
             [&](std::ptrdiff_t c) { return phi[c]; });
    } else if (f == "grain" && !m.grain.empty()) {
      scalar("grain", true, "", "grain number, from 0",
             [&](std::ptrdiff_t c) { return static_cast<double>(m.grain[c]); });
    } else if (f == "orientation_deg" && orientation_matters(m)) {
      scalar("orientation_deg", false, "deg", "crystal [100] axis from global x, counter-clockwise",
             [&](std::ptrdiff_t c) { return m.orientation_deg[m.grain_of(c)]; });
    } else if (f == "dilatation" && !m.fields.theta.empty()) {
      scalar("dilatation", false, "1", "dilatation theta (theory.md §3.1)",
             [&](std::ptrdiff_t c) { return m.fields.theta[c]; });
    } else if (f == "point_kind") {
      scalar("point_kind", true, "", "1 material point, 2 fictitious boundary point",
             [&](std::ptrdiff_t c) { return static_cast<double>(m.grid.kind(c)); });
    }
  }
  return cloud;
}

void OutputWriter::write_frame(const Model& m, long step, double time) {
  if (!frames_) return;
  char name[64];
  std::snprintf(name, sizeof(name), "_%06ld", step);
  const std::string frame = stem_ + name;
  if (!m.subdomain.split()) {
    write_vtu(dir_ / (frame + ".vtu"), frame_cloud(m));
    pvd_.add(time, frame + ".vtu");
    return;
  }
  // One piece per rank; rank 0 lists the frame only once every piece is
  // written, so that no .pvd lists a partial frame.
  const PointCloud piece = frame_cloud(m);
  auto piece_name = [&](int r) { return frame + "_" + std::to_string(r) + ".vtu"; };
  std::int64_t failed = 0;
  try {
    write_vtu(dir_ / piece_name(m.subdomain.rank), piece);
  } catch (const OutputError&) {
    failed = 1;
    if (m.links->sum_all(failed) != 0) throw;
  }
  if (m.links->sum_all(failed) != 0) throw OutputError("another rank could not write its piece of " + frame);
  if (m.subdomain.rank != 0) return;
  std::vector<std::string> pieces;
  for (int r = 0; r < m.subdomain.ranks; ++r) pieces.push_back(piece_name(r));
  write_pvtu(dir_ / (frame + ".pvtu"), piece, pieces);
  pvd_.add(time, frame + ".pvtu");
}

namespace {

// On a split lattice each sample is interpolated by the rank owning the
// row it lies in (the rows around it are that rank's own or ghosts); rank
// 0 gathers them.
void gather_owned_samples(const Model& m, std::vector<ProbeSample>& samples) {
  const Subdomain& sd = m.subdomain;
  const Grid& g = m.grid;
  std::vector<double> mine;
  for (const auto& s : samples) {
    const int row = std::clamp(static_cast<int>(std::floor((s.y - g.origin().y) / g.dx())), 0, sd.total_rows - 1);
    const bool owned = row >= sd.first_row && row < sd.end_row;
    mine.insert(mine.end(), {owned ? 1.0 : 0.0, s.ux, s.uy, s.damage});
  }
  const std::vector<double> all = m.links->gather_all(mine);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    for (std::size_t r = 0; r < all.size() / mine.size(); ++r) {
      const double* v = all.data() + r * mine.size() + 4 * k;
      if (v[0] == 0.0) continue;
      samples[k].ux = v[1];
      samples[k].uy = v[2];
      samples[k].damage = v[3];
      break;
    }
  }
}

}  // namespace

void OutputWriter::write_probes(const Model& m) {
  const auto probes = output_.tables("probe");
  if (probes.empty()) return;
  const bool root = !m.subdomain.split() || m.subdomain.rank == 0;
  if (root) ensure_directory(dir_ / "probes");
  auto phi = m.bonds.has_bond_state ? m.damage_index() : std::vector<double>{};
  // The damage of the ghost points, computed by their owners.
  if (!phi.empty()) m.refresh_ghosts(std::array<double*, 1>{phi.data()});
  for (const auto& p : probes) {
    auto samples = sample_line(m.grid, m.fields.ux, m.fields.uy, phi, p.vec2("from"), p.vec2("to"),
                               static_cast<int>(p.integer("points")));
    if (m.subdomain.split()) gather_owned_samples(m, samples);
    if (root) write_probe_csv(dir_ / "probes" / (p.string("name") + ".csv"), samples);
  }
}

void OutputWriter::write_energy(const Model& m, const std::vector<EnergyRow>& rows) const {
  std::ostringstream os;
  os << "time,kinetic,strain,external_work";
  for (const auto& b : m.boundaries) os << ",work_" << b.name;
  os << '\n';
  for (const auto& r : rows) {
    os << format_real(r.time) << ',' << format_real(r.kinetic) << ',' << format_real(r.strain) << ','
       << format_real(r.external_work);
    for (double w : r.boundary_work) os << ',' << format_real(w);
    os << '\n';
  }
  write_file_atomic(dir_ / "energy.csv", os.str());
}

void OutputWriter::write_crack(const std::vector<CrackRow>& rows) const {
  std::ostringstream os;
  os << "time,length,tip_x,tip_y\n";
  for (const auto& r : rows) {
    os << format_real(r.time) << ',' << format_real(r.length) << ',' << format_real(r.tip_x) << ','
       << format_real(r.tip_y) << '\n';
  }
  write_file_atomic(dir_ / "crack.csv", os.str());
}

void OutputWriter::write_crack_path(const Centreline& line) const {
  std::ostringstream os;
  // x per row for a crack that runs along y, y per column otherwise.
  os << (line.rows_along_y ? "y,x_centre,x_low,x_high,points\n" : "x,y_centre,y_low,y_high,points\n");
  for (const auto& r : line.rows) {
    os << format_real(r.at) << ',' << format_real(r.centre) << ',' << format_real(r.low) << ',' << format_real(r.high)
       << ',' << r.points << '\n';
  }
  write_file_atomic(dir_ / "crack_path.csv", os.str());
}

bool OutputWriter::draws_damage(const Model& m) const {
  return output_.boolean("picture") && m.bonds.has_bond_state;
}

void OutputWriter::write_damage_picture(const Model& m, const std::string& title) const {
  std::vector<std::ptrdiff_t> cells;
  for (auto c : m.points) {
    if (m.grid.kind(c) == PointKind::Material) cells.push_back(c);
  }
  FieldPicture pic;
  pic.title = title;
  pic.label = "damage";
  write_model_field_png(dir_ / "damage.png", m, m.damage_index(), cells, pic);
}

}  // namespace pdsim
