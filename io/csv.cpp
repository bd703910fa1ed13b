// SPDX-License-Identifier: GPL-3.0-or-later
// DIR/<sweep>.csv, appended and flushed point by point so that a crash loses
// at most the point in progress, and reopened for append on --resume.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "io/detail/curve_columns.hpp"
#include "io/run_state.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string line;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) line += ',';
    line += items[i];
  }
  return line;
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

// Resuming onto a curve of another device (other contacts, other order)
// would silently mix columns; refuse instead.
void check_header(const std::filesystem::path& path, const std::string& content,
                  const std::string& header) {
  const std::string first_line = content.substr(0, content.find('\n'));
  if (first_line != header) {
    throw IoError(path.string() + ": cannot append: its header '" + first_line +
                  "' differs from the expected '" + header + "'");
  }
}

// A crash during a write can leave a last row without its newline; that row
// is the point in progress, so it is dropped and recomputed on resume.
// Returns true when the file ends in the header without a newline.
bool drop_incomplete_row(const std::filesystem::path& path, const std::string& content) {
  if (content.empty() || content.back() == '\n') return false;
  const auto last_newline = content.rfind('\n');
  if (last_newline == std::string::npos) return true;
  std::error_code ec;
  std::filesystem::resize_file(path, last_newline + 1, ec);
  if (ec) throw IoError("cannot truncate " + path.string() + ": " + ec.message());
  return false;
}

}  // namespace

CsvCurveWriter::CsvCurveWriter(const std::filesystem::path& path,
                               const std::vector<std::string>& contacts, bool append)
    : path_(path) {
  const std::string header = join(detail::curve_columns(contacts));
  std::error_code ec;
  const bool resume = append && std::filesystem::file_size(path, ec) > 0 && !ec;
  if (resume) {
    const std::string content = read_whole_file(path);
    check_header(path, content, header);
    const bool header_lacks_newline = drop_incomplete_row(path, content);
    out_.open(path, std::ios::binary | std::ios::app);
    if (out_ && header_lacks_newline) out_ << '\n';
  } else {
    out_.open(path, std::ios::binary | std::ios::trunc);
    if (out_) out_ << header << '\n';
  }
  out_.flush();
  if (!out_) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
}

void truncate_curve_csv(const std::filesystem::path& path, const std::vector<std::string>& contacts,
                        long rows) {
  const std::string content = read_whole_file(path);
  check_header(path, content, join(detail::curve_columns(contacts)));
  std::size_t end = 0;
  for (long line = 0; line <= rows; ++line) {  // the header, then `rows` rows
    const std::size_t newline = content.find('\n', end);
    if (newline == std::string::npos)
      throw IoError(path.string() + ": holds " + std::to_string(line > 0 ? line - 1 : 0) +
                    " complete rows, but the saved state says " + std::to_string(rows) +
                    " were written; rerun with --overwrite");
    end = newline + 1;
  }
  if (end == content.size()) return;
  std::error_code ec;
  std::filesystem::resize_file(path, end, ec);
  if (ec) throw IoError("cannot truncate " + path.string() + ": " + ec.message());
}

void CsvCurveWriter::append(const BiasPoint& point) {
  std::string line;
  for (double value : detail::curve_row(point, point.voltages.size())) {
    if (!line.empty()) line += ',';
    line += detail::format_number(value);
  }
  line += '\n';
  // One write per row, then a flush: the row is on disk (in the OS's cache)
  // before the solver moves to the next point.
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
  if (!out_) throw IoError("cannot append to " + path_.string() + ": " + std::strerror(errno));
}

}  // namespace tessera
