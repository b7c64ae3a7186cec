// Every bad input of tests/data/bad/ (NAME.deck or NAME.toml, one defect
// each) must be rejected by the readers with an InputError containing each
// line of NAME.expected. Files named heron1-* are valid cases that only the
// 1969 mode rejects (ValidateForHeron1); files named phase2-* are readable
// cases that the later physics checks reject (the CLI test covers those), so
// here they must read without error.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/case/case.hpp"

namespace heron {
namespace {

namespace fs = std::filesystem;

const fs::path kBad = fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "bad";

bool StartsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::vector<std::string> BadInputs() {
  std::vector<std::string> names;
  if (!fs::is_directory(kBad)) return names;
  for (const auto& entry : fs::directory_iterator(kBad)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".deck" || ext == ".toml") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> ExpectedLines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

TEST(BadInputs, DirectoryHasTheReaderCases) {
  const auto names = BadInputs();
  const auto readers = std::count_if(names.begin(), names.end(),
                                     [](const std::string& n) { return !StartsWith(n, "phase2-"); });
  EXPECT_GE(readers, 20) << kBad;
}

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, IsRejectedWithTheExpectedMessage) {
  const std::string name = GetParam();
  const fs::path input = kBad / name;
  const fs::path expected_file = fs::path(input).replace_extension(".expected");
  ASSERT_TRUE(fs::exists(expected_file)) << "missing " << expected_file;
  const auto expected = ExpectedLines(expected_file);
  ASSERT_FALSE(expected.empty()) << expected_file << " is empty";

  if (StartsWith(name, "phase2-")) {
    EXPECT_NO_THROW(ReadCase(input.string())) << name << " should fail only after reading";
    return;
  }
  std::string message;
  try {
    const Case rotor_case = ReadCase(input.string());
    if (StartsWith(name, "heron1-")) ValidateForHeron1(rotor_case);
  } catch (const InputError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << name << " was accepted";
  for (const auto& line : expected)
    EXPECT_NE(message.find(line), std::string::npos) << "expected: " << line << "\nmessage:  " << message;
  if (StartsWith(name, "heron1-")) {
    EXPECT_NO_THROW(ReadCase(input.string())) << name << " must be valid outside --mode heron1";
  }
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(DataBad, BadInput, ::testing::ValuesIn(BadInputs()), TestName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadInput);

}  // namespace
}  // namespace heron

// The nearest-key suggestion of an unknown TOML key, and the floor below
// which an amplitude is no level.
#include "heron/source/level_floor.hpp"
#include "heron/base/units.hpp"
#include "input/toml_keys.hpp"

namespace heron {
namespace {

TEST(NearestKey, SuggestsTheKnownKeyAFewEditsAway) {
  EXPECT_EQ(NearestKey("radious", {"name", "rpm", "radius", "blades"}), "radius");
  EXPECT_EQ(NearestKey("blade", {"name", "rpm", "radius", "blades"}), "blades");
  EXPECT_EQ(NearestKey("speed_of_sond", {"speed_of_sound", "density"}), "speed_of_sound");
  EXPECT_EQ(NearestKey("colour", {"name", "rpm", "radius", "blades"}), "")
      << "no key is near: nothing must be suggested";
}

TEST(NoLevelFloor, IsTenToTheMinusTenOfTheLoadingPressureScale) {
  Rotor rotor;
  rotor.num_blades = 2;
  rotor.radius = 5.0;
  rotor.omega = 20.0;
  BladeStation s;
  s.F_N.cos = {100.0, 30.0};
  s.F_N.sin = {0.0, 40.0};  // |F_N| <= 100 + hypot(30, 40) = 150 N
  s.F_T.cos = {0.0};
  s.F_T.sin = {0.0};
  rotor.stations = {s, s};
  EXPECT_DOUBLE_EQ(LoadBoundN(rotor), 300.0);
  const double c0 = 340.0, d = 100.0;
  const double expected = 2.0 * 300.0 / (4.0 * kPi) * (1.0 / (d * d) + 20.0 / (c0 * d));
  EXPECT_NEAR(LoadingPressureScalePa(rotor, {0.0, 0.0, -d}, c0), expected, 1e-14 * expected);
  EXPECT_NEAR(NoLevelFloorPa(rotor, {0.0, 0.0, -d}, c0), 1e-10 * expected, 1e-24 * expected);
  // Inside one radius the scale stops growing (d = max(distance, R)).
  EXPECT_DOUBLE_EQ(LoadingPressureScalePa(rotor, {0.0, 0.0, -1.0}, c0),
                   LoadingPressureScalePa(rotor, {0.0, 0.0, -5.0}, c0));
}

}  // namespace
}  // namespace heron
