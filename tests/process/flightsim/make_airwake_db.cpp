// Writes a synthetic airwake database for the one-way test: a steady 16 kt
// wind from the West (blowing East) plus a vertical gust w = -A sin(2 pi t / T)
// (upward first), uniform in space, on a lattice around the hover point.
// usage: make_airwake_db FILE
#include <cmath>
#include <cstdio>
#include <vector>

#include "coupling/airwake/airwake_writer.hpp"

namespace aw = rotorship::airwake;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_airwake_db FILE\n");
    return 2;
  }
  aw::Lattice L;
  L.origin = {-40.0, -20.0, -40.0};  // m: around (0, 30 m, -10.7 m)
  L.spacing = {10.0, 10.0, 5.0};
  L.count = {9, 9, 9};
  const double wind = 16 * 1852.0 / 3600.0, A = 2.0, T = 4.0;
  aw::AirwakeWriter w(argv[1], L, 0.1);
  for (int f = 0; f <= 30; ++f) {
    const double t = 0.1 * f;
    std::vector<aw::Vec3> v(static_cast<std::size_t>(L.point_count()), aw::Vec3{0.0, wind, -A * std::sin(2 * M_PI * t / T)});
    w.append_frame(t, v);
  }
  w.close();
  return 0;
}
