#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "burin/base/error.hpp"
#include "burin/machine/profile.hpp"

namespace burin::gcode {
namespace {

const char* kMinimal = "[machine]\nname = \"t\"\n";

std::string error_of(const std::string& text) {
  try {
    parse_machine_profile(text, "configs/machines/x.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Profile, EveryShippedProfileLoadsByName) {
  for (const char* name : {"generic-grbl-servo", "grbl-z-axis", "hp7475a", "roland-dxy1300"}) {
    const MachineProfile m = load_machine_profile(name);
    EXPECT_EQ(m.name, name);
    EXPECT_FALSE(m.pens.empty());
    EXPECT_NO_THROW(m.paper(m.default_paper));
  }
  const MachineProfile hp = load_machine_profile("hp7475a");
  EXPECT_EQ(hp.dialect, Dialect::hpgl);
  EXPECT_EQ(hp.paper("A4").hpgl_x_max, 11040);
  EXPECT_EQ(hp.paper("A4").hpgl_y_max, 7721);
  EXPECT_EQ(hp.paper("A3").hpgl_x_max, 16158);
  EXPECT_EQ(hp.paper("A3").hpgl_y_max, 11040);
  EXPECT_DOUBLE_EQ(hp.draw_feed, 380 * 60);  // "380 mm/s" in mm/min
  const MachineProfile servo = load_machine_profile("generic-grbl-servo");
  EXPECT_DOUBLE_EQ(servo.pen_up_delay, 0.15);  // "150 ms"
  EXPECT_EQ(load_machine_profile("grbl-z-axis").pen_lift, PenLift::z_axis);
}

TEST(Profile, LoadsByNameFromAnotherDirectory) {
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  MachineProfile m;
  EXPECT_NO_THROW(m = load_machine_profile("generic-grbl-servo"));
  std::filesystem::current_path(here);
  EXPECT_EQ(m.name, "generic-grbl-servo");
}

TEST(Profile, UsbIdsAreReadAsHexVendorProductPairs) {
  const MachineProfile m = parse_machine_profile(
      std::string(kMinimal) + "usb_ids = [\"1a86:7523\", \"04D8:FD92\"]\n", "t.toml");
  ASSERT_EQ(m.usb_ids.size(), 2u);
  EXPECT_EQ(m.usb_ids[0].vid, 0x1a86);
  EXPECT_EQ(m.usb_ids[0].pid, 0x7523);
  EXPECT_EQ(m.usb_ids[1].vid, 0x04d8);
  EXPECT_EQ(m.usb_ids[1].pid, 0xfd92);
  for (const char* bad :
       {"\"1a86-7523\"", "\"1a86:75\"", "\"xyzw:7523\"", "7523", "\"1a86:7523:1\""}) {
    const std::string e = error_of(std::string(kMinimal) + "usb_ids = [" + bad + "]\n");
    EXPECT_NE(e.find("machine.usb_ids"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("vendor:product"), std::string::npos) << bad << ": " << e;
  }
}

TEST(Profile, NameLookupFollowsTheDataFolderOrder) {
  // $BURIN_DATA_DIR comes after the folders beside the executable: a shipped name is still the
  // shipped profile, a new name is found there.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("burin-data-" + std::to_string(::getpid()));
  fs::create_directories(dir / "machines");
  {
    std::FILE* f = std::fopen((dir / "machines" / "my-plotter.toml").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("[machine]\nname = \"my-plotter\"\n", f);
    std::fclose(f);
  }
  ::setenv("BURIN_DATA_DIR", dir.c_str(), 1);
  const std::vector<std::string> paths = machine_profile_search_paths("x");
  std::size_t env_index = paths.size();
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (paths[i] == (dir / "machines" / "x.toml").string()) env_index = i;
  ASSERT_LT(env_index, paths.size());
  EXPECT_GE(env_index, 1u);  // after <exe>/../share/burin (and the build tree)
  EXPECT_NE(paths.front().find("share/burin/machines/x.toml"), std::string::npos) << paths.front();
  EXPECT_EQ(load_machine_profile("my-plotter").name, "my-plotter");
  ::unsetenv("BURIN_DATA_DIR");
  fs::remove_all(dir);
  for (const std::string& p : paths)
    EXPECT_EQ(p.find(BURIN_SOURCE_DIR "/gcode"), std::string::npos);
}

TEST(Profile, UnknownNameListsWhereItLooked) {
  try {
    load_machine_profile("no-such-machine");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-machine.toml"), std::string::npos) << e.what();
  }
}

TEST(Profile, WrongKeyIsRejectedWithItsName) {
  EXPECT_NE(error_of(std::string(kMinimal) + "draw_speed = 100\n")
                .find("machine.draw_speed: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::string(kMinimal) + "[[pen]]\nnib = 0.3\n").find("pen[0].nib: unknown key"),
      std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "[extra]\n").find("extra: unknown key"),
            std::string::npos);
}

TEST(Profile, WrongTypeOrUnitIsRejectedWithKeyAndUnit) {
  EXPECT_EQ(
      error_of(std::string(kMinimal) + "draw_feed = true\n")
          .rfind("configs/machines/x.toml: machine.draw_feed: expected a number in mm/min", 0),
      0u)
      << error_of(std::string(kMinimal) + "draw_feed = true\n");
  const std::string unit = error_of(std::string(kMinimal) + "draw_feed = \"50 furlong/s\"\n");
  EXPECT_NE(unit.find("machine.draw_feed: unknown unit \"furlong/s\""), std::string::npos) << unit;
  const std::string nib = error_of(std::string(kMinimal) + "[[pen]]\nnib_width = \"3 kg\"\n");
  EXPECT_NE(nib.find("pen[0].nib_width: unknown unit \"kg\""), std::string::npos) << nib;
  EXPECT_NE(error_of(std::string(kMinimal) + "pen_lift = \"magnet\"\n")
                .find("machine.pen_lift: expected one of"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "decimals = 2.5\n")
                .find("machine.decimals: expected a whole number"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "draw_feed = -5\n")
                .find("machine.draw_feed: expected a number in mm/min between"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "[[pen]]\ncolour = \"black\"\n").find("pen[0].colour"),
            std::string::npos);
  EXPECT_NE(error_of("[machine\n").find("line 1"), std::string::npos);
  EXPECT_NE(
      error_of(std::string(kMinimal) + "default_paper = \"B5\"\n").find("machine.default_paper"),
      std::string::npos);
}

TEST(Profile, UnitsConvertToTheDocumentedBase) {
  const MachineProfile m = parse_machine_profile(
      std::string(kMinimal) +
          "draw_feed = \"50 mm/s\"\ntravel_x = \"30 cm\"\npen_up_delay = \"250 ms\"\n"
          "[[pen]]\nnib_width = \"0.01 in\"\n",
      "t.toml");
  EXPECT_DOUBLE_EQ(m.draw_feed, 3000);
  EXPECT_DOUBLE_EQ(m.travel_x, 300);
  EXPECT_DOUBLE_EQ(m.pen_up_delay, 0.25);
  EXPECT_DOUBLE_EQ(m.pens[0].nib_width, 0.254);
}

}  // namespace
}  // namespace burin::gcode
