#include "checkpoint.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "rub/cases/output_folder.hpp"
#include "rub/model/error.hpp"

namespace rub::detail {
namespace {

constexpr char kMagic[8] = {'R', 'U', 'B', 'C', 'K', 'P', '0', '1'};
constexpr size_t kHeader = sizeof(kMagic) + 3 * sizeof(int64_t) + sizeof(double);
// Larger than any checkpoint of a model rub can hold (8 GiB of state).
constexpr std::uintmax_t kMaxBytes = std::uintmax_t(1) << 33;

}  // namespace

std::string encode_checkpoint(const Checkpoint& ck) {
  std::string out(kHeader + ck.state.size() * sizeof(double), '\0');
  const int64_t header[3] = {ck.next_row, ck.bytes, static_cast<int64_t>(ck.state.size())};
  char* p = out.data();
  std::memcpy(p, kMagic, sizeof(kMagic));
  std::memcpy(p + sizeof(kMagic), header, sizeof(header));
  std::memcpy(p + sizeof(kMagic) + sizeof(header), &ck.wall, sizeof(double));
  if (!ck.state.empty())
    std::memcpy(p + kHeader, ck.state.data(), ck.state.size() * sizeof(double));
  return out;
}

Checkpoint decode_checkpoint(std::string_view bytes, const std::string& file) {
  const auto bad = [&](const std::string& why) {
    return InputError(file + ": not a rubtm checkpoint (" + why + ")");
  };
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw bad(bytes.size() < kHeader ? "too short" : "no RUBCKP01 signature");
  int64_t header[3];
  Checkpoint ck;
  std::memcpy(header, bytes.data() + sizeof(kMagic), sizeof(header));
  std::memcpy(&ck.wall, bytes.data() + sizeof(kMagic) + sizeof(header), sizeof(double));
  const size_t body = bytes.size() - kHeader;
  if (header[2] < 0 || body % sizeof(double) != 0 ||
      static_cast<uint64_t>(header[2]) != body / sizeof(double))
    throw bad("it declares " + std::to_string(header[2]) + " state values but holds " +
              std::to_string(body / sizeof(double)) + ": truncated or damaged");
  if (header[0] < 0 || header[1] < 0) throw bad("negative history position");
  if (!std::isfinite(ck.wall) || ck.wall < 0.0) throw bad("wall time is not a time");
  ck.next_row = static_cast<long>(header[0]);
  ck.bytes = static_cast<long>(header[1]);
  ck.state.resize(body / sizeof(double));
  if (body > 0) std::memcpy(ck.state.data(), bytes.data() + kHeader, body);
  return ck;
}

void write_checkpoint(const std::filesystem::path& dir, const Checkpoint& ck) {
  write_file_atomically(dir / "checkpoint.bin", encode_checkpoint(ck), /*durable=*/true);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() + ": no checkpoint to restart from");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxBytes)
    throw InputError(file.string() + ": not a rubtm checkpoint (" + std::to_string(size) +
                     " bytes)");
  std::ifstream in(file, std::ios::binary);
  std::string bytes(static_cast<size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in) throw InputError(file.string() + ": cannot read the checkpoint");
  return decode_checkpoint(bytes, file.string());
}

}  // namespace rub::detail
