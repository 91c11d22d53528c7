#include <gtest/gtest.h>

#include "vpp_world/tool_args.h"

namespace {

vpp_world::ToolArgs argsOf(std::vector<std::string> words) {
  std::vector<char*> argv{const_cast<char*>("tool")};
  for (auto& w : words) argv.push_back(&w[0]);
  return vpp_world::ToolArgs(static_cast<int>(argv.size()), argv.data());
}

// The message of the std::invalid_argument that `f` throws, or "" when it throws none.
template <typename F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ToolArgs, ACountIsAWholeNumberOrAnErrorNamingTheOption) {
  const auto a = argsOf({"--trials", "12", "--seed", "0", "--bad", "12x", "--neg", "-1", "--empty", ""});
  EXPECT_EQ(a.count("--trials", "5"), 12);
  EXPECT_EQ(a.count("--seed", "5"), 0);
  EXPECT_EQ(a.count("--absent", "5"), 5);
  for (const char* name : {"--bad", "--neg", "--empty"}) {
    const std::string why = refusal([&] { a.count(name, "1"); });
    EXPECT_NE(why.find(name), std::string::npos) << why;
    EXPECT_NE(why.find("whole number"), std::string::npos) << why;
  }
}

TEST(ToolArgs, ANumberIsFiniteOrAnErrorNamingTheOption) {
  const auto a = argsOf({"--budget", "0.25", "--bad", "0.5s", "--inf", "inf", "--nan", "nan"});
  EXPECT_DOUBLE_EQ(a.number("--budget", "1"), 0.25);
  EXPECT_DOUBLE_EQ(a.number("--absent", "-2.5"), -2.5);
  for (const char* name : {"--bad", "--inf", "--nan"})
    EXPECT_NE(refusal([&] { a.number(name, "1"); }).find(name), std::string::npos) << name;
}
