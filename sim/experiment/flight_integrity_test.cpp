// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_integrity.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/experiment/flight_result.hpp"
#include "sim/experiment/program_identity.hpp"

namespace ex = sim::experiment;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("fwsim_integrity_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST(ProgramIdentity, IsTheExecutablesBuildId) {
  // The host toolchains link with a GNU build ID, so the fallback (a hash of the file) is unused.
  const std::string& id = ex::program_identity();
  ASSERT_TRUE(id.starts_with("build-id:")) << id;
  EXPECT_GE(id.size(), std::string("build-id:").size() + 16U) << id;
  EXPECT_EQ(id.find_first_not_of("0123456789abcdef", 9), std::string::npos) << id;
  EXPECT_EQ(&ex::program_identity(), &id);  // computed once
}

TEST(FlightIntegrity, ResumesOnlyWhatThisBuildFlewForThisDesign) {
  TempDir tmp;
  ex::write_file_atomically(tmp.path / "f.json", "{}\n");
  ex::write_file_atomically(tmp.path / "f.csv", "t,x\n0,1\n");
  ex::record_integrity(tmp.path, "f", 7, "build-id:aa");
  EXPECT_EQ(ex::integrity_problem(tmp.path, "f", 7, "build-id:aa"), std::nullopt);
  EXPECT_EQ(ex::recorded_program(tmp.path, "f"), "build-id:aa");

  const auto other_build = ex::integrity_problem(tmp.path, "f", 7, "build-id:bb");
  ASSERT_TRUE(other_build.has_value());
  EXPECT_EQ(*other_build, "flown by another build of fwsim (build-id:aa, not build-id:bb)");
  EXPECT_TRUE(ex::integrity_problem(tmp.path, "f", 8, "build-id:aa").has_value());

  ex::write_file_atomically(tmp.path / "f.csv", "t,x\n0,2\n");
  EXPECT_EQ(ex::integrity_problem(tmp.path, "f", 7, "build-id:aa"),
            "f.csv: content differs from the recorded hash");
}

TEST(FlightIntegrity, ARecordWithoutItsBuildIsFlownAgain) {
  TempDir tmp;
  ex::write_file_atomically(tmp.path / "f.json", "{}\n");
  // A record as builds before the build was recorded wrote it.
  ex::write_file_atomically(
      tmp.path / "f.sum",
      R"({"id":"f","design_fnv1a64":"0000000000000007","files":{"f.json":{"bytes":3,)"
      R"("fnv1a64":"0000000000000000"}}})");
  EXPECT_EQ(ex::recorded_program(tmp.path, "f"), std::nullopt);
  EXPECT_EQ(ex::integrity_problem(tmp.path, "f", 7, ex::program_identity()),
            "flown by an earlier build of fwsim, which did not record itself");
}
