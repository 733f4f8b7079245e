#pragma once
// Files the tests write into the build's scratch folder (PSOPLAN_TEST_TMP).
#include <fstream>
#include <string>

namespace psoplan::test {

// Writes `content` to PSOPLAN_TEST_TMP/name and returns that path.
inline std::string temp_file(const std::string& name, const std::string& content) {
  std::string path = std::string(PSOPLAN_TEST_TMP) + "/" + name;
  std::ofstream(path) << content;
  return path;
}

}  // namespace psoplan::test
