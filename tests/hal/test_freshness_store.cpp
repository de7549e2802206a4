// hal/: the freshness stores, in RAM and in a file; the file one across a "reboot" (a new
// object over the same file), against a corrupted file and an unwritable folder.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hal/linux/file_freshness_store.hpp"
#include "hal/loopback/ram_freshness_store.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::hal;

namespace {

std::string fresh_path(const char* name) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::remove(path.c_str());
  std::remove((path + ".tmp").c_str());
  return path;
}

void check_store_and_load(FreshnessStore& store) {
  std::uint64_t v = 99;
  CHECK(store.load(0, v) == FreshnessStatus::kMissing);  // never "0 is fine"
  CHECK_EQUAL(99u, v);
  CHECK(store.store(0, 0x0123456789abcdefull) == FreshnessStatus::kOk);
  CHECK(store.store(7, 42) == FreshnessStatus::kOk);
  CHECK(store.load(0, v) == FreshnessStatus::kOk);
  CHECK(v == 0x0123456789abcdefull);
  CHECK(store.load(7, v) == FreshnessStatus::kOk);
  CHECK_EQUAL(42u, v);
  CHECK(store.load(3, v) == FreshnessStatus::kMissing);
  CHECK(store.load(kMaxFreshnessSenders, v) == FreshnessStatus::kBadSender);
  CHECK(store.store(kMaxFreshnessSenders, 1) == FreshnessStatus::kBadSender);
}

}  // namespace

TEST_GROUP(FreshnessStore){};

TEST(FreshnessStore, RamStoresEachSenderApartAndCountsWrites) {
  RamFreshnessStore ram;
  check_store_and_load(ram);
  CHECK_EQUAL(2u, ram.writes());
}

TEST(FreshnessStore, FileStoresEachSenderApartAndSurvivesAReboot) {
  const std::string path = fresh_path("auv_freshness_ok");
  {
    FileFreshnessStore file(path.c_str());
    CHECK_TRUE(file.usable());
    check_store_and_load(file);
  }
  FileFreshnessStore after_reboot(path.c_str());
  std::uint64_t v = 0;
  CHECK(after_reboot.load(0, v) == FreshnessStatus::kOk);
  CHECK(v == 0x0123456789abcdefull);
  CHECK(after_reboot.load(7, v) == FreshnessStatus::kOk);
  CHECK_EQUAL(42u, v);
  CHECK(after_reboot.load(1, v) == FreshnessStatus::kMissing);
  CHECK_EQUAL(FileFreshnessStore::kFileBytes, std::filesystem::file_size(path));
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  // Owner only: what it holds tells an attacker which freshness values are still to come.
  const auto perms = std::filesystem::status(path).permissions();
  CHECK((perms & (std::filesystem::perms::group_all | std::filesystem::perms::others_all)) ==
        std::filesystem::perms::none);
  std::remove(path.c_str());
}

TEST(FreshnessStore, ACorruptedFileIsReportedAndNeverOverwritten) {
  const std::string path = fresh_path("auv_freshness_corrupt");
  {
    FileFreshnessStore file(path.c_str());
    CHECK(file.store(2, 1000) == FreshnessStatus::kOk);
  }
  std::vector<char> bytes(FileFreshnessStore::kFileBytes);
  std::ifstream(path, std::ios::binary).read(bytes.data(), std::streamsize(bytes.size()));
  for (const std::size_t at : {std::size_t{0}, std::size_t{5}, 8 + 24 * std::size_t{2} + 9}) {
    std::vector<char> broken = bytes;
    broken[at] = static_cast<char>(broken[at] ^ 0x10);
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(broken.data(), std::streamsize(broken.size()));
    FileFreshnessStore file(path.c_str());
    std::uint64_t v = 0;
    CHECK(file.load(2, v) == FreshnessStatus::kCorrupt);
    CHECK(file.store(2, 2000) == FreshnessStatus::kCorrupt);
    std::vector<char> after(broken.size());
    std::ifstream(path, std::ios::binary).read(after.data(), std::streamsize(after.size()));
    CHECK(after == broken);  // left for the operator to look at
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), 100);  // short
  FileFreshnessStore truncated(path.c_str());
  std::uint64_t v = 0;
  CHECK(truncated.load(2, v) == FreshnessStatus::kCorrupt);
  std::remove(path.c_str());
}

TEST(FreshnessStore, AnUnwritableFolderOrAnUnusablePathIsAnIoError) {
  FileFreshnessStore nowhere("/nonexistent-folder/auv_freshness");
  std::uint64_t v = 0;
  CHECK(nowhere.load(0, v) == FreshnessStatus::kMissing);
  CHECK(nowhere.store(0, 1) == FreshnessStatus::kIoError);
  FileFreshnessStore empty("");
  CHECK_FALSE(empty.usable());
  CHECK(empty.load(0, v) == FreshnessStatus::kIoError);
  const std::string long_path(FileFreshnessStore::kMaxPathBytes, 'x');
  FileFreshnessStore too_long(long_path.c_str());
  CHECK_FALSE(too_long.usable());
  CHECK(too_long.store(0, 1) == FreshnessStatus::kIoError);
}
