#include "flightsim/math/table.hpp"

#include <cmath>

namespace rotorship::flightsim {

namespace {
void check_grid(const std::vector<double>& g, const std::string& name, const char* axis) {
  if (g.size() < 2)
    throw std::invalid_argument("table '" + name + "': " + axis + " grid needs at least 2 points, has " +
                                std::to_string(g.size()));
  for (std::size_t i = 1; i < g.size(); ++i)
    if (!(g[i] > g[i - 1]))
      throw std::invalid_argument("table '" + name + "': " + axis + " grid is not strictly increasing at index " +
                                  std::to_string(i) + " (" + std::to_string(g[i - 1]) + " then " +
                                  std::to_string(g[i]) + ")");
}
}  // namespace

Table1D::Table1D(std::vector<double> x, std::vector<double> y, std::string name)
    : m_x(std::move(x)), m_y(std::move(y)), m_name(std::move(name)) {
  check_grid(m_x, m_name, "x");
  if (m_x.size() != m_y.size())
    throw std::invalid_argument("table '" + m_name + "': " + std::to_string(m_x.size()) + " grid points but " +
                                std::to_string(m_y.size()) + " values");
  const double dx = (m_x.back() - m_x.front()) / static_cast<double>(m_x.size() - 1);
  bool uniform = true;
  for (std::size_t i = 1; i < m_x.size(); ++i)
    if (std::abs(m_x[i] - m_x[i - 1] - dx) > 1e-9 * std::abs(dx)) uniform = false;
  m_uniform_dx = uniform ? dx : 0.0;
}

double Table1D::operator()(double x) const {
  if (x <= m_x.front()) return m_y.front();
  if (x >= m_x.back()) return m_y.back();
  std::size_t i;
  if (m_uniform_dx > 0.0) {
    i = static_cast<std::size_t>((x - m_x.front()) / m_uniform_dx);
    if (i > m_x.size() - 2) i = m_x.size() - 2;
  } else {
    i = bracket(m_x, x);
  }
  const double t = (x - m_x[i]) / (m_x[i + 1] - m_x[i]);
  return m_y[i] + t * (m_y[i + 1] - m_y[i]);
}

Table2D::Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values, std::string name)
    : m_x(std::move(x)), m_y(std::move(y)), m_v(std::move(values)), m_name(std::move(name)) {
  check_grid(m_x, m_name, "row");
  check_grid(m_y, m_name, "column");
  auto uniform_step = [](const std::vector<double>& g) {
    const double dx = (g.back() - g.front()) / static_cast<double>(g.size() - 1);
    for (std::size_t i = 1; i < g.size(); ++i)
      if (std::abs(g[i] - g[i - 1] - dx) > 1e-9 * std::abs(dx)) return 0.0;
    return dx;
  };
  m_dx = uniform_step(m_x);
  m_dy = uniform_step(m_y);
  if (m_v.size() != m_x.size() * m_y.size())
    throw std::invalid_argument("table '" + m_name + "': expected " + std::to_string(m_x.size() * m_y.size()) +
                                " values, has " + std::to_string(m_v.size()));
}

Table2D::Cell Table2D::locate(double x, double y) const {
  x = std::clamp(x, m_x.front(), m_x.back());
  y = std::clamp(y, m_y.front(), m_y.back());
  auto index = [](const std::vector<double>& g, double step, double v) {
    if (step > 0) return std::min(static_cast<std::size_t>((v - g.front()) / step), g.size() - 2);
    return bracket(g, v);
  };
  Cell c;
  c.i = index(m_x, m_dx, x);
  c.j = index(m_y, m_dy, y);
  c.tx = (x - m_x[c.i]) / (m_x[c.i + 1] - m_x[c.i]);
  c.ty = (y - m_y[c.j]) / (m_y[c.j + 1] - m_y[c.j]);
  return c;
}

}  // namespace rotorship::flightsim
