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
#include "io/writers.hpp"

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

vtkNew<vtkDoubleArray> field_array(const NodeFields& fields, std::size_t f, std::size_t n_points) {
  const int components = fields.components_of(f);
  require_size(fields.values[f].size(), n_points * components, "field " + fields.names[f]);
  vtkNew<vtkDoubleArray> array;
  array->SetName(fields.names[f].c_str());
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(n_points));
  for (std::size_t i = 0; i < fields.values[f].size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), fields.values[f][i]);
  return array;
}

// Point arrays keep their plain names (psi, E, ...), which scripts and the
// ParaView calculator use; the units go in one field-data table beside
// them, "NAME [UNIT]" per field.
void add_fields(vtkUnstructuredGrid* grid, const NodeFields& fields, std::size_t n_points) {
  require_size(fields.values.size(), fields.names.size(), "field list");
  if (!fields.components.empty())
    require_size(fields.components.size(), fields.names.size(), "components");
  if (!fields.units.empty()) require_size(fields.units.size(), fields.names.size(), "units");
  vtkNew<vtkStringArray> units;
  units->SetName("units");
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    grid->GetPointData()->AddArray(field_array(fields, f, n_points));
    if (!fields.unit_of(f).empty())
      units->InsertNextValue(fields.names[f] + " [" + fields.unit_of(f) + "]");
  }
  if (units->GetNumberOfValues() > 0) grid->GetFieldData()->AddArray(units);
}

// Contacts as one point array (index into field data contact_names, -1
// elsewhere: contacts do not share nodes) and each interface as a 0/1
// point array, since a node can lie on several.
void add_node_sets(vtkUnstructuredGrid* grid, const Mesh& mesh) {
  std::vector<int> contact(mesh.points.size(), -1);
  vtkNew<vtkStringArray> names;
  names->SetName("contact_names");
  for (std::size_t c = 0; c < mesh.contacts.size(); ++c) {
    names->InsertNextValue(mesh.contacts[c].name);
    for (int v : mesh.contacts[c].nodes) contact[v] = static_cast<int>(c);
  }
  add_array<vtkIntArray>(grid->GetPointData(), "contact", contact);
  grid->GetFieldData()->AddArray(names);
  for (const NodeSet& set : interface_node_sets(mesh)) {
    std::vector<unsigned char> on(mesh.points.size(), 0);
    for (int v : set.nodes) on[v] = 1;
    add_array<vtkUnsignedCharArray>(grid->GetPointData(), ("interface " + set.name).c_str(), on);
  }
}

void add_single(vtkFieldData* data, const std::string& name, double value) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  data->AddArray(array);
}

// The bias point as one-value field-data arrays, V(c) in volts and I(c) in
// amperes (the CSV's column names), readable in ParaView's information
// panel and by a Python Annotate filter.
void add_point(vtkFieldData* data, const FieldsPoint& point) {
  require_size(point.voltages.size(), point.contacts.size(), "voltages");
  require_size(point.currents.size(), point.contacts.size(), "currents");
  vtkNew<vtkIntArray> index;
  index->SetName("point_index");
  index->InsertNextValue(point.index);
  data->AddArray(index);
  for (std::size_t c = 0; c < point.contacts.size(); ++c)
    add_single(data, "V(" + point.contacts[c] + ")", point.voltages[c]);
  for (std::size_t c = 0; c < point.contacts.size(); ++c)
    add_single(data, "I(" + point.contacts[c] + ")", point.currents[c]);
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
               const MeshFlags* flags, const FieldsPoint* point) {
  vtkNew<vtkUnstructuredGrid> grid = grid_of(mesh);
  add_array<vtkIntArray>(grid->GetCellData(), "region", mesh.tet_region);
  // With layers: each node's layer (1 nearest the interface, 0 elsewhere).
  if (!mesh.node_layer.empty())
    add_array<vtkIntArray>(grid->GetPointData(), "layer", mesh.node_layer);
  if (flags != nullptr) add_flags(grid->GetCellData(), *flags, mesh.tets.size());
  add_node_sets(grid, mesh);
  add_fields(grid, fields, mesh.points.size());
  add_region_names(grid, mesh);
  if (point != nullptr) add_point(grid->GetFieldData(), *point);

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
