// Reading TOML with errors that name the file, the key and the problem: the first mistake
// is kept, later reads go on with their defaults so the caller can check once at the end.
#pragma once

#include <toml++/toml.h>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "firmware/core/guidance/ned.hpp"

namespace auv::sim::toml_reader {

// Collects the first error with the key it belongs to.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  void fail(const std::string& key, const std::string& what) {
    if (error_.empty()) {
      error_ = file_ + ": " + key + ": " + what;
    }
  }

  // A number (integer or float) at `key` in `table`; `required` or the default.
  double number(const toml::table& table, const std::string& prefix, const char* key,
                double fallback, bool required = false) {
    const toml::node* node = table.get(key);
    const std::string full = prefix + key;
    if (node == nullptr) {
      if (required)
        fail(full, "missing (a number is required)");
      return fallback;
    }
    if (const auto v = node->value<double>();
        v && (node->is_floating_point() || node->is_integer())) {
      if (!std::isfinite(*v))
        fail(full, "must be a finite number");
      return *v;
    }
    fail(full, std::string("must be a number, not ") + type_name(*node));
    return fallback;
  }

  std::string text(const toml::table& table, const std::string& prefix, const char* key,
                   const std::string& fallback, bool required = false) {
    const toml::node* node = table.get(key);
    const std::string full = prefix + key;
    if (node == nullptr) {
      if (required)
        fail(full, "missing (a string is required)");
      return fallback;
    }
    if (const auto v = node->value<std::string>(); v && node->is_string())
      return *v;
    fail(full, std::string("must be a string, not ") + type_name(*node));
    return fallback;
  }

  // A non-negative integer (a random seed).
  std::uint64_t seed(const toml::table& table, const std::string& prefix, const char* key,
                     std::uint64_t fallback) {
    const toml::node* node = table.get(key);
    if (node == nullptr)
      return fallback;
    if (node->is_integer()) {
      const std::int64_t v = *node->value<std::int64_t>();
      if (v >= 0)
        return static_cast<std::uint64_t>(v);
    }
    fail(prefix + key, "must be a non-negative integer");
    return fallback;
  }

  // An integer in [lo, hi].
  long long integer(const toml::table& table, const std::string& prefix, const char* key,
                    long long fallback, long long lo, long long hi) {
    const toml::node* node = table.get(key);
    if (node == nullptr)
      return fallback;
    if (node->is_integer()) {
      const std::int64_t v = *node->value<std::int64_t>();
      if (v >= lo && v <= hi)
        return v;
    }
    fail(prefix + key,
         "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return fallback;
  }

  bool boolean(const toml::table& table, const std::string& prefix, const char* key,
               bool fallback) {
    const toml::node* node = table.get(key);
    if (node == nullptr)
      return fallback;
    if (node->is_boolean())
      return *node->value<bool>();
    fail(prefix + key, std::string("must be true or false, not ") + type_name(*node));
    return fallback;
  }

  // [n, e, d] array of three numbers.
  core::guidance::NedPoint point(const toml::table& table, const std::string& prefix,
                                 const char* key) {
    const std::string full = prefix + key;
    const toml::array* arr = table.get_as<toml::array>(key);
    if (arr == nullptr || arr->size() != 3) {
      fail(full, "must be an array of three numbers [north_m, east_m, depth_m]");
      return {};
    }
    double v[3] = {0, 0, 0};
    for (std::size_t i = 0; i < 3; ++i) {
      const auto x = (*arr)[i].value<double>();
      if (!x || !std::isfinite(*x)) {
        fail(full, "must be an array of three numbers [north_m, east_m, depth_m]");
        return {};
      }
      v[i] = *x;
    }
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  }

  // A number (fixed) or [low, high] with low <= high (drawn uniformly). Untouched when absent.
  void range(const toml::table& table, const std::string& prefix, const char* key, double& low,
             double& high) {
    const toml::node* node = table.get(key);
    if (node == nullptr)
      return;
    const std::string full = prefix + key;
    if (node->is_integer() || node->is_floating_point()) {
      low = high = number(table, prefix, key, 0.0);
      return;
    }
    const toml::array* arr = node->as_array();
    if (arr == nullptr || arr->size() != 2) {
      fail(full, "must be a number or [low, high]");
      return;
    }
    const auto a = (*arr)[0].value<double>();
    const auto b = (*arr)[1].value<double>();
    if (!a || !b || !std::isfinite(*a) || !std::isfinite(*b)) {
      fail(full, "must be a number or [low, high] of finite numbers");
      return;
    }
    if (*a > *b) {
      fail(full, "[low, high] must have low <= high");
      return;
    }
    low = *a;
    high = *b;
  }

  // An array of strings (at least one).
  std::vector<std::string> text_list(const toml::table& table, const std::string& prefix,
                                     const char* key) {
    std::vector<std::string> out;
    const toml::node* node = table.get(key);
    const std::string full = prefix + key;
    const toml::array* arr = node != nullptr ? node->as_array() : nullptr;
    if (arr == nullptr || arr->empty()) {
      fail(full, "must be an array of at least one string");
      return out;
    }
    for (const toml::node& n : *arr) {
      if (const auto v = n.value<std::string>(); v && n.is_string()) {
        out.push_back(*v);
      } else {
        fail(full, "must be an array of strings");
        return {};
      }
    }
    return out;
  }

  void known_keys(const toml::table& table, const std::string& prefix,
                  std::initializer_list<const char*> keys) {
    for (const auto& [k, node] : table) {
      (void)node;
      bool known = false;
      for (const char* name : keys)
        known = known || k.str() == name;
      if (!known)
        fail(prefix + std::string(k.str()), "unknown key");
    }
  }

 private:
  static const char* type_name(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a float";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date/time";
    }
  }

  std::string file_;
  std::string error_;
};

/// Parses a file; false with "<file>:<line>:<column>: <what>" in error.
inline bool parse_file(const std::string& path, toml::table& out, std::string& error) {
  try {
    out = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    error = path + ":" + std::to_string(e.source().begin.line) + ":" +
            std::to_string(e.source().begin.column) + ": " + std::string(e.description());
    return false;
  }
  return true;
}

}  // namespace auv::sim::toml_reader
