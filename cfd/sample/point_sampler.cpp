#include "point_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rotorship::cfd::sample {
namespace {

double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

PointSampler::PointSampler(const flow::FvMesh& m) : m_mesh(m) {
  const std::int32_t n = m.n_owned;
  m_lo = {1e300, 1e300, 1e300};
  m_hi = {-1e300, -1e300, -1e300};
  for (std::int32_t c = 0; c < n; ++c)
    for (auto v : m.cell_nodes[c])
      for (int d = 0; d < 3; ++d) {
        m_lo[d] = std::min(m_lo[d], m.nodes[v][d]);
        m_hi[d] = std::max(m_hi[d], m.nodes[v][d]);
      }
  if (n == 0) return;
  // About two cells per bucket.
  const double vol = std::max(1e-300, (m_hi[0] - m_lo[0]) * (m_hi[1] - m_lo[1]) * (m_hi[2] - m_lo[2]));
  const double h = std::cbrt(vol / std::max(1.0, n / 2.0));
  for (int d = 0; d < 3; ++d) {
    m_n[d] = std::clamp(static_cast<int>((m_hi[d] - m_lo[d]) / h) + 1, 1, 1024);
    m_inv_h[d] = m_n[d] / std::max(1e-300, m_hi[d] - m_lo[d]);
  }
  const std::size_t nb = static_cast<std::size_t>(m_n[0]) * m_n[1] * m_n[2];
  std::vector<std::int32_t> count(nb + 1, 0);
  auto range = [&](std::int32_t c, int lo[3], int hi[3]) {
    Vec3 a{1e300, 1e300, 1e300}, b{-1e300, -1e300, -1e300};
    for (auto v : m.cell_nodes[c])
      for (int d = 0; d < 3; ++d) {
        a[d] = std::min(a[d], m.nodes[v][d]);
        b[d] = std::max(b[d], m.nodes[v][d]);
      }
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::clamp(static_cast<int>((a[d] - m_lo[d]) * m_inv_h[d]), 0, m_n[d] - 1);
      hi[d] = std::clamp(static_cast<int>((b[d] - m_lo[d]) * m_inv_h[d]), 0, m_n[d] - 1);
    }
  };
  auto bucket = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * m_n[1] + j) * m_n[0] + i; };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t b = 0; b < nb; ++b) count[b + 1] += count[b];
      m_start = count;
      m_cells.resize(static_cast<std::size_t>(count[nb]));
    }
    std::vector<std::int32_t> fill = pass == 1 ? m_start : std::vector<std::int32_t>();
    for (std::int32_t c = 0; c < n; ++c) {
      int lo[3], hi[3];
      range(c, lo, hi);
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int i = lo[0]; i <= hi[0]; ++i) {
            if (pass == 0)
              ++count[bucket(i, j, k) + 1];
            else
              m_cells[static_cast<std::size_t>(fill[bucket(i, j, k)]++)] = c;
          }
    }
  }
}

bool PointSampler::contains(std::int32_t c, const Vec3& x) const {
  const auto& t = m_mesh.cell_nodes[c];
  const Vec3& p0 = m_mesh.nodes[t[0]];
  const Vec3 a = sub(m_mesh.nodes[t[1]], p0), b = sub(m_mesh.nodes[t[2]], p0), d = sub(m_mesh.nodes[t[3]], p0);
  const Vec3 r = sub(x, p0);
  const double v = det3(a, b, d);
  const double tol = -1e-12 * std::abs(v);
  const double l1 = det3(r, b, d), l2 = det3(a, r, d), l3 = det3(a, b, r);
  const double l0 = v - l1 - l2 - l3;
  return l0 >= tol && l1 >= tol && l2 >= tol && l3 >= tol;
}

std::int64_t PointSampler::locate(const Vec3& x, std::int32_t* local) const {
  if (m_cells.empty()) return -1;
  for (int d = 0; d < 3; ++d)
    if (x[d] < m_lo[d] || x[d] > m_hi[d]) return -1;
  int idx[3];
  for (int d = 0; d < 3; ++d) idx[d] = std::clamp(static_cast<int>((x[d] - m_lo[d]) * m_inv_h[d]), 0, m_n[d] - 1);
  const std::size_t b = (static_cast<std::size_t>(idx[2]) * m_n[1] + idx[1]) * m_n[0] + idx[0];
  std::int64_t best = -1;
  for (std::int32_t q = m_start[b]; q < m_start[b + 1]; ++q) {
    const std::int32_t c = m_cells[q];
    if ((best < 0 || m_mesh.cell_gid[c] < best) && contains(c, x)) {
      best = m_mesh.cell_gid[c];
      if (local) *local = c;
    }
  }
  return best;
}

std::vector<Prim> PointSampler::sample(const flow::EulerSolver& s, std::span<const Vec3> points, Outside outside,
                                       const std::string& what) const {
  const std::size_t n = points.size();
  constexpr int stride = 6;  // gid, then the 5 primitives
  std::vector<double> mine(n * stride, 0.0);
  const auto w = s.primitive();
  const auto g = s.gradient();
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t c = -1;
    const std::int64_t gid = locate(points[i], &c);
    mine[i * stride] = gid < 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(gid);
    if (gid < 0) continue;
    const Vec3 d = sub(points[i], m_mesh.centroid[c]);
    for (int v = 0; v < 5; ++v)
      mine[i * stride + 1 + v] = w[c][v] + g[c][3 * v] * d[0] + g[c][3 * v + 1] * d[1] + g[c][3 * v + 2] * d[2];
  }
  const auto& comm = s.comm();
  const std::vector<double> all = comm.size() == 1 ? mine : comm.all_gather(mine);
  std::vector<Prim> out(n);
  std::string missing;
  std::size_t n_missing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int best = -1;
    double best_gid = std::numeric_limits<double>::infinity();
    for (int r = 0; r < comm.size(); ++r) {
      const double gid = all[(static_cast<std::size_t>(r) * n + i) * stride];
      if (gid < best_gid) {
        best_gid = gid;
        best = r;
      }
    }
    if (best < 0) {
      out[i].fill(std::numeric_limits<double>::quiet_NaN());
      if (n_missing++ < 5) {
        std::ostringstream os;
        os << (missing.empty() ? "" : "; ") << what << " " << i << " at (" << points[i][0] << ", " << points[i][1]
           << ", " << points[i][2] << ") m";
        missing += os.str();
      }
      continue;
    }
    for (int v = 0; v < 5; ++v) out[i][v] = all[(static_cast<std::size_t>(best) * n + i) * stride + 1 + v];
  }
  if (n_missing > 0 && outside == Outside::error)
    throw std::runtime_error("sampling: " + std::to_string(n_missing) + " point(s) outside the flow domain: " +
                             missing + (n_missing > 5 ? "; ..." : ""));
  return out;
}

std::vector<Vec3> PointSampler::velocity(const flow::EulerSolver& s, std::span<const Vec3> points, Outside outside,
                                         const std::string& what) const {
  const std::vector<Prim> w = sample(s, points, outside, what);
  std::vector<Vec3> u(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) u[i] = {w[i][1], w[i][2], w[i][3]};
  return u;
}

}  // namespace rotorship::cfd::sample
