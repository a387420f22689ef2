#pragma once
// The output directory of a run (docs/scenes.md "Output directory").
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/model/model.hpp"
#include "pdsim/output/vtk_io.hpp"
#include "pdsim/params/params.hpp"

namespace pdsim {

struct EnergyRow {
  double time, kinetic, strain, external_work;
  std::vector<double> boundary_work;  // per boundary group
};

class OutputWriter {
 public:
  OutputWriter(std::filesystem::path dir, std::string stem, const Params& output);

  const std::filesystem::path& dir() const { return dir_; }
  const std::string& stem() const { return stem_; }
  bool frames_enabled() const { return frames_; }

  // The frame of the current state, added to <stem>.pvd.
  void write_frame(const Model& m, long step, double time);
  void write_probes(const Model& m);
  void write_energy(const Model& m, const std::vector<EnergyRow>& rows) const;
  void write_crack(const std::vector<struct CrackRow>& rows) const;
  // crack_path.csv: the connected crack's centreline at the end of the run.
  void write_crack_path(const struct Centreline& line) const;
  // damage.png, where the scene asks for it and the model has bond state:
  // the damage index at the material points.  Collective on several ranks
  // (field_picture_ranks.hpp); rank 0 writes it.
  bool draws_damage(const Model& m) const;
  void write_damage_picture(const Model& m, const std::string& title) const;
  PvdSeries& series() { return pvd_; }

  // The point cloud of a frame, with the fields the scene asked for.
  PointCloud frame_cloud(const Model& m) const;

 private:
  std::filesystem::path dir_;
  std::string stem_;
  Params output_;
  bool frames_ = true;
  bool include_fictitious_ = false;
  std::vector<std::string> fields_;
  PvdSeries pvd_;
};

}  // namespace pdsim
