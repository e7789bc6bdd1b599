#pragma once
// A page of docs/ that the code renders (trajectories.md, scenarios.md): the test fails when the
// file differs from the rendering and leaves the current text in the test's working folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ikb::test {

inline void expect_generated_page(const std::string& page, const std::string& expected, const char* renderer) {
  const std::filesystem::path file = std::filesystem::path(IKB_SOURCE_DIR) / "docs" / page;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (text.str() == expected) return;
  std::ofstream(page) << expected;
  ADD_FAILURE() << file << " differs from " << renderer << "; the current text is in "
                << std::filesystem::absolute(page) << ": copy it there";
}

}  // namespace ikb::test
