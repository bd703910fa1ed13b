// SPDX-License-Identifier: GPL-3.0-or-later
// VTU (VTK XML unstructured grid) of a mesh with node fields, for ParaView.
// Coordinates are in µm, as in the Mesh.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "io/detail/atomic.hpp"
#include "io/io.hpp"

namespace tessera {
namespace {

// A size mismatch is a programming error, but writing past an array would
// be worse than stopping, so it is checked in every build.
void require_size(std::size_t size, std::size_t expected, const std::string& what) {
  if (size != expected) {
    throw std::invalid_argument("write_vtu: " + what + " has " + std::to_string(size) +
                                " values, expected " + std::to_string(expected));
  }
}

vtkNew<vtkUnstructuredGrid> grid_of(const Mesh& mesh) {
  require_size(mesh.tet_region.size(), mesh.tets.size(), "tet_region");
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(static_cast<vtkIdType>(mesh.tets.size()));
  for (const Tet& t : mesh.tets) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  return grid;
}

template <typename Array, typename T>
void add_array(vtkDataSetAttributes* data, const char* name, const std::vector<T>& values) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  data->AddArray(array);
}

// Region names as field data, so that the integer `region` can be read
// without the deck at hand.
void add_region_names(vtkUnstructuredGrid* grid, const Mesh& mesh) {
  vtkNew<vtkStringArray> names;
  names->SetName("region_names");
  for (const auto& r : mesh.regions) names->InsertNextValue(r.name);
  grid->GetFieldData()->AddArray(names);
}

// A verifier may leave some flags unfilled; those arrays are skipped.
void add_flags(vtkCellData* cells, const MeshFlags& flags, std::size_t n_tets) {
  auto add_bytes = [&](const char* name, const std::vector<unsigned char>& v) {
    if (v.empty()) return;
    require_size(v.size(), n_tets, name);
    add_array<vtkUnsignedCharArray>(cells, name, v);
  };
  auto add_doubles = [&](const char* name, const std::vector<double>& v) {
    if (v.empty()) return;
    require_size(v.size(), n_tets, name);
    add_array<vtkDoubleArray>(cells, name, v);
  };
  add_bytes("non_delaunay", flags.non_delaunay);
  add_bytes("circumcenter_outside", flags.circumcenter_outside);
  add_bytes("face_circumcenter_outside", flags.face_circumcenter_outside);
  add_bytes("negative_coupling", flags.negative_coupling);
  add_doubles("radius_edge_ratio", flags.radius_edge_ratio);
  add_doubles("min_dihedral_deg", flags.min_dihedral_deg);
}

void add_fields(vtkPointData* data, const NodeFields& fields, std::size_t n_points) {
  require_size(fields.values.size(), fields.names.size(), "field list");
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    require_size(fields.values[f].size(), n_points, "field " + fields.names[f]);
    add_array<vtkDoubleArray>(data, fields.names[f].c_str(), fields.values[f]);
  }
}

// vtkErrorCode's own GetStringFromErrorCode lives in a VTK module the build
// does not link; codes below FirstVTKErrorCode are errno values.
std::string vtk_error_text(unsigned long code) {
  switch (code) {
    case vtkErrorCode::CannotOpenFileError:
      return "cannot open the file";
    case vtkErrorCode::OutOfDiskSpaceError:
      return "out of disk space";
    case vtkErrorCode::NoError:
      return "the VTK writer failed";
    default:
      if (code < vtkErrorCode::FirstVTKErrorCode) return std::strerror(static_cast<int>(code));
      return "VTK error " + std::to_string(code);
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const Mesh& mesh, const NodeFields& fields,
               const MeshFlags* flags) {
  vtkNew<vtkUnstructuredGrid> grid = grid_of(mesh);
  add_array<vtkIntArray>(grid->GetCellData(), "region", mesh.tet_region);
  // With layers: each node's layer (1 nearest the interface, 0 elsewhere).
  if (!mesh.node_layer.empty())
    add_array<vtkIntArray>(grid->GetPointData(), "layer", mesh.node_layer);
  if (flags != nullptr) add_flags(grid->GetCellData(), *flags, mesh.tets.size());
  add_fields(grid->GetPointData(), fields, mesh.points.size());
  add_region_names(grid, mesh);

  // Checked here rather than left to VTK, which would print its pipeline
  // error to stderr before failing.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) {
    throw IoError("cannot write " + path.string() + ": " + dir.string() + " is not a directory");
  }
  detail::TemporaryFile temporary(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(temporary.path().c_str());
  writer->SetInputData(grid);
  if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError) {
    throw IoError("cannot write " + path.string() + ": " + vtk_error_text(writer->GetErrorCode()));
  }
  temporary.commit();
}

}  // namespace tessera
