// results.h5 from a run folder's CSV tables (rub/cases/results_h5.hpp). The only
// file that includes hdf5.h.

#include "rub/cases/results_h5.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>

#include "rub/model/error.hpp"

namespace rub {
namespace {

namespace fs = std::filesystem;

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> columns;
};

// One CSV line into cells ("..." quoting with "" for a quote, as study.csv writes).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool read_csv(const fs::path& file, CsvTable* t) {
  std::ifstream in(file);
  std::string line;
  if (!in) return false;
  if (!std::getline(in, line)) throw InputError(file.string() + ": no header line");
  t->header = cells(line);
  t->columns.assign(t->header.size(), {});
  while (std::getline(in, line)) {
    const auto c = cells(line);
    if (c.size() != t->header.size()) continue;  // a row cut short
    for (size_t k = 0; k < c.size(); ++k) t->columns[k].push_back(c[k]);
  }
  return true;
}

// Numbers when every non-empty cell is one (empty cells: NaN).
bool as_numbers(const std::vector<std::string>& column, std::vector<double>* out) {
  out->clear();
  for (const auto& s : column) {
    if (s.empty()) {
      out->push_back(std::nan(""));
      continue;
    }
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return false;
    out->push_back(x);
  }
  return true;
}

// The unit of a channel label (history.csv, and frf.csv's <label>:hK / :max).
std::string channel_unit(const std::string& label) {
  const auto colon = label.find(':');
  if (label.rfind("element.", 0) == 0 && colon != std::string::npos) {
    const std::string probe = label.substr(colon + 1);
    if (probe.find("force") != std::string::npos) return "N";
    for (const char* len : {"incursion", "gap", "wear", "depth", "penetration", "radius"})
      if (probe.find(len) != std::string::npos) return "m";
    return "";
  }
  std::string dof = label.substr(0, colon);
  const std::string what = colon == std::string::npos ? "" : label.substr(colon + 1);
  const auto dot = dof.rfind('.');
  const std::string comp = dot == std::string::npos ? "" : dof.substr(dot + 1);
  std::string unit;
  if (comp == "x" || comp == "y" || comp == "z" || comp == "u" || comp == "v" || comp == "w") unit = "m";
  else if (comp == "rx" || comp == "ry" || comp == "rz") unit = "rad";
  else return "";  // a generalised coordinate
  return what == "v" ? unit + "/s" : unit;
}

std::string unit_of(const std::string& group, const std::string& column) {
  if (column == "t" || column == "wall_time_s") return "s";
  if (column == "theta" || column == "angle") return "rad";
  if (column == "omega") return "rad/s";
  if (column == "stable" || column == "element" || column == "cell" || column == "exit_status") return "1";
  if (column == "frequency_hz") return "Hz";
  if (group == "contacts") return column == "t_start" || column == "t_end" ? "s" : "1";
  if (group == "fft") return channel_unit(column);
  if (group == "wear") return column == "wear" ? "m" : "";
  if (group == "history") return channel_unit(column);
  if (group == "frf") {
    const auto colon = column.rfind(':');
    return colon == std::string::npos ? "" : channel_unit(column.substr(0, colon));
  }
  return "";
}

// hid_t owner that closes with the right H5*close.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const fs::path& file, const char* what)
      : id_(id), close_(close) {
    if (id_ < 0) throw InputError(file.string() + ": HDF5: cannot create " + what);
  }
  ~Handle() { close_(id_); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const fs::path& file, const std::string& what) {
  if (status < 0) throw InputError(file.string() + ": HDF5: cannot write " + what);
}

void string_attribute(hid_t on, const char* name, const std::string& value, const fs::path& file) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, file, "a string type");
  check(H5Tset_size(type, value.size() + 1), file, name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, file, "a dataspace");
  Handle attr(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file, name);
  check(H5Awrite(attr, type, value.c_str()), file, name);
}

void write_table(hid_t h5, const std::string& group, const CsvTable& t, const fs::path& file) {
  Handle g(H5Gcreate2(h5, ("/" + group).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
           H5Gclose, file, ("group /" + group).c_str());
  for (size_t k = 0; k < t.header.size(); ++k) {
    std::string name = t.header[k];
    for (char& c : name)
      if (c == '/') c = '_';
    const std::vector<std::string>& col = t.columns[k];
    const hsize_t n = col.size();
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, file, "a dataspace");
    std::vector<double> numbers;
    const bool numeric = name != "case" && as_numbers(col, &numbers);
    if (numeric) {
      Handle ds(H5Dcreate2(g, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                           H5P_DEFAULT),
                H5Dclose, file, name.c_str());
      if (n > 0)
        check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, numbers.data()), file, name);
      string_attribute(ds, "units", unit_of(group, t.header[k]), file);
    } else {
      size_t width = 1;
      for (const auto& s : col) width = std::max(width, s.size() + 1);
      std::vector<char> buffer(width * col.size(), '\0');
      for (size_t i = 0; i < col.size(); ++i) std::memcpy(&buffer[i * width], col[i].data(), col[i].size());
      Handle type(H5Tcopy(H5T_C_S1), H5Tclose, file, "a string type");
      check(H5Tset_size(type, width), file, name);
      Handle ds(H5Dcreate2(g, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                H5Dclose, file, name.c_str());
      if (n > 0) check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), file, name);
      string_attribute(ds, "units", "", file);
    }
  }
}

// The tables converted, file and group (the first one present names the program).
constexpr std::pair<const char*, const char*> kTables[] = {
    {"history.csv", "history"}, {"frf.csv", "frf"},           {"wear.csv", "wear"},
    {"study.csv", "study"},     {"contacts.csv", "contacts"}, {"fft.csv", "fft"}};

}  // namespace

std::vector<fs::path> write_results_h5(const fs::path& dir, bool remove_csv) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as InputError
  const fs::path target = dir / "results.h5";
  const fs::path tmp = dir / (".results.h5." + std::to_string(getpid()) + ".tmp");
  std::vector<fs::path> done;
  std::string program;
  bool any = false;
  for (const auto& [name, group] : kTables) any = any || fs::exists(dir / name);
  if (!any)
    throw InputError(dir.string() + ": no history.csv, frf.csv, wear.csv, study.csv, contacts.csv or "
                     "fft.csv to convert");
  {
    Handle h5(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, tmp,
              "the file");
    for (const auto& [name, group] : kTables) {
      CsvTable t;
      if (!read_csv(dir / name, &t)) continue;
      write_table(h5, group, t, tmp);
      done.push_back(name);
      if (program.empty()) program = group == std::string("history") ? "rubtm"
                                     : group == std::string("frf")   ? "rubhb"
                                     : group == std::string("study") ? "rubstudy"
                                                                     : "";
    }
    string_attribute(h5, "program", program, tmp);
    string_attribute(h5, "source", fs::absolute(dir).lexically_normal().string(), tmp);
    check(H5Fflush(h5, H5F_SCOPE_GLOBAL), tmp, "the file");
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(target.string() + ": cannot rename into place");
  }
  if (remove_csv)
    for (const auto& name : done) fs::remove(dir / name, ec);
  return done;
}

}  // namespace rub
