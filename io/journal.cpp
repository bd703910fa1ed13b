// SPDX-License-Identifier: GPL-3.0-or-later
// DIR/journal/<sweep>.states: fixed-size records, (index, state) as raw
// doubles, appended and flushed per point; cut to the committed count on
// resume, like the CSV.
#include <cerrno>
#include <cstring>
#include <system_error>

#include "io/run_state.hpp"

namespace tessera {

namespace {

std::uintmax_t record_bytes(std::size_t n_state) {
  return (n_state + 1) * sizeof(double);
}

}  // namespace

StateJournal::StateJournal(const std::filesystem::path& path, std::size_t n_state, long rows,
                           bool resume)
    : path_(path), n_state_(n_state) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw IoError("cannot create " + path.parent_path().string() + ": " + ec.message());
  if (resume) {
    const std::uintmax_t want = static_cast<std::uintmax_t>(rows) * record_bytes(n_state);
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size < want)
      throw IoError(path.string() +
                    ": holds fewer points than the saved state says were written; "
                    "rerun with --overwrite");
    std::filesystem::resize_file(path, want, ec);
    if (ec) throw IoError("cannot truncate " + path.string() + ": " + ec.message());
    out_.open(path, std::ios::binary | std::ios::app);
  } else {
    out_.open(path, std::ios::binary | std::ios::trunc);
  }
  if (!out_) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
}

void StateJournal::append(int index, const std::vector<double>& state) {
  if (state.size() != n_state_)
    throw std::logic_error("StateJournal::append: state of the wrong size");
  const double i = index;
  out_.write(reinterpret_cast<const char*>(&i), sizeof i);
  out_.write(reinterpret_cast<const char*>(state.data()),
             static_cast<std::streamsize>(state.size() * sizeof(double)));
  out_.flush();
  if (!out_) throw IoError("cannot append to " + path_.string() + ": " + std::strerror(errno));
}

std::vector<std::pair<int, std::vector<double>>> StateJournal::read_all() const {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw IoError("cannot read " + path_.string() + ": " + std::strerror(errno));
  std::vector<std::pair<int, std::vector<double>>> records;
  double index = 0;
  while (in.read(reinterpret_cast<char*>(&index), sizeof index)) {
    std::vector<double> state(n_state_);
    if (!in.read(reinterpret_cast<char*>(state.data()),
                 static_cast<std::streamsize>(n_state_ * sizeof(double))))
      throw IoError(path_.string() + ": ends inside a record");
    records.emplace_back(static_cast<int>(index), std::move(state));
  }
  return records;
}

}  // namespace tessera
