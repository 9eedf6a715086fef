#include "libshared/cli.h"

#include "libshared/error.h"

#include <gtest/gtest.h>

namespace {

int run(std::vector<std::string> args, const std::function<int()>& body) {
  gv::Cli cli("gv-test", "test tool");
  std::string input;
  cli.app().add_option("INPUT", input);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return cli.run(static_cast<int>(argv.size()), argv.data(), body);
}

} // namespace

TEST(Cli, ExitCodes) {
  EXPECT_EQ(run({"gv-test", "x"}, [] { return 0; }), 0);
  EXPECT_EQ(run({"gv-test", "--no-such-option"}, [] { return 0; }), 2);
  EXPECT_EQ(run({"gv-test", "--threads", "many"}, [] { return 0; }), 2);
  EXPECT_EQ(run({"gv-test", "x"}, []() -> int { throw gv::Error("x", "bad"); }), 1);
  EXPECT_EQ(run({"gv-test", "x"}, []() -> int { throw gv::UsageError("conflict"); }), 2);
  EXPECT_EQ(run({"gv-test", "x"}, []() -> int { throw std::runtime_error("boom"); }), 1);
}

TEST(Cli, ErrorIsOneLineWithToolAndFile) {
  testing::internal::CaptureStderr();
  run({"gv-test", "x"}, []() -> int { throw gv::Error("in.ply", "truncated"); });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "gv-test: in.ply: truncated\n");
}

// The options that cannot change what is written stay out of it, so that files are the same bytes
// whatever the thread count.
TEST(Cli, ProvenanceHasArgumentsButNoTimeNorThreads) {
  run({"gv-test", "x", "--threads", "2"}, [] { return 0; });
  EXPECT_EQ(gv::provenance(), "gv-test 0.1.0 x");
  EXPECT_EQ(gv::context().threads, 2u);
  run({"gv-test", "-v", "x", "--threads=3", "--stats", "s.json", "-q"}, [] { return 0; });
  EXPECT_EQ(gv::provenance(), "gv-test 0.1.0 x");
}
