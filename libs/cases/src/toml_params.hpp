#pragma once
// TomlParams: rub::Params over one toml++ table of a case file (private to libs/cases).
//
// Every key asked for (has() or a getter) is recorded as allowed; check_unknown()
// afterwards reports any key of the table that nobody asked for, naming the
// file, line and column, the key and the keys allowed there. Defaults taken by
// the *_or getters and paths resolved against the case folder are recorded and
// written back into the table by finalize(), so that the table becomes the
// resolved case (every default filled in, every path absolute).
//
// Locations: a key read from the file is reported as "case.toml:LINE:COL"; a key
// given by --set as "case.toml: --set key=value" (or "-o DIR"); a missing key at its table.

#include <toml++/toml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rub/elements/params.hpp"

namespace rub::detail {

// What every table of one case shares: how to name the file, where relative
// paths start, and which dotted paths came from the command line (path -> "--set key=value").
struct CaseContext {
  std::string file;                          // as shown in messages
  std::filesystem::path base;                // folder of the case file
  std::map<std::string, std::string> overrides;
};

// Formats a node's value for messages: numbers shortest round-trip, strings quoted.
std::string format_value(const toml::node& node);
// "number", "string", "array", ...
std::string type_name(const toml::node& node);
// "case.toml:12:5" for a source region (just the file when it has no line).
std::string location(const CaseContext& ctx, const toml::source_region& source);

class TomlParams final : public Params {
 public:
  // table must outlive this object. where: "[element 3]", "[speed]", "" for the top level.
  // path: the dotted --set path of the table ("element.3", "speed", "").
  TomlParams(toml::table* table, std::string where, std::string path, const CaseContext* ctx);

  bool has(std::string_view key) const override;
  double number(std::string_view key) const override;
  long integer(std::string_view key) const override;
  bool boolean(std::string_view key) const override;
  std::string string(std::string_view key) const override;
  std::vector<double> numbers(std::string_view key) const override;
  std::vector<std::string> strings(std::string_view key) const override;
  std::unique_ptr<Params> table(std::string_view key) const override;
  std::vector<std::unique_ptr<Params>> tables(std::string_view key) const override;
  InputError error(std::string_view key, std::string_view what) const override;
  std::filesystem::path path(std::string_view key) const override;
  std::string where() const override { return where_; }
  void used_default(std::string_view key, const Value& value) const override;

  // The same as table(), typed, so that the loader can use keys()/node().
  TomlParams child(std::string_view key) const;
  std::vector<TomlParams> children(std::string_view key) const;
  // Keys present in the table, in file order; node(key) marks the key as asked.
  std::vector<std::string> keys() const;
  const toml::node* node(std::string_view key) const;
  // Marks a key as allowed without reading it.
  void allow(std::string_view key) const;
  // "file:line:col" of a key (or the override, or the table).
  std::string locate(std::string_view key) const;
  std::string locate_table() const;
  InputError table_error(std::string_view what) const;

  // Throws the InputError for the first key nobody asked for (recursively into
  // the tables handed out by table()/tables()).
  void check_unknown() const;
  // Writes recorded defaults and resolved paths into the table (recursively).
  void finalize() const;

  toml::table* raw() const { return state_->table; }
  const std::string& dotted() const { return path_; }

 private:
  struct State {
    toml::table* table = nullptr;
    std::set<std::string, std::less<>> asked;
    std::vector<std::pair<std::string, Value>> defaults;
    std::vector<std::pair<std::string, std::string>> paths;
    std::vector<TomlParams> children;
  };
  const toml::node& require(std::string_view key) const;
  std::string key_path(std::string_view key) const;

  std::shared_ptr<State> state_;
  std::string where_;
  std::string path_;
  const CaseContext* ctx_;
};

}  // namespace rub::detail
