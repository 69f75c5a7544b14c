// SPDX-License-Identifier: MIT
#include "sim/experiment/design_file.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <toml++/toml.h>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "sim/io/input_file.hpp"
#include "sim/io/toml_input.hpp"

namespace sim::experiment {

namespace {

/// Reads one table's keys into the design, reporting "FILE: path: problem".
class Reader {
 public:
  explicit Reader(std::string_view file) : file_(file) {}

  [[noreturn]] void fail(std::string_view path, std::string_view problem) const {
    throw DesignFileError(fmt::format("{}: {}: {}", file_, path, problem));
  }

  void only_keys(const toml::table& t, std::string_view path,
                 std::initializer_list<std::string_view> keys) const {
    for (const auto& [k, v] : t) {
      bool known = false;
      for (const std::string_view want : keys) known = known || k.str() == want;
      if (!known) {
        std::string list;
        for (const std::string_view want : keys)
          list += (list.empty() ? "" : ", ") + std::string(want);
        fail(join(path, k.str()), fmt::format("unknown key (known here: {})", list));
      }
    }
  }

  static std::string join(std::string_view path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
  }

  double number(const toml::node& n, std::string_view path) const {
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = n.as_floating_point()) {
      if (!std::isfinite(f->get())) fail(path, "not a finite number");
      return f->get();
    }
    fail(path, "expected a number");
  }

  std::uint64_t integer(const toml::node& n, std::string_view path, std::uint64_t lo,
                        std::uint64_t hi) const {
    const auto* i = n.as_integer();
    if (i == nullptr) fail(path, "expected an integer");
    const std::int64_t v = i->get();
    if (v < 0 || static_cast<std::uint64_t>(v) < lo || static_cast<std::uint64_t>(v) > hi) {
      fail(path, fmt::format("{} out of range [{}, {}]", v, lo, hi));
    }
    return static_cast<std::uint64_t>(v);
  }

  std::string string(const toml::node& n, std::string_view path) const {
    const auto* s = n.as_string();
    if (s == nullptr) fail(path, "expected a string");
    return s->get();
  }

  bool boolean(const toml::node& n, std::string_view path) const {
    const auto* b = n.as_boolean();
    if (b == nullptr) fail(path, "expected true or false");
    return b->get();
  }

  const toml::table& table(const toml::node& n, std::string_view path) const {
    const auto* t = n.as_table();
    if (t == nullptr) fail(path, "expected a table");
    return *t;
  }

  const toml::array& array(const toml::node& n, std::string_view path) const {
    const auto* a = n.as_array();
    if (a == nullptr) fail(path, "expected an array");
    return *a;
  }

  ParamList params(const toml::node& n, std::string_view path) const {
    ParamList out;
    for (const auto& [k, v] : table(n, path))
      out.emplace_back(std::string(k.str()), number(v, join(path, k.str())));
    return out;
  }

  std::vector<std::string> strings(const toml::node& n, std::string_view path) const {
    std::vector<std::string> out;
    const toml::array& a = array(n, path);
    for (std::size_t i = 0; i < a.size(); ++i)
      out.push_back(string(*a.get(i), fmt::format("{}[{}]", path, i)));
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

ExperimentDesign parse_design_toml(std::string_view text, std::string_view name) {
  toml::table root;
  try {
    root = io::parse_toml(text, name);
  } catch (const io::InputError& e) {
    throw DesignFileError(e.what());
  }
  const Reader r(name);
  ExperimentDesign d = default_design(false);
  r.only_keys(
      root, "",
      {"seeds", "first_seed", "plan", "duration_s", "failure_on_s", "track_rate_hz", "ulog_rate_hz",
       "reference", "environment", "params", "controller", "condition", "sweep"});
  if (const toml::node* n = root.get("seeds"))
    d.seed_count = static_cast<std::uint32_t>(r.integer(*n, "seeds", 1, kMaxSeeds));
  if (const toml::node* n = root.get("first_seed")) {
    d.first_seed = r.integer(*n, "first_seed", 0, std::numeric_limits<std::int64_t>::max());
  }
  if (const toml::node* n = root.get("plan")) d.plan = r.string(*n, "plan");
  if (const toml::node* n = root.get("duration_s")) d.duration_s = r.number(*n, "duration_s");
  if (const toml::node* n = root.get("failure_on_s")) d.failure_on_s = r.number(*n, "failure_on_s");
  if (const toml::node* n = root.get("track_rate_hz"))
    d.track_rate_hz = r.number(*n, "track_rate_hz");
  if (const toml::node* n = root.get("ulog_rate_hz")) d.ulog_rate_hz = r.number(*n, "ulog_rate_hz");
  if (const toml::node* n = root.get("reference")) d.reference = r.string(*n, "reference");
  if (const toml::node* n = root.get("environment")) {
    const toml::table& env = r.table(*n, "environment");
    r.only_keys(env, "environment", {"wind_north_m_s", "wind_east_m_s", "turbulence_w20_m_s"});
    if (const toml::node* m = env.get("wind_north_m_s"))
      d.wind_north_m_s = r.number(*m, "environment.wind_north_m_s");
    if (const toml::node* m = env.get("wind_east_m_s"))
      d.wind_east_m_s = r.number(*m, "environment.wind_east_m_s");
    if (const toml::node* m = env.get("turbulence_w20_m_s")) {
      d.turbulence_w20_m_s = r.number(*m, "environment.turbulence_w20_m_s");
    }
  }
  if (const toml::node* n = root.get("params")) d.params = r.params(*n, "params");
  if (const toml::node* n = root.get("controller")) {
    const toml::array& a = r.array(*n, "controller");
    if (a.empty()) r.fail("controller", "empty (leave it out for the default controllers)");
    d.controllers.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = fmt::format("controller[{}]", i);
      const toml::table& t = r.table(*a.get(i), p);
      r.only_keys(t, p, {"name", "base", "params"});
      ControllerDef c;
      const toml::node* nm = t.get("name");
      if (nm == nullptr) r.fail(p, "no name");
      c.name = r.string(*nm, p + ".name");
      if (const toml::node* m = t.get("base")) c.base = r.string(*m, p + ".base");
      if (const toml::node* m = t.get("params")) c.params = r.params(*m, p + ".params");
      d.controllers.push_back(std::move(c));
    }
  }
  if (const toml::node* n = root.get("condition")) {
    const toml::array& a = r.array(*n, "condition");
    if (a.empty()) r.fail("condition", "empty (leave it out for clean and failure)");
    d.conditions.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = fmt::format("condition[{}]", i);
      const toml::table& t = r.table(*a.get(i), p);
      r.only_keys(t, p, {"name", "failure", "profile", "params", "failure_table"});
      ConditionDef c;
      const toml::node* nm = t.get("name");
      if (nm == nullptr) r.fail(p, "no name");
      c.name = r.string(*nm, p + ".name");
      if (const toml::node* m = t.get("profile")) c.profile = r.string(*m, p + ".profile");
      c.failure = !c.profile.empty();
      if (const toml::node* m = t.get("failure")) c.failure = r.boolean(*m, p + ".failure");
      if (const toml::node* m = t.get("params")) c.params = r.params(*m, p + ".params");
      if (const toml::node* m = t.get("failure_table")) {
        // Relative to the design file; read now so that a bad table is a design error.
        std::filesystem::path f = r.string(*m, p + ".failure_table");
        if (f.empty()) r.fail(p + ".failure_table", "empty (leave it out for FW_AF_TABLE's table)");
        if (f.is_relative()) f = std::filesystem::path(name).parent_path() / f;
        c.failure_table = f.lexically_normal().string();
        try {
          (void)load_failure_table_file(c.failure_table);
        } catch (const FailureInputError& e) {
          r.fail(p + ".failure_table", e.what());
        }
      }
      d.conditions.push_back(std::move(c));
    }
  }
  if (const toml::node* n = root.get("sweep")) {
    const toml::array& a = r.array(*n, "sweep");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = fmt::format("sweep[{}]", i);
      const toml::table& t = r.table(*a.get(i), p);
      r.only_keys(t, p, {"param", "values", "controllers"});
      SweepDef s;
      const toml::node* pm = t.get("param");
      if (pm == nullptr) r.fail(p, "no param");
      s.param = r.string(*pm, p + ".param");
      const toml::node* vs = t.get("values");
      if (vs == nullptr) r.fail(p, "no values");
      const toml::array& va = r.array(*vs, p + ".values");
      if (va.empty()) r.fail(p + ".values", "empty: a sweep needs at least one value");
      for (std::size_t k = 0; k < va.size(); ++k)
        s.values.push_back(r.number(*va.get(k), fmt::format("{}.values[{}]", p, k)));
      if (const toml::node* m = t.get("controllers"))
        s.controllers = r.strings(*m, p + ".controllers");
      d.sweeps.push_back(std::move(s));
    }
  }
  if (const std::string bad = validate(d); !bad.empty())
    throw DesignFileError(fmt::format("{}: {}", name, bad));
  return d;
}

ExperimentDesign read_design_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = io::read_text_file(path);
  } catch (const io::InputError& e) {
    throw DesignFileError(e.what());
  }
  return parse_design_toml(text, path.string());
}

namespace {

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// The shortest text that reads back to the same double ("3000" reads as a TOML integer, which the
/// reader takes as the same number).
std::string num(double v) {
  return fmt::format("{}", v);
}

std::string inline_params(const ParamList& l) {
  std::string out = "{ ";
  for (std::size_t i = 0; i < l.size(); ++i)
    out += fmt::format("{}{} = {}", i ? ", " : "", l[i].first, num(l[i].second));
  return out + (l.empty() ? "}" : " }");
}

}  // namespace

std::string design_toml(const ExperimentDesign& d) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(
      out,
      "# fwsim experiment design (fwsim experiment --design FILE; see sim/experiment/README.md)\n");
  fmt::format_to(
      out, "seeds = {}\nfirst_seed = {}\nplan = {}\nduration_s = {}\nfailure_on_s = {}\n",
      d.seed_count, d.first_seed, toml_string(d.plan), num(d.duration_s), num(d.failure_on_s));
  fmt::format_to(out, "track_rate_hz = {}\nulog_rate_hz = {}\nreference = {}\n",
                 num(d.track_rate_hz), num(d.ulog_rate_hz), toml_string(d.reference));
  fmt::format_to(
      out, "\n[environment]\nwind_north_m_s = {}\nwind_east_m_s = {}\nturbulence_w20_m_s = {}\n",
      num(d.wind_north_m_s), num(d.wind_east_m_s), num(d.turbulence_w20_m_s));
  fmt::format_to(out, "\n[params]\n");
  for (const auto& [n, v] : d.params) fmt::format_to(out, "{} = {}\n", n, num(v));
  for (const ControllerDef& c : d.controllers) {
    fmt::format_to(out, "\n[[controller]]\nname = {}\n", toml_string(c.name));
    if (!c.base.empty()) fmt::format_to(out, "base = {}\n", toml_string(c.base));
    fmt::format_to(out, "params = {}\n", inline_params(c.params));
  }
  for (const ConditionDef& c : d.conditions) {
    fmt::format_to(out, "\n[[condition]]\nname = {}\nfailure = {}\n", toml_string(c.name),
                   c.failure);
    if (!c.profile.empty()) fmt::format_to(out, "profile = {}\n", toml_string(c.profile));
    fmt::format_to(out, "params = {}\n", inline_params(c.params));
    if (!c.failure_table.empty())
      fmt::format_to(out, "failure_table = {}\n", toml_string(c.failure_table));
  }
  for (const SweepDef& s : d.sweeps) {
    fmt::format_to(out, "\n[[sweep]]\nparam = {}\nvalues = [", toml_string(s.param));
    for (std::size_t i = 0; i < s.values.size(); ++i)
      fmt::format_to(out, "{}{}", i ? ", " : "", num(s.values[i]));
    fmt::format_to(out, "]\ncontrollers = [");
    for (std::size_t i = 0; i < s.controllers.size(); ++i)
      fmt::format_to(out, "{}{}", i ? ", " : "", toml_string(s.controllers[i]));
    fmt::format_to(out, "]\n");
  }
  return fmt::to_string(b);
}

}  // namespace sim::experiment
