// SPDX-License-Identifier: MIT
// The one input path: every bad file or document is an InputError naming the file and the place,
// short, never the document; nothing aborts, nothing recurses on the input's depth.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/io/input_file.hpp"
#include "sim/io/json_input.hpp"
#include "sim/io/toml_input.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("sim_io_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const sim::io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string json_error(const std::string& text) {
  return error_of([&] { sim::io::parse_json(text, "in.json"); });
}

TEST(InputFile, ReadsAWholeFile) {
  const fs::path p = write("a.txt", std::string("x\0y\n", 4));
  EXPECT_EQ(sim::io::read_text_file(p), std::string("x\0y\n", 4));
}

TEST(InputFile, MissingDirectoryUnreadableAndTooLargeAreNamed) {
  const fs::path d = temp_dir();
  EXPECT_EQ(error_of([&] { sim::io::read_text_file(d / "nope.json"); }),
            (d / "nope.json").string() + ": no such file");
  EXPECT_EQ(error_of([&] { sim::io::read_text_file(d); }),
            d.string() + ": is a directory, not a file");
  const fs::path f = write("plain.txt", "abc");
  EXPECT_EQ(error_of([&] { sim::io::read_text_file(f / "x"); }),
            (f / "x").string() + ": cannot open: Not a directory");
  EXPECT_EQ(error_of([&] { sim::io::read_text_file(f, 2); }),
            f.string() + ": too large (3 bytes, at most 2)");
  // A device that never ends is cut at the limit, not read forever.
  EXPECT_EQ(error_of([] { sim::io::read_text_file("/dev/zero", 1000); }),
            "/dev/zero: too large (more than 1000 bytes)");
  EXPECT_EQ(error_of([] { sim::io::read_text_file(""); }), "(empty file name): no such file");
}

TEST(JsonInput, ParsesWhatNlohmannParses) {
  const nlohmann::json j =
      sim::io::parse_json(R"({"a": [1, -2, 3.5, "s", null, true, {"b": {}}], "c": []})", "x");
  EXPECT_EQ(j,
            nlohmann::json::parse(R"({"a": [1, -2, 3.5, "s", null, true, {"b": {}}], "c": []})"));
  EXPECT_EQ(sim::io::parse_json("7", "x"), 7);
  EXPECT_EQ(sim::io::parse_json("18446744073709551615", "x").get<std::uint64_t>(),
            18446744073709551615ULL);
  EXPECT_EQ(sim::io::parse_json("1.7976931348623157e308", "x").get<double>(),
            1.7976931348623157e308);
}

TEST(JsonInput, NumberBeyondDoubleNamesItsKey) {
  EXPECT_EQ(json_error(R"({"mass_kg": 1e309})"),
            "in.json: mass_kg: number 1e309 is beyond the range of a double (line 1, column 17)");
  EXPECT_EQ(
      json_error("{\"s\": [{\"a\": 1},\n {\"b\": [0, -1e400]}]}"),
      "in.json: s[1].b[1]: number -1e400 is beyond the range of a double (line 2, column 17)");
  EXPECT_EQ(json_error("[1e999]"),
            "in.json: [0]: number 1e999 is beyond the range of a double (line 1, column 6)");
}

TEST(JsonInput, DeepNestingIsRefusedBeforeItIsBuilt) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string e = json_error(deep);
  EXPECT_NE(e.find(": nested deeper than 64 levels"), std::string::npos) << e;
  EXPECT_LT(e.size(), 300U) << "the path is cut, the document never quoted";
  const std::string objects = [] {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += "{\"k\":";
    return s + "1" + std::string(100000, '}');
  }();
  EXPECT_NE(json_error(objects).find("k.k.k"), std::string::npos);
  EXPECT_NO_THROW(sim::io::parse_json(std::string(64, '[') + std::string(64, ']'), "x"));
  EXPECT_NE(json_error(std::string(65, '[') + std::string(65, ']')), "(no error)");
}

TEST(JsonInput, DuplicateKeysAreRefused) {
  EXPECT_EQ(json_error(R"({"a": {"b": 1, "b": 2}})"), "in.json: a.b: duplicate key");
}

TEST(JsonInput, SyntaxErrorsHaveLineAndColumnAndAShortExcerpt) {
  EXPECT_EQ(json_error("{\n  \"a\": tru\n}"),
            "in.json: not valid JSON: line 2, column 11: syntax error while parsing value - "
            "invalid literal (at '\"a\": tru<U+000A>')");
  EXPECT_EQ(json_error(""),
            "in.json: not valid JSON: line 1, column 1: syntax error while parsing value - "
            "unexpected end of input; "
            "expected '[', '{', or a literal");
  const std::string e = json_error("\"" + std::string(1'000'000, 'x'));  // unterminated string
  EXPECT_LT(e.size(), 300U) << e.substr(0, 300);
  EXPECT_NE(e.find("xxx..."), std::string::npos) << e;
  EXPECT_NE(json_error("{} {}"), "(no error)");  // trailing text
}

TEST(JsonInput, LoadsFilesAndNamesThem) {
  const fs::path ok = write("ok.json", R"({"a": 1})");
  EXPECT_EQ(sim::io::load_json_file(ok)["a"], 1);
  const fs::path bad = write("bad.json", R"({"a": 1e309})");
  EXPECT_EQ(error_of([&] { sim::io::load_json_file(bad); }),
            bad.string() + ": a: number 1e309 is beyond the range of a double (line 1, column 11)");
  EXPECT_EQ(error_of([&] { sim::io::load_json_file(temp_dir()); }),
            temp_dir().string() + ": is a directory, not a file");
}

TEST(JsonInput, DescribeNeverDumpsStructure) {
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 1000; ++i) big.push_back(i);
  EXPECT_EQ(sim::io::describe_value(big), "an array of 1000 values");
  EXPECT_EQ(sim::io::describe_value(nlohmann::json::object({{"a", 1}})), "an object of 1 keys");
  EXPECT_EQ(sim::io::describe_value(std::string(100, 'y')), "\"" + std::string(40, 'y') + "...\"");
  EXPECT_EQ(sim::io::describe_value(2.5), "2.5");
  EXPECT_EQ(sim::io::key_path("", "a"), "a");
  EXPECT_EQ(sim::io::key_path("a", "b"), "a.b");
  EXPECT_EQ(sim::io::index_path("a.b", 3), "a.b[3]");
}

TEST(TomlInput, ErrorsHaveFileLineAndColumn) {
  EXPECT_EQ(
      sim::io::parse_toml("a = 1\n[t]\nb = \"x\"\n", "d.toml")["t"]["b"].value_or(std::string()),
      "x");
  const std::string e = error_of([] { sim::io::parse_toml("a = 1\nb = = 2\n", "d.toml"); });
  EXPECT_EQ(e.rfind("d.toml: not valid TOML: line 2, column ", 0), 0U) << e;
  const std::string deep = "a = " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  const std::string d = error_of([&] { sim::io::parse_toml(deep, "d.toml"); });
  EXPECT_EQ(d.rfind("d.toml: not valid TOML: line 1, column ", 0), 0U) << d.substr(0, 300);
  EXPECT_LT(d.size(), 300U);
  const fs::path dir = temp_dir();
  EXPECT_EQ(error_of([&] { sim::io::load_toml_file(dir); }),
            dir.string() + ": is a directory, not a file");
}

}  // namespace
