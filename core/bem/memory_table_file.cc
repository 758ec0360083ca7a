#include "core/bem/memory_table_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error \
    "memory_table_file: the payload is mapped as little-endian float32; big-endian hosts unsupported"
#endif

namespace seaway::bem {
namespace {

constexpr char kMagic[8] = {'S', 'E', 'A', 'W', 'A', 'Y', 'M', 'T'};

// Header field offsets (memory_table_file.h).
constexpr std::size_t kOffMagic = 0;
constexpr std::size_t kOffVersion = 8;
constexpr std::size_t kOffHeaderSize = 12;
constexpr std::size_t kOffHull = 16;
constexpr std::size_t kOffSpeed = 48;
constexpr std::size_t kOffDt = 56;
constexpr std::size_t kOffGravity = 64;
constexpr std::size_t kOffTolerance = 72;
constexpr std::size_t kOffLags = 80;
constexpr std::size_t kOffPanels = 84;
constexpr std::size_t kOffImages = 88;
constexpr std::size_t kOffKinds = 92;
constexpr std::size_t kOffKindMask = 96;
constexpr std::size_t kOffContentFlags = 100;
constexpr std::size_t kOffPayloadBytes = 104;
constexpr std::size_t kOffPayloadChecksum = 112;
constexpr std::size_t kOffHeaderChecksum = 184;
static_assert(kOffHeaderChecksum + 8 == kMemoryTableHeaderBytes);
static_assert(kMemoryTableHeaderBytes % 64 == 0);

// The host is little-endian (checked above), so little-endian encoding is a plain copy.
template <typename T>
void Put(std::uint8_t* header, std::size_t offset, T value) {
  std::memcpy(header + offset, &value, sizeof(T));
}
template <typename T>
T Get(const std::uint8_t* header, std::size_t offset) {
  T value;
  std::memcpy(&value, header + offset, sizeof(T));
  return value;
}

std::string Errno(int error) { return std::strerror(error); }

absl::Status IoError(int error, const std::string& message) {
  switch (error) {
    case ENOENT:
    case ENOTDIR:
      return absl::NotFoundError(message);
    case EACCES:
    case EPERM:
    case EROFS:
      return absl::PermissionDeniedError(message);
    default:
      return absl::InternalError(message);
  }
}

std::string DirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// Writes all bytes, retrying on EINTR and short writes; returns 0 or errno.
int WriteAll(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const std::size_t chunk = std::min<std::size_t>(bytes, std::size_t{1} << 30);
    const ssize_t written = ::write(fd, p, chunk);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (written == 0) return EIO;
    p += written;
    bytes -= static_cast<std::size_t>(written);
  }
  return 0;
}

// Closes a file descriptor at scope exit unless released.
class FdCloser {
 public:
  explicit FdCloser(int fd) : fd_(fd) {}
  ~FdCloser() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdCloser(const FdCloser&) = delete;
  FdCloser& operator=(const FdCloser&) = delete;
  // Closes now; returns 0 or errno.
  int Close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

// Total floats of the tables' dimensions, or nullopt on overflow.
std::optional<std::uint64_t> ValueCount(std::uint64_t n, std::uint64_t lags, std::uint64_t kinds,
                                        std::uint64_t images) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() / 4;
  std::uint64_t v = n;
  for (std::uint64_t f : {n, lags, kinds, images}) {
    if (f != 0 && v > limit / f) return std::nullopt;
    v *= f;
  }
  return v;
}

std::string Describe(const HullHash& h) { return HullHashToHex(h); }
// The shortest of %.15g / %.17g that reads back as the same double.
std::string Describe(double v) {
  std::string s = absl::StrFormat("%.15g", v);
  if (std::strtod(s.c_str(), nullptr) != v) s = absl::StrFormat("%.17g", v);
  return s;
}
std::string Describe(int v) { return absl::StrFormat("%d", v); }
std::string Describe(std::uint32_t v) { return absl::StrFormat("%#x", v); }

bool SameValue(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, 8);
  std::memcpy(&y, &b, 8);
  return x == y || (a == b);  // +0 == -0
}
bool SameValue(int a, int b) { return a == b; }
bool SameValue(std::uint32_t a, std::uint32_t b) { return a == b; }
bool SameValue(const HullHash& a, const HullHash& b) { return a == b; }

template <typename T>
absl::Status CheckExpected(const std::string& path, const char* field, const std::optional<T>& want,
                           const T& got) {
  if (!want.has_value() || SameValue(*want, got)) return absl::OkStatus();
  return absl::FailedPreconditionError(
      absl::StrFormat("%s: memory table file does not match: %s is %s in the file, expected %s",
                      path, field, Describe(got), Describe(*want)));
}

}  // namespace

absl::StatusOr<HullHash> HullHashFromHex(std::string_view hex) {
  if (hex.size() != 64) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "hull hash: expected 64 hexadecimal digits (SHA-256), got %d characters", hex.size()));
  }
  HullHash hash{};
  auto digit = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < 32; ++i) {
    const int hi = digit(hex[2 * i]);
    const int lo = digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "hull hash: character %d is not a hexadecimal digit", hi < 0 ? 2 * i + 1 : 2 * i + 2));
    }
    hash[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return hash;
}

std::string HullHashToHex(const HullHash& hash) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out(64, '0');
  for (std::size_t i = 0; i < 32; ++i) {
    out[2 * i] = kDigits[hash[i] >> 4];
    out[2 * i + 1] = kDigits[hash[i] & 15];
  }
  return out;
}

std::uint64_t MemoryTableChecksum(const void* data, std::size_t bytes) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const std::uint8_t* p = static_cast<const std::uint8_t*>(data);
  const std::size_t words = bytes / 8;
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t v;
    std::memcpy(&v, p + 8 * w, 8);  // little-endian host: the word's little-endian value
    h ^= v;
    h *= kPrime;
  }
  const std::size_t tail = bytes % 8;
  if (tail > 0) {
    std::uint64_t v = 0;
    std::memcpy(&v, p + 8 * words, tail);
    h ^= v;
    h *= kPrime;
  }
  h ^= static_cast<std::uint64_t>(bytes);
  // murmur3 fmix64
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

absl::Status WriteMemoryTables(const std::string& path, const MemoryTables& tables,
                               const MemoryTableFileInfo& info) {
  if (path.empty()) return absl::InvalidArgumentError("WriteMemoryTables: empty path");
  if (tables.layout().doublet || !tables.layout().normal_velocity_kinds) {
    // Format version 1 has no field for the singularity: a doublet table written there would
    // be read back as a source table.
    return absl::FailedPreconditionError(absl::StrFormat(
        "%s: WriteMemoryTables: doublet tables cannot be stored in format version 1", path));
  }
  const int n = tables.panel_count();
  if (n <= 0 || tables.lags() <= 0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: WriteMemoryTables: the tables are empty (N = %d, K = %d)", path, n, tables.lags()));
  }
  const std::optional<std::uint64_t> count = ValueCount(
      static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(tables.lags()),
      static_cast<std::uint64_t>(tables.kinds()), static_cast<std::uint64_t>(tables.images()));
  if (!count || *count != tables.data().size()) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: WriteMemoryTables: the tables hold %d values, not K * kinds * images * N * N", path,
        tables.data().size()));
  }
  if (!(std::isfinite(info.gravity_m_s2) && info.gravity_m_s2 > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: MemoryTableFileInfo.gravity_m_s2 = %g: must be finite and > 0", path,
                        info.gravity_m_s2));
  }
  if (!(std::isfinite(info.panel_tolerance) && info.panel_tolerance >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: MemoryTableFileInfo.panel_tolerance = %g: must be finite and >= 0",
                        path, info.panel_tolerance));
  }
  const std::uint64_t payload_bytes = *count * sizeof(float);

  std::uint8_t header[kMemoryTableHeaderBytes] = {};
  std::memcpy(header + kOffMagic, kMagic, 8);
  Put<std::uint32_t>(header, kOffVersion, kMemoryTableFormatVersion);
  Put<std::uint32_t>(header, kOffHeaderSize, static_cast<std::uint32_t>(kMemoryTableHeaderBytes));
  std::memcpy(header + kOffHull, info.hull_sha256.data(), 32);
  Put<double>(header, kOffSpeed, tables.speed_m_s());
  Put<double>(header, kOffDt, tables.time_step_s());
  Put<double>(header, kOffGravity, info.gravity_m_s2);
  Put<double>(header, kOffTolerance, info.panel_tolerance);
  Put<std::uint32_t>(header, kOffLags, static_cast<std::uint32_t>(tables.lags()));
  Put<std::uint32_t>(header, kOffPanels, static_cast<std::uint32_t>(n));
  Put<std::uint32_t>(header, kOffImages, static_cast<std::uint32_t>(tables.images()));
  Put<std::uint32_t>(header, kOffKinds, static_cast<std::uint32_t>(tables.kinds()));
  Put<std::uint32_t>(header, kOffKindMask, (1u << tables.kinds()) - 1u);
  Put<std::uint32_t>(header, kOffContentFlags, info.content_flags);
  Put<std::uint64_t>(header, kOffPayloadBytes, payload_bytes);
  Put<std::uint64_t>(header, kOffPayloadChecksum,
                     MemoryTableChecksum(tables.data().data(), payload_bytes));
  Put<std::uint64_t>(header, kOffHeaderChecksum, MemoryTableChecksum(header, kOffHeaderChecksum));

  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    const int e = errno;
    return IoError(
        e, absl::StrFormat("%s: cannot create the temporary file %s: %s", path, temp, Errno(e)));
  }
  FdCloser closer(fd);
  auto fail = [&](int e, const char* what) {
    ::unlink(temp.c_str());
    return IoError(e,
                   absl::StrFormat("%s: %s the temporary file %s: %s", path, what, temp, Errno(e)));
  };
  if (::fchmod(fd, 0644) != 0) return fail(errno, "cannot set the permissions of");
  if (int e = WriteAll(fd, header, sizeof(header)); e != 0) return fail(e, "cannot write");
  if (int e = WriteAll(fd, tables.data().data(), payload_bytes); e != 0) {
    return fail(e, "cannot write");
  }
  if (::fsync(fd) != 0) return fail(errno, "cannot fsync");
  if (int e = closer.Close(); e != 0) return fail(e, "cannot close");
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(temp.c_str());
    return IoError(e, absl::StrFormat("%s: cannot rename the temporary file %s onto it: %s", path,
                                      temp, Errno(e)));
  }
  // Make the rename durable (best effort: some file systems refuse fsync on a directory).
  const int dir = ::open(DirectoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return absl::OkStatus();
}

MappedMemoryTables::~MappedMemoryTables() { Reset(); }

MappedMemoryTables::MappedMemoryTables(MappedMemoryTables&& other) noexcept {
  *this = std::move(other);
}

MappedMemoryTables& MappedMemoryTables::operator=(MappedMemoryTables&& other) noexcept {
  if (this == &other) return *this;
  Reset();
  map_ = std::exchange(other.map_, nullptr);
  map_bytes_ = std::exchange(other.map_bytes_, 0);
  values_ = std::exchange(other.values_, nullptr);
  value_count_ = std::exchange(other.value_count_, 0);
  layout_ = std::exchange(other.layout_, MemoryTableLayout{});
  gravity_ = other.gravity_;
  tolerance_ = other.tolerance_;
  content_flags_ = other.content_flags_;
  hull_ = other.hull_;
  version_ = other.version_;
  return *this;
}

void MappedMemoryTables::Reset() {
  if (map_ != nullptr) ::munmap(map_, map_bytes_);
  map_ = nullptr;
  map_bytes_ = 0;
  values_ = nullptr;
  value_count_ = 0;
  layout_ = MemoryTableLayout{};
}

const float* MappedMemoryTables::Block(int lag, MemoryKernel kind, int image) const {
  return values_ + layout_.BlockOffset(lag, kind, image);
}

absl::StatusOr<MappedMemoryTables> MapMemoryTables(const std::string& path,
                                                   const MemoryTableExpectation& expected) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    return IoError(e, absl::StrFormat("%s: cannot open the memory table file: %s", path, Errno(e)));
  }
  FdCloser closer(fd);
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    return IoError(e, absl::StrFormat("%s: cannot stat: %s", path, Errno(e)));
  }
  if (!S_ISREG(st.st_mode)) {
    return absl::InvalidArgumentError(absl::StrFormat("%s: not a regular file", path));
  }
  const std::uint64_t file_bytes = static_cast<std::uint64_t>(st.st_size);
  if (file_bytes < 16) {
    return absl::DataLossError(absl::StrFormat(
        "%s: truncated memory table file: expected at least %d header bytes, the file has %d "
        "bytes",
        path, kMemoryTableHeaderBytes, file_bytes));
  }
  if (file_bytes > std::numeric_limits<std::size_t>::max()) {
    return absl::ResourceExhaustedError(absl::StrFormat("%s: too large to map", path));
  }
  MappedMemoryTables out;
  void* map = ::mmap(nullptr, static_cast<std::size_t>(file_bytes), PROT_READ, MAP_SHARED, fd, 0);
  if (map == MAP_FAILED) {
    const int e = errno;
    return IoError(e, absl::StrFormat("%s: cannot mmap %d bytes: %s", path, file_bytes, Errno(e)));
  }
  out.map_ = map;  // unmapped by `out` on every return path below
  out.map_bytes_ = static_cast<std::size_t>(file_bytes);
  if (int e = closer.Close(); e != 0) {
    return IoError(e, absl::StrFormat("%s: cannot close: %s", path, Errno(e)));
  }
  const std::uint8_t* h = static_cast<const std::uint8_t*>(map);

  if (std::memcmp(h + kOffMagic, kMagic, 8) != 0) {
    return absl::DataLossError(
        absl::StrFormat("%s: not a Seaway memory table file (magic is not \"SEAWAYMT\")", path));
  }
  const std::uint32_t version = Get<std::uint32_t>(h, kOffVersion);
  if (version > kMemoryTableFormatVersion) {
    return absl::FailedPreconditionError(
        absl::StrFormat("%s: written by a newer Seaway: format version %d, this build reads %d",
                        path, version, kMemoryTableFormatVersion));
  }
  if (version != kMemoryTableFormatVersion) {
    return absl::DataLossError(
        absl::StrFormat("%s: format version %d is not valid (this build reads %d)", path, version,
                        kMemoryTableFormatVersion));
  }
  if (file_bytes < kMemoryTableHeaderBytes) {
    return absl::DataLossError(absl::StrFormat(
        "%s: truncated memory table file: expected at least %d header bytes, the file has %d "
        "bytes",
        path, kMemoryTableHeaderBytes, file_bytes));
  }
  const std::uint64_t header_checksum = Get<std::uint64_t>(h, kOffHeaderChecksum);
  const std::uint64_t header_actual = MemoryTableChecksum(h, kOffHeaderChecksum);
  if (header_checksum != header_actual) {
    return absl::DataLossError(absl::StrFormat(
        "%s: corrupt memory table file: header checksum mismatch (stored %016x, computed %016x)",
        path, header_checksum, header_actual));
  }
  const std::uint32_t header_size = Get<std::uint32_t>(h, kOffHeaderSize);
  if (header_size != kMemoryTableHeaderBytes) {
    return absl::DataLossError(
        absl::StrFormat("%s: header size field is %d, format version 1 has %d", path, header_size,
                        kMemoryTableHeaderBytes));
  }
  const std::uint32_t lags = Get<std::uint32_t>(h, kOffLags);
  const std::uint32_t n = Get<std::uint32_t>(h, kOffPanels);
  const std::uint32_t images = Get<std::uint32_t>(h, kOffImages);
  const std::uint32_t kinds = Get<std::uint32_t>(h, kOffKinds);
  const std::uint32_t mask = Get<std::uint32_t>(h, kOffKindMask);
  const std::uint64_t payload_bytes = Get<std::uint64_t>(h, kOffPayloadBytes);
  if (lags < 1 || lags > 100000 || n < 1 || n > (1u << 20) || (images != 1 && images != 2) ||
      (kinds != 2 && kinds != 4) || mask != (1u << kinds) - 1u) {
    return absl::DataLossError(absl::StrFormat(
        "%s: invalid dimensions in the header: K = %d, N = %d, images = %d, kinds = %d, kind "
        "mask = %#x",
        path, lags, n, images, kinds, mask));
  }
  const std::optional<std::uint64_t> count = ValueCount(n, lags, kinds, images);
  if (!count || *count * sizeof(float) != payload_bytes) {
    return absl::DataLossError(absl::StrFormat(
        "%s: header payload byte count %d does not equal K * kinds * images * N * N * 4 for K = "
        "%d, kinds = %d, images = %d, N = %d",
        path, payload_bytes, lags, kinds, images, n));
  }
  const std::uint64_t expected_bytes = kMemoryTableHeaderBytes + payload_bytes;
  if (file_bytes != expected_bytes) {
    return absl::DataLossError(absl::StrFormat(
        "%s: %s memory table file: expected %d bytes (header %d + payload %d), the file has %d "
        "bytes",
        path, file_bytes < expected_bytes ? "truncated" : "oversized", expected_bytes,
        kMemoryTableHeaderBytes, payload_bytes, file_bytes));
  }

  out.version_ = version;
  std::memcpy(out.hull_.data(), h + kOffHull, 32);
  out.layout_.speed_m_s = Get<double>(h, kOffSpeed);
  out.layout_.time_step_s = Get<double>(h, kOffDt);
  out.gravity_ = Get<double>(h, kOffGravity);
  out.tolerance_ = Get<double>(h, kOffTolerance);
  out.content_flags_ = Get<std::uint32_t>(h, kOffContentFlags);
  out.layout_.lags = static_cast<int>(lags);
  out.layout_.panels = static_cast<int>(n);
  out.layout_.images = static_cast<int>(images);
  out.layout_.kinds = static_cast<int>(kinds);

  // The cheap checks of the caller's expectation before reading the whole payload.
  for (absl::Status s : {
           CheckExpected(path, "hull hash (SHA-256)", expected.hull_sha256, out.hull_),
           CheckExpected(path, "speed U (m/s)", expected.speed_m_s, out.layout_.speed_m_s),
           CheckExpected(path, "time step dt (s)", expected.time_step_s, out.layout_.time_step_s),
           CheckExpected(path, "lags K", expected.lags, out.layout_.lags),
           CheckExpected(path, "gravity g (m/s^2)", expected.gravity_m_s2, out.gravity_),
           CheckExpected(path, "panel count N", expected.panel_count, out.layout_.panels),
           CheckExpected(path, "content flags", expected.content_flags, out.content_flags_),
       }) {
    if (!s.ok()) return s;
  }

  const std::uint8_t* payload = h + kMemoryTableHeaderBytes;
  const std::uint64_t payload_checksum = Get<std::uint64_t>(h, kOffPayloadChecksum);
  const std::uint64_t payload_actual =
      MemoryTableChecksum(payload, static_cast<std::size_t>(payload_bytes));
  if (payload_checksum != payload_actual) {
    return absl::DataLossError(absl::StrFormat(
        "%s: corrupt memory table file: payload checksum mismatch (stored %016x, computed %016x)",
        path, payload_checksum, payload_actual));
  }
  out.values_ = reinterpret_cast<const float*>(payload);
  out.value_count_ = static_cast<std::size_t>(*count);
  return out;
}

}  // namespace seaway::bem
