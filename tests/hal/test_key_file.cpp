// hal/linux/key_file: the key file is read only when it is exactly what it must be.
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hal/linux/key_file.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::hal;

namespace {

std::string write_key_file(const std::string& name, const std::string& content, mode_t mode) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::remove(path.c_str());
  std::ofstream(path, std::ios::binary) << content;
  CHECK_EQUAL(0, ::chmod(path.c_str(), mode));
  return path;
}

const char* kDigits = "2b7e151628aed2a6abf7158809cf4f3c";

}  // namespace

TEST_GROUP(KeyFile){};

TEST(KeyFile, ThirtyTwoDigitsOwnerOnlyWithOrWithoutANewlineGiveTheKey) {
  for (const std::string content : {std::string(kDigits), std::string(kDigits) + "\n",
                                    std::string("2B7E151628AED2A6ABF7158809CF4F3C")}) {
    const std::string path = write_key_file("auv_key_ok", content, 0600);
    const KeyFileResult r = load_key_file(path.c_str());
    CHECK(r.status == KeyFileStatus::kOk);
    CHECK_EQUAL(0x2bu, unsigned(r.key[0]));
    CHECK_EQUAL(0xa6u, unsigned(r.key[7]));
    CHECK_EQUAL(0x3cu, unsigned(r.key[15]));
    std::remove(path.c_str());
  }
}

TEST(KeyFile, MissingWronglySizedOrBadDigitsAreRefusedWithAZeroKey) {
  CHECK(load_key_file("/nonexistent/auv.key").status == KeyFileStatus::kMissing);
  const struct {
    std::string content;
    KeyFileStatus expected;
  } cases[] = {
      {"", KeyFileStatus::kBadSize},
      {std::string(kDigits).substr(0, 31), KeyFileStatus::kBadSize},
      {std::string(kDigits) + "0", KeyFileStatus::kBadSize},
      {std::string(kDigits) + "\n\n", KeyFileStatus::kBadSize},
      {std::string(kDigits) + " ", KeyFileStatus::kBadSize},
      {"2b7e151628aed2a6abf7158809cf4f3g", KeyFileStatus::kBadDigit},
      {"0x7e151628aed2a6abf7158809cf4f3c", KeyFileStatus::kBadDigit},
      {std::string(kDigits) + " 256", KeyFileStatus::kBadId},
      {std::string(kDigits) + " 1a", KeyFileStatus::kBadId},
      {std::string(kDigits) + " -1\n", KeyFileStatus::kBadId},
      {std::string(kDigits) + "  1", KeyFileStatus::kBadId},
      {std::string(kDigits) + " 1000", KeyFileStatus::kBadId},
      {std::string(kDigits) + "\t1", KeyFileStatus::kBadSize},
  };
  for (const auto& c : cases) {
    const std::string path = write_key_file("auv_key_bad", c.content, 0600);
    const KeyFileResult r = load_key_file(path.c_str());
    CHECK_TEXT(r.status == c.expected, ("content: \"" + c.content + "\"").c_str());
    for (auto b : r.key) {
      CHECK_EQUAL(0u, unsigned(b));
    }
    std::remove(path.c_str());
  }
}

TEST(KeyFile, AFileOthersMayReadOrWriteIsRefused) {
  for (mode_t mode : {0640, 0604, 0660, 0602, 0644}) {
    const std::string path = write_key_file("auv_key_exposed", kDigits, mode);
    const KeyFileResult r = load_key_file(path.c_str());
    CHECK(r.status == KeyFileStatus::kExposed);
    std::remove(path.c_str());
  }
}

TEST(KeyFile, ADirectoryIsNotAKeyFileAndEveryStatusIsDescribed) {
  CHECK(load_key_file(std::filesystem::temp_directory_path().c_str()).status ==
            KeyFileStatus::kNotRegular ||
        load_key_file(std::filesystem::temp_directory_path().c_str()).status ==
            KeyFileStatus::kExposed);
  const std::string dir = (std::filesystem::temp_directory_path() / "auv_key_dir").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directory(dir);
  CHECK_EQUAL(0, ::chmod(dir.c_str(), 0700));
  CHECK(load_key_file(dir.c_str()).status == KeyFileStatus::kNotRegular);
  std::filesystem::remove_all(dir);
  for (int s = 0; s <= static_cast<int>(KeyFileStatus::kBadId); ++s) {
    const std::string text = describe(static_cast<KeyFileStatus>(s));
    CHECK(text.size() > 8);
    CHECK(text.find("unknown") == std::string::npos);
  }
}

TEST(KeyFile, AKeyIdAfterASpaceIsReadAndAbsentMeansZero) {
  const struct {
    std::string content;
    unsigned id;
  } cases[] = {
      {std::string(kDigits), 0},           {std::string(kDigits) + " 0", 0},
      {std::string(kDigits) + " 7\n", 7},  {std::string(kDigits) + " 255", 255},
      {std::string(kDigits) + " 042", 42},
  };
  for (const auto& c : cases) {
    const std::string path = write_key_file("auv_key_id", c.content, 0600);
    const KeyFileResult r = load_key_file(path.c_str());
    CHECK(r.status == KeyFileStatus::kOk);
    CHECK_EQUAL(c.id, unsigned(r.id));
    CHECK_EQUAL(0x2bu, unsigned(r.key[0]));
    std::remove(path.c_str());
  }
}

TEST(KeyFile, ARotatedKeyReplacesTheFileOwnerOnlyAndReadsBack) {
  const std::string path = write_key_file("auv_key_rotated", kDigits, 0600);
  std::array<std::uint8_t, kBusKeyBytes> next{};
  for (std::size_t i = 0; i < next.size(); ++i) {
    next[i] = static_cast<std::uint8_t>(0xF0 + i);
  }
  for (unsigned id : {1u, 10u, 99u, 100u, 255u}) {
    KeyFileStore store(path.c_str());
    CHECK(store.store(next, static_cast<std::uint8_t>(id)) == KeyStoreStatus::kOk);
    const KeyFileResult r = load_key_file(path.c_str());
    CHECK(r.status == KeyFileStatus::kOk);
    CHECK_EQUAL(id, unsigned(r.id));
    for (std::size_t i = 0; i < next.size(); ++i) {
      CHECK_EQUAL(unsigned(next[i]), unsigned(r.key[i]));
    }
    struct stat info {};
    CHECK_EQUAL(0, ::stat(path.c_str(), &info));
    CHECK_EQUAL(0600u, unsigned(info.st_mode & 0777));
  }
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::remove(path.c_str());
  // A folder that does not exist: nothing is stored, and the caller is told.
  KeyFileStore nowhere("/nonexistent/folder/auv.key");
  CHECK(nowhere.store(next, 1) == KeyStoreStatus::kIoError);
}
