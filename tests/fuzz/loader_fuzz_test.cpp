// Replays the loader fuzz harnesses in the normal suite: every seed of tests/data/fuzz/NAME as it
// is, then deterministic mutations of it (bit flips, truncations, spliced bytes that YAML, XML
// and the binary formats give meaning to). A crash, a sanitizer finding in a sanitized build or
// an exception other than host::Error fails the test; the libFuzzer targets of the fuzz preset
// run the same harnesses for minutes (make fuzz).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "loader_fuzz.h"

namespace stride::fuzz {
namespace {

std::vector<std::string> seeds_of(const std::string& name) {
  std::vector<std::string> seeds;
  const std::filesystem::path dir = std::filesystem::path(STRIDE_TEST_DATA_DIR) / "fuzz" / name;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return seeds;
}

std::string mutated(std::string input, std::mt19937& rng) {
  static const char* const kSplices[] = {"-1",
                                         "1e300",
                                         ".nan",
                                         "-.inf",
                                         "0",
                                         "99999999999999999999",
                                         "[",
                                         "{",
                                         ": ",
                                         "\n- ",
                                         "\"",
                                         "&a *a",
                                         "<",
                                         "/>",
                                         "\xED\xA1\xDA\x01",
                                         "\xFF\xFF\xFF\xFF"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !input.empty(); ++e) {
    const std::size_t at = rng() % input.size();
    switch (rng() % 4) {
      case 0: input[at] = static_cast<char>(input[at] ^ (1 << (rng() % 8))); break;
      case 1: input.resize(at); break;
      case 2: input.insert(at, kSplices[rng() % std::size(kSplices)]); break;
      default: input.erase(at, 1 + rng() % 8); break;
    }
  }
  return input;
}

void replay(const Target& target, int mutations_per_seed) {
  const std::vector<std::string> seeds = seeds_of(target.name);
  ASSERT_FALSE(seeds.empty()) << "no seed corpus for " << target.name;
  std::mt19937 rng(20261217);
  for (const std::string& seed : seeds) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(seed.data());
    EXPECT_NO_THROW(target.run(bytes, seed.size())) << target.name;
    for (int m = 0; m < mutations_per_seed; ++m) {
      const std::string input = mutated(seed, rng);
      EXPECT_NO_THROW(target.run(reinterpret_cast<const std::uint8_t*>(input.data()), input.size()))
          << target.name << " on a mutation of a seed";
    }
  }
}

class LoaderFuzz : public ::testing::TestWithParam<Target> {};

TEST_P(LoaderFuzz, SeedsAndTheirMutationsAreLoadedOrRefusedWithAnError) {
  // The URDF harness steps ODE on every input that loads: fewer mutations keep it to seconds.
  replay(GetParam(), std::string(GetParam().name) == "urdf" ? 20 : 150);
}

std::string target_name(const ::testing::TestParamInfo<Target>& target) {
  return target.param.name;
}

INSTANTIATE_TEST_SUITE_P(Loaders, LoaderFuzz, ::testing::ValuesIn(loader_targets()), target_name);

}  // namespace
}  // namespace stride::fuzz
