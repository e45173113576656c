#pragma once
// Support for the validation suites: run rubtm / rubhb in-process through the
// same command line as the apps (rub::run_cli), read their CSV and JSON
// results, and draw the comparison plots with scripts/rubplot.py.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace rub::validation {

// Source tree root (RUB_SOURCE_DIR) and the suite's own scratch output root,
// build/validation-out/<suite target> (suite_output.cpp, compiled into each suite
// with its RUB_SUITE_OUT): no two suite variants write the same folder.
std::filesystem::path source_dir();
std::filesystem::path output_root();
// A case file of a suite: validation/<suite>/<name>.
std::filesystem::path case_path(const std::string& suite, const std::string& name);

// Runs `rubtm` or `rubhb` with arguments (case file, --set ..., -o ...) and
// returns its exit status; --quiet is added.
int run_rubtm(const std::vector<std::string>& args);
int run_rubhb(const std::vector<std::string>& args);

// A CSV file with a header row: columns by name.
struct Table {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> columns;
  size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  const std::vector<double>& operator[](const std::string& name) const;  // throws if absent
  bool has(const std::string& name) const { return columns.count(name) > 0; }
};
Table read_table(const std::filesystem::path& csv);

// A number or string field of a flat JSON object (summary.json).
double json_number(const std::filesystem::path& json, const std::string& key);
std::string json_text(const std::filesystem::path& json, const std::string& key);
// An array of numbers of a flat JSON object ("turning_point_omegas": [1, 2]).
std::vector<double> json_numbers(const std::filesystem::path& json, const std::string& key);

// Runs scripts/rubplot.py with the given arguments (best effort: returns false
// and prints why when /usr/bin/python3 or matplotlib is missing).
bool plot(const std::vector<std::string>& args);

// x as text that reads back to the same double ("%.17g"): --set values, folder names.
std::string num(double x);

// Writes a CSV of named columns (for TM points drawn on top of an HB curve).
void write_table(const std::filesystem::path& csv, const std::vector<std::string>& header,
                 const std::vector<std::vector<double>>& rows);

}  // namespace rub::validation
