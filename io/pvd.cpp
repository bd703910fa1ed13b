// SPDX-License-Identifier: GPL-3.0-or-later
// ParaView collection (.pvd): a few lines of XML listing one VTU per bias
// point, the bias as its "timestep" so that ParaView's time slider walks the
// sweep.
#include <string>

#include "io/detail/curve_columns.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace {

std::string xml_attribute(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void write_pvd(const std::filesystem::path& path,
               const std::vector<std::pair<double, std::string>>& datasets) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [value, file] : datasets) {
    xml += "    <DataSet timestep=\"" + detail::format_number(value) +
           "\" group=\"\" part=\"0\" file=\"" + xml_attribute(file) + "\"/>\n";
  }
  xml +=
      "  </Collection>\n"
      "</VTKFile>\n";
  write_file_atomically(path, xml);
}

}  // namespace tessera
