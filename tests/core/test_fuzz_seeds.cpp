// The fuzz targets' seeds (tests/fuzz/seeds: the bad inputs found by hand) through the same
// entry points, in every ordinary build: each loads or fails with an InputError naming the
// file, quickly; no other exception (std::bad_alloc, a JSON library error) gets out.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "burin/base/error.hpp"
#include "burin/core/scene_io.hpp"
#include "burin/core/svg_import.hpp"

using namespace burin::core;  // scenes, marks, fields and the engine

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <class Parse>
void every_seed(const char* target, Parse parse) {
  const fs::path dir = fs::path(BURIN_SOURCE_DIR) / "tests/fuzz/seeds" / target;
  std::size_t seeds = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().filename().string());
    ++seeds;
    const std::string text = slurp(e.path());
    const auto t0 = std::chrono::steady_clock::now();
    try {
      parse(text);
    } catch (const burin::InputError& err) {
      EXPECT_EQ(err.file(), "seed") << err.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  }
  EXPECT_GE(seeds, 4u);
}

}  // namespace

TEST(FuzzSeeds, SceneSeedsLoadOrFailWithAnInputError) {
  every_seed("fuzz_scene_json",
             [](const std::string& t) { burin::core::parse_scene_json(t, "seed"); });
}

TEST(FuzzSeeds, SvgSeedsImportOrFailWithAnInputError) {
  every_seed("fuzz_svg_import", [](const std::string& t) {
    burin::core::parse_svg_scene(t, "seed");
    burin::core::svg_to_scene_json(t, "seed", {}).dump();  // the JSON a user's import writes
  });
}
