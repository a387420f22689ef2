#include "pdsim/output/vtk_io.hpp"

#include <sstream>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/util/format.hpp"
#include "vtk_quiet.hpp"

namespace pdsim {

namespace {

constexpr const char* kLegendName = "units";

std::string legend_line(const PointArray& a) {
  std::string line = a.name + " [" + (a.unit.empty() ? "-" : a.unit) + "]";
  if (!a.meaning.empty()) line += ": " + a.meaning;
  return line;
}

// The inverse of legend_line, for the arrays read back.
void apply_legend(vtkFieldData* fd, PointCloud& cloud) {
  auto* legend = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(kLegendName)) : nullptr;
  if (!legend) return;
  for (vtkIdType i = 0; i < legend->GetNumberOfValues(); ++i) {
    const std::string line = legend->GetValue(i);
    const auto open = line.find(" ["), close = line.find(']', open);
    if (open == std::string::npos || close == std::string::npos) continue;
    for (auto& a : cloud.arrays) {
      if (a.name != line.substr(0, open)) continue;
      a.unit = line.substr(open + 2, close - open - 2);
      if (a.unit == "-") a.unit.clear();
      if (line.size() > close + 3) a.meaning = line.substr(close + 3);
    }
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const PointCloud& cloud) {
  const vtkIdType n = static_cast<vtkIdType>(cloud.positions.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, cloud.positions[i].x, cloud.positions[i].y, 0.0);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
  grid->SetCells(VTK_VERTEX, cells);
  for (const auto& a : cloud.arrays) {
    if (a.values.size() != static_cast<std::size_t>(n * a.components)) {
      throw OutputError("point array '" + a.name + "' has the wrong size for " + path.string());
    }
    if (a.integer) {
      vtkNew<vtkIntArray> arr;
      arr->SetName(a.name.c_str());
      arr->SetNumberOfComponents(a.components);
      arr->SetNumberOfTuples(n);
      for (std::size_t i = 0; i < a.values.size(); ++i)
        arr->SetValue(static_cast<vtkIdType>(i), static_cast<int>(a.values[i]));
      grid->GetPointData()->AddArray(arr);
    } else {
      vtkNew<vtkDoubleArray> arr;
      arr->SetName(a.name.c_str());
      arr->SetNumberOfComponents(a.components);
      arr->SetNumberOfTuples(n);
      for (std::size_t i = 0; i < a.values.size(); ++i) arr->SetValue(static_cast<vtkIdType>(i), a.values[i]);
      grid->GetPointData()->AddArray(arr);
    }
  }
  vtkNew<vtkStringArray> legend;
  legend->SetName(kLegendName);
  for (const auto& a : cloud.arrays) {
    if (!a.unit.empty() || !a.meaning.empty()) legend->InsertNextValue(legend_line(a));
  }
  if (legend->GetNumberOfValues() > 0) grid->GetFieldData()->AddArray(legend);
  write_atomic_with(path, [&](const std::filesystem::path& tmp) {
    const QuietVtk quiet;
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
      throw OutputError("VTK could not write " + path.string() + ": " + vtk_write_error(writer->GetErrorCode()));
    }
  });
}

PointCloud read_vtu(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw OutputError("no such file: " + path.string());
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!grid || !grid->GetPoints()) throw OutputError("VTK could not read " + path.string());
  PointCloud cloud;
  const vtkIdType n = grid->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    cloud.positions.push_back({p[0], p[1]});
  }
  vtkPointData* pd = grid->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = pd->GetArray(a);
    if (!arr) continue;
    PointArray out;
    out.name = arr->GetName() ? arr->GetName() : "";
    out.components = arr->GetNumberOfComponents();
    out.integer = arr->GetDataType() == VTK_INT;
    for (vtkIdType i = 0; i < arr->GetNumberOfTuples(); ++i) {
      for (int c = 0; c < out.components; ++c) out.values.push_back(arr->GetComponent(i, c));
    }
    cloud.arrays.push_back(std::move(out));
  }
  apply_legend(grid->GetFieldData(), cloud);
  return cloud;
}

void PvdSeries::add(double time, const std::string& relative_file) {
  // A frame written again (the final frame of an interrupted run, at a step
  // that already had one) replaces its entry instead of listing it twice.
  if (!entries_.empty() && entries_.back().second == relative_file) {
    entries_.back().first = time;
  } else {
    entries_.push_back({time, relative_file});
  }
  write();
}

void PvdSeries::write() const {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const auto& [t, file] : entries_) {
    os << "    <DataSet timestep=\"" << format_real(t) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path_, os.str());
}

}  // namespace pdsim
