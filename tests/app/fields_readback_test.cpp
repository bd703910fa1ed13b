// SPDX-License-Identifier: GPL-3.0-or-later
// `tessera run` on the pn diode, the new fields read back as a user would:
// results.h5 with the HDF5 library, the VTU with VTK's reader. The current
// density, sliced by planes across the bar as ParaView's Slice and
// Integrate Variables would, must give the terminal current.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

template <typename T>
std::vector<T> read_h5(hid_t file, const std::string& path, hid_t type) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<T> out(H5Sget_simple_extent_npoints(space));
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
  H5Sclose(space);
  H5Dclose(set);
  return out;
}

double read_h5_scalar_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " " << name;
  double value = std::nan("");
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(a);
  }
  return value;
}

std::string read_h5_string_attribute(hid_t file, const std::string& object,
                                     const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << " " << name;
  if (a < 0) return "";
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* text = nullptr;
  H5Aread(a, type, &text);
  std::string out = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

using P3 = std::array<double, 3>;

/// ∫ v·x̂ over the plane x = x0 (µm² × v's units), with v linear in each
/// tetrahedron between its node values: each cut polygon (triangle or
/// quadrilateral) fanned into triangles, each the mean of its corners
/// times its area, exact for linear data.
double plane_integral(const std::vector<double>& points, const std::vector<int>& tets,
                      const std::vector<double>& vec, double x0) {
  double total = 0;
  for (std::size_t t = 0; t + 3 < tets.size(); t += 4) {
    std::vector<std::pair<P3, double>> cut;  // (y, z, -) and value
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = tets[t + i], b = tets[t + j];
        const double da = points[3 * a] - x0, db = points[3 * b] - x0;
        if ((da < 0) == (db < 0)) continue;
        const double s = da / (da - db);
        P3 p{};
        for (int c = 0; c < 3; ++c)
          p[c] = points[3 * a + c] + s * (points[3 * b + c] - points[3 * a + c]);
        cut.push_back({p, vec[3 * a] + s * (vec[3 * b] - vec[3 * a])});
      }
    if (cut.size() < 3) continue;
    P3 centre{};
    for (const auto& [p, v] : cut)
      for (int c = 0; c < 3; ++c) centre[c] += p[c] / cut.size();
    std::sort(cut.begin(), cut.end(), [&](const auto& u, const auto& w) {
      return std::atan2(u.first[2] - centre[2], u.first[1] - centre[1]) <
             std::atan2(w.first[2] - centre[2], w.first[1] - centre[1]);
    });
    for (std::size_t k = 1; k + 1 < cut.size(); ++k) {
      const P3 &p0 = cut[0].first, &p1 = cut[k].first, &p2 = cut[k + 1].first;
      const double area =
          0.5 * std::abs((p1[1] - p0[1]) * (p2[2] - p0[2]) - (p2[1] - p0[1]) * (p1[2] - p0[2]));
      total += area * (cut[0].second + cut[k].second + cut[k + 1].second) / 3;
    }
  }
  return total;
}

class DiodeFields : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_dir("pn_fields");
    result_ = test::run_tessera("run " + test::deck_path("pn_diode.toml") + " -o " + dir_.string() +
                                " --set sweep.forward.step=0.35");
  }
  static fs::path dir_;
  static test::CommandResult result_;
};
fs::path DiodeFields::dir_;
test::CommandResult DiodeFields::result_;

TEST_F(DiodeFields, CurrentDensityIntegratesToTheTerminalCurrentOnEveryCrossSection) {
  ASSERT_EQ(result_.status, 0) << result_.output;
  const hid_t file = H5Fopen((dir_ / "results.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto points = read_h5<double>(file, "/mesh/points", H5T_NATIVE_DOUBLE);
  const auto tets = read_h5<int>(file, "/mesh/tetrahedra", H5T_NATIVE_INT);
  for (const char* group : {"/fields/forward/00001", "/fields/forward/00002"}) {
    const double current = read_h5_scalar_attribute(file, group, "I(anode)");
    const auto J = read_h5<double>(file, std::string(group) + "/J", H5T_NATIVE_DOUBLE);
    const auto Jn = read_h5<double>(file, std::string(group) + "/Jn", H5T_NATIVE_DOUBLE);
    const auto Jp = read_h5<double>(file, std::string(group) + "/Jp", H5T_NATIVE_DOUBLE);
    ASSERT_EQ(J.size(), points.size());
    EXPECT_EQ(read_h5_string_attribute(file, std::string(group) + "/J", "units"), "A/cm^2");
    ASSERT_GT(current, 1e-14) << group;
    // Planes off the grid lines: the p side, at the junction, the n side.
    for (double x0 : {3.03, 9.9987, 10.0021, 16.41}) {
      const double integral = plane_integral(points, tets, J, x0) * 1e-8;  // µm² -> cm²
      const double n_part = plane_integral(points, tets, Jn, x0) * 1e-8;
      const double p_part = plane_integral(points, tets, Jp, x0) * 1e-8;
      std::printf(
          "%s x = %g um: integral of J %.6g A, I(anode) %.6g A, error %.2e"
          " (Jn %.4g A, Jp %.4g A)\n",
          group, x0, integral, current, integral / current - 1, n_part, p_part);
      EXPECT_NEAR(integral, current, 0.01 * current) << group << " x0 = " << x0;
      EXPECT_NEAR(n_part + p_part, integral, 1e-9 * current);
    }
  }
  H5Fclose(file);
}

TEST_F(DiodeFields, VtuHoldsVectorsUnitsBiasAndNamedSets) {
  ASSERT_EQ(result_.status, 0) << result_.output;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir_ / "fields" / "forward_2.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_GT(grid->GetNumberOfPoints(), 0);
  for (const char* name : {"E", "Jn", "Jp", "J"}) {
    vtkDataArray* a = grid->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), 3) << name;
  }
  for (const char* name : {"psi", "n", "p", "net_doping", "phi_n", "phi_p", "Ec", "Ev", "R", "mu_n",
                           "mu_p", "rho", "contact"})
    EXPECT_NE(grid->GetPointData()->GetArray(name), nullptr) << name;
  auto* units = vtkStringArray::SafeDownCast(grid->GetFieldData()->GetAbstractArray("units"));
  ASSERT_NE(units, nullptr);
  EXPECT_EQ(units->GetNumberOfValues(), 16);
  EXPECT_EQ(units->GetValue(4), "E [V/cm]");
  vtkDataArray* bias = grid->GetFieldData()->GetArray("V(anode)");
  ASSERT_NE(bias, nullptr);
  EXPECT_DOUBLE_EQ(bias->GetTuple1(0), 0.7);
  // The built-in field points from the n side (x > 10 µm) to the p side.
  vtkDataArray* E = grid->GetPointData()->GetArray("E");
  double peak = 0;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    peak = std::min(peak, E->GetComponent(i, 0));
  EXPECT_LT(peak, -1e3);
  // The quasi-Fermi levels of a forward diode: phi_p at the anode's bias,
  // phi_n at the cathode's, V apart across the junction.
  vtkDataArray* phi_n = grid->GetPointData()->GetArray("phi_n");
  vtkDataArray* phi_p = grid->GetPointData()->GetArray("phi_p");
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
    double x[3];
    grid->GetPoint(i, x);
    if (std::abs(x[0] - 10.0) < 0.01) {
      EXPECT_NEAR(phi_p->GetTuple1(i) - phi_n->GetTuple1(i), 0.7, 0.02);
    }
  }
}

}  // namespace
}  // namespace tessera
