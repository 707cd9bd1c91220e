#include "coupling/airwake/airwake_database.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "coupling/airwake/airwake_error.hpp"
#include "coupling/airwake/airwake_format.hpp"
#include "coupling/protocol/crc32.hpp"

namespace rotorship::airwake {

struct AirwakeDatabase::Mapping {
  std::filesystem::path path;
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  Lattice lattice;
  double t0 = 0.0;
  double dt = 0.0;
  std::int64_t frames = 0;
  ~Mapping() {
    if (data) ::munmap(const_cast<unsigned char*>(data), size);
  }
  double value(std::int64_t n) const {
    double v = 0.0;
    std::memcpy(&v, data + format::k_header_size + 8 * static_cast<std::size_t>(n), 8);
    return v;
  }
};

namespace {

std::string real(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

template <class T>
T parse_number(const std::string& text, const std::string& where, const std::string& key) {
  T v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || ptr != text.data() + text.size())
    throw AirwakeError(where + ": header " + key + " holds '" + text + "', not a number");
  return v;
}

template <class T>
std::array<T, 3> parse_triple(const std::map<std::string, std::string>& fields, const std::string& key,
                              const std::string& where) {
  const auto it = fields.find(key);
  if (it == fields.end()) throw AirwakeError(where + ": header has no " + key + "=");
  std::istringstream in(it->second);
  std::array<T, 3> out{};
  std::string token;
  for (T& v : out) {
    if (!(in >> token)) throw AirwakeError(where + ": header " + key + " needs 3 values, holds '" + it->second + "'");
    v = parse_number<T>(token, where, key);
  }
  return out;
}

}  // namespace

AirwakeDatabase AirwakeDatabase::open(const std::filesystem::path& path, TimeMode mode, bool verify_crc) {
  const std::string where = "airwake database " + path.string();
  auto map = std::make_shared<Mapping>();
  map->path = path;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw AirwakeError(where + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw AirwakeError(where + ": cannot stat: " + std::strerror(errno));
  }
  map->size = static_cast<std::size_t>(st.st_size);
  if (map->size < format::k_header_size + format::k_footer_size) {
    ::close(fd);
    throw AirwakeError(where + ": " + std::to_string(map->size) + " bytes, too short for header and footer (truncated?)");
  }
  void* p = ::mmap(nullptr, map->size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) throw AirwakeError(where + ": cannot map: " + std::strerror(errno));
  map->data = static_cast<const unsigned char*>(p);

  const std::string header(reinterpret_cast<const char*>(map->data), format::k_header_size);
  std::istringstream lines(header);
  std::string line;
  std::getline(lines, line);
  if (line != format::k_magic)
    throw AirwakeError(where + ": first line is '" + line.substr(0, 40) + "', expected '" + std::string(format::k_magic) + "'");
  std::map<std::string, std::string> fields;
  while (std::getline(lines, line)) {
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  }
  const auto count = parse_triple<std::int64_t>(fields, "count", where);
  map->lattice.count = count;
  map->lattice.origin = parse_triple<double>(fields, "origin", where);
  map->lattice.spacing = parse_triple<double>(fields, "spacing", where);
  for (const char* key : {"t0", "dt", "frames", "values"})
    if (fields.count(key) == 0) throw AirwakeError(where + ": header has no " + key + "=");
  map->t0 = parse_number<double>(fields["t0"], where, "t0");
  map->dt = parse_number<double>(fields["dt"], where, "dt");
  map->frames = parse_number<std::int64_t>(fields["frames"], where, "frames");
  const std::int64_t values = parse_number<std::int64_t>(fields["values"], where, "values");
  for (int a = 0; a < 3; ++a)
    if (count[a] < 2 || !(map->lattice.spacing[a] > 0.0))
      throw AirwakeError(where + ": lattice count/spacing along " + "xyz"[a] + " invalid");
  if (map->frames < 1 || !(map->dt > 0.0)) throw AirwakeError(where + ": frames/dt invalid");
  if (values != map->frames * map->lattice.point_count() * 3)
    throw AirwakeError(where + ": values=" + std::to_string(values) + " but frames x points x 3 = " +
                       std::to_string(map->frames * map->lattice.point_count() * 3));
  const std::size_t expected = format::k_header_size + 8 * static_cast<std::size_t>(values) + format::k_footer_size;
  if (map->size != expected)
    throw AirwakeError(where + ": " + std::to_string(map->size) + " bytes, header announces " + std::to_string(values) +
                       " values (" + std::to_string(expected) + " bytes): truncated or padded");
  const unsigned char* footer = map->data + map->size - format::k_footer_size;
  std::uint64_t footer_count = 0;
  std::uint32_t footer_crc = 0;
  std::memcpy(&footer_count, footer, 8);
  std::memcpy(&footer_crc, footer + 8, 4);
  if (std::memcmp(footer + 12, format::k_footer_magic.data(), 4) != 0 ||
      footer_count != static_cast<std::uint64_t>(values))
    throw AirwakeError(where + ": footer does not match the header (truncated or overwritten)");
  if (verify_crc) {
    protocol::Crc32 crc;
    crc.update(map->data + format::k_header_size, 8 * static_cast<std::size_t>(values));
    crc.update(map->data, format::k_header_size);
    if (crc.value() != footer_crc) {
      char text[96];
      std::snprintf(text, sizeof text, ": CRC-32 mismatch: footer says 0x%08x, content gives 0x%08x", footer_crc,
                    crc.value());
      throw AirwakeError(where + text);
    }
  }
  AirwakeDatabase db;
  db.m_map = std::move(map);
  db.m_mode = mode;
  return db;
}

const Lattice& AirwakeDatabase::lattice() const { return m_map->lattice; }
std::int64_t AirwakeDatabase::frame_count() const { return m_map->frames; }
double AirwakeDatabase::first_time() const { return m_map->t0; }
double AirwakeDatabase::frame_interval() const { return m_map->dt; }
double AirwakeDatabase::last_time() const { return m_map->t0 + static_cast<double>(m_map->frames - 1) * m_map->dt; }
const std::filesystem::path& AirwakeDatabase::path() const { return m_map->path; }

Vec3 AirwakeDatabase::sample(std::int64_t frame, std::int64_t i, std::int64_t j, std::int64_t k) const {
  const Mapping& m = *m_map;
  const std::int64_t base = 3 * (frame * m.lattice.point_count() + m.lattice.index(i, j, k));
  return {m.value(base), m.value(base + 1), m.value(base + 2)};
}

Vec3 AirwakeDatabase::velocity(const Vec3& point, double time) const {
  const Mapping& m = *m_map;
  const Lattice& l = m.lattice;
  constexpr double k_round_off = 1e-9;  // in cells: a point on a face computed with round-off is on it
  std::array<std::int64_t, 3> cell{};
  std::array<double, 3> w{};
  for (int a = 0; a < 3; ++a) {
    const double n1 = static_cast<double>(l.count[a] - 1);
    double f = (point[a] - l.origin[a]) / l.spacing[a];
    if (!(f >= -k_round_off && f <= n1 + k_round_off)) {
      const Vec3 hi = l.upper();
      throw AirwakeError("airwake database " + m.path.string() + ": point (" + real(point[0]) + ", " + real(point[1]) +
                         ", " + real(point[2]) + ") m is outside the lattice: " + "xyz"[a] + " = " + real(point[a]) +
                         " m not in [" + real(l.origin[a]) + ", " + real(hi[a]) + "] m (lattice x [" +
                         real(l.origin[0]) + ", " + real(hi[0]) + "], y [" + real(l.origin[1]) + ", " + real(hi[1]) +
                         "], z [" + real(l.origin[2]) + ", " + real(hi[2]) + "] m, Earth frame)");
    }
    f = std::clamp(f, 0.0, n1);
    cell[a] = std::min(static_cast<std::int64_t>(std::floor(f)), l.count[a] - 2);
    w[a] = f - static_cast<double>(cell[a]);
  }
  // Time: linear between frames f0 and f0 + 1.
  std::int64_t f0 = 0;
  double wt = 0.0;
  if (m.frames > 1) {
    const double span = static_cast<double>(m.frames - 1);
    double ft = (time - m.t0) / m.dt;
    if (m_mode == TimeMode::periodic && std::isfinite(ft)) {
      ft = std::fmod(ft, span);
      if (ft < 0.0) ft += span;
    }
    if (!(ft >= -k_round_off && ft <= span + k_round_off))
      throw AirwakeError("airwake database " + m.path.string() + ": time " + real(time) + " s is outside the frames [" +
                         real(m.t0) + ", " + real(last_time()) + "] s (" + std::to_string(m.frames) +
                         " frames; open with TimeMode::periodic to repeat the record)");
    ft = std::clamp(ft, 0.0, span);
    f0 = std::min(static_cast<std::int64_t>(std::floor(ft)), m.frames - 2);
    wt = ft - static_cast<double>(f0);
  }
  Vec3 u{0.0, 0.0, 0.0};
  for (int df = 0; df < (m.frames > 1 ? 2 : 1); ++df) {
    const double weight_t = df ? wt : 1.0 - wt;
    if (weight_t == 0.0 && m.frames > 1) continue;
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const double weight = weight_t * (di ? w[0] : 1.0 - w[0]) * (dj ? w[1] : 1.0 - w[1]) * (dk ? w[2] : 1.0 - w[2]);
          const Vec3 s = sample(f0 + df, cell[0] + di, cell[1] + dj, cell[2] + dk);
          u[0] += weight * s[0];
          u[1] += weight * s[1];
          u[2] += weight * s[2];
        }
  }
  return u;
}

}  // namespace rotorship::airwake
