// A freshness store that fails in a chosen way, for the tests of what a receiver or a
// sender does when its store cannot be read or written (docs/security.md: the stream stops).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/freshness_store.hpp"

namespace auv::test {

class FailingFreshnessStore final : public hal::FreshnessStore {
 public:
  FailingFreshnessStore(hal::FreshnessStatus on_load, hal::FreshnessStatus on_store)
      : on_load_(on_load), on_store_(on_store) {}

  hal::FreshnessStatus load(std::size_t, std::uint64_t&) override { return on_load_; }
  hal::FreshnessStatus store(std::size_t, std::uint64_t) override { return on_store_; }

 private:
  hal::FreshnessStatus on_load_;
  hal::FreshnessStatus on_store_;
};

}  // namespace auv::test
