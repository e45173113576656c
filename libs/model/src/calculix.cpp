// CalculiX readers: .sti/.mas/.dof matrices and the minimal .inp deck reader.
#include "rub/model/calculix.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

using detail::quote_token;

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// One `row col value` entry with the line it came from.
struct Entry {
  int row;
  int col;
  double value;
  long line;
};

// Fast whitespace tokenizer over a line held in a buffer.
std::string_view next_token(std::string_view& rest) {
  size_t i = 0;
  while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t' || rest[i] == '\r')) ++i;
  size_t j = i;
  while (j < rest.size() && rest[j] != ' ' && rest[j] != '\t' && rest[j] != '\r') ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

// The whole file in one read (the matrices of a real blade are 100+ MB).
std::string read_whole(const std::filesystem::path& path) {
  const auto size = check_input_file(path, kMaxMatrixFileBytes, "CalculiX matrix file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return detail::read_bytes(path);
  std::string bytes(static_cast<size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<size_t>(in.gcount()) != bytes.size())
    throw InputError(path.string() + ": cannot read the whole file");
  return bytes;
}

}  // namespace

SparseMatrix read_calculix_matrix(const std::filesystem::path& path, Index size) {
  const std::string file = path.string();
  const std::string bytes = read_whole(path);
  if (!bytes.empty() && bytes.back() != '\n') {
    const size_t start = bytes.find_last_of('\n');
    const std::string_view last =
        detail::trim(std::string_view(bytes).substr(start == std::string::npos ? 0 : start + 1));
    if (!last.empty())
      detail::fail_unterminated(file, static_cast<size_t>(std::count(bytes.begin(), bytes.end(), '\n')) + 1);
  }
  std::vector<Entry> entries;
  entries.reserve(bytes.size() / 36 + 16);
  std::string_view all(bytes);
  long line = 0;
  bool sorted = true;  // ccx writes column by column, rows ascending within a column
  while (!all.empty()) {
    const size_t end = all.find('\n');
    std::string_view text = all.substr(0, end);
    all.remove_prefix(end == std::string_view::npos ? all.size() : end + 1);
    ++line;
    std::string_view rest = text;
    const std::string_view r = next_token(rest);
    if (r.empty()) continue;  // blank line
    const std::string_view c = next_token(rest);
    const std::string_view v = next_token(rest);
    if (c.empty() || v.empty() || !next_token(rest).empty())
      throw input_error(file, line, "expected 'row col value' (3 numbers), got " + quote_token(detail::trim(text)));
    const auto row = detail::parse_integer(r);
    const auto col = detail::parse_integer(c);
    if (!row || !col || *row < 1 || *col < 1)
      throw input_error(file, line, "row and column " + quote_token(r) + " " + quote_token(c) +
                                        ": expected 1-based integer indices");
    if (*row > size || *col > size)
      throw input_error(file, line, "entry (" + std::to_string(*row) + ", " + std::to_string(*col) +
                                        ") is outside the " + std::to_string(size) +
                                        " DOFs of the .dof file");
    if (*row > *col)
      throw input_error(file, line, "entry (" + std::to_string(*row) + ", " + std::to_string(*col) +
                                        ") is below the diagonal: a CalculiX matrix file holds "
                                        "the upper triangle (row <= col)");
    const auto value = detail::parse_real(v);
    if (!value) throw input_error(file, line, "value " + quote_token(v) + ": expected a number");
    if (!std::isfinite(*value))
      throw input_error(file, line, "value " + quote_token(v) + " is not finite");
    if (!entries.empty()) {
      const Entry& p = entries.back();
      if (*col == p.col + 1 && *row == p.row + 1)
        throw input_error(file, line, "entry (" + std::to_string(*row) + ", " + std::to_string(*col) +
                                          ") appears twice (first on line " + std::to_string(p.line) + ")");
      if (*col - 1 < p.col || (*col - 1 == p.col && *row - 1 < p.row)) sorted = false;
    }
    entries.push_back({static_cast<int>(*row - 1), static_cast<int>(*col - 1), *value, line});
  }
  if (!sorted) {
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.col != b.col ? a.col < b.col : a.row < b.row;
    });
    for (size_t k = 1; k < entries.size(); ++k)
      if (entries[k].row == entries[k - 1].row && entries[k].col == entries[k - 1].col)
        throw input_error(file, std::max(entries[k].line, entries[k - 1].line),
                          "entry (" + std::to_string(entries[k].row + 1) + ", " +
                              std::to_string(entries[k].col + 1) + ") appears twice (also on line " +
                              std::to_string(std::min(entries[k].line, entries[k - 1].line)) + ")");
  }
  // The full symmetric matrix in compressed columns, built directly: with the
  // upper triangle sorted by (column, row), column j receives its own upper
  // entries (rows <= j) first and the mirrored ones (rows > j) after, in order.
  const auto n = static_cast<size_t>(size);
  std::vector<int> outer(n + 1, 0);
  for (const Entry& e : entries) {
    if (e.value == 0.0) continue;  // the shared pattern's explicit zeros
    ++outer[static_cast<size_t>(e.col) + 1];
    if (e.row != e.col) ++outer[static_cast<size_t>(e.row) + 1];
  }
  for (size_t j = 0; j < n; ++j) outer[j + 1] += outer[j];
  SparseMatrix a(size, size);
  a.resizeNonZeros(outer[n]);
  std::vector<int> next(outer.begin(), outer.end() - 1);
  int* inner = a.innerIndexPtr();
  double* values = a.valuePtr();
  for (const Entry& e : entries) {
    if (e.value == 0.0) continue;
    int& k = next[static_cast<size_t>(e.col)];
    inner[k] = e.row;
    values[k++] = e.value;
    if (e.row != e.col) {
      int& t = next[static_cast<size_t>(e.row)];
      inner[t] = e.col;
      values[t++] = e.value;
    }
  }
  std::copy(outer.begin(), outer.end(), a.outerIndexPtr());
  return a;
}

DofMap read_calculix_dofs(const std::filesystem::path& path) {
  static constexpr const char* kComponents[] = {"x", "y", "z", "rx", "ry", "rz"};
  const std::string file = path.string();
  bool unterminated = false;
  const std::vector<std::string> lines =
      detail::read_lines(path, &unterminated, kMaxTableFileBytes, "CalculiX .dof file");
  if (unterminated && !detail::trim(lines.back()).empty())
    detail::fail_unterminated(file, lines.size());
  std::vector<DofInfo> dofs;
  std::map<std::string, long> seen;
  for (size_t i = 0; i < lines.size(); ++i) {
    const long line = static_cast<long>(i) + 1;
    const std::string_view text = detail::trim(lines[i]);
    if (text.empty()) continue;
    const size_t dot = text.find('.');
    const auto node = dot == std::string_view::npos ? std::nullopt : detail::parse_integer(text.substr(0, dot));
    const auto comp = dot == std::string_view::npos ? std::nullopt : detail::parse_integer(text.substr(dot + 1));
    if (!node || !comp || *node < 1)
      throw input_error(file, line, "label " + quote_token(text) +
                                        ": expected node.component, e.g. 1042.3");
    if (*comp < 1 || *comp > 6)
      throw input_error(file, line, "component " + std::to_string(*comp) + " of " + quote_token(text) +
                                        ": expected 1..6 (x, y, z, rx, ry, rz)");
    DofInfo d{std::to_string(*node), kComponents[*comp - 1], Partition::other, -1};
    const std::string label = d.node + "." + d.component;
    const auto [it, inserted] = seen.emplace(label, line);
    if (!inserted)
      throw input_error(file, line, "DOF " + quote_token(text) + " appears twice (first on line " +
                                        std::to_string(it->second) + ")");
    dofs.push_back(std::move(d));
  }
  if (dofs.empty()) throw input_error(file, 1, "no DOF labels: expected one node.component per line");
  return DofMap(std::move(dofs), file);
}

CalculixMatrices read_calculix_matrices(const std::filesystem::path& job) {
  std::filesystem::path base = job;
  const std::string ext = detail::to_lower(job.extension().string());
  if (ext == ".sti" || ext == ".mas" || ext == ".dof") base.replace_extension();
  auto with = [&](const char* e) {
    std::filesystem::path p = base;
    p += e;
    return p;
  };
  for (const char* e : {".dof", ".sti", ".mas"})
    if (!std::filesystem::exists(with(e)))
      throw InputError(with(e).string() + ": file not found (a CalculiX matrix-storage job writes " +
                       base.filename().string() + ".sti, .mas and .dof)");
  CalculixMatrices out;
  out.dofs = read_calculix_dofs(with(".dof"));
  out.stiffness = read_calculix_matrix(with(".sti"), out.dofs.size());
  out.mass = read_calculix_matrix(with(".mas"), out.dofs.size());
  return out;
}

// ---------------------------------------------------------------------------
// The deck.

const std::vector<long long>* CalculixDeck::node_set(std::string_view name) const {
  const auto it = node_sets.find(upper(name));
  return it == node_sets.end() ? nullptr : &it->second;
}

namespace {

// The node sets of a deck hold at most this many nodes in all, counting every
// copy of a set and every GENERATE id (~60 bytes a node: ~600 MB at most).
constexpr long long kMaxDeckSetMembers = 10 * kMaxMatrixDimension;

// A keyword line split into its keyword (upper case, blanks removed) and
// parameters NAME -> value (NAME upper case, value as written, trimmed).
struct Keyword {
  std::string name;
  std::map<std::string, std::string> params;
  bool has(const char* p) const { return params.count(p) > 0; }
  std::string get(const char* p) const {
    const auto it = params.find(p);
    return it == params.end() ? std::string() : it->second;
  }
};

Keyword parse_keyword(std::string_view text) {
  Keyword k;
  const auto fields = detail::split_char(text.substr(1), ',');
  for (size_t i = 0; i < fields.size(); ++i) {
    const std::string_view f = detail::trim(fields[i]);
    if (i == 0) {
      std::string name;
      for (char c : f)
        if (c != ' ' && c != '\t') name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      k.name = name;
      continue;
    }
    if (f.empty()) continue;
    const size_t eq = f.find('=');
    std::string key = upper(detail::trim(f.substr(0, eq)));
    key.erase(std::remove(key.begin(), key.end(), ' '), key.end());
    k.params[key] = eq == std::string_view::npos ? std::string() : std::string(detail::trim(f.substr(eq + 1)));
  }
  return k;
}

class DeckReader {
 public:
  explicit DeckReader(const std::filesystem::path& top) {
    deck_.path = std::filesystem::absolute(top);
    folder_ = deck_.path.parent_path();
  }

  CalculixDeck read() {
    if (!std::filesystem::exists(deck_.path))
      throw InputError(deck_.path.string() + ": file not found (a CalculiX input deck)");
    read_file(deck_.path, true);
    return std::move(deck_);
  }

 private:
  enum class Block { none, node, nset, nset_generate, skip };

  void read_file(const std::filesystem::path& path, bool top) {
    if (depth_ > 16) throw InputError(path.string() + ": *INCLUDE nested more than 16 deep");
    // A file that includes itself, directly or through others, would be read
    // 16 deep, each level as often as it is included: an error instead.
    std::error_code ec;
    std::filesystem::path id = std::filesystem::weakly_canonical(path, ec);
    if (ec) id = path.lexically_normal();
    if (std::find(open_.begin(), open_.end(), id) != open_.end())
      throw InputError(path.string() + ": *INCLUDE cycle (the file includes itself, directly or "
                                       "through another *INCLUDE)");
    open_.push_back(id);
    ++depth_;
    const std::string file = path.string();
    const std::vector<std::string> lines = detail::read_lines(path, nullptr, kMaxMatrixFileBytes, "CalculiX deck");
    for (size_t i = 0; i < lines.size() && !stopped_; ++i) {
      const long line = static_cast<long>(i) + 1;
      const std::string_view text = detail::trim(lines[i]);
      const bool comment = text.size() >= 2 && text[0] == '*' && text[1] == '*';
      if (!text.empty() && text[0] == '*' && !comment) {
        const Keyword k = parse_keyword(text);
        if (k.name == "STEP") {
          deck_.has_step = true;
          stopped_ = true;
          break;
        }
        if (top) deck_.model_lines.push_back(lines[i]);
        keyword(k, file, line, top);
        continue;
      }
      if (top) deck_.model_lines.push_back(lines[i]);
      if (text.empty() || comment) continue;
      data(text, file, line);
    }
    --depth_;
    open_.pop_back();
  }

  void keyword(const Keyword& k, const std::string& file, long line, bool top) {
    block_ = Block::skip;
    if (k.name == "INCLUDE") {
      const std::string input = k.get("INPUT");
      if (input.empty()) throw input_error(file, line, "*INCLUDE without INPUT=file");
      std::filesystem::path p(input);
      if (p.is_relative()) p = folder_ / p;
      p = p.lexically_normal();
      if (!std::filesystem::exists(p))
        throw input_error(file, line, "*INCLUDE, INPUT=" + input + ": file not found (" + p.string() + ")");
      deck_.includes.push_back({input, p, top ? static_cast<long>(deck_.model_lines.size()) : 0});
      read_file(p, false);
      block_ = Block::skip;
    } else if (k.name == "NODE") {
      block_ = Block::node;
      set_ = k.has("NSET") ? add_set(k.get("NSET")) : nullptr;
    } else if (k.name == "NSET") {
      const std::string name = k.get("NSET");
      if (name.empty()) throw input_error(file, line, "*NSET without NSET=name");
      set_ = add_set(name);
      block_ = k.has("GENERATE") ? Block::nset_generate : Block::nset;
    } else if (k.name.size() > 7 && k.name.compare(k.name.size() - 7, 7, "SECTION") == 0) {
      const std::string elset = k.get("ELSET");
      if (!elset.empty()) deck_.section_elsets.push_back(elset);
    }
  }

  std::vector<long long>* add_set(const std::string& name) {
    const std::string key = upper(name);
    deck_.set_names.emplace(key, name);
    return &deck_.node_sets[key];
  }

  // Throws when the node sets of the deck would hold more than
  // kMaxDeckSetMembers nodes in all (sets that copy sets, or a GENERATE over
  // 10^18 ids, must not grow without bound).
  void count_members(long long more, const std::string& file, long line) {
    if (more > kMaxDeckSetMembers - members_)
      throw input_error(file, line, "the node sets would hold more than " +
                                        std::to_string(kMaxDeckSetMembers) +
                                        " nodes in all (the bound that keeps a bad deck from exhausting memory)");
  }

  void add_node_to_set(long long id) {
    if (!set_) return;
    // Keep the first position of a node that is added twice.
    auto& members = set_members_[set_];
    if (members.insert(id).second) {
      set_->push_back(id);
      ++members_;
    }
  }

  void data(std::string_view text, const std::string& file, long line) {
    std::vector<std::string_view> fields = detail::split_char(text, ',');
    for (auto& f : fields) f = detail::trim(f);
    while (!fields.empty() && fields.back().empty()) fields.pop_back();
    switch (block_) {
      case Block::node: {
        const auto id = fields.empty() ? std::nullopt : detail::parse_integer(fields[0]);
        if (!id || *id < 1)
          throw input_error(file, line, "*NODE line " + quote_token(text) + ": expected 'id, x, y, z'");
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        for (size_t c = 1; c < fields.size() && c <= 3; ++c) {
          const auto v = fields[c].empty() ? std::optional<double>(0.0) : detail::parse_real(fields[c]);
          if (!v || !std::isfinite(*v))
            throw input_error(file, line, "*NODE coordinate " + quote_token(fields[c]) + ": expected a number");
          x(static_cast<Index>(c - 1)) = *v;
        }
        deck_.nodes[*id] = x;
        add_node_to_set(*id);
        break;
      }
      case Block::nset:
        for (const std::string_view f : fields) {
          if (f.empty()) continue;
          if (const auto id = detail::parse_integer(f)) {
            add_node_to_set(*id);
            continue;
          }
          const std::vector<long long>* other = deck_.node_set(f);
          if (!other)
            throw input_error(file, line, "*NSET entry " + quote_token(f) +
                                              ": neither a node number nor an earlier node set");
          count_members(static_cast<long long>(other->size()), file, line);
          const std::vector<long long> copy = *other;  // the set may be the one being filled
          for (long long id : copy) add_node_to_set(id);
        }
        break;
      case Block::nset_generate: {
        if (fields.size() < 2 || fields.size() > 3)
          throw input_error(file, line, "*NSET, GENERATE line " + quote_token(text) +
                                            ": expected 'first, last[, increment]'");
        const auto a = detail::parse_integer(fields[0]);
        const auto b = detail::parse_integer(fields[1]);
        const auto s = fields.size() == 3 ? detail::parse_integer(fields[2]) : std::optional<long long>(1);
        if (!a || !b || !s || *a < 1 || *s < 1 || *b < *a)
          throw input_error(file, line, "*NSET, GENERATE line " + quote_token(text) +
                                            ": expected integers 1 <= first <= last and increment >= 1");
        const long long count = (*b - *a) / *s + 1;  // no overflow: 1 <= a <= b
        count_members(count, file, line);
        for (long long k = 0; k < count; ++k) add_node_to_set(*a + k * *s);
        break;
      }
      case Block::none:
      case Block::skip:
        break;
    }
  }

  CalculixDeck deck_;
  std::filesystem::path folder_;
  Block block_ = Block::none;
  std::vector<long long>* set_ = nullptr;
  std::map<const std::vector<long long>*, std::set<long long>> set_members_;
  int depth_ = 0;
  bool stopped_ = false;
  std::vector<std::filesystem::path> open_;  // the files being read, outermost first
  long long members_ = 0;                    // nodes in all node sets
};

}  // namespace

CalculixDeck read_calculix_deck(const std::filesystem::path& path) { return DeckReader(path).read(); }

}  // namespace rub
