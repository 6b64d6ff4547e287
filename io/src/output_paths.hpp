// Internal to io: how the output folder and the output files name and compare paths, so that a
// refusal reads the same from either and two spellings of one place are one place.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace fsmc::io::detail {

//! The folder a file is written into ("." for a bare name).
inline std::filesystem::path folder_of(const std::filesystem::path& p) {
  return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}

//! True when `outer` is `inner` or one of its parents (both absolute and canonical).
inline bool contains_path(const std::filesystem::path& outer, const std::filesystem::path& inner) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *o != *i) return false;
  return true;
}

//! Absolute and canonical where the path exists, lexically normal where it does not.
inline std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code error;
  std::filesystem::path r = std::filesystem::weakly_canonical(std::filesystem::absolute(p), error);
  return error ? std::filesystem::absolute(p).lexically_normal() : r;
}

//! 'path', as messages quote it.
inline std::string quoted_path(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace fsmc::io::detail
