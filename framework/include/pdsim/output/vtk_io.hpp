#pragma once
// VTK XML unstructured-grid frames (.vtu) and their .pvd series, written
// with the VTK library so ParaView opens them.  Points are written as VTK
// vertices at their reference positions.
#include <filesystem>
#include <string>
#include <vector>

#include "pdsim/util/point_cloud.hpp"

namespace pdsim {

// Writes the cloud as a .vtu, atomically.  Throws OutputError.
void write_vtu(const std::filesystem::path& path, const PointCloud& cloud);
// A .pvtu listing the pieces (.vtu files beside it, written by the ranks of
// a split run) as one data set, with the arrays of `layout` (its values
// are not read).  Throws OutputError.
void write_pvtu(const std::filesystem::path& path, const PointCloud& layout, const std::vector<std::string>& pieces);
// Reads a .vtu back (tests, pdsim compare).  Throws OutputError.
PointCloud read_vtu(const std::filesystem::path& path);

// A ParaView time series: rewritten (atomically) after every frame, so it
// only ever lists complete frames.
class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path path) : path_(std::move(path)) {}
  void add(double time, const std::string& relative_file);
  // Frames already listed (a resumed run keeps them).
  void restore(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void write() const;

 private:
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace pdsim
