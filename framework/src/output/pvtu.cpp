// The .pvtu of a frame written in pieces by the ranks of a split run: the
// pieces' arrays, names and types as write_vtu writes them (Float64 points,
// Int32 or Float64 point arrays), so that ParaView reads the pieces as one
// data set.
#include <sstream>

#include "pdsim/output/atomic_file.hpp"
#include "pdsim/output/vtk_io.hpp"

namespace pdsim {

void write_pvtu(const std::filesystem::path& path, const PointCloud& layout, const std::vector<std::string>& pieces) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
     << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
     << "    <PPointData>\n";
  for (const auto& a : layout.arrays) {
    os << "      <PDataArray type=\"" << (a.integer ? "Int32" : "Float64") << "\" Name=\"" << a.name
       << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
  }
  os << "    </PPointData>\n"
     << "    <PPoints>\n"
     << "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
     << "    </PPoints>\n";
  for (const auto& p : pieces) os << "    <Piece Source=\"" << p << "\"/>\n";
  os << "  </PUnstructuredGrid>\n"
     << "</VTKFile>\n";
  write_file_atomic(path, os.str());
}

}  // namespace pdsim
