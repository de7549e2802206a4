// Writes a file so that it appears complete or not at all: the content goes to a
// temporary file beside the target, which is renamed onto the target on commit().
// Destroyed without commit() (an error, an exception), the temporary is removed.
#pragma once

#include <fstream>
#include <string>

namespace auv::sim {

class AtomicFile {
 public:
  /// Opens "<dir>/.<name>.partial"; ok() tells whether that worked.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] bool ok() const { return static_cast<bool>(stream_); }
  [[nodiscard]] std::ofstream& stream() { return stream_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  /// Flushes, closes and renames onto the target. False (and the target untouched) on error.
  [[nodiscard]] bool commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace auv::sim
