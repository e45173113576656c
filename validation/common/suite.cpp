#include "suite.hpp"

#include <cstdio>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "rub/cases/cli.hpp"

namespace rub::validation {
namespace {

int run_app(App app, const std::vector<std::string>& args) {
  std::vector<std::string> all = {app == App::rubtm ? "rubtm" : "rubhb", "--quiet"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const auto& a : all) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  return run_cli(app, static_cast<int>(all.size()), argv.data());
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::filesystem::path source_dir() { return RUB_SOURCE_DIR; }
std::filesystem::path case_path(const std::string& suite, const std::string& name) {
  return source_dir() / "validation" / suite / name;
}

int run_rubtm(const std::vector<std::string>& args) { return run_app(App::rubtm, args); }
int run_rubhb(const std::vector<std::string>& args) { return run_app(App::rubhb, args); }

const std::vector<double>& Table::operator[](const std::string& name) const {
  auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error("no column '" + name + "'");
  return it->second;
}

Table read_table(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv.string() + ": cannot open");
  Table t;
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  std::stringstream head(line);
  for (std::string h; std::getline(head, h, ',');) {
    t.header.push_back(h);
    t.columns[h];
  }
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream row(line);
    size_t k = 0;
    for (std::string v; std::getline(row, v, ',') && k < t.header.size(); ++k)
      t.columns[t.header[k]].push_back(std::strtod(v.c_str(), nullptr));
  }
  return t;
}

namespace {
std::string json_raw(const std::filesystem::path& json, const std::string& key) {
  std::ifstream in(json);
  if (!in) throw std::runtime_error(json.string() + ": cannot open");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::string quoted = "\"" + key + "\"";
  const auto at = text.find(quoted);
  if (at == std::string::npos) throw std::runtime_error(json.string() + ": no key " + key);
  auto p = text.find(':', at + quoted.size()) + 1;
  while (p < text.size() && text[p] == ' ') ++p;
  if (text[p] == '"') return text.substr(p + 1, text.find('"', p + 1) - p - 1);
  if (text[p] == '[') return text.substr(p + 1, text.find(']', p) - p - 1);
  const auto end = text.find_first_of(",\n}", p);
  return text.substr(p, end - p);
}
}  // namespace

double json_number(const std::filesystem::path& json, const std::string& key) {
  return std::strtod(json_raw(json, key).c_str(), nullptr);
}
std::string json_text(const std::filesystem::path& json, const std::string& key) {
  return json_raw(json, key);
}

std::vector<double> json_numbers(const std::filesystem::path& json, const std::string& key) {
  std::vector<double> out;
  std::stringstream items(json_raw(json, key));
  for (std::string v; std::getline(items, v, ',');)
    if (v.find_first_not_of(" \n") != std::string::npos) out.push_back(std::strtod(v.c_str(), nullptr));
  return out;
}

bool plot(const std::vector<std::string>& args) {
  std::string cmd = "/usr/bin/python3 ";
  cmd += shell_quote((source_dir() / "scripts/rubplot.py").string());
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd += " > /dev/null";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::cerr << "validation: plotting failed (" << cmd << ")\n";
  return rc == 0;
}

std::string num(double x) {
  char s[40];
  std::snprintf(s, sizeof(s), "%.17g", x);
  return s;
}

void write_table(const std::filesystem::path& csv, const std::vector<std::string>& header,
                 const std::vector<std::vector<double>>& rows) {
  std::filesystem::create_directories(csv.parent_path());
  std::ofstream out(csv);
  for (size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << "\n";
  out.precision(17);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
    out << "\n";
  }
}

}  // namespace rub::validation
