#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "shipsim/cli.hpp"
#include "shipsim/config.hpp"
#include "shipsim/printable.hpp"

using shipsim::Config;
using shipsim::ConfigError;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("shipsim_cfg_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    Config::load(file, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, DefaultsLoadAndValidate) {
  const Config c = Config::load("", {});
  EXPECT_EQ(c.str("integrator.method"), "rk4");
  EXPECT_DOUBLE_EQ(c.number("integrator.h"), 0.05);
  EXPECT_FALSE(c.is_set("integrator.h"));
}

TEST(Config, FileAndOverridePrecedence) {
  const auto f = write_file("prec.ini", "[integrator]\nh = 0.02  # comment\nt_end = 5\n");
  const Config c = Config::load(f, {"integrator.h=0.01"});
  EXPECT_DOUBLE_EQ(c.number("integrator.h"), 0.01);
  EXPECT_DOUBLE_EQ(c.number("integrator.t_end"), 5.0);
  EXPECT_EQ(c.origin("integrator.t_end"), f + ":3");
  EXPECT_EQ(c.origin("integrator.h"), "--set integrator.h=0.01");
}

TEST(Config, UnknownKeyNamesFileLineKeyAndAllowed) {
  const auto f = write_file("unknown.ini", "[integrator]\nh = 0.1\nstepsize = 3\n");
  const std::string e = error_of(f);
  EXPECT_NE(e.find(f + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("integrator.stepsize"), std::string::npos) << e;
  EXPECT_NE(e.find("t_end"), std::string::npos) << e;  // the allowed keys
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(Config, MalformedLineNamesFileAndLine) {
  const auto f = write_file("malformed.ini", "[wave]\nheight_m 2\n");
  const std::string e = error_of(f);
  EXPECT_NE(e.find(f + ":2"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed"), std::string::npos) << e;
}

TEST(Config, BadValuesSayWhatIsAllowed) {
  EXPECT_NE(error_of("", {"integrator.h=-1"}).find("a number > 0"), std::string::npos);
  EXPECT_NE(error_of("", {"integrator.h=abc"}).find("integrator.h"), std::string::npos);
  EXPECT_NE(error_of("", {"wave.type=tsunami"}).find("one of: regular, none"), std::string::npos);
  EXPECT_NE(error_of("", {"integrator.nope=1"}).find("unknown key"), std::string::npos);
  EXPECT_NE(error_of("", {"noequals"}).find("section.key=value"), std::string::npos);
  const auto f = write_file("twice.ini", "[wave]\nheight_m = 1\nheight_m = 2\n");
  EXPECT_NE(error_of(f).find("given twice"), std::string::npos);
}

// [station_keeping] and ship.blocked_dofs (issue 23): one line naming the key and what is allowed.
TEST(Config, StationKeepingAndBlockedDofsSayWhatIsAllowed) {
  const auto one_line = [](const std::string& e, const std::string& key, const std::string& want) {
    EXPECT_NE(e.find(key), std::string::npos) << e;
    EXPECT_NE(e.find(want), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  };
  one_line(error_of("", {"station_keeping.period_s=30,30"}), "station_keeping.period_s",
           "3 comma-separated numbers > 0 Tx,Ty,Tpsi [s]");
  one_line(error_of("", {"station_keeping.period_s=30,-30,30"}), "station_keeping.period_s",
           "numbers > 0");
  one_line(error_of("", {"station_keeping.period_s=30,0,30"}), "station_keeping.period_s",
           "numbers > 0");
  one_line(error_of("", {"station_keeping.period_s=30,30,30,"}), "station_keeping.period_s",
           "3 comma-separated");
  one_line(error_of("", {"station_keeping.damping_ratio=0.1,-0.1,0.1"}),
           "station_keeping.damping_ratio", "numbers >= 0");
  one_line(error_of("", {"ship.blocked_dofs=roll,twist"}), "ship.blocked_dofs",
           "a comma list of: surge, sway, heave, roll, pitch, yaw");
  EXPECT_EQ(error_of("", {"station_keeping.period_s= 30, 20 ,60",
                          "station_keeping.damping_ratio=0,0.1,0.2", "ship.blocked_dofs=roll, heave"}),
            "");
}

TEST(Config, ResolvedIniReloadsToTheSameValues) {
  const Config a = Config::load("", {"wave.height_m=3.5", "integrator.method=merson"});
  const Config b = Config::from_ini_text(a.to_ini(), "roundtrip");
  for (const auto& k : Config::schema()) {
    if (k.is_path) continue;  // written resolved
    EXPECT_EQ(a.str(k.key), b.str(k.key)) << k.key;
    // Whether a key was set survives too (ship.roll_damping = auto decides by it).
    EXPECT_EQ(a.is_set(k.key), b.is_set(k.key)) << k.key;
  }
  EXPECT_TRUE(b.is_set("wave.height_m"));
  EXPECT_FALSE(b.is_set("ship.roll_damping_ratio"));
  EXPECT_EQ(Config::from_ini_text(b.to_ini(), "again").to_ini(), b.to_ini());
}

// The force bus's URL (docs/PROTOCOL.md, "Two buses"): the main udpm URL on the next port, the same
// group and options; anything else carries both buses itself.
TEST(ForceBusUrl, NextPortOfAUdpmUrl) {
  EXPECT_EQ(shipsim::force_bus_url("udpm://239.255.76.67:7667?ttl=0"), "udpm://239.255.76.67:7668?ttl=0");
  EXPECT_EQ(shipsim::force_bus_url("udpm://239.255.76.68:20000"), "udpm://239.255.76.68:20001");
  EXPECT_EQ(shipsim::force_bus_url("udpm://239.255.76.67:7667?ttl=0&recv_buf_size=65536"),
            "udpm://239.255.76.67:7668?ttl=0&recv_buf_size=65536");
}
TEST(ForceBusUrl, OtherUrlsAreOneBus) {
  for (const char* u : {"", "memq://", "udpm://239.255.76.67?ttl=0", "udpm://239.255.76.67:65535",
                        "udpm://239.255.76.67:x1?ttl=0", "file:///tmp/a.lcmlog?mode=w"}) {
    EXPECT_EQ(shipsim::force_bus_url(u), u) << u;
  }
}

TEST(Config, ErrorLinesEscapeUnprintableBytesAndCutLongText) {
  // A binary file given as a scenario: its bytes (controls, an escape sequence, a vertical tab,
  // a form feed, a carriage return, bytes that are not UTF-8) must not reach the terminal raw.
  std::string bytes = "\x01\x02\x7f\x1b[2J\x0b\x0c\r\xff\xfe";
  bytes += std::string(300, 'A');
  const std::string e = error_of(write_file("binary.ini", bytes));
  ASSERT_FALSE(e.empty());
  for (char ch : e) {
    const auto c = static_cast<unsigned char>(ch);
    EXPECT_TRUE(c >= 0x20 && c != 0x7f && c < 0x80) << "raw byte " << int(c) << " in: " << e;
  }
  EXPECT_NE(e.find("'\\x01\\x02\\x7f\\x1b[2J\\x0b\\x0c"), std::string::npos) << e;
  EXPECT_NE(e.find("\\xff\\xfe"), std::string::npos) << e;
  EXPECT_NE(e.find("...' (expected"), std::string::npos) << "cut: " << e;
  EXPECT_LT(e.size(), 400u) << e;
  // A long value of --set is cut too, in the origin and in the echo.
  const std::string v = error_of("", {"wave.type=" + std::string(5000, 'x')});
  EXPECT_NE(v.find("wave.type = 'xxx"), std::string::npos) << v;
  EXPECT_NE(v.find("xxx..."), std::string::npos) << v;
  EXPECT_LT(v.size(), 1000u) << v;
  // Text that is fine stays as it is: UTF-8 (a degree sign), spaces, punctuation.
  EXPECT_EQ(shipsim::printable("heel 20\xc2\xb0 = 'a, b' [m]"), "heel 20\xc2\xb0 = 'a, b' [m]");
  EXPECT_EQ(shipsim::printable("tab\there"), "tab\\x09here");
  EXPECT_EQ(shipsim::printable("\xc2\x85"), "\\xc2\\x85");  // a C1 control (NEL)
  EXPECT_EQ(shipsim::printable("abcdef", 3), "abc...");
  EXPECT_EQ(shipsim::printable("abc", 3), "abc");
}
