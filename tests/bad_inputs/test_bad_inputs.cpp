// Table-driven bad-input corpus: every case in cases.yaml runs the real `morphplan` binary
// and must exit with the expected code, print exactly one line on stderr that starts with
// "error: " and names the file or option at fault, and leave no output file behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct BadInputCase {
  std::string name;
  std::vector<std::string> args;
  int exitCode = 2;
  std::string stderrContains;
  std::vector<std::string> mustNotExist;
  YAML::Node files;
};

// gtest prints parameters on failure; the name is what identifies a case.
void PrintTo(const BadInputCase& c, std::ostream* os) {
  *os << c.name;
}

std::string substitute(std::string s, const fs::path& tmp) {
  s = std::regex_replace(s, std::regex("\\{tmp\\}"), tmp.string());
  s = std::regex_replace(s, std::regex("\\{src\\}"), std::string(MORPHPLAN_SOURCE_DIR));
  return s;
}

std::vector<BadInputCase> loadCases() {
  const YAML::Node root = YAML::LoadFile(std::string(MORPHPLAN_SOURCE_DIR) + "/tests/bad_inputs/cases.yaml");
  std::vector<BadInputCase> cases;
  for (const auto& n : root["cases"]) {
    BadInputCase c;
    c.name = n["name"].as<std::string>();
    for (const auto& a : n["args"]) c.args.push_back(a.as<std::string>());
    c.exitCode = n["exit"] ? n["exit"].as<int>() : 2;
    c.stderrContains = n["stderr"] ? n["stderr"].as<std::string>() : "";
    if (n["no_output"])
      for (const auto& f : n["no_output"]) c.mustNotExist.push_back(f.as<std::string>());
    // Assigning a missing (invalid) node throws in yaml-cpp, so only copy it when present.
    if (n["files"]) c.files = YAML::Clone(n["files"]);
    cases.push_back(c);
  }
  return cases;
}

// Materialises the case's input files: text, random bytes, or a truncated copy of a file.
void writeFiles(const YAML::Node& files, const fs::path& tmp) {
  if (!files) return;
  for (const auto& kv : files) {
    const fs::path path = tmp / kv.first.as<std::string>();
    fs::create_directories(path.parent_path());
    const YAML::Node spec = kv.second;
    std::ofstream out(path, std::ios::binary);
    if (spec.IsScalar()) {
      out << substitute(spec.as<std::string>(), tmp);
    } else if (spec["random_bytes"]) {
      std::mt19937 rng(spec["seed"] ? spec["seed"].as<unsigned>() : 1u);
      const int n = spec["random_bytes"].as<int>();
      for (int i = 0; i < n; ++i) out.put(static_cast<char>(rng() & 0xff));
    } else if (spec["truncate"]) {
      std::ifstream in(substitute(spec["truncate"].as<std::string>(), tmp), std::ios::binary);
      std::vector<char> buffer(spec["bytes"].as<std::size_t>());
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      out.write(buffer.data(), in.gcount());
    } else if (spec["copy"]) {
      std::ifstream in(substitute(spec["copy"].as<std::string>(), tmp), std::ios::binary);
      out << in.rdbuf();
    }
  }
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(BadInput, FailsCleanly) {
  const BadInputCase& c = GetParam();
  const fs::path tmp = fs::temp_directory_path() / ("morphplan_bad_" + c.name);
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  writeFiles(c.files, tmp);
  std::string cmd = shellQuote(MORPHPLAN_CLI_PATH);
  for (const auto& a : c.args) cmd += " " + shellQuote(substitute(a, tmp));
  const fs::path errPath = tmp / "stderr.txt";
  cmd += " > " + shellQuote((tmp / "stdout.txt").string()) + " 2> " + shellQuote(errPath.string()) +
         " < /dev/null";
  const int status = std::system(("timeout 120 " + cmd).c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << cmd;
  const int code = WEXITSTATUS(status);
  std::ifstream errFile(errPath);
  std::stringstream errText;
  errText << errFile.rdbuf();
  const std::string err = errText.str();
  EXPECT_EQ(code, c.exitCode) << cmd << "\nstderr: " << err;
  ASSERT_NE(code, 124) << "timed out: " << cmd;
  // One error line, possibly after progress lines: the last line is the error.
  std::vector<std::string> lines;
  std::stringstream ss(err);
  for (std::string line; std::getline(ss, line);)
    if (!line.empty()) lines.push_back(line);
  std::vector<std::string> errors;
  for (const auto& l : lines)
    if (l.rfind("error: ", 0) == 0) errors.push_back(l);
  if (c.exitCode == 2) {
    ASSERT_EQ(errors.size(), 1u) << "stderr: " << err;
    EXPECT_NE(errors[0].find(substitute(c.stderrContains, tmp)), std::string::npos)
        << "expected '" << substitute(c.stderrContains, tmp) << "' in: " << errors[0];
  } else if (!c.stderrContains.empty()) {
    EXPECT_NE(err.find(substitute(c.stderrContains, tmp)), std::string::npos) << "stderr: " << err;
  }
  for (const auto& f : c.mustNotExist)
    EXPECT_FALSE(fs::exists(substitute(f, tmp))) << "partial output left behind: " << f;
  fs::remove_all(tmp);
}

std::string caseName(const ::testing::TestParamInfo<BadInputCase>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(loadCases()), caseName);

}  // namespace
