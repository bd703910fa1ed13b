// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Line-by-line reading of the text mesh formats (Gmsh .msh, TetGen
// .node/.ele/.face). Every record of those formats is one line, so reading
// by lines lets a reader skip what it does not need and name the line of
// every problem: each failure is an IoError "FILE:LINE: what was wrong".
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tessera::io_detail {

class MeshText {
 public:
  /// Reads the whole file. `comment` (0: none) starts a comment that runs
  /// to the end of the line. Throws IoError if the file cannot be read.
  MeshText(const std::filesystem::path& path, char comment = 0);

  /// Moves to the next line holding a token; false at the end of the file.
  bool next();
  /// As next(), but the end of the file is an error: "expected `what`".
  void require_next(const std::string& what);

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t size() const { return tokens_.size(); }
  std::string_view token(std::size_t i) const { return tokens_.at(i); }
  /// The current line without its comment and surrounding blanks.
  std::string_view text() const { return text_; }
  int line() const { return line_; }
  const std::filesystem::path& path() const { return path_; }
  /// Full-line comments met so far, without the comment character.
  const std::vector<std::string>& comments() const { return comments_; }

  /// Fails unless the line has exactly `n` tokens ("a WHAT line").
  void expect_size(std::size_t n, const std::string& what) const;
  void expect_at_least(std::size_t n, const std::string& what) const;

  /// Token i as an integer / a finite real; `what` names it in messages.
  long long integer(std::size_t i, const std::string& what) const;
  /// As integer(), and in [lo, hi].
  long long integer_in(std::size_t i, long long lo, long long hi, const std::string& what) const;
  double real(std::size_t i, const std::string& what) const;

  /// Throws IoError "FILE:LINE: message" for the current line.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws IoError "FILE: message", for problems of no single line.
  [[noreturn]] void fail_file(const std::string& message) const;

 private:
  std::filesystem::path path_;
  std::string content_;
  std::size_t pos_ = 0;
  char comment_ = 0;
  int line_ = 0;
  std::string_view text_;
  std::vector<std::string_view> tokens_;
  std::vector<std::string> comments_;
};

/// Appends the shortest text that reads back as exactly `value`, as the
/// mesh and PLC writers need (no precision lost in a round trip).
void append_number(std::string& out, double value);

/// "3 values", "1 value": a count with its noun, for messages.
std::string plural(std::size_t n, const std::string& noun);

/// A token quoted for a message, cut short and with control bytes masked,
/// so that a line of a binary file stays readable.
std::string quote_token(std::string_view token);

}  // namespace tessera::io_detail
