// Replaces a small file so that a power cut leaves the old content or the new one, never a
// torn mix: the bytes go to PATH.tmp (mode 0600), fsynced, renamed over PATH, and the folder
// fsynced. For the freshness file and the key file. No heap (the firmware rules): the paths
// live in the object, PATH at most kMaxPathBytes - 5 characters.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace auv::hal {

class FileReplacer {
 public:
  static constexpr std::size_t kMaxPathBytes = 256;

  /// A path too long (or empty) leaves the replacer unusable: replace() then fails.
  explicit FileReplacer(const char* path);
  [[nodiscard]] bool usable() const { return usable_; }
  [[nodiscard]] const char* path() const { return path_.data(); }

  enum class Result : std::uint8_t {
    kFailed,    ///< PATH unchanged
    kReplaced,  ///< PATH holds the new bytes, but the folder's fsync failed (not durable)
    kDurable,   ///< PATH holds the new bytes and survives a power cut
  };
  [[nodiscard]] Result replace(const std::uint8_t* data, std::size_t size) const;

 private:
  std::array<char, kMaxPathBytes> path_{};       ///< PATH, NUL-terminated
  std::array<char, kMaxPathBytes> temporary_{};  ///< PATH.tmp
  std::array<char, kMaxPathBytes> directory_{};  ///< the folder holding PATH
  bool usable_ = false;
};

}  // namespace auv::hal
