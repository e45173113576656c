#pragma once
// MapParams: a small in-memory Params (keys to values, nested tables) for tests
// that build elements and schedules from tables without a case file.
//
//   rub::testing::MapParams p("[element 1]");
//   p.set("type", "centreline_snub").set("clearance", 1e-4).set("rotor", "disk");
//
// error() formats "[element 1] key = value: what" like the case loader (without
// a file and line). Integers are accepted where a number is wanted, as toml++
// does. Every key asked for is recorded; unasked() lists the others.

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rub/elements/params.hpp"
#include "rub/model/error.hpp"

namespace rub::testing {

class MapParams final : public Params {
 public:
  using Tables = std::vector<std::shared_ptr<MapParams>>;
  using Entry = std::variant<double, long, bool, std::string, std::vector<double>,
                             std::vector<std::string>, std::shared_ptr<MapParams>, Tables>;

  explicit MapParams(std::string where = "[table]", std::filesystem::path base = ".")
      : where_(std::move(where)), base_(std::move(base)) {}

  MapParams& set(const std::string& key, double x) { return put(key, x); }
  MapParams& set(const std::string& key, int x) { return put(key, static_cast<long>(x)); }
  MapParams& set(const std::string& key, long x) { return put(key, x); }
  MapParams& set(const std::string& key, bool x) { return put(key, x); }
  MapParams& set(const std::string& key, const char* x) { return put(key, std::string(x)); }
  MapParams& set(const std::string& key, std::string x) { return put(key, std::move(x)); }
  MapParams& set(const std::string& key, std::vector<double> x) { return put(key, std::move(x)); }
  MapParams& set(const std::string& key, std::vector<std::string> x) {
    return put(key, std::move(x));
  }
  MapParams& set(const std::string& key, const MapParams& table) {
    auto t = std::make_shared<MapParams>(table);
    t->where_ = where_ + " " + key;
    return put(key, t);
  }
  MapParams& add(const std::string& key, const MapParams& table) {
    auto it = values_.find(key);
    if (it == values_.end()) it = values_.emplace(key, Tables{}).first;
    auto& list = std::get<Tables>(it->second);
    auto t = std::make_shared<MapParams>(table);
    t->where_ = where_ + " " + key + "[" + std::to_string(list.size() + 1) + "]";
    list.push_back(t);
    return *this;
  }
  MapParams& erase(const std::string& key) {
    values_.erase(key);
    return *this;
  }

  bool has(std::string_view key) const override {
    asked_.insert(std::string(key));
    return values_.count(std::string(key)) > 0;
  }
  double number(std::string_view key) const override {
    const Entry& e = get(key);
    if (auto* d = std::get_if<double>(&e)) return *d;
    if (auto* l = std::get_if<long>(&e)) return static_cast<double>(*l);
    throw error(key, "must be a number");
  }
  long integer(std::string_view key) const override {
    if (auto* l = std::get_if<long>(&get(key))) return *l;
    throw error(key, "must be an integer");
  }
  bool boolean(std::string_view key) const override {
    if (auto* b = std::get_if<bool>(&get(key))) return *b;
    throw error(key, "must be true or false");
  }
  std::string string(std::string_view key) const override {
    if (auto* s = std::get_if<std::string>(&get(key))) return *s;
    throw error(key, "must be a string");
  }
  std::vector<double> numbers(std::string_view key) const override {
    if (auto* v = std::get_if<std::vector<double>>(&get(key))) return *v;
    throw error(key, "must be an array of numbers");
  }
  std::vector<std::string> strings(std::string_view key) const override {
    if (auto* v = std::get_if<std::vector<std::string>>(&get(key))) return *v;
    throw error(key, "must be an array of strings");
  }
  std::unique_ptr<Params> table(std::string_view key) const override {
    if (auto* t = std::get_if<std::shared_ptr<MapParams>>(&get(key)))
      return std::make_unique<MapParams>(**t);
    throw error(key, "must be a table");
  }
  std::vector<std::unique_ptr<Params>> tables(std::string_view key) const override {
    const Entry& e = get(key);
    std::vector<std::unique_ptr<Params>> out;
    if (auto* t = std::get_if<Tables>(&e)) {
      for (const auto& p : *t) out.push_back(std::make_unique<MapParams>(*p));
      return out;
    }
    if (auto* t = std::get_if<std::shared_ptr<MapParams>>(&e)) {
      out.push_back(std::make_unique<MapParams>(**t));
      return out;
    }
    throw error(key, "must be an array of tables");
  }

  InputError error(std::string_view key, std::string_view what) const override {
    std::string message = where_ + " " + std::string(key);
    auto it = values_.find(std::string(key));
    if (it != values_.end()) message += " = " + format(it->second);
    message += ": ";
    message += what;
    return InputError(message);
  }
  std::filesystem::path path(std::string_view key) const override { return base_ / string(key); }
  std::string where() const override { return where_; }

  // Keys present in the table that nobody asked for.
  std::vector<std::string> unasked() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : values_)
      if (!asked_.count(k)) out.push_back(k);
    return out;
  }

  // Defaults the *_or getters took (and reference_omega a sweep resolved), as the
  // case loader would write them into the resolved case.
  void used_default(std::string_view key, const Value& value) const override {
    defaults_[std::string(key)] = value;
  }
  const std::map<std::string, Value>& defaults() const { return defaults_; }

 private:
  template <class T>
  MapParams& put(const std::string& key, T value) {
    values_[key] = Entry(std::move(value));
    return *this;
  }
  const Entry& get(std::string_view key) const {
    asked_.insert(std::string(key));
    auto it = values_.find(std::string(key));
    if (it == values_.end()) throw error(key, "is required");
    return it->second;
  }
  static std::string format(const Entry& e) {
    std::ostringstream s;
    s.precision(12);
    std::visit(
        [&s](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::string>) {
            s << '"' << x << '"';
          } else if constexpr (std::is_same_v<T, std::vector<double>> ||
                               std::is_same_v<T, std::vector<std::string>>) {
            s << '[';
            for (size_t i = 0; i < x.size(); ++i) s << (i ? ", " : "") << x[i];
            s << ']';
          } else if constexpr (std::is_same_v<T, bool>) {
            s << (x ? "true" : "false");
          } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, long>) {
            s << x;
          } else {
            s << "{...}";
          }
        },
        e);
    return s.str();
  }

  std::string where_;
  std::filesystem::path base_;
  std::map<std::string, Entry> values_;
  mutable std::set<std::string> asked_;
  mutable std::map<std::string, Value> defaults_;
};

}  // namespace rub::testing
