// The machine layer's vocabulary: flow-control names, the one GRBL / HP-GL code tables, the
// dialect list and its keys.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "burin/machine/dialect.hpp"
#include "burin/machine/flow.hpp"
#include "burin/machine/grbl_codes.hpp"
#include "burin/machine/hpgl_codes.hpp"

namespace burin::machine {
namespace {

TEST(Flow, NamesRoundTripAndUnknownNamesAreRefused) {
  for (const Flow f : {Flow::none, Flow::xon_xoff, Flow::rts_cts})
    EXPECT_EQ(flow_of_name(flow_name(f)), f) << flow_name(f);
  EXPECT_EQ(flow_of_name("xon-xoff"), Flow::xon_xoff);
  EXPECT_FALSE(flow_of_name("esc-b").has_value()) << "HP-GL polling is not a port handshake";
  EXPECT_FALSE(flow_of_name("XON-XOFF").has_value());
}

TEST(GrblCodes, EveryGrblNumberHasItsOwnWords) {
  // GRBL 1.1's error numbers 1-38 except its unused 18, 19 (doc/csv/error_codes_en_US.csv).
  std::set<std::string> texts;
  for (int n = 1; n <= 38; ++n) {
    const std::string text = describe(static_cast<GrblStatus>(n));
    if (n == 18 || n == 19) {
      EXPECT_EQ(text, "unknown error") << n;
      continue;
    }
    EXPECT_NE(text, "unknown error") << n;
    EXPECT_TRUE(texts.insert(text).second) << "two numbers share \"" << text << "\"";
  }
  EXPECT_STREQ(describe(GrblStatus::unsupported_command),
               "Unsupported or invalid g-code command found in block.");
  for (int n = 1; n <= 9; ++n)
    EXPECT_STRNE(describe(static_cast<GrblAlarm>(n)), "unknown alarm") << n;
  EXPECT_STREQ(describe(static_cast<GrblAlarm>(10)), "unknown alarm");
  EXPECT_STREQ(grbl_error_description(22), describe(GrblStatus::undefined_feed_rate));
  EXPECT_STREQ(grbl_alarm_description(2), describe(GrblAlarm::soft_limit));
}

TEST(HpglCodes, TheOneTableHoldsHpglAndIoErrors) {
  EXPECT_STREQ(describe(HpglError::unknown_instruction), "HP-GL instruction not recognised");
  EXPECT_STREQ(describe(HpglError::buffer_overflow), "input buffer has overflowed");
  EXPECT_STREQ(describe(static_cast<HpglError>(4)), "unknown I/O error");
}

TEST(Dialects, EachHasItsOwnKeyCommandAndFileEndings) {
  std::set<std::string> keys, commands, suffixes;
  for (const Dialect d : kDialects) {
    const MachineDialect& md = machine_dialect(d);
    EXPECT_EQ(md.dialect(), d);
    EXPECT_EQ(dialect_of_key(md.key()), d);
    EXPECT_TRUE(keys.insert(md.key()).second);
    EXPECT_TRUE(commands.insert(md.write_command()).second);
    EXPECT_FALSE(md.file_suffixes().empty());
    for (const std::string& s : md.file_suffixes())
      EXPECT_TRUE(suffixes.insert(s).second) << s << " claimed by two dialects";
  }
  EXPECT_FALSE(dialect_of_key("marlin").has_value());
  EXPECT_EQ(dialect_keys(), "grbl, hpgl, ebb");
}

}  // namespace
}  // namespace burin::machine
