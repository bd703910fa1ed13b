// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/mesh_text.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"

namespace tessera::io_detail {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// The blank-separated tokens of `s`, into `out` (reused line after line).
void split(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_blank(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
}

}  // namespace

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string shown(token.substr(0, kMax));
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return "'" + shown + (token.size() > kMax ? "...'" : "'");
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::string plural(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

MeshText::MeshText(const std::filesystem::path& path, char comment)
    : path_(path), comment_(comment) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError(path.string() + ": is a directory, not a mesh file");
  // Checked before opening: opening a FIFO would wait for a writer forever.
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw IoError(path.string() + ": not a regular file (a FIFO or device), not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open: " + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  content_ = content.str();
}

bool MeshText::next() {
  while (pos_ < content_.size()) {
    std::size_t end = content_.find('\n', pos_);
    if (end == std::string::npos) end = content_.size();
    std::string_view raw(content_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (comment_ != 0) {
      const std::size_t c = raw.find(comment_);
      if (c != std::string_view::npos) {
        if (trim(raw.substr(0, c)).empty()) comments_.emplace_back(trim(raw.substr(c + 1)));
        raw = raw.substr(0, c);
      }
    }
    text_ = trim(raw);
    split(text_, tokens_);
    if (!tokens_.empty()) return true;
  }
  text_ = {};
  tokens_.clear();
  return false;
}

void MeshText::require_next(const std::string& what) {
  // At the end, line_ is the file's last line, after which the record is missing.
  if (!next()) fail("unexpected end of file: expected " + what + " (truncated file?)");
}

void MeshText::expect_size(std::size_t n, const std::string& what) const {
  if (tokens_.size() != n)
    fail("a " + what + " line has " + plural(n, "value") + ", found " +
         std::to_string(tokens_.size()));
}

void MeshText::expect_at_least(std::size_t n, const std::string& what) const {
  if (tokens_.size() < n)
    fail("a " + what + " line has at least " + plural(n, "value") + ", found " +
         std::to_string(tokens_.size()));
}

long long MeshText::integer(std::size_t i, const std::string& what) const {
  if (i >= tokens_.size()) fail("missing " + what);
  const std::string_view t = tokens_[i];
  long long value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec == std::errc::result_out_of_range) fail(what + " " + quote_token(t) + " is out of range");
  if (ec != std::errc() || end != t.data() + t.size())
    fail(what + ": " + quote_token(t) + " is not an integer");
  return value;
}

long long MeshText::integer_in(std::size_t i, long long lo, long long hi,
                               const std::string& what) const {
  const long long value = integer(i, what);
  if (value < lo || value > hi)
    fail(what + " " + std::to_string(value) + " is outside [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  return value;
}

double MeshText::real(std::size_t i, const std::string& what) const {
  if (i >= tokens_.size()) fail("missing " + what);
  std::string_view t = tokens_[i];
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars rejects a leading '+'
  double value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
    fail(what + ": " + quote_token(tokens_[i]) + " is not a finite number");
  return value;
}

void MeshText::fail(const std::string& message) const {
  // An empty file has no line 0 to point at; its first line is where content was expected.
  throw IoError(path_.string() + ":" + std::to_string(std::max(line_, 1)) + ": " + message);
}

void MeshText::fail_file(const std::string& message) const {
  throw IoError(path_.string() + ": " + message);
}

}  // namespace tessera::io_detail
