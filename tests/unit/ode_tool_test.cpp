// shipsim-ode end to end: its JSON (parsed strictly here) has every field, the numbers are right
// (rk4's error on Prothero-Robinson shrinks 16x per halving of h; CVODE's counters are there), and
// each bad option is one line on stderr naming the option, with exit status 2.
#include <gtest/gtest.h>

#include "run_tool.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// A strict little JSON reader: enough to check the tool's output is valid and to read it.
struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;
  bool has(const std::string& k) const { return object.count(k) > 0; }
  const Json& operator[](const std::string& k) const {
    auto it = object.find(k);
    if (it == object.end()) throw std::runtime_error("no key " + k);
    return it->second;
  }
};

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}
  Json parse() {
    Json v = value();
    ws();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at " + std::to_string(i_));
  }
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w) {
    const std::string x(w);
    if (s_.compare(i_, x.size(), x) == 0) {
      i_ += x.size();
      return true;
    }
    return false;
  }
  std::string str() {
    expect('"');
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') ++i_;
      out += s_[i_++];
    }
    expect('"');
    return out;
  }
  Json value() {
    ws();
    Json v;
    if (i_ >= s_.size()) fail("unexpected end");
    const char c = s_[i_];
    if (c == '{') {
      v.kind = Json::Kind::kObject;
      ++i_;
      if (eat('}')) return v;
      do {
        ws();
        const std::string k = str();
        expect(':');
        if (v.object.count(k)) fail("duplicate key " + k);
        v.object[k] = value();
      } while (eat(','));
      expect('}');
    } else if (c == '[') {
      v.kind = Json::Kind::kArray;
      ++i_;
      if (eat(']')) return v;
      do v.array.push_back(value()); while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.kind = Json::Kind::kString;
      v.string = str();
    } else if (word("null")) {
      v.kind = Json::Kind::kNull;
    } else if (word("true") || word("false")) {
      v.kind = Json::Kind::kBool;
      v.boolean = s_[i_ - 1] == 'e' && s_[i_ - 2] == 'u';
    } else {
      v.kind = Json::Kind::kNumber;
      size_t used = 0;
      try {
        v.number = std::stod(s_.substr(i_), &used);
      } catch (const std::exception&) {
        fail("bad value");
      }
      i_ += used;
    }
    return v;
  }
  const std::string& s_;
  size_t i_ = 0;
};

using Result = shipsim::testing::ToolRun;

Result run(const std::string& args) {
  return shipsim::testing::run_tool(std::string(SHIPSIM_ODE_TOOL) + " " + args);
}

Json run_json(const std::string& args) {
  const Result r = run(args + " --json");
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << args;
  return Parser(r.out).parse();
}

}  // namespace

TEST(OdeTool, JsonHasEveryFieldAndRk4ConvergesAtOrderFour) {
  const Json a = run_json("--problem prothero-robinson --lambda -1 --method rk4 --h 0.05");
  const Json b = run_json("--problem prothero-robinson --lambda -1 --method rk4 --h 0.025");
  for (const Json* j : {&a, &b}) {
    EXPECT_EQ((*j)["problem"].string, "prothero-robinson");
    EXPECT_EQ((*j)["method"].string, "rk4");
    EXPECT_EQ((*j)["t"].number, 10.0);
    ASSERT_EQ((*j)["y"].kind, Json::Kind::kArray);
    ASSERT_EQ((*j)["y"].array.size(), 1u);
    EXPECT_NEAR((*j)["y"].array[0].number, std::sin(10.0), 1e-7);
    const Json& s = (*j)["stats"];
    for (const char* k : {"steps", "rejected_steps", "f_evals", "jacobian_evals", "lu_decompositions",
                          "newton_iterations", "wall_s"}) {
      ASSERT_TRUE(s.has(k)) << k;
      EXPECT_EQ(s[k].kind, Json::Kind::kNumber) << k;
    }
    for (const char* k : {"stiff_detected", "stiff_first_t", "max_h_lambda", "mean_convergence_rate"}) {
      EXPECT_TRUE(s.has(k)) << k;
    }
    EXPECT_EQ(s["stiff_detected"].kind, Json::Kind::kBool);
    EXPECT_FALSE(s["stiff_detected"].boolean);
    EXPECT_EQ(s["stiff_first_t"].kind, Json::Kind::kNull);
    EXPECT_EQ(s["mean_convergence_rate"].kind, Json::Kind::kNull) << "rk4 has no Newton iteration";
    EXPECT_EQ(s["rejected_steps"].number, 0);
    EXPECT_EQ(s["jacobian_evals"].number, 0);
    EXPECT_EQ((*j)["error"].kind, Json::Kind::kNumber);
  }
  EXPECT_EQ(a["stats"]["steps"].number, 200);
  EXPECT_EQ(a["stats"]["f_evals"].number, 4 * 200);
  EXPECT_EQ(b["stats"]["steps"].number, 400);
  // The error is |y(10) - sin 10| and shrinks as h^4: about 16x per halving.
  EXPECT_NEAR(a["error"].number, std::abs(a["y"].array[0].number - std::sin(10.0)), 1e-15);
  const double ratio = a["error"].number / b["error"].number;
  std::printf("rk4 on Prothero-Robinson: error %.3e at h = 0.05, %.3e at h = 0.025, ratio %.1f\n",
              a["error"].number, b["error"].number, ratio);
  EXPECT_LT(a["error"].number, 1e-7);
  EXPECT_GT(ratio, 12.0);
  EXPECT_LT(ratio, 20.0);
}

TEST(OdeTool, CvodeOnHiresReportsItsCounters) {
  const Json j = run_json("--problem hires --method cvode-bdf --rtol 1e-8 --atol 1e-14");
  EXPECT_EQ(j["y"].array.size(), 8u);
  EXPECT_EQ(j["t"].number, 321.8122);
  EXPECT_LT(j["error"].number, 1e-7);
  EXPECT_GT(j["stats"]["jacobian_evals"].number, 0);
  EXPECT_GT(j["stats"]["lu_decompositions"].number, 0);
  EXPECT_GT(j["stats"]["newton_iterations"].number, 0);
  EXPECT_EQ(j["stats"]["max_h_lambda"].kind, Json::Kind::kNull) << "CVODE makes no eigenvalue estimate";
  // No reference for the ship-roll model: error is null.
  const Json r = run_json("--problem ship-roll --method dopri5 --rtol 1e-8 --t-end 30");
  EXPECT_EQ(r["error"].kind, Json::Kind::kNull);
  EXPECT_EQ(r["t"].number, 30.0);
}

TEST(OdeTool, EachBadOptionIsOneLineAndExitStatusTwo) {
  struct Case {
    std::string args, names;
  };
  const std::vector<Case> cases = {
      {"--problem hires --method euler --rtol 1e-6", "--method 'euler': unknown method (allowed: rk4"},
      {"--problem hires --method arkode:NOPE --rtol 1e-6", "--method 'arkode:NOPE': unknown method"},
      {"--problem nope --method rk4 --h 0.1", "--problem 'nope': unknown problem (allowed: linear"},
      {"--problem linear --method rk4 --h 0", "--h = 0: expected a step size > 0"},
      {"--problem linear --method rk4 --h -0.1", "--h = -0.1: expected a step size > 0"},
      {"--problem linear --method dopri5 --rtol 0", "--rtol = 0: expected a relative tolerance > 0"},
      {"--problem linear --method dopri5 --rtol -1e-6", "--rtol = -1e-06: expected a relative tolerance > 0"},
      {"--problem linear --method dopri5 --h 0.1 --rtol 1e-6", "--h and --rtol were both given"},
      {"--problem linear --method dopri5", "neither --h nor --rtol was given"},
      {"--problem linear --method cvode-bdf --h 0.1", "--h: cvode-bdf chooses its own steps"},
      {"--problem linear --method rk4 --rtol 1e-6", "--rtol: rk4 has no error estimate"},
      {"--problem hires --mu 3 --method rk4 --h 0.1", "--mu does not apply to problem 'hires'"},
      {"--problem linear --method rk4 --h 0.3", "--h = 0.3: the interval 1 is not a whole number of steps"},
      {"--problem linear --method rk4 --h abc", "--h"},
      {"--problem linear --method rk4 --h 0.1 --frobnicate", "--frobnicate"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("shipsim-ode: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}
