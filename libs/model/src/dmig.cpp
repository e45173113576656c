// NASTRAN punch DMIG reader: small field (8-column fields), large field
// (DMIG*, 16-column fields, '*' continuations), free field (commas), the
// continuation forms +xxx, *xxx and blank, Fortran/NASTRAN numbers (1.0D+3,
// 3.+5, -4.5-3), symmetric (IFO 6, one triangle stored) and square (IFO 1)
// matrices. Fields are cut by column position, never by blanks, so numbers
// that run into each other are read as NASTRAN reads them.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

using detail::quote_token;

struct Field {
  std::string text;  // trimmed
  long line = 0;
};

// One bulk-data entry with its continuations: the name (field 1, upper case,
// without the large-field '*') and the data fields 2..9 of every physical card
// in order (a large-field card contributes 4 fields, a small-field one 8).
struct Card {
  std::string name;
  long line = 0;
  std::vector<Field> fields;
};

std::string expand_tabs(std::string_view line) {
  std::string out;
  for (char c : line) {
    if (c == '\t') {
      do out += ' ';
      while (out.size() % 8 != 0);
    } else {
      out += c;
    }
  }
  return out;
}

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// A continuation announced in field 10 (`marker` on line `line`) that never came.
[[noreturn]] void fail_missing_continuation(const std::string& file, long line,
                                            const std::string& marker) {
  throw input_error(file, line,
                    "field 10 " + quote_token(marker) +
                        " announces a continuation card, but none follows (truncated file?)");
}

std::vector<Card> parse_cards(const std::string& file, const std::vector<std::string>& lines) {
  std::vector<Card> cards;
  std::string pending;  // field 10 of the last physical card, when not blank
  long pending_line = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const long line = static_cast<long>(i) + 1;
    const std::string text = expand_tabs(lines[i]);
    if (detail::trim(text).empty() || text.front() == '$') continue;
    std::string first;
    std::vector<std::string_view> data;
    std::vector<std::string_view> free_tokens;
    const bool free_field = text.find(',') != std::string::npos;
    if (free_field) {
      free_tokens = detail::split_char(text, ',');
      first = std::string(detail::trim(free_tokens[0]));
    } else {
      first = std::string(
          detail::trim(std::string_view(text).substr(0, std::min<size_t>(8, text.size()))));
    }
    const bool continuation = first.empty() || first.front() == '+' || first.front() == '*';
    const bool large = !first.empty() && (first.front() == '*' || first.back() == '*');
    const size_t count = large ? 4 : 8;
    if (free_field) {
      if (free_tokens.size() > count + 2)
        throw input_error(file, line,
                          "free-field card has " + std::to_string(free_tokens.size()) +
                              " fields: expected at most " + std::to_string(count + 2));
      for (size_t k = 1; k <= count; ++k)
        data.push_back(k < free_tokens.size() ? detail::trim(free_tokens[k]) : std::string_view());
    } else {
      const size_t width = large ? 16 : 8;
      const std::string_view view(text);
      for (size_t k = 0; k < count; ++k) {
        const size_t start = 8 + k * width;
        data.push_back(start < view.size() ? detail::trim(view.substr(start, width))
                                           : std::string_view());
      }
    }
    std::string marker;
    if (free_field)
      marker = free_tokens.size() > count + 1 ? std::string(detail::trim(free_tokens[count + 1]))
                                              : std::string();
    else
      marker = text.size() > 72 ? std::string(detail::trim(std::string_view(text).substr(72, 8)))
                                : std::string();
    if (!continuation && !pending.empty()) fail_missing_continuation(file, pending_line, pending);
    pending = marker;
    pending_line = line;
    if (continuation) {
      if (cards.empty())
        throw input_error(
            file, line,
            "continuation card " + quote_token(first) + " with no bulk-data card before it");
    } else {
      std::string name = upper(first);
      if (name.back() == '*') name.pop_back();
      cards.push_back({std::move(name), line, {}});
    }
    for (auto d : data) cards.back().fields.push_back({std::string(d), line});
  }
  if (!pending.empty()) fail_missing_continuation(file, pending_line, pending);
  return cards;
}

struct Key {  // grid and component, the DOF order of DMIG
  long long grid;
  int component;
  auto operator<=>(const Key&) const = default;
};

struct Entry {
  Key row, col;
  double value;
  long line;
};

class DmigParser {
 public:
  DmigParser(std::string file, std::string name) : file_(std::move(file)), name_(std::move(name)) {}

  DmigMatrix parse(const std::vector<Card>& cards) {
    std::set<std::string> names;
    const Card* header = nullptr;
    std::vector<const Card*> columns;
    for (const Card& card : cards) {
      if (card.name != "DMIG" || card.fields.empty()) continue;
      names.insert(card.fields[0].text);
      if (!detail::iequals(card.fields[0].text, name_)) continue;
      if (field(card, 1).text == "0") {
        if (header)
          throw input_error(file_, card.line,
                            "a second header card for DMIG " + name_ + " (the first is on line " +
                                std::to_string(header->line) + ")");
        header = &card;
      } else {
        columns.push_back(&card);
      }
    }
    if (!header && columns.empty()) {
      std::string found;
      for (const auto& n : names) found += (found.empty() ? "" : ", ") + n;
      throw InputError(file_ + ": no DMIG matrix named '" + name_ + "'" +
                       (found.empty() ? std::string(" (the file has no DMIG cards)")
                                      : " (the file has: " + found + ")"));
    }
    if (!header)
      throw input_error(file_, columns.front()->line,
                        "DMIG " + name_ + " has no header card: expected 'DMIG " + name_ +
                            " 0 IFO TIN ...' before its columns");
    read_header(*header);
    for (const Card* c : columns) read_column(*c);
    if (entries_.empty())
      throw input_error(file_, header->line, "DMIG " + name_ + " has no entries");
    return assemble();
  }

 private:
  static const Field& field(const Card& card, size_t k) {
    static const Field kBlank;
    return k < card.fields.size() ? card.fields[k] : kBlank;
  }
  long line_of(const Card& card, const Field& f) const { return f.line ? f.line : card.line; }

  long long integer(const Card& card, size_t k, const char* what) const {
    const Field& f = field(card, k);
    const auto v = detail::parse_integer(f.text);
    if (!v)
      throw input_error(
          file_, line_of(card, f),
          "DMIG " + name_ + ": " + what + " " + quote_token(f.text) + ": expected an integer");
    return *v;
  }

  void read_header(const Card& card) {
    ifo_ = integer(card, 2, "IFO (matrix form)");
    if (ifo_ != 1 && ifo_ != 6)
      throw input_error(file_, line_of(card, field(card, 2)),
                        "DMIG " + name_ + ": IFO = " + std::to_string(ifo_) +
                            ": expected 1 (square) or 6 (symmetric); a mass or stiffness "
                            "matrix is square");
    const long long tin = integer(card, 3, "TIN (input type)");
    if (tin != 1 && tin != 2)
      throw input_error(file_, line_of(card, field(card, 3)),
                        "DMIG " + name_ + ": TIN = " + std::to_string(tin) +
                            ": expected 1 or 2 (real); complex matrices are not supported");
  }

  Key key(const Card& card, size_t k, const char* grid_name, const char* comp_name) const {
    const long long grid = integer(card, k, grid_name);
    if (grid < 1 || grid > 999'999'999)
      throw input_error(file_, line_of(card, field(card, k)),
                        "DMIG " + name_ + ": " + grid_name + " = " + std::to_string(grid) +
                            ": expected a grid or scalar point id 1..999999999");
    long long comp = 0;
    if (!field(card, k + 1).text.empty()) comp = integer(card, k + 1, comp_name);
    if (comp < 0 || comp > 6)
      throw input_error(file_, line_of(card, field(card, k + 1)),
                        "DMIG " + name_ + ": " + comp_name + " = " + std::to_string(comp) +
                            ": expected 1..6 for a grid point or 0 for a scalar point");
    return {grid, static_cast<int>(comp)};
  }

  void read_column(const Card& card) {
    const Key col = key(card, 1, "GJ (column grid)", "CJ (column component)");
    bool any = false;
    for (size_t k = 4; k < card.fields.size(); k += 4) {
      const Field& g = field(card, k);
      const Field& c = field(card, k + 1);
      const Field& a = field(card, k + 2);
      const Field& b = field(card, k + 3);
      if (g.text.empty()) {
        if (!c.text.empty() || !a.text.empty() || !b.text.empty())
          throw input_error(file_, line_of(card, g.text.empty() ? (a.text.empty() ? c : a) : g),
                            "DMIG " + name_ + ": an entry without its row grid GI");
        continue;
      }
      const Key row = key(card, k, "GI (row grid)", "CI (row component)");
      if (a.text.empty())
        throw input_error(file_, line_of(card, g),
                          "DMIG " + name_ + ": the entry of row " + std::to_string(row.grid) + "/" +
                              std::to_string(row.component) + " has no value A");
      const auto value = detail::parse_nastran_real(a.text);
      if (!value)
        throw input_error(file_, line_of(card, a),
                          "DMIG " + name_ + ": value " + quote_token(a.text) +
                              ": expected a real number (e.g. 1.5, -2.0E+3, 1.0D-2, 3.+5)");
      if (!std::isfinite(*value))
        throw input_error(file_, line_of(card, a),
                          "DMIG " + name_ + ": value " + quote_token(a.text) + ": must be finite");
      if (!b.text.empty()) {
        const auto imag = detail::parse_nastran_real(b.text);
        if (!imag || *imag != 0.0)
          throw input_error(file_, line_of(card, b),
                            "DMIG " + name_ + ": imaginary part " + quote_token(b.text) +
                                " given for a real matrix: expected a blank field");
      }
      entries_.push_back({row, col, *value, line_of(card, a)});
      any = true;
    }
    if (!any) keys_only_.push_back(col);
  }

  static std::string describe(const Key& k) {
    return k.component == 0 ? "scalar point " + std::to_string(k.grid)
                            : std::to_string(k.grid) + "/" + std::to_string(k.component);
  }

  DmigMatrix assemble() {
    std::map<Key, Index> index;
    for (const Entry& e : entries_) index.emplace(e.row, 0), index.emplace(e.col, 0);
    for (const Key& k : keys_only_) index.emplace(k, 0);
    std::vector<DofInfo> dofs;
    static constexpr const char* kComponents[] = {"", "x", "y", "z", "rx", "ry", "rz"};
    for (auto& [k, i] : index) {
      i = static_cast<Index>(dofs.size());
      if (k.component == 0)
        dofs.push_back({std::string("q").append(std::to_string(k.grid)), "", Partition::other, -1});
      else
        dofs.push_back({std::to_string(k.grid), kComponents[k.component], Partition::other, -1});
    }
    // Duplicates, and both triangles of a symmetric matrix.
    std::map<std::pair<Key, Key>, long> seen;
    for (const Entry& e : entries_) {
      const auto [it, inserted] = seen.emplace(std::make_pair(e.row, e.col), e.line);
      if (!inserted)
        throw input_error(file_, e.line,
                          "DMIG " + name_ + ": entry (row " + describe(e.row) + ", column " +
                              describe(e.col) + ") given twice (first on line " +
                              std::to_string(it->second) + ")");
      if (ifo_ == 6 && e.row != e.col) {
        const auto mirror = seen.find(std::make_pair(e.col, e.row));
        if (mirror != seen.end())
          throw input_error(file_, e.line,
                            "DMIG " + name_ + " is symmetric (IFO 6) but gives both (" +
                                describe(e.row) + ", " + describe(e.col) +
                                ") and its mirror (line " + std::to_string(mirror->second) +
                                "): expected one triangle only");
      }
    }
    std::vector<Eigen::Triplet<double>> triplets;
    for (const Entry& e : entries_) {
      if (e.value == 0.0) continue;
      const Index r = index.at(e.row), c = index.at(e.col);
      triplets.emplace_back(r, c, e.value);
      if (ifo_ == 6 && r != c) triplets.emplace_back(c, r, e.value);
    }
    const auto n = static_cast<Index>(dofs.size());
    DmigMatrix out;
    out.name = name_;
    out.matrix.resize(n, n);
    out.matrix.setFromTriplets(triplets.begin(), triplets.end());
    out.matrix.makeCompressed();
    out.dofs = DofMap(std::move(dofs), file_);
    return out;
  }

  std::string file_;
  std::string name_;
  long long ifo_ = 0;
  std::vector<Entry> entries_;
  std::vector<Key> keys_only_;
};

}  // namespace

DmigMatrix read_dmig(const std::filesystem::path& path, const std::string& name) {
  const std::string file = path.string();
  if (detail::trim(name).empty())
    throw InputError(file + ": a DMIG file needs the name of the matrix to read");
  bool unterminated = false;
  const std::vector<std::string> lines = detail::read_lines(path, &unterminated);
  if (unterminated && !detail::trim(lines.back()).empty() && lines.back().front() != '$')
    detail::fail_unterminated(file, lines.size());
  const std::vector<Card> cards = parse_cards(file, lines);
  return DmigParser(file, std::string(detail::trim(name))).parse(cards);
}

}  // namespace rub
