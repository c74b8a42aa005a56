#pragma once
// Shared by the scene-text tests: edit one snippet of a scene's YAML.
#include <gtest/gtest.h>

#include <string>

namespace ibmfem {
namespace test {

/// s with the first `from` replaced by `to`; a missing `from` fails the calling test.
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

}  // namespace test
}  // namespace ibmfem
