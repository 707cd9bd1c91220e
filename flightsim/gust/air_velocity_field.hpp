#pragma once
// Where the aircraft's external air velocity comes from (gust penetration).
// The model asks for the air velocity at every blade segment and at the
// fuselage, tail-rotor, stabilator and fin reference points, in the Earth
// frame (x North, y East, z down), m/s. The provider is chosen by the coupling
// mode: none -> SteadyWind; one-way -> an airwake database (plus the steady
// wind if the database is rotor-free of it); two-way -> the CFD's velocities.

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coupling/wind/wind_profile.hpp"
#include "flightsim/math/vec.hpp"

namespace rotorship::flightsim {

class AirVelocityField {
 public:
  virtual ~AirVelocityField() = default;
  /// Air velocity at each point (Earth frame, m) at time t; `out` has points.size() entries.
  virtual void sample(std::span<const Vec3> points, double time, std::span<Vec3> out) const = 0;
  /// True when the velocities already contain the rotors' own induced flow
  /// (two-way coupling): Pitt-Peters and the rotor-wash tables are then off.
  virtual bool includes_rotor_induced_flow() const { return false; }
  virtual std::string describe() const = 0;
};

/// Steady wind, optionally with an atmospheric boundary-layer profile (coupling/wind).
class SteadyWind final : public AirVelocityField {
 public:
  explicit SteadyWind(wind::WindProfile p);  ///< throws std::invalid_argument for a profile it cannot use
  void sample(std::span<const Vec3> points, double time, std::span<Vec3> out) const override;
  std::string describe() const override;
  Vec3 at(const Vec3& point) const;

 private:
  wind::WindProfile m_p;
};

/// A field given by a function (tests, synthetic gusts, a database adapter).
class FunctionField final : public AirVelocityField {
 public:
  using Fn = std::function<Vec3(const Vec3& point, double time)>;
  FunctionField(Fn fn, std::string name, bool includes_rotor = false)
      : m_fn(std::move(fn)), m_name(std::move(name)), m_rotor(includes_rotor) {}
  void sample(std::span<const Vec3> points, double time, std::span<Vec3> out) const override {
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = m_fn(points[i], time);
  }
  bool includes_rotor_induced_flow() const override { return m_rotor; }
  std::string describe() const override { return m_name; }

 private:
  Fn m_fn;
  std::string m_name;
  bool m_rotor;
};

/// Two-way coupling: the CFD's answer for the points requested at the last
/// exchange, returned by index (the points move less than a segment span per step).
class ExchangedVelocities final : public AirVelocityField {
 public:
  void set(std::vector<Vec3> velocities) { m_v = std::move(velocities); }
  void sample(std::span<const Vec3> points, double time, std::span<Vec3> out) const override;
  bool includes_rotor_induced_flow() const override { return true; }
  std::string describe() const override { return "two-way: CFD velocities at the requested points"; }
  bool ready() const { return !m_v.empty(); }

 private:
  std::vector<Vec3> m_v;
};

}  // namespace rotorship::flightsim
